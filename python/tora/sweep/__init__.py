"""Robustness maps of the paper's closed loop: parameter sweeps on Dask.

    python -m tora.sweep --grid GRID.toml --out DIR [--workers N | --scheduler tcp://HOST:PORT]

Each point runs the two FMUs' closed loop natively through the C ABI (the `tora-batch`
runner of crates/tools/tora-cosim, points in batches), with every parameter set by name. See
README.md, section "Robustness maps".
"""

from .grid import GridError, Point, load_grid, parse_grid  # noqa: F401
from .run import COLUMNS, sweep  # noqa: F401

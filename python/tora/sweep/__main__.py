"""python -m tora.sweep --grid GRID.toml --out DIR [--workers N | --scheduler tcp://HOST:PORT]"""

import argparse
import sys

from .grid import GridError, load_grid
from .maps import write_maps
from .run import COLUMNS, sweep


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m tora.sweep", description=__doc__)
    ap.add_argument("--grid", required=True, help="GRID.toml (see README.md, Robustness maps)")
    ap.add_argument("--out", required=True, help="output directory: sweep.csv and PNG maps")
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--workers", type=int, default=None, help="LocalCluster workers (default: the number of cores)")
    g.add_argument("--scheduler", default=None, help="an existing Dask scheduler, tcp://HOST:PORT")
    ap.add_argument("--runner", default=None, help="the tora-batch binary (default: this checkout's)")
    ap.add_argument("--plant", default=None)
    ap.add_argument("--ctrl", default=None)
    ap.add_argument("--batch-size", type=int, default=None, help="points per Dask task")
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    a = ap.parse_args(argv)
    if a.workers is not None and a.workers < 1:
        print("error: --workers must be >= 1", file=sys.stderr)
        return 2
    try:
        points = load_grid(a.grid)
    except GridError as e:
        print(f"error: {a.grid}: {e}", file=sys.stderr)
        return 2
    try:
        st = sweep(points, a.out, a.workers, a.scheduler, a.runner, a.plant, a.ctrl, a.batch_size, not a.quiet)
    except FileNotFoundError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    maps = write_maps(f"{a.out}/sweep.csv", a.out)
    counts = {}
    at = COLUMNS.index("status")
    for row in st["rows"]:
        counts[row[at]] = counts.get(row[at], 0) + 1
    summary = ", ".join(f"{k} {v}" for k, v in sorted(counts.items()))
    print(f"{st['points']} points ({st['computed']} computed in {st['wall_time']:.1f} s on {st['workers']} workers, "
          f"{st['cluster_start']:.1f} s of it to connect or start the cluster): "
          f"{summary}; wrote {a.out}/sweep.csv and {len(maps)} maps")
    return 0


if __name__ == "__main__":
    sys.exit(main())

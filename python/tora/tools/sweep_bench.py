"""Sweep throughput (scripts/bench.sh): 10^3 short points (case 1, horizon 10, h = 0.01)
on 1 worker and on 2 workers of a LocalCluster, cluster start included; points per second
and, per worker, communication steps per second against the native runner's."""

import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from tora.paths import ROOT  # noqa: E402
GRID = """step = 0.01
settle_tol = 1e-3
[[cases]]
case = 1
horizon = 10
r = [{r}]
eps = [{e}]
omega = [{w}]
"""


def main():
    rs = ", ".join(f"{-1.2 + 0.25 * k:.2f}" for k in range(10))
    es = ", ".join(f"{0.08 * (k + 1):.2f}" for k in range(10))
    ws = ", ".join(f"{0.5 + 0.3 * k:.1f}" for k in range(10) if abs(0.5 + 0.3 * k - 1.0) > 0.05)
    grid = GRID.format(r=rs, e=es, w=ws)
    n_points = 10 * 10 * len(ws.split(","))
    steps_per_point = 1001
    native = subprocess.run([str(ROOT / "target/release/tora-cosim"), "--stop", "10000", "--step", "0.01"],
                            capture_output=True, text=True, check=True).stdout
    native_rate = float(re.search(r"([0-9.]+) steps/s", native).group(1))
    for workers in (1, 2):
        with tempfile.TemporaryDirectory() as d:
            g = Path(d) / "grid.toml"
            g.write_text(grid)
            t0 = time.time()
            out = subprocess.run([sys.executable, "-m", "tora.sweep", "--grid", str(g), "--out", str(Path(d) / "out"),
                                  "--workers", str(workers), "--quiet"], check=True, capture_output=True, text=True)
            total = time.time() - t0
        # The sweep's own figure: cluster start, all points and the table, not the PNG maps.
        wall = float(re.search(r"computed in ([0-9.]+) s", out.stdout).group(1))
        start = float(re.search(r"([0-9.]+) s of it to connect or start", out.stdout).group(1))
        rate = n_points / wall
        per_worker = n_points * steps_per_point / (wall - start) / workers
        print(f"RATIO sweep: {n_points} points on {workers} worker(s): {wall:.1f} s with the cluster start "
              f"({start:.1f} s; {total:.1f} s with the maps), {rate:.0f} points/s; per worker, once started, "
              f"{per_worker:.0f} steps/s = {per_worker / native_rate:.2f} x the native runner ({native_rate:.0f} steps/s)")
    # Throughput of long points (the grids of the README): 40 points of 1500 time units on 2
    # workers, per worker against the native runner.
    long_grid = GRID.format(r="-1.2, -0.6, 0.0, 0.6, 1.2", e="0.1, 0.3, 0.5, 0.7", w="1.5, 2.0").replace(
        "horizon = 10", "horizon = 1500")
    with tempfile.TemporaryDirectory() as d:
        g = Path(d) / "grid.toml"
        g.write_text(long_grid)
        out = subprocess.run([sys.executable, "-m", "tora.sweep", "--grid", str(g), "--out", str(Path(d) / "out"),
                              "--workers", "2", "--quiet"], check=True, capture_output=True, text=True)
    wall = float(re.search(r"computed in ([0-9.]+) s", out.stdout).group(1))
    start = float(re.search(r"([0-9.]+) s of it to connect or start", out.stdout).group(1))
    # The same 40 points run natively in one process (tora-batch, no Dask): the reference.
    from tora.sweep.grid import parse_grid
    from tora.sweep.run import _line, defaults

    d = defaults()
    lines = "\n".join(_line(i, p) for i, p in enumerate(parse_grid(long_grid))) + "\n"
    t0 = time.time()
    subprocess.run([d["runner"], "--plant", d["plant"], "--ctrl", d["ctrl"]], input=lines, text=True,
                   capture_output=True, check=True)
    serial = time.time() - t0
    eff = serial / ((wall - start) * 2)
    print(f"RATIO sweep: 40 points of 1500 time units: natively in one process {serial:.1f} s, on 2 Dask workers "
          f"{wall:.1f} s ({start:.1f} s cluster start); per-worker throughput {eff:.2f} x the native runner's")


if __name__ == "__main__":
    main()

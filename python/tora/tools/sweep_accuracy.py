"""How a sweep's coupling and step move its figures (README, "Robustness maps"): random
points of the 10^4-point grid's ranges (case 1, horizon 300, band 1e-2), run by tora-batch
with the sequential coupling at step 0.01 (the default) and with input derivatives at
coarser steps and tolerances, each against a reference run with input derivatives at step
0.002 and tolerance 1e-10.

    python -m tora.tools.sweep_accuracy [--points 100] [--seed 1]

Prints, per setting: statuses that differ from the reference, the median and largest
|t_settle - t_ref| over points both call settled, the largest |peak |u| - ref|, and the
CPU time per point.
"""

import argparse
import random
import statistics
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

from tora import paths

# (name, step, input derivatives, the FMUs' tolerance; 0: their default 1e-8)
SETTINGS = [("sequential, step 0.01", 0.01, 0, 0.0), ("sequential, step 0.01, tolerance 1e-6", 0.01, 0, 1e-6),
            ("sequential, step 0.02, tolerance 1e-6", 0.02, 0, 1e-6),
            ("derivatives, step 0.025", 0.025, 1, 0.0), ("derivatives, step 0.05, tolerance 1e-6", 0.05, 1, 1e-6)]
REFERENCE = ("derivatives, step 0.002, tolerance 1e-10", 0.002, 1, 1e-10)


def run(points, step, derivs, tol=0.0, chunks=2):
    """tora-batch results (status, t_settle, peak) per point, on `chunks` processes."""
    lines = [f"{i} 1 {r!r} {e!r} {w!r} 300 {step!r} 0.01 0 0 1 0 {derivs} {tol!r}" for i, (r, e, w) in enumerate(points)]
    parts = [lines[k::chunks] for k in range(chunks)]
    runner, plant, ctrl = paths.tool("tora-batch"), paths.PLANT, paths.CTRL

    def one(part):
        t0 = time.process_time()
        p = subprocess.run([str(runner), "--plant", str(plant), "--ctrl", str(ctrl)], input="\n".join(part) + "\n",
                           capture_output=True, text=True, check=True)
        return p.stdout.splitlines(), time.process_time() - t0

    t0 = time.time()
    with ThreadPoolExecutor(chunks) as ex:
        outs = list(ex.map(one, parts))
    wall = time.time() - t0
    res = {}
    for out, _ in outs:
        for ln in out:
            f = ln.split("\t")
            res[int(f[0])] = (f[1], float(f[2]) if f[2] else None, float(f[3]))
    return [res[i] for i in range(len(points))], wall * chunks / len(points)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--points", type=int, default=100)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args(argv)
    rnd = random.Random(a.seed)
    points = [(rnd.uniform(-1.4, 1.3), rnd.uniform(0.05, 0.95), rnd.choice([0.3, 0.7, 1.5, 2.0, 3.0, 6.0]))
              for _ in range(a.points)]
    # And the grid's strongest couplings at its extreme references and frequencies, where a
    # coarse co-simulation step turns unstable first (at step 0.02, eps = 0.96 diverges
    # where the loop at step 0.01 or finer settles).
    points += [(r, e, w) for e in (0.92, 0.95) for r in (-1.4, 0.5, 1.3) for w in (0.3, 2.0, 6.0)]
    ref, t_ref = run(points, *REFERENCE[1:])
    print(f"{len(points)} points ({a.points} random, {len(points) - a.points} at the strongest couplings); reference {REFERENCE[0]}: {t_ref * 1e3:.0f} ms per point")
    for name, *setting in SETTINGS:
        got, t = run(points, *setting)
        differ = sum(g[0] != r[0] for g, r in zip(got, ref))
        dts = [abs(g[1] - r[1]) for g, r in zip(got, ref) if g[1] is not None and r[1] is not None]
        dpk = max(abs(g[2] - r[2]) for g, r in zip(got, ref) if r[0] != "diverged")
        for (r, e, w), g, rf in zip(points, got, ref):
            if g[0] != rf[0]:
                print(f"    r {r:.3f} eps {e:.3f} omega {w}: {g[0]} (reference {rf[0]})")
        print(f"{name}: {differ} statuses differ; |t_settle - ref| median {statistics.median(dts):.3g}, "
              f"max {max(dts):.3g}; max |peak - ref| {dpk:.2e}; {t * 1e3:.0f} ms per point")
    return 0


if __name__ == "__main__":
    sys.exit(main())

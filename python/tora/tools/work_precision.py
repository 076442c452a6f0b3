"""Work-precision of the plant FMU against scipy's Dormand-Prince integrators.

The problem: the plant (paper case 1 disturbance) over 100 time units under the held
open-loop input u = 0.1 sin(0.7 t_k), communication step 1. For each tolerance 1e-3..1e-10
(rtol = atol = tol): the error against a tight independent solution (RK4, dt = 2.5e-4, from
target/release/work-precision) and the cost, as right-hand-side evaluations and as CPU time.
The FMU is measured through its C ABI by the Rust tool; scipy's RK45 and DOP853 solve the
same problem here, restarted at each communication point as the held input requires.

Writes results/work_precision.csv and results/work_precision.png.
"""

import csv
import math
import subprocess
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

from tora.paths import DIST, ROOT, tool  # noqa: E402

EPS, OMEGA, AMP, H, N = 0.2, 2.0, 0.02, 1.0, 100


def rhs(_t, s, u):
    """Eqs. (RTACmodel1)-(RTACmodel4) with the one-frequency exosystem (the active states)."""
    x1, x2, x3, x4, w1, w2 = s
    c = math.cos(x3)
    fd = w1
    return [x2, -x1 + EPS * math.sin(x3) + fd, x4, u - EPS * c / (1 - EPS * EPS * c * c) * fd, OMEGA * w2, -OMEGA * w1]


def scipy_run(method, tol, xref):
    s = [0.0, 0.0, 0.0, 0.0, 0.0, AMP]
    nfev, err = 0, 0.0
    t0 = time.process_time()
    for k in range(N):
        t = k * H
        u = 0.1 * math.sin(0.7 * t)
        r = solve_ivp(rhs, (t, t + H), s, method=method, rtol=tol, atol=tol, args=(u,))
        if not r.success:
            raise RuntimeError(f"{method} failed at t = {t}: {r.message}")
        s = list(r.y[:, -1])
        nfev += r.nfev
        err = max(err, float(np.max(np.abs(np.array(s[:4]) - xref[k]))))
    return err, nfev, time.process_time() - t0


def measure(out, methods=("RK45", "DOP853")):
    """Rows (method, tol, max_error, rhs_evals, cpu_s): the FMU's through the Rust tool
    (which writes the reference it measures against to out/work_precision_reference.csv),
    then scipy's `methods` against the same reference. Returns (rows, reference x1..x4)."""
    ref = out / "work_precision_reference.csv"
    fmu_rows = subprocess.run([str(tool("work-precision")), str(DIST / "tora_plant.fmu"), str(ref)],
                              capture_output=True, text=True, check=True).stdout.splitlines()
    xref = np.genfromtxt(ref, delimiter=",", skip_header=1)[:, 1:5]
    rows = [r.split(",") for r in fmu_rows[1:]]
    for method in methods:
        for e in range(3, 11):
            tol = 10.0 ** -e
            err, nfev, cpu = scipy_run(method, tol, xref)
            rows.append([f"scipy {method}", f"{tol:e}", f"{err:e}", str(nfev), f"{cpu:.3e}"])
    return rows, xref


def costlier_than_rk45(rows):
    """The FMU's points (error, evaluations, RK45's fewest evaluations at that error or
    better) where scipy's RK45 reached the same accuracy or better with fewer evaluations."""
    fmu = sorted((float(r[2]), int(r[3])) for r in rows if r[0].startswith("tora"))
    rk45 = sorted((float(r[2]), int(r[3])) for r in rows if r[0] == "scipy RK45")
    worse = []
    for err, ev in fmu:
        as_accurate = [e2 for er2, e2 in rk45 if er2 <= err]
        if as_accurate and min(as_accurate) < ev:
            worse.append((err, ev, min(as_accurate)))
    return worse


def main():
    out = ROOT / "results"
    out.mkdir(exist_ok=True)
    rows, _ = measure(out)
    with open(out / "work_precision.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["method", "tol", "max_error", "rhs_evals", "cpu_s"])
        w.writerows(rows)
    methods = sorted({r[0] for r in rows}, key=lambda m: (not m.startswith("tora"), m))
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.5))
    for m in methods:
        d = np.array([[float(r[2]), float(r[3]), float(r[4])] for r in rows if r[0] == m])
        a1.loglog(d[:, 1], d[:, 0], "o-", label=m)
        a2.loglog(d[:, 2], d[:, 0], "o-", label=m)
    a1.set_xlabel("right-hand-side evaluations")
    a2.set_xlabel("CPU time (s)")
    for a in (a1, a2):
        a.set_ylabel("max |x - x_ref| over 100 time units")
        a.grid(alpha=0.3, which="both")
        a.legend(fontsize=8)
    fig.suptitle("Work-precision: plant under held u = 0.1 sin(0.7 t_k), communication step 1", fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "work_precision.png", dpi=110)
    print(f"{'method':26s} {'tol':>8s} {'max error':>11s} {'rhs evals':>10s} {'CPU s':>10s}")
    for r in rows:
        print(f"{r[0]:26s} {float(r[1]):8.0e} {float(r[2]):11.3e} {int(r[3]):10d} {float(r[4]):10.3e}")
    # At equal accuracy the FMU's integrator must be at least as cheap (in evaluations) as
    # scipy's RK45 (tests/test_claims.py checks it too).
    worse = costlier_than_rk45(rows)
    print("FMU at least as cheap as scipy RK45 at every accuracy reached:", "yes" if not worse else f"no: {worse}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

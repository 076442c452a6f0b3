"""The co-simulation error of every way a standard-conformant master can couple the pair,
against the monolithic loop: paper case 1 over 30 time units, max |y - y_mono|, for
h = 0.05, 0.025, 0.01 (results/coupling.csv and a Markdown table on stdout).

    python -m tora.coupling        (after cargo xtask dist and cargo build --release -p tora-fmu)
"""

from __future__ import annotations

import io
import subprocess
import sys

import numpy as np

from tora import cosim, cosim3, me_loop, paths

WAYS = [
    ("fmi2_cs_sequential", "FMI 2.0 CS, sequential (per FMU set, step, get: plant, then controller)"),
    ("fmi2_cs_sequential_derivatives", "FMI 2.0 CS, sequential + input and output derivatives both ways"),
    ("fmi2_cs_jacobi", "FMI 2.0 CS, Jacobi (u lags one step; also FMI 3.0 CS without Event Mode, bitwise)"),
    ("fmi3_cs_event_mode", "FMI 3.0 CS, Event Mode (feedthrough used legally)"),
    ("fmi3_cs_event_mode_iu", "FMI 3.0 CS, Event Mode + Intermediate Update (inputs along their Taylor polynomial)"),
    ("fmi2_me", "FMI 2.0 ME, both FMUs as one ODE (DOP853, rtol 1e-11; h is only the output grid)"),
]


def mono(h: float, stop: float):
    exe = paths.tool("tora-closed-loop")
    out = subprocess.run([str(exe), "--case", "1", "--stop", str(stop), "--dt", str(h)], capture_output=True,
                         text=True, check=True).stdout
    return np.genfromtxt(io.StringIO(out), delimiter=",", names=True)["x3"]


def errors(h: float, stop: float = 30.0) -> dict:
    pp, cp = cosim.paper_case(1)
    m = mono(h, stop)
    kw = dict(plant_params=pp, ctrl_params=cp)
    p3, c3 = cosim3.PLANT, cosim3.CTRL
    runs = {
        "fmi2_cs_sequential": cosim.run_loop(str(paths.PLANT), str(paths.CTRL), stop, h, **kw),
        "fmi2_cs_sequential_derivatives": cosim.run_loop(str(paths.PLANT), str(paths.CTRL), stop, h,
                                                         derivatives=True, **kw),
        "fmi2_cs_jacobi": cosim.run_loop(str(paths.PLANT), str(paths.CTRL), stop, h, order="jacobi", **kw),
        "fmi3_cs_event_mode": cosim3.run_loop(p3, c3, stop, h, **kw),
        "fmi3_cs_event_mode_iu": cosim3.run_loop(p3, c3, stop, h, intermediate=True, **kw),
        "fmi2_me": me_loop.run_loop(paths.PLANT, paths.CTRL, stop, h),
    }
    return {k: float(np.max(np.abs(r["y"] - m))) for k, r in runs.items()}


def main():
    hs = [0.05, 0.025, 0.01]
    rows = [(h, errors(h)) for h in hs]
    out = paths.ROOT / "results"
    out.mkdir(exist_ok=True)
    with open(out / "coupling.csv", "w") as f:
        f.write("h," + ",".join(k for k, _ in WAYS) + "\n")
        for h, e in rows:
            f.write(f"{h}," + ",".join(f"{e[k]:.6e}" for k, _ in WAYS) + "\n")
    print("| h | " + " | ".join(d for _, d in WAYS) + " |")
    print("|---|" + "---|" * len(WAYS))
    for h, e in rows:
        print(f"| {h} | " + " | ".join(f"{e[k]:.2e}" for k, _ in WAYS) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())

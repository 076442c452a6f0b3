"""The paper's two simulation cases in closed loop through the FMUs: CSVs, plots (the
paper's Figs. 3 and 4, plus |y - r| on a log scale) and the final tracking errors."""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import tora_cosim as tc  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
CASES = {1: 300.0, 2: 400.0}


def plot(res, case, path):
    fig, axes = plt.subplots(6, 1, figsize=(8, 12), sharex=True)
    t = res["time"]
    labels = ["x1 (cart position)", "x2 (cart velocity)", "x3 = y (rotor angle, rad)", "x4 (rotor rate)", "u (torque)"]
    for ax, name, lab in zip(axes, ["x1", "x2", "x3", "x4", "u"], labels):
        ax.plot(t, res[name], lw=0.8)
        ax.set_ylabel(lab, fontsize=8)
        ax.grid(alpha=0.3)
    axes[2].axhline(0.5, color="k", ls="--", lw=0.6)
    axes[5].semilogy(t, np.maximum(np.abs(res["y"] - res["r"]), 1e-16), lw=0.8, color="C3")
    axes[5].axhline(1e-3, color="k", ls=":", lw=0.6)
    axes[5].set_ylabel("|y - r|", fontsize=8)
    axes[5].set_xlabel("time (normalised)")
    axes[5].grid(alpha=0.3, which="both")
    title = "one disturbance frequency (omega = 2)" if case == 1 else "two disturbance frequencies (omega = 2, 1.5)"
    fig.suptitle(f"TORA under the ASD tracking controller, paper case {case}: {title}", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    out = ROOT / "results"
    out.mkdir(exist_ok=True)
    plant, ctrl = str(ROOT / "dist" / "tora_plant.fmu"), str(ROOT / "dist" / "tora_ctrl.fmu")
    for case, stop in CASES.items():
        print(f"case {case}: co-simulating 0..{stop:g} at step 0.01 (Gauss-Seidel) ...", flush=True)
        csv = out / f"case{case}.csv"
        try:
            res = tc.run_loop(plant, ctrl, stop, 0.01, *tc.paper_case(case), out_csv=str(csv), progress=True)
        except tc.CosimError as e:
            print(f"error: {e}", file=sys.stderr)
            return 1
        png = out / f"case{case}.png"
        plot(res, case, png)
        err = abs(res["y"][-1] - res["r"][-1])
        print(f"case {case}: final |y - r| at t = {stop:g} is {err:.3e}  ({csv.relative_to(ROOT)}, {png.relative_to(ROOT)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())

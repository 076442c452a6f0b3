"""The paper's two simulation cases in closed loop through the FMUs: CSVs, plots (the
paper's Figs. 3 and 4, plus |y - r| on a log scale) and the final tracking errors; then
the co-simulation error against the communication step, with inputs held and with
derivatives passed both ways (results/cosim_error_vs_h.csv and .png)."""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from tora import cosim as tc  # noqa: E402
from tora import paths  # noqa: E402

from tora.paths import ROOT  # noqa: E402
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


def derivative_study(plant, ctrl, out):
    """Co-simulation error in y against the monolithic loop, case 1 over 30 time units, for
    held inputs and for first-order derivatives passed both ways."""
    import io
    import subprocess

    mono_exe = paths.tool("tora-closed-loop", fresh=True)
    hs = [0.1, 0.05, 0.025, 0.01, 0.005]
    rows = []
    for h in hs:
        m = np.genfromtxt(io.StringIO(subprocess.run([str(mono_exe), "--case", "1", "--stop", "30", "--dt", str(h)],
                                                     capture_output=True, text=True, check=True).stdout),
                          delimiter=",", names=True)
        e = [np.max(np.abs(tc.run_loop(plant, ctrl, 30.0, h, derivatives=d)["y"] - m["x3"])) for d in (False, True)]
        rows.append((h, *e))
        print(f"  h = {h:<6g} max |y - y_mono|: held {e[0]:.2e}, derivatives both ways {e[1]:.2e}")
    np.savetxt(out / "cosim_error_vs_h.csv", np.array(rows), delimiter=",", header="h,held,derivatives", comments="")
    fig, ax = plt.subplots(figsize=(6, 4))
    a = np.array(rows)
    ax.loglog(a[:, 0], a[:, 1], "o-", label="inputs held (zero-order hold)")
    ax.loglog(a[:, 0], a[:, 2], "s-", label="derivatives both ways (inputs interpolated)")
    ax.loglog(a[:, 0], 0.15 * a[:, 0], "k:", lw=0.8, label="0.15 h")
    ax.loglog(a[:, 0], 0.28 * a[:, 0] ** 2, "k--", lw=0.8, label="0.28 h^2")
    ax.set_xlabel("communication step h")
    ax.set_ylabel("max |y - y_monolithic| over 0..30")
    ax.set_title("Paper case 1: co-simulation error against the monolithic loop", fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "cosim_error_vs_h.png", dpi=110)
    plt.close(fig)


def main():
    out = ROOT / "results"
    out.mkdir(exist_ok=True)
    plant, ctrl = str(ROOT / "dist" / "tora_plant.fmu"), str(ROOT / "dist" / "tora_ctrl.fmu")
    for case, stop in CASES.items():
        print(f"case {case}: co-simulating 0..{stop:g} at step 0.01 (sequential, the FMI 2.0-conformant order) ...", flush=True)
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
    print("co-simulation error against h, held inputs vs derivatives both ways (results/cosim_error_vs_h.*):")
    derivative_study(plant, ctrl, out)
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""The FMUs' closed loop of case 1 against the committed independent reference
(docs/reference/case1_ref.csv, python/tora/reference.py: the paper's equations in numpy,
integrated by scipy's DOP853 at rtol 1e-12; it shares no code with the FMUs)."""

import io
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tora import cosim as tc

ROOT = Path(__file__).resolve().parent.parent
REF = ROOT / "docs" / "reference" / "case1_ref.csv"
SIGNALS = ["x1", "x2", "x3", "x4", "u"]


def reference():
    return np.genfromtxt(REF, delimiter=",", names=True)


def test_the_committed_reference_is_what_the_script_computes(tmp_path):
    out = tmp_path / "case1_ref.csv"
    subprocess.run([sys.executable, "-m", "tora.reference", str(out)], check=True,
                   capture_output=True)
    fresh, committed = np.genfromtxt(out, delimiter=",", names=True), reference()
    assert fresh.dtype.names == committed.dtype.names
    for n in fresh.dtype.names:
        np.testing.assert_allclose(fresh[n], committed[n], rtol=0, atol=1e-10, err_msg=n)


@pytest.mark.parametrize("derivatives, bound", [(False, 5e-3), (True, 2e-4)])
def test_the_fmu_loop_follows_the_reference_within_the_cosimulation_error(fmus, derivatives, bound):
    # h = 0.01, the sequential order: held inputs leave a first-order co-simulation error
    # (measured: worst 1.6e-3 on u, 7.3e-4 on x3), derivatives passed both ways a
    # second-order one (worst 4.7e-5 on u, 6.2e-6 on x3); both far below what a wrong
    # equation or parameter gives (the loop moves x3 by 0.5).
    ref = reference()
    res = tc.run_loop(fmus["plant"], fmus["ctrl"], 300.0, 0.01, *tc.paper_case(1), derivatives=derivatives)
    idx = [int(np.argmin(np.abs(res["time"] - t))) for t in ref["time"]]
    assert np.max(np.abs(res["time"][idx] - ref["time"])) < 1e-9
    worst = {n: float(np.max(np.abs(res[n][idx] - ref[n]))) for n in SIGNALS}
    print(f"derivatives={derivatives}: max |FMU loop - reference| {worst}")
    for n, w in worst.items():
        assert w < bound, f"{n}: {w:.3e}"
    # Passing derivatives must actually help (by more than 10x on y).
    if derivatives:
        assert worst["x3"] < 5e-5


def test_the_monolithic_loop_follows_the_reference_away_from_the_defaults():
    """a = 0.5 (where L2 and L3 = -(1/a) L1 differ from their a = 1 values, NOTES.md items
    1-2), two disturbance frequencies (case 2), eps = 0.3, r = -0.4: the Rust loop
    (tora-closed-loop at tolerance 1e-12) against the reference computed here."""
    from tora import reference as ref
    from tora.paths import tool

    settings = dict(eps=0.3, r=-0.4, a=0.5)
    # tora-closed-loop keeps the paper's K = [0, -0.2, -1, -2] when eps changes.
    lp = ref.Loop(k=(0.0, -0.2, -1.0, -2.0), **settings, **ref.CASES[2])
    want = np.array(lp.solve(60.0, 1.0))
    out = subprocess.run(
        [str(tool("tora-closed-loop", fresh=True)), "--case", "2", "--stop", "60", "--dt", "1",
         "--tol", "1e-12", "--eps", "0.3", "--r", "-0.4", "--a", "0.5"],
        capture_output=True, text=True, check=True).stdout
    got = np.genfromtxt(io.StringIO(out), delimiter=",", names=True)
    assert np.array_equal(got["time"], want[:, 0])
    worst = {n: float(np.max(np.abs(got[n] - want[:, k + 1]))) for k, n in enumerate(SIGNALS)}
    print(f"max |monolithic - reference| at a = 0.5, case 2: {worst}")
    # The loop moves: x3 goes from 0 towards r = -0.4.
    assert abs(want[-1, 3] - settings["r"]) < 0.1 * abs(settings["r"])
    for n, w in worst.items():
        assert w < 3e-10, f"{n}: {w:.3e}"  # measured 5.2e-11 (x2)

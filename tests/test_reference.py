"""The FMUs' closed loop of case 1 against the committed independent reference
(docs/reference/case1_ref.csv, python/tora/reference.py: the paper's equations in numpy,
integrated by scipy's DOP853 at rtol 1e-12; it shares no code with the FMUs)."""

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


@pytest.mark.parametrize("derivatives, bound", [(False, 1e-2), (True, 3e-4)])
def test_the_fmu_loop_follows_the_reference_within_the_cosimulation_error(fmus, derivatives, bound):
    # h = 0.01, the sequential order: held inputs leave a first-order co-simulation error
    # (measured 7.3e-4 on x3), derivatives passed both ways a second-order one (6.2e-6);
    # both far below what
    # a wrong equation or parameter gives (the loop moves x3 by 0.5).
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

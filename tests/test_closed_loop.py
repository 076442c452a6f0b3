"""The paper's closed loop, co-simulated through fmpy on the built FMUs."""

import subprocess
from pathlib import Path

import numpy as np
import pytest

from tora import cosim as tc

ROOT = Path(__file__).resolve().parent.parent
STATES = ["x1", "x2", "x3", "x4"]


def check_run(res, t_check, tol=1e-3, bound=5.0):
    i = int(np.searchsorted(res["time"], t_check - 1e-9))
    err = abs(res["y"][i] - res["r"][i])
    assert err < tol, f"|y - r| at t = {res['time'][i]} is {err:.3e}"
    peak = max(np.max(np.abs(res[s])) for s in STATES + ["u"])
    assert np.isfinite(peak) and peak < bound, f"a signal reached {peak}"
    bad = [m for m in res["warnings"] if m[0] not in ("OK", "Warning")]
    assert bad == [], bad


@pytest.mark.parametrize("order", ["sequential", "jacobi", "feedthrough"])
def test_case1_tracks_by_300s(fmus, order):
    res = tc.run_loop(fmus["plant"], fmus["ctrl"], 300.0, 0.01, *tc.paper_case(1), order=order)
    check_run(res, 300.0, bound=60.0)


@pytest.mark.parametrize("order", ["sequential", "jacobi"])
def test_case2_tracks_by_400s(fmus, order):
    res = tc.run_loop(fmus["plant"], fmus["ctrl"], 400.0, 0.01, *tc.paper_case(2), order=order)
    check_run(res, 400.0, bound=60.0)


def test_cosim_agrees_with_the_monolithic_loop_and_error_is_linear_in_h(fmus, mono):
    res = tc.run_loop(fmus["plant"], fmus["ctrl"], 300.0, 0.01)
    m = mono(1, 300.0, 0.01)
    e01 = np.max(np.abs(res["y"] - m["x3"]))
    assert e01 < 5e-3, e01
    errs = {}
    for h in (0.004, 0.002, 0.001):
        r = tc.run_loop(fmus["plant"], fmus["ctrl"], 20.0, h)
        errs[h] = np.max(np.abs(r["y"] - mono(1, 20.0, h)["x3"]))
    assert errs[0.001] < 5e-4, errs
    # First order in h (the input is held over each step): halving h halves the error.
    for a, b in ((0.004, 0.002), (0.002, 0.001)):
        ratio = errs[a] / errs[b]
        assert 1.6 < ratio < 2.5, (errs, ratio)


@pytest.mark.parametrize("order", ["sequential", "jacobi", "feedthrough"])
@pytest.mark.parametrize("derivatives", [False, True])
def test_the_default_orders_use_only_call_sequences_fmi2_allows(fmus, order, derivatives):
    """FMI 2.0 section 4.2.4: no fmi2GetXXX after fmi2SetXXX without fmi2DoStep in
    between. The master's call sequence of each FMU, recorded call by call: the default
    (sequential) and Jacobi keep the rule, with a reference change and with derivatives;
    the named feedthrough option breaks it (and the check sees that)."""
    if order == "jacobi" and derivatives:
        pytest.skip("derivatives are passed in the sequential and feedthrough orders")
    res = tc.run_loop(fmus["plant"], fmus["ctrl"], 2.0, 0.1, r_steps=[(0.0, 0.5), (1.0, -0.2)], order=order,
                      derivatives=derivatives)
    calls = res["calls"]
    assert len(calls["ctrl"]) > 40 and calls["ctrl"].count("fmi2DoStep") == 20
    found = {k: tc.fmi2_cs_violation(c) for k, c in calls.items()}
    if order == "feedthrough":
        i = found["ctrl"]
        assert i is not None and calls["ctrl"][i] == "fmi2GetReal", found
    else:
        assert found == {"plant": None, "ctrl": None}, (found, calls["ctrl"][:30])


def test_the_default_is_the_sequential_order_and_gauss_seidel_was_renamed(fmus):
    a = tc.run_loop(fmus["plant"], fmus["ctrl"], 1.0, 0.1)
    b = tc.run_loop(fmus["plant"], fmus["ctrl"], 1.0, 0.1, order="sequential")
    assert np.array_equal(a["y"], b["y"])
    with pytest.raises(ValueError, match="feedthrough"):
        tc.run_loop(fmus["plant"], fmus["ctrl"], 1.0, 0.1, order="gauss-seidel")


def test_reference_step_converges_again(fmus):
    res = tc.run_loop(fmus["plant"], fmus["ctrl"], 500.0, 0.01, r_steps=[(100.0, -0.3)])
    i = int(np.searchsorted(res["time"], 100.0))
    assert res["r"][i - 1] == 0.5 and res["r"][i] == -0.3
    check_run(res, 500.0, bound=60.0)


def test_a_bad_controller_parameter_stops_the_master_with_its_message(fmus):
    with pytest.raises(tc.CosimError, match=r"omega\[1\] = 1 is not allowed.*Remark 5"):
        tc.run_loop(fmus["plant"], fmus["ctrl"], 1.0, 0.01, ctrl_params={"omega[1]": 1.0})
    with pytest.raises(tc.CosimError, match=r"eps = 1.5 refused"):
        tc.run_loop(fmus["plant"], fmus["ctrl"], 1.0, 0.01, plant_params={"eps": 1.5})


def test_master_writes_a_csv_of_every_signal(fmus, tmp_path):
    out = tmp_path / "loop.csv"
    tc.run_loop(fmus["plant"], fmus["ctrl"], 1.0, 0.1, out_csv=str(out))
    lines = out.read_text().splitlines()
    # Every output of both FMUs, in the order of their interfaces (README: connect by name).
    assert lines[0].split(",") == ["time", "r", "x1", "x2", "x3", "x4", "y", "F_d", "u", "F_d_hat", "e_p", "y_p",
                                   "x_s[1]", "x_s[2]", "x_s[3]", "x_s[4]", "v_p", "v_s", "v"]
    assert len(lines) == 12


def test_derivatives_both_ways_cut_the_cosim_error_to_second_order(fmus, mono, tmp_path):
    # With first-order derivatives passed both ways (each FMU interpolates its
    # inputs over a step), the co-simulation error in y against the monolithic loop drops
    # from first to second order in h.
    errs = {}
    for h in (0.05, 0.025, 0.01):
        m = mono(1, 30.0, h)
        for d in (False, True):
            r = tc.run_loop(fmus["plant"], fmus["ctrl"], 30.0, h, derivatives=d)
            errs[(h, d)] = np.max(np.abs(r["y"] - m["x3"]))
    for h in (0.05, 0.025, 0.01):
        print(f"h = {h}: max |y - y_mono| held {errs[(h, False)]:.3e}, interpolated {errs[(h, True)]:.3e}")
    gain = errs[(0.01, False)] / errs[(0.01, True)]
    order = np.log2(errs[(0.05, True)] / errs[(0.025, True)])
    assert gain >= 40, f"gain {gain:.1f}"  # measured 75.5
    assert order >= 1.7, f"observed order {order:.2f}"
    # The native runner's option runs the same scheme: the same numbers.
    exe = ROOT / "target" / "release" / "tora-cosim"
    out = tmp_path / "native.csv"
    subprocess.run([str(exe), "--plant", fmus["plant"], "--ctrl", fmus["ctrl"], "--stop", "30", "--step", "0.01",
                    "--derivatives", "--out", str(out)], check=True, capture_output=True)
    native = np.genfromtxt(out, delimiter=",", names=True)
    assert abs(np.max(np.abs(native["x3"] - mono(1, 30.0, 0.01)["x3"])) - errs[(0.01, True)]) < 1e-12

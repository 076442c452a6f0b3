"""Each FMU alone through fmpy.simulate_fmu, Co-Simulation and Model Exchange."""

import numpy as np
import pytest
from fmpy import simulate_fmu


def test_simulate_with_defaults(all_fmus, any_fmu):
    """`fmpy simulate` with the FMU's DefaultExperiment runs its declared step (fmpy doubles
    the output interval until at most 1000 steps remain: the defaults fit)."""
    from fmpy import read_model_description

    res = simulate_fmu(any_fmu)
    x = read_model_description(any_fmu).defaultExperiment
    assert res["time"][-1] == pytest.approx(float(x.stopTime))
    assert np.allclose(np.diff(res["time"]), float(x.stepSize), rtol=1e-9, atol=0), np.diff(res["time"])[:3]
    for n in res.dtype.names:
        assert np.all(np.isfinite(res[n])), n


def test_plant_cart_oscillates_under_the_default_disturbance(fmus):
    res = simulate_fmu(fmus["plant"], output=["x1", "F_d"], output_interval=0.01)
    x1 = res["x1"]
    # Case 1 disturbance 0.02 sin 2t drives the cart: it moves, both ways, and stays small.
    assert 0.005 < np.max(x1) < 0.5 and np.min(x1) < -0.005
    assert np.max(np.abs(res["F_d"] - 0.02 * np.sin(2 * res["time"]))) < 1e-9


def test_model_exchange_agrees_with_co_simulation(fmus):
    kw = dict(output=["x1", "x2", "x3", "x4"], stop_time=50.0, output_interval=0.1, relative_tolerance=1e-10)
    cs = simulate_fmu(fmus["plant"], fmi_type="CoSimulation", **kw)
    me = simulate_fmu(fmus["plant"], fmi_type="ModelExchange", **kw)
    assert len(cs) == len(me)
    worst = {n: float(np.max(np.abs(cs[n] - me[n]))) for n in kw["output"]}
    print(f"max |CS - ME| at rtol 1e-10: {worst}")
    for n, w in worst.items():
        assert w < 5e-8, (n, w)  # measured 1.0e-8 (x2): CVode at rtol 1e-10 against the FMU's integrator


def test_controller_alone_with_held_inputs(fmus):
    res = simulate_fmu(fmus["ctrl"], output=["u", "e_p", "F_d_hat"], stop_time=10.0)
    # Plant at rest, r = 0.5: e_p = -r at t = 0 and the controller pushes u positive.
    assert abs(res["e_p"][0] + 0.5) < 1e-12
    assert res["u"][len(res) // 2] > 0


def test_controller_model_exchange_agrees_with_co_simulation(fmus):
    kw = dict(output=["u", "e_p"], stop_time=10.0, output_interval=0.1, relative_tolerance=1e-10)
    cs = simulate_fmu(fmus["ctrl"], fmi_type="CoSimulation", **kw)
    me = simulate_fmu(fmus["ctrl"], fmi_type="ModelExchange", **kw)
    for n in kw["output"]:
        assert np.max(np.abs(cs[n] - me[n])) < 1e-5, n

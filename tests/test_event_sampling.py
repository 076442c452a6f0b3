"""A sampled controller (sample_period > 0) whose importer handles events takes sample k in
the Event Mode entered at or after t_k, from the inputs set there (FMI 3.0 section 2.3.5;
fmi3UpdateDiscreteStates commits it): FMI 3.0 Co-Simulation with eventModeUsed and Model
Exchange of both versions. Checked against the sampled-data loop written in tests
(test_rig.sampled_reference, scipy) through fmpy's own Event Mode simulation, and call by
call against the FMI 2.0 FMU fed the same samples."""

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from conftest import DIST
from test_rig import sampled_reference

T_S = 0.05
CTRL2, CTRL3 = DIST / "tora_ctrl.fmu", DIST / "fmi3" / "tora_ctrl.fmu"
X = ["x1", "x2", "x3", "x4"]


def measurement(t):
    return [0.1 * np.sin(1.3 * t), 0.13 * np.cos(1.3 * t), 0.5 * (1 - np.exp(-t)), 0.5 * np.exp(-t)]


def _slave(path, tmp_path, tag):
    md = read_model_description(str(path))
    d = extract(str(path), str(tmp_path / tag))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    if md.fmiVersion == "3.0":
        f = FMU3Slave(guid=md.instantiationToken, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=tag)
    else:
        f = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=tag)
    return f, vr


class Fmi2Samples:
    """The FMI 2.0 controller, samples as FMI 2.0 takes them: set x(t_k), read u at once."""

    def __init__(self, tmp_path):
        self.f, self.vr = _slave(CTRL2, tmp_path, "fmi2")
        self.f.instantiate()
        self.f.setupExperiment(tolerance=1e-10, startTime=0.0)
        self.f.enterInitializationMode()
        self.f.setReal([self.vr["sample_period"]], [T_S])
        self.f.exitInitializationMode()

    def sample(self, k, x):
        self.f.setReal([self.vr[n] for n in X], list(x))
        u = self.f.getReal([self.vr["u"]])[0]
        self.f.doStep(k * T_S, T_S)
        return u


def test_cs_event_mode_takes_the_sample_in_event_mode_from_the_inputs_set_there(tmp_path):
    """The importer steps to t_k, records in Step Mode (the held sample k-1), enters Event
    Mode, sets x(t_k) and updates: u is sample k of those inputs, the FMI 2.0 FMU's u fed
    the same samples, bitwise. An event iteration (x set again, update again) computes
    sample k anew from the inputs set last."""
    f, vr = _slave(CTRL3, tmp_path, "fmi3")
    f.instantiate(eventModeUsed=True)
    f.enterInitializationMode(tolerance=1e-10, startTime=0.0)
    f.setFloat64([vr["sample_period"]], [T_S])
    f.exitInitializationMode()  # Event Mode (eventModeUsed)
    xin, u_ref = [vr[n] for n in X], [vr["u"]]
    two = Fmi2Samples(tmp_path)
    iterate_at, other = 7, lambda x: [v + 0.05 for v in x]
    n_diff, prev, us = 0, None, []
    for k in range(40):
        t = k * T_S
        if k > 0:
            need, _, _, _ = f.doStep(t - T_S, T_S)
            assert need, f"the step to the sample instant t_{k} did not ask for Event Mode"
            held = f.getFloat64(u_ref)[0]  # Step Mode at t_k: still sample k-1
            assert held == prev, (k, held, prev)
            f.enterEventMode()
        f.setFloat64(xin, measurement(t))
        *_, defined, t_next = f.updateDiscreteStates()
        assert defined and abs(t_next - (k + 1) * T_S) < 1e-12, (k, defined, t_next)
        x_k = measurement(t)
        if k == iterate_at:
            # Event iteration: new inputs in the same Event Mode, updated again.
            x_k = other(x_k)
            f.setFloat64(xin, x_k)
            f.updateDiscreteStates()
        u = f.getFloat64(u_ref)[0]
        f.enterStepMode()
        u2 = two.sample(k, x_k)
        assert u == u2, (k, u, u2)
        n_diff += prev is not None and u != prev
        prev = u
        us.append(u)
    assert n_diff >= 35, n_diff
    # A step that ends between samples asks for nothing; the one that reaches t_k does.
    t = 40 * T_S
    need, *_ = f.doStep(t - T_S, T_S / 2)
    assert not need
    need, *_ = f.doStep(t - T_S / 2, T_S / 2)
    assert need
    # Without the iteration the sample at iterate_at is another one: the iteration mattered.
    g = Fmi2Samples(tmp_path / "plain")
    plain = [g.sample(k, measurement(k * T_S)) for k in range(iterate_at + 1)]
    assert plain[:iterate_at] == us[:iterate_at]
    assert abs(plain[-1] - us[iterate_at]) > 1e-3, (plain[-1], us[iterate_at])
    for s in (f, two.f, g.f):
        s.terminate()
        s.freeInstance()


def _reference_inputs(stop):
    """The plant's states at the samples of the sampled-data loop (scipy), as an fmpy input
    signal that steps at each t_k (two rows per instant: before and after) and holds
    in between; the reference u_k."""
    ref = sampled_reference(stop, T_S, states=True)
    t, u, xs = ref[:, 0], ref[:, 1], ref[:, 2:6]
    rows = []
    for k in range(len(t)):
        if k > 0:
            rows.append((t[k], *xs[k - 1]))
        rows.append((t[k], *xs[k]))
    rows.append((stop, *xs[-1]))
    sig = np.array(rows, dtype=[("time", float)] + [(n, float) for n in X])
    return sig, t, u


@pytest.mark.parametrize("fmi_type,path", [("CoSimulation", CTRL3), ("ModelExchange", CTRL3),
                                           ("ModelExchange", CTRL2)], ids=["fmi3-cs", "fmi3-me", "fmi2-me"])
def test_fmpy_event_mode_simulation_is_the_sampled_data_loop(fmi_type, path):
    """fmpy.simulate_fmu with Event Mode (FMI 3.0 CS, use_event_mode) or Model Exchange,
    the controller fed the reference loop's x(t_k) as inputs that step at t_k: the u it
    records at each sample, after the event, is the reference's u_k."""
    stop = 4.0
    sig, t_k, u_k = _reference_inputs(stop)
    res = simulate_fmu(str(path), fmi_type=fmi_type, use_event_mode=True, stop_time=stop, output_interval=T_S,
                       start_values={"sample_period": T_S}, input=sig, output=["u"], relative_tolerance=1e-10)
    tt, u = res["time"], res["u"]
    got = []
    for tk in t_k:
        at = np.flatnonzero(np.abs(tt - tk) < 1e-9)
        assert len(at) > 0, tk
        got.append(u[at[-1]])  # the last row at t_k: after the event
    d = np.max(np.abs(np.array(got) - u_k))
    print(f"{fmi_type} {path.parent.name}: max |u - u_ref| at {len(t_k)} samples {d:.2e}")
    # Measured 2.4e-11 (CS: the FMU's own integrator at 1e-10) and 4.9e-8 (ME: fmpy's CVode).
    assert d < (1e-10 if fmi_type == "CoSimulation" else 2e-7)


def test_a_step_over_a_sample_instant_with_event_mode_warns_naming_the_rule(tmp_path):
    """With eventModeUsed the importer should end its steps at nextEventTime: a step that
    passes sample instants takes them inside the step with the inputs held from its start
    (the FMI 2.0 rule), and says so with a warning that names the sample and the rule; a
    step that ends at the instant does not warn."""
    f, vr = _slave(CTRL3, tmp_path, "over")
    log = []
    f.instantiate(eventModeUsed=True, loggingOn=True,
                  logMessage=lambda _e, status, _c, m: log.append((status, m.decode())))
    f.enterInitializationMode(tolerance=1e-10, startTime=0.0)
    f.setFloat64([vr["sample_period"]], [T_S])
    f.exitInitializationMode()
    f.setFloat64([vr[n] for n in X], measurement(0.0))
    f.updateDiscreteStates()
    f.enterStepMode()
    log.clear()
    f.doStep(0.0, T_S)  # ends at sample 1: no warning
    assert not [m for s, m in log if s == 1], log
    f.doStep(T_S, 2.5 * T_S)  # passes sample 2 (0.1) and sample 3 (0.15)
    warned = [m for s, m in log if s == 1]
    assert any("sample 2 at t = 0.1 lies inside the step" in m and "with eventModeUsed, end the step at "
               "nextEventTime" in m and "FMI 3.0 section 2.3.5" in m for m in warned), log
    f.terminate()
    f.freeInstance()

"""The FMI 3.0 FMUs (dist/fmi3/, written by `cargo xtask dist`) through fmpy: validation,
fmpy.simulate_fmu in both interfaces, the closed loop with the controller's feedthrough
through Event Mode, call sequences, arrays, FMU state and derivatives.

The FMI 3.0 FMUs run the same core as the FMI 2.0 ones, which the rest of the suite
checks against independent solutions; here each FMI 3.0 result is compared with the FMI
2.0 FMU under the equivalent FMI 2.0 call sequence, plus closed forms where one exists."""

import ctypes
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Model, FMU3Slave
from fmpy.validation import validate_fmu

from conftest import DIST, FMUS
from tora import cosim, cosim3

FMUS3 = {k: DIST / "fmi3" / p.relative_to(DIST) for k, p in FMUS.items()}


@pytest.fixture(scope="session")
def fmus3():
    for p in FMUS3.values():
        if not p.exists():
            pytest.fail(f"{p} is missing: run `cargo xtask dist` first (scripts/test.sh does)")
    return {k: str(p) for k, p in FMUS3.items()}


@pytest.mark.parametrize("ident", list(FMUS3))
def test_fmi3_fmu_validates_and_ships_both_platforms(fmus3, ident):
    path = fmus3[ident]
    assert validate_fmu(path) == []
    md = read_model_description(path)
    assert md.fmiVersion == "3.0"
    assert md.coSimulation.hasEventMode and md.modelExchange is not None
    names = zipfile.ZipFile(path).namelist()
    for b in (f"binaries/x86_64-linux/{ident}.so", f"binaries/x86_64-windows/{ident}.dll",
              "documentation/index.html"):
        assert b in names, names


def test_fmi3_ssp_validates_and_holds_the_fmi3_fmus(fmus3):
    """dist/fmi3/tora_loop.ssp: SSP 1.0 (fmpy's reader validates it against the schema),
    the FMI 3.0 FMUs as resources, byte for byte those of dist/fmi3/. (fmpy's SSP
    simulation imports FMI 2.0 only.)"""
    from fmpy.ssp.ssd import read_ssd

    ssp = DIST / "fmi3" / "tora_loop.ssp"
    assert [e.name for e in read_ssd(str(ssp)).system.elements] == ["plant", "ctrl"]
    with zipfile.ZipFile(ssp) as z:
        for ident in ("tora_plant", "tora_ctrl"):
            assert z.read(f"resources/{ident}.fmu") == open(fmus3[ident], "rb").read()


@pytest.mark.parametrize("ident", ["tora_plant", "tora_ctrl"])
def test_fmi3_simulate_equals_fmi2_in_both_interfaces(fmus3, all_fmus, ident):
    """fmpy.simulate_fmu of the FMI 3.0 FMU, CS with and without Event Mode and ME, gives
    the FMI 2.0 FMU's result (same core, same solver calls)."""
    kw = dict(stop_time=5.0, output_interval=0.01)
    for ft, em in (("CoSimulation", False), ("CoSimulation", True), ("ModelExchange", False)):
        r3 = simulate_fmu(fmus3[ident], fmi_type=ft, use_event_mode=em, **kw)
        r2 = simulate_fmu(all_fmus[ident], fmi_type=ft, **kw)
        for name in r2.dtype.names:
            base, _, k = name.partition("[")
            # An FMI 2.0 element x_s[k] is column k of the FMI 3.0 array x_s.
            a = r3[name] if name in r3.dtype.names else r3[base][:, int(k.rstrip("]")) - 1]
            a, b = np.asarray(a, dtype=float), np.asarray(r2[name], dtype=float)
            assert np.all(np.isfinite(a)), (ft, name)
            if ft == "CoSimulation":
                assert np.array_equal(a, b), (ft, em, name, np.max(np.abs(a - b)))
            else:
                # fmpy's ME solver may step differently per version; same model, same tolerance.
                assert np.max(np.abs(a - b)) <= 1e-6 * max(1.0, np.max(np.abs(b))), (name, np.max(np.abs(a - b)))


def _call_sequence_is_conformant(calls):
    """FMI 3.0 section 4.2.1: in Step Mode no fmi3Get* after an fmi3Set* without fmi3DoStep;
    Event Mode allows it. Returns the first violation's index, or None."""
    mode, set_since_step = "init", False
    for i, c in enumerate(calls):
        if c in ("fmi3ExitInitializationMode", "fmi3EnterEventMode"):
            mode, set_since_step = "event", False
        elif c == "fmi3EnterStepMode":
            mode = "step"
        elif c == "fmi3DoStep":
            set_since_step = False
        elif c.startswith("fmi3Set") and mode == "step":
            set_since_step = True
        elif c.startswith("fmi3Get") and mode == "step" and set_since_step:
            return i
    return None


@pytest.mark.parametrize("case", [1, 2])
def test_event_mode_loop_uses_the_feedthrough_legally_and_tracks(fmus3, all_fmus, case):
    """The FMI 3.0 loop with Event Mode is the Gauss-Seidel loop with feedthrough
    (bitwise the FMI 2.0 loop that reads u right after setting the controller's inputs),
    by a call sequence FMI 3.0 allows; y approaches r."""
    pp, cp = cosim.paper_case(case)
    kw = dict(stop=60.0, step=0.01)
    r3 = cosim3.run_loop(fmus3["tora_plant"], fmus3["tora_ctrl"], plant_params=pp, ctrl_params=cp, **kw)
    r2 = cosim.run_loop(all_fmus["tora_plant"], all_fmus["tora_ctrl"], plant_params=pp, ctrl_params=cp,
                        order="feedthrough", **kw)
    for name in ("y", "u", "x1", "x4"):
        assert np.array_equal(r3[name], r2[name]), (name, np.max(np.abs(r3[name] - r2[name])))
    for label, calls in r3["calls"].items():
        assert _call_sequence_is_conformant(calls) is None, (label, calls[:40])
    assert "fmi3EnterEventMode" in r3["calls"]["ctrl"]
    err = np.abs(r3["y"] - r3["r"])
    assert err[-1] < 0.2 * err[: len(err) // 10].max(), (err[-1], err[: len(err) // 10].max())
    assert r3["warnings"] == []


def test_without_event_mode_the_loop_is_jacobi(fmus3, all_fmus):
    """Without Event Mode a conformant master reads u before setting the inputs: u lags
    one step, bitwise the FMI 2.0 Jacobi loop."""
    pp, cp = cosim.paper_case(1)
    kw = dict(stop=20.0, step=0.01, plant_params=pp, ctrl_params=cp)
    r3 = cosim3.run_loop(fmus3["tora_plant"], fmus3["tora_ctrl"], event_mode=False, **kw)
    r2 = cosim.run_loop(all_fmus["tora_plant"], all_fmus["tora_ctrl"], order="jacobi", **kw)
    assert np.array_equal(r3["y"], r2["y"])
    assert "fmi3EnterEventMode" not in r3["calls"]["ctrl"]
    assert _call_sequence_is_conformant(r3["calls"]["ctrl"]) is None


def test_the_conformance_check_catches_a_get_after_set_in_step_mode():
    bad = ["fmi3ExitInitializationMode", "fmi3EnterStepMode", "fmi3SetFloat64", "fmi3GetFloat64"]
    assert _call_sequence_is_conformant(bad) == 3
    ok = ["fmi3ExitInitializationMode", "fmi3SetFloat64", "fmi3GetFloat64", "fmi3EnterStepMode"]
    assert _call_sequence_is_conformant(ok) is None


class _Fmu3:
    """A raw FMI 3.0 instance with a log, for the misuse and derivative checks."""

    def __init__(self, path, tmp_path, kind="cs", event_mode=False):
        self.md = read_model_description(path)
        d = extract(path, str(tmp_path / kind))
        cls = FMU3Slave if kind == "cs" else FMU3Model
        self.fmu = cls(guid=self.md.instantiationToken, unzipDirectory=d,
                       modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=kind)
        self.log = []

        def log(_env, status, category, message):
            self.log.append((status, message.decode()))

        if kind == "cs":
            self.fmu.instantiate(loggingOn=True, eventModeUsed=event_mode, logMessage=log)
        else:
            self.fmu.instantiate(loggingOn=True, logMessage=log)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}

    def status(self, fn, *args):
        """The fmi3Status of a raw call (fmpy raises on errors; the test wants the code)."""
        return fn(self.fmu.component, *args)


def _raw(f, name):
    """fmpy's ctypes function without its status check."""
    fn = getattr(f.fmu.dll, name)
    fn.restype = ctypes.c_int
    return fn


def test_event_mode_without_event_mode_used_is_refused_and_named(fmus3, tmp_path):
    f = _Fmu3(fmus3["tora_ctrl"], tmp_path)
    f.fmu.enterInitializationMode()
    f.fmu.exitInitializationMode()
    s = _raw(f, "fmi3EnterEventMode")(f.fmu.component)
    assert s == 3, s  # fmi3Error
    assert any("eventModeUsed" in m for _, m in f.log), f.log
    # fmi3Error leads to Terminated (FMI 3.0 section 2.3.1): a step is now refused, a get is not.
    assert _raw(f, "fmi3DoStep")(f.fmu.component, ctypes.c_double(0.0), ctypes.c_double(0.01), True,
                                 *(ctypes.byref(ctypes.c_bool()) for _ in range(3)),
                                 ctypes.byref(ctypes.c_double())) == 3
    assert f.fmu.getFloat64([f.vr["u"]]) is not None
    f.fmu.freeInstance()


def test_arrays_count_their_elements(fmus3, tmp_path):
    f = _Fmu3(fmus3["tora_plant"], tmp_path)
    x0 = f.vr["x0"]
    f.fmu.setFloat64([x0], [0.1, 0.0, 0.2, 0.0])
    f.fmu.enterInitializationMode()
    assert f.fmu.getFloat64([x0], 4) == [0.1, 0.0, 0.2, 0.0]
    # The states start at x0 (x1 and x3 are scalars), time is value reference 0.
    assert f.fmu.getFloat64([f.vr["x1"], f.vr["x3"], 0]) == [0.1, 0.2, 0.0]
    get = _raw(f, "fmi3GetFloat64")
    vrs = (ctypes.c_uint32 * 1)(x0)
    out = (ctypes.c_double * 3)()
    assert get(f.fmu.component, vrs, 1, out, 3) == 3  # nValues 3 for 4 elements
    assert any("nValues = 3" in m and "4 values" in m for _, m in f.log), f.log
    f.fmu.freeInstance()


def test_fmu_state_rolls_back_and_serializes(fmus3, tmp_path):
    f = _Fmu3(fmus3["tora_plant"], tmp_path)
    f.fmu.enterInitializationMode()
    f.fmu.exitInitializationMode()
    f.fmu.setFloat64([f.vr["u"]], [0.3])
    f.fmu.doStep(0.0, 0.5)
    s = f.fmu.getFMUState()
    blob = f.fmu.serializeFMUState(s)
    f.fmu.doStep(0.5, 0.5)
    after = f.fmu.getFloat64([f.vr["x1"], f.vr["x4"]])
    f.fmu.setFMUState(f.fmu.deserializeFMUState(blob))
    f.fmu.doStep(0.5, 0.5)
    assert f.fmu.getFloat64([f.vr["x1"], f.vr["x4"]]) == after
    f.fmu.freeFMUState(s)
    f.fmu.freeInstance()


def test_directional_and_adjoint_derivatives_in_model_exchange(fmus3, tmp_path):
    """d(der(x))/dx and d(der(x))/du against central differences of the derivatives; the
    adjoint equals the transposed Jacobian times the seed."""
    f = _Fmu3(fmus3["tora_plant"], tmp_path, kind="me")
    m = f.fmu
    m.enterInitializationMode()
    m.exitInitializationMode()
    m.enterContinuousTimeMode()
    n = ctypes.c_size_t()
    assert _raw(f, "fmi3GetNumberOfContinuousStates")(m.component, ctypes.byref(n)) == 0
    nx = n.value
    assert nx == 4 + 17
    x = np.array([0.1, -0.2, 0.3, 0.05] + [0.0] * (nx - 4))
    x[5], x[6] = 0.4, -0.1  # exosystem states of frequency 1
    arr = ctypes.c_double * nx
    m.setContinuousStates(arr(*x), nx)
    knowns = [f.vr["x1"], f.vr["x2"], f.vr["x3"], f.vr["x4"], f.vr["u"]]
    unknowns = [f.vr["der(x1)"], f.vr["der(x2)"], f.vr["der(x3)"], f.vr["der(x4)"]]
    J = np.zeros((4, 5))
    for j in range(5):
        seed = [0.0] * 5
        seed[j] = 1.0
        J[:, j] = m.getDirectionalDerivative(unknowns, knowns, seed)
    h = 1e-6
    for j in range(5):
        col = []
        for sgn in (1, -1):
            xs, u = x.copy(), 0.0
            if j < 4:
                xs[j] += sgn * h
            else:
                u = sgn * h
            m.setFloat64([f.vr["u"]], [u])
            m.setContinuousStates(arr(*xs), nx)
            dx = arr()
            m.getContinuousStateDerivatives(dx, nx)
            col.append(np.array(dx[:4]))
        fd = (col[0] - col[1]) / (2 * h)
        assert np.allclose(J[:, j], fd, rtol=1e-6, atol=1e-7), (j, J[:, j], fd)
    m.setFloat64([f.vr["u"]], [0.0])
    m.setContinuousStates(arr(*x), nx)
    v = [0.3, -1.0, 2.0, 0.5]
    adj = m.getAdjointDerivative(unknowns, knowns, v, nSensitivity=len(knowns))
    assert np.allclose(adj, J.T @ np.array(v), rtol=1e-13, atol=1e-14), (adj, J.T @ v)
    m.freeInstance()


def test_intermediate_update_gives_the_accuracy_of_fmi2_input_derivatives(fmus3, all_fmus, mono):
    """FMI 3.0 Intermediate Update: each FMU calls the master back at every evaluation
    time and the master sets the inputs' first-order Taylor polynomial there. Case 1 over
    30 time units at h = 0.01 against the monolithic loop: at least 80x the accuracy of held
    inputs, and the FMI 2.0 loop with input derivatives both ways to rounding."""
    pp, cp = cosim.paper_case(1)
    h, stop = 0.01, 30.0
    m = mono(1, stop, h)
    kw = dict(stop=stop, step=h, plant_params=pp, ctrl_params=cp)
    held = cosim3.run_loop(fmus3["tora_plant"], fmus3["tora_ctrl"], **kw)
    iu = cosim3.run_loop(fmus3["tora_plant"], fmus3["tora_ctrl"], intermediate=True, **kw)
    d2 = cosim.run_loop(all_fmus["tora_plant"], all_fmus["tora_ctrl"], order="feedthrough", derivatives=True, **kw)
    e_held, e_iu = (float(np.max(np.abs(r["y"] - m["x3"]))) for r in (held, iu))
    print(f"h = {h}: max |y - y_mono| held {e_held:.3e}, intermediate update {e_iu:.3e}, gain {e_held / e_iu:.0f}")
    assert np.all(np.isfinite(iu["y"])) and e_iu > 0
    assert e_held / e_iu >= 80  # measured 158
    d_iu = float(np.max(np.abs(iu["y"] - d2["y"])))
    print(f"max |FMI 3.0 intermediate update - FMI 2.0 derivatives both ways| = {d_iu:.2e}")
    assert d_iu <= 1e-15  # measured 1.1e-16: the same scheme, rounded in another order
    for label, calls in iu["calls"].items():
        assert _call_sequence_is_conformant(calls) is None, label
    assert iu["warnings"] == []


@pytest.mark.parametrize("kind", ["cs", "me"])
def test_initialization_mode_differentiates_with_respect_to_exact_parameters(fmus3, all_fmus, tmp_path, kind):
    """In Initialization Mode the knowns are the inputs and the exact parameters (as FMI 2.0's
    InitialUnknowns): d x1(t0) / d x0[1] = 1 and d der(x2) / d eps = sin(x3(t0)) (der(x2) =
    -x1 + eps sin(x3) + F_d), the FMI 2.0 build's answers bitwise, and the instance goes on."""
    f = _Fmu3(fmus3["tora_plant"], tmp_path, kind=kind)
    x0 = [0.1, 0.0, 0.2, 0.0]
    f.fmu.setFloat64([f.vr["x0"]], x0)
    f.fmu.enterInitializationMode()
    dx1 = f.fmu.getDirectionalDerivative([f.vr["x1"]], [f.vr["x0"]], [1.0, 0.0, 0.0, 0.0])
    ddx2 = f.fmu.getDirectionalDerivative([f.vr["der(x2)"]], [f.vr["eps"]], [1.0])
    print(f"{kind}: d x1/d x0[1] = {dx1[0]!r}, d der(x2)/d eps - sin(0.2) = {ddx2[0] - np.sin(0.2):.2e}")
    assert abs(dx1[0] - 1.0) < 1e-9 and abs(ddx2[0] - np.sin(0.2)) < 1e-9, (dx1, ddx2, f.log)
    f.fmu.exitInitializationMode()
    f.fmu.terminate()
    f.fmu.freeInstance()
    # The FMI 2.0 build, the same calls.
    from fmpy.fmi2 import FMU2Model, FMU2Slave

    md2 = read_model_description(all_fmus["tora_plant"])
    d2 = extract(all_fmus["tora_plant"], str(tmp_path / f"fmi2{kind}"))
    cls = FMU2Slave if kind == "cs" else FMU2Model
    g = cls(guid=md2.guid, unzipDirectory=d2, modelIdentifier=md2.coSimulation.modelIdentifier, instanceName="two")
    g.instantiate()
    vr2 = {v.name: v.valueReference for v in md2.modelVariables}
    g.setReal([vr2[f"x0[{i + 1}]"] for i in range(4)], x0)
    g.setupExperiment(startTime=0.0)
    g.enterInitializationMode()
    assert g.getDirectionalDerivative([vr2["x1"]], [vr2["x0[1]"]], [1.0]) == dx1
    assert g.getDirectionalDerivative([vr2["der(x2)"]], [vr2["eps"]], [1.0]) == ddx2
    g.freeInstance()

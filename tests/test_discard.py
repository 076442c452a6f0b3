"""A step that cannot complete: FMI 3.0 leaves the FMU as it was before the call (section
2.2.4), so a retry with a smaller step works; FMI 2.0 stays where the step got to
(fmi2LastSuccessfulTime, section 4.2.3); one call does bounded work on every FMU, and the
message gives its numbers readably."""

import ctypes
import re

from fmpy import extract, read_model_description
from fmpy import calloc, free
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2Discard)
from fmpy.fmi3 import FMU3Slave

from conftest import DIST

DISCARD = 2


def _open(path, tmp_path, tag):
    md = read_model_description(str(path))
    d = extract(str(path), str(tmp_path / tag))
    log = []
    if md.fmiVersion == "3.0":
        f = FMU3Slave(guid=md.instantiationToken, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=tag)
        f.instantiate(loggingOn=True, logMessage=lambda _e, _s, _c, m: log.append(m.decode()))
        f.enterInitializationMode()
        f.exitInitializationMode()
    else:
        f = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=tag)
        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(lambda _c, _i, _s, _cat, m: log.append(m.decode()))
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        # No fmpy logger proxy (it keeps one global callback, which would outlive this
        # test): the FMUs pass each message as the format string itself.
        f._test_callbacks = cb
        f.instantiate(loggingOn=True, callbacks=cb)
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        f.exitInitializationMode()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return f, vr, log


def _do_step3(f, t, h):
    """fmi3DoStep without fmpy's status check: (status, lastSuccessfulTime)."""
    fn = f.dll.fmi3DoStep
    fn.restype = ctypes.c_int
    last = ctypes.c_double()
    flags = [ctypes.c_bool() for _ in range(3)]
    s = fn(f.component, ctypes.c_double(t), ctypes.c_double(h), True, *(ctypes.byref(b) for b in flags),
           ctypes.byref(last))
    return s, last.value


STATES = ["q", "q_dot", "theta", "theta_dot"]


def test_fmi3_discard_leaves_the_fmu_as_before_and_a_smaller_step_works(tmp_path):
    path = DIST / "fmi3" / "rtac_plant.fmu"
    f, vr, log = _open(path, tmp_path, "a")
    sv = [vr[n] for n in STATES]
    f.setFloat64([vr["N"]], [50.0])
    f.doStep(0.0, 0.5)
    before = f.getFloat64(sv)
    s, last = _do_step3(f, 0.5, 100.0)
    assert s == DISCARD, (s, log)
    assert 0.5 < last < 100.5, last
    assert f.getFloat64(sv) == before
    assert any("the FMU is as before the call, at t = 0.5" in m for m in log), log
    # The retry from 0.5 with a smaller step is the step of an instance that never failed.
    s2, last2 = _do_step3(f, 0.5, 0.01)
    assert (s2, last2) == (0, 0.51), (s2, last2, log[-3:])
    g, _, _ = _open(path, tmp_path, "b")
    g.setFloat64([vr["N"]], [50.0])
    g.doStep(0.0, 0.5)
    g.doStep(0.5, 0.01)
    assert f.getFloat64(sv) == g.getFloat64(sv)
    for x in (f, g):
        x.terminate()
        x.freeInstance()


def test_fmi2_discard_stays_at_the_last_successful_time(tmp_path):
    """FMI 2.0 (4.2.3): after fmi2Discard the slave is Step Failed at
    fmi2LastSuccessfulTime: its outputs there are readable, a further step is refused, and
    a master that saved an FMU state before the step restores it and retries with a smaller
    one (README names the choice)."""
    f, vr, log = _open(DIST / "rtac_plant.fmu", tmp_path, "c")
    sv = [vr[n] for n in STATES]
    f.setReal([vr["N"]], [50.0])
    f.doStep(0.0, 0.5)
    saved = f.getFMUstate()
    fn = f.dll.fmi2DoStep
    fn.restype = ctypes.c_int
    assert fn(f.component, ctypes.c_double(0.5), ctypes.c_double(100.0), 1) == fmi2Discard
    last = f.getRealStatus(2)  # fmi2LastSuccessfulTime
    assert 0.5 < last < 100.5, last
    assert all(abs(v) < 1e300 for v in f.getReal(sv))
    assert fn(f.component, ctypes.c_double(last), ctypes.c_double(1e-3), 1) == 3  # fmi2Error
    assert "not allowed in state StepFailed" in log[-1], log[-1]
    f.freeInstance()
    f, vr, log = _open(DIST / "rtac_plant.fmu", tmp_path, "d")
    f.setReal([vr["N"]], [50.0])
    f.doStep(0.0, 0.5)
    saved = f.getFMUstate()
    assert fn(f.component, ctypes.c_double(0.5), ctypes.c_double(100.0), 1) == fmi2Discard
    f.setFMUstate(saved)
    assert fn(f.component, ctypes.c_double(0.5), ctypes.c_double(0.01), 1) == 0, log[-2:]
    g, _, _ = _open(DIST / "rtac_plant.fmu", tmp_path, "e")
    g.setReal([vr["N"]], [50.0])
    g.doStep(0.0, 0.5)
    g.doStep(0.5, 0.01)
    assert f.getReal(sv) == g.getReal(sv)
    f.freeFMUstate(saved)
    for x in (f, g):
        x.freeInstance()


def test_one_call_does_bounded_work_and_its_message_is_readable(tmp_path, any_fmu):
    """fmi2DoStep(t, 1e300) after a few ordinary steps: Discard at once (bounded work:
    at most ode::MAX_STEPS_PER_CALL internal steps), the time it reached in a
    readable form (no run of 20 digits)."""
    f, vr, log = _open(any_fmu, tmp_path, "w")
    fn = f.dll.fmi2DoStep
    fn.restype = ctypes.c_int
    t = 0.0
    for _ in range(3):
        f.doStep(t, 0.01)
        t += 0.01
    s = fn(f.component, ctypes.c_double(t), ctypes.c_double(1e300), 1)
    assert s == fmi2Discard, (s, log[-3:])
    assert any("fmi2DoStep: the step from" in m for m in log), log[-3:]
    assert not any(re.search(r"\d{20}", m) for m in log), log[-3:]
    f.freeInstance()

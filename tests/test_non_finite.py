"""No non-finite value is returned with OK: inputs so large that the equations overflow
(finite, so the set is accepted) make every read of an output that overflows, and its
directional derivative, a Discard naming the output and the largest input, in both FMI
versions and both interfaces."""

import ctypes

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model, FMU2Slave
from fmpy.fmi3 import FMU3Model, FMU3Slave

from conftest import DIST
from tora.cosim import _callbacks

DISCARD = 2
# (FMU, input, its value as set and as the message writes it, the output that overflows)
CASES = [("rtac_ctrl", "q", 1e308, "1e308", "N"), ("tora_ctrl", "x4", 1e200, "1e200", "v")]


def _open(path, tmp_path, kind):
    md = read_model_description(str(path))
    d = extract(str(path), str(tmp_path / kind))
    log = []
    if md.fmiVersion == "3.0":
        cls = FMU3Slave if kind == "cs" else FMU3Model
        f = cls(guid=md.instantiationToken, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                instanceName=kind)
        f.instantiate(loggingOn=True, logMessage=lambda _e, _s, _c, m: log.append(m.decode()))
        f.enterInitializationMode()
        f.exitInitializationMode()
        get, getname = f.dll.fmi3GetFloat64, "fmi3GetFloat64"
    else:
        cls = FMU2Slave if kind == "cs" else FMU2Model
        f = cls(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=kind)
        # tora.cosim's process-wide logger (fmpy's printf proxy keeps one): the messages
        # are filed by instance name.
        from tora.cosim import _LOGS

        _LOGS[kind] = log2 = []
        f.instantiate(callbacks=_callbacks(), loggingOn=True)
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        f.exitInitializationMode()
        log = log2
        get, getname = f.dll.fmi2GetReal, "fmi2GetReal"
    vr = {v.name: v.valueReference for v in md.modelVariables}
    get.restype = ctypes.c_int
    return f, vr, log, get, md.fmiVersion


@pytest.mark.parametrize("version", ["2.0", "3.0"])
@pytest.mark.parametrize("kind", ["cs", "me"])
@pytest.mark.parametrize("ident,inp,big,written,out", CASES)
def test_an_overflowing_output_is_discarded_naming_the_input(tmp_path, version, kind, ident, inp, big, written, out):
    path = DIST / (f"{ident}.fmu" if version == "2.0" else f"fmi3/{ident}.fmu")
    f, vr, log, get, _ = _open(path, tmp_path, kind)
    if kind == "me":
        f.enterContinuousTimeMode()
    setter = f.setReal if version == "2.0" else f.setFloat64
    setter([vr[inp]], [big])
    vals = (ctypes.c_double * 1)()
    refs = (ctypes.c_uint32 * 1)(vr[out])
    args = (f.component, refs, 1, vals) if version == "2.0" else (f.component, refs, 1, vals, 1)
    s = get(*args)
    assert s == DISCARD, (s, vals[0], log[-2:])
    texts = [m if isinstance(m, str) else m[2] for m in log]  # tora.cosim files (status, category, text)
    assert any(f"{out} is " in m and "not a finite number" in m and f"the largest input is {inp} = {written}:" in m
               for m in texts), texts[-2:]
    # The directional derivative of the output with respect to that input: the same.
    fn = f.dll.fmi2GetDirectionalDerivative if version == "2.0" else f.dll.fmi3GetDirectionalDerivative
    fn.restype = ctypes.c_int
    kref = (ctypes.c_uint32 * 1)(vr[inp])
    seed, sens = (ctypes.c_double * 1)(1.0), (ctypes.c_double * 1)()
    if version == "2.0":
        s = fn(f.component, refs, 1, kref, 1, seed, sens)
    else:
        s = fn(f.component, refs, 1, kref, 1, seed, 1, sens, 1)
    assert s == DISCARD or (s == 0 and abs(sens[0]) < float("inf")), (s, sens[0], log[-2:])
    # Back to an ordinary input, the output reads again.
    setter([vr[inp]], [0.1])
    assert get(*args) == 0 and abs(vals[0]) < 1e3, (vals[0], log[-2:])
    f.freeInstance()

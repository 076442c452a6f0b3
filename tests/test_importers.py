"""What real importers do to the FMUs: fmpy's CVode with the states' nominals,
tools that edit modelDescription.xml, and importers that pass odd resource locations."""

import re
import shutil
import zipfile

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from ctypes import byref, c_double

from fmpy.fmi2 import FMU2Model, FMU2Slave, defaultCallbacks, fmi2CoSimulation


def test_cvode_uses_the_nominals_and_keeps_the_disturbance_accurate(fmus):
    # fmpy's CVode takes atol = rtol x nominal; with nominal 1 for states of size 0.02 the
    # disturbance was 1.2e-5 off at rtol 1e-8 (item 6).
    res = simulate_fmu(fmus["plant"], fmi_type="ModelExchange", relative_tolerance=1e-8,
                       stop_time=100.0, output_interval=0.1, output=["F_d"])
    err = np.max(np.abs(res["F_d"] - 0.02 * np.sin(2.0 * res["time"])))
    print(f"ME CVode rtol 1e-8, 100 s: max |F_d - 0.02 sin 2t| = {err:.2e}")
    # What is left is CVode's own (BDF) global error over 32 periods.
    assert err < 4e-6, err
    # The nominals fmpy's CVode reads are the amplitudes.
    md = read_model_description(fmus["plant"])
    fmu = FMU2Model(guid=md.guid, unzipDirectory=extract(fmus["plant"]),
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="nom")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    n = md.numberOfContinuousStates
    nominals = (c_double * n)()
    fmu.getNominalsOfContinuousStates(nominals, n)
    fmu.terminate()
    fmu.freeInstance()
    assert list(nominals[:4]) == [1.0] * 4
    assert list(nominals[5:7]) == [0.02, 0.02]


def _edited_copy(src, dst, edit):
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "modelDescription.xml":
                data = edit(data.decode("utf-8")).encode("utf-8")
            zout.writestr(item, data)


def test_an_fmu_whose_model_description_a_tool_edited_still_simulates(fmus, tmp_path):
    # CRLF line ends, a new description, a changed start value and a renamed variable
    # (what fmutool -rename-from-csv does): same GUID, so the FMU must load (item 7).
    def edit(xml):
        xml = xml.replace('name="x1"', 'name="cart_position"')
        xml = xml.replace("cart position (normalised)", "renamed by a tool")
        xml, n = re.subn(r'(name="eps" valueReference="\d+" description=)"[^"]*"', r'\1"edited"', xml)
        assert n == 1
        return xml.replace("\n", "\r\n")

    dst = tmp_path / "edited_plant.fmu"
    _edited_copy(fmus["plant"], dst, edit)
    md = read_model_description(str(dst))
    assert "cart_position" in [v.name for v in md.modelVariables]
    for fmi_type in ("CoSimulation", "ModelExchange"):
        res = simulate_fmu(str(dst), fmi_type=fmi_type, stop_time=10.0, output=["cart_position", "F_d"])
        assert np.all(np.isfinite(res["cart_position"])), fmi_type
        assert np.max(np.abs(res["cart_position"])) > 1e-3, fmi_type


class FMU2OddResourceSlave(FMU2Slave):
    """An importer that passes a given fmuResourceLocation (None for NULL)."""

    def __init__(self, location, **kw):
        super().__init__(**kw)
        self.location = location

    def instantiate(self, visible=False, callbacks=None, loggingOn=False):
        self.callbacks = defaultCallbacks
        loc = None if self.location is None else self.location.encode("utf-8")
        self.component = self.fmi2Instantiate(self.instanceName.encode("utf-8"), fmi2CoSimulation,
                                              self.guid.encode("utf-8"), loc, byref(self.callbacks), 0, 0)
        if not self.component:
            raise RuntimeError(f"fmi2Instantiate returned NULL for fmuResourceLocation {self.location!r}")


def test_any_resource_location_gives_an_instance(fmus, tmp_path):
    # NULL, "", a plain path, a Windows path, another scheme (item 8): the FMUs need no
    # resources, so each gives a working instance.
    for name in ("plant", "ctrl"):
        unzipdir = extract(fmus[name], str(tmp_path / name))
        md = read_model_description(unzipdir)
        for loc in (None, "", f"{unzipdir}/resources", "C:\\fmus\\resources", "http://example.com/r/"):
            fmu = FMU2OddResourceSlave(loc, guid=md.guid, unzipDirectory=unzipdir,
                                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="odd")
            fmu.instantiate()
            fmu.setupExperiment(startTime=0.0)
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
            fmu.doStep(0.0, 0.1)
            fmu.terminate()
            fmu.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)

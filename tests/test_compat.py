"""The compatibility information `cargo xtask dist` writes in the FMI cross-check layout
(dist/compat/fmus/2.0/{cs,me}/{linux64,win64}/tora-fmu/<version>/<Model>/): fmpy's vendor
repository validator finds no problem, and fmpy reproduces every reference (Co-Simulation
and Model Exchange, this machine's linux64 binary) within the cross-check's tolerance."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.cross_check import validate_result
from fmpy.util import read_ref_opt_file

from conftest import DIST, FMUS

COMPAT = DIST / "compat"


def folders():
    return sorted(p for p in (COMPAT / "fmus" / "2.0").glob("*/*/tora-fmu/*/*") if p.is_dir())


def test_the_vendor_repository_validates():
    if not COMPAT.exists():
        pytest.fail(f"{COMPAT} is missing: run `cargo xtask dist` first (scripts/test.sh does)")
    out = subprocess.run([sys.executable, "-m", "fmpy.cross_check.validate_vendor_repo", str(COMPAT)],
                         capture_output=True, text=True, check=True).stdout
    print(out)
    assert "0 problems found" in out, out
    # Every FMU the packager builds, in both interfaces on both platforms.
    assert f"Validated {4 * len(FMUS)} FMUs" in out, out
    assert {p.name for p in folders()} == set(FMUS)


@pytest.mark.parametrize("fmi_type", ["cs", "me"])
@pytest.mark.parametrize("model", sorted(FMUS))
def test_fmpy_reproduces_each_reference(model, fmi_type):
    d = next(p for p in folders() if p.name == model and p.parts[-4] == "linux64" and p.parts[-5] == fmi_type)
    opt = read_ref_opt_file(str(d / f"{model}_ref.opt"))
    ref = np.genfromtxt(d / f"{model}_ref.csv", delimiter=",", names=True, deletechars="")
    inp = d / f"{model}_in.csv"
    inputs = np.genfromtxt(inp, delimiter=",", names=True, deletechars="") if inp.exists() else None
    res = simulate_fmu(str(d / f"{model}.fmu"), fmi_type="CoSimulation" if fmi_type == "cs" else "ModelExchange",
                       start_time=opt["StartTime"], stop_time=opt["StopTime"], output_interval=opt["StepSize"],
                       relative_tolerance=opt["RelTol"], input=inputs, output=list(ref.dtype.names[1:]))
    problem = validate_result(result=res, reference=ref, t_start=opt["StartTime"], t_stop=opt["StopTime"])
    assert problem is None, problem
    assert len(ref) == int(round((opt["StopTime"] - opt["StartTime"]) / opt["StepSize"])) + 1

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


def _ref_csv(model):
    d = next(p for p in folders() if p.name == model and p.parts[-4] == "linux64" and p.parts[-5] == "cs")
    return np.genfromtxt(d / f"{model}_ref.csv", delimiter=",", names=True)


def test_the_plant_and_controller_references_are_the_papers_equations_solved_here():
    """The references are written by the FMUs themselves (xtask runs each through its C ABI),
    so fmpy reproducing them checks the importer path only; here the numbers: tora_plant's
    with u = F_ext = 0 and tora_ctrl's with x = 0, r = 0.5 held (their _in.csv) against
    tora.reference's equations integrated by scipy (DOP853, rtol 1e-12)."""
    from scipy.integrate import solve_ivp
    from tora import reference as ref

    p = _ref_csv("tora_plant")
    s0 = np.zeros(6)
    s0[5] = ref.AMP  # w(0) = [0, 0.02]: F_d = 0.02 sin(2 t)

    def plant(_t, s):
        dx, dw = ref.plant(s[0:4], s[4:6], 0.0)
        return np.concatenate((dx, dw))

    sol = solve_ivp(plant, (0.0, p["time"][-1]), s0, method="DOP853", rtol=1e-12, atol=1e-14, t_eval=p["time"])
    dp = max(np.max(np.abs(p[f"x{i + 1}"] - sol.y[i])) for i in range(4))
    c = _ref_csv("tora_ctrl")
    x = np.zeros(4)

    def ctrl(_t, z):
        u, v_s = ref.law(x, z)
        dw_hat, dx4_hat, dxi, dxs = ref.dynamics(x, z, u, v_s)
        return np.concatenate((dw_hat, [dx4_hat], dxi, dxs))

    sol = solve_ivp(ctrl, (0.0, c["time"][-1]), np.zeros(10), method="DOP853", rtol=1e-12, atol=1e-14,
                    t_eval=c["time"])
    u_ref = np.array([ref.law(x, sol.y[:, k])[0] for k in range(sol.y.shape[1])])
    du = np.max(np.abs(c["u"] - u_ref))
    print(f"compat references vs scipy: tora_plant max |dx| {dp:.2e}, tora_ctrl max |du| {du:.2e}")
    # Measured 5.9e-14 and 1.3e-11 (the FMUs' tolerance is 1e-8; the plant's exosystem is exact).
    assert dp < 5e-13 and du < 1e-10

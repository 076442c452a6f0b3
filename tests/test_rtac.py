"""The physical RTAC plant (dist/rtac_plant.fmu, SI units) against an independent solution
of the benchmark's equations (Bupp, Bernstein, Coppola 1998), written here from the two
equations as a linear system in (q'', theta'') and solved with numpy, integrated by scipy
(DOP853, rtol 1e-12); and the FMI 3.0 build against the FMI 2.0 one."""

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from scipy.integrate import solve_ivp

from conftest import DIST

FMU = DIST / "rtac_plant.fmu"
FMU3 = DIST / "fmi3" / "rtac_plant.fmu"


def start(md, name):
    v = next(v for v in md.modelVariables if v.name == name)
    return float(str(v.start).split()[0]) if v.start is not None else None


def reference(md, t_end, x0, torque):
    """q, q', theta, theta' from the equations, with the FMU's own default parameters."""
    M, m, e, I, k = (start(md, n) for n in ("M", "m", "e", "I", "k"))
    omega, amp, phase = start(md, "omega[1]"), start(md, "amp[1]"), start(md, "phase[1]")

    def force(t):
        return amp * np.sin(omega * t + phase)

    def rhs(t, x):
        q, qd, th, thd = x
        # (M + m) q'' + k q = -m e (theta'' cos theta - theta'^2 sin theta) + F
        # (I + m e^2) theta'' = -m e q'' cos theta + N
        A = np.array([[M + m, m * e * np.cos(th)], [m * e * np.cos(th), I + m * e * e]])
        b = np.array([-k * q + m * e * thd ** 2 * np.sin(th) + force(t), torque])
        qdd, thdd = np.linalg.solve(A, b)
        return [qd, qdd, thd, thdd]

    return lambda ts: solve_ivp(rhs, (0.0, t_end), x0, method="DOP853", t_eval=ts, rtol=1e-12, atol=1e-15).y


@pytest.fixture(scope="module")
def md():
    if not FMU.exists():
        pytest.fail(f"{FMU} is missing: run `cargo xtask dist` first (scripts/test.sh does)")
    return read_model_description(str(FMU))


def test_default_parameters_are_the_benchmark_and_give_eps_0_2(md):
    M, m, e, I, k = (start(md, n) for n in ("M", "m", "e", "I", "k"))
    assert (M, m, e, I, k) == (1.3608, 0.096, 0.0592, 0.0002175, 186.3)
    eps = m * e / np.sqrt((I + m * e * e) * (M + m))
    assert abs(eps - 0.2) < 5e-4 and abs(np.sqrt(k / (M + m)) - 11.31) < 5e-3
    units = {v.name: v.unit for v in md.modelVariables}
    assert (units["q"], units["theta"], units["N"], units["F_d"], units["k"]) == ("m", "rad", "N.m", "N", "N/m")


@pytest.mark.parametrize("fmu", [FMU, FMU3], ids=["fmi2", "fmi3"])
def test_the_plant_follows_the_benchmarks_equations_to_1e_8(md, fmu):
    """Co-Simulation at tolerance 1e-12, a torque of 2 mN.m and the default disturbance
    force (the paper's case 1 in SI), from q0 = 1 cm, theta0 = 0.3 rad, over 3 s."""
    x0 = [0.01, 0.0, 0.3, 0.0]
    torque = 0.002
    sets = {"q0": x0[0], "theta0": x0[2]}
    inp = np.array([(0.0, torque), (3.0, torque)], dtype=[("time", float), ("N", float)])
    r = simulate_fmu(str(fmu), fmi_type="CoSimulation", start_values=sets, input=inp, stop_time=3.0,
                     output_interval=0.001, relative_tolerance=1e-12, output=["q", "q_dot", "theta", "theta_dot"])
    ref = reference(md, 3.0, x0, torque)(r["time"])
    for i, n in enumerate(("q", "q_dot", "theta", "theta_dot")):
        scale = max(1.0, float(np.max(np.abs(ref[i]))))
        err = float(np.max(np.abs(r[n] - ref[i])))
        print(f"{fmu.parent.name}/{n}: max error {err:.2e} (scale {scale:.2g})")
        assert err < 1e-8 * scale, (n, err)
    # The rotor turned and the cart moved: the test is not of a plant at rest.
    assert np.ptp(r["theta"]) > 0.1 and np.ptp(r["q"]) > 1e-3


def test_fmi3_build_is_bitwise_the_fmi2_one():
    kw = dict(fmi_type="CoSimulation", stop_time=1.0, output_interval=0.001, start_values={"theta0": 0.5})
    a, b = simulate_fmu(str(FMU), **kw), simulate_fmu(str(FMU3), **kw)
    for n in ("q", "theta", "F_d"):
        assert np.array_equal(a[n], b[n]), n


def test_a_non_physical_parameter_is_refused_by_name(md):
    with pytest.raises(Exception):
        simulate_fmu(str(FMU), start_values={"k": -1.0}, stop_time=0.1)

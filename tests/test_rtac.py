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


def reference(md, t_end, x0, torque, **params):
    """q, q', theta, theta' from the equations, with the FMU's own default parameters, or
    those of `params` (M, m, e, I, k, omega, amp, phase) where given."""
    names = ("M", "m", "e", "I", "k", "omega[1]", "amp[1]", "phase[1]")
    value = {n: params.get(n.split("[")[0], start(md, n)) for n in names}
    M, m, e, I, k, omega, amp, phase = (value[n] for n in names)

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


def test_the_plant_follows_the_equations_away_from_the_benchmarks_parameters(md):
    """Another rig: every physical parameter and the disturbance away from the defaults
    (a heavier cart, a lighter rotor further out, a softer spring, another frequency and
    phase), so that a parameter read in the wrong place or a term weighted by the wrong
    mass cannot hide behind the benchmark's values."""
    params = dict(M=2.3, m=0.15, e=0.09, I=3.1e-4, k=120.0, omega=5.5, amp=0.3, phase=0.4)
    defaults = {n: start(md, n) for n in ("M", "m", "e", "I", "k", "omega[1]", "amp[1]", "phase[1]")}
    assert all(params[n.split("[")[0]] != v for n, v in defaults.items()), defaults
    x0, torque = [-0.02, 0.05, -0.4, 0.3], -0.004
    sets = {"q0": x0[0], "q_dot0": x0[1], "theta0": x0[2], "theta_dot0": x0[3],
            **{n: v for n, v in params.items() if n not in ("omega", "amp", "phase")},
            "omega[1]": params["omega"], "amp[1]": params["amp"], "phase[1]": params["phase"]}
    inp = np.array([(0.0, torque), (3.0, torque)], dtype=[("time", float), ("N", float)])
    r = simulate_fmu(str(FMU), fmi_type="CoSimulation", start_values=sets, input=inp, stop_time=3.0,
                     output_interval=0.001, relative_tolerance=1e-12, output=["q", "q_dot", "theta", "theta_dot"])
    ref = reference(md, 3.0, x0, torque, **params)(r["time"])
    worst = 0.0
    for i, n in enumerate(("q", "q_dot", "theta", "theta_dot")):
        scale = max(1.0, float(np.max(np.abs(ref[i]))))
        err = float(np.max(np.abs(r[n] - ref[i])))
        print(f"away from the defaults, {n}: max error {err:.2e} (scale {scale:.2g})")
        worst = float(np.fmax(worst, err / scale)) if np.isfinite(err) else np.inf
    assert worst < 5e-12, worst  # measured 1.3e-12 (theta_dot) at the FMU's tolerance 1e-12
    # The same run with the defaults' equations is another trajectory.
    other = reference(md, 3.0, x0, torque)(r["time"])
    assert float(np.max(np.abs(other[2] - ref[2]))) > 1e-2


def test_fmi3_build_is_bitwise_the_fmi2_one():
    kw = dict(fmi_type="CoSimulation", stop_time=1.0, output_interval=0.001, start_values={"theta0": 0.5})
    a, b = simulate_fmu(str(FMU), **kw), simulate_fmu(str(FMU3), **kw)
    for n in ("q", "theta", "F_d"):
        assert np.array_equal(a[n], b[n]), n


def test_a_non_physical_parameter_is_refused_by_name(md):
    from tora.cosim import CosimError, Slave

    # tora.cosim's logger, not simulate_fmu(logger=...): fmpy's printf proxy keeps one
    # callback per process, and a temporary one would outlive its test.
    p = Slave("plant", str(FMU)).open(logging_on=True)
    try:
        with pytest.raises(CosimError, match=r"fmi2SetReal\(k = -1.0\) failed: fmi2SetReal failed with status 2"):
            p.set("k", -1.0)
        assert any(s == "Discard" and m.startswith("fmi2SetReal: k = -1 refused") for s, _, m in p.log), p.log
    finally:
        p.close()


CTRL = DIST / "rtac_ctrl.fmu"


def _scales(md):
    M, m, e, I, k = (start(md, n) for n in ("M", "m", "e", "I", "k"))
    eps = m * e / np.sqrt((I + m * e * e) * (M + m))
    return eps, np.sqrt(k / (M + m))


def _physical_loop(plant_fmu, ctrl_fmu, stop, h, tol=None):
    """The physical pair through fmpy, sequential (per FMU set, step, get; plant first),
    connected by the physical names: q..theta_dot to the controller, N back."""
    from tora.cosim import Slave

    p, c = Slave("plant", str(plant_fmu)).open(), Slave("ctrl", str(ctrl_fmu)).open()
    try:
        for s in (p, c):
            s.fmu.setupExperiment(tolerance=tol, startTime=0.0)
            s.fmu.enterInitializationMode()
        meas = ["q", "q_dot", "theta", "theta_dot"]
        pm, cm, pn, cn = p.refs(meas), c.refs(meas), p.refs(["N"]), c.refs(["N"])
        c.fmu.setReal(cm, p.fmu.getReal(pm))
        torque = c.fmu.getReal(cn)
        p.fmu.setReal(pn, torque)
        for s in (p, c):
            s.fmu.exitInitializationMode()
        n = int(round(stop / h))
        theta = [p.fmu.getReal(p.refs(["theta"]))[0]]
        for k in range(n):
            t = k * h
            p.fmu.setReal(pn, torque)
            p.fmu.doStep(t, h)
            y = p.fmu.getReal(pm)
            c.fmu.setReal(cm, y)
            c.fmu.doStep(t, h)
            torque = c.fmu.getReal(cn)
            theta.append(y[2])
        return np.array(theta)
    finally:
        p.close()
        c.close()


def test_the_physical_loop_is_the_normalized_loop_mapped_to_si(md, fmus):
    """The paper's case 1 in SI (the FMUs' defaults: the benchmark's parameters, the case 1
    disturbance and r = 0.5) at h = 0.01 / omega_n against the normalized loop at h = 0.01
    with the same eps, time mapped by tau = omega_n t. The two hold different things over a
    step (the torque N, or the paper's u, which N stands for only at the step's start), so
    they differ by O(h): well below the co-simulation error itself (7e-4 at h = 0.01), and
    halving with h (the mapping is exact, only the hold differs). Both track r."""
    from tora import cosim

    eps, wn = _scales(md)
    pp, cp = {"eps": eps}, {"eps": eps}
    diff = {}
    for h, stop in ((0.01, 300.0), (0.005, 30.0), (0.01, 30.0)):
        theta = _physical_loop(FMU, CTRL, stop / wn, h / wn)
        norm = cosim.run_loop(fmus["plant"], fmus["ctrl"], stop, h, pp, cp)
        diff[(h, stop)] = float(np.max(np.abs(theta - norm["x3"])))
        if stop == 300.0:
            final = abs(theta[-1] - 0.5)
            assert final < 1e-3 and abs(norm["x3"][-1] - 0.5) < 1e-3
    print(f"eps {eps:.6f}, omega_n {wn:.4f} rad/s: max |theta(t) - x3(omega_n t)| {diff}, final |theta - r| {final:.2e}")
    assert diff[(0.01, 300.0)] < 1e-4
    ratio = diff[(0.01, 30.0)] / diff[(0.005, 30.0)]
    assert 1.8 < ratio < 2.2, ratio


def test_the_physical_controller_tracks_r_on_a_plant_written_here(md):
    """rtac_ctrl against the benchmark's equations integrated here (RK4, 4 substeps per
    communication step, the force of the default disturbance), not against an FMU: the
    rotor angle reaches r = 0.5 rad within 1e-3 by t = 300 / omega_n."""
    from tora.cosim import Slave

    M, m, e, I, k = (start(md, n) for n in ("M", "m", "e", "I", "k"))
    omega, amp = start(md, "omega[1]"), start(md, "amp[1]")
    eps, wn = _scales(md)

    def rhs(t, x, torque):
        q, qd, th, thd = x
        A = np.array([[M + m, m * e * np.cos(th)], [m * e * np.cos(th), I + m * e * e]])
        b = np.array([-k * q + m * e * thd ** 2 * np.sin(th) + amp * np.sin(omega * t), torque])
        qdd, thdd = np.linalg.solve(A, b)
        return np.array([qd, qdd, thd, thdd])

    c = Slave("ctrl", str(CTRL)).open()
    try:
        c.fmu.setupExperiment(startTime=0.0)
        c.fmu.enterInitializationMode()
        meas = c.refs(["q", "q_dot", "theta", "theta_dot"])
        x = np.zeros(4)
        c.fmu.setReal(meas, list(x))
        torque = c.fmu.getReal(c.refs(["N"]))[0]
        c.fmu.exitInitializationMode()
        h, n = 0.01 / wn, 30000
        peak = 0.0
        for kk in range(n):
            t = kk * h
            dt = h / 4
            for j in range(4):
                s = t + j * dt
                k1 = rhs(s, x, torque)
                k2 = rhs(s + dt / 2, x + dt / 2 * k1, torque)
                k3 = rhs(s + dt / 2, x + dt / 2 * k2, torque)
                k4 = rhs(s + dt, x + dt * k3, torque)
                x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            c.fmu.setReal(meas, list(x))
            c.fmu.doStep(t, h)
            torque = c.fmu.getReal(c.refs(["N"]))[0]
            peak = max(peak, abs(torque)) if np.isfinite(torque) and not np.isnan(peak) else np.nan
        print(f"physical plant written here: theta(300 / omega_n) = {x[2]:.6f}, peak |N| = {peak:.3e} N.m")
        assert abs(x[2] - 0.5) < 1e-3 and np.all(np.abs(x) < 10)
        # README: peak torque 16.9 mN.m (measured 1.690e-02; a NaN torque fails here too).
        assert 0.0168 < peak < 0.0170, peak
    finally:
        c.close()


def test_remark_5_speaks_of_the_spring_frequency(md):
    from tora.cosim import CosimError, Slave

    _, wn = _scales(md)
    c = Slave("ctrl", str(CTRL)).open(logging_on=True)
    try:
        c.fmu.setupExperiment(startTime=0.0)
        c.set("omega[1]", wn)
        c.fmu.enterInitializationMode()
        with pytest.raises(CosimError, match="spring's natural frequency"):
            c.call("fmi2ExitInitializationMode", c.fmu.exitInitializationMode)
    finally:
        c.close()

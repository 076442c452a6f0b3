"""The controller on a rig (sample period, torque limit, noisy sensors) through the FMUs and
fmpy, against solutions written here from the paper's equations (tora.reference: the plant
and the Theorem 5 controller in numpy, no code shared with the FMUs):

- the sampled loop against a sampled-data loop integrated here interval by interval
  (scipy DOP853, rtol 1e-12), the master reading u right after setting the samples;
- the conformant FMI 2.0 order gives the same sampled loop; h = T_s and h = T_s / 5 agree;
- a torque limit above the unsaturated peak is bitwise no limit; below it, the torque the
  controller outputs never exceeds it, at any communication point;
- noise reproducible across processes; Model Exchange with time events at the samples.
"""

import json
import subprocess
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu
from scipy.integrate import solve_ivp

from conftest import DIST, ROOT
from tora import cosim
from tora import reference as ref

T_S = 0.05
PLANT, CTRL = DIST / "tora_plant.fmu", DIST / "tora_ctrl.fmu"
RTAC_PLANT, RTAC_CTRL = DIST / "rtac_plant.fmu", DIST / "rtac_ctrl.fmu"


@pytest.fixture(scope="module", autouse=True)
def built():
    for f in (PLANT, CTRL, RTAC_PLANT, RTAC_CTRL):
        if not f.exists():
            pytest.fail(f"{f} is missing: run `cargo xtask dist` first (scripts/test.sh does)")


def sampled_reference(stop, period, states=False):
    """Case 1 with the controller sampled: at t_k the controller reads x(t_k), computes
    u_k and v_s (tora.reference.law) and holds them; over [t_k, t_k+1] the plant runs with
    u_k and the controller's states with x(t_k), u_k and v_s held (tora.reference.dynamics).
    Returns rows (t_k, u_k, x3(t_k)), or with `states` (t_k, u_k, x1..x4(t_k))."""
    s = np.zeros(16)
    s[5] = ref.AMP  # w(0) = [0, 0.02]
    n = int(round(stop / period))
    out = []
    for k in range(n):
        x, z = s[0:4].copy(), s[6:16].copy()
        u, v_s = ref.law(x, z)
        out.append((k * period, u, *x) if states else (k * period, u, x[2]))

        def rhs(_t, y, x=x, u=u, v_s=v_s):
            dx, dw = ref.plant(y[0:4], y[4:6], u)
            dw_hat, dx4_hat, dxi, dxs = ref.dynamics(x, y[6:16], u, v_s)
            return np.concatenate((dx, dw, dw_hat, [dx4_hat], dxi, dxs))

        sol = solve_ivp(rhs, (k * period, (k + 1) * period), s, method="DOP853", rtol=1e-12, atol=1e-14)
        s = sol.y[:, -1]
    return np.array(out)


def loop(step, ctrl_params, stop=20.0, order="feedthrough"):
    return cosim.run_loop(str(PLANT), str(CTRL), stop, step, ctrl_params=ctrl_params, order=order, tolerance=1e-10)


def test_the_sampled_loop_is_the_sampled_data_loop_written_here():
    ref_run = sampled_reference(20.0, T_S)
    fmu = loop(T_S, {"sample_period": T_S})
    n = len(ref_run)
    du = np.max(np.abs(fmu["u"][:n] - ref_run[:, 1]))
    dy = np.max(np.abs(fmu["x3"][:n] - ref_run[:, 2]))
    print(f"T_s = {T_S}: max |u - u_ref| {du:.2e}, max |x3 - x3_ref| {dy:.2e} over {n} samples")
    assert du < 1e-6 and dy < 1e-6
    # Sampling changes the loop: the continuous controller is another run.
    cont = loop(T_S, {})
    assert np.max(np.abs(cont["u"][:n] - ref_run[:, 1])) > 1e-4


def test_the_conformant_order_gives_the_same_sampled_loop_and_the_step_may_divide_the_period():
    """In the sequential order the controller reads the plant's x(t_k+1) at the end of its
    step and takes sample k+1 from it: the sampled-data loop with no extra delay, legal in
    FMI 2.0. With h = T_s / 5 the plant steps in between with u held."""
    feed = loop(T_S, {"sample_period": T_S})
    seq = loop(T_S, {"sample_period": T_S}, order="sequential")
    assert cosim.fmi2_cs_violation([c for c in seq["calls"]["ctrl"]]) is None
    d_order = np.max(np.abs(seq["x3"] - feed["x3"]))
    fine = loop(T_S / 5, {"sample_period": T_S}, order="sequential")
    d_step = np.max(np.abs(fine["x3"][::5] - seq["x3"]))
    print(f"sequential vs feedthrough {d_order:.2e}; h = T_s/5 vs h = T_s {d_step:.2e}")
    assert d_order < 1e-12
    assert d_step < 1e-8
    # u holds between samples.
    u = fine["u"][: 5 * (len(fine["u"]) // 5)].reshape(-1, 5)
    assert np.all(u == u[:, :1])


def test_a_limit_above_the_peak_is_bitwise_no_limit():
    free = loop(T_S, {})
    peak = float(np.max(np.abs(free["v"])))
    # The peak between communication points lies a little higher: a limit well above it.
    capped = loop(T_S, {"u_max": 1.5 * peak})
    assert np.array_equal(free["x3"], capped["x3"]) and np.array_equal(free["u"], capped["u"])
    # Below the peak the limit acts, and the torque stays within it.
    tight = loop(T_S, {"u_max": 0.5 * peak, "sample_period": T_S})
    assert np.max(np.abs(tight["v"])) <= 0.5 * peak * (1 + 1e-12)
    assert not np.array_equal(free["x3"], tight["x3"])


def physical_loop(ctrl_params, stop, h):
    """The physical pair, sequential, recording the torque at every communication point."""
    p = cosim.Slave("plant", str(RTAC_PLANT)).open()
    c = cosim.Slave("ctrl", str(RTAC_CTRL)).open()
    try:
        for s in (p, c):
            s.fmu.setupExperiment(tolerance=1e-10, startTime=0.0)
        for k, v in ctrl_params.items():
            c.set(k, v)
        for s in (p, c):
            s.fmu.enterInitializationMode()
        meas = ["q", "q_dot", "theta", "theta_dot"]
        pm, cm, pn, cn = p.refs(meas), c.refs(meas), p.refs(["N"]), c.refs(["N"])
        c.fmu.setReal(cm, p.fmu.getReal(pm))
        torque = c.fmu.getReal(cn)
        for s in (p, c):
            s.fmu.exitInitializationMode()
        out = []
        for k in range(int(round(stop / h))):
            t = k * h
            p.fmu.setReal(pn, torque)
            p.fmu.doStep(t, h)
            y = p.fmu.getReal(pm)
            c.fmu.setReal(cm, y)
            c.fmu.doStep(t, h)
            torque = c.fmu.getReal(cn)
            out.append((t + h, y[2], torque[0]))
        return np.array(out)
    finally:
        p.close()
        c.close()


def test_the_physical_torque_limit_is_never_exceeded():
    wn = 11.308  # about the spring frequency: a sample period of 0.01 normalized time units
    period = 0.01 / wn
    free = physical_loop({"sample_period": period}, 20.0 / wn, period)
    peak = float(np.max(np.abs(free[:, 2])))
    n_max = 0.6 * peak
    for aw in (True, False):
        run = physical_loop({"sample_period": period, "N_max": n_max, "anti_windup": aw}, 20.0 / wn, period / 5)
        assert np.max(np.abs(run[:, 2])) <= n_max, aw
        assert np.sum(np.abs(run[:, 2]) >= n_max * (1 - 1e-12)) > 10, "the limit never acted"
        held = run[: 5 * (len(run) // 5), 2].reshape(-1, 5)
        assert np.all(held[:, :4] == held[:, :1])
    print(f"peak |N| unsaturated {peak:.4e} N.m, limit {n_max:.4e}: never exceeded at {len(run)} points")


NOISY = {"sample_period": T_S, "noise_sigma[1]": 1e-3, "noise_sigma[3]": 1e-3, "quantization[3]": 1e-4,
         "noise_seed": 7}


def _noisy_u():
    return loop(T_S, NOISY, stop=5.0)["u"]


def test_noise_is_reproducible_across_processes():
    here = _noisy_u()
    code = ("import json, sys; sys.path.insert(0, sys.argv[1]); import test_rig; "
            "print(json.dumps([x.hex() for x in test_rig._noisy_u()]))")
    runs = [subprocess.run([sys.executable, "-c", code, str(ROOT / "tests")], capture_output=True, text=True,
                           check=True, cwd=ROOT) for _ in range(2)]
    others = [[float.fromhex(x) for x in json.loads(r.stdout.strip().splitlines()[-1])] for r in runs]
    for o in others:
        assert np.array_equal(np.array(o), here)
    clean = loop(T_S, {"sample_period": T_S}, stop=5.0)["u"]
    assert not np.array_equal(clean, here)


def test_model_exchange_samples_at_time_events():
    """fmpy's Model Exchange solver with the controller alone: u changes only at the
    samples (the time events the FMU reports), held in between."""
    period = 0.1
    t = np.linspace(0.0, 2.0, 201)
    sig = np.zeros(len(t), dtype=[("time", float), ("x3", float), ("x4", float)])
    sig["time"], sig["x3"], sig["x4"] = t, 0.3 * np.sin(t), 0.3 * np.cos(t)
    res = simulate_fmu(str(CTRL), fmi_type="ModelExchange", stop_time=2.0, output_interval=0.01,
                       start_values={"sample_period": period}, input=sig, output=["u"])
    u, tt = res["u"], res["time"]
    changes = tt[1:][np.diff(u) != 0]
    k = changes / period
    print(f"u changed at {len(changes)} times, all at samples: {np.allclose(k, np.round(k), atol=1e-6)}")
    assert len(changes) >= 15
    assert np.allclose(k, np.round(k), atol=1e-6)


def test_the_sweep_maps_the_rig_and_its_points_are_the_sampled_data_loop(tmp_path):
    """tora.sweep over sample_period x u_max (tora-batch, the conformant sequential order):
    the point at T_s = 0.05 without a limit ends where the sampled-data loop written here
    ends, and the sample period x torque limit map is drawn."""
    grid = tmp_path / "rig.toml"
    grid.write_text("step = 0.05\nsettle_tol = 0.05\n[[cases]]\ncase = 1\nhorizon = 20\nr = [0.5]\neps = [0.2]\n"
                    "sample_period = [0.05, 0.5]\nu_max = [0.0, 0.3]\n")
    out = tmp_path / "rig"
    r = subprocess.run([sys.executable, "-m", "tora.sweep", "--grid", str(grid), "--out", str(out), "--quiet",
                        "--workers", "1"], capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert r.returncode == 0, r.stdout + r.stderr
    import csv

    with open(out / "sweep.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 4
    row = next(x for x in rows if float(x["sample_period"]) == 0.05 and float(x["u_max"]) == 0.0)
    ref_run = sampled_reference(20.0 + T_S, T_S)
    err_ref = abs(ref_run[-1, 2] - 0.5)
    print(f"sweep final |y - r| {float(row['final_abs_err']):.6e}, sampled-data loop here {err_ref:.6e}")
    assert abs(float(row["final_abs_err"]) - err_ref) < 1e-6
    assert sorted(p.name for p in out.glob("settling_rig_*.png")) == ["settling_rig_case1_omega2_r0.5_eps0.2.png"]


def test_fmi3_event_mode_with_a_sampled_controller_is_the_same_sampled_loop():
    """FMI 3.0 with Event Mode (the controller's feedthrough used legally: set x, read u at
    each communication point) runs the sampled loop that FMI 2.0 runs."""
    from tora import cosim3

    fmi3 = DIST / "fmi3"
    ev = cosim3.run_loop(str(fmi3 / "tora_plant.fmu"), str(fmi3 / "tora_ctrl.fmu"), 20.0, T_S,
                         ctrl_params={"sample_period": T_S}, tolerance=1e-10)
    two = loop(T_S, {"sample_period": T_S})
    d = np.max(np.abs(ev["x3"] - two["x3"]))
    print(f"FMI 3.0 Event Mode vs FMI 2.0, sampled controller: max |dx3| {d:.2e}")
    assert d < 1e-12


def test_the_rig_maps_claims_hold(tmp_path):
    """README's rig map (examples/grid_rig.toml's settings, h = 0.01, band 1e-2 over 300):
    continuous and T_s = 0.1 and 0.2 settle at the times the map shows, T_s = 0.3 diverges;
    with plain clipping u_max = 0.15 settles and 0.1 does not; with anti-windup u_max = 0.02
    settles at T_s = 0.1."""
    grid = tmp_path / "claims.toml"
    head = "[[cases]]\ncase = 1\nhorizon = 300\nr = [0.5]\neps = [0.2]\n"
    grid.write_text("step = 0.01\nsettle_tol = 1e-2\n"
                    + head + "sample_period = [0.0, 0.1, 0.2, 0.3]\nu_max = [0.0]\n"
                    + head + "sample_period = [0.0]\nu_max = [0.15, 0.1]\nanti_windup = [false]\n"
                    + head + "sample_period = [0.1]\nu_max = [0.02]\nanti_windup = [true]\n")
    out = tmp_path / "claims"
    r = subprocess.run([sys.executable, "-m", "tora.sweep", "--grid", str(grid), "--out", str(out), "--quiet",
                        "--workers", "1"], capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert r.returncode == 0, r.stdout + r.stderr
    import csv

    with open(out / "sweep.csv", newline="") as f:
        rows = [(float(x["sample_period"]), float(x["u_max"]), x["anti_windup"], x["status"], x["t_settle"])
                for x in csv.DictReader(f)]
    got = {(ts, um, aw): (status, t) for ts, um, aw, status, t in rows}
    # The map's settling times, to the communication step.
    for ts, t_map in ((0.0, 17.5), (0.1, 21.4), (0.2, 53.9)):
        status, t = got[(ts, 0.0, "1")]
        assert status == "ok" and abs(float(t) - t_map) < 0.06, (ts, status, t)
    assert got[(0.3, 0.0, "1")][0] == "diverged", got[(0.3, 0.0, "1")]
    assert got[(0.0, 0.15, "0")][0] == "ok", got[(0.0, 0.15, "0")]
    assert got[(0.0, 0.1, "0")][0] == "not_settled", got[(0.0, 0.1, "0")]
    status, t = got[(0.1, 0.02, "1")]
    assert status == "ok" and 16.3 <= float(t) <= 21.4, (status, t)  # the map's range

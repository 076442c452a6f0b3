//! The physical controller FMU is the paper's controller in physical units (RTAC-NOTES.md):
//! at the paper's state x mapped from the measurement q (written here from the
//! normalization: xi = s q, x1 = xi + eps sin theta, x2 = s q' / w_n + eps cos(theta)
//! theta' / w_n, x3 = theta, x4 = theta' / w_n), its state derivatives in t are w_n times
//! the paper controller's in tau, its u is the paper's and its F_d hat [N] is the paper's
//! divided by the force scale s / k. Model Exchange, at a controller state away from 0.
#![allow(clippy::unwrap_used)]

use fmi2_host::{Kind, OK};
use rtac_ctrl::RtacCtrlFmu;
use tora_fmu::controller::{self, Controller, ControllerParams};

#[test]
fn the_physical_controller_is_the_papers_in_physical_time_and_units() {
    let fmu = fmi2_testkit::load::<RtacCtrlFmu>("scaling").unwrap();
    let vr = |n: &str| fmu.desc.vr(n).unwrap();
    // The benchmark's parameters (the FMU's start values), the normalization by hand.
    let (mc, m, e, inertia, k): (f64, f64, f64, f64, f64) =
        (1.3608, 0.096, 0.0592, 0.0002175, 186.3);
    let j = inertia + m * e * e;
    let (eps, wn, s) = (
        m * e / (j * (mc + m)).sqrt(),
        (k / (mc + m)).sqrt(),
        ((mc + m) / j).sqrt(),
    );
    let q: [f64; 4] = [0.012, -0.08, 0.4, 1.5];
    let x = [
        s * q[0] + eps * q[2].sin(),
        s * q[1] / wn + eps * q[2].cos() * q[3] / wn,
        q[2],
        q[3] / wn,
    ];
    let r = 0.5;
    let z: Vec<f64> = (0..controller::N_STATES)
        .map(|i| 0.01 * (i as f64 + 1.0) * if i % 3 == 0 { -1.0 } else { 1.0 })
        .collect();
    // The paper's controller (the math crate's), its internal model at 2 in tau: the FMU's
    // default omega[1] is 2 w_n rad/s.
    let (ctrl, _) = Controller::new(
        ControllerParams {
            eps,
            ..Default::default()
        },
        r,
    )
    .unwrap();
    let mut dz_paper = vec![0.0; controller::N_STATES];
    let sig = ctrl.derivatives(&z, &x, r, &mut dz_paper);

    let i = fmu.instantiate("ctrl", Kind::ModelExchange, false).unwrap();
    let meas = ["q", "q_dot", "theta", "theta_dot"].map(vr);
    assert_eq!(i.set_real(&meas, &q), OK);
    assert_eq!(i.set_real(&[vr("r")], &[r]), OK);
    assert_eq!(i.init(None, None), OK);
    let mut dz = vec![0.0; controller::N_STATES];
    // SAFETY: valid handle and arrays of the FMU's number of states.
    unsafe {
        let l = &fmu.lib;
        assert_eq!(l.fmi2EnterContinuousTimeMode(i.c), OK);
        assert_eq!(l.fmi2SetContinuousStates(i.c, z.as_ptr(), z.len()), OK);
        assert_eq!(l.fmi2GetDerivatives(i.c, dz.as_mut_ptr(), dz.len()), OK);
    }
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-300);
    let worst = dz
        .iter()
        .zip(&dz_paper)
        .filter(|(_, p)| **p != 0.0)
        .map(|(d, p)| rel(*d, wn * p))
        .fold(0.0, fmi2_testkit::compare::max_nan);
    // One frequency: w hat's 2, x4 hat, xi's 3 and x_s hat's 4 move.
    assert_eq!(dz_paper.iter().filter(|p| **p != 0.0).count(), 10);
    // The same operations up to the map's rounding: measured 8.8e-16 (u 5.0e-16, F_d hat 0).
    assert!(worst < 5e-15, "dz/dt vs w_n dz/dtau: {worst:e}");
    assert!(
        rel(i.real("u"), sig.applied.u) < 5e-15,
        "u {} vs {}",
        i.real("u"),
        sig.applied.u
    );
    let force_scale = s / k;
    let f_hat = i.real("F_d_hat");
    assert!(sig.f_d_hat.abs() > 1e-3);
    assert!(
        rel(f_hat, sig.f_d_hat / force_scale) < 5e-15,
        "F_d hat {f_hat} vs {}",
        sig.f_d_hat / force_scale
    );
}

/// A sampled physical controller's first sample is the continuous controller's control at
/// the same measurement (the sensors clean, at t = 0), and it is held: after a step with
/// the measurement changed, the sampled controller still reports it until the next sample.
#[test]
fn the_sampled_controller_holds_the_control_of_its_sample() {
    let fmu = fmi2_testkit::load::<RtacCtrlFmu>("sampled").unwrap();
    let vr = |n: &str| fmu.desc.vr(n).unwrap();
    let meas = ["q", "q_dot", "theta", "theta_dot"].map(vr);
    let q: [f64; 4] = [0.012, -0.08, 0.4, 1.5];
    let open = |period: f64| {
        let i = fmu.instantiate("ctrl", Kind::CoSimulation, false).unwrap();
        assert_eq!(i.set_real(&[vr("sample_period")], &[period]), OK);
        assert_eq!(i.set_real(&meas, &q), OK);
        assert_eq!(i.init(None, None), OK);
        i
    };
    let (sampled, continuous) = (open(0.05), open(0.0));
    let n0 = continuous.real("N");
    assert!(n0.abs() > 1e-4, "{n0}");
    assert_eq!(sampled.real("N"), n0);
    // Within the first sample interval the output is the sample's, whatever is measured.
    let moved = q.map(|v| v * 0.5);
    assert_eq!(sampled.set_real(&meas, &moved), OK);
    assert_eq!(sampled.do_step(0.0, 0.02), OK);
    assert_eq!(sampled.real("N"), n0);
}

//! The controller's exact derivatives through its C ABI: directional
//! derivatives against central differences at random points (Model Exchange: state
//! derivatives and outputs with respect to states and inputs; Co-Simulation: outputs with
//! respect to inputs), and du/dt against a central difference in time along the
//! controller's own dynamics with ramping inputs.

#![allow(clippy::unwrap_used)]

use fmi2_export::Model;
use fmi2_host::{Fmu, Instance, Kind, OK};
use fmi2_testkit::derivatives::{
    Vrs, at_random_point, central_differences, jacobian, max_rel_diff,
};
use fmu_core::RealRef;
use tora_ctrl::CtrlFmu;

/// The value references, as the table hands them out.
static V: std::sync::LazyLock<tora_ctrl::Refs> =
    std::sync::LazyLock::new(<CtrlFmu as fmi2_export::Model>::refs);

fn load(tag: &str) -> Fmu {
    fmi2_testkit::load::<CtrlFmu>(tag).unwrap()
}

#[test]
fn the_dual_numbers_see_inputs_and_outputs_in_table_order() {
    let info = CtrlFmu::info();
    assert_eq!(
        info.real_inputs(),
        RealRef::numbers(&[V.x[0], V.x[1], V.x[2], V.x[3], V.reference])
    );
    assert_eq!(
        info.real_outputs(),
        RealRef::numbers(
            &[
                vec![V.u, V.f_d_hat, V.e_p, V.y_p],
                V.x_s.to_vec(),
                vec![V.v_p, V.v_s, V.v]
            ]
            .concat()
        )
    );
}

#[test]
fn directional_derivatives_match_central_differences_at_random_points() {
    let fmu = load("fd");
    let v = Vrs::of(&CtrlFmu::info());
    let mut rng = fmi2_testkit::random::Rng(11);
    let prepare = |i: &Instance<'_>| {
        assert_eq!(i.set_integer(&[V.ctrl.n_freq], &[2]), OK);
        assert_eq!(i.set_real(&[V.ctrl.omega[1]], &[1.5]), OK);
    };
    // r within |r| < pi/2; the measured state anywhere reasonable.
    let inputs = |j: usize| if j == 4 { (-1.2, 1.2) } else { (-1.0, 1.0) };
    let mut worst: f64 = 0.0;
    for _ in 0..10 {
        let (i, mut x) = at_random_point(
            &fmu,
            Kind::ModelExchange,
            &v,
            &mut rng,
            &prepare,
            (-0.5, 0.5),
            &inputs,
        );
        let knowns = [v.states.clone(), v.inputs.clone()].concat();
        let unknowns = [v.derivatives.clone(), v.outputs.clone()].concat();
        let ad = jacobian(&i, &unknowns, &knowns);
        let fd = central_differences(&i, &v, &mut x, &unknowns, &knowns);
        worst = fmi2_testkit::compare::max_nan(worst, max_rel_diff(&ad, &fd));
        let (c, _) = at_random_point(
            &fmu,
            Kind::CoSimulation,
            &v,
            &mut rng,
            &prepare,
            (0.0, 0.0),
            &inputs,
        );
        let ad = jacobian(&c, &v.outputs, &v.inputs);
        let fd = central_differences(&c, &v, &mut [], &v.outputs, &v.inputs);
        worst = fmi2_testkit::compare::max_nan(worst, max_rel_diff(&ad, &fd));
    }
    eprintln!("controller: max relative difference AD vs central differences: {worst:.2e}");
    // Measured 8.9e-10 (fixed seed): central differences' truncation and rounding.
    assert!(worst < 5e-9, "{worst:e}");
}

/// u at time t0 + dt after stepping from t0 with the inputs x(t) = x0 + x1 (t - t0).
fn u_after(fmu: &Fmu, warm: &[u8], x0: [f64; 4], x1: [f64; 4], dt: f64) -> f64 {
    let i = fmu.instantiate("c", Kind::CoSimulation, false).unwrap();
    let mut s = std::ptr::null_mut();
    assert_eq!(i.deserialize_state(warm, &mut s), OK);
    assert_eq!(i.set_state(s), OK);
    let t0 = 2.0;
    let x = core::array::from_fn::<f64, 4, _>(|k| x0[k] + x1[k] * dt);
    if dt != 0.0 {
        assert_eq!(i.set_real(&V.x, &x0), OK);
        // SAFETY: valid handle and arrays of 4.
        let st = unsafe {
            fmu.lib.fmi2SetRealInputDerivatives(
                i.c,
                RealRef::numbers(&V.x).as_ptr(),
                4,
                [1; 4].as_ptr(),
                x1.as_ptr(),
            )
        };
        assert_eq!(st, OK);
        assert_eq!(i.do_step(t0, dt.abs()), OK);
    }
    assert_eq!(i.set_real(&V.x, &x), OK);
    let u = i.real("u");
    assert_eq!(i.free_state(&mut s), OK);
    u
}

#[test]
fn du_dt_follows_the_controller_state_and_the_input_derivatives() {
    let fmu = load("dudt");
    let i = fmu.instantiate("c", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(Some(1e-12), None), OK);
    // Warm up with some held input so that the controller state is not zero.
    assert_eq!(i.set_real(&V.x, &[0.01, -0.02, 0.1, 0.05]), OK);
    for k in 0..20 {
        assert_eq!(i.do_step(f64::from(k) * 0.1, 0.1), OK);
    }
    let (x0, x1) = ([0.02, -0.01, 0.2, 0.03], [0.3, -0.2, 0.1, 0.4]);
    assert_eq!(i.set_real(&V.x, &x0), OK);
    // SAFETY: valid handle and arrays of 4 and 1.
    let d = unsafe {
        assert_eq!(
            fmu.lib.fmi2SetRealInputDerivatives(
                i.c,
                RealRef::numbers(&V.x).as_ptr(),
                4,
                [1; 4].as_ptr(),
                x1.as_ptr()
            ),
            OK
        );
        let mut d = [0.0];
        assert_eq!(
            fmu.lib.fmi2GetRealOutputDerivatives(
                i.c,
                RealRef::numbers(&[V.u]).as_ptr(),
                1,
                [1].as_ptr(),
                d.as_mut_ptr()
            ),
            OK
        );
        d[0]
    };
    let mut st = std::ptr::null_mut();
    assert_eq!(i.get_state(&mut st), OK);
    let warm = i.serialize_state(st).unwrap();
    // Forward differences at two step sizes, extrapolated (Richardson): O(h^2).
    let u0 = u_after(&fmu, &warm, x0, x1, 0.0);
    let (h1, h2) = (2e-4, 1e-4);
    let f1 = (u_after(&fmu, &warm, x0, x1, h1) - u0) / h1;
    let f2 = (u_after(&fmu, &warm, x0, x1, h2) - u0) / h2;
    let fd = 2.0 * f2 - f1;
    eprintln!("du/dt exact {d:.10}, finite differences in time {fd:.10}");
    assert!((d - fd).abs() < 1e-6 * d.abs().max(1.0), "{d} vs {fd}");
    assert_eq!(i.free_state(&mut st), OK);
}

/// In Initialization Mode the exact parameters are knowns (FMI 2.0 section 2.2.8): du/dp
/// for the design parameters eps, a, k[3] and k[4] (at the start the observers' and the
/// internal model's states are 0, so the gains k give 0 there) against
/// central differences of u read from separate instances initialized at p +- d.
#[test]
fn initialization_mode_differentiates_u_with_respect_to_design_parameters() {
    let fmu = load("init_params");
    let x = [0.1, -0.05, 0.2, 0.03];
    let start = |set: &[(RealRef, f64)]| {
        let i = fmu.instantiate("c", Kind::CoSimulation, false).unwrap();
        assert_eq!(i.set_real(&V.x, &x), OK);
        assert_eq!(i.set_real(&[V.reference], &[0.5]), OK);
        for (vr, v) in set {
            assert_eq!(i.set_real(&[*vr], &[*v]), OK);
        }
        assert_eq!(i.setup(None, 0.0, None).max(i.enter_init()), OK);
        i
    };
    let u_at = |set: &[(RealRef, f64)]| {
        let i = start(set);
        let mut u = [0.0];
        assert_eq!(i.get_real(&[V.u], &mut u), OK);
        u[0]
    };
    let i = start(&[]);
    for (vr, p) in [
        (V.eps, 0.2),
        (V.ctrl.a, 1.0),
        (V.ctrl.k[2], -1.0),
        (V.ctrl.k[3], -2.0),
    ] {
        let got = fmi2_testkit::derivatives::directional(&i, &[V.u], &[vr], &[1.0])[0];
        let d = 1e-5 * p;
        let want = (u_at(&[(vr, p + d)]) - u_at(&[(vr, p - d)])) / (2.0 * d);
        assert!(
            (got - want).abs() <= 1e-6 * want.abs().max(1e-3),
            "du/d(vr {vr:?}) = {got}, differences of instances {want}"
        );
    }
    assert_eq!(i.exit_init(), OK, "{:?}", i.log.take());
}

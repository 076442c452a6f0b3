//! The plant's exact derivatives through its C ABI: directional derivatives
//! against central differences at random points and against the analytic linearisation
//! at the origin, linear in the seed; output derivatives equal to dx/dt; inputs
//! interpolated with their derivatives against a closed-form-driven independent solution.

#![allow(clippy::unwrap_used)]

use fmi2_export::Model;
use fmi2_host::{Fmu, Instance, Kind, OK};
use fmi2_testkit::derivatives::{
    Vrs, at_random_point, central_differences, directional, jacobian, max_rel_diff,
};
use fmu_core::RealRef;
use tora_plant::PlantFmu;

/// The value references, as the table hands them out.
static R: std::sync::LazyLock<tora_plant::Refs> =
    std::sync::LazyLock::new(<PlantFmu as fmi2_export::Model>::refs);

fn load(tag: &str) -> Fmu {
    fmi2_testkit::load::<PlantFmu>(tag).unwrap()
}

#[test]
fn the_dual_numbers_see_inputs_and_outputs_in_table_order() {
    let info = PlantFmu::info();
    assert_eq!(info.real_inputs(), RealRef::numbers(&[R.u, R.f_ext]));
    assert_eq!(
        info.real_outputs(),
        RealRef::numbers(&[R.x[0], R.x[1], R.x[2], R.x[3], R.y, R.f_d])
    );
}

#[test]
fn directional_derivatives_match_central_differences_at_random_points() {
    let fmu = load("fd");
    let v = Vrs::of(&PlantFmu::info());
    let mut rng = fmi2_testkit::random::Rng(7);
    let prepare = |i: &Instance<'_>| {
        assert_eq!(i.set_integer(&[R.exo.n_freq], &[3]), OK);
    };
    let mut worst: f64 = 0.0;
    for _ in 0..20 {
        // Model Exchange: derivatives and outputs with respect to states and inputs.
        let (i, mut x) = at_random_point(
            &fmu,
            Kind::ModelExchange,
            &v,
            &mut rng,
            &prepare,
            (-1.5, 1.5),
            &|_| (-2.0, 2.0),
        );
        let knowns = [v.states.clone(), v.inputs.clone()].concat();
        let unknowns = [v.derivatives.clone(), v.outputs.clone()].concat();
        let ad = jacobian(&i, &unknowns, &knowns);
        let fd = central_differences(&i, &v, &mut x, &unknowns, &knowns);
        worst = fmi2_testkit::compare::max_nan(worst, max_rel_diff(&ad, &fd));
        // Linear in the seed: J (a s1 + b s2) = a J s1 + b J s2.
        let s1: Vec<f64> = knowns.iter().map(|_| rng.uniform(-1.0, 1.0)).collect();
        let s2: Vec<f64> = knowns.iter().map(|_| rng.uniform(-1.0, 1.0)).collect();
        let mix: Vec<f64> = s1.iter().zip(&s2).map(|(a, b)| 2.0 * a - 3.0 * b).collect();
        let (j1, j2, jm) = (
            directional(&i, &unknowns, &knowns, &s1),
            directional(&i, &unknowns, &knowns, &s2),
            directional(&i, &unknowns, &knowns, &mix),
        );
        for k in 0..unknowns.len() {
            let want = 2.0 * j1[k] - 3.0 * j2[k];
            assert!(
                (jm[k] - want).abs() <= 1e-12 * want.abs().max(1.0),
                "{k}: {} vs {want}",
                jm[k]
            );
        }
        // Co-Simulation: outputs with respect to inputs (F_d feeds through F_ext).
        let (c, _) = at_random_point(
            &fmu,
            Kind::CoSimulation,
            &v,
            &mut rng,
            &prepare,
            (0.0, 0.0),
            &|_| (-2.0, 2.0),
        );
        let ad = jacobian(&c, &v.outputs, &v.inputs);
        let fd = central_differences(&c, &v, &mut [], &v.outputs, &v.inputs);
        worst = fmi2_testkit::compare::max_nan(worst, max_rel_diff(&ad, &fd));
        assert_eq!(ad[5], vec![0.0, 1.0], "dF_d/d(u, F_ext)");
    }
    eprintln!("plant: max relative difference AD vs central differences: {worst:.2e}");
    // Measured 4.9e-10 (fixed seed): central differences' truncation and rounding.
    assert!(worst < 3e-9, "{worst:e}");
}

#[test]
fn the_jacobian_at_the_origin_is_the_analytic_linearisation() {
    let fmu = load("origin");
    let i = fmu
        .instantiate("plant", Kind::ModelExchange, false)
        .unwrap();
    let eps = 0.3;
    assert_eq!(i.set_real(&[R.eps, R.exo.amp[0]], &[eps, 0.0]), OK);
    assert_eq!(i.init(None, None), OK);
    let v = Vrs::of(&PlantFmu::info());
    // SAFETY: valid handle.
    unsafe { assert_eq!(fmu.lib.fmi2EnterContinuousTimeMode(i.c), OK) };
    let der_x = &v.derivatives[..4];
    let a = jacobian(&i, der_x, &v.states[..4]);
    let b = jacobian(&i, der_x, &v.inputs);
    let g0 = eps / (1.0 - eps * eps);
    let a_want = [
        [0.0, 1.0, 0.0, 0.0],
        [-1.0, 0.0, eps, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [0.0, 0.0, 0.0, 0.0],
    ];
    let b_want = [[0.0, 0.0], [0.0, 1.0], [0.0, 0.0], [1.0, -g0]];
    for r in 0..4 {
        for c in 0..4 {
            assert!(
                (a[r][c] - a_want[r][c]).abs() < 1e-15,
                "A[{r}][{c}] = {}",
                a[r][c]
            );
        }
        for c in 0..2 {
            assert!(
                (b[r][c] - b_want[r][c]).abs() < 1e-15,
                "B[{r}][{c}] = {}",
                b[r][c]
            );
        }
    }
    // The disturbance enters like F_ext: through the bias state and each frequency's first state.
    let e = jacobian(&i, der_x, &v.states[4..7]);
    assert_eq!([e[1][0], e[1][1], e[1][2]], [1.0, 1.0, 0.0]);
    assert!((e[3][0] + g0).abs() < 1e-15 && (e[3][1] + g0).abs() < 1e-15);
}

#[test]
fn output_derivatives_are_the_state_derivatives_and_the_disturbance_rate() {
    let fmu = load("outder");
    let i = fmu.instantiate("plant", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(None, None), OK);
    assert_eq!(i.set_real(&[R.u], &[0.3]), OK);
    for k in 0..50 {
        assert_eq!(i.do_step(f64::from(k) * 0.1, 0.1), OK);
    }
    let t: f64 = 5.0;
    let outs = [R.x[0], R.x[1], R.x[2], R.x[3], R.y, R.f_d];
    let mut d = [0.0; 6];
    // SAFETY: valid handle and arrays of 6.
    let s = unsafe {
        fmu.lib.fmi2GetRealOutputDerivatives(
            i.c,
            RealRef::numbers(&outs).as_ptr(),
            6,
            [1; 6].as_ptr(),
            d.as_mut_ptr(),
        )
    };
    assert_eq!(s, OK);
    let mut x = [0.0; 4];
    assert_eq!(i.get_real(&R.x, &mut x), OK);
    // Written from the equations: x1' = x2, x2' = -x1 + eps sin x3 + F_d, x3' = x4,
    // x4' = u - gamma(x3) F_d, F_d = 0.02 sin 2t, F_d' = 0.04 cos 2t.
    let (eps, fd): (f64, f64) = (0.2, 0.02 * (2.0 * t).sin());
    let c3 = x[2].cos();
    let want = [
        x[1],
        -x[0] + eps * x[2].sin() + fd,
        x[3],
        0.3 - eps * c3 / (1.0 - eps * eps * c3 * c3) * fd,
        x[3],
        0.04 * (2.0 * t).cos(),
    ];
    for k in 0..6 {
        assert!(
            (d[k] - want[k]).abs() < 1e-12,
            "output {k}: {} vs {}",
            d[k],
            want[k]
        );
    }
}

/// RK4 of the plant with u(t) = u0 + u1 t and F_d = 0.02 sin 2t, from the equations.
fn reference(u0: f64, u1: f64, t_end: f64) -> [f64; 4] {
    let eps: f64 = 0.2;
    let f = |t: f64, x: &[f64; 4]| {
        let fd = 0.02 * (2.0 * t).sin();
        let c = x[2].cos();
        [
            x[1],
            -x[0] + eps * x[2].sin() + fd,
            x[3],
            u0 + u1 * t - eps * c / (1.0 - eps * eps * c * c) * fd,
        ]
    };
    fmi2_testkit::derivatives::rk4(f, [0.0; 4], t_end, 20_000)
}

#[test]
fn an_input_with_its_derivative_is_interpolated_over_the_step() {
    let fmu = load("interp");
    let (u0, u1, h) = (0.1, 0.05, 0.5);
    let want = reference(u0, u1, 10.0);
    let i = fmu.instantiate("plant", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(Some(1e-11), None), OK);
    for k in 0..20 {
        let t = f64::from(k) * h;
        assert_eq!(i.set_real(&[R.u], &[u0 + u1 * t]), OK);
        // SAFETY: valid handle and arrays of 1.
        let s = unsafe {
            fmu.lib.fmi2SetRealInputDerivatives(
                i.c,
                RealRef::numbers(&[R.u]).as_ptr(),
                1,
                [1].as_ptr(),
                [u1].as_ptr(),
            )
        };
        assert_eq!(s, OK);
        assert_eq!(i.do_step(t, h), OK);
    }
    let mut x = [0.0; 4];
    assert_eq!(i.get_real(&R.x, &mut x), OK);
    let err = fmi2_testkit::compare::worst((0..4).map(|j| (x[j] - want[j]).abs()));
    eprintln!("ramp input interpolated over steps of 0.5: max |x - x_ref| = {err:.2e}");
    assert!(err < 1e-8, "{x:?} vs {want:?}");
    // Held (no derivative): the same run is off by the ramp's zero-order hold.
    let j = fmu.instantiate("held", Kind::CoSimulation, false).unwrap();
    assert_eq!(j.init(Some(1e-11), None), OK);
    for k in 0..20 {
        let t = f64::from(k) * h;
        assert_eq!(j.set_real(&[R.u], &[u0 + u1 * t]), OK);
        assert_eq!(j.do_step(t, h), OK);
    }
    assert_eq!(j.get_real(&R.x, &mut x), OK);
    assert!(
        (x[2] - want[2]).abs() > 1e-3,
        "held input should differ: {}",
        x[2] - want[2]
    );
    // Only order 1, only inputs.
    // SAFETY: valid handle and arrays of 1.
    let s = unsafe {
        fmu.lib.fmi2SetRealInputDerivatives(
            j.c,
            RealRef::numbers(&[R.u]).as_ptr(),
            1,
            [2].as_ptr(),
            [1.0].as_ptr(),
        )
    };
    assert_eq!(s, fmi2_host::ERROR);
}

/// In Co-Simulation the state derivatives are unknowns of
/// fmi2GetDirectionalDerivative too (FMI 2.0 section 2.1.9; the plant declares
/// <Derivatives>): the B matrix at the origin (eq. RTACmodel4: d(dx4)/du = 1,
/// d(dx4)/dF_ext = -eps / (1 - eps^2)), and the instance steps on afterwards.
#[test]
fn co_simulation_gives_directional_derivatives_of_state_derivatives() {
    let fmu = load("cs_der");
    let i = fmu.instantiate("plant", Kind::CoSimulation, false).unwrap();
    let eps = 0.3;
    assert_eq!(i.set_real(&[R.eps, R.exo.amp[0]], &[eps, 0.0]), OK);
    assert_eq!(i.init(None, None), OK);
    let v = Vrs::of(&PlantFmu::info());
    let b = jacobian(&i, &v.derivatives[..4], &v.inputs);
    let g0 = eps / (1.0 - eps * eps);
    let b_want = [[0.0, 0.0], [0.0, 1.0], [0.0, 0.0], [1.0, -g0]];
    for (r, row) in b_want.iter().enumerate() {
        for (c, want) in row.iter().enumerate() {
            assert!((b[r][c] - want).abs() < 1e-15, "B[{r}][{c}] = {}", b[r][c]);
        }
    }
    assert_eq!(i.do_step(0.0, 0.1), OK, "{:?}", i.log.take());
}

/// FMI 2.0 section 2.2.8 (InitialUnknowns): in Initialization Mode the knowns are the
/// inputs and the exact parameters, the unknowns include the states. Expected values from
/// eqs. (RTACmodel1)-(RTACmodel4) with F_d = bias: x = x0, so dx/dx0 = I;
/// d der(x2)/d eps = sin x3; der(x4) = u - g(eps) bias with g = eps c / (1 - eps^2 c^2),
/// c = cos x3, so d der(x4)/d eps = -bias c (1 + eps^2 c^2) / (1 - eps^2 c^2)^2,
/// d der(x2)/d bias = 1, d der(x4)/d bias = -g.
#[test]
fn initialization_mode_differentiates_with_respect_to_exact_parameters() {
    let (eps, bias, x0): (f64, f64, [f64; 4]) = (0.3, 0.05, [0.3, -0.1, 0.2, 0.1]);
    let c = x0[2].cos();
    let den = 1.0 - eps * eps * c * c;
    let g = eps * c / den;
    let dg = c * (1.0 + eps * eps * c * c) / (den * den);
    for kind in [Kind::CoSimulation, Kind::ModelExchange] {
        let fmu = load(&format!("init_params_{kind:?}"));
        let i = fmu.instantiate("plant", kind, false).unwrap();
        assert_eq!(i.set_real(&R.x0, &x0), OK);
        assert_eq!(
            i.set_real(&[R.eps, R.exo.bias, R.exo.amp[0]], &[eps, bias, 0.0]),
            OK
        );
        assert_eq!(i.setup(None, 0.0, None).max(i.enter_init()), OK);
        let v = Vrs::of(&PlantFmu::info());
        let dx = jacobian(&i, &v.states[..4], &R.x0);
        for (r, row) in dx.iter().enumerate() {
            for (k, d) in row.iter().enumerate() {
                let want = f64::from(u8::from(r == k));
                assert!(
                    (d - want).abs() < 1e-9,
                    "{kind:?} dx{}/dx0[{}] = {d}",
                    r + 1,
                    k + 1
                );
            }
        }
        let der = [v.derivatives[1], v.derivatives[3]];
        let j = jacobian(&i, &der, &[R.eps, R.exo.bias, R.u]);
        let want = [[x0[2].sin(), 1.0, 0.0], [-bias * dg, -g, 1.0]];
        for (r, row) in want.iter().enumerate() {
            for (k, w) in row.iter().enumerate() {
                let got = j[r][k];
                assert!(
                    (got - w).abs() < 1e-9 * w.abs().max(1.0),
                    "{kind:?} J[{r}][{k}] = {got}, want {w}"
                );
            }
        }
        // A large seed is a direction, not a step: the step shrinks with it (d der / d eps
        // times 1e3; measured 5.5e-11 relative, a step 1e3 times too long is 6e-5 off).
        let big = directional(&i, &der, &[R.eps], &[1e3]);
        for (got, w) in big.iter().zip([want[0][0], want[1][0]]) {
            assert!(
                (got - 1e3 * w).abs() < 2e-10 * (1e3 * w).abs(),
                "{kind:?} seed 1e3: {got} want {}",
                1e3 * w
            );
        }
        // One call mixing an input (exact) and two parameters (differences): linear.
        let mixed = directional(&i, &der, &[R.u, R.eps, R.exo.bias], &[2.0, 1.0, -0.5]);
        let want_mixed = [want[0][0] - 0.5, 2.0 - bias * dg + 0.5 * g];
        for (got, w) in mixed.iter().zip(want_mixed) {
            assert!((got - w).abs() < 1e-9, "{kind:?} mixed {got} want {w}");
        }
        // The instance is as it was: initialization ends and the states are x0.
        assert_eq!(i.exit_init(), OK, "{:?}", i.log.take());
        let mut x = [0.0; 4];
        assert_eq!(i.get_real(&v.states[..4], &mut x), OK);
        assert_eq!(x, x0);
    }
}

/// Near the end of eps's range (0, 1) a central step would leave it: the derivative is
/// one-sided there and still agrees with the closed form.
#[test]
fn a_parameter_at_the_edge_of_its_range_is_differentiated_one_sided() {
    let fmu = load("init_edge");
    let i = fmu.instantiate("plant", Kind::CoSimulation, false).unwrap();
    let (eps, bias) = (1.0 - 1e-9, 0.05);
    assert_eq!(
        i.set_real(&[R.eps, R.exo.bias, R.exo.amp[0]], &[eps, bias, 0.0]),
        OK
    );
    assert_eq!(i.set_real(&[R.x0[2]], &[1.0]), OK);
    assert_eq!(i.setup(None, 0.0, None).max(i.enter_init()), OK);
    let v = Vrs::of(&PlantFmu::info());
    let d = directional(&i, &[v.derivatives[3]], &[R.eps], &[1.0]);
    let c = 1f64.cos();
    let den = 1.0 - eps * eps * c * c;
    let want = -bias * c * (1.0 + eps * eps * c * c) / (den * den);
    assert!((d[0] - want).abs() < 1e-9, "{} want {want}", d[0]);
}

/// A calculated state is not a known in Initialization Mode (section 2.2.8): refused with
/// the rule, where after initialization (Model Exchange) it is one.
#[test]
fn a_state_is_not_a_known_in_initialization_mode() {
    let fmu = load("init_state_known");
    let i = fmu
        .instantiate("plant", Kind::ModelExchange, false)
        .unwrap();
    assert_eq!(i.setup(None, 0.0, None).max(i.enter_init()), OK);
    let v = Vrs::of(&PlantFmu::info());
    let mut out = [0.0];
    // SAFETY: valid handle and arrays of the given lengths.
    let s = unsafe {
        i.fmu.lib.fmi2GetDirectionalDerivative(
            i.c,
            v.derivatives.as_ptr(),
            1,
            v.states.as_ptr(),
            1,
            [1.0].as_ptr(),
            out.as_mut_ptr(),
        )
    };
    assert_eq!(s, fmi2_host::ERROR);
    let log: Vec<String> = i.log.take().iter().map(|m| m.text.clone()).collect();
    assert!(
        log.iter()
            .any(|m| m.contains("is not a known of Initialization Mode")),
        "{log:?}"
    );
}

/// A state is an unknown only in Initialization Mode (InitialUnknowns): after it, asking
/// for the derivative of an exosystem state (w[2], a state that is not an output) is
/// refused naming what the unknowns are; in Initialization Mode it is 0 with respect to
/// an input (the states follow the parameters).
#[test]
fn a_state_is_an_unknown_only_in_initialization_mode() {
    let fmu = load("state_unknown");
    let w2 = fmu.desc.vr("w[2]").unwrap();
    let u = fmu.desc.vr("u").unwrap();
    let ask = |i: &Instance| {
        let mut out = [f64::NAN];
        // SAFETY: valid handle and arrays of length 1.
        let s = unsafe {
            i.fmu.lib.fmi2GetDirectionalDerivative(
                i.c,
                [w2].as_ptr(),
                1,
                [u].as_ptr(),
                1,
                [1.0].as_ptr(),
                out.as_mut_ptr(),
            )
        };
        (s, out[0])
    };
    let i = fmu
        .instantiate("plant", Kind::ModelExchange, false)
        .unwrap();
    assert_eq!(i.setup(None, 0.0, None).max(i.enter_init()), OK);
    assert_eq!(ask(&i), (OK, 0.0));
    assert_eq!(i.exit_init(), OK);
    let (s, _) = ask(&i);
    assert_eq!(s, fmi2_host::ERROR);
    let log: Vec<String> = i.log.take().iter().map(|m| m.text.clone()).collect();
    let want = format!("vUnknown_ref {w2} is not a Real output or a state derivative");
    assert!(log.iter().any(|m| m.contains(&want)), "{log:?}");
}

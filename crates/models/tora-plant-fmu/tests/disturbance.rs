//! The disturbance path of the plant FMU through its C ABI, against solutions written here
//! from the paper's equations (RTACmodel1-4) with F_d in closed form,
//! F_d(t) = bias + sum amp_i sin(omega_i t + phase_i): no exosystem, no code of the FMU.

#![allow(clippy::unwrap_used)]

use fmi2_export::Model;
use fmi2_host::{ERROR, Fmu, Instance, Kind, OK};
use tora_plant::PlantFmu;

/// The value references, as the table hands them out.
static R: std::sync::LazyLock<tora_plant::Refs> =
    std::sync::LazyLock::new(<PlantFmu as fmi2_export::Model>::refs);

fn load(tag: &str) -> Fmu {
    fmi2_testkit::load::<PlantFmu>(tag).unwrap()
}

/// A disturbance: (bias, [(omega, amp, phase)]).
struct Dist {
    bias: f64,
    freqs: Vec<(f64, f64, f64)>,
}

impl Dist {
    fn at(&self, t: f64) -> f64 {
        self.bias
            + self
                .freqs
                .iter()
                .map(|(w, a, p)| a * (w * t + p).sin())
                .sum::<f64>()
    }
    fn set(&self, i: &Instance) {
        let n = self.freqs.len();
        assert_eq!(i.set_real(&[R.exo.bias], &[self.bias]), OK);
        assert_eq!(i.set_integer(&[R.exo.n_freq], &[n as i32]), OK);
        for (k, (w, a, p)) in self.freqs.iter().enumerate() {
            let k = k as u32;
            assert_eq!(
                i.set_real(
                    &[
                        R.exo.omega[k as usize],
                        R.exo.amp[k as usize],
                        R.exo.phase[k as usize]
                    ],
                    &[*w, *a, *p]
                ),
                OK
            );
        }
    }
}

/// x1' = x2, x2' = -x1 + eps sin x3 + F_d, x3' = x4,
/// x4' = u - eps cos x3 / (1 - eps^2 cos^2 x3) F_d, with u = 0 and eps = 0.2.
fn rhs(d: &Dist, t: f64, x: &[f64; 4]) -> [f64; 4] {
    let eps = 0.2;
    let f = d.at(t);
    let c = x[2].cos();
    [
        x[1],
        -x[0] + eps * x[2].sin() + f,
        x[3],
        -eps * c / (1.0 - eps * eps * c * c) * f,
    ]
}

/// Classical RK4 with step dt (time-dependent right-hand side), from 0 to t_end.
fn rk4(d: &Dist, t_end: f64, dt: f64) -> [f64; 4] {
    let n = (t_end / dt).round() as usize;
    fmi2_testkit::derivatives::rk4(|t, x| rhs(d, t, x), [0.0; 4], t_end, n)
}

/// A nonzero bias acts at its full value (a frozen bias state read as 0 in the last
/// stage would make it act as about 0.909 of itself).
#[test]
fn a_bias_acts_at_its_full_value_against_an_independent_solution() {
    let d = Dist {
        bias: 0.05,
        freqs: vec![(2.0, 0.02, 0.0)],
    };
    let want = rk4(&d, 20.0, 1e-3);
    for h in [0.01f64, 0.1, 1.0] {
        let fmu = load(&format!("bias{h}"));
        let i = fmu.instantiate("plant", Kind::CoSimulation, false).unwrap();
        d.set(&i);
        assert_eq!(i.init(Some(1e-10), None), OK);
        let n = (20.0 / h).round() as usize;
        for k in 0..n {
            assert_eq!(i.do_step(k as f64 * h, h), OK);
        }
        let mut x = [0.0; 4];
        assert_eq!(i.get_real(&R.x, &mut x), OK);
        let err = fmi2_testkit::compare::worst((0..4).map(|j| (x[j] - want[j]).abs()));
        eprintln!("bias 0.05, h = {h}: max |x - x_ref| at t = 20: {err:.2e}");
        assert!(err < 1e-8, "h = {h}: {x:?} vs {want:?}");
    }
}

/// With bias 1 a long step is cheap: the integrator's step count stays small (a
/// constant disturbance must not cost millions of internal steps and a discard).
#[test]
fn a_large_bias_takes_few_internal_steps() {
    let info = PlantFmu::info();
    let mut values = fmi2_export::Values::start(&info);
    values.set_real_at(R.exo.bias.vr(), 1.0);
    let model = PlantFmu::build(&PlantFmu::refs(), &values, &mut Vec::new()).unwrap();
    let n = info.states().len();
    let mut x = vec![0.0; n];
    Model::initial_state(&model, 0.0, &values, &mut x);
    let mut active = vec![true; n];
    Model::active_states(&model, &mut active);
    let mut solver = ode::Dopri5::new(n, 1e-8, 1e-8);
    solver.set_active(&active);
    let r =
        fmu_core::model::integrate_held(&model, &info, &mut solver, (0.0, 10.0), &mut x, &values);
    assert!(r.is_ok(), "{r:?}");
    assert!(solver.stats.accepted < 2_000, "{:?}", solver.stats);
    // And through the C ABI: one doStep over 10 s succeeds.
    let fmu = load("bias1");
    let i = fmu.instantiate("plant", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.set_real(&[R.exo.bias], &[1.0]), OK);
    assert_eq!(i.init(None, None), OK);
    assert_eq!(i.do_step(0.0, 10.0), OK);
}

/// In Co-Simulation F_d is the closed form to 1e-12 at any communication step,
/// tolerance and horizon (the exosystem is advanced by its exact flow, not integrated).
#[test]
fn the_disturbance_is_exact_at_a_large_step_a_loose_tolerance_and_a_long_horizon() {
    let d = Dist {
        bias: 0.01,
        freqs: vec![(2.0, 0.02, 0.3), (1.5, 0.02, -1.0), (0.37, 0.5, 2.0)],
    };
    let fmu = load("exact");
    let i = fmu.instantiate("plant", Kind::CoSimulation, false).unwrap();
    d.set(&i);
    assert_eq!(i.init(Some(1e-6), None), OK);
    let mut worst: f64 = 0.0;
    for k in 0..10_000 {
        let t = f64::from(k);
        assert_eq!(i.do_step(t, 1.0), OK);
        let f = i.real("F_d");
        worst = fmi2_testkit::compare::max_nan(worst, (f - d.at(t + 1.0)).abs());
    }
    eprintln!("h = 1, tol 1e-6, 1e4 s: max |F_d - closed form| = {worst:.2e}");
    assert!(worst < 1e-12, "{worst:e}");
}

/// The documented formula holds in absolute time from any start time, in both
/// interfaces.
#[test]
fn the_disturbance_follows_absolute_time_from_any_start_time() {
    let d = Dist {
        bias: 0.0,
        freqs: vec![(2.0, 0.02, 0.4)],
    };
    let fmu = load("start");
    for kind in [Kind::CoSimulation, Kind::ModelExchange] {
        let i = fmu.instantiate("plant", kind, false).unwrap();
        d.set(&i);
        assert_eq!(i.setup(None, 5.0, None), OK);
        assert_eq!(i.enter_init(), OK);
        assert_eq!(i.exit_init(), OK);
        let f = i.real("F_d");
        assert!(
            (f - d.at(5.0)).abs() < 1e-15,
            "{kind:?}: F_d(5) = {f} vs {}",
            d.at(5.0)
        );
        if kind == Kind::CoSimulation {
            assert_eq!(i.do_step(5.0, 0.5), OK);
            assert!((i.real("F_d") - d.at(5.5)).abs() < 1e-14);
        }
    }
}

/// Time never runs backwards; a step that would end before the FMU's time is
/// refused, one within rounding of the FMU's time ends on the master's clock.
#[test]
fn time_never_runs_backwards_on_an_accepted_step() {
    let fmu = load("backwards");
    let i = fmu.instantiate("plant", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.setup(None, 1000.0, None), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.exit_init(), OK);
    assert_eq!(i.do_step(1000.0 - 5e-7, 1e-7), ERROR);
    let m = i.log.take();
    assert!(
        m.iter()
            .any(|m| m.text.contains("time cannot run backwards")),
        "{m:?}"
    );
    // Within rounding of the FMU's time: accepted, and the step ends at ccp + h.
    let j = fmu
        .instantiate("plant2", Kind::CoSimulation, false)
        .unwrap();
    assert_eq!(j.setup(None, 1000.0, None), OK);
    assert_eq!(j.enter_init(), OK);
    assert_eq!(j.exit_init(), OK);
    let ccp = 1000.0 - 2e-10;
    assert_eq!(j.do_step(ccp, 0.01), OK);
    let (_, t) = j.last_successful_time();
    assert_eq!(t, ccp + 0.01);
    assert!(t > 1000.0);
}

/// The nominals of the exosystem states are their amplitudes (and |bias|), so
/// that an importer's absolute tolerance (rtol x nominal) fits them.
#[test]
fn state_nominals_follow_the_disturbance_scale() {
    let d = Dist {
        bias: -0.05,
        freqs: vec![(2.0, 0.02, 0.0), (1.5, 0.3, 0.0)],
    };
    let fmu = load("nominals");
    let i = fmu
        .instantiate("plant", Kind::ModelExchange, false)
        .unwrap();
    d.set(&i);
    assert_eq!(i.init(None, None), OK);
    let n = PlantFmu::info().states().len();
    let mut nom = vec![0.0; n];
    // SAFETY: valid handle, array of the FMU's number of states.
    let s = unsafe {
        fmu.lib
            .fmi2GetNominalsOfContinuousStates(i.c, nom.as_mut_ptr(), n)
    };
    assert_eq!(s, OK);
    assert_eq!(&nom[..4], &[1.0; 4]);
    assert_eq!(&nom[4..9], &[0.05, 0.02, 0.02, 0.3, 0.3]);
    assert!(nom[9..].iter().all(|v| *v == 1.0), "{nom:?}");
}

/// README (inputs, parameters): F_ext adds to F_d over a whole step (held: set once, one
/// step of 2), from the initial state x0. With eps = 1e-12 and no exosystem the cart is
/// x1'' = -x1 + F_ext and the rotor turns freely: x1 = F + (x1_0 - F) cos t + x2_0 sin t,
/// x3 = x3_0 + x4_0 t.
#[test]
fn f_ext_acts_over_the_step_from_x0() {
    let fmu = load("f_ext");
    let i = fmu.instantiate("plant", Kind::CoSimulation, false).unwrap();
    let x0 = [0.3, -0.1, 0.2, 0.1];
    assert_eq!(i.set_real(&[R.eps, R.exo.amp[0]], &[1e-12, 0.0]), OK);
    assert_eq!(i.set_real(&R.x0, &x0), OK);
    assert_eq!(i.init(Some(1e-12), None), OK);
    let mut x = [0.0; 4];
    assert_eq!(i.get_real(&R.x, &mut x), OK);
    assert_eq!(x, x0, "the initial state is x0");
    let f = 0.5;
    assert_eq!(i.set_real(&[R.f_ext], &[f]), OK);
    let mut f_d = [0.0];
    assert_eq!(i.get_real(&[R.f_d], &mut f_d), OK);
    assert_eq!(f_d[0], f, "F_d includes F_ext at once");
    assert_eq!(i.do_step(0.0, 2.0), OK);
    assert_eq!(i.get_real(&R.x, &mut x), OK);
    let t: f64 = 2.0;
    let want = [
        f + (x0[0] - f) * t.cos() + x0[1] * t.sin(),
        -(x0[0] - f) * t.sin() + x0[1] * t.cos(),
        x0[2] + x0[3] * t,
        x0[3],
    ];
    let err = fmi2_testkit::compare::worst(x.iter().zip(&want).map(|(a, b)| (a - b).abs()));
    assert!(err < 1e-9, "x(2) = {x:?}, closed form {want:?}: {err:e}");
}

/// An FMU state taken with two disturbance frequencies and set into the instance after it
/// was reset and initialized with one brings its second frequency back: the model is
/// rebuilt from the state's parameters, with the integrator's memory (its active states
/// among it), so the run goes on bitwise as one that had two frequencies throughout.
#[test]
fn a_state_with_more_frequencies_brings_them_back() {
    let fmu = load("unfreeze");
    let two = Dist {
        bias: 0.0,
        freqs: vec![(2.0, 0.02, 0.0), (1.5, 0.05, 0.3)],
    };
    let one = Dist {
        bias: 0.0,
        freqs: vec![(2.0, 0.02, 0.0)],
    };
    let run = |i: &Instance, from: u32, to: u32| {
        for k in from..to {
            assert_eq!(i.do_step(f64::from(k) * 0.1, 0.1), OK);
        }
        ["x1", "x2", "x3", "x4"].map(|n| i.real(n).to_bits())
    };
    let straight = fmu
        .instantiate("straight", Kind::CoSimulation, false)
        .unwrap();
    two.set(&straight);
    assert_eq!(straight.init(None, None), OK);
    run(&straight, 0, 50);
    let want = run(&straight, 50, 100);

    let i = fmu
        .instantiate("restored", Kind::CoSimulation, false)
        .unwrap();
    two.set(&i);
    assert_eq!(i.init(None, None), OK);
    run(&i, 0, 50);
    let mut s = std::ptr::null_mut();
    assert_eq!(i.get_state(&mut s), OK);
    assert_eq!(i.reset(), OK);
    one.set(&i);
    assert_eq!(i.init(None, None), OK);
    assert_eq!(i.set_state(s), OK);
    assert_eq!(run(&i, 50, 100), want);
    assert_eq!(i.free_state(&mut s), OK);
}

//! The controller FMU under misuse, through its C ABI: every call in every state, random
//! call sequences, design checks with their messages, threads.
#![allow(clippy::unwrap_used)]

use fmi2_export::Model;
use fmi2_export::state_machine::RULES;
use fmi2_host::{DISCARD, ERROR, Fmu, Instance, Kind, OK, WARNING};
use fmi2_testkit::Spec;
use tora_ctrl::CtrlFmu;

/// The value references, as the table hands them out.
static V: std::sync::LazyLock<tora_ctrl::Refs> =
    std::sync::LazyLock::new(<CtrlFmu as fmi2_export::Model>::refs);

fn load(tag: &str) -> Fmu {
    fmi2_testkit::load::<CtrlFmu>(tag).unwrap()
}

fn fail_step(i: &Instance) -> u32 {
    assert_eq!(i.set_real(&[V.x[3]], &[1e308]), OK);
    i.do_step(0.0, 1e6)
}

/// The conformance run's view of the model, from its table.
fn spec() -> Spec {
    Spec {
        input: V.x[0].vr(),
        input_value: 0.01,
        output: V.u.vr(),
        n_states: <CtrlFmu as fmi2_export::Model>::info().states().len(),
        boolean: None,
        fail_step,
    }
}

#[test]
fn every_call_in_every_state_both_interfaces() {
    let n = fmi2_testkit::conformance::both_interfaces(&load("table"), &spec());
    assert_eq!(n, 2 * 6 * RULES.len());
}

#[test]
fn random_call_sequences_never_crash_or_give_nan() {
    let fmu = load("random");
    let vrs: Vec<u32> = CtrlFmu::info()
        .variables
        .iter()
        .filter(|v| v.is_real())
        .map(|v| v.vr)
        .collect();
    let c = fmi2_testkit::random::run(
        &fmu,
        &spec(),
        &vrs,
        fmi2_testkit::random::cases(150),
        60,
        0x6374_726c,
    );
    eprintln!("controller random sequences: {c:?}");
    assert!(c.ok_steps > 100, "{c:?}");
}

fn messages(i: &Instance) -> String {
    i.log
        .take()
        .iter()
        .map(|m| m.text.clone())
        .collect::<Vec<_>>()
        .join(" | ")
}

/// Set Reals before initialization and return the status of initialization and its log.
fn init_with(fmu: &Fmu, set: &[(fmu_core::RealRef, f64)]) -> (u32, String) {
    let i = fmu.instantiate("c", Kind::CoSimulation, false).unwrap();
    for (vr, v) in set {
        assert_eq!(i.set_real(&[*vr], &[*v]), OK, "{}", messages(&i));
    }
    let s = i.init(None, None);
    let m = messages(&i);
    // The instance is reusable after reset.
    assert_eq!(i.reset(), OK);
    assert_eq!(i.init(None, None), OK);
    (s, m)
}

#[test]
fn design_checks_fail_initialization_with_their_reason() {
    let fmu = load("design");
    // A value the XML's range excludes is refused at the set, naming the range the XML
    // declares (a > 0: min is the smallest positive double).
    {
        let (vr, name) = (V.ctrl.a, "a");
        let i = fmu.instantiate("c", Kind::CoSimulation, false).unwrap();
        assert_eq!(i.set_real(&[vr], &[0.0]), DISCARD);
        let m = messages(&i);
        assert!(
            m.contains(&format!("{name} = 0 refused: outside its range (0, inf)")),
            "{m}"
        );
        assert_eq!(i.set_real(&[vr], &[5e-324]), OK, "{}", messages(&i));
    }
    // An internal-model frequency may be 0 where it is unused (omega[2] of case 1): an
    // active one is checked when the design is built.
    let cases: [(&[(fmu_core::RealRef, f64)], &str); 5] = [
        (
            &[(V.ctrl.omega[0], 1.0)],
            "omega[1] = 1 is not allowed: any frequency but 1",
        ),
        (
            &[(V.ctrl.omega[0], 0.0)],
            "omega[1] = 0 is not allowed: > 0",
        ),
        (&[(V.ctrl.k[2], 1.0)], "max Re eig(A) ="),
        (&[(V.ctrl.k[3], 0.5), (V.ctrl.k[2], 0.3)], "max Re eig(A) ="),
        // With A Hurwitz, Proposition 1's gains leave A_a Hurwitz for every frequency but
        // 1 (Remark 5): what the A_a check can refuse is a margin at rounding level.
        (
            &[(V.ctrl.omega[0], 1.0 + 1.5e-6)],
            "an internal model making A_a Hurwitz by more than rounding",
        ),
    ];
    for (set, want) in cases {
        let (s, m) = init_with(&fmu, set);
        assert_eq!(s, ERROR, "{want}: {m}");
        assert!(m.contains(want), "{want}: {m}");
    }
}

#[test]
fn an_explicit_b_above_the_bound_warns_with_the_bound() {
    let fmu = load("b");
    let (s, m) = init_with(&fmu, &[(V.ctrl.b, 1.5)]);
    assert_eq!(s, WARNING, "{m}");
    assert!(m.contains("bound 2(1 - 2|r|/pi) = 1"), "{m}");
}

#[test]
fn a_new_reference_that_breaks_the_bound_of_an_explicit_b_warns() {
    let fmu = load("b-r");
    let i = fmu.instantiate("c", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.set_real(&[V.ctrl.b], &[0.9]), OK);
    assert_eq!(i.init(None, None), OK);
    // The bound at r = 0.5 is 1; at r = 0.8 it is 2(1 - 1.6/pi) = 0.98..., at r = 1.0 0.727.
    assert_eq!(i.set_real(&[V.reference], &[0.8]), OK);
    assert_eq!(i.set_real(&[V.reference], &[1.0]), WARNING);
    assert!(messages(&i).contains("bound 2(1 - 2|r|/pi) = 0.72"));
    // Setting the same r again does not repeat the warning.
    assert_eq!(i.set_real(&[V.reference], &[1.0]), OK);
    assert_eq!(i.do_step(0.0, 0.1), OK);
}

#[test]
fn reference_and_inputs_are_checked_when_set() {
    let fmu = load("inputs");
    let i = fmu.instantiate("c", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(None, None), OK);
    assert_eq!(
        i.set_real(&[V.reference], &[core::f64::consts::FRAC_PI_2]),
        DISCARD
    );
    assert!(messages(&i).contains("r = 1.5707963267948966 refused: outside its range (-1.5707963267948966, 1.5707963267948966)"));
    assert_eq!(i.set_real(&[V.x[2]], &[f64::NAN]), DISCARD);
    assert!(messages(&i).contains("x3 = NaN refused"));
    assert_eq!(i.set_real(&[V.reference], &[-0.3]), OK);
    assert_eq!(i.do_step(0.0, 0.1), OK);
    assert!(i.real("u").is_finite());
}

#[test]
fn sixteen_threads_match_sequential_runs_bitwise() {
    let fmu = load("threads");
    fn setup(i: &Instance, k: usize) {
        assert_eq!(i.set_real(&[V.x[2]], &[0.02 * k as f64]), OK);
    }
    let n = fmi2_testkit::threads::parallel_equals_sequential(&fmu, 16, setup, &[V.u], 500, 0.01);
    assert_eq!(n, 16 * 500);
}

#[test]
fn every_parameter_and_input_refuses_non_finite_and_out_of_range_values_by_name() {
    let n = fmi2_testkit::values::every_real_refuses_bad_values(
        &load("values"),
        &tora_ctrl::CtrlFmu::info(),
    );
    assert!(n > 30, "{n}");
}

/// A design whose margin is at rounding level is refused with the
/// margin; a design that settles only after 10^4 time units is a warning.
#[test]
fn a_marginal_design_is_refused_and_a_slow_one_warned() {
    let fmu = load("margin");
    let (s, m) = init_with(&fmu, &[(V.ctrl.omega[0], 1.000002)]);
    assert_eq!(s, ERROR, "{m}");
    assert!(m.contains("max Re eig(A_a) = -2.8"), "{m}");
    let (s, m) = init_with(&fmu, &[(V.ctrl.omega[0], 1.01)]);
    assert_eq!(s, WARNING, "{m}");
    assert!(m.contains("settling takes about"), "{m}");
}

/// Reading u in Initialization Mode with an invalid design is
/// fmi2Discard and leaves the instance alive, so the corrected value can be applied.
#[test]
fn reading_u_during_initialization_with_a_bad_design_is_not_fatal() {
    let fmu = load("init-get");
    let i = fmu.instantiate("c", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.setup(None, 0.0, None), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.set_real(&[V.ctrl.omega[0]], &[1.0]), OK);
    let mut u = [0.0];
    assert_eq!(i.get_real(&[V.u], &mut u), DISCARD);
    let m = messages(&i);
    assert!(m.contains("omega[1] = 1 is not allowed"), "{m}");
    assert_eq!(i.set_real(&[V.ctrl.omega[0]], &[2.0]), OK);
    assert_eq!(i.get_real(&[V.u], &mut u), OK);
    assert_eq!(i.exit_init(), OK);
    assert_eq!(i.do_step(0.0, 0.01), OK);
}

/// README: b = 0 selects the paper's rule b = 0.75 * 2(1 - 2|r|/pi), recomputed when r
/// changes. In Model Exchange the outputs are a function of the states, inputs and
/// parameters, so with the same states set after r changed from 0.5 to 1.2, the controller
/// with the rule gives bitwise the outputs of one with the explicit b of the rule at 1.2, and
/// not those of one with the rule's value at 0.5.
#[test]
fn the_rule_for_b_is_recomputed_when_r_changes() {
    let fmu = load("b-rule");
    let rule = |r: f64| 0.75 * 2.0 * (1.0 - 2.0 * r.abs() / core::f64::consts::PI);
    let n = CtrlFmu::info().states().len();
    let z: Vec<f64> = (0..n).map(|k| 0.01 * ((k % 5) as f64 - 2.0)).collect();
    let run = |b: f64| {
        let i = fmu.instantiate("c", Kind::ModelExchange, false).unwrap();
        assert_eq!(i.set_real(&[V.ctrl.b], &[b]), OK);
        assert_eq!(i.set_real(&V.x, &[0.1, -0.05, 0.2, 0.03]), OK);
        assert_eq!(i.init(None, None), OK);
        // SAFETY: valid handle, n states.
        unsafe {
            assert_eq!(i.fmu.lib.fmi2EnterContinuousTimeMode(i.c), OK);
            assert_eq!(i.fmu.lib.fmi2SetContinuousStates(i.c, z.as_ptr(), n), OK);
        }
        // An explicit b above the new bound (the rule's value at 0.5) warns; the rule does not.
        let s = i.set_real(&[V.reference], &[1.2]);
        assert_eq!(s, if b > rule(1.2) { WARNING } else { OK });
        let mut out = [0.0; 2];
        assert_eq!(i.get_real(&[V.u, V.v_s], &mut out), OK);
        out
    };
    let (by_rule, explicit_new, explicit_old) = (run(0.0), run(rule(1.2)), run(rule(0.5)));
    assert_eq!(by_rule, explicit_new);
    assert!(
        (by_rule[1] - explicit_old[1]).abs() > 1e-6,
        "{by_rule:?} {explicit_old:?}"
    );
}

/// An FMU state taken with a two-frequency internal model and set into the instance after
/// it was reset and initialized with one: the model is rebuilt from the state's
/// parameters and the integrator's inactive states recomputed for it (the second
/// frequency's slots of w hat and xi move again), so the run goes on bitwise as one that
/// had two frequencies throughout.
#[test]
fn a_state_with_more_frequencies_brings_their_states_back() {
    let fmu = load("unfreeze");
    let set_freqs = |i: &Instance, n: i32| {
        assert_eq!(i.set_integer(&[V.ctrl.n_freq], &[n]), OK);
        assert_eq!(i.set_real(&[V.ctrl.omega[1]], &[1.5]), OK);
    };
    let run = |i: &Instance, from: u32, to: u32| {
        for k in from..to {
            let t = f64::from(k) * 0.1;
            // A measurement that excites every mode of the observers.
            let x = [0.1 * t.sin(), 0.05 * t.cos(), 0.3 + 0.01 * t, 0.02];
            assert_eq!(i.set_real(&V.x, &x), OK);
            assert_eq!(i.do_step(t, 0.1), OK);
        }
        let mut z = vec![0.0; 8];
        let vrs = [
            V.ctrl.w_hat[2],
            V.ctrl.w_hat[3],
            V.ctrl.xi[3],
            V.ctrl.xi[4],
            V.u,
            V.f_d_hat,
            V.e_p,
            V.v,
        ];
        assert_eq!(i.get_real(&vrs, &mut z), OK);
        z.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    };
    let straight = fmu
        .instantiate("straight", Kind::CoSimulation, false)
        .unwrap();
    set_freqs(&straight, 2);
    assert_eq!(straight.init(None, None), OK);
    run(&straight, 0, 30);
    let want = run(&straight, 30, 60);

    let i = fmu
        .instantiate("restored", Kind::CoSimulation, false)
        .unwrap();
    set_freqs(&i, 2);
    assert_eq!(i.init(None, None), OK);
    run(&i, 0, 30);
    let mut s = std::ptr::null_mut();
    assert_eq!(i.get_state(&mut s), OK);
    assert_eq!(i.reset(), OK);
    set_freqs(&i, 1);
    assert_eq!(i.init(None, None), OK);
    assert_eq!(i.set_state(s), OK);
    assert_eq!(run(&i, 30, 60), want);
    assert_eq!(i.free_state(&mut s), OK);
}

/// The declared state blocks sit where the controller's equations read them, and a block
/// declared elsewhere is caught by name (the check a reordered declaration would fail).
#[test]
fn the_state_blocks_are_where_the_equations_read_them() {
    assert_eq!(V.ctrl.blocks.check(), Ok(()));
    for (what, shift) in [("w_hat", 0), ("x4_hat", 1), ("xi", 2), ("x_s", 3)] {
        let mut b = V.ctrl.blocks;
        match shift {
            0 => b.w_hat.start += 1,
            1 => b.x4_hat.start += 1,
            2 => b.xi.start -= 1,
            _ => b.x_s.start += 1,
        }
        let e = b.check().unwrap_err();
        assert!(
            e.contains(&format!("the states {what} are declared at")),
            "{e}"
        );
    }
}

/// The start values are the paper's Section 4 design (case 1): the internal model's one
/// frequency 2, the other slots 0, eps 0.2, a 1, K = (0, -eps, -1, -2), l1 = l2 = 10.
#[test]
fn the_start_values_are_the_papers_design() {
    let fmu = load("defaults");
    let i = fmu.instantiate("ctrl", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.setup(None, 0.0, None).max(i.enter_init()), OK);
    let names = [
        "omega[1]", "omega[2]", "omega[8]", "eps", "a", "K[1]", "K[2]", "K[3]", "K[4]", "l1", "l2",
    ];
    let want = [2.0, 0.0, 0.0, 0.2, 1.0, 0.0, -0.2, -1.0, -2.0, 10.0, 10.0];
    for (n, w) in names.iter().zip(want) {
        assert_eq!(i.real(n), w, "{n}");
    }
}

//! The layer through its C ABI: stepping accuracy, lazy feedthrough, instantiation
//! checks, parameter rules, panics, reset.

mod common;

use fmi2_host::{DISCARD, ERROR, Kind, OK, WARNING};
use fmi2_testkit::derivatives::directional;

/// The value references, as the table hands them out.
static R: std::sync::LazyLock<testmodel::Refs> =
    std::sync::LazyLock::new(<testmodel::Oscillator as fmi2_export::Model>::refs);

#[test]
fn co_simulation_follows_the_closed_form_and_lands_on_every_point() {
    let fmu = common::load("cs");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(Some(1e-10), None), OK);
    let h = 1e-3;
    let mut t = 0.0;
    for _ in 0..10_000 {
        assert_eq!(i.do_step(t, h), OK);
        t += h;
    }
    // x0 = 1, omega = 1, u = 0: x = cos t.
    let x = i.real("x");
    assert!((x - t.cos()).abs() < 1e-8, "x {x} vs {}", t.cos());
    let (s, lst) = i.last_successful_time();
    assert_eq!(s, OK);
    assert_eq!(lst, t);
}

#[test]
fn feedthrough_output_sees_the_input_at_once() {
    let fmu = common::load("ft");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(None, None), OK);
    assert_eq!(i.set_real(&[R.u], &[2.0]), OK);
    let mut v = [0.0; 2];
    assert_eq!(i.get_real(&[R.x, R.y], &mut v), OK);
    assert_eq!(v[1], v[0] + 0.5 * 2.0);
    // A tunable parameter changes the output at once too.
    assert_eq!(i.set_real(&[R.k], &[3.0]), OK);
    assert_eq!(i.get_real(&[R.x, R.y], &mut v), OK);
    assert_eq!(v[1], v[0] + 3.0 * 2.0);
}

#[test]
fn a_wrong_guid_and_an_empty_instance_name_are_refused_with_a_message() {
    let fmu = common::load("inst");
    let uri = fmu.resource_uri();
    let (e, m) = fmu
        .instantiate_with("a", Kind::CoSimulation, "{bad}", Some(&uri), false)
        .err()
        .unwrap();
    assert!(
        m.iter()
            .any(|m| m.text.contains("fmuGUID") && m.status == ERROR),
        "{e}"
    );
    let (_, m) = fmu
        .instantiate_with("", Kind::CoSimulation, &fmu.desc.guid, Some(&uri), false)
        .err()
        .unwrap();
    assert!(m.iter().any(|m| m.text.contains("instanceName")), "{m:?}");
}

#[test]
fn out_of_range_and_non_finite_values_are_discarded_with_the_name() {
    let fmu = common::load("range");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.set_real(&[R.omega], &[-1.0]), DISCARD);
    let m = i.log.take();
    assert!(
        m.iter()
            .any(|m| m.text.contains("omega = -1") && m.text.contains("[0, 1000]")),
        "{m:?}"
    );
    assert_eq!(i.set_real(&[R.u], &[f64::NAN]), DISCARD);
    assert!(i.log.take().iter().any(|m| m.text.contains("u = NaN")));
    // The model's own check runs when initialization ends.
    assert_eq!(i.set_real(&[R.omega], &[0.0]), OK);
    assert_eq!(i.init(None, None), ERROR);
    assert!(
        i.log
            .take()
            .iter()
            .any(|m| m.text.contains("omega = 0 is not allowed"))
    );
    // Reset returns to the start values; the instance is usable again.
    assert_eq!(i.reset(), OK);
    assert_eq!(i.init(None, None), OK);
    assert_eq!(i.real("omega"), 1.0);
}

#[test]
fn fixed_parameters_are_refused_after_initialization() {
    let fmu = common::load("fixed");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(None, None), OK);
    assert_eq!(i.set_real(&[R.x0], &[2.0]), ERROR);
    assert!(
        i.log
            .take()
            .iter()
            .any(|m| m.text.contains("x0 is a fixed parameter"))
    );
    // After fmi2Error only getters, reset and free are allowed.
    assert_eq!(i.do_step(0.0, 0.1), ERROR);
    assert!(
        i.log
            .take()
            .iter()
            .any(|m| m.text.contains("not allowed in state Error"))
    );
    assert!(i.real("x").is_finite());
}

/// README: a currentCommunicationPoint within 1e-9 max(|t|, 1) of the FMU's time is
/// accepted, one just outside is refused, at both scales of the window.
#[test]
fn the_communication_point_window_has_its_documented_edge() {
    let fmu = common::load("window");
    for (start, edge) in [(0.0, 1e-9), (1000.0, 1e-6)] {
        // At t = 0 the edge itself is representable: "within" includes it.
        let exact = (start == 0.0).then_some((edge, OK));
        for (k, (offset, want)) in [(0.99 * edge, OK), (1.01 * edge, ERROR)]
            .into_iter()
            .chain(exact)
            .enumerate()
        {
            let i = fmu
                .instantiate(&format!("w{start}-{k}"), Kind::CoSimulation, false)
                .unwrap();
            assert_eq!(i.setup(None, start, None), OK);
            assert_eq!(i.enter_init(), OK);
            assert_eq!(i.exit_init(), OK);
            assert_eq!(
                i.do_step(start + offset, 0.5),
                want,
                "start {start}, offset {offset:e}"
            );
            if want == ERROR {
                assert!(
                    i.log
                        .take()
                        .iter()
                        .any(|m| m.text.contains("is not the FMU's time"))
                );
            }
        }
    }
}

/// A step may end past stopTime by 1e-9 max(|stopTime|, 1) (the master's rounding), the
/// edge included, and not further.
#[test]
fn the_stop_time_window_has_its_edge() {
    let fmu = common::load("stop");
    for (stop, h, want) in [
        (1.0, 1.0 + 1e-9, OK),
        (1.0, 1.0 + 3e-9, ERROR),
        (10.0, 10.0 + 5e-9, OK),
        (10.0, 10.0 + 2e-8, ERROR),
        (10.0, 10.0, OK),
    ] {
        let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
        assert_eq!(i.init(None, Some(stop)), OK);
        assert_eq!(i.do_step(0.0, h), want, "stop {stop}, step to {h}");
        if want == ERROR {
            let log = i.log.take();
            assert!(
                log.iter().any(|m| m.text.contains("past stopTime")),
                "{log:?}"
            );
        }
    }
}

#[test]
fn step_rules_are_enforced() {
    let fmu = common::load("steps");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(None, Some(1.0)), OK);
    assert_eq!(i.do_step(0.0, 0.5), OK);
    // Variable step sizes are fine; a step past stopTime is not.
    assert_eq!(i.do_step(0.5, 0.25), OK);
    assert_eq!(i.do_step(0.75, 0.5), ERROR);
    assert!(
        i.log
            .take()
            .iter()
            .any(|m| m.text.contains("past stopTime"))
    );
    let i = fmu.instantiate("osc2", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(None, None), OK);
    assert_eq!(i.do_step(0.3, 0.1), ERROR);
    assert!(
        i.log
            .take()
            .iter()
            .any(|m| m.text.contains("is not the FMU's time"))
    );
    let i = fmu.instantiate("osc3", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(None, None), OK);
    assert_eq!(i.do_step(0.0, 0.0), ERROR);
    assert!(
        i.log
            .take()
            .iter()
            .any(|m| m.text.contains("communicationStepSize = 0"))
    );
}

#[test]
fn a_diverging_step_is_discarded_with_the_last_successful_time() {
    let fmu = common::load("diverge");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(None, None), OK);
    assert_eq!(i.do_step(0.0, 1.0), OK);
    assert_eq!(i.set_real(&[R.u], &[1e308]), OK);
    assert_eq!(i.do_step(1.0, 1e6), DISCARD);
    let (s, t) = i.last_successful_time();
    assert_eq!(s, OK);
    assert!((1.0..1e6).contains(&t), "{t}");
    assert!(i.real("x").is_finite());
    assert!(
        i.log
            .take()
            .iter()
            .any(|m| m.status == DISCARD && m.text.contains("fmi2LastSuccessfulTime"))
    );
    // Step failed: no more steps, but terminate and reset are fine.
    assert_eq!(i.do_step(t, 1.0), ERROR);
}

#[test]
fn an_injected_panic_is_an_error_and_the_host_survives() {
    let fmu = common::load("panic");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(None, None), OK);
    assert_eq!(i.set_boolean(&[R.panic], &[true]), OK);
    assert_eq!(i.do_step(0.0, 0.1), ERROR);
    let m = i.log.take();
    assert!(
        m.iter()
            .any(|m| m.status == ERROR && m.text.contains("injected panic")),
        "{m:?}"
    );
    assert_eq!(i.do_step(0.0, 0.1), ERROR);
    assert_eq!(i.reset(), OK);
    assert_eq!(i.init(None, None), OK);
    assert_eq!(i.do_step(0.0, 0.1), OK);
}

#[test]
fn model_exchange_gives_states_and_derivatives() {
    let fmu = common::load("me");
    let i = fmu.instantiate("osc", Kind::ModelExchange, false).unwrap();
    assert_eq!(i.init(None, None), OK);
    let l = &fmu.lib;
    let mut x = [0.0; 2];
    let mut dx = [0.0; 2];
    // SAFETY: valid handle and arrays.
    unsafe {
        assert_eq!(l.fmi2EnterContinuousTimeMode(i.c), OK);
        assert_eq!(l.fmi2GetContinuousStates(i.c, x.as_mut_ptr(), 2), OK);
        assert_eq!(x, [1.0, 0.0]);
        assert_eq!(l.fmi2SetContinuousStates(i.c, [0.5, 2.0].as_ptr(), 2), OK);
        assert_eq!(l.fmi2GetDerivatives(i.c, dx.as_mut_ptr(), 2), OK);
        assert_eq!(dx, [2.0, -0.5]);
        assert_eq!(l.fmi2GetDerivatives(i.c, dx.as_mut_ptr(), 3), ERROR);
    }
    assert!(i.log.take().iter().any(|m| m.text.contains("nx = 3")));
    let _ = WARNING;
}

#[test]
fn null_handles_and_null_arrays_are_refused_without_a_crash() {
    let fmu = common::load("null");
    let l = &fmu.lib;
    // SAFETY: deliberately bad arguments; the FMU must refuse them.
    unsafe {
        assert_eq!(l.fmi2DoStep(std::ptr::null_mut(), 0.0, 0.1, 1), ERROR);
        let mut junk = [0u64; 64];
        assert_eq!(l.fmi2Terminate(junk.as_mut_ptr().cast()), ERROR);
        let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
        assert_eq!(i.init(None, None), OK);
        assert_eq!(
            l.fmi2GetReal(i.c, std::ptr::null(), 0, std::ptr::null_mut()),
            OK
        );
        assert_eq!(
            l.fmi2GetReal(i.c, std::ptr::null(), 2, std::ptr::null_mut()),
            ERROR
        );
        // The message names the call once (a message that starts with it gets no prefix).
        let log = i.log.take();
        assert!(
            log.iter().any(|m| m.text.starts_with(
                "fmi2GetReal: argument vr or value is NULL (or misaligned) with length 2"
            ) && m.text.matches("fmi2GetReal").count() == 1),
            "{log:?}"
        );
    }
}

#[test]
fn the_logger_is_called_only_for_enabled_categories() {
    let fmu = common::load("logcat");
    // loggingOn = false: no event messages, but the status categories stay enabled.
    let i = fmu
        .instantiate("osc%s%n", Kind::CoSimulation, false)
        .unwrap();
    assert_eq!(i.init(None, None), OK);
    assert!(i.log.take().is_empty());
    assert_eq!(i.set_real(&[R.u], &[f64::NAN]), DISCARD);
    let m = i.log.take();
    assert_eq!(m.len(), 1);
    assert_eq!(m[0].category, "logStatusDiscard");
    // Switch the discard category off: the same refusal is silent.
    let cat = [c"logStatusDiscard".as_ptr()];
    // SAFETY: valid handle and category array.
    unsafe { assert_eq!(fmu.lib.fmi2SetDebugLogging(i.c, 0, 1, cat.as_ptr()), OK) };
    assert_eq!(i.set_real(&[R.u], &[f64::NAN]), DISCARD);
    assert!(i.log.take().is_empty());
    // logAll on: events are logged too.
    let all = [c"logAll".as_ptr()];
    // SAFETY: as above.
    unsafe { assert_eq!(fmu.lib.fmi2SetDebugLogging(i.c, 1, 1, all.as_ptr()), OK) };
    assert_eq!(i.terminate(), OK);
    assert!(
        i.log
            .take()
            .iter()
            .any(|m| m.category == "logEvents" && m.text.contains("terminated"))
    );
    // An unknown category is a warning that names it.
    let bad = [c"logNonsense".as_ptr()];
    // SAFETY: as above.
    unsafe {
        assert_eq!(
            fmu.lib.fmi2SetDebugLogging(i.c, 1, 1, bad.as_ptr()),
            WARNING
        )
    };
    assert!(i.log.take().iter().any(|m| m.text.contains("logNonsense")));
}

#[test]
fn a_million_steps_land_on_the_master_s_grid_without_drift() {
    let fmu = common::load("drift");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(Some(1e-6), None), OK);
    let h = 1e-4;
    for k in 0..1_000_000u32 {
        // The master's communication points are k h: the FMU must accept each one.
        assert_eq!(i.do_step(f64::from(k) * h, h), OK, "step {k}");
    }
    let (_, t) = i.last_successful_time();
    assert_eq!(t, 999_999.0 * h + h);
    assert!(
        (i.real("x") - t.cos()).abs() < 1e-5,
        "{} vs {}",
        i.real("x"),
        t.cos()
    );
}

#[test]
fn the_tolerance_of_fmi2setupexperiment_is_honoured() {
    let fmu = common::load("tol");
    let err = |tol: Option<f64>| {
        let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
        assert_eq!(i.init(tol, None), OK);
        for k in 0..20 {
            assert_eq!(i.do_step(f64::from(k), 1.0), OK);
        }
        (i.real("x") - 20f64.cos()).abs()
    };
    let (loose, tight, default) = (err(Some(1e-3)), err(Some(1e-11)), err(None));
    assert!(tight < loose / 1e4, "loose {loose:e} tight {tight:e}");
    // Without a tolerance, DefaultExperiment's applies, as the committed XML (what an
    // importer reads) declares it: bitwise the run at that tolerance, and not the run at
    // a tenth or ten times of it.
    let xml = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../modelDescription/testmodel.xml"
    ))
    .unwrap();
    let declared: f64 = xml
        .split("<DefaultExperiment")
        .nth(1)
        .and_then(|e| e.split("tolerance=\"").nth(1))
        .and_then(|v| v.split('"').next())
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(default.to_bits(), err(Some(declared)).to_bits());
    for other in [declared / 10.0, declared * 10.0] {
        assert_ne!(default.to_bits(), err(Some(other)).to_bits(), "{other:e}");
    }
}

/// fmi2SetupExperiment's arguments are checked, each refusal naming the argument: the
/// tolerance in the open interval (0, 1), a finite startTime, a finite stopTime not before
/// it; the edges (the smallest positive tolerance, stopTime = startTime) are accepted.
#[test]
fn the_experiment_setup_refuses_what_it_names_and_accepts_its_edges() {
    let fmu = common::load("setup");
    let setup = |tol: Option<f64>, start: f64, stop: Option<f64>| {
        let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
        let s = i.setup(tol, start, stop);
        let text: Vec<String> = i.log.take().into_iter().map(|m| m.text).collect();
        (s, text.join("\n"))
    };
    for tol in [0.0, 1.0, -1e-8, f64::NAN, f64::INFINITY] {
        let (s, log) = setup(Some(tol), 0.0, None);
        assert_eq!(s, ERROR, "tolerance {tol}");
        assert!(
            log.contains("tolerance") && log.contains("is not in (0, 1)"),
            "{log}"
        );
    }
    for tol in [f64::MIN_POSITIVE, 0.999] {
        assert_eq!(setup(Some(tol), 0.0, None).0, OK, "tolerance {tol}");
    }
    let (s, log) = setup(None, f64::NAN, None);
    assert_eq!(s, ERROR);
    assert!(log.contains("startTime NaN is not finite"), "{log}");
    for stop in [0.5, f64::NAN, f64::INFINITY] {
        let (s, log) = setup(None, 1.0, Some(stop));
        assert_eq!(s, ERROR, "stopTime {stop}");
        assert!(log.contains("is not a finite time >= startTime 1"), "{log}");
    }
    assert_eq!(setup(None, 1.0, Some(1.0)).0, OK);
}

/// After initialization a tunable parameter changes the equations from then on, and
/// nothing else: the state goes on where it was (before, in Initialization Mode, the
/// states follow the parameters).
#[test]
fn a_tunable_parameter_set_between_steps_keeps_the_state() {
    let fmu = common::load("tunable");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(Some(1e-10), None), OK);
    for k in 0..20 {
        assert_eq!(i.do_step(f64::from(k) * 0.1, 0.1), OK);
    }
    let x2 = i.real("x");
    // At tolerance 1e-10: measured 1.6e-11 here, 7.8e-11 at t = 3.
    assert!((x2 - 2f64.cos()).abs() < 5e-10, "{x2}");
    assert_eq!(i.set_real(&[R.k], &[3.0]), OK);
    assert_eq!(i.real("x"), x2);
    assert_eq!(i.real("y"), x2 + 3.0 * 0.0);
    assert_eq!(i.do_step(2.0, 1.0), OK);
    // u = 0: k does not enter x, which goes on along cos t.
    assert!((i.real("x") - 3f64.cos()).abs() < 5e-10, "{}", i.real("x"));
}

/// An input derivative set with fmi2SetRealInputDerivatives makes the input a ramp over
/// the step (canInterpolateInputs): u = t from t = 0 gives x'' = -x + t, x(0) = 1,
/// x'(0) = 0, so x = cos t + t - sin t.
#[test]
fn an_input_ramp_is_followed_over_the_step() {
    let fmu = common::load("ramp");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(Some(1e-10), None), OK);
    assert_eq!(i.set_input_derivatives(&[R.u], &[1.0]), OK);
    assert_eq!(i.do_step(0.0, 2.0), OK);
    let want = 2f64.cos() + 2.0 - 2f64.sin();
    let x = i.real("x");
    // At tolerance 1e-10: measured 5.9e-11.
    assert!((x - want).abs() < 5e-10, "x {x} vs {want}");
}

/// fmi2GetDirectionalDerivative of the layer's own model against its closed-form Jacobian
/// (x' = v, v' = -omega^2 x + u, y = x + k u), away from the defaults (omega = 1.5,
/// k = 0.25): in Model Exchange with respect to the states and the input, outputs and
/// state derivatives asked together, apart and in any order; in Co-Simulation with
/// respect to the input.
#[test]
fn directional_derivatives_are_the_closed_form_jacobian() {
    let fmu = common::load("jacobian");
    let vr = |n: &str| fmu.desc.vr(n).unwrap();
    let (x, v, u, y, dx, dv) = (
        vr("x"),
        vr("v"),
        vr("u"),
        vr("y"),
        vr("der(x)"),
        vr("der(v)"),
    );
    let (w2, k) = (1.5f64 * 1.5, 0.25);
    for kind in [Kind::ModelExchange, Kind::CoSimulation] {
        let i = fmu.instantiate("osc", kind, false).unwrap();
        assert_eq!(i.set_real(&[R.omega, R.k], &[1.5, k]), OK);
        assert_eq!(i.init(None, None), OK);
        if kind == Kind::CoSimulation {
            // The knowns are the inputs only (FMI 2.0 section 2.1.9).
            assert_eq!(
                directional(&i, &[y, dv, dx], &[u], &[2.0]),
                [k * 2.0, 2.0, 0.0]
            );
            continue;
        }
        let (seed, knowns) = ([0.3, -0.7, 2.0], [x, v, u]);
        let want_dx = -0.7;
        let want_dv = -w2 * 0.3 + 2.0;
        let want_y = 0.3 + k * 2.0;
        // Each first in a fresh instance's work arrays, so that no earlier evaluation
        // left the value asked for: state derivatives alone, outputs alone (x is a state
        // and an output), both.
        assert_eq!(directional(&i, &[dv], &knowns, &seed), [want_dv]);
        assert_eq!(directional(&i, &[x, y], &knowns, &seed), [0.3, want_y]);
        assert_eq!(
            directional(&i, &[dx, dv, y], &knowns, &seed),
            [want_dx, want_dv, want_y]
        );
        assert_eq!(directional(&i, &[y], &knowns, &[0.0, 0.0, 1.0]), [k]);
        assert_eq!(directional(&i, &[y, dx], &knowns, &seed), [want_y, want_dx]);
    }
}

/// In Initialization Mode the knowns are the inputs and the exact parameters, and the
/// states are unknowns (InitialUnknowns, FMI 2.0 section 2.2.8): x = x0,
/// y = x0 + k u, der(v) = -omega^2 x0 + u, so with seeds (a, b, c) on (x0, omega, u):
/// dx = a, dy = a + k c, d der(v) = -2 omega x0 b - omega^2 a + c.
#[test]
fn in_initialization_mode_the_exact_parameters_are_knowns() {
    let fmu = common::load("initjac");
    let vr = |n: &str| fmu.desc.vr(n).unwrap();
    let i = fmu.instantiate("osc", Kind::ModelExchange, false).unwrap();
    let (omega, k, x0) = (1.5, 0.25, 0.8);
    assert_eq!(i.set_real(&[R.omega, R.k, R.x0], &[omega, k, x0]), OK);
    assert_eq!(i.setup(None, 0.0, None), OK);
    assert_eq!(i.enter_init(), OK);
    let (a, b, c) = (0.3, -0.7, 2.0);
    let got = directional(
        &i,
        &[vr("x"), vr("y"), vr("der(v)")],
        &[vr("x0"), vr("omega"), vr("u")],
        &[a, b, c],
    );
    let want = [a, a + k * c, -2.0 * omega * x0 * b - omega * omega * a + c];
    // The parameter columns are differences of the rebuilt model: their documented error
    // is 1e-10 relative (init_derivatives.rs; measured here 8.6e-12 at most).
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() < 1e-10 * w.abs(), "{got:?} vs {want:?}");
    }
}

/// fmi2GetRealOutputDerivatives: the outputs' exact time derivatives along the dynamics
/// and the inputs' ramps: x' = v, v' = -omega^2 x + u, y' = v + k u'.
#[test]
fn output_derivatives_follow_the_dynamics_and_the_input_ramp() {
    let fmu = common::load("outder");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    let (omega, k) = (1.5, 0.25);
    assert_eq!(i.set_real(&[R.omega, R.k], &[omega, k]), OK);
    assert_eq!(i.init(Some(1e-10), None), OK);
    assert_eq!(i.set_real(&[R.u], &[0.4]), OK);
    assert_eq!(i.do_step(0.0, 1.0), OK);
    assert_eq!(i.set_input_derivatives(&[R.u], &[-3.0]), OK);
    let (x, v) = (i.real("x"), i.real("v"));
    let mut d = [0.0; 3];
    assert_eq!(i.get_output_derivatives(&[R.x, R.v, R.y], &mut d), OK);
    let want = [v, -omega * omega * x + 0.4, v + k * -3.0];
    for (g, w) in d.iter().zip(want) {
        assert!((g - w).abs() < 1e-14, "{d:?} vs {want:?}");
    }
}

/// fmi2SetRealInputDerivatives names the input it refuses: an order other than 1 (an
/// error), a derivative that is not finite (discarded).
#[test]
fn input_derivatives_that_are_refused_name_the_input() {
    let fmu = common::load("inder");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(None, None), OK);
    assert_eq!(
        i.set_input_derivatives(&[R.u], &[f64::NAN]),
        fmi2_host::DISCARD
    );
    let log = i.log.take();
    assert!(
        log.iter().any(|m| m.text.contains("der(u) = NaN refused")),
        "{log:?}"
    );
    let u = [fmu.desc.vr("u").unwrap()];
    // SAFETY: valid handle and arrays of length 1.
    let s = unsafe {
        fmu.lib
            .fmi2SetRealInputDerivatives(i.c, u.as_ptr(), 1, [2].as_ptr(), [1.0].as_ptr())
    };
    assert_eq!(s, ERROR);
    let log = i.log.take();
    assert!(
        log.iter().any(|m| m.text.contains("order 2 for u")),
        "{log:?}"
    );
}

/// What is not a known is refused by name: a state in Co-Simulation (its states are held,
/// not known), a parameter after initialization (it is a known only in Initialization
/// Mode).
#[test]
fn knowns_that_are_not_knowns_are_refused() {
    let fmu = common::load("badknown");
    let vr = |n: &str| fmu.desc.vr(n).unwrap();
    for (kind, known, want) in [
        (Kind::CoSimulation, "x", "is not a Real input"),
        (
            Kind::ModelExchange,
            "omega",
            "is not a Real input or a continuous state",
        ),
    ] {
        let i = fmu.instantiate("osc", kind, false).unwrap();
        assert_eq!(i.init(None, None), OK);
        let mut out = [f64::NAN];
        // SAFETY: valid handle and arrays of length 1.
        let s = unsafe {
            fmu.lib.fmi2GetDirectionalDerivative(
                i.c,
                [vr("y")].as_ptr(),
                1,
                [vr(known)].as_ptr(),
                1,
                [1.0].as_ptr(),
                out.as_mut_ptr(),
            )
        };
        assert_eq!(s, ERROR, "{known}");
        let log = i.log.take();
        let text = format!("vKnown_ref {} {want}", vr(known));
        assert!(log.iter().any(|m| m.text.contains(&text)), "{log:?}");
        if kind == Kind::CoSimulation {
            assert!(
                !log.iter().any(|m| m.text.contains("continuous state")),
                "{log:?}"
            );
        }
    }
    // In Initialization Mode the knowns are the inputs and the exact parameters: the
    // state x (initial calculated) is neither.
    let i = fmu.instantiate("osc", Kind::ModelExchange, false).unwrap();
    assert_eq!(i.setup(None, 0.0, None), OK);
    assert_eq!(i.enter_init(), OK);
    let mut out = [f64::NAN];
    // SAFETY: valid handle and arrays of length 1.
    let s = unsafe {
        fmu.lib.fmi2GetDirectionalDerivative(
            i.c,
            [vr("y")].as_ptr(),
            1,
            [vr("x")].as_ptr(),
            1,
            [1.0].as_ptr(),
            out.as_mut_ptr(),
        )
    };
    assert_eq!(s, ERROR);
    let log = i.log.take();
    let text = format!(
        "vKnown_ref {} is not a known of Initialization Mode",
        vr("x")
    );
    assert!(log.iter().any(|m| m.text.contains(&text)), "{log:?}");
}

/// After a step along an input ramp the input has moved on: u = 0.4 - 3 * 1 a step of 1
/// after a ramp of slope -3 was set at t = 0.5, and every value read then uses it: the
/// output y = x + k u, the state derivative der(v) = -omega^2 x + u and the output
/// derivatives v' = -omega^2 x + u, y' = v + k u'. A new slope starts from there.
#[test]
fn values_read_after_a_ramped_step_use_the_input_where_the_ramp_has_taken_it() {
    let fmu = common::load("ramped");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    let (omega, k) = (1.5, 0.25);
    assert_eq!(i.set_real(&[R.omega, R.k], &[omega, k]), OK);
    assert_eq!(i.init(Some(1e-10), None), OK);
    assert_eq!(i.do_step(0.0, 0.5), OK);
    assert_eq!(i.set_real(&[R.u], &[0.4]), OK);
    assert_eq!(i.set_input_derivatives(&[R.u], &[-3.0]), OK);
    assert_eq!(i.do_step(0.5, 1.0), OK);
    let u1 = 0.4 - 3.0;
    let (x, v) = (i.real("x"), i.real("v"));
    // The input itself reads where the ramp is; outputs alone first (the getter's own
    // path), then with the state derivatives.
    assert!((i.real("u") - u1).abs() < 1e-15, "u {}", i.real("u"));
    let y = i.real("y");
    assert!((y - (x + k * u1)).abs() < 1e-15, "y {y} vs {}", x + k * u1);
    let dv = i.real("der(v)");
    assert!(
        (dv - (-omega * omega * x + u1)).abs() < 1e-15,
        "der(v) {dv}"
    );
    let mut d = [0.0; 2];
    assert_eq!(i.get_output_derivatives(&[R.v, R.y], &mut d), OK);
    let want = [-omega * omega * x + u1, v + k * -3.0];
    for (g, w) in d.iter().zip(want) {
        assert!((g - w).abs() < 1e-15, "{d:?} vs {want:?}");
    }
    // A new slope starts from where the ramp has taken the input: u = u1 + 2 * 1.
    assert_eq!(i.set_input_derivatives(&[R.u], &[2.0]), OK);
    assert_eq!(i.do_step(1.5, 1.0), OK);
    let (x, y) = (i.real("x"), i.real("y"));
    assert!(
        (y - (x + k * (u1 + 2.0))).abs() < 1e-15,
        "y {y} vs {}",
        x + k * (u1 + 2.0)
    );
}

/// A value reference the table does not hold is refused by fmi2GetReal naming it and its
/// type, whether or not it comes with valid ones (nothing is read past the table).
#[test]
fn an_unknown_value_reference_is_refused_by_the_getter() {
    let fmu = common::load("unknownvr");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(None, None), OK);
    let x: u32 = fmu.desc.vr("x").unwrap();
    let mut out = [0.0; 2];
    assert_eq!(i.get_real(&[x, 999][..], &mut out), ERROR);
    let log = i.log.take();
    assert!(
        log.iter().any(|m| m
            .text
            .contains("unknown value reference 999 for a variable of type Real")),
        "{log:?}"
    );
}

/// fmi2Boolean crosses the C ABI as an int (fmi2True = 1, fmi2False = 0, FMI 2.0 section
/// 2.1.2): what is set is read back as such, and the model sees it (panic = true makes
/// the next step an fmi2Error). A Boolean or Integer value reference the table does not
/// hold is refused naming its type (the test model has no Integer variable).
#[test]
fn a_boolean_is_set_and_read_as_an_fmi2_int() {
    let fmu = common::load("boolean");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    let mut b = [7];
    // Its start value, in Initialization Mode (FMI 2.0 has no getter in Instantiated).
    assert_eq!(i.setup(None, 0.0, None), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.get_boolean(&[R.panic], &mut b), OK);
    assert_eq!(b, [0]);
    assert_eq!(i.exit_init(), OK);
    for (set, read) in [(true, 1), (false, 0), (true, 1), (false, 0)] {
        assert_eq!(i.set_boolean(&[R.panic], &[set]), OK);
        assert_eq!(i.get_boolean(&[R.panic], &mut b), OK);
        assert_eq!(b, [read], "set {set}");
    }
    assert_eq!(i.do_step(0.0, 0.1), OK);
    let unknown: [u32; 1] = [99];
    assert_eq!(i.get_boolean(&unknown, &mut b), ERROR);
    assert_eq!(i.get_integer(&unknown, &mut [0]), ERROR);
    let log = i.log.take();
    for ty in ["Boolean", "Integer"] {
        let want = format!("unknown value reference 99 for a variable of type {ty}");
        assert!(
            log.iter().any(|m| m.text.contains(&want)),
            "{want}: {log:?}"
        );
    }
    let j = fmu.instantiate("osc2", Kind::CoSimulation, false).unwrap();
    assert_eq!(j.init(None, None), OK);
    assert_eq!(j.do_step(0.0, 0.1), OK);
    assert_eq!(j.set_boolean(&[R.panic], &[true]), OK);
    assert_eq!(j.do_step(0.1, 0.1), ERROR);
}

/// A value the equations make non-finite is never returned with fmi2OK: y = x + k u
/// overflows at k = u = 1e308, and fmi2GetReal is fmi2Discard naming y and the input
/// largest in magnitude; finite values read alone stay OK, and an ordinary input brings
/// y back.
#[test]
fn a_non_finite_output_is_discarded_naming_it_and_the_largest_input() {
    let fmu = common::load("nonfinite");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(None, None), OK);
    assert_eq!(i.set_real(&[R.k, R.u], &[1e308, 1e308]), OK);
    let mut out = [0.0; 2];
    assert_eq!(i.get_real(&[R.x, R.y], &mut out), DISCARD);
    let log = i.log.take();
    assert!(
        log.iter().any(
            |m| m.text.contains("y is inf at t = 0, not a finite number")
                && m.text.contains("the largest input is u = 1e308:")
        ),
        "{log:?}"
    );
    assert_eq!(i.get_real(&[R.x], &mut out[..1]), OK);
    assert_eq!(out[0], 1.0);
    // Read alone, the non-finite value is refused as well.
    assert_eq!(i.get_real(&[R.y], &mut out[..1]), DISCARD);
    assert_eq!(i.set_real(&[R.u], &[1.0]), OK);
    assert_eq!(i.get_real(&[R.x, R.y], &mut out), OK);
    assert_eq!(out, [1.0, 1.0 + 1e308]);
}

/// One set call that changes two parameters applies both, as two calls do: omega and x0
/// set together in Initialization Mode give x = x0 cos(omega t); panic set twice in one
/// call after initialization is set, and the model, rebuilt, panics in the next step
/// (fmi2Error; an even count of parameters must not cancel the rebuild).
#[test]
fn a_call_that_sets_two_parameters_applies_both() {
    let fmu = common::load("twoparams");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.setup(Some(1e-10), 0.0, None), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.real("x"), 1.0);
    assert_eq!(i.set_real(&[R.omega, R.x0], &[2.0, 0.5]), OK);
    assert_eq!(i.exit_init(), OK);
    assert_eq!(i.do_step(0.0, 1.0), OK);
    let want = 0.5 * 2.0f64.cos();
    // Measured: 1.4e-11 at tolerance 1e-10.
    assert!(
        (i.real("x") - want).abs() < 1e-10,
        "x {} vs {want}",
        i.real("x")
    );
    assert_eq!(i.set_boolean(&[R.panic, R.panic], &[true, true]), OK);
    assert_eq!(i.do_step(1.0, 0.1), ERROR);
}

/// At the edges of a parameter's admissible values the difference is one-sided: omega at
/// its largest, 1000 (a step up leaves its range [0, 1000]), and at 1e-6 (a step down
/// leaves it too); d der(v)/d omega = -2 omega x0 either way (x0 = 1).
#[test]
fn a_parameter_column_at_the_edge_of_its_range_is_one_sided() {
    let fmu = common::load("initjac-edge");
    let vr = |n: &str| fmu.desc.vr(n).unwrap();
    for omega in [1000.0, 1e-6] {
        let i = fmu.instantiate("osc", Kind::ModelExchange, false).unwrap();
        assert_eq!(i.set_real(&[R.omega], &[omega]), OK);
        assert_eq!(i.setup(None, 0.0, None), OK);
        assert_eq!(i.enter_init(), OK);
        let got = directional(&i, &[vr("der(v)")], &[vr("omega")], &[1.0])[0];
        let want = -2.0 * omega;
        // Measured: 6.8e-12 relative at 1000, 2.3e-15 at 1e-6 (a quadratic's second-order
        // difference is exact but for rounding); the documented error is 1e-10 relative.
        assert!(
            (got - want).abs() < 1e-10 * want.abs(),
            "omega {omega}: {got} vs {want}"
        );
    }
}

/// fmi2Reset forgets the model built from the parameters: after a run at omega = 2 and a
/// reset, the start value omega = 1 is what Initialization Mode's values use
/// (der(v) = -omega^2 x0 = -1, not -4) and what moves x (x = cos t, not cos 2t).
#[test]
fn after_a_reset_the_model_is_built_from_the_start_values() {
    let fmu = common::load("resetbuild");
    let i = fmu.instantiate("osc", Kind::CoSimulation, false).unwrap();
    for (omega, set) in [(2.0f64, true), (1.0, false)] {
        if set {
            assert_eq!(i.set_real(&[R.omega], &[omega]), OK);
        }
        assert_eq!(i.setup(Some(1e-10), 0.0, None), OK);
        assert_eq!(i.enter_init(), OK);
        assert_eq!(i.real("der(v)"), -omega * omega);
        assert_eq!(i.exit_init(), OK);
        assert_eq!(i.do_step(0.0, 1.0), OK);
        let (x, want) = (i.real("x"), omega.cos());
        // Measured: 1.7e-11 at tolerance 1e-10.
        assert!((x - want).abs() < 1e-10, "omega {omega}: x {x} vs {want}");
        assert_eq!(i.reset(), OK);
    }
}

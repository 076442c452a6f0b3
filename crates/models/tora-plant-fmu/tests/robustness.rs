//! The plant FMU under misuse, through its C ABI: every call in every state, random call
//! sequences, bad parameters and inputs (messages asserted), threads, divergence.
#![allow(clippy::unwrap_used)]

use fmi2_export::Model;
use fmi2_export::state_machine::RULES;
use fmi2_host::{DISCARD, ERROR, Fmu, Instance, Kind, OK};
use fmi2_testkit::Spec;
use tora_plant::PlantFmu;

/// The value references, as the table hands them out.
static R: std::sync::LazyLock<tora_plant::Refs> =
    std::sync::LazyLock::new(<PlantFmu as fmi2_export::Model>::refs);

fn load(tag: &str) -> Fmu {
    fmi2_testkit::load::<PlantFmu>(tag).unwrap()
}

fn fail_step(i: &Instance) -> u32 {
    assert_eq!(i.set_real(&[R.u], &[1e308]), OK);
    i.do_step(0.0, 1e6)
}

/// The conformance run's view of the model, from its table.
fn spec() -> Spec {
    Spec {
        input: R.u.vr(),
        input_value: 0.1,
        output: R.x[0].vr(),
        n_states: <PlantFmu as fmi2_export::Model>::info().states().len(),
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
    let vrs: Vec<u32> = PlantFmu::info()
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
        0x0070_7261_6e74,
    );
    eprintln!("plant random sequences: {c:?}");
    assert!(c.ok_steps > 100, "{c:?}");
}

fn message(i: &Instance) -> String {
    i.log
        .take()
        .iter()
        .map(|m| m.text.clone())
        .collect::<Vec<_>>()
        .join(" | ")
}

#[test]
fn bad_parameters_and_inputs_are_named_and_the_instance_reusable() {
    let fmu = load("params");
    let i = fmu.instantiate("p", Kind::CoSimulation, false).unwrap();
    for (vr, v, want) in [
        (R.eps, 1.0, "eps = 1 refused: outside its range (0, 1)"),
        (R.eps, 0.0, "eps = 0 refused: outside its range (0, 1)"),
        (R.eps, 1.5, "eps = 1.5 refused: outside its range (0, 1)"),
        (
            R.exo.omega[0],
            -2.0,
            "omega[1] = -2 refused: outside its range [0, inf]",
        ),
        (
            R.exo.amp[1],
            f64::INFINITY,
            "amp[2] = inf refused: the value must be finite",
        ),
        (R.u, f64::NAN, "u = NaN refused: the value must be finite"),
        (R.f_ext, f64::NEG_INFINITY, "F_ext = -inf refused"),
    ] {
        assert_eq!(i.set_real(&[vr], &[v]), DISCARD, "{want}");
        let m = message(&i);
        assert!(m.contains(want), "{m}");
    }
    assert_eq!(i.set_integer(&[R.exo.n_freq], &[9]), DISCARD);
    assert!(message(&i).contains("n_freq = 9 refused: outside its range [0, 8]"));
    // A NaN start never got in: the instance initializes with the defaults.
    assert_eq!(i.init(None, None), OK);
    // Nor the refused 9: n_freq reads its start, 1.
    let mut n = [-1];
    assert_eq!(i.get_integer(&[R.exo.n_freq], &mut n), OK);
    assert_eq!(n, [1]);
    assert_eq!(i.do_step(0.0, 0.1), OK);
    assert!(i.real("x1").is_finite());
    // A non-finite input while stepping is refused; the state stays finite.
    assert_eq!(i.set_real(&[R.u], &[f64::NAN]), DISCARD);
    assert_eq!(i.do_step(0.1, 0.1), OK);
    assert!(i.real("x4").is_finite());
    // After a reset an Integer set in Initialization Mode is read back as set.
    assert_eq!(i.reset(), OK);
    assert_eq!(i.setup(None, 0.0, None), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.set_integer(&[R.exo.n_freq], &[3]), OK);
    assert_eq!(i.get_integer(&[R.exo.n_freq], &mut n), OK);
    assert_eq!(n, [3]);
    assert_eq!(i.exit_init(), OK);
}

#[test]
fn sixteen_threads_match_sequential_runs_bitwise() {
    let fmu = load("threads");
    fn setup(i: &Instance, k: usize) {
        assert_eq!(i.set_real(&[R.u], &[0.01 * k as f64]), OK);
    }
    let n = fmi2_testkit::threads::parallel_equals_sequential(&fmu, 16, setup, &R.x, 500, 0.01);
    assert_eq!(n, 16 * 500 * 4);
}

#[test]
fn a_diverging_plant_reports_discard_and_the_last_successful_time() {
    let fmu = load("diverge");
    let i = fmu.instantiate("p", Kind::CoSimulation, false).unwrap();
    // A huge disturbance and no controller.
    assert_eq!(i.set_real(&[R.exo.amp[0]], &[1e300]), OK);
    assert_eq!(i.init(None, None), OK);
    let mut t = 0.0;
    let mut status = OK;
    while status == OK && t < 1e4 {
        status = i.do_step(t, 10.0);
        t += 10.0;
    }
    assert_eq!(status, DISCARD);
    let (s, lst) = i.last_successful_time();
    assert_eq!(s, OK);
    assert!(lst < t && lst >= t - 10.0, "{lst} {t}");
    assert!(message(&i).contains("fmi2LastSuccessfulTime"));
    let mut x = [0.0; 4];
    assert_eq!(i.get_real(&R.x, &mut x), OK);
    assert!(x.iter().all(|v| v.is_finite()), "{x:?}");
    assert_eq!(i.do_step(lst, 1.0), ERROR);
}

#[test]
fn instantiation_with_null_callbacks_or_logger_fails_cleanly() {
    let fmu = load("null");
    let name = c"p";
    let guid = std::ffi::CString::new(fmu.desc.guid.clone()).unwrap();
    let uri = std::ffi::CString::new(fmu.resource_uri()).unwrap();
    // SAFETY: deliberately NULL callbacks / logger; the FMU must refuse them.
    unsafe {
        let c = fmu.lib.fmi2Instantiate(
            name.as_ptr(),
            1,
            guid.as_ptr(),
            uri.as_ptr(),
            std::ptr::null(),
            0,
            0,
        );
        assert!(c.is_null());
        let cb = fmi_sys::fmi2::fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let c = fmu
            .lib
            .fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), uri.as_ptr(), &cb, 0, 0);
        assert!(c.is_null());
    }
    let (_, m) = fmu
        .instantiate_with(
            "p",
            Kind::CoSimulation,
            &fmu.desc.guid,
            Some(&fmu.resource_uri()),
            false,
        )
        .map(|_| ())
        .map_or_else(|e| e, |_| (String::new(), vec![]));
    assert!(m.is_empty());
    let sink = fmi2_host::LogSink::default();
    let cb = fmi2_host::callbacks(&sink);
    // SAFETY: valid callbacks; fmuType 7 does not exist.
    let c = unsafe {
        fmu.lib
            .fmi2Instantiate(name.as_ptr(), 7, guid.as_ptr(), uri.as_ptr(), &cb, 0, 0)
    };
    assert!(c.is_null());
    assert!(sink.take().iter().any(|m| m.text.contains("fmuType 7")));
}

#[test]
fn every_parameter_and_input_refuses_non_finite_and_out_of_range_values_by_name() {
    let n = fmi2_testkit::values::every_real_refuses_bad_values(
        &load("values"),
        &tora_plant::PlantFmu::info(),
    );
    assert!(n > 30, "{n}");
}

/// One call does bounded work: a doStep of 1e6 time units needs more internal steps than
/// one call may take (ode::MAX_STEPS_PER_CALL), so it is discarded at the time it reached,
/// with the bound named, where ten steps of 1e5 each succeed; a master that saved the
/// FMU state before retries from there in shorter steps and lands where the ten land.
#[test]
fn a_step_longer_than_one_call_may_work_is_discarded_where_it_got() {
    let fmu = fmi2_testkit::load::<PlantFmu>("long_step").unwrap();
    let one = fmu.instantiate("one", Kind::CoSimulation, false).unwrap();
    let ten = fmu.instantiate("ten", Kind::CoSimulation, false).unwrap();
    for i in [&one, &ten] {
        assert_eq!(i.init(Some(1e-6), None), OK);
    }
    let mut saved = std::ptr::null_mut();
    assert_eq!(one.get_state(&mut saved), OK);
    assert_eq!(one.do_step(0.0, 1e6), DISCARD);
    let text = message(&one);
    assert!(
        text.contains(&format!(
            "more than the {} internal steps one call may take",
            ode::MAX_STEPS_PER_CALL
        )),
        "{text}"
    );
    let (s, reached) = one.last_successful_time();
    assert_eq!(s, OK);
    assert!(reached > 1e5 && reached < 1e6, "{reached}");
    assert_eq!(one.set_state(saved), OK);
    for k in 0..10 {
        assert_eq!(ten.do_step(k as f64 * 1e5, 1e5), OK);
        assert_eq!(one.do_step(k as f64 * 1e5, 1e5), OK);
    }
    let (mut a, mut b) = ([0.0; 4], [0.0; 4]);
    assert_eq!(one.get_real(&R.x, &mut a), OK);
    assert_eq!(ten.get_real(&R.x, &mut b), OK);
    assert!(a.iter().all(|v| v.is_finite()), "{a:?}");
    assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits));
}

/// A refused 1e-300 step is reported with the number in exponent form, not
/// as three hundred digits.
#[test]
fn numbers_in_messages_are_in_their_short_form() {
    let fmu = fmi2_testkit::load::<PlantFmu>("short_numbers").unwrap();
    let i = fmu.instantiate("plant", Kind::CoSimulation, false).unwrap();
    assert_eq!(i.init(None, None), OK);
    assert_eq!(i.do_step(0.0, 1.0), OK);
    // 1 + 1e-300 is 1: the step would not advance time.
    assert_eq!(i.do_step(1.0, 1e-300), ERROR);
    let text = message(&i);
    assert!(
        text.contains("the step from 1 over 1e-300 would end at 1"),
        "{text}"
    );
    assert!(text.len() < 200, "{text}");
    let i = fmu
        .instantiate("plant2", Kind::CoSimulation, false)
        .unwrap();
    assert_eq!(i.init(None, None), OK);
    assert_eq!(i.do_step(0.0, -1e-300), ERROR);
    let text = message(&i);
    assert!(
        text.contains("communicationStepSize = -1e-300 must be"),
        "{text}"
    );
    assert!(text.len() < 200, "{text}");
}

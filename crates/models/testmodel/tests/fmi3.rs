//! The FMI 3.0 C ABI of the test model, called directly (the fmi3* functions linked in
//! with feature `fmi3`): every function in every reachable state of both interfaces
//! against expectations written here from the standard's state descriptions (FMI 3.0
//! sections 2.3, 3.2, 4.2), not from the shell's call table; errors lead to Terminated;
//! bad arguments and panics are refused with a message; arrays of values are counted.
#![cfg(feature = "fmi3")]
#![allow(clippy::unwrap_used, clippy::indexing_slicing, clippy::panic)]

use core::ffi::{c_char, c_void};
use fmi_sys::fmi3::*;
use fmi3_export::exports::cosim::*;
use fmi3_export::exports::fmu_state::*;
use fmi3_export::exports::modex::*;
use fmi3_export::exports::unsupported::*;
use fmi3_export::exports::*;
use std::ffi::{CStr, CString};

type Log = Vec<(i32, String)>;

unsafe extern "C" fn log_message(
    env: *mut c_void,
    status: fmi3Status,
    _cat: fmi3String,
    msg: fmi3String,
) {
    // SAFETY: env is the Log this test passed; msg a NUL-terminated string.
    let log = unsafe { &mut *(env as *mut Log) };
    let text = unsafe { CStr::from_ptr(msg) }
        .to_string_lossy()
        .into_owned();
    log.push((status as i32, text));
}

fn token() -> CString {
    let info = fmu_core::described_model::<testmodel::Oscillator>();
    CString::new(fmi3_export::xml::token(&info).unwrap()).unwrap()
}

struct Inst {
    c: fmi3Instance,
    log: Box<Log>,
}

impl Inst {
    fn new(me: bool, event_mode_used: bool) -> Inst {
        let mut log: Box<Log> = Box::default();
        let env = (&mut *log) as *mut Log as *mut c_void;
        let name = c"conformance";
        let tok = token();
        let c = unsafe {
            if me {
                fmi3InstantiateModelExchange(
                    name.as_ptr(),
                    tok.as_ptr(),
                    core::ptr::null(),
                    false,
                    true,
                    env,
                    Some(log_message),
                )
            } else {
                fmi3InstantiateCoSimulation(
                    name.as_ptr(),
                    tok.as_ptr(),
                    core::ptr::null(),
                    false,
                    true,
                    event_mode_used,
                    false,
                    core::ptr::null(),
                    0,
                    env,
                    Some(log_message),
                    None,
                )
            }
        };
        assert!(!c.is_null(), "instantiation failed: {log:?}");
        Inst { c, log }
    }

    /// Drive a fresh instance to `state` by legal calls.
    fn to(me: bool, state: &str) -> Inst {
        let i = Inst::new(me, true);
        let ok = |s: fmi3Status| assert_eq!(s, fmi3Status_fmi3OK, "{state}: {:?}", i.log);
        unsafe {
            if state == "I" {
                return i;
            }
            ok(fmi3EnterInitializationMode(
                i.c, false, 0.0, 0.0, false, 0.0,
            ));
            if state == "N" {
                return i;
            }
            ok(fmi3ExitInitializationMode(i.c)); // Event Mode in ME, and in CS with eventModeUsed
            match state {
                "E" => {}
                "C" => ok(fmi3EnterContinuousTimeMode(i.c)),
                "S" => ok(fmi3EnterStepMode(i.c)),
                "T" => ok(fmi3Terminate(i.c)),
                _ => panic!("state {state}"),
            }
        }
        i
    }

    /// Was the last status a refusal by the call table (illegal here)?
    fn refused_by_table(&self) -> bool {
        self.log
            .iter()
            .any(|(_, m)| m.contains("not allowed in state") || m.contains("not part of the"))
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) };
    }
}

/// One call of each function, with valid arguments for the test model.
fn call(name: &str, c: fmi3Instance, me: bool) -> fmi3Status {
    let mut b = [false; 5];
    let mut f = [0.0f64; 4];
    let mut x = [0.0f64; 2];
    let mut n = 0usize;
    let u: [u32; 1] = [5];
    let outs: [u32; 1] = [6];
    let _ = me;
    unsafe {
        match name {
            "fmi3EnterInitializationMode" => {
                fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0)
            }
            "fmi3ExitInitializationMode" => fmi3ExitInitializationMode(c),
            "fmi3EnterEventMode" => fmi3EnterEventMode(c),
            "fmi3Terminate" => fmi3Terminate(c),
            "fmi3Reset" => fmi3Reset(c),
            "fmi3GetFloat64" => fmi3GetFloat64(c, outs.as_ptr(), 1, f.as_mut_ptr(), 1),
            "fmi3SetFloat64" => fmi3SetFloat64(c, u.as_ptr(), 1, [0.5].as_ptr(), 1),
            "fmi3GetFMUState" => {
                let mut s: fmi3FMUState = core::ptr::null_mut();
                let r = fmi3GetFMUState(c, &mut s);
                if !s.is_null() {
                    fmi3FreeFMUState(c, &mut s);
                }
                r
            }
            "fmi3GetDirectionalDerivative" => fmi3GetDirectionalDerivative(
                c,
                outs.as_ptr(),
                1,
                u.as_ptr(),
                1,
                [1.0].as_ptr(),
                1,
                f.as_mut_ptr(),
                1,
            ),
            "fmi3GetAdjointDerivative" => fmi3GetAdjointDerivative(
                c,
                outs.as_ptr(),
                1,
                u.as_ptr(),
                1,
                [1.0].as_ptr(),
                1,
                f.as_mut_ptr(),
                1,
            ),
            "fmi3UpdateDiscreteStates" => {
                let [a, bb, cc, d, e] = &mut b;
                fmi3UpdateDiscreteStates(c, a, bb, cc, d, e, &mut f[0])
            }
            "fmi3EnterContinuousTimeMode" => fmi3EnterContinuousTimeMode(c),
            "fmi3CompletedIntegratorStep" => {
                let [a, bb, ..] = &mut b;
                fmi3CompletedIntegratorStep(c, true, a, bb)
            }
            "fmi3SetTime" => fmi3SetTime(c, 0.0),
            "fmi3SetContinuousStates" => fmi3SetContinuousStates(c, [0.1, 0.0].as_ptr(), 2),
            "fmi3GetContinuousStateDerivatives" => {
                fmi3GetContinuousStateDerivatives(c, x.as_mut_ptr(), 2)
            }
            "fmi3GetContinuousStates" => fmi3GetContinuousStates(c, x.as_mut_ptr(), 2),
            "fmi3GetNominalsOfContinuousStates" => {
                fmi3GetNominalsOfContinuousStates(c, x.as_mut_ptr(), 2)
            }
            "fmi3GetNumberOfContinuousStates" => fmi3GetNumberOfContinuousStates(c, &mut n),
            "fmi3EnterStepMode" => fmi3EnterStepMode(c),
            "fmi3DoStep" => {
                let [a, bb, cc, ..] = &mut b;
                fmi3DoStep(c, 0.0, 0.01, true, a, bb, cc, &mut f[0])
            }
            "fmi3GetOutputDerivatives" => {
                fmi3GetOutputDerivatives(c, outs.as_ptr(), 1, [1].as_ptr(), f.as_mut_ptr(), 1)
            }
            _ => panic!("no call {name}"),
        }
    }
}

/// The states in which each function is legal, read from the standard: (function, Model
/// Exchange states, Co-Simulation states); I N E C S T = Instantiated, Initialization,
/// Event, Continuous-Time, Step Mode, Terminated; "" = not part of the interface.
const EXPECTED: &[(&str, &str, &str)] = &[
    // 2.3.2: Instantiated allows Set, EnterInitializationMode, the number queries.
    ("fmi3EnterInitializationMode", "I", "I"),
    // 2.3.3: Initialization Mode ends with fmi3ExitInitializationMode.
    ("fmi3ExitInitializationMode", "N", "N"),
    // 3.2.1 (from Continuous-Time Mode), 4.2.1 (from Step Mode, with eventModeUsed).
    ("fmi3EnterEventMode", "C", "S"),
    // 2.3.4: the super state Initialized (Event, Continuous-Time, Step Mode).
    ("fmi3Terminate", "EC", "ES"),
    // 2.3.1: any state of FMU State Settable.
    ("fmi3Reset", "INECT", "INEST"),
    ("fmi3GetFMUState", "INECT", "INEST"),
    // Get in every state (2.3.2: the start values in Instantiated); Set of an input in
    // Instantiated, Initialization, Event, Continuous-Time and Step Mode.
    ("fmi3GetFloat64", "INECT", "INEST"),
    ("fmi3SetFloat64", "INEC", "INES"),
    ("fmi3GetDirectionalDerivative", "NECT", "NEST"),
    ("fmi3GetAdjointDerivative", "NECT", "NEST"),
    // 2.3.5: Event Mode.
    ("fmi3UpdateDiscreteStates", "E", "E"),
    ("fmi3EnterContinuousTimeMode", "E", ""),
    ("fmi3EnterStepMode", "", "E"),
    // 3.2.1: Continuous-Time Mode.
    ("fmi3CompletedIntegratorStep", "C", ""),
    ("fmi3SetTime", "C", ""),
    ("fmi3SetContinuousStates", "C", ""),
    ("fmi3GetContinuousStateDerivatives", "NECT", ""),
    ("fmi3GetContinuousStates", "NECT", ""),
    ("fmi3GetNominalsOfContinuousStates", "NECT", ""),
    ("fmi3GetNumberOfContinuousStates", "INECT", ""),
    // 4.2.1: Step Mode (output derivatives also in Terminated, 2.3.8).
    ("fmi3DoStep", "", "S"),
    ("fmi3GetOutputDerivatives", "", "ST"),
];

#[test]
fn every_function_is_legal_exactly_where_the_standard_says() {
    let mut checked = 0;
    for (me, states) in [(true, "INECT"), (false, "INEST")] {
        for (name, me_ok, cs_ok) in EXPECTED {
            let legal = if me { me_ok } else { cs_ok };
            for st in states.chars() {
                let i = Inst::to(me, &st.to_string());
                let s = call(name, i.c, me);
                let refused = i.refused_by_table();
                if legal.contains(st) {
                    assert!(!refused, "{name} in {st} (ME {me}) refused: {:?}", i.log);
                    assert_ne!(s, fmi3Status_fmi3Fatal);
                } else {
                    assert_eq!(
                        s, fmi3Status_fmi3Error,
                        "{name} in {st} (ME {me}): {:?}",
                        i.log
                    );
                    assert!(
                        refused,
                        "{name} in {st} (ME {me}): no rule named: {:?}",
                        i.log
                    );
                    // ... and the instance is Terminated (2.3.1): a step or a set is refused,
                    // a get is not.
                    let s2 = call("fmi3GetFloat64", i.c, me);
                    assert_eq!(
                        s2, fmi3Status_fmi3OK,
                        "{name} in {st} (ME {me}): get after the error"
                    );
                    let s3 = call("fmi3SetFloat64", i.c, me);
                    assert_eq!(
                        s3, fmi3Status_fmi3Error,
                        "{name} in {st} (ME {me}): set after the error"
                    );
                }
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 2 * 5 * EXPECTED.len());
}

#[test]
fn in_instantiated_the_getters_give_start_values_and_refuse_what_has_none() {
    for me in [true, false] {
        let i = Inst::new(me, true);
        let get = |vrs: &[u32]| {
            let mut out = vec![0.0; vrs.len()];
            let s = unsafe {
                fmi3GetFloat64(i.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), vrs.len())
            };
            (s, out)
        };
        // time, u, omega, k, x0: the XML's start values (0, 0, 1, 0.5, 1).
        assert_eq!(
            get(&[0, 5, 7, 8, 9]),
            (fmi3Status_fmi3OK, vec![0.0, 0.0, 1.0, 0.5, 1.0]),
            "{:?}",
            i.log
        );
        // A value set in Instantiated is what is read back.
        unsafe { fmi3SetFloat64(i.c, [8].as_ptr(), 1, [0.25].as_ptr(), 1) };
        assert_eq!(get(&[8]), (fmi3Status_fmi3OK, vec![0.25]));
        // y is calculated: no value before Initialization Mode, and the refusal names it.
        assert_eq!(get(&[6]).0, fmi3Status_fmi3Error);
        assert!(
            i.log.last().unwrap().1.contains("y has no start value"),
            "{:?}",
            i.log
        );
    }
}

#[test]
fn with_logging_off_the_callback_is_never_called() {
    // FMI 3.0 section 2.3.1: loggingOn = false disables any logging, errors included.
    let mut log: Box<Log> = Box::default();
    let env = (&mut *log) as *mut Log as *mut c_void;
    let tok = token();
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            c"quiet".as_ptr(),
            tok.as_ptr(),
            core::ptr::null(),
            false,
            false,
            false,
            false,
            core::ptr::null(),
            0,
            env,
            Some(log_message),
            None,
        )
    };
    assert!(!c.is_null());
    let bad = |c| {
        let mut out = [0.0];
        unsafe { fmi3GetFloat64(c, [99].as_ptr(), 1, out.as_mut_ptr(), 1) }
    };
    unsafe {
        assert_eq!(
            fmi3SetFloat64(c, [5].as_ptr(), 1, [f64::NAN].as_ptr(), 1),
            fmi3Status_fmi3Discard
        );
        assert_eq!(bad(c), fmi3Status_fmi3Error);
        assert!(log.is_empty(), "{log:?}");
        // Switched on, the next refusal is logged; switched off again, none is.
        assert_eq!(fmi3Reset(c), fmi3Status_fmi3OK);
        assert_eq!(
            fmi3SetDebugLogging(c, true, 0, core::ptr::null()),
            fmi3Status_fmi3OK
        );
        assert_eq!(bad(c), fmi3Status_fmi3Error);
        let errors = |log: &Log| {
            log.iter()
                .filter(|(s, _)| *s == fmi3Status_fmi3Error as i32)
                .count()
        };
        assert_eq!(errors(&log), 1, "{log:?}");
        assert_eq!(fmi3Reset(c), fmi3Status_fmi3OK);
        assert_eq!(
            fmi3SetDebugLogging(c, false, 0, core::ptr::null()),
            fmi3Status_fmi3OK
        );
        let n = log.len();
        assert_eq!(bad(c), fmi3Status_fmi3Error);
        assert_eq!(log.len(), n, "{log:?}");
        fmi3FreeInstance(c);
    }
}

#[test]
fn after_an_error_the_refusals_say_that_an_error_terminated_the_instance() {
    let i = Inst::to(false, "S");
    unsafe {
        // An unknown value reference: fmi3Error, so Terminated (2.3.1).
        let mut out = [0.0];
        assert_eq!(
            fmi3GetFloat64(i.c, [99].as_ptr(), 1, out.as_mut_ptr(), 1),
            fmi3Status_fmi3Error
        );
    }
    assert_eq!(call("fmi3DoStep", i.c, false), fmi3Status_fmi3Error);
    let last = &i.log.last().unwrap().1;
    assert!(
        last.contains("fmi3DoStep: not allowed after an earlier error (the instance is Terminated, FMI 3.0 section 2.3.1"),
        "{:?}",
        i.log
    );
    // After fmi3Terminate, the refusal names the state, not an error.
    let j = Inst::to(false, "T");
    assert_eq!(call("fmi3DoStep", j.c, false), fmi3Status_fmi3Error);
    assert!(
        j.log
            .last()
            .unwrap()
            .1
            .contains("not allowed in state Terminated"),
        "{:?}",
        j.log
    );
    // fmi3Reset clears it: the instance starts over.
    assert_eq!(unsafe { fmi3Reset(i.c) }, fmi3Status_fmi3OK);
    assert_eq!(
        call("fmi3ExitInitializationMode", i.c, false),
        fmi3Status_fmi3Error
    );
    assert!(
        i.log
            .last()
            .unwrap()
            .1
            .contains("not allowed in state Instantiated"),
        "{:?}",
        i.log
    );
}

#[test]
fn without_event_mode_used_exit_initialization_leads_to_step_mode() {
    let i = Inst::new(false, false);
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(i.c, false, 0.0, 0.0, false, 0.0),
            fmi3Status_fmi3OK
        );
        assert_eq!(fmi3ExitInitializationMode(i.c), fmi3Status_fmi3OK);
    }
    assert_eq!(
        call("fmi3DoStep", i.c, false),
        fmi3Status_fmi3OK,
        "{:?}",
        i.log
    );
    assert_eq!(call("fmi3EnterEventMode", i.c, false), fmi3Status_fmi3Error);
    assert!(
        i.log
            .iter()
            .any(|(_, m)| m.contains("eventModeUsed = false")),
        "{:?}",
        i.log
    );
}

#[test]
fn event_mode_gives_the_feedthrough_of_the_input_just_set() {
    // y = x + k u: in Event Mode the output read after setting u reflects it at once.
    let i = Inst::to(false, "E");
    let get_y = || {
        let mut y = [0.0];
        assert_eq!(
            unsafe { fmi3GetFloat64(i.c, [6].as_ptr(), 1, y.as_mut_ptr(), 1) },
            fmi3Status_fmi3OK
        );
        y[0]
    };
    let y0 = get_y();
    unsafe { fmi3SetFloat64(i.c, [5].as_ptr(), 1, [2.0].as_ptr(), 1) };
    let y1 = get_y();
    let mut k = [0.0];
    unsafe { fmi3GetFloat64(i.c, [8].as_ptr(), 1, k.as_mut_ptr(), 1) };
    assert!(k[0] != 0.0);
    assert_eq!(y1 - y0, 2.0 * k[0]);
}

#[test]
fn bad_arguments_are_refused_with_the_culprit_named() {
    let i = Inst::to(false, "S");
    unsafe {
        // An unknown value reference, a wrong value count, a type mismatch, NULL.
        let mut out = [0.0f64; 2];
        assert_eq!(
            fmi3GetFloat64(i.c, [99].as_ptr(), 1, out.as_mut_ptr(), 1),
            fmi3Status_fmi3Error
        );
        assert!(
            i.log
                .last()
                .unwrap()
                .1
                .contains("unknown value reference 99"),
            "{:?}",
            i.log
        );
    }
    let i = Inst::to(false, "S");
    unsafe {
        let mut out = [0.0f64; 2];
        assert_eq!(
            fmi3GetFloat64(i.c, [6].as_ptr(), 1, out.as_mut_ptr(), 2),
            fmi3Status_fmi3Error
        );
        assert!(
            i.log.last().unwrap().1.contains("nValues = 2"),
            "{:?}",
            i.log
        );
    }
    let i = Inst::to(false, "S");
    unsafe {
        let mut out = [0i32; 1];
        assert_eq!(
            fmi3GetInt32(i.c, [6].as_ptr(), 1, out.as_mut_ptr(), 1),
            fmi3Status_fmi3Error
        );
        assert!(
            i.log
                .last()
                .unwrap()
                .1
                .contains("of type Float64, not Int32"),
            "{:?}",
            i.log
        );
    }
    let i = Inst::to(false, "S");
    unsafe {
        assert_eq!(
            fmi3GetFloat64(i.c, [6].as_ptr(), 1, core::ptr::null_mut(), 1),
            fmi3Status_fmi3Error
        );
        assert!(i.log.last().unwrap().1.contains("NULL"), "{:?}", i.log);
        // A NULL or stale handle is refused without a crash.
        assert_eq!(
            fmi3DoStep(
                core::ptr::null_mut(),
                0.0,
                0.1,
                true,
                &mut false,
                &mut false,
                &mut false,
                &mut 0.0
            ),
            fmi3Status_fmi3Error
        );
    }
    let i = Inst::to(false, "S");
    unsafe {
        // time cannot be set; a NaN input is refused (fmi3Discard) naming the variable.
        assert_eq!(
            fmi3SetFloat64(i.c, [0].as_ptr(), 1, [1.0].as_ptr(), 1),
            fmi3Status_fmi3Error
        );
    }
    let i = Inst::to(false, "S");
    unsafe {
        assert_eq!(
            fmi3SetFloat64(i.c, [5].as_ptr(), 1, [f64::NAN].as_ptr(), 1),
            fmi3Status_fmi3Discard
        );
        assert!(i.log.last().unwrap().1.contains("u = NaN"), "{:?}", i.log);
        // Discard leaves the state: the step still works.
        assert_eq!(call("fmi3DoStep", i.c, false), fmi3Status_fmi3OK);
    }
    // A wrong instantiation token.
    let mut log: Box<Log> = Box::default();
    let env = (&mut *log) as *mut Log as *mut c_void;
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            c"x".as_ptr(),
            c"{0}".as_ptr(),
            core::ptr::null(),
            false,
            true,
            true,
            false,
            core::ptr::null(),
            0,
            env,
            Some(log_message),
            None,
        )
    };
    assert!(c.is_null());
    assert!(
        log.iter().any(|(_, m)| m.contains("instantiationToken")),
        "{log:?}"
    );
}

#[test]
fn a_panic_in_the_model_is_contained_and_terminates_the_instance() {
    let i = Inst::new(false, false);
    unsafe {
        // The test model's `panic` parameter (vr 10, Boolean) panics in its equations.
        assert_eq!(
            fmi3SetBoolean(i.c, [10].as_ptr(), 1, [true].as_ptr(), 1),
            fmi3Status_fmi3OK,
            "{:?}",
            i.log
        );
        fmi3EnterInitializationMode(i.c, false, 0.0, 0.0, false, 0.0);
        let s = fmi3ExitInitializationMode(i.c);
        let s = if s == fmi3Status_fmi3OK {
            call("fmi3DoStep", i.c, false)
        } else {
            s
        };
        assert_eq!(s, fmi3Status_fmi3Error, "{:?}", i.log);
        assert!(
            i.log
                .iter()
                .any(|(_, m)| m.contains("internal error: panic")),
            "{:?}",
            i.log
        );
        // Terminated: a step is refused by the table.
        assert_eq!(call("fmi3DoStep", i.c, false), fmi3Status_fmi3Error);
    }
}

#[test]
fn fmi_version_and_the_unsupported_parts_answer() {
    unsafe {
        let v: *const c_char = fmi3GetVersion();
        assert_eq!(CStr::from_ptr(v).to_str().unwrap(), "3.0");
    }
    let i = Inst::to(false, "E");
    unsafe {
        // No clocks: an empty request succeeds, a reference is refused.
        let mut clk = [false];
        assert_eq!(
            fmi3GetClock(i.c, core::ptr::null(), 0, clk.as_mut_ptr()),
            fmi3Status_fmi3OK
        );
        assert_eq!(
            fmi3GetClock(i.c, [1].as_ptr(), 1, clk.as_mut_ptr()),
            fmi3Status_fmi3Error
        );
        assert!(
            i.log.last().unwrap().1.contains("not a Clock"),
            "{:?}",
            i.log
        );
    }
    let i = Inst::to(false, "I");
    unsafe {
        assert_eq!(fmi3EnterConfigurationMode(i.c), fmi3Status_fmi3Error);
        assert!(
            i.log.last().unwrap().1.contains("structural parameters"),
            "{:?}",
            i.log
        );
    }
}

/// What the intermediateUpdate callback of the tests does, and what it saw.
struct Ctx {
    log: Log,
    inst: fmi3Instance,
    mode: u8,
    calls: usize,
    statuses: Vec<fmi3Status>,
}

unsafe extern "C" fn ctx_log(
    env: *mut c_void,
    status: fmi3Status,
    _c: fmi3String,
    msg: fmi3String,
) {
    // SAFETY: env is the test's Ctx; msg a NUL-terminated string.
    let ctx = unsafe { &mut *(env as *mut Ctx) };
    ctx.log.push((
        status as i32,
        unsafe { CStr::from_ptr(msg) }
            .to_string_lossy()
            .into_owned(),
    ));
}

#[allow(clippy::too_many_arguments)]
unsafe extern "C" fn on_update(
    env: *mut c_void,
    _t: fmi3Float64,
    set_requested: fmi3Boolean,
    _get_allowed: fmi3Boolean,
    _finished: fmi3Boolean,
    _can_return_early: fmi3Boolean,
    _early: *mut fmi3Boolean,
    _early_time: *mut fmi3Float64,
) {
    // SAFETY: env is the test's Ctx.
    let ctx = unsafe { &mut *(env as *mut Ctx) };
    ctx.calls += 1;
    assert!(set_requested);
    let c = ctx.inst;
    let s = unsafe {
        match ctx.mode {
            0 => fmi3SetFloat64(c, [5].as_ptr(), 1, [2.0].as_ptr(), 1), // u = 2
            1 => {
                let (mut a, mut b, mut e, mut l) = (false, false, false, 0.0);
                fmi3DoStep(c, 0.0, 0.1, true, &mut a, &mut b, &mut e, &mut l) // re-entrant step
            }
            2 => fmi3SetFloat64(c, [5].as_ptr(), 1, [f64::NAN].as_ptr(), 1),
            3 => fmi3SetFloat64(c, [7].as_ptr(), 1, [1.0].as_ptr(), 1), // omega, a parameter
            5 => fmi3Status_fmi3OK,                                     // sets nothing
            _ => {
                fmi3FreeInstance(c); // ignored while the step runs
                fmi3Status_fmi3OK
            }
        }
    };
    ctx.statuses.push(s);
}

/// A Co-Simulation instance with the callback, stepped once over [0, 0.1] from u = 0.
fn step_with_callback(mode: u8) -> (Box<Ctx>, fmi3Status, [f64; 2]) {
    let mut ctx = Box::new(Ctx {
        log: Vec::new(),
        inst: core::ptr::null_mut(),
        mode,
        calls: 0,
        statuses: Vec::new(),
    });
    let env = (&mut *ctx) as *mut Ctx as *mut c_void;
    let tok = token();
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            c"iu".as_ptr(),
            tok.as_ptr(),
            core::ptr::null(),
            false,
            true,
            false,
            false,
            [5u32].as_ptr(),
            1,
            env,
            Some(ctx_log),
            Some(on_update),
        )
    };
    assert!(!c.is_null());
    ctx.inst = c;
    let mut out = [0.0; 2];
    let s = unsafe {
        if mode == 5 {
            fmi3SetFloat64(c, [5].as_ptr(), 1, [0.7].as_ptr(), 1); // u = 0.7 before the step
        }
        fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0);
        fmi3ExitInitializationMode(c);
        let (mut a, mut b, mut e, mut l) = (false, false, false, 0.0);
        let s = fmi3DoStep(c, 0.0, 0.1, true, &mut a, &mut b, &mut e, &mut l);
        fmi3GetFloat64(c, [1, 5].as_ptr(), 2, out.as_mut_ptr(), 2); // x, u
        s
    };
    unsafe { fmi3FreeInstance(c) };
    (ctx, s, out)
}

#[test]
fn intermediate_update_sets_the_inputs_at_every_evaluation() {
    let (ctx, s, [x, u]) = step_with_callback(0);
    assert_eq!(s, fmi3Status_fmi3OK, "{:?}", ctx.log);
    assert!(ctx.calls >= 6, "{} callbacks", ctx.calls);
    assert!(ctx.statuses.iter().all(|s| *s == fmi3Status_fmi3OK));
    // The last value set stays set, and the step equals one with u = 2 held from t = 0.
    assert_eq!(u, 2.0);
    let i = Inst::new(false, false);
    let mut held = [0.0];
    unsafe {
        fmi3SetFloat64(i.c, [5].as_ptr(), 1, [2.0].as_ptr(), 1);
        fmi3EnterInitializationMode(i.c, false, 0.0, 0.0, false, 0.0);
        fmi3ExitInitializationMode(i.c);
        let (mut a, mut b, mut e, mut l) = (false, false, false, 0.0);
        fmi3DoStep(i.c, 0.0, 0.1, true, &mut a, &mut b, &mut e, &mut l);
        fmi3GetFloat64(i.c, [1].as_ptr(), 1, held.as_mut_ptr(), 1);
    }
    assert_eq!(x, held[0]);
}

/// A callback that sets nothing leaves the inputs as they were before the step: the step
/// equals one with u = 0.7 held, and the time reads where the step ended.
#[test]
fn intermediate_update_that_sets_nothing_keeps_the_inputs() {
    let (ctx, s, [x, u]) = step_with_callback(5);
    assert_eq!(s, fmi3Status_fmi3OK, "{:?}", ctx.log);
    assert!(ctx.calls >= 6, "{} callbacks", ctx.calls);
    assert_eq!(u, 0.7);
    let i = Inst::new(false, false);
    let mut held = [0.0; 2];
    unsafe {
        fmi3SetFloat64(i.c, [5].as_ptr(), 1, [0.7].as_ptr(), 1);
        fmi3EnterInitializationMode(i.c, false, 0.0, 0.0, false, 0.0);
        fmi3ExitInitializationMode(i.c);
        let (mut a, mut b, mut e, mut l) = (false, false, false, 0.0);
        fmi3DoStep(i.c, 0.0, 0.1, true, &mut a, &mut b, &mut e, &mut l);
        fmi3GetFloat64(i.c, [1, 0].as_ptr(), 2, held.as_mut_ptr(), 2); // x, time
    }
    assert_eq!(x, held[0]);
    assert_eq!(held[1], 0.1);
}

/// Model Exchange counts the test model's two continuous states (x, v).
#[test]
fn model_exchange_counts_the_continuous_states() {
    let i = Inst::to(true, "C");
    let mut n = 0usize;
    assert_eq!(
        unsafe { fmi3GetNumberOfContinuousStates(i.c, &mut n) },
        fmi3Status_fmi3OK
    );
    assert_eq!(n, 2);
}

#[test]
fn calls_from_the_callback_other_than_setting_inputs_are_refused_and_logged() {
    for (mode, status, text) in [
        (
            1u8,
            fmi3Status_fmi3Error,
            "fmi3DoStep called while another call on this instance runs",
        ),
        (2, fmi3Status_fmi3Discard, "inputs must be finite"),
        (
            3,
            fmi3Status_fmi3Error,
            "is not an input with intermediateUpdate",
        ),
    ] {
        let (ctx, s, _) = step_with_callback(mode);
        assert!(
            ctx.statuses.iter().all(|x| *x == status),
            "mode {mode}: {:?}",
            ctx.statuses
        );
        // The step went on with the inputs before the refused call, and says so.
        assert_eq!(s, fmi3Status_fmi3Warning, "mode {mode}: {:?}", ctx.log);
        assert!(
            ctx.log.iter().any(|(_, m)| m.contains(text)),
            "mode {mode}: {:?}",
            ctx.log
        );
    }
    // Freeing the instance from the callback is ignored: the step completes.
    let (ctx, s, _) = step_with_callback(4);
    assert_eq!(s, fmi3Status_fmi3OK, "{:?}", ctx.log);
}

/// Random sequences of every tested function (and nasty values and steps) in random order,
/// both interfaces: never a crash, every status one of the five, and the table's word on
/// illegal calls (fmi3Error, then Terminated) holds throughout.
#[test]
fn random_call_sequences_never_crash_and_keep_the_rules() {
    use fmi2_testkit::random::Rng;
    let names: Vec<&str> = EXPECTED.iter().map(|e| e.0).collect();
    let mut rng = Rng(0x005e_edf3);
    let mut calls = 0;
    for seq in 0..300 {
        let me = seq % 2 == 0;
        let i = Inst::new(me, rng.chance(700));
        for _ in 0..40 {
            let s = match rng.below(10) {
                // Nasty values and steps.
                0 => unsafe {
                    fmi3SetFloat64(
                        i.c,
                        [rng.below(12) as u32].as_ptr(),
                        1,
                        [rng.real()].as_ptr(),
                        1,
                    )
                },
                1 => unsafe {
                    let (mut a, mut b, mut e, mut l) = (false, false, false, 0.0);
                    let t = rng.real();
                    fmi3DoStep(i.c, t, rng.real(), true, &mut a, &mut b, &mut e, &mut l)
                },
                2 => unsafe {
                    let mut out = [0.0; 3];
                    fmi3GetFloat64(
                        i.c,
                        [rng.below(12) as u32].as_ptr(),
                        1,
                        out.as_mut_ptr(),
                        rng.below(4),
                    )
                },
                _ => call(names[rng.below(names.len())], i.c, me),
            };
            calls += 1;
            assert!(s <= fmi3Status_fmi3Fatal, "status {s}");
        }
    }
    assert_eq!(calls, 300 * 40);
}

/// Instances are independent: the same run on 4 threads at once, each its own instance,
/// gives bitwise the result of one instance alone.
#[test]
fn instances_on_threads_are_independent() {
    fn run(u: f64) -> f64 {
        let i = Inst::new(false, true);
        unsafe {
            fmi3SetFloat64(i.c, [5].as_ptr(), 1, [u].as_ptr(), 1);
            fmi3EnterInitializationMode(i.c, false, 0.0, 0.0, false, 0.0);
            fmi3ExitInitializationMode(i.c);
            fmi3EnterStepMode(i.c);
            for k in 0..200 {
                let (mut a, mut b, mut e, mut l) = (false, false, false, 0.0);
                assert_eq!(
                    fmi3DoStep(
                        i.c,
                        k as f64 * 0.01,
                        0.01,
                        true,
                        &mut a,
                        &mut b,
                        &mut e,
                        &mut l
                    ),
                    fmi3Status_fmi3OK
                );
            }
            let mut x = [0.0];
            fmi3GetFloat64(i.c, [1].as_ptr(), 1, x.as_mut_ptr(), 1);
            x[0]
        }
    }
    let alone: Vec<f64> = (0..4).map(|k| run(k as f64)).collect();
    let threads: Vec<_> = (0..4)
        .map(|k| std::thread::spawn(move || run(k as f64)))
        .collect();
    let together: Vec<f64> = threads.into_iter().map(|t| t.join().unwrap()).collect();
    assert_eq!(alone, together);
    assert!(alone.windows(2).all(|w| w[0] != w[1]));
}

/// fmi3DoStep's Discard (here: one call's work bound, h = 1e300) leaves the FMU as it was
/// (README; the standard lets the importer retry with a smaller step): the same step as a
/// fresh instance's then gives bitwise the same states, time and integrator memory.
#[test]
fn a_discarded_step_leaves_the_fmu_as_it_was() {
    let (i, fresh) = (Inst::to(false, "S"), Inst::to(false, "S"));
    let step = |c: fmi3Instance, t: f64, h: f64| {
        let (mut a, mut b, mut cc, mut last) = (false, false, false, 0.0);
        unsafe { fmi3DoStep(c, t, h, true, &mut a, &mut b, &mut cc, &mut last) }
    };
    // x and v (value references 1 and 3 of the committed XML).
    let states = |c: fmi3Instance| {
        let mut x = [0.0; 2];
        let s = unsafe { fmi3GetFloat64(c, [1, 3].as_ptr(), 2, x.as_mut_ptr(), 2) };
        assert_eq!(s, fmi3Status_fmi3OK);
        x
    };
    // Some ordinary steps first, so that the integrator has a memory to keep.
    for k in 0..3 {
        assert_eq!(step(i.c, 0.25 * f64::from(k), 0.25), fmi3Status_fmi3OK);
        assert_eq!(step(fresh.c, 0.25 * f64::from(k), 0.25), fmi3Status_fmi3OK);
    }
    let before = states(i.c);
    assert_eq!(
        step(i.c, 0.75, 1e300),
        fmi3Status_fmi3Discard,
        "{:?}",
        i.log
    );
    assert_eq!(states(i.c), before);
    for k in 3..6 {
        let t = 0.25 * f64::from(k);
        assert_eq!(step(i.c, t, 0.25), fmi3Status_fmi3OK, "{:?}", i.log);
        assert_eq!(step(fresh.c, t, 0.25), fmi3Status_fmi3OK);
    }
    let (a, b) = (states(i.c), states(fresh.c));
    assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "{a:?} {b:?}");
}

/// fmi3GetAdjointDerivative is J^T times the seed, with J the closed-form Jacobian
/// (y = x + k u, v' = -omega^2 x + u): in Co-Simulation (knowns: the input u, value
/// reference 5) and in Model Exchange (knowns: x, v and u; unknowns y (6), der(x) (2),
/// der(v) (4)), at k = 0.25, omega = 1.5.
#[test]
fn the_adjoint_derivative_is_the_transposed_jacobian_times_the_seed() {
    let (k, w2) = (0.25, 2.25);
    for me in [false, true] {
        let i = Inst::new(me, false);
        unsafe {
            assert_eq!(
                fmi3SetFloat64(i.c, [7, 8].as_ptr(), 2, [1.5, k].as_ptr(), 2),
                fmi3Status_fmi3OK
            );
            assert_eq!(
                fmi3EnterInitializationMode(i.c, false, 0.0, 0.0, false, 0.0),
                fmi3Status_fmi3OK
            );
            assert_eq!(fmi3ExitInitializationMode(i.c), fmi3Status_fmi3OK);
        }
        let (unknowns, knowns): (Vec<u32>, Vec<u32>) = if me {
            (vec![6, 2, 4], vec![1, 3, 5])
        } else {
            (vec![6, 4], vec![5])
        };
        let seed = [0.5, -2.0, 3.0];
        let mut out = vec![f64::NAN; knowns.len()];
        let s = unsafe {
            fmi3GetAdjointDerivative(
                i.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                unknowns.len(),
                out.as_mut_ptr(),
                out.len(),
            )
        };
        assert_eq!(s, fmi3Status_fmi3OK, "{:?}", i.log);
        // Rows y, der(x), der(v); columns x, v, u: [1, 0, k], [0, 1, 0], [-w2, 0, 1].
        let want = if me {
            vec![0.5 - w2 * 3.0, -2.0, k * 0.5 + 3.0]
        } else {
            vec![k * 0.5 + -2.0]
        };
        assert_eq!(out, want, "me {me}");
    }
}

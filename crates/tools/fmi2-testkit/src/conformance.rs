//! Conformance from the standard's tables (`crate::standard`, written out from FMI 2.0
//! sections 3.2.3 and 4.2.4): every function in every reachable state, for both interfaces. Legal calls succeed (or, for a capability the XML declares
//! false, fail with a message that says so); illegal calls return fmi2Error and log why,
//! and the instance then still answers getters and fmi2Reset.
#![allow(clippy::missing_safety_doc, clippy::panic, clippy::unwrap_used)]

use crate::standard::{legal, lenient, table_allows};
use fmi_sys::fmi2 as sys;
use fmi2_export::state_machine::{Call, RULES, State, states_of};
use fmi2_host::{DISCARD, ERROR, Fmi2Binding, Fmu, Instance, Kind, OK, WARNING};

/// What the conformance run needs to know about a model.
pub struct Spec {
    /// A continuous Real input, and a harmless value for it.
    pub input: u32,
    pub input_value: f64,
    /// A Real output to read.
    pub output: u32,
    /// The number of continuous states.
    pub n_states: usize,
    /// A Boolean that may be set while stepping (tunable or input), if the model has one.
    pub boolean: Option<u32>,
    /// Make the next step of an initialized Co-Simulation instance fail: must return
    /// fmi2Discard (the step-failed state).
    pub fail_step: fn(&Instance) -> u32,
}

/// Drive a fresh instance into `state`; None if the state cannot be reached.
pub fn reach<'a>(fmu: &'a Fmu, kind: Kind, state: State, spec: &Spec) -> Option<Instance<'a>> {
    let i = fmu.instantiate("t", kind, true).ok()?;
    let l = &fmu.lib;
    // SAFETY: valid handle.
    unsafe {
        match state {
            State::Instantiated => {}
            State::InitializationMode => assert_eq!(i.enter_init(), OK),
            State::EventMode | State::StepComplete => assert_eq!(i.init(None, None), OK),
            State::ContinuousTimeMode => {
                assert_eq!(i.init(None, None), OK);
                assert_eq!(l.fmi2EnterContinuousTimeMode(i.c), OK);
            }
            State::StepFailed => {
                assert_eq!(i.init(None, None), OK);
                assert_eq!(
                    (spec.fail_step)(&i),
                    DISCARD,
                    "the spec's fail_step did not fail a step"
                );
            }
            State::Terminated => {
                assert_eq!(i.init(None, None), OK);
                assert_eq!(i.terminate(), OK);
            }
            State::Error => {
                assert_eq!(i.init(None, None), OK);
                assert_eq!(l.fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0), ERROR);
            }
            _ => return None,
        }
    }
    i.log.take();
    Some(i)
}

/// Call `call` with well-formed arguments.
pub unsafe fn invoke(l: &Fmi2Binding, c: sys::fmi2Component, call: Call, spec: &Spec) -> u32 {
    let vr = [spec.output];
    let n_x = spec.n_states;
    let mut big = vec![0.0f64; n_x.max(2)];
    let zeros = vec![0.0f64; n_x];
    let b_vr = [spec.boolean.unwrap_or(0)];
    let n_b = usize::from(spec.boolean.is_some());
    let mut r = [0.0f64; 2];
    let mut n = [0i32; 1];
    let mut b = [0i32; 1];
    let mut s: [sys::fmi2String; 1] = [std::ptr::null()];
    let mut st: sys::fmi2FMUstate = std::ptr::null_mut();
    let mut sz = 0usize;
    let mut ev = sys::fmi2EventInfo::default();
    let mut status: sys::fmi2Status = 0;
    // SAFETY: every pointer is valid for the length given.
    unsafe {
        match call {
            Call::SetDebugLogging => l.fmi2SetDebugLogging(c, 1, 0, std::ptr::null()),
            Call::FreeInstance => {
                l.fmi2FreeInstance(c);
                OK
            }
            Call::SetupExperiment => l.fmi2SetupExperiment(c, 1, 1e-6, 0.0, 0, 0.0),
            Call::EnterInitializationMode => l.fmi2EnterInitializationMode(c),
            Call::ExitInitializationMode => l.fmi2ExitInitializationMode(c),
            Call::Terminate => l.fmi2Terminate(c),
            Call::Reset => l.fmi2Reset(c),
            Call::GetReal => l.fmi2GetReal(c, vr.as_ptr(), 1, r.as_mut_ptr()),
            Call::GetInteger => l.fmi2GetInteger(c, vr.as_ptr(), 0, n.as_mut_ptr()),
            Call::GetBoolean => l.fmi2GetBoolean(c, b_vr.as_ptr(), n_b, b.as_mut_ptr()),
            Call::GetString => l.fmi2GetString(c, vr.as_ptr(), 0, s.as_mut_ptr()),
            Call::SetReal => {
                l.fmi2SetReal(c, [spec.input].as_ptr(), 1, [spec.input_value].as_ptr())
            }
            Call::SetInteger => l.fmi2SetInteger(c, vr.as_ptr(), 0, n.as_ptr()),
            Call::SetBoolean => l.fmi2SetBoolean(c, b_vr.as_ptr(), n_b, [0].as_ptr()),
            Call::SetString => l.fmi2SetString(c, vr.as_ptr(), 0, s.as_ptr()),
            // Each FMU-state call after the fmi2GetFMUstate it needs (legal in the same states).
            Call::GetFMUstate
            | Call::SetFMUstate
            | Call::FreeFMUstate
            | Call::SerializedFMUstateSize
            | Call::SerializeFMUstate
            | Call::DeSerializeFMUstate => {
                let got = l.fmi2GetFMUstate(c, &mut st);
                if got != OK {
                    return got;
                }
                let s = match call {
                    Call::SetFMUstate => l.fmi2SetFMUstate(c, st),
                    Call::SerializedFMUstateSize => l.fmi2SerializedFMUstateSize(c, st, &mut sz),
                    Call::SerializeFMUstate | Call::DeSerializeFMUstate => {
                        let _ = l.fmi2SerializedFMUstateSize(c, st, &mut sz);
                        let mut buf = vec![0 as sys::fmi2Byte; sz];
                        let s = l.fmi2SerializeFMUstate(c, st, buf.as_mut_ptr(), sz);
                        if call == Call::DeSerializeFMUstate && s == OK {
                            let mut st2: sys::fmi2FMUstate = std::ptr::null_mut();
                            let d = l.fmi2DeSerializeFMUstate(c, buf.as_ptr(), sz, &mut st2);
                            let _ = l.fmi2FreeFMUstate(c, &mut st2);
                            d
                        } else {
                            s
                        }
                    }
                    _ => OK,
                };
                let freed = l.fmi2FreeFMUstate(c, &mut st);
                if s == OK { freed } else { s }
            }
            Call::GetDirectionalDerivative => l.fmi2GetDirectionalDerivative(
                c,
                vr.as_ptr(),
                1,
                [spec.input].as_ptr(),
                1,
                [1.0].as_ptr(),
                r.as_mut_ptr(),
            ),
            Call::EnterEventMode => l.fmi2EnterEventMode(c),
            Call::NewDiscreteStates => l.fmi2NewDiscreteStates(c, &mut ev),
            Call::EnterContinuousTimeMode => l.fmi2EnterContinuousTimeMode(c),
            Call::CompletedIntegratorStep => {
                l.fmi2CompletedIntegratorStep(c, 1, &mut b[0], &mut n[0])
            }
            Call::SetTime => l.fmi2SetTime(c, 0.0),
            Call::SetContinuousStates => l.fmi2SetContinuousStates(c, zeros.as_ptr(), n_x),
            Call::GetDerivatives => l.fmi2GetDerivatives(c, big.as_mut_ptr(), n_x),
            Call::GetEventIndicators => l.fmi2GetEventIndicators(c, std::ptr::null_mut(), 0),
            Call::GetContinuousStates => l.fmi2GetContinuousStates(c, big.as_mut_ptr(), n_x),
            Call::GetNominalsOfContinuousStates => {
                l.fmi2GetNominalsOfContinuousStates(c, big.as_mut_ptr(), n_x)
            }
            Call::SetRealInputDerivatives => l.fmi2SetRealInputDerivatives(
                c,
                [spec.input].as_ptr(),
                1,
                [1].as_ptr(),
                [0.0].as_ptr(),
            ),
            Call::GetRealOutputDerivatives => {
                l.fmi2GetRealOutputDerivatives(c, vr.as_ptr(), 1, [1].as_ptr(), r.as_mut_ptr())
            }
            Call::DoStep => l.fmi2DoStep(c, 0.0, 0.01, 1),
            Call::CancelStep => l.fmi2CancelStep(c),
            Call::GetStatus => {
                l.fmi2GetStatus(c, sys::fmi2StatusKind_fmi2DoStepStatus, &mut status)
            }
            Call::GetRealStatus => {
                l.fmi2GetRealStatus(c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut r[0])
            }
            Call::GetIntegerStatus => {
                l.fmi2GetIntegerStatus(c, sys::fmi2StatusKind_fmi2PendingStatus, &mut n[0])
            }
            Call::GetBooleanStatus => {
                l.fmi2GetBooleanStatus(c, sys::fmi2StatusKind_fmi2Terminated, &mut b[0])
            }
            Call::GetStringStatus => {
                l.fmi2GetStringStatus(c, sys::fmi2StatusKind_fmi2PendingStatus, &mut s[0])
            }
        }
    }
}

/// Legal calls whose answer is not fmi2OK by design.
pub fn expected_legal(call: Call) -> &'static [u32] {
    match call {
        // After a failed (diverging) step an output, or its derivative, may not be finite:
        // its read is then discarded, never answered with OK.
        Call::GetRealOutputDerivatives | Call::GetReal | Call::GetDirectionalDerivative => {
            &[OK, WARNING, DISCARD]
        }
        // Steps never pend, so there is no such status to report.
        Call::GetStatus | Call::GetIntegerStatus | Call::GetStringStatus => &[DISCARD],
        _ => &[OK, WARNING],
    }
}

/// Call every function in every reachable state of interface `kind`; returns the number
/// of (state, function) pairs checked; panics with the context on a mismatch.
pub fn every_call_in_every_state(fmu: &Fmu, kind: Kind, spec: &Spec) -> usize {
    let me = kind == Kind::ModelExchange;
    let mut checked = 0;
    for &state in states_of(me) {
        for rule in RULES {
            let Some(inst) = reach(fmu, kind, state, spec) else {
                continue;
            };
            // SAFETY: valid handle and arguments.
            let status = unsafe { invoke(&fmu.lib, inst.c, rule.call, spec) };
            let msgs = if rule.call == Call::FreeInstance {
                Vec::new()
            } else {
                inst.log.take()
            };
            // The standard's table (crate::standard), not the guard's: the guard must meet
            // it, or be lenient where `lenient` says so and why.
            // SetReal sets a continuous input (a rule per variable); SetInteger and SetString
            // set no variable, SetBoolean an input or tunable parameter if there is one.
            let by_standard = match rule.call {
                Call::SetReal => legal(rule.call, state, me, spec.n_states),
                _ => table_allows(rule.call, state, me, spec.n_states),
            };
            let leniency = lenient(rule.call, state, me);
            let legal = by_standard || leniency.is_some();
            let ctx = format!(
                "{} in {state:?} ({kind:?}): status {status}, log {msgs:?}",
                rule.name
            );
            if rule.call == Call::FreeInstance {
                // void: must not crash; the handle is gone, do not free it again.
                std::mem::forget(inst);
            } else if legal {
                assert!(
                    expected_legal(rule.call).contains(&status),
                    "legal call failed: {ctx}"
                );
                if status >= DISCARD {
                    assert!(!msgs.is_empty(), "no message: {ctx}");
                }
            } else {
                assert_eq!(status, ERROR, "illegal call not refused: {ctx}");
                assert!(
                    msgs.iter().any(|m| m.status == ERROR
                        && (m.text.contains("not allowed in state")
                            || m.text.contains("not part of"))),
                    "illegal call without its message: {ctx}"
                );
                // After fmi2Error: getters and reset still work (a getter may discard a
                // non-finite output, as the input that failed a step leaves it: not refused).
                let mut v = [0.0];
                // SAFETY: valid handle.
                unsafe {
                    let got =
                        fmu.lib
                            .fmi2GetReal(inst.c, [spec.output].as_ptr(), 1, v.as_mut_ptr());
                    assert!(
                        got == OK || (got == DISCARD && !v[0].is_finite()),
                        "{ctx}: fmi2GetReal {got}"
                    );
                    assert_eq!(fmu.lib.fmi2Reset(inst.c), OK, "{ctx}");
                }
            }
            if legal && rule.call != Call::FreeInstance {
                assert_state_after(fmu, kind, state, rule.call, status, spec, &ctx);
            }
            checked += 1;
        }
    }
    checked
}

/// The state a legal call that returned `status` in `state` leads to, written from the
/// transitions of FMI 2.0's state machines (sections 3.2.3 and 4.2.4), not from the
/// guard's table. None: the run does not follow it (fmi2Fatal).
pub fn standard_next(call: Call, state: State, status: u32, me: bool) -> Option<State> {
    Some(match status {
        ERROR => State::Error,
        DISCARD if call == Call::DoStep => State::StepFailed,
        OK | WARNING => match call {
            Call::EnterInitializationMode => State::InitializationMode,
            Call::ExitInitializationMode if me => State::EventMode,
            Call::ExitInitializationMode => State::StepComplete,
            Call::EnterEventMode => State::EventMode,
            Call::EnterContinuousTimeMode => State::ContinuousTimeMode,
            Call::Terminate => State::Terminated,
            Call::Reset => State::Instantiated,
            // The run's FMU state was taken in this same state: restoring it stays.
            _ => state,
        },
        DISCARD => state,
        _ => return None,
    })
}

/// Calls that change no state when legal and are refused by the table when not: which of
/// them are legal tells the states of each interface apart (Terminated and Error of Model
/// Exchange admit the same calls, and are then told apart by the status).
fn probes(me: bool) -> &'static [Call] {
    if me {
        &[
            Call::SetupExperiment,
            Call::ExitInitializationMode,
            Call::NewDiscreteStates,
            Call::CompletedIntegratorStep,
            Call::Terminate,
        ]
    } else {
        &[
            Call::SetupExperiment,
            Call::ExitInitializationMode,
            Call::DoStep,
            Call::GetStatus,
            Call::Terminate,
        ]
    }
}

/// After `call` in `state` (which returned `status`), the instance is in the state the
/// standard says: each probe, on a fresh instance driven the same way, is legal exactly
/// where the standard's table says it is in that state.
fn assert_state_after(
    fmu: &Fmu,
    kind: Kind,
    state: State,
    call: Call,
    status: u32,
    spec: &Spec,
    ctx: &str,
) {
    let me = kind == Kind::ModelExchange;
    let Some(expected) = standard_next(call, state, status, me) else {
        return;
    };
    for &probe in probes(me) {
        let Some(inst) = reach(fmu, kind, state, spec) else {
            return;
        };
        // SAFETY: valid handle and arguments.
        let again = unsafe { invoke(&fmu.lib, inst.c, call, spec) };
        if again != status {
            // A call whose status depends on what came before (none today): not followed.
            continue;
        }
        inst.log.take();
        // SAFETY: valid handle and arguments.
        let s = unsafe { invoke(&fmu.lib, inst.c, probe, spec) };
        let msgs = inst.log.take();
        let refused = s == ERROR
            && msgs
                .iter()
                .any(|m| m.text.contains("not allowed in state") || m.text.contains("not part of"));
        let should = legal(probe, expected, me, spec.n_states);
        assert_eq!(
            !refused,
            should,
            "after {ctx}: expected state {expected:?}, but {} is {} there: {msgs:?}",
            probe.name(),
            if refused { "refused" } else { "accepted" }
        );
    }
}

/// [`every_call_in_every_state`] for Co-Simulation and Model Exchange; the pairs checked.
pub fn both_interfaces(fmu: &Fmu, spec: &Spec) -> usize {
    [Kind::CoSimulation, Kind::ModelExchange]
        .iter()
        .map(|k| every_call_in_every_state(fmu, *k, spec))
        .sum()
}

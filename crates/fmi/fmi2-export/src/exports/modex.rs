//! The Model Exchange functions (chapter 3); the logic is in instance/modex.rs.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::*;

// ---- Model Exchange -----------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    guarded(c, Call::EnterEventMode, |i| i.enter_event_mode())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    fmi2eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    guarded(c, Call::NewDiscreteStates, |inst| {
        // SAFETY: importer-provided pointer to one struct.
        let Some(info) = (unsafe { arr_mut(fmi2eventInfo, 1) }).and_then(|v| v.first_mut()) else {
            return null_arg(inst, Call::NewDiscreteStates, "eventInfo", 1);
        };
        // No state events; a sampled model's samples are time events.
        *info = fmi2EventInfo::default();
        if let Some(t_next) = inst.update_samples() {
            info.nextEventTimeDefined = 1;
            info.nextEventTime = t_next;
        }
        Status::Ok
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    guarded(c, Call::EnterContinuousTimeMode, |i| {
        i.enter_continuous_time_mode()
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    guarded(c, Call::CompletedIntegratorStep, |inst| {
        // SAFETY: importer-provided pointers to one value each.
        let e = unsafe { arr_mut(enterEventMode, 1) }.and_then(|v| v.first_mut());
        let t = unsafe { arr_mut(terminateSimulation, 1) }.and_then(|v| v.first_mut());
        let (Some(e), Some(t)) = (e, t) else {
            return null_arg(
                inst,
                Call::CompletedIntegratorStep,
                "enterEventMode or terminateSimulation",
                1,
            );
        };
        *e = fmi2False as fmi2Boolean;
        *t = fmi2False as fmi2Boolean;
        Status::Ok
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    guarded(c, Call::SetTime, |inst| inst.set_time(time))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    guarded(c, Call::SetContinuousStates, |inst| {
        // SAFETY: importer-provided array of nx elements.
        let Some(x) = (unsafe { arr(x, nx) }) else {
            return null_arg(inst, Call::SetContinuousStates, "x", nx);
        };
        inst.set_continuous_states(x)
    })
}

fn state_array(
    c: fmi2Component,
    call: Call,
    x: *mut fmi2Real,
    nx: usize,
    f: fn(&mut Core, &mut [f64]) -> Status,
) -> fmi2Status {
    guarded(c, call, |inst| {
        // SAFETY: importer-provided array of nx elements.
        let Some(out) = (unsafe { arr_mut(x, nx) }) else {
            return null_arg(inst, call, "array", nx);
        };
        f(inst, out)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    state_array(
        c,
        Call::GetDerivatives,
        derivatives,
        nx,
        Core::get_derivatives,
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    state_array(
        c,
        Call::GetContinuousStates,
        x,
        nx,
        Core::get_continuous_states,
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    state_array(
        c,
        Call::GetNominalsOfContinuousStates,
        x,
        nx,
        Core::get_nominals,
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    _z: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    guarded(c, Call::GetEventIndicators, |inst| {
        inst.get_event_indicators(ni)
    })
}

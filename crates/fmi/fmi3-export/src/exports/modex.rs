//! Model Exchange (FMI 3.0 section 3.2): time, continuous states, derivatives, nominals,
//! event indicators and the mode changes; the logic is the core's (instance/modex.rs).
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::*;

simple!(
    fmi3EnterContinuousTimeMode,
    EnterContinuousTimeMode,
    enter_continuous_time_mode
);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    c: fmi3Instance,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3CompletedIntegratorStep", Kind::CompletedIntegratorStep);
    let _ = noSetFMUStatePriorToCurrentPoint;
    guarded(c, CALL, |inst| {
        if enterEventMode.is_null() || terminateSimulation.is_null() {
            return null_arg(inst, CALL, "enterEventMode or terminateSimulation", 1);
        }
        // No step events and no reason to stop.
        put(enterEventMode, false);
        put(terminateSimulation, false);
        Status::Ok
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetTime(c: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    const CALL: Call = Call::new("fmi3SetTime", Kind::SetTime);
    guarded(c, CALL, |inst| inst.set_time(time))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    c: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3SetContinuousStates", Kind::SetContinuousStates);
    guarded(c, CALL, |inst| {
        // SAFETY: an importer-provided array of the given length.
        match unsafe { arr(continuousStates, nContinuousStates) } {
            Some(x) => inst.set_continuous_states(x),
            None => null_arg(inst, CALL, "continuousStates", nContinuousStates),
        }
    })
}

/// The functions that fill an array of the states' length.
macro_rules! states_out {
    ($name:ident, $kind:ident, $arg:literal, $method:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            out: *mut fmi3Float64,
            n: usize,
        ) -> fmi3Status {
            const CALL: Call = Call::new(stringify!($name), Kind::$kind);
            guarded(c, CALL, |inst| {
                // SAFETY: an importer-provided array of the given length.
                match unsafe { arr_mut(out, n) } {
                    Some(o) => inst.$method(o),
                    None => null_arg(inst, CALL, $arg, n),
                }
            })
        }
    };
}

states_out!(
    fmi3GetContinuousStates,
    GetContinuousStates,
    "continuousStates",
    get_continuous_states
);
states_out!(
    fmi3GetContinuousStateDerivatives,
    GetContinuousStates,
    "derivatives",
    get_derivatives
);
states_out!(
    fmi3GetNominalsOfContinuousStates,
    GetNominals,
    "nominals",
    get_nominals
);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    c: fmi3Instance,
    eventIndicators: *mut fmi3Float64,
    nEventIndicators: usize,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3GetEventIndicators", Kind::GetContinuousStates);
    let _ = eventIndicators;
    guarded(c, CALL, |inst| inst.get_event_indicators(nEventIndicators))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    c: fmi3Instance,
    nEventIndicators: *mut usize,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3GetNumberOfEventIndicators", Kind::NumberOf);
    guarded(c, CALL, |inst| {
        if put(nEventIndicators, 0) {
            Status::Ok
        } else {
            null_arg(inst, CALL, "nEventIndicators", 1)
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    c: fmi3Instance,
    nContinuousStates: *mut usize,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3GetNumberOfContinuousStates", Kind::NumberOf);
    guarded(c, CALL, |inst| {
        if put(nContinuousStates, inst.n_states()) {
            Status::Ok
        } else {
            null_arg(inst, CALL, "nContinuousStates", 1)
        }
    })
}

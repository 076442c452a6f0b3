//! Co-Simulation (FMI 3.0 section 4.2): fmi3DoStep, fmi3EnterStepMode, output derivatives;
//! and the Event Mode functions both interfaces share.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::*;

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    c: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3DoStep", Kind::DoStep);
    let _ = noSetFMUStatePriorToCurrentPoint;
    guarded_with(c, CALL, |inst, intermediate| {
        let outs = [eventHandlingNeeded, terminateSimulation, earlyReturn];
        if outs.iter().any(|p| p.is_null()) || lastSuccessfulTime.is_null() {
            return null_arg(inst, CALL, "an output flag or lastSuccessfulTime", 1);
        }
        let s = inst.do_step3(
            currentCommunicationPoint,
            communicationStepSize,
            intermediate,
        );
        // No early return: the step ends at t + h, or where it failed; a sample instant
        // reached there is an event (with eventModeUsed).
        for p in outs {
            put(p, false);
        }
        put(
            eventHandlingNeeded,
            s <= Status::Warning && inst.event_handling_needed(),
        );
        put(lastSuccessfulTime, inst.last_successful_time());
        s
    })
}

simple!(fmi3EnterStepMode, EnterStepMode, enter_step_mode);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3GetOutputDerivatives", Kind::OutputDerivatives);
    guarded(c, CALL, |inst| {
        // SAFETY: importer-provided arrays of the given lengths.
        let (Some(vrs), Some(ord), Some(out)) = (
            unsafe { arr(valueReferences, nValueReferences) },
            unsafe { arr(orders, nValueReferences) },
            unsafe { arr_mut(values, nValues) },
        ) else {
            return null_arg(
                inst,
                CALL,
                "valueReferences, orders or values",
                nValueReferences,
            );
        };
        inst.output_derivatives(vrs, ord, out)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    c: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3UpdateDiscreteStates", Kind::UpdateDiscreteStates);
    guarded(c, CALL, |inst| {
        let flags = [
            discreteStatesNeedUpdate,
            terminateSimulation,
            nominalsOfContinuousStatesChanged,
            valuesOfContinuousStatesChanged,
            nextEventTimeDefined,
        ];
        if flags.iter().any(|p| p.is_null()) || nextEventTime.is_null() {
            return null_arg(inst, CALL, "an output flag or nextEventTime", 1);
        }
        let (values, t_next) = inst.update_discrete_states();
        for (p, v) in flags.into_iter().zip(values) {
            put(p, v);
        }
        put(nextEventTime, t_next);
        Status::Ok
    })
}

/// No model partitions to evaluate (providesEvaluateDiscreteStates="false": the standard
/// says the call is then ignored).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status {
    const CALL: Call = Call::new("fmi3EvaluateDiscreteStates", Kind::EvaluateDiscreteStates);
    guarded(c, CALL, |_| Status::Ok)
}

//! What FMI 3.0 offers and these FMUs do not have: clocks, structural parameters
//! (Configuration Mode), Scheduled Execution, per-element dependencies. Each function
//! exists (importers bind them all), is guarded by the call table, and refuses with the
//! attribute of modelDescription.xml that says why; lists of no value references are empty
//! requests and succeed.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::*;

fn refuse(inst: &mut Instance, why: &str) -> Status {
    inst.report(Status::Error, why)
}

const NO_CLOCKS: &str = "this FMU declares no Clock variables";

/// The clock and interval functions: (NULL, 0) is an empty request, any reference unknown.
macro_rules! clocked {
    ($name:ident, $kind:ident, ($($arg:ident: $t:ty),*)) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            $($arg: $t),*
        ) -> fmi3Status {
            const CALL: Call = Call::new(stringify!($name), Kind::$kind);
            let _ = ($($arg),*);
            guarded(c, CALL, |inst| {
                // SAFETY: an importer-provided array of the given length.
                match unsafe { arr(valueReferences, nValueReferences) } {
                    Some([]) => Status::Ok,
                    Some([vr, ..]) => {
                        let msg = format!("value reference {vr} is not a Clock: {NO_CLOCKS}");
                        refuse(inst, &msg)
                    }
                    None => null_arg(inst, CALL, "valueReferences", nValueReferences),
                }
            })
        }
    };
}

clocked!(fmi3GetClock, ClockGet, (values: *mut fmi3Clock));
clocked!(fmi3SetClock, ClockSet, (values: *const fmi3Clock));
clocked!(fmi3GetIntervalDecimal, ClockTiming, (intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier));
clocked!(fmi3GetIntervalFraction, ClockTiming, (counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier));
clocked!(fmi3GetShiftDecimal, ClockTiming, (shifts: *mut fmi3Float64));
clocked!(fmi3GetShiftFraction, ClockTiming, (counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64));
clocked!(fmi3SetIntervalDecimal, ClockTiming, (intervals: *const fmi3Float64));
clocked!(fmi3SetIntervalFraction, ClockTiming, (counters: *const fmi3UInt64, resolutions: *const fmi3UInt64));
clocked!(fmi3SetShiftDecimal, ClockTiming, (shifts: *const fmi3Float64));
clocked!(fmi3SetShiftFraction, ClockTiming, (counters: *const fmi3UInt64, resolutions: *const fmi3UInt64));

macro_rules! refused {
    ($name:ident, $kind:ident, $why:literal) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi3Instance) -> fmi3Status {
            const CALL: Call = Call::new(stringify!($name), Kind::$kind);
            guarded(c, CALL, |inst| refuse(inst, $why))
        }
    };
}

refused!(
    fmi3EnterConfigurationMode,
    Configuration,
    "this FMU has no structural parameters, so it must not be called (FMI 3.0 section 2.3.2)"
);
refused!(
    fmi3ExitConfigurationMode,
    Configuration,
    "not in Configuration Mode: this FMU has no structural parameters"
);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    c: fmi3Instance,
    clockReference: fmi3ValueReference,
    activationTime: fmi3Float64,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3ActivateModelPartition", Kind::ActivateModelPartition);
    let _ = (clockReference, activationTime);
    guarded(c, CALL, |_| Status::Error)
}

/// No fmi3InstantiateScheduledExecution: modelDescription.xml declares no
/// <ScheduledExecution>, so the importer gets NULL (and nothing is logged: there is no
/// instance to log for, and the callback may be absent).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    clockUpdate: fmi3ClockUpdateCallback,
    lockPreemption: fmi3LockPreemptionCallback,
    unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let log = crate::logging::logger(logMessage, instanceEnvironment, loggingOn);
    let _ = (
        instanceName,
        instantiationToken,
        resourcePath,
        visible,
        clockUpdate,
        lockPreemption,
        unlockPreemption,
    );
    log.log(
        Status::Error,
        Category::Error,
        "fmi3InstantiateScheduledExecution: this FMU supports Model Exchange and Co-Simulation, \
         not Scheduled Execution (modelDescription.xml has no <ScheduledExecution>)",
    );
    core::ptr::null_mut()
}

const NO_PER_ELEMENT: &str = "modelDescription.xml declares providesPerElementDependencies=\"false\": \
     the dependencies are those of <ModelStructure>";

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    c: fmi3Instance,
    valueReference: fmi3ValueReference,
    nDependencies: *mut usize,
) -> fmi3Status {
    const CALL: Call = Call::new(
        "fmi3GetNumberOfVariableDependencies",
        Kind::VariableDependencies,
    );
    let _ = (valueReference, nDependencies);
    guarded(c, CALL, |inst| refuse(inst, NO_PER_ELEMENT))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    c: fmi3Instance,
    dependent: fmi3ValueReference,
    elementIndicesOfDependent: *mut usize,
    independents: *mut fmi3ValueReference,
    elementIndicesOfIndependents: *mut usize,
    dependencyKinds: *mut fmi3DependencyKind,
    nDependencies: usize,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3GetVariableDependencies", Kind::VariableDependencies);
    let _ = (
        dependent,
        elementIndicesOfDependent,
        independents,
        elementIndicesOfIndependents,
        dependencyKinds,
        nDependencies,
    );
    guarded(c, CALL, |inst| refuse(inst, NO_PER_ELEMENT))
}

// ---- the variable types this FMU has none of (the macro is in exports.rs) ------------

none_of!(fmi3GetFloat32, fmi3SetFloat32, fmi3Float32, "Float32");
none_of!(fmi3GetInt8, fmi3SetInt8, fmi3Int8, "Int8");
none_of!(fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8, "UInt8");
none_of!(fmi3GetInt16, fmi3SetInt16, fmi3Int16, "Int16");
none_of!(fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16, "UInt16");
none_of!(fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32, "UInt32");
none_of!(fmi3GetInt64, fmi3SetInt64, fmi3Int64, "Int64");
none_of!(fmi3GetUInt64, fmi3SetUInt64, fmi3UInt64, "UInt64");
none_of!(fmi3GetString, fmi3SetString, fmi3String, "String");

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *mut usize,
    values: *mut fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3GetBinary", Kind::Get);
    let _ = (valueSizes, values, nValues);
    guarded(c, CALL, |inst| {
        // SAFETY: an importer-provided array of the given length.
        match unsafe { arr(valueReferences, nValueReferences) } {
            Some(vrs) => inst.no_variables_of("Binary", vrs),
            None => null_arg(inst, CALL, "valueReferences", nValueReferences),
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *const usize,
    values: *const fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3SetBinary", Kind::Set);
    let _ = (valueSizes, values, nValues);
    guarded(c, CALL, |inst| {
        // SAFETY: an importer-provided array of the given length.
        match unsafe { arr(valueReferences, nValueReferences) } {
            Some(vrs) => inst.no_variables_of("Binary", vrs),
            None => null_arg(inst, CALL, "valueReferences", nValueReferences),
        }
    })
}

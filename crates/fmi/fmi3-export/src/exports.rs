//! The exported C functions: every fmi3* function of FMI 3.0 with the exact signature of
//! the standard's headers (checked in `exports/checks.rs` against fmi-sys' typedefs).
//! Each one checks its handle and pointers, asks the call table, catches panics and calls
//! a safe method of [`Instance`].
#![allow(non_snake_case, clippy::missing_safety_doc)]

use crate::handle::{Handle, Intermediate};
use crate::instance::{Callback, Instance};
use crate::logging::raw;
use crate::state_machine::{Call, Kind};
use crate::sys::*;
use core::ffi::c_char;
use fmu_core::Exported;
use fmu_core::boundary::{
    arr, arr_mut, c_strings, contained, instance_name_and_id, instantiating, null_arg_message,
    refuse_instantiation,
};
use fmu_core::{Category, FmuType, Status};

unsafe extern "Rust" {
    /// Defined by the FMU crate with `fmi3_export::bind_model!`.
    safe fn bound_fmi3_model() -> &'static dyn Exported;
}

const ERROR: fmi3Status = fmi3Status_fmi3Error;

/// The guard every instance function goes through.
fn guarded(c: fmi3Instance, call: Call, f: impl FnOnce(&mut Instance) -> Status) -> fmi3Status {
    guarded_with(c, call, |inst, _| f(inst))
}

/// The guard, with the handle's Intermediate Update part (for fmi3DoStep).
fn guarded_with(
    c: fmi3Instance,
    call: Call,
    f: impl FnOnce(&mut Instance, &Intermediate) -> Status,
) -> fmi3Status {
    // SAFETY: from_ptr only dereferences handles that carry our magic number.
    let Some(h) = (unsafe { Handle::from_ptr(c) }) else {
        return ERROR;
    };
    // A call while another runs on this handle (from an importer's callback) never
    // reaches the instance.
    let Some(mut busy) = h.enter() else {
        return raw(h.intermediate.refuse_reentrant(call.name));
    };
    let inst = busy.instance();
    raw(fmu_core::boundary::guarded(inst, call, |inst| {
        f(inst, &h.intermediate)
    }))
}

fn null_arg(inst: &mut Instance, call: Call, what: &str, n: usize) -> Status {
    inst.report(Status::Error, &null_arg_message(call.name, what, n))
}

/// Write `v` through an output pointer the importer passed, if it is not NULL.
fn put<T>(p: *mut T, v: T) -> bool {
    if p.is_null() || !(p as usize).is_multiple_of(core::mem::align_of::<T>()) {
        return false;
    }
    // SAFETY: a non-NULL, aligned pointer to the importer's variable.
    unsafe { *p = v };
    true
}

// ---- functions without an instance ------------------------------------------------------

#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// The body of both fmi3Instantiate* functions.
#[allow(clippy::too_many_arguments)]
fn instantiate(
    name: fmi3String,
    token: fmi3String,
    ty: FmuType,
    logging_on: bool,
    event_mode_used: bool,
    env: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    callback: Option<(fmi3IntermediateUpdateCallback, &[u32])>,
    call: &str,
) -> fmi3Instance {
    instantiating(|| {
        let log = crate::logging::logger(log, env, logging_on);
        // SAFETY: NUL-terminated strings from the importer, or NULL.
        let token = match unsafe { instance_name_and_id(name, token, "instantiationToken") } {
            Ok(t) => t,
            Err(msg) => return refuse_instantiation(log, call, &msg),
        };
        // resourcePath and visible are not used: no model of this layer reads resources
        // or has a window.
        let bound = bound_fmi3_model();
        let callback = callback.map(|(update, required)| {
            // Does the importer intend to set inputs in Intermediate Update Mode?
            let view = crate::vars::View::new(&bound.factory().info()).ok();
            let info = bound.factory().info();
            let sets_inputs = view.is_some_and(|v| {
                required
                    .iter()
                    .any(|vr| v.get(*vr).is_some_and(|x| v.is_input(&info, x)))
            });
            Callback {
                update,
                env,
                sets_inputs,
            }
        });
        match Instance::new(bound, ty, token, log, event_mode_used, callback) {
            Ok(inst) => Box::into_raw(Handle::new(inst)) as fmi3Instance,
            Err(r) => {
                let (log, msg) = *r;
                refuse_instantiation(log, call, &msg)
            }
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = (resourcePath, visible);
    instantiate(
        instanceName,
        instantiationToken,
        FmuType::ModelExchange,
        loggingOn,
        false,
        instanceEnvironment,
        logMessage,
        None,
        "fmi3InstantiateModelExchange",
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    // The FMU never returns early (canReturnEarlyAfterIntermediateUpdate="false").
    let _ = (resourcePath, visible, earlyReturnAllowed);
    // SAFETY: an importer-provided array of the given length; NULL with 0 is empty.
    let required = unsafe {
        arr(
            requiredIntermediateVariables,
            nRequiredIntermediateVariables,
        )
    };
    instantiate(
        instanceName,
        instantiationToken,
        FmuType::CoSimulation,
        loggingOn,
        eventModeUsed,
        instanceEnvironment,
        logMessage,
        intermediateUpdate.map(|u| (Some(u), required.unwrap_or(&[]))),
        "fmi3InstantiateCoSimulation",
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
    // SAFETY: checked by magic; the handle is ours.
    let Some(h) = (unsafe { Handle::from_ptr(c) }) else {
        return;
    };
    if h.is_busy() {
        // From a callback during a call on this instance: freeing it now would pull the
        // instance from under that call.
        return;
    }
    h.invalidate();
    // SAFETY: created by Box::into_raw in instantiate and freed only here (the magic is
    // cleared, so a second free is ignored above).
    let b = unsafe { Box::from_raw(c as *mut Handle) };
    let _ = contained(move || drop(b));
}

// ---- common functions -------------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    c: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3SetDebugLogging", Kind::SetDebugLogging);
    guarded(c, CALL, |inst| {
        // SAFETY: importer-provided array of strings.
        match unsafe { c_strings(categories, nCategories) } {
            Ok(names) => inst.set_debug_logging(loggingOn, &names),
            Err((what, n)) => null_arg(inst, CALL, what, n),
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    c: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    const CALL: Call = Call::new("fmi3EnterInitializationMode", Kind::EnterInitializationMode);
    guarded(c, CALL, |inst| {
        let s = inst.setup_experiment(
            toleranceDefined.then_some(tolerance),
            startTime,
            stopTimeDefined.then_some(stopTime),
        );
        if s != Status::Ok {
            return s;
        }
        inst.enter_initialization_mode()
    })
}

macro_rules! simple {
    ($name:ident, $kind:ident, $method:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi3Instance) -> fmi3Status {
            const CALL: Call = Call::new(stringify!($name), Kind::$kind);
            guarded(c, CALL, |inst| inst.$method())
        }
    };
}

simple!(
    fmi3ExitInitializationMode,
    ExitInitializationMode,
    exit_initialization_mode
);
simple!(fmi3EnterEventMode, EnterEventMode, enter_event_mode3);
simple!(fmi3Terminate, Terminate, terminate);
simple!(fmi3Reset, Reset, reset);

// ---- getting and setting values (section 2.2.6) ------------------------------------------

/// What a setter may do in Intermediate Update Mode: Float64 inputs go to the step's
/// inputs, other types have no intermediate variables.
trait Intermediately: Sized {
    fn set(h: &Handle, call: &str, vrs: &[u32], vals: &[Self]) -> Status;
}

impl Intermediately for f64 {
    fn set(h: &Handle, _call: &str, vrs: &[u32], vals: &[f64]) -> Status {
        h.intermediate.set(vrs, vals)
    }
}

impl Intermediately for i32 {
    fn set(h: &Handle, call: &str, _: &[u32], _: &[i32]) -> Status {
        h.intermediate.refuse_reentrant(call)
    }
}

impl Intermediately for bool {
    fn set(h: &Handle, call: &str, _: &[u32], _: &[bool]) -> Status {
        h.intermediate.refuse_reentrant(call)
    }
}

macro_rules! get_set {
    ($get:ident, $set:ident, $t:ty, $getm:ident, $setm:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            c: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *mut $t,
            nValues: usize,
        ) -> fmi3Status {
            const CALL: Call = Call::new(stringify!($get), Kind::Get);
            guarded(c, CALL, |inst| {
                // SAFETY: importer-provided arrays of the given lengths.
                let (Some(vrs), Some(out)) =
                    (unsafe { arr(valueReferences, nValueReferences) }, unsafe {
                        arr_mut(values, nValues)
                    })
                else {
                    return null_arg(inst, CALL, "valueReferences or values", nValueReferences);
                };
                inst.$getm(vrs, out)
            })
        }

        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            c: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *const $t,
            nValues: usize,
        ) -> fmi3Status {
            const CALL: Call = Call::new(stringify!($set), Kind::Set);
            // SAFETY: importer-provided arrays of the given lengths.
            let arrays = unsafe { (arr(valueReferences, nValueReferences), arr(values, nValues)) };
            // SAFETY: from_ptr only dereferences handles that carry our magic number.
            if let Some(h) = unsafe { Handle::from_ptr(c) }
                && h.is_busy()
            {
                // From the importer's callback during a step: Intermediate Update Mode.
                let (Some(vrs), Some(vals)) = arrays else {
                    return ERROR;
                };
                return raw(<$t as Intermediately>::set(h, CALL.name, vrs, vals));
            }
            guarded(c, CALL, |inst| {
                let (Some(vrs), Some(vals)) = arrays else {
                    return null_arg(inst, CALL, "valueReferences or values", nValueReferences);
                };
                inst.$setm(vrs, vals)
            })
        }
    };
}

get_set!(
    fmi3GetFloat64,
    fmi3SetFloat64,
    fmi3Float64,
    get_float64,
    set_float64
);
get_set!(fmi3GetInt32, fmi3SetInt32, fmi3Int32, get_int32, set_int32);
get_set!(
    fmi3GetBoolean,
    fmi3SetBoolean,
    fmi3Boolean,
    get_boolean,
    set_boolean
);

/// The body of the Get and Set of a type with no variables: an empty list is fine, any
/// value reference is refused with what it is.
///
/// # Safety
/// `vrs` is NULL or points to `n` value references.
unsafe fn refuse_all(
    c: fmi3Instance,
    call: Call,
    vrs: *const fmi3ValueReference,
    n: usize,
    ty: &str,
) -> fmi3Status {
    guarded(c, call, |inst| {
        // SAFETY: per the contract.
        match unsafe { arr(vrs, n) } {
            Some(vrs) => inst.no_variables_of(ty, vrs),
            None => null_arg(inst, call, "valueReferences", n),
        }
    })
}

/// The types this layer declares no variables of: an empty list is fine, any value
/// reference is refused with what it is.
macro_rules! none_of {
    ($get:ident, $set:ident, $t:ty, $ty:literal) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            c: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *mut $t,
            nValues: usize,
        ) -> fmi3Status {
            const CALL: Call = Call::new(stringify!($get), Kind::Get);
            let _ = (values, nValues);
            // SAFETY: an importer-provided array of the given length.
            unsafe { refuse_all(c, CALL, valueReferences, nValueReferences, $ty) }
        }

        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            c: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *const $t,
            nValues: usize,
        ) -> fmi3Status {
            const CALL: Call = Call::new(stringify!($set), Kind::Set);
            let _ = (values, nValues);
            // SAFETY: an importer-provided array of the given length.
            unsafe { refuse_all(c, CALL, valueReferences, nValueReferences, $ty) }
        }
    };
}

// After the macros, which they use.
mod checks;
pub mod cosim;
pub mod fmu_state;
pub mod modex;
pub mod unsupported;

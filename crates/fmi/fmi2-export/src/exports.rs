//! The exported C functions: every fmi2* function of both interfaces with the exact
//! signature of the standard's headers (checked below against fmi-sys' typedefs). Each
//! one checks its handle and pointers, asks the state table, catches panics and calls a
//! safe method of [`Instance`].
#![allow(non_snake_case, non_upper_case_globals, clippy::missing_safety_doc)]

use crate::instance::{Instance, Raw, StatusKind};
use crate::state_machine::Call;
use crate::sys::*;
use core::ffi::c_char;
use fmu_core::Exported;
use fmu_core::Instance as Core;
use fmu_core::boundary::{
    arr, arr_mut, c_strings, contained, instance_name_and_id, instantiating, null_arg_message,
    opt_str, refuse_instantiation,
};
use fmu_core::{FmuType, Status};

unsafe extern "Rust" {
    /// Defined by the FMU crate with `fmi2_export::bind_model!`.
    safe fn bound_model_factory() -> &'static dyn Exported;
}

const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// The guard every instance function goes through (fmu_core::boundary::guarded with
/// this version's call table).
fn guarded(c: fmi2Component, call: Call, f: impl FnOnce(&mut Instance) -> Status) -> fmi2Status {
    // SAFETY: from_handle only dereferences handles that carry our magic number.
    let Some(inst) = (unsafe { Instance::from_handle(c) }) else {
        return ERROR;
    };
    fmu_core::boundary::guarded(inst, call, f).raw()
}

fn null_arg(inst: &mut Instance, call: Call, what: &str, n: usize) -> Status {
    inst.report(Status::Error, &null_arg_message(call.name(), what, n))
}

// ---- functions without an instance ------------------------------------------------------

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    instantiating(|| {
        // Without callbacks there is no channel to report on (FMI 2.0 section 2.1.5
        // requires a logger): NULL, and nothing written to the host's stderr.
        if functions.is_null()
            || !(functions as usize).is_multiple_of(core::mem::align_of::<fmi2CallbackFunctions>())
        {
            return core::ptr::null_mut();
        }
        // Copied: the struct is only valid during this call (FMI 2.0 section 2.1.5).
        // SAFETY: checked non-NULL and aligned above.
        let callbacks = unsafe { *functions };
        if callbacks.logger.is_none() {
            return core::ptr::null_mut();
        }
        // SAFETY: NUL-terminated strings from the importer, or NULL.
        let name = unsafe { opt_str(instanceName) };
        let log = crate::logging::logger(callbacks, name.unwrap_or("?"), loggingOn != 0);
        const CALL: &str = "fmi2Instantiate";
        // SAFETY: as above.
        let guid = match unsafe { instance_name_and_id(instanceName, fmuGUID, "fmuGUID") } {
            Ok(g) => g,
            Err(msg) => return refuse_instantiation(log, CALL, &msg),
        };
        let ty = match fmuType {
            fmi2Type_fmi2ModelExchange => FmuType::ModelExchange,
            fmi2Type_fmi2CoSimulation => FmuType::CoSimulation,
            t => {
                let msg = format!(
                    "fmuType {t} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
                );
                return refuse_instantiation(log, CALL, &msg);
            }
        };
        // fmuResourceLocation and visible are not used: no model of this layer reads
        // resources or has a window.
        let _ = (fmuResourceLocation, visible);
        match Instance::new(bound_model_factory(), ty, guid, log) {
            Ok(inst) => Box::into_raw(inst) as fmi2Component,
            Err(r) => {
                let (log, msg) = *r;
                refuse_instantiation(log, CALL, &msg)
            }
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: checked by magic; the instance is ours.
    let Some(inst) = (unsafe { Instance::from_handle(c) }) else {
        return;
    };
    inst.invalidate();
    // SAFETY: created by Box::into_raw in fmi2Instantiate and freed only here (the magic
    // is cleared, so a second free is refused above).
    let b = unsafe { Box::from_raw(c as *mut Instance) };
    let _ = contained(move || drop(b));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guarded(c, Call::SetDebugLogging, |inst| {
        // SAFETY: importer-provided array of strings.
        match unsafe { c_strings(categories, nCategories) } {
            Ok(names) => inst.set_debug_logging(loggingOn != 0, &names),
            Err((what, n)) => null_arg(inst, Call::SetDebugLogging, what, n),
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    guarded(c, Call::SetupExperiment, |inst| {
        inst.setup_experiment(
            (toleranceDefined != 0).then_some(tolerance),
            startTime,
            (stopTimeDefined != 0).then_some(stopTime),
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded(c, Call::EnterInitializationMode, |i| {
        i.enter_initialization_mode()
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded(c, Call::ExitInitializationMode, |i| {
        i.exit_initialization_mode()
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guarded(c, Call::Terminate, |i| i.terminate())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guarded(c, Call::Reset, |i| i.reset())
}

fn get_values<T>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    f: fn(&mut Core, &[u32], &mut [T]) -> Status,
) -> fmi2Status {
    guarded(c, call, |inst| {
        // SAFETY: importer-provided arrays of nvr elements.
        let (Some(vrs), Some(out)) = (unsafe { arr(vr, nvr) }, unsafe { arr_mut(value, nvr) })
        else {
            return null_arg(inst, call, "vr or value", nvr);
        };
        f(inst, vrs, out)
    })
}

fn set_values<T>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    f: fn(&mut Core, &[u32], &[T]) -> Status,
) -> fmi2Status {
    guarded(c, call, |inst| {
        // SAFETY: importer-provided arrays of nvr elements.
        let (Some(vrs), Some(vals)) = (unsafe { arr(vr, nvr) }, unsafe { arr(value, nvr) }) else {
            return null_arg(inst, call, "vr or value", nvr);
        };
        f(inst, vrs, vals)
    })
}

#[unsafe(no_mangle)]
#[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get_values(c, Call::GetReal, vr, nvr, value, Core::get_real)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_values(c, Call::GetInteger, vr, nvr, value, Core::get_integer)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_values(c, Call::GetBoolean, vr, nvr, value, Core::get_boolean)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    guarded(c, Call::GetString, |inst| {
        // SAFETY: importer-provided arrays of nvr elements.
        let (Some(vrs), Some(_)) = (unsafe { arr(vr, nvr) }, unsafe { arr_mut(value, nvr) }) else {
            return null_arg(inst, Call::GetString, "vr or value", nvr);
        };
        inst.get_string(vrs)
    })
}

#[unsafe(no_mangle)]
#[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set_values(c, Call::SetReal, vr, nvr, value, Core::set_real)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set_values(c, Call::SetInteger, vr, nvr, value, Core::set_integer)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_values(c, Call::SetBoolean, vr, nvr, value, Core::set_boolean)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    guarded(c, Call::SetString, |inst| {
        // SAFETY: importer-provided arrays of nvr elements.
        let (Some(vrs), Some(_)) = (unsafe { arr(vr, nvr) }, unsafe { arr(value, nvr) }) else {
            return null_arg(inst, Call::SetString, "vr or value", nvr);
        };
        inst.set_string(vrs)
    })
}

mod checks;
mod cosim;
mod derivatives;
mod fmu_state;
mod modex;
pub use cosim::*;
pub use derivatives::*;
pub use fmu_state::*;
pub use modex::*;

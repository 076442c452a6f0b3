//! The exported C functions: every fmi2* function of both interfaces with the exact
//! signature of the standard's headers (checked below against fmi-sys' typedefs). Each
//! one checks its handle and pointers, asks the state table, catches panics and calls a
//! safe method of [`Instance`].
#![allow(non_snake_case, non_upper_case_globals, clippy::missing_safety_doc)]

use crate::instance::{FmuState, FmuType, Instance, Status, StatusKind};
use crate::logging::Logger;
use crate::model::Factory;
use crate::state_machine::Call;
use crate::sys::*;
use core::ffi::{CStr, c_char};
use std::cell::Cell;
use std::panic::{AssertUnwindSafe, catch_unwind};

unsafe extern "Rust" {
    /// Defined by the FMU crate with `fmi2_export::bind_model!`.
    safe fn bound_model_factory() -> &'static dyn Factory;
}

const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// Where a panic happened: the end of the file path (inline, so that the thread-local
/// needs no destructor and owns no heap memory when an importer unloads the library).
#[derive(Clone, Copy)]
struct PanicAt {
    file: [u8; 96],
    len: usize,
    line: u32,
}

thread_local! {
    /// How many fmi2* calls are running on this thread (a logger callback may re-enter).
    static IN_CALL: Cell<u32> = const { Cell::new(0) };
    /// Where the last panic inside a call happened, for its log message.
    static PANIC_AT: Cell<Option<PanicAt>> = const { Cell::new(None) };
}

/// A panic inside an fmi2* call is caught and reported through the importer's logger
/// only: this hook keeps it off the host's stderr and keeps its location for the
/// message. It is this library's own hook (a cdylib carries its own std), installed once;
/// in a cdylib all of this library's code runs inside fmi2* calls. A panic outside them
/// (the exports linked into a Rust test binary) is printed as std would. The hook
/// captures nothing, so setting it allocates nothing that could leak at dlclose.
fn install_quiet_panic_hook() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            if IN_CALL.with(Cell::get) == 0 {
                let at = info
                    .location()
                    .map(|l| format!(" at {}:{}", l.file(), l.line()));
                let what = info.payload_as_str().unwrap_or("Box<dyn Any>");
                eprintln!("panicked{}: {what}", at.unwrap_or_default());
                return;
            }
            let at = info.location().map(|l| {
                let f = l.file().as_bytes();
                let tail = f.get(f.len().saturating_sub(96)..).unwrap_or(f);
                let mut file = [0u8; 96];
                for (d, s) in file.iter_mut().zip(tail) {
                    *d = *s;
                }
                PanicAt {
                    file,
                    len: tail.len(),
                    line: l.line(),
                }
            });
            PANIC_AT.with(|p| p.set(at));
        }));
    });
}

/// Run `f` as the body of an fmi2* call: panics caught, and kept off stderr.
fn contained<R>(f: impl FnOnce() -> R) -> std::thread::Result<R> {
    IN_CALL.with(|d| d.set(d.get() + 1));
    let r = catch_unwind(AssertUnwindSafe(f));
    IN_CALL.with(|d| d.set(d.get().saturating_sub(1)));
    r
}

fn panic_text(p: &(dyn core::any::Any + Send)) -> String {
    let what = if let Some(s) = p.downcast_ref::<&str>() {
        format!("panic: {s}")
    } else if let Some(s) = p.downcast_ref::<String>() {
        format!("panic: {s}")
    } else {
        "panic".to_string()
    };
    match PANIC_AT.with(Cell::take) {
        Some(at) => {
            let file = at.file.get(..at.len).unwrap_or(&[]);
            format!("{what} (at {}:{})", String::from_utf8_lossy(file), at.line)
        }
        None => what,
    }
}

/// The guard every instance function goes through.
fn guarded(c: fmi2Component, call: Call, f: impl FnOnce(&mut Instance) -> Status) -> fmi2Status {
    // SAFETY: from_handle only dereferences handles that carry our magic number.
    let Some(inst) = (unsafe { Instance::from_handle(c) }) else {
        return ERROR;
    };
    let ptr: *mut Instance = inst;
    match contained(|| match inst.enter(call) {
        // The state the call leads to comes from the call table (state_machine::RULES).
        Ok(()) => {
            let s = f(inst);
            inst.finish(call, s)
        }
        Err(s) => {
            inst.fail();
            s
        }
    }) {
        Ok(s) => s.raw(),
        Err(p) => {
            // SAFETY: the instance outlives the call; the closure that held the borrow is gone.
            let inst = unsafe { &mut *ptr };
            let s = inst.panicked(call, &panic_text(p.as_ref()));
            inst.fail();
            s.raw()
        }
    }
}

/// A slice from a C array; (NULL, 0) is the empty slice, (NULL, n > 0) an error.
unsafe fn arr<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() || !(p as usize).is_multiple_of(core::mem::align_of::<T>()) {
        None
    } else {
        // SAFETY: the importer promises n valid elements at p.
        Some(unsafe { core::slice::from_raw_parts(p, n) })
    }
}

unsafe fn arr_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() || !(p as usize).is_multiple_of(core::mem::align_of::<T>()) {
        None
    } else {
        // SAFETY: the importer promises n writable elements at p.
        Some(unsafe { core::slice::from_raw_parts_mut(p, n) })
    }
}

fn null_arg(inst: &mut Instance, call: Call, what: &str, n: usize) -> Status {
    inst.report(
        Status::Error,
        &format!(
            "{}: argument {what} is NULL (or misaligned) with length {n}",
            call.name()
        ),
    )
}

unsafe fn opt_str<'a>(p: fmi2String) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: a NUL-terminated string from the importer.
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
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
    install_quiet_panic_hook();
    let r = contained(|| {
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
        let log = Logger::new(callbacks, name.unwrap_or("?"), loggingOn != 0);
        let fail = |log: Logger, msg: &str| {
            log.log(
                fmi2Status_fmi2Error,
                crate::logging::Category::Error,
                &format!("fmi2Instantiate: {msg}"),
            );
            core::ptr::null_mut()
        };
        let Some(name) = name.filter(|n| !n.is_empty()) else {
            return fail(log, "instanceName is NULL, empty or not UTF-8");
        };
        let ty = match fmuType {
            fmi2Type_fmi2ModelExchange => FmuType::ModelExchange,
            fmi2Type_fmi2CoSimulation => FmuType::CoSimulation,
            t => {
                return fail(
                    log,
                    &format!(
                        "fmuType {t} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
                    ),
                );
            }
        };
        // SAFETY: as above.
        let Some(guid) = (unsafe { opt_str(fmuGUID) }) else {
            return fail(log, "fmuGUID is NULL");
        };
        // SAFETY: as above.
        let loc = unsafe { opt_str(fmuResourceLocation) };
        match Instance::new(
            bound_model_factory(),
            name,
            ty,
            guid,
            loc,
            log,
            visible != 0,
        ) {
            Ok(inst) => Box::into_raw(inst) as fmi2Component,
            Err(r) => {
                let (log, msg) = *r;
                fail(log, &msg)
            }
        }
    });
    // A panic before a logger exists has no channel to report on.
    r.unwrap_or(core::ptr::null_mut())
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
        let Some(cats) = (unsafe { arr(categories, nCategories) }) else {
            return null_arg(inst, Call::SetDebugLogging, "categories", nCategories);
        };
        let mut names = Vec::with_capacity(cats.len());
        for p in cats {
            // SAFETY: each entry is a NUL-terminated string or NULL.
            match unsafe { opt_str(*p) } {
                Some(s) => names.push(s),
                None => return null_arg(inst, Call::SetDebugLogging, "categories[i]", 1),
            }
        }
        inst.set_debug_logging(loggingOn != 0, &names)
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
    guarded(
        c,
        Call::EnterInitializationMode,
        Instance::enter_initialization_mode,
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded(
        c,
        Call::ExitInitializationMode,
        Instance::exit_initialization_mode,
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guarded(c, Call::Terminate, Instance::terminate)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guarded(c, Call::Reset, Instance::reset)
}

fn get_values<T>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    f: fn(&mut Instance, &[u32], &mut [T]) -> Status,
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
    f: fn(&mut Instance, &[u32], &[T]) -> Status,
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
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get_values(c, Call::GetReal, vr, nvr, value, Instance::get_real)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_values(c, Call::GetInteger, vr, nvr, value, Instance::get_integer)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_values(c, Call::GetBoolean, vr, nvr, value, Instance::get_boolean)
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
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set_values(c, Call::SetReal, vr, nvr, value, Instance::set_real)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set_values(c, Call::SetInteger, vr, nvr, value, Instance::set_integer)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_values(c, Call::SetBoolean, vr, nvr, value, Instance::set_boolean)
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

// ---- FMU state (section 2.1.8; the logic is in instance/fmu_state.rs) ---------------

/// The state object behind a handle, or a refusal that names the argument.
fn state_arg<'a>(
    inst: &mut Instance,
    call: Call,
    s: fmi2FMUstate,
) -> Result<&'a mut FmuState, Status> {
    // SAFETY: from_handle only dereferences handles that carry the state magic number.
    unsafe { FmuState::from_handle(s) }.ok_or_else(|| {
        inst.log_refusal(
            Status::Error,
            &format!(
                "{}: FMUstate is NULL or not a state of this FMU (freed already?)",
                call.name()
            ),
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    guarded(c, Call::GetFMUstate, |inst| {
        if s.is_null() {
            return null_arg(inst, Call::GetFMUstate, "FMUstate", 1);
        }
        // SAFETY: s is a valid pointer to the importer's handle variable.
        let old = unsafe { *s };
        // SAFETY: as in state_arg.
        match unsafe { FmuState::from_handle(old) } {
            // An existing state object of ours: overwrite it, no allocation.
            Some(st) => inst.snapshot_into(st),
            // SAFETY: s is valid for writing.
            None => unsafe { *s = Box::into_raw(inst.get_fmu_state()).cast() },
        }
        Status::Ok
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
    guarded(c, Call::SetFMUstate, |inst| {
        match state_arg(inst, Call::SetFMUstate, s) {
            Ok(st) => inst.set_fmu_state(st),
            Err(e) => e,
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    guarded(c, Call::FreeFMUstate, |inst| {
        if s.is_null() {
            return null_arg(inst, Call::FreeFMUstate, "FMUstate", 1);
        }
        // SAFETY: s is a valid pointer to the importer's handle variable.
        let h = unsafe { *s };
        if h.is_null() {
            return Status::Ok; // freeing NULL is a no-op
        }
        match state_arg(inst, Call::FreeFMUstate, h) {
            Ok(st) => {
                st.invalidate();
                // SAFETY: created by Box::into_raw in this library and freed only here (its
                // magic is now cleared, so a second free is refused).
                drop(unsafe { Box::from_raw(h.cast::<FmuState>()) });
                // SAFETY: s is valid for writing.
                unsafe { *s = core::ptr::null_mut() };
                Status::Ok
            }
            Err(e) => e,
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    s: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guarded(c, Call::SerializedFMUstateSize, |inst| {
        if size.is_null() {
            return null_arg(inst, Call::SerializedFMUstateSize, "size", 1);
        }
        match state_arg(inst, Call::SerializedFMUstateSize, s) {
            Ok(st) => {
                // SAFETY: size is valid for writing.
                unsafe { *size = inst.serialized_size(st) };
                Status::Ok
            }
            Err(e) => e,
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    s: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guarded(c, Call::SerializeFMUstate, |inst| {
        let st = match state_arg(inst, Call::SerializeFMUstate, s) {
            Ok(st) => st,
            Err(e) => return e,
        };
        // SAFETY: importer-provided buffer of size bytes.
        let Some(out) = (unsafe { arr_mut(bytes.cast::<u8>(), size) }) else {
            return null_arg(inst, Call::SerializeFMUstate, "serializedState", size);
        };
        inst.serialize_fmu_state(st, out)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    s: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded(c, Call::DeSerializeFMUstate, |inst| {
        if s.is_null() {
            return null_arg(inst, Call::DeSerializeFMUstate, "FMUstate", 1);
        }
        // SAFETY: importer-provided buffer of size bytes.
        let Some(blob) = (unsafe { arr(bytes.cast::<u8>(), size) }) else {
            return null_arg(inst, Call::DeSerializeFMUstate, "serializedState", size);
        };
        let new = match inst.deserialize_fmu_state(blob) {
            Ok(n) => n,
            Err(e) => return e,
        };
        // SAFETY: s is a valid pointer to the importer's handle variable.
        let old = unsafe { *s };
        // SAFETY: as in state_arg.
        match unsafe { FmuState::from_handle(old) } {
            Some(st) => *st = *new,
            // SAFETY: s is valid for writing.
            None => unsafe { *s = Box::into_raw(new).cast() },
        }
        Status::Ok
    })
}

// ---- derivatives (the logic is in instance/derivatives.rs) ---------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    const CALL: Call = Call::GetDirectionalDerivative;
    guarded(c, CALL, |inst| {
        // SAFETY: importer-provided arrays of the given lengths.
        let (Some(vu), Some(vk), Some(dk), Some(du)) = (unsafe {
            (
                arr(vUnknown_ref, nUnknown),
                arr(vKnown_ref, nKnown),
                arr(dvKnown, nKnown),
                arr_mut(dvUnknown, nUnknown),
            )
        }) else {
            return null_arg(
                inst,
                CALL,
                "vUnknown_ref, vKnown_ref, dvKnown or dvUnknown",
                nUnknown.max(nKnown),
            );
        };
        inst.get_directional_derivative(vu, vk, dk, du)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    const CALL: Call = Call::SetRealInputDerivatives;
    guarded(c, CALL, |inst| {
        // SAFETY: importer-provided arrays of nvr elements.
        let (Some(v), Some(o), Some(x)) =
            (unsafe { (arr(vr, nvr), arr(order, nvr), arr(value, nvr)) })
        else {
            return null_arg(inst, CALL, "vr, order or value", nvr);
        };
        inst.set_real_input_derivatives(v, o, x)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    const CALL: Call = Call::GetRealOutputDerivatives;
    guarded(c, CALL, |inst| {
        // SAFETY: importer-provided arrays of nvr elements.
        let (Some(v), Some(o), Some(x)) =
            (unsafe { (arr(vr, nvr), arr(order, nvr), arr_mut(value, nvr)) })
        else {
            return null_arg(inst, CALL, "vr, order or value", nvr);
        };
        inst.get_real_output_derivatives(v, o, x)
    })
}

// ---- Co-Simulation ------------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    guarded(c, Call::DoStep, |inst| {
        inst.do_step(currentCommunicationPoint, communicationStepSize)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // Only legal while a step is in progress, which never happens: the table refuses it.
    guarded(c, Call::CancelStep, |_| Status::Ok)
}

fn status_value<T>(
    c: fmi2Component,
    call: Call,
    s: fmi2StatusKind,
    value: *mut T,
    f: impl FnOnce(&mut Instance, StatusKind, &mut T) -> Status,
) -> fmi2Status {
    guarded(c, call, |inst| {
        // SAFETY: importer-provided pointer to one value.
        let Some(out) = (unsafe { arr_mut(value, 1) }).and_then(|v| v.first_mut()) else {
            return null_arg(inst, call, "value", 1);
        };
        f(inst, StatusKind::from_raw(s), out)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    status_value(c, Call::GetStatus, s, value, |i, k, _| {
        i.get_other_status(Call::GetStatus, k)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    status_value(c, Call::GetRealStatus, s, value, |i, k, out| {
        i.get_real_status(k, out)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    status_value(c, Call::GetIntegerStatus, s, value, |i, k, _| {
        i.get_other_status(Call::GetIntegerStatus, k)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    status_value(c, Call::GetBooleanStatus, s, value, |i, k, out| {
        i.get_boolean_status(k, out)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    status_value(c, Call::GetStringStatus, s, value, |i, k, _| {
        i.get_other_status(Call::GetStringStatus, k)
    })
}

// ---- Model Exchange -----------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    guarded(c, Call::EnterEventMode, Instance::enter_event_mode)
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
        // No events: nothing discrete, no time events.
        *info = fmi2EventInfo::default();
        Status::Ok
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    guarded(
        c,
        Call::EnterContinuousTimeMode,
        Instance::enter_continuous_time_mode,
    )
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
    f: fn(&mut Instance, &mut [f64]) -> Status,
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
        Instance::get_derivatives,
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
        Instance::get_continuous_states,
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
        Instance::get_nominals,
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

// ---- the compiler checks every signature against the standard's typedefs --------------

const _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
const _: fmi2GetVersionTYPE = Some(fmi2GetVersion);
const _: fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
const _: fmi2InstantiateTYPE = Some(fmi2Instantiate);
const _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
const _: fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
const _: fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
const _: fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
const _: fmi2TerminateTYPE = Some(fmi2Terminate);
const _: fmi2ResetTYPE = Some(fmi2Reset);
const _: fmi2GetRealTYPE = Some(fmi2GetReal);
const _: fmi2GetIntegerTYPE = Some(fmi2GetInteger);
const _: fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
const _: fmi2GetStringTYPE = Some(fmi2GetString);
const _: fmi2SetRealTYPE = Some(fmi2SetReal);
const _: fmi2SetIntegerTYPE = Some(fmi2SetInteger);
const _: fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
const _: fmi2SetStringTYPE = Some(fmi2SetString);
const _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
const _: fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
const _: fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
const _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
const _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
const _: fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
const _: fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
const _: fmi2EnterEventModeTYPE = Some(fmi2EnterEventMode);
const _: fmi2NewDiscreteStatesTYPE = Some(fmi2NewDiscreteStates);
const _: fmi2EnterContinuousTimeModeTYPE = Some(fmi2EnterContinuousTimeMode);
const _: fmi2CompletedIntegratorStepTYPE = Some(fmi2CompletedIntegratorStep);
const _: fmi2SetTimeTYPE = Some(fmi2SetTime);
const _: fmi2SetContinuousStatesTYPE = Some(fmi2SetContinuousStates);
const _: fmi2GetDerivativesTYPE = Some(fmi2GetDerivatives);
const _: fmi2GetEventIndicatorsTYPE = Some(fmi2GetEventIndicators);
const _: fmi2GetContinuousStatesTYPE = Some(fmi2GetContinuousStates);
const _: fmi2GetNominalsOfContinuousStatesTYPE = Some(fmi2GetNominalsOfContinuousStates);
const _: fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
const _: fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
const _: fmi2DoStepTYPE = Some(fmi2DoStep);
const _: fmi2CancelStepTYPE = Some(fmi2CancelStep);
const _: fmi2GetStatusTYPE = Some(fmi2GetStatus);
const _: fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
const _: fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
const _: fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
const _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);

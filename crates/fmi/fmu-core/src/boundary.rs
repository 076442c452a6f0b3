//! What every FMI shell's C boundary shares, whatever the version: panics caught and kept
//! off the host's stderr (the message goes to the importer's logger), slices from the
//! importer's arrays, and C strings. No FMI type appears here.

use core::ffi::{CStr, c_char};
use std::cell::Cell;
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Where a panic happened: the end of the file path (inline, so that the thread-local
/// needs no destructor and owns no heap memory when an importer unloads the library).
#[derive(Clone, Copy)]
struct PanicAt {
    file: [u8; 96],
    len: usize,
    line: u32,
}

thread_local! {
    /// How many FMI calls are running on this thread (a logger callback may re-enter).
    static IN_CALL: Cell<u32> = const { Cell::new(0) };
    /// Where the last panic inside a call happened, for its log message.
    static PANIC_AT: Cell<Option<PanicAt>> = const { Cell::new(None) };
}

/// A panic inside an FMI call is caught and reported through the importer's logger
/// only: this hook keeps it off the host's stderr and keeps its location for the
/// message. It is this library's own hook (a cdylib carries its own std), installed once;
/// in a cdylib all of this library's code runs inside FMI calls. A panic outside them
/// (the exports linked into a Rust test binary) is printed as std would. The hook
/// captures nothing, so setting it allocates nothing that could leak at dlclose.
pub fn install_quiet_panic_hook() {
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

/// Run `f` as the body of an FMI call: panics caught, and kept off stderr.
pub fn contained<R>(f: impl FnOnce() -> R) -> std::thread::Result<R> {
    IN_CALL.with(|d| d.set(d.get() + 1));
    let r = catch_unwind(AssertUnwindSafe(f));
    IN_CALL.with(|d| d.set(d.get().saturating_sub(1)));
    r
}

/// What a shell's instance does around every call of its version's table: the guard
/// (is the call legal in this state? if not, the refusal is logged), the state the call
/// leads to, the state after a refusal, and the message of a panic.
pub trait Guard {
    type Call: Copy;
    /// Ok if `call` is legal now; otherwise the refusal's status, already logged.
    fn enter(&mut self, call: Self::Call) -> Result<(), crate::Status>;
    /// The state the call table gives for `call` ending with `status`; returns `status`.
    fn finish(&mut self, call: Self::Call, status: crate::Status) -> crate::Status;
    /// After a refused call or a panic: the state the version prescribes for an error.
    fn fail(&mut self);
    /// Log a panic caught inside `call`; its status.
    fn panicked(&mut self, call: Self::Call, what: &str) -> crate::Status;
}

/// The body `f` of one FMI call on `inst`, between the guard and the state transition,
/// with a panic contained and reported as the error it is. One implementation for every
/// version: the shells differ only in their [`Guard`].
pub fn guarded<I: Guard>(
    inst: &mut I,
    call: I::Call,
    f: impl FnOnce(&mut I) -> crate::Status,
) -> crate::Status {
    let ptr: *mut I = inst;
    match contained(|| match inst.enter(call) {
        Ok(()) => {
            let s = f(inst);
            inst.finish(call, s)
        }
        Err(s) => {
            inst.fail();
            s
        }
    }) {
        Ok(s) => s,
        Err(p) => {
            // SAFETY: the instance outlives the call; the closure that held the borrow is
            // gone (unwinding dropped it).
            let inst = unsafe { &mut *ptr };
            let s = inst.panicked(call, &panic_text(p.as_ref()));
            inst.fail();
            s
        }
    }
}

/// The body `f` of an instantiate function, run with the quiet panic hook installed and
/// a panic contained, and NULL for no instance. A panic before a logger exists has no
/// channel to report on, so it gives NULL too.
pub fn instantiating<T>(f: impl FnOnce() -> *mut T) -> *mut T {
    install_quiet_panic_hook();
    contained(f).unwrap_or(core::ptr::null_mut())
}

/// A refused instantiation: the message logged as `call`'s error, and NULL.
pub fn refuse_instantiation<T>(log: crate::Logger, call: &str, msg: &str) -> *mut T {
    log.log(
        crate::Status::Error,
        crate::Category::Error,
        &format!("{call}: {msg}"),
    );
    core::ptr::null_mut()
}

/// Instantiation's string arguments, checked: the instance name (not NULL, not empty, UTF-8)
/// and the id (`id_attribute`: fmuGUID, instantiationToken; not NULL). Returns the id, or
/// the refusal's message.
///
/// # Safety
/// Each pointer is NULL or points to a NUL-terminated string that outlives the result.
pub unsafe fn instance_name_and_id<'a>(
    name: *const c_char,
    id: *const c_char,
    id_attribute: &str,
) -> Result<&'a str, String> {
    // SAFETY: per the contract above.
    if unsafe { opt_str(name) }.is_none_or(str::is_empty) {
        return Err("instanceName is NULL, empty or not UTF-8".into());
    }
    // SAFETY: per the contract above.
    unsafe { opt_str(id) }.ok_or_else(|| format!("{id_attribute} is NULL"))
}

/// The message of a NULL (or misaligned) array argument of `call`.
pub fn null_arg_message(call: &str, what: &str, n: usize) -> String {
    format!("{call}: argument {what} is NULL (or misaligned) with length {n}")
}

/// The importer's array of `n` category names (fmi2/fmi3SetDebugLogging), or the argument
/// that is NULL (with its length).
///
/// # Safety
/// A non-NULL `p` must point to `n` pointers, each NULL or to a NUL-terminated string,
/// that outlive the result.
pub unsafe fn c_strings<'a>(
    p: *const *const c_char,
    n: usize,
) -> Result<Vec<&'a str>, (&'static str, usize)> {
    // SAFETY: per the contract above.
    let Some(ptrs) = (unsafe { arr(p, n) }) else {
        return Err(("categories", n));
    };
    let mut names = Vec::with_capacity(ptrs.len());
    for q in ptrs {
        // SAFETY: each entry is a NUL-terminated string or NULL.
        match unsafe { opt_str(*q) } {
            Some(s) => names.push(s),
            None => return Err(("categories[i]", 1)),
        }
    }
    Ok(names)
}

pub fn panic_text(p: &(dyn core::any::Any + Send)) -> String {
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

/// A slice from a C array; (NULL, 0) is the empty slice, (NULL, n > 0) an error.
///
/// # Safety
/// A non-NULL, aligned `p` must point to `n` valid elements that outlive the slice.
pub unsafe fn arr<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() || !(p as usize).is_multiple_of(core::mem::align_of::<T>()) {
        None
    } else {
        // SAFETY: the importer promises n valid elements at p.
        Some(unsafe { core::slice::from_raw_parts(p, n) })
    }
}

/// The mutable [`arr`].
///
/// # Safety
/// A non-NULL, aligned `p` must point to `n` writable elements that outlive the slice.
pub unsafe fn arr_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() || !(p as usize).is_multiple_of(core::mem::align_of::<T>()) {
        None
    } else {
        // SAFETY: the importer promises n writable elements at p.
        Some(unsafe { core::slice::from_raw_parts_mut(p, n) })
    }
}

/// A string from the importer: None for NULL or for text that is not UTF-8.
///
/// # Safety
/// A non-NULL `p` must point to a NUL-terminated string that outlives the result.
pub unsafe fn opt_str<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: a NUL-terminated string from the importer.
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

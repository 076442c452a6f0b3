//! Logging through the importer's callback, as FMI 2.0 sections 2.1.5 and 2.2.4 prescribe:
//! the callback struct is copied at fmi2Instantiate, the logger is called only for enabled
//! categories (the core's [`fmu_core::Logger`] decides), every message is passed as the
//! format string itself with each '%' doubled and no further argument (so a printf-style
//! logger prints it as written, and a logger that prints the raw string shows the text, not
//! "%s"), and the importer's componentEnvironment is passed back.

use crate::sys;
use fmu_core::logging::CATEGORIES;
use fmu_core::{Category, Logger, Sink, Status};
use std::ffi::CString;

/// fmi2Status of a core status.
pub fn raw(s: Status) -> sys::fmi2Status {
    match s {
        Status::Ok => sys::fmi2Status_fmi2OK,
        Status::Warning => sys::fmi2Status_fmi2Warning,
        Status::Discard => sys::fmi2Status_fmi2Discard,
        Status::Error => sys::fmi2Status_fmi2Error,
        Status::Fatal => sys::fmi2Status_fmi2Fatal,
    }
}

/// The importer's fmi2CallbackLogger, with the instance name and category names as C strings.
pub struct CallbackSink {
    callbacks: sys::fmi2CallbackFunctions,
    instance_name: CString,
    category_names: [CString; CATEGORIES.len()],
}

// The callbacks are plain function pointers and an opaque environment pointer owned by
// the importer; the standard lets an instance be used from any one thread at a time.
unsafe impl Send for CallbackSink {}

impl Sink for CallbackSink {
    fn emit(&self, status: Status, c: Category, msg: &str) {
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        let msg = to_cstring(&msg.replace('%', "%%"));
        let cat = self
            .category_names
            .get(c as usize)
            .map_or(c"logAll".as_ptr(), |s| s.as_ptr());
        // SAFETY: the logger is the importer's printf-style callback; the message is the
        // format, with every '%' doubled, so it has no conversion and takes no argument.
        unsafe {
            logger(
                self.callbacks.componentEnvironment,
                self.instance_name.as_ptr(),
                raw(status),
                cat,
                msg.as_ptr(),
            );
        }
    }
}

/// A logger over the copied callbacks (see [`Logger::new`] for `logging_on`).
pub fn logger(
    callbacks: sys::fmi2CallbackFunctions,
    instance_name: &str,
    logging_on: bool,
) -> Logger {
    let sink = CallbackSink {
        callbacks,
        instance_name: to_cstring(instance_name),
        category_names: CATEGORIES.map(|(n, _)| CString::new(n).unwrap_or_default()),
    };
    Logger::new(Box::new(sink), logging_on)
}

/// A C string from `s`, with interior NULs replaced so that nothing is lost silently.
pub fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).unwrap_or_default()
}

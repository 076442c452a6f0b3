//! Logging through the importer's fmi3LogMessageCallback (FMI 3.0 section 2.3.1): the
//! message is a plain string (no format, unlike FMI 2.0), the importer's
//! instanceEnvironment is passed back, and a NULL callback means no logging.

use crate::sys;
use fmu_core::logging::CATEGORIES;
use fmu_core::{Category, Logger, Sink, Status};
use std::ffi::CString;

/// fmi3Status of a core status.
pub fn raw(s: Status) -> sys::fmi3Status {
    match s {
        Status::Ok => sys::fmi3Status_fmi3OK,
        Status::Warning => sys::fmi3Status_fmi3Warning,
        Status::Discard => sys::fmi3Status_fmi3Discard,
        Status::Error => sys::fmi3Status_fmi3Error,
        Status::Fatal => sys::fmi3Status_fmi3Fatal,
    }
}

/// The importer's callback and environment, with the category names as C strings.
pub struct CallbackSink {
    log: sys::fmi3LogMessageCallback,
    env: sys::fmi3InstanceEnvironment,
    category_names: [CString; CATEGORIES.len()],
}

// The callback is a plain function pointer and the environment an opaque pointer owned by
// the importer; the standard lets an instance be used from one thread at a time.
unsafe impl Send for CallbackSink {}

impl Sink for CallbackSink {
    fn emit(&self, status: Status, c: Category, msg: &str) {
        let Some(log) = self.log else {
            return;
        };
        let msg = to_cstring(msg);
        let cat = self
            .category_names
            .get(c as usize)
            .map_or(c"logAll".as_ptr(), |s| s.as_ptr());
        // SAFETY: the importer's callback with its own environment; both strings are
        // NUL-terminated and live for the call.
        unsafe { log(self.env, raw(status), cat, msg.as_ptr()) };
    }
}

/// A logger over the importer's callback (see [`Logger::new`] for `logging_on`).
pub fn logger(
    log: sys::fmi3LogMessageCallback,
    env: sys::fmi3InstanceEnvironment,
    logging_on: bool,
) -> Logger {
    let sink = CallbackSink {
        log,
        env,
        category_names: CATEGORIES.map(|(n, _)| CString::new(n).unwrap_or_default()),
    };
    // Without a callback nothing is logged, whatever loggingOn says.
    Logger::silent_when_off(Box::new(sink), logging_on && log.is_some())
}

/// A C string from `s`, with interior NULs replaced so that nothing is lost silently.
pub fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).unwrap_or_default()
}

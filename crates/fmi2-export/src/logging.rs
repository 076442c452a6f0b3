//! Logging through the importer's callback, as sections 2.1.5 and 2.2.4 prescribe: the
//! callback struct is copied at fmi2Instantiate, the logger is called only for enabled
//! categories, every message goes through "%s", and the importer's componentEnvironment
//! is passed back.

use crate::sys;
use std::ffi::CString;

/// The log categories declared in `<LogCategories>`, with their descriptions.
pub const CATEGORIES: [(&str, &str); 6] = [
    (
        "logEvents",
        "Model events and mode changes (initialization, termination, reset)",
    ),
    ("logStatusWarning", "Calls that returned fmi2Warning"),
    ("logStatusDiscard", "Calls that returned fmi2Discard"),
    ("logStatusError", "Calls that returned fmi2Error"),
    ("logStatusFatal", "Calls that returned fmi2Fatal"),
    ("logAll", "Every message"),
];

/// Index into [`CATEGORIES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Events = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}

const LOG_ALL: usize = 5;

/// The instance's logger.
pub struct Logger {
    callbacks: sys::fmi2CallbackFunctions,
    instance_name: CString,
    enabled: [bool; CATEGORIES.len()],
    category_names: [CString; CATEGORIES.len()],
}

// The callbacks are plain function pointers and an opaque environment pointer owned by
// the importer; the standard lets an instance be used from any one thread at a time.
unsafe impl Send for Logger {}

impl Logger {
    /// A logger with the copied callbacks. With `logging_on`, every category is enabled;
    /// without, only the status categories (warning, discard, error, fatal), so that a
    /// failing call is never silent (as the Reference-FMUs do).
    pub fn new(
        callbacks: sys::fmi2CallbackFunctions,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        let category_names = CATEGORIES.map(|(n, _)| CString::new(n).unwrap_or_default());
        let mut l = Logger {
            callbacks,
            instance_name: to_cstring(instance_name),
            enabled: [false; CATEGORIES.len()],
            category_names,
        };
        l.set_all(logging_on);
        l
    }

    /// fmi2SetDebugLogging with nCategories == 0: switch all categories.
    pub fn set_all(&mut self, on: bool) {
        self.enabled = [on; CATEGORIES.len()];
        if !on {
            for c in [
                Category::Warning,
                Category::Discard,
                Category::Error,
                Category::Fatal,
            ] {
                if let Some(e) = self.enabled.get_mut(c as usize) {
                    *e = true;
                }
            }
        }
    }

    /// Switch every category off (before enabling a listed few).
    pub fn set_none(&mut self) {
        self.enabled = [false; CATEGORIES.len()];
    }

    /// fmi2SetDebugLogging for one named category; false if the name is unknown.
    pub fn set(&mut self, name: &str, on: bool) -> bool {
        match CATEGORIES.iter().position(|(n, _)| *n == name) {
            Some(i) => {
                if let Some(e) = self.enabled.get_mut(i) {
                    *e = on;
                }
                true
            }
            None => false,
        }
    }

    pub fn enabled(&self, c: Category) -> bool {
        self.enabled.get(c as usize).copied().unwrap_or(false)
            || self.enabled.get(LOG_ALL).copied().unwrap_or(false)
    }

    /// Log `msg` under category `c` with status `status`, if the category is enabled.
    pub fn log(&self, status: sys::fmi2Status, c: Category, msg: &str) {
        if !self.enabled(c) {
            return;
        }
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        let msg = to_cstring(msg);
        let cat = self
            .category_names
            .get(c as usize)
            .map_or(c"logAll".as_ptr(), |s| s.as_ptr());
        // SAFETY: the logger is the importer's printf-style callback; the message is passed
        // as the argument of a "%s" format so that a '%' in it cannot be interpreted.
        unsafe {
            logger(
                self.callbacks.componentEnvironment,
                self.instance_name.as_ptr(),
                status,
                cat,
                c"%s".as_ptr(),
                msg.as_ptr(),
            );
        }
    }
}

/// Is `name` one of [`CATEGORIES`]?
pub fn is_category(name: &str) -> bool {
    CATEGORIES.iter().any(|(n, _)| *n == name)
}

/// A C string from `s`, with interior NULs replaced so that nothing is lost silently.
pub fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).unwrap_or_default()
}

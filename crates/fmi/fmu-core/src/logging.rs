//! The log categories and which of them are enabled; the message goes to a [`Sink`], the
//! FMI version's logger callback (the shell copies the importer's callbacks into one).

use crate::state::Status;

/// The log categories declared in `<LogCategories>`, with their descriptions.
pub const CATEGORIES: [(&str, &str); 6] = [
    (
        "logEvents",
        "Model events and mode changes (initialization, termination, reset)",
    ),
    ("logStatusWarning", "Calls that returned a warning"),
    ("logStatusDiscard", "Calls that returned discard"),
    ("logStatusError", "Calls that returned an error"),
    ("logStatusFatal", "Calls that returned fatal"),
    ("logAll", "Every message"),
];

/// The description of category `name` in a version's words: the status categories name
/// the version's status type (`prefix` "fmi2" or "fmi3": "Calls that returned fmi2Discard").
pub fn category_description(name: &str, prefix: &str) -> Option<String> {
    let (_, core) = CATEGORIES.iter().find(|(n, _)| *n == name)?;
    Some(match name.strip_prefix("logStatus") {
        Some(status) => format!("Calls that returned {prefix}{status}"),
        None => core.to_string(),
    })
}

/// Index into [`CATEGORIES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Events = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}

impl Category {
    /// The category of a message reported with `status`.
    pub fn of(status: Status) -> Category {
        match status {
            Status::Ok => Category::Events,
            Status::Warning => Category::Warning,
            Status::Discard => Category::Discard,
            Status::Error => Category::Error,
            Status::Fatal => Category::Fatal,
        }
    }

    /// The category's name in `<LogCategories>`.
    pub fn name(self) -> &'static str {
        CATEGORIES.get(self as usize).map_or("logAll", |(n, _)| n)
    }
}

const LOG_ALL: usize = 5;

/// Where enabled messages go: the importer's logger callback, as the FMI version calls it.
pub trait Sink: Send {
    fn emit(&self, status: Status, category: Category, msg: &str);
}

/// The instance's logger: the enabled categories and the sink.
pub struct Logger {
    sink: Box<dyn Sink>,
    enabled: [bool; CATEGORIES.len()],
    /// Logging off still reports warnings and failures (FMI 2.0, as the Reference FMUs
    /// do); without, logging off calls the callback never (FMI 3.0 section 2.3.1).
    status_when_off: bool,
}

impl Logger {
    /// With `logging_on`, every category is enabled; without, only the status categories
    /// (warning, discard, error, fatal), so that a failing call is never silent (as the
    /// Reference-FMUs do).
    pub fn new(sink: Box<dyn Sink>, logging_on: bool) -> Self {
        let mut l = Logger {
            sink,
            enabled: [false; CATEGORIES.len()],
            status_when_off: true,
        };
        l.set_all(logging_on);
        l
    }

    /// A logger that, with logging off, never calls the callback (FMI 3.0 section 2.3.1:
    /// "if loggingOn == fmi3False, then any logging is disabled and the logMessage
    /// callback function is not called by the FMU").
    pub fn silent_when_off(sink: Box<dyn Sink>, logging_on: bool) -> Self {
        let mut l = Logger {
            sink,
            enabled: [false; CATEGORIES.len()],
            status_when_off: false,
        };
        l.set_all(logging_on);
        l
    }

    /// Debug logging with no categories listed: switch all of them.
    pub fn set_all(&mut self, on: bool) {
        self.enabled = [on; CATEGORIES.len()];
        if !on && self.status_when_off {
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

    /// Switch one named category; false if the name is unknown.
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

    /// Log `msg` under category `c` with `status`, if the category is enabled.
    pub fn log(&self, status: Status, c: Category, msg: &str) {
        if self.enabled(c) {
            self.sink.emit(status, c, msg);
        }
    }
}

/// Is `name` one of [`CATEGORIES`]?
pub fn is_category(name: &str) -> bool {
    CATEGORIES.iter().any(|(n, _)| *n == name)
}

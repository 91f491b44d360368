//! Messages to the host through `fmi2CallbackLogger` (or FMI 3.0's
//! `fmi3LogMessageCallback`, for an instance of [`crate::fmi3`]), filtered
//! by the log categories declared in the model description.

use std::ffi::{c_void, CString};

use super::error::{FmuError, Severity};
use super::types::{LogMessageFn, LoggerFn, Status};

/// The log categories of the model description: (name, description).
pub const LOG_CATEGORIES: [(&str, &str); 4] = [
    (
        "logStatusError",
        "errors and fatal errors; always reported, whatever fmi2SetDebugLogging says",
    ),
    (
        "logStatusDiscard",
        "why a call returned fmi2Discard; always reported",
    ),
    (
        "logStatusWarning",
        "warnings, such as a thruster reaching max_thrust or a start value that is set but not used; on unless fmi2SetDebugLogging switches it off",
    ),
    ("logCalls", "every FMI function call, with its arguments"),
];

/// A category of [`LOG_CATEGORIES`] (its index).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    /// `logStatusError`: always on.
    Error = 0,
    /// `logStatusDiscard`: always on.
    Discard = 1,
    /// `logStatusWarning`: on from instantiation, whatever `loggingOn`
    /// says, so that a warning reaches hosts that instantiate with logging
    /// off; `fmi2SetDebugLogging` switches it.
    Warning = 2,
    /// `logCalls`: switched by `fmi2SetDebugLogging`.
    Calls = 3,
}

/// The first category that `fmi2SetDebugLogging` switches.
const FIRST_DEBUG: usize = Category::Warning as usize;

/// The host's callback, of one standard or the other.
#[derive(Clone, Copy)]
enum Callback {
    /// FMI 2.0: C-variadic, with the instance name, the message a format.
    Fmi2(LoggerFn),
    /// FMI 3.0: not variadic, no instance name, the message as it is.
    Fmi3(LogMessageFn),
}

/// The host's logger and which categories are on.
pub struct Logger {
    callback: Option<Callback>,
    fmi3: bool,
    env: *mut c_void,
    enabled: [bool; LOG_CATEGORIES.len()],
}

impl Logger {
    /// A logger calling `callback` with `env`; `logCalls` is on when
    /// `debug_on`, the status categories (warnings included) always.
    ///
    /// # Safety
    /// `callback`, if any, must be callable with `env` for as long as the
    /// logger lives (the FMI standard requires the host to keep both valid
    /// until `fmi2FreeInstance`).
    pub unsafe fn new(callback: Option<LoggerFn>, env: *mut c_void, debug_on: bool) -> Self {
        Self {
            callback: callback.map(Callback::Fmi2),
            fmi3: false,
            env,
            enabled: [true, true, true, debug_on],
        }
    }

    /// A logger calling FMI 3.0's `callback` with `env`, the categories on
    /// as for [`Logger::new`].
    ///
    /// # Safety
    /// As for [`Logger::new`] (until `fmi3FreeInstance`).
    pub unsafe fn fmi3(callback: Option<LogMessageFn>, env: *mut c_void, debug_on: bool) -> Self {
        Self {
            callback: callback.map(Callback::Fmi3),
            fmi3: true,
            env,
            enabled: [true, true, true, debug_on],
        }
    }

    /// A logger that drops every message.
    pub fn none() -> Self {
        Self {
            callback: None,
            fmi3: false,
            env: std::ptr::null_mut(),
            enabled: [true, true, true, false],
        }
    }

    /// Whether the logger is an FMI 3.0 instance's (made by
    /// [`Logger::fmi3`], with or without a callback): messages then use FMI
    /// 3.0's names.
    pub fn is_fmi3(&self) -> bool {
        self.fmi3
    }

    /// Whether `category` is on.
    pub fn enabled(&self, category: Category) -> bool {
        self.enabled[category as usize]
    }

    /// `fmi2SetDebugLogging` and `fmi3SetDebugLogging`: with no categories, switches all debug
    /// categories; otherwise the named ones, refusing unknown names (and
    /// then changing none).
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), FmuError> {
        if categories.is_empty() {
            self.enabled[FIRST_DEBUG..].iter_mut().for_each(|e| *e = on);
            return Ok(());
        }
        let mut enabled = self.enabled;
        for name in categories {
            match LOG_CATEGORIES.iter().position(|(n, _)| n == name) {
                Some(i) if i >= FIRST_DEBUG => enabled[i] = on,
                Some(_) => {} // the status categories are always on
                None => {
                    return Err(FmuError::refused(format!(
                        "unknown log category {name:?}; declared: {}",
                        LOG_CATEGORIES.map(|(n, _)| n).join(", ")
                    )))
                }
            }
        }
        self.enabled = enabled;
        Ok(())
    }

    /// Sends `message` in `category` with `status`, if the category is on.
    pub fn log(&self, instance: &str, category: Category, status: Status, message: &str) {
        if !self.enabled(category) {
            return;
        }
        let Some(callback) = self.callback else {
            return;
        };
        let clean = |s: &str| CString::new(s.replace('\0', " ")).unwrap_or_default();
        let cat = clean(LOG_CATEGORIES[category as usize].0);
        match callback {
            Callback::Fmi2(callback) => {
                let name = clean(instance);
                let msg = clean(&message.replace('%', "%%"));
                // SAFETY: `new` requires the callback and environment to
                // stay valid; every string is NUL-terminated and outlives
                // the call.
                unsafe {
                    callback(
                        self.env,
                        name.as_ptr(),
                        status.code(),
                        cat.as_ptr(),
                        msg.as_ptr(),
                    )
                }
            }
            Callback::Fmi3(callback) => {
                let msg = clean(message);
                // SAFETY: as above, by the contract of `fmi3`.
                unsafe { callback(self.env, status.code(), cat.as_ptr(), msg.as_ptr()) }
            }
        }
    }

    /// Reports a failed call (always).
    pub fn error(&self, instance: &str, e: &FmuError) {
        let category = match e.severity {
            Severity::Discard => Category::Discard,
            Severity::Refused | Severity::Error | Severity::Fatal => Category::Error,
        };
        self.log(instance, category, e.status(), &e.message);
    }
}

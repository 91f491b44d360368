//! Messages to the host through `fmi2CallbackLogger`, filtered by the log
//! categories declared in `modelDescription.xml`.

use std::ffi::{c_char, c_int, c_void, CString};

use crate::instance::{FmuError, Severity};

/// `fmi2CallbackLogger`: C-variadic, the message being a printf format. The
/// FMU passes its text as the format with every `%` doubled and no further
/// argument, so that hosts that format and hosts that print the string as
/// it is show the same text.
pub type LoggerFn = unsafe extern "C" fn(
    env: *mut c_void,
    instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
    ...
);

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
        "warnings, such as a thruster reaching max_thrust",
    ),
    ("logCalls", "every FMI function call, with its arguments"),
];

/// A debug category that `fmi2SetDebugLogging` switches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    /// `logStatusWarning`.
    Warning = 2,
    /// `logCalls`.
    Calls = 3,
}

/// The host's logger and which categories are on.
pub struct Logger {
    callback: Option<LoggerFn>,
    env: *mut c_void,
    enabled: [bool; LOG_CATEGORIES.len()],
}

impl Logger {
    /// A logger calling `callback` with `env`.
    ///
    /// # Safety
    /// `callback`, if any, must be callable with `env` for as long as the
    /// logger lives (the FMI standard requires the host to keep both valid
    /// until `fmi2FreeInstance`).
    pub unsafe fn new(callback: Option<LoggerFn>, env: *mut c_void, debug_on: bool) -> Self {
        Self {
            callback,
            env,
            enabled: [true, true, debug_on, debug_on],
        }
    }

    /// A logger that drops every message.
    pub fn none() -> Self {
        Self {
            callback: None,
            env: std::ptr::null_mut(),
            enabled: [true, true, false, false],
        }
    }

    /// Whether `category` is on.
    pub fn enabled(&self, category: Category) -> bool {
        self.enabled[category as usize]
    }

    /// `fmi2SetDebugLogging`: with no categories, switches all debug
    /// categories; otherwise the named ones, refusing unknown names.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), FmuError> {
        if categories.is_empty() {
            self.enabled[2..].iter_mut().for_each(|e| *e = on);
            return Ok(());
        }
        let mut enabled = self.enabled;
        for name in categories {
            match LOG_CATEGORIES.iter().position(|(n, _)| n == name) {
                Some(0 | 1) => {}
                Some(i) => enabled[i] = on,
                None => {
                    return Err(FmuError::error(format!(
                        "fmi2SetDebugLogging: unknown log category {name:?}; declared: {}",
                        LOG_CATEGORIES.map(|(n, _)| n).join(", ")
                    )))
                }
            }
        }
        self.enabled = enabled;
        Ok(())
    }

    fn emit(&self, instance: &str, status: c_int, category: &str, message: &str) {
        let Some(callback) = self.callback else {
            return;
        };
        let clean = |s: &str| CString::new(s.replace('\0', " ")).unwrap_or_default();
        let (name, cat) = (clean(instance), clean(category));
        let msg = clean(&message.replace('%', "%%"));
        // SAFETY: `new` requires the callback and environment to stay valid;
        // every string is NUL-terminated and outlives the call.
        unsafe { callback(self.env, name.as_ptr(), status, cat.as_ptr(), msg.as_ptr()) }
    }

    /// Reports an error (always).
    pub fn error(&self, instance: &str, severity: Severity, message: &str) {
        let status = match severity {
            Severity::Error => crate::ffi::FMI2_ERROR,
            Severity::Fatal => crate::ffi::FMI2_FATAL,
        };
        self.emit(instance, status, LOG_CATEGORIES[0].0, message);
    }

    /// Reports why a call returned `fmi2Discard` (always).
    pub fn discard(&self, instance: &str, message: &str) {
        self.emit(
            instance,
            crate::ffi::FMI2_DISCARD,
            LOG_CATEGORIES[1].0,
            message,
        );
    }

    /// Reports a warning if `logStatusWarning` is on.
    pub fn warning(&self, instance: &str, message: &str) {
        if self.enabled(Category::Warning) {
            self.emit(
                instance,
                crate::ffi::FMI2_WARNING,
                LOG_CATEGORIES[Category::Warning as usize].0,
                message,
            );
        }
    }

    /// Reports a debug message in `category` if it is on.
    pub fn debug(&self, instance: &str, category: Category, message: &str) {
        if self.enabled(category) {
            let status = match category {
                Category::Warning => crate::ffi::FMI2_WARNING,
                Category::Calls => crate::ffi::FMI2_OK,
            };
            self.emit(
                instance,
                status,
                LOG_CATEGORIES[category as usize].0,
                message,
            );
        }
    }
}

//! The C types both standards pass alike: the status (`fmi2Status` and
//! `fmi3Status` have the same values), the instance and FMU-state pointers,
//! value references, strings, and the two standards' logger callbacks,
//! which the one [`Logger`](super::logger::Logger) calls.

use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Status` and `fmi3Status` as C passes them.
pub type StatusCode = c_int;

/// `fmi2Status` and `fmi3Status` (`fmi2OK` ... `fmi2Fatal`, `fmi3OK` ...
/// `fmi3Fatal`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    /// `fmi2OK`, `fmi3OK`.
    Ok = 0,
    /// `fmi2Warning`, `fmi3Warning`.
    Warning = 1,
    /// `fmi2Discard`, `fmi3Discard`.
    Discard = 2,
    /// `fmi2Error`, `fmi3Error`.
    Error = 3,
    /// `fmi2Fatal`, `fmi3Fatal`.
    Fatal = 4,
}

impl Status {
    /// The C value.
    pub const fn code(self) -> StatusCode {
        self as StatusCode
    }
}

/// `fmi2Component`, `fmi3Instance`.
pub type Instance = *mut c_void;
/// `fmi2FMUstate`, `fmi3FMUState`.
pub type FmuState = *mut c_void;
/// `fmi2ValueReference`, `fmi3ValueReference`.
pub type ValueReference = c_uint;
/// `fmi2String`, `fmi3String`.
pub type Text = *const c_char;

/// `fmi2CallbackLogger`: C-variadic, the message being a printf format. The
/// FMU passes its text as the format with every `%` doubled and no further
/// argument, so that hosts that format and hosts that print the string as
/// it is show the same text.
pub type LoggerFn = unsafe extern "C" fn(
    env: *mut c_void,
    instance_name: *const c_char,
    status: StatusCode,
    category: *const c_char,
    message: *const c_char,
    ...
);

/// `fmi3LogMessageCallback`: not variadic; no instance name, the message
/// passed as it is.
pub type LogMessageFn =
    unsafe extern "C" fn(env: *mut c_void, status: StatusCode, category: Text, message: Text);

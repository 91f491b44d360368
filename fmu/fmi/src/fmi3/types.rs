//! The C types and constants of the FMI 3.0 headers
//! (`fmi3PlatformTypes.h`, `fmi3FunctionTypes.h`) that the exported
//! functions take and return. `fmi3Status` has FMI 2.0's values
//! ([`Status`], of [`crate::base::types`], like the logger callback).

use std::ffi::{c_char, c_int, c_void};

pub use crate::base::types::{LogMessageFn, Status};

/// `fmi3Instance`.
pub type Fmi3Instance = *mut c_void;
/// `fmi3InstanceEnvironment`.
pub type Fmi3InstanceEnvironment = *mut c_void;
/// `fmi3FMUState`.
pub type Fmi3FmuState = *mut c_void;
/// `fmi3ValueReference`.
pub type Fmi3ValueReference = u32;
/// `fmi3Status` as C passes it (`fmi3OK` 0 ... `fmi3Fatal` 4).
pub type Fmi3Status = c_int;
/// `fmi3String`.
pub type Fmi3String = *const c_char;
/// `fmi3Byte`.
pub type Fmi3Byte = u8;
/// `fmi3Binary`.
pub type Fmi3Binary = *const Fmi3Byte;
/// `fmi3Boolean`, C's `bool`, taken as its byte so that a value other
/// than 0 and 1 is refused instead of being undefined behaviour.
pub type Fmi3Boolean = u8;
/// `fmi3Clock` (a `bool`, as its byte).
pub type Fmi3Clock = u8;
/// `fmi3IntervalQualifier`.
pub type Fmi3IntervalQualifier = c_int;
/// `fmi3DependencyKind`.
pub type Fmi3DependencyKind = c_int;

/// `fmi3True`.
pub const FMI3_TRUE: Fmi3Boolean = 1;
/// `fmi3False`.
pub const FMI3_FALSE: Fmi3Boolean = 0;

/// `fmi3IntermediateUpdateCallback` (not called: no intermediate update).
pub type IntermediateUpdateFn = unsafe extern "C" fn(
    env: Fmi3InstanceEnvironment,
    intermediate_update_time: f64,
    intermediate_variable_set_requested: Fmi3Boolean,
    intermediate_variable_get_allowed: Fmi3Boolean,
    intermediate_step_finished: Fmi3Boolean,
    can_return_early: Fmi3Boolean,
    early_return_requested: *mut Fmi3Boolean,
    early_return_time: *mut f64,
);

/// `fmi3ClockUpdateCallback` (not called: no scheduled execution).
pub type ClockUpdateFn = unsafe extern "C" fn(env: Fmi3InstanceEnvironment);

/// `fmi3LockPreemptionCallback` and `fmi3UnlockPreemptionCallback` (not
/// called).
pub type PreemptionFn = unsafe extern "C" fn();

/// The C `bool` of `b`.
pub const fn flag(b: bool) -> Fmi3Boolean {
    if b {
        FMI3_TRUE
    } else {
        FMI3_FALSE
    }
}

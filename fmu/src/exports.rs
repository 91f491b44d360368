//! The exported C symbols of FMI 2.0 common to both interfaces and those of
//! co-simulation (model exchange: [`crate::exports_me`]): each binds one generic
//! function of [`crate::fmi2::api`] to the AUV model, [`M`]. No logic
//! lives here.
//!
//! # Safety
//! Every function has the contract the FMI 2.0 standard gives it: `c` is
//! NULL or an instance from `fmi2Instantiate` of this library that has not
//! been freed and is not used by another thread during the call, and every
//! other pointer is NULL or valid for what the standard passes through it.

#![allow(non_snake_case)]

use std::ffi::{c_char, c_int};

use crate::fmi2::api::{self, StatusValue};
use crate::fmi2::state_api;
use crate::fmi2::types::*;
use crate::fmi2::variable::{Boolean, FmiString, Integer};
use crate::fmi2::Call;
use crate::model::AuvModel as M;

/// `fmi2GetTypesPlatform`: `"default"`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::set_debug_logging::<M>(c, logging_on, n, categories) }
}

/// `fmi2Instantiate`: NULL, with a logged reason, for a wrong GUID or
/// interface; a NULL resource location is accepted (none is needed).
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    guid: Fmi2String,
    _resource_location: Fmi2String,
    functions: *const CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::instantiate::<M>(instance_name, fmu_type, guid, functions, logging_on) }
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::free_instance::<M>(c) }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    tolerance_defined: Fmi2Boolean,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi2Boolean,
    stop_time: f64,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe {
        api::setup_experiment::<M>(
            c,
            tolerance_defined,
            tolerance,
            start_time,
            stop_time_defined,
            stop_time,
        )
    }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::plain_call::<M>(c, Call::EnterInitializationMode) }
}

/// `fmi2ExitInitializationMode`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::plain_call::<M>(c, Call::ExitInitializationMode) }
}

/// `fmi2Terminate`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::plain_call::<M>(c, Call::Terminate) }
}

/// `fmi2Reset`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::plain_call::<M>(c, Call::Reset) }
}

/// `fmi2GetReal`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut f64,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::get::<M, f64>(c, "fmi2GetReal", vr, nvr, value) }
}

/// `fmi2GetInteger`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut c_int,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::get::<M, Integer>(c, "fmi2GetInteger", vr, nvr, value as *mut Integer) }
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::get::<M, Boolean>(c, "fmi2GetBoolean", vr, nvr, value as *mut Boolean) }
}

/// `fmi2GetString`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::get::<M, FmiString>(c, "fmi2GetString", vr, nvr, value as *mut FmiString) }
}

/// `fmi2SetReal`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const f64,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::set::<M, f64>(c, "fmi2SetReal", vr, nvr, value) }
}

/// `fmi2SetInteger`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const c_int,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::set::<M, Integer>(c, "fmi2SetInteger", vr, nvr, value as *const Integer) }
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::set::<M, Boolean>(c, "fmi2SetBoolean", vr, nvr, value as *const Boolean) }
}

/// `fmi2SetString`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::set::<M, FmiString>(c, "fmi2SetString", vr, nvr, value as *const FmiString) }
}

/// `fmi2GetFMUstate`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { state_api::get_fmu_state::<M>(c, state) }
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { state_api::set_fmu_state::<M>(c, state) }
}

/// `fmi2FreeFMUstate`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: Fmi2Component,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { state_api::free_fmu_state::<M>(c, state) }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { state_api::serialized_size::<M>(c, state, size) }
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: Fmi2FmuState,
    buffer: *mut c_char,
    size: usize,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { state_api::serialize::<M>(c, state, buffer, size) }
}

/// `fmi2DeSerializeFMUstate`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    buffer: *const c_char,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { state_api::deserialize::<M>(c, buffer, size, state) }
}

/// `fmi2GetDirectionalDerivative`: not provided.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    _v_unknown: *const Fmi2ValueReference,
    _n_unknown: usize,
    _v_known: *const Fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const f64,
    _dv_unknown: *mut f64,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe {
        api::not_provided::<M>(
            c,
            Call::DirectionalDerivative,
            "fmi2GetDirectionalDerivative",
            "not provided by this FMU (providesDirectionalDerivative = false)",
        )
    }
}

/// `fmi2SetRealInputDerivatives`: inputs are not interpolated.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const c_int,
    _value: *const f64,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe {
        api::not_provided::<M>(
            c,
            Call::SetInputDerivatives,
            "fmi2SetRealInputDerivatives",
            "this FMU does not interpolate inputs (canInterpolateInputs = false)",
        )
    }
}

/// `fmi2GetRealOutputDerivatives`: not provided.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const c_int,
    _value: *mut f64,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe {
        api::not_provided::<M>(
            c,
            Call::GetOutputDerivatives,
            "fmi2GetRealOutputDerivatives",
            "output derivatives are not provided (maxOutputDerivativeOrder = 0)",
        )
    }
}

/// `fmi2DoStep`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    current_communication_point: f64,
    communication_step_size: f64,
    no_set_fmu_state_prior: Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe {
        api::do_step::<M>(
            c,
            current_communication_point,
            communication_step_size,
            no_set_fmu_state_prior,
        )
    }
}

/// `fmi2CancelStep`: steps are never asynchronous.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::cancel_step::<M>(c) }
}

/// `fmi2GetStatus`: `fmi2DoStepStatus` is always `fmi2OK`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Status,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::get_status::<M>(c, "fmi2GetStatus", kind, StatusValue::Status(value)) }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut f64,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::get_status::<M>(c, "fmi2GetRealStatus", kind, StatusValue::Real(value)) }
}

/// `fmi2GetIntegerStatus`: no kind defined; `fmi2Discard`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    _value: *mut c_int,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::get_status::<M>(c, "fmi2GetIntegerStatus", kind, StatusValue::Integer) }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is always false.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::get_status::<M>(c, "fmi2GetBooleanStatus", kind, StatusValue::Boolean(value)) }
}

/// `fmi2GetStringStatus`: nothing pending; `fmi2Discard`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { api::get_status::<M>(c, "fmi2GetStringStatus", kind, StatusValue::String) }
}

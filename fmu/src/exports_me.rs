//! The exported C symbols of FMI 2.0 model exchange: each binds one
//! generic function of [`crate::fmi2::me_api`] to the AUV model, [`M`].
//! The functions both interfaces share are in [`crate::exports`].
//!
//! # Safety
//! As in [`crate::exports`]: every function has the contract the FMI 2.0
//! standard gives it.

#![allow(non_snake_case)]

use crate::fmi2::me_api::{self, Array};
use crate::fmi2::types::*;
use crate::fmi2::Call;
use crate::model::AuvModel as M;

/// `fmi2EnterEventMode`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { me_api::mode_call::<M>(c, Call::EnterEventMode) }
}

/// `fmi2NewDiscreteStates`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: Fmi2Component,
    info: *mut EventInfoC,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { me_api::new_discrete_states::<M>(c, info) }
}

/// `fmi2EnterContinuousTimeMode`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { me_api::mode_call::<M>(c, Call::EnterContinuousTimeMode) }
}

/// `fmi2CompletedIntegratorStep`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: Fmi2Component,
    no_set_fmu_state_prior: Fmi2Boolean,
    enter_event_mode: *mut Fmi2Boolean,
    terminate_simulation: *mut Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe {
        me_api::completed_integrator_step::<M>(
            c,
            no_set_fmu_state_prior,
            enter_event_mode,
            terminate_simulation,
        )
    }
}

/// `fmi2SetTime`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: Fmi2Component, time: f64) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { me_api::set_time::<M>(c, time) }
}

/// `fmi2SetContinuousStates`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: Fmi2Component,
    x: *const f64,
    nx: usize,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { me_api::set_continuous_states::<M>(c, x, nx) }
}

/// `fmi2GetDerivatives`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: Fmi2Component,
    derivatives: *mut f64,
    nx: usize,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { me_api::get_array::<M>(c, Array::Derivatives, derivatives, nx) }
}

/// `fmi2GetEventIndicators`: the model has none (`ni` must be 0).
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: Fmi2Component,
    indicators: *mut f64,
    ni: usize,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { me_api::get_array::<M>(c, Array::EventIndicators, indicators, ni) }
}

/// `fmi2GetContinuousStates`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: Fmi2Component,
    x: *mut f64,
    nx: usize,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { me_api::get_array::<M>(c, Array::States, x, nx) }
}

/// `fmi2GetNominalsOfContinuousStates`.
///
/// # Safety
/// The standard's contract (module documentation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: Fmi2Component,
    x_nominal: *mut f64,
    nx: usize,
) -> Fmi2Status {
    // SAFETY: the caller keeps the standard's contract (module documentation).
    unsafe { me_api::get_array::<M>(c, Array::Nominals, x_nominal, nx) }
}

//! The exported C symbols of FMI 2.0 model exchange: each binds one
//! generic function of [`crate::fmi2::me_api`] to the AUV model, [`M`].
//! The functions both interfaces share are in [`crate::exports`].
//!
//! # Safety
//! As in [`crate::exports`]: every function has the contract the FMI 2.0
//! standard gives it, and is written by the same macro.

#![allow(non_snake_case)]

use crate::exports::export;
use crate::fmi2::component::Handle;
use crate::fmi2::me_api::{self, Array};
use crate::fmi2::types::*;
use crate::fmi2::Call;
use crate::model::AuvModel as M;

export! {
    /// `fmi2EnterEventMode`.
    fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
        me_api::mode_call::<M>(Handle::from_raw(c), Call::EnterEventMode)
    }

    /// `fmi2NewDiscreteStates`.
    fn fmi2NewDiscreteStates(c: Fmi2Component, info: *mut EventInfoC) -> Fmi2Status {
        me_api::new_discrete_states::<M>(Handle::from_raw(c), info)
    }

    /// `fmi2EnterContinuousTimeMode`.
    fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
        me_api::mode_call::<M>(Handle::from_raw(c), Call::EnterContinuousTimeMode)
    }

    /// `fmi2CompletedIntegratorStep`.
    fn fmi2CompletedIntegratorStep(
        c: Fmi2Component,
        no_set_fmu_state_prior: Fmi2Boolean,
        enter_event_mode: *mut Fmi2Boolean,
        terminate_simulation: *mut Fmi2Boolean,
    ) -> Fmi2Status {
        let (prior, event, terminate) =
            (no_set_fmu_state_prior, enter_event_mode, terminate_simulation);
        me_api::completed_integrator_step::<M>(Handle::from_raw(c), prior, event, terminate)
    }

    /// `fmi2SetTime`.
    fn fmi2SetTime(c: Fmi2Component, time: f64) -> Fmi2Status {
        me_api::set_time::<M>(Handle::from_raw(c), time)
    }

    /// `fmi2SetContinuousStates`.
    fn fmi2SetContinuousStates(c: Fmi2Component, x: *const f64, nx: usize) -> Fmi2Status {
        me_api::set_continuous_states::<M>(Handle::from_raw(c), x, nx)
    }

    /// `fmi2GetDerivatives`.
    fn fmi2GetDerivatives(c: Fmi2Component, derivatives: *mut f64, nx: usize) -> Fmi2Status {
        me_api::get_array::<M>(Handle::from_raw(c), Array::Derivatives, derivatives, nx)
    }

    /// `fmi2GetEventIndicators`: the model has none (`ni` must be 0).
    fn fmi2GetEventIndicators(c: Fmi2Component, indicators: *mut f64, ni: usize) -> Fmi2Status {
        me_api::get_array::<M>(Handle::from_raw(c), Array::EventIndicators, indicators, ni)
    }

    /// `fmi2GetContinuousStates`.
    fn fmi2GetContinuousStates(c: Fmi2Component, x: *mut f64, nx: usize) -> Fmi2Status {
        me_api::get_array::<M>(Handle::from_raw(c), Array::States, x, nx)
    }

    /// `fmi2GetNominalsOfContinuousStates`.
    fn fmi2GetNominalsOfContinuousStates(
        c: Fmi2Component,
        x_nominal: *mut f64,
        nx: usize,
    ) -> Fmi2Status {
        me_api::get_array::<M>(Handle::from_raw(c), Array::Nominals, x_nominal, nx)
    }
}

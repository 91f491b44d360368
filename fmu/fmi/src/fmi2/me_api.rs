//! The model-exchange functions whose form is FMI 2.0's own:
//! `fmi2NewDiscreteStates` with its `fmi2EventInfo`, and
//! `fmi2CompletedIntegratorStep`. The others are
//! [`crate::base::me_api`]'s, named by the export macro.
//!
//! # Safety
//! As in [`crate::base::api`]: every `unsafe` function has the contract of
//! the FMI function it implements.

use super::types::*;
use crate::base::api::warn;
use crate::base::cabi::put;
use crate::base::component::{guarded, Component, Handle};
use crate::base::error::FmuError;
use crate::base::machine::Call;
use crate::base::model::Model;

fn flag(b: bool) -> Fmi2Boolean {
    if b {
        FMI2_TRUE
    } else {
        FMI2_FALSE
    }
}

/// `fmi2NewDiscreteStates`: one event iteration; the model has no
/// discrete states, so no further iteration is needed.
///
/// # Safety
/// See the module documentation.
pub unsafe fn new_discrete_states<M: Model>(c: Handle<'_, M>, info: *mut EventInfoC) -> Fmi2Status {
    let f = "fmi2NewDiscreteStates";
    let body = |comp: &mut Component<M>| {
        if info.is_null() {
            return Err(FmuError::refused(format!("{f}: fmi2eventInfo is NULL")));
        }
        let e = comp.model.new_discrete_states().map_err(|e| e.context(f))?;
        let c = EventInfoC {
            new_discrete_states_needed: FMI2_FALSE,
            terminate_simulation: flag(e.terminate),
            nominals_changed: FMI2_FALSE,
            values_changed: FMI2_FALSE,
            next_event_time_defined: flag(e.next_event_time.is_some()),
            next_event_time: e.next_event_time.unwrap_or(0.0),
        };
        // SAFETY: a non-NULL `info` is writable by contract.
        unsafe { put(info, c, f) }?;
        Ok(Status::Ok)
    };
    guarded(c, Call::NewDiscreteStates, f, format_args!(""), body)
}

/// `fmi2CompletedIntegratorStep`: refuses NULL out-pointers.
///
/// # Safety
/// See the module documentation.
pub unsafe fn completed_integrator_step<M: Model>(
    c: Handle<'_, M>,
    no_set_fmu_state_prior: Fmi2Boolean,
    enter_event_mode: *mut Fmi2Boolean,
    terminate_simulation: *mut Fmi2Boolean,
) -> Fmi2Status {
    let f = "fmi2CompletedIntegratorStep";
    let args = format_args!("noSetFMUStatePriorToCurrentPoint = {no_set_fmu_state_prior}");
    let body = |comp: &mut Component<M>| {
        if enter_event_mode.is_null() || terminate_simulation.is_null() {
            return Err(FmuError::refused(format!(
                "{f}: enterEventMode or terminateSimulation is NULL"
            )));
        }
        let step = comp
            .model
            .completed_integrator_step()
            .map_err(|e| e.context(f))?;
        // SAFETY: both are non-NULL and writable by contract.
        unsafe { put(enter_event_mode, flag(step.enter_event_mode), f) }?;
        // SAFETY: as above.
        unsafe { put(terminate_simulation, FMI2_FALSE, f) }?;
        Ok(warn(comp, &step.warnings))
    };
    guarded(c, Call::CompletedIntegratorStep, f, args, body)
}

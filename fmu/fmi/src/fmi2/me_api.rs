//! The FMI 2.0 model-exchange functions over any [`Model`], written once:
//! each takes the C arguments, checks them (array sizes against
//! [`Model::NX`] and [`Model::NZ`], NULL pointers, non-finite times and
//! states), runs through [`guarded`] and hands typed values to the model.
//!
//! # Safety
//! As in [`super::api`]: every `unsafe` function has the contract of the FMI
//! function it implements; arrays hold the `nx` (or `ni`) elements passed.

use auv_core::fmt::Num;

use super::api::warn;
use super::cabi::{put, slice, slice_mut};
use super::component::{guarded, Component, Handle};
use super::error::FmuError;
use super::machine::Call;
use super::model::Model;
use super::types::*;

/// Refuses an array size other than the model's.
fn check_size(n: usize, expected: usize, what: &str, function: &str) -> Result<(), FmuError> {
    if n == expected {
        Ok(())
    } else {
        Err(FmuError::refused(format!(
            "{function}: {what} = {n}, but this FMU has {expected}"
        )))
    }
}

fn flag(b: bool) -> Fmi2Boolean {
    if b {
        FMI2_TRUE
    } else {
        FMI2_FALSE
    }
}

/// `fmi2EnterEventMode` and `fmi2EnterContinuousTimeMode`: the calls
/// without arguments that only move the state.
pub fn mode_call<M: Model>(c: Handle<'_, M>, call: Call) -> Fmi2Status {
    mode_call_as(c, call, call.name())
}

/// [`mode_call`] as `f` (FMI 3.0's name of the function).
pub fn mode_call_as<M: Model>(c: Handle<'_, M>, call: Call, f: &'static str) -> Fmi2Status {
    let body = |_: &mut Component<M>| match call {
        Call::EnterEventMode | Call::EnterContinuousTimeMode => Ok(Status::Ok),
        _ => Err(FmuError::fatal(format!("{f}: not a mode call"))),
    };
    guarded(c, call, f, format_args!(""), body)
}

/// `fmi2SetTime`: refuses a time that is not finite.
pub fn set_time<M: Model>(c: Handle<'_, M>, time: f64) -> Fmi2Status {
    set_time_as(c, "fmi2SetTime", time)
}

/// [`set_time`] as `f` (FMI 3.0's name of the function).
pub fn set_time_as<M: Model>(c: Handle<'_, M>, f: &'static str, time: f64) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        if !time.is_finite() {
            return Err(FmuError::refused(format!(
                "{f}: time = {time} is not finite"
            )));
        }
        comp.model.set_time(time).map_err(|e| e.context(f))?;
        Ok(Status::Ok)
    };
    let args = format_args!("time = {}", Num(time));
    guarded(c, Call::SetTime, f, args, body)
}

/// `fmi2SetContinuousStates`: all `nx` states or none; refuses a wrong
/// `nx`, NULL and values that are not finite.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_continuous_states<M: Model>(
    c: Handle<'_, M>,
    x: *const f64,
    nx: usize,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { set_continuous_states_as(c, "fmi2SetContinuousStates", x, nx) }
}

/// [`set_continuous_states`] as `f` (FMI 3.0's name of the function).
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_continuous_states_as<M: Model>(
    c: Handle<'_, M>,
    f: &'static str,
    x: *const f64,
    nx: usize,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        check_size(nx, M::NX, "nx", f)?;
        // SAFETY: `x` holds nx values by contract.
        let x = unsafe { slice(x, nx, format_args!("{f}: x")) }?;
        if let Some((i, v)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(FmuError::refused(format!(
                "{f}: x[{i}] = {v} is not finite"
            )));
        }
        comp.model
            .set_continuous_states(x)
            .map_err(|e| e.context(f))?;
        Ok(Status::Ok)
    };
    guarded(
        c,
        Call::SetContinuousStates,
        f,
        format_args!("nx = {nx}"),
        body,
    )
}

/// Which array `get_array` fills.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Array {
    /// `fmi2GetContinuousStates`.
    States,
    /// `fmi2GetDerivatives`.
    Derivatives,
    /// `fmi2GetNominalsOfContinuousStates`.
    Nominals,
    /// `fmi2GetEventIndicators`.
    EventIndicators,
}

impl Array {
    fn function(self) -> &'static str {
        match self {
            Array::States => "fmi2GetContinuousStates",
            Array::Derivatives => "fmi2GetDerivatives",
            Array::Nominals => "fmi2GetNominalsOfContinuousStates",
            Array::EventIndicators => "fmi2GetEventIndicators",
        }
    }
}

/// `fmi2GetContinuousStates`, `fmi2GetDerivatives`,
/// `fmi2GetNominalsOfContinuousStates` and `fmi2GetEventIndicators`:
/// refuse a wrong size and NULL; the array is written only on success.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_array<M: Model>(
    c: Handle<'_, M>,
    which: Array,
    out: *mut f64,
    n: usize,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { get_array_as(c, which, which.function(), out, n) }
}

/// [`get_array`] as `f` (FMI 3.0's name of the function).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_array_as<M: Model>(
    c: Handle<'_, M>,
    which: Array,
    f: &'static str,
    out: *mut f64,
    n: usize,
) -> Fmi2Status {
    let (call, expected, what) = match which {
        Array::Nominals => (Call::GetNominals, M::NX, "nx"),
        Array::EventIndicators => (Call::GetContinuous, M::NZ, "ni"),
        _ => (Call::GetContinuous, M::NX, "nx"),
    };
    let body = |comp: &mut Component<M>| {
        check_size(n, expected, what, f)?;
        // SAFETY: `out` holds n writable values by contract.
        let out = unsafe { slice_mut(out, n, format_args!("{f}: the array")) }?;
        // A stack buffer for the usual sizes: no allocation per evaluation.
        let mut stack = [0.0; 32];
        let mut heap = Vec::new();
        let values = if n <= stack.len() {
            &mut stack[..n]
        } else {
            heap.resize(n, 0.0);
            &mut heap[..]
        };
        match which {
            Array::States => comp.model.continuous_states(values),
            Array::Derivatives => comp.model.derivatives(values),
            Array::Nominals => {
                comp.model.nominals(values);
                Ok(())
            }
            Array::EventIndicators => comp.model.event_indicators(values),
        }
        .map_err(|e| e.context(f))?;
        out.copy_from_slice(values);
        Ok(Status::Ok)
    };
    guarded(c, call, f, format_args!("{what} = {n}"), body)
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

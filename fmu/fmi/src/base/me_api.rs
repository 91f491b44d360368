//! The model-exchange functions both standards share, over any [`Model`],
//! written once and each told its function's name:
//! each takes the C arguments, checks them (array sizes against
//! [`Model::NX`] and [`Model::NZ`], NULL pointers, non-finite times and
//! states), runs through [`guarded`] and hands typed values to the model.
//!
//! # Safety
//! As in [`super::api`]: every `unsafe` function has the contract of the FMI
//! function it implements; arrays hold the `nx` (or `ni`) elements passed.

use auv_core::fmt::Num;

use super::cabi::{slice, slice_mut};
use super::component::{guarded, Component, Handle};
use super::error::FmuError;
use super::machine::Call;
use super::model::Model;
use super::types::{Status, StatusCode};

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

/// `fmi2EnterEventMode` and `fmi2EnterContinuousTimeMode`: the calls
/// without arguments that only move the state.
///
/// The caller names the function (`f`): its standard's name.
pub fn mode_call<M: Model>(c: Handle<'_, M>, call: Call, f: &'static str) -> StatusCode {
    let body = |_: &mut Component<M>| match call {
        Call::EnterEventMode | Call::EnterContinuousTimeMode => Ok(Status::Ok),
        _ => Err(FmuError::fatal(format!("{f}: not a mode call"))),
    };
    guarded(c, call, f, format_args!(""), body)
}

/// `fmi2SetTime`: refuses a time that is not finite.
///
/// The caller names the function (`f`): its standard's name.
pub fn set_time<M: Model>(c: Handle<'_, M>, f: &'static str, time: f64) -> StatusCode {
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
/// The caller names the function (`f`): its standard's name.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_continuous_states<M: Model>(
    c: Handle<'_, M>,
    f: &'static str,
    x: *const f64,
    nx: usize,
) -> StatusCode {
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

/// `fmi2GetContinuousStates`, `fmi2GetDerivatives`,
/// `fmi2GetNominalsOfContinuousStates` and `fmi2GetEventIndicators`:
/// refuse a wrong size and NULL; the array is written only on success.
///
/// The caller names the function (`f`): its standard's name.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_array<M: Model>(
    c: Handle<'_, M>,
    which: Array,
    f: &'static str,
    out: *mut f64,
    n: usize,
) -> StatusCode {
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

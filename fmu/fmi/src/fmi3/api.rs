//! The FMI 3.0 functions whose form is FMI 3.0's own, over any [`Model`]:
//! instantiation of each interface, initialization with the experiment,
//! `fmi3DoStep`, `fmi3UpdateDiscreteStates`, `fmi3CompletedIntegratorStep`,
//! the sizes of model exchange, and the refusals of what this layer does
//! not provide (clocks, scheduled execution, configuration mode, event mode
//! in co-simulation, derivatives, the variable types no model of it has).
//! Each runs through the shared [`guarded`] as the [`Call`] whose legality
//! is FMI 2.0's. The getters and setters are the shared bodies of
//! [`crate::base::api`] with FMI 3.0's `nValues` checked first and its
//! independent variable time read by `fmi3GetFloat64` ([`Fmi3`]); the
//! other functions both standards share are [`crate::base`]'s, named by
//! [`super::exports`].
//!
//! # Safety
//! As in [`crate::base::api`]: the functions that take pointers other than
//! the instance are `unsafe` with the contract of the FMI 3.0 function they
//! implement.

use std::panic::{catch_unwind, AssertUnwindSafe};

use auv_core::fmt::Num;

use super::types::*;
use super::variable::type_name;
use crate::base::api::{self as shared, new_instance, warn, Request, Standard};
use crate::base::cabi::{put, slice, string};
use crate::base::component::{guarded, Component, Handle};
use crate::base::error::FmuError;
use crate::base::logger::Logger;
use crate::base::machine::{Call, Interface, ModelState};
use crate::base::model::{Model, StepOutcome};
use crate::base::variable::{Scalar, ScalarType};

/// FMI 3.0's names of the variable types (`Float64`, `Int32`, ...) in the
/// messages of the shared getters and setters, and its independent
/// variable: the model's [`Model::TIME_VALUE_REFERENCE`], which
/// `fmi3GetFloat64` reads (the last successful time, s) and nothing sets.
pub struct Fmi3;

impl Standard for Fmi3 {
    fn type_name(t: ScalarType) -> &'static str {
        type_name(t)
    }

    fn unknown<M: Model>(function: &str, vr: u32) -> FmuError {
        if M::TIME_VALUE_REFERENCE == Some(vr) {
            FmuError::refused(format!(
                "{function}: value reference {vr} is the independent variable time, \
                 which fmi3GetFloat64 reads and nothing sets"
            ))
        } else {
            FmuError::refused(format!("{function}: unknown value reference {vr}"))
        }
    }

    fn reads_time<M: Model>(vr: u32, ty: ScalarType) -> bool {
        ty == ScalarType::Real && M::TIME_VALUE_REFERENCE == Some(vr)
    }
}

/// Refuses a number of values other than the number of value references
/// (`nValues`: every variable of these models is a scalar).
fn check_values(function: &str, nvr: usize, n_values: usize) -> Result<(), FmuError> {
    if n_values == nvr {
        return Ok(());
    }
    Err(FmuError::refused(format!(
        "{function}: nValues = {n_values} differs from nValueReferences = {nvr} \
         (every variable of this FMU is a scalar)"
    )))
}

/// `fmi3GetFloat64`, `fmi3GetInt32`, `fmi3GetBoolean` (named `function`):
/// `n_values` must equal `nvr`; `fmi3GetFloat64` reads the independent
/// variable time at [`Model::TIME_VALUE_REFERENCE`].
///
/// # Safety
/// See the module documentation.
pub unsafe fn get<M: Model, T: Scalar>(
    c: Handle<'_, M>,
    function: &'static str,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    value: *mut T,
    n_values: usize,
) -> Fmi3Status {
    let body = |comp: &mut Component<M>| {
        check_values(function, nvr, n_values)?;
        // SAFETY: forwarded contract.
        unsafe { shared::read::<M, T, Fmi3>(comp, function, vr, nvr, value) }
    };
    let call = shared::get_call::<T>();
    guarded(c, call, function, format_args!("nvr = {nvr}"), body)
}

/// `fmi3SetFloat64`, `fmi3SetInt32`, `fmi3SetBoolean` (named `function`):
/// `n_values` must equal `nvr`; then as [`shared::write`].
///
/// # Safety
/// See the module documentation.
pub unsafe fn set<M: Model, T: Scalar>(
    c: Handle<'_, M>,
    function: &'static str,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    value: *const T,
    n_values: usize,
) -> Fmi3Status {
    let body = |comp: &mut Component<M>| {
        check_values(function, nvr, n_values)?;
        // SAFETY: forwarded contract.
        unsafe { shared::write::<M, T, Fmi3>(comp, function, vr, nvr, value) }
    };
    guarded(c, Call::Set, function, format_args!("nvr = {nvr}"), body)
}

/// `fmi3GetString`: `n_values` must equal `nvr`; then as
/// [`shared::read_strings`].
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_string<M: Model>(
    c: Handle<'_, M>,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    value: *mut Fmi3String,
    n_values: usize,
) -> Fmi3Status {
    let function = "fmi3GetString";
    let body = |comp: &mut Component<M>| {
        check_values(function, nvr, n_values)?;
        // SAFETY: forwarded contract.
        unsafe { shared::read_strings::<M, Fmi3>(comp, function, vr, nvr, value) }
    };
    guarded(c, Call::Get, function, format_args!("nvr = {nvr}"), body)
}

/// `fmi3SetString`: `n_values` must equal `nvr`; then as
/// [`shared::write_strings`].
///
/// # Safety
/// See the module documentation; each non-NULL string is NUL-terminated.
pub unsafe fn set_string<M: Model>(
    c: Handle<'_, M>,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    value: *const Fmi3String,
    n_values: usize,
) -> Fmi3Status {
    let function = "fmi3SetString";
    let body = |comp: &mut Component<M>| {
        check_values(function, nvr, n_values)?;
        // SAFETY: forwarded contract.
        unsafe { shared::write_strings::<M, Fmi3>(comp, function, vr, nvr, value) }
    };
    guarded(c, Call::Set, function, format_args!("nvr = {nvr}"), body)
}

/// How an instantiation function asks for its interface: the interface, or
/// why this FMU cannot be instantiated so (`fmi3InstantiateCoSimulation`
/// with `eventModeUsed`, `fmi3InstantiateScheduledExecution`).
pub type Requested = Result<Interface, &'static str>;

/// `fmi3InstantiateModelExchange`, `fmi3InstantiateCoSimulation` and
/// `fmi3InstantiateScheduledExecution` (named `function`): NULL, with a
/// logged reason where a logger was given, for a wrong instantiation token,
/// an interface this FMU refuses (`interface`), or a NULL name or token.
/// The resource path is not needed and not read.
///
/// # Safety
/// Non-NULL strings are NUL-terminated; `log`, if any, is callable with
/// `env` until `fmi3FreeInstance`.
pub unsafe fn instantiate<M: Model>(
    function: &'static str,
    instance_name: Fmi3String,
    token: Fmi3String,
    logging_on: Fmi3Boolean,
    env: Fmi3InstanceEnvironment,
    log: Option<LogMessageFn>,
    interface: Requested,
) -> Fmi3Instance {
    let made = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the callback and environment stay valid by contract.
        let logger = unsafe { Logger::fmi3(log, env, logging_on != 0) };
        // SAFETY: NUL-terminated by contract.
        let name = unsafe { string(instance_name, format_args!("{function}: instanceName")) };
        // SAFETY: NUL-terminated by contract.
        let token = unsafe { string(token, format_args!("{function}: instantiationToken")) };
        let request = Request {
            function,
            name,
            token,
            token_name: "instantiationToken",
            interface: interface.map_err(|why| FmuError::refused(format!("{function}: {why}"))),
            exchange_refused: "",
        };
        Some(new_instance::<M>(logger, request))
    }));
    made.ok().flatten().unwrap_or(std::ptr::null_mut())
}

/// `fmi3EnterInitializationMode`: FMI 2.0's `fmi2SetupExperiment` and
/// `fmi2EnterInitializationMode` in one call (the tolerance is ignored:
/// fixed steps).
pub fn enter_initialization_mode<M: Model>(
    c: Handle<'_, M>,
    tolerance_defined: Fmi3Boolean,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi3Boolean,
    stop_time: f64,
) -> Fmi3Status {
    let f = "fmi3EnterInitializationMode";
    let args = format_args!(
        "toleranceDefined = {tolerance_defined}, tolerance = {}, startTime = {}, \
         stopTimeDefined = {stop_time_defined}, stopTime = {}",
        Num(tolerance),
        Num(start_time),
        Num(stop_time)
    );
    let stop = (stop_time_defined != 0).then_some(stop_time);
    let body = |comp: &mut Component<M>| {
        comp.model
            .setup_experiment(start_time, stop)
            .map_err(|e| e.context(f))?;
        comp.model
            .enter_initialization_mode()
            .map_err(|e| e.context(f))?;
        Ok(Status::Ok)
    };
    guarded(c, Call::EnterInitializationMode, f, args, body)
}

/// `fmi3EnterEventMode` (model exchange): from continuous-time mode only,
/// FMI 3.0's machine having no transition from event mode to itself (FMI
/// 2.0's allows the call in both).
pub fn enter_event_mode<M: Model>(c: Handle<'_, M>) -> Fmi3Status {
    let f = "fmi3EnterEventMode";
    let body = |comp: &mut Component<M>| {
        if comp.state == ModelState::ContinuousTimeMode {
            return Ok(Status::Ok);
        }
        Err(FmuError::refused(format!(
            "{f}: Illegal call sequence (instance is in state {:?} of {:?}; \
             FMI 3.0 enters event mode from ContinuousTimeMode).",
            comp.state, comp.interface
        )))
    };
    guarded(c, Call::EnterEventMode, f, format_args!(""), body)
}

/// Refuses a NULL out-pointer of `function` named `what`.
fn needed<T>(p: *mut T, function: &str, what: &str) -> Result<(), FmuError> {
    if p.is_null() {
        Err(FmuError::refused(format!("{function}: {what} is NULL")))
    } else {
        Ok(())
    }
}

/// The out-pointers of `fmi3DoStep`.
pub struct StepResults {
    /// `eventHandlingNeeded` (always false: no event mode in co-simulation).
    pub event_handling_needed: *mut Fmi3Boolean,
    /// `terminateSimulation` (always false).
    pub terminate_simulation: *mut Fmi3Boolean,
    /// `earlyReturn` (always false: no early return).
    pub early_return: *mut Fmi3Boolean,
    /// `lastSuccessfulTime`, s.
    pub last_successful_time: *mut f64,
}

/// `fmi3DoStep`: from communication point `t` by `h`, s; `fmi3Warning`
/// when the model reports one, whether or not `logStatusWarning` is on.
/// Never returns early (an early return the host allowed is not taken).
/// The out-pointers are written whatever the step's outcome, the last
/// successful time being where the instance is.
///
/// # Safety
/// See the module documentation.
pub unsafe fn do_step<M: Model>(
    c: Handle<'_, M>,
    t: f64,
    h: f64,
    no_set_fmu_state_prior: Fmi3Boolean,
    out: StepResults,
) -> Fmi3Status {
    let f = "fmi3DoStep";
    let args = format_args!(
        "currentCommunicationPoint = {}, communicationStepSize = {}, \
         noSetFMUStatePriorToCurrentPoint = {no_set_fmu_state_prior}",
        Num(t),
        Num(h)
    );
    let body = |comp: &mut Component<M>| {
        needed(out.event_handling_needed, f, "eventHandlingNeeded")?;
        needed(out.terminate_simulation, f, "terminateSimulation")?;
        needed(out.early_return, f, "earlyReturn")?;
        needed(out.last_successful_time, f, "lastSuccessfulTime")?;
        let outcome = comp.model.do_step(t, h);
        // SAFETY: each is non-NULL and writable by contract.
        unsafe {
            put(out.event_handling_needed, FMI3_FALSE, f)?;
            put(out.terminate_simulation, FMI3_FALSE, f)?;
            put(out.early_return, FMI3_FALSE, f)?;
            put(
                out.last_successful_time,
                comp.model.last_successful_time(),
                f,
            )?;
        }
        match outcome {
            Ok(StepOutcome::Completed) => Ok(Status::Ok),
            Ok(StepOutcome::Warning(message)) => Ok(warn(comp, &vec![message])),
            Err(e) => Err(e.context(f)),
        }
    };
    guarded(c, Call::DoStep, f, args, body)
}

/// The out-pointers of `fmi3UpdateDiscreteStates`.
pub struct DiscreteResults {
    /// `discreteStatesNeedUpdate` (always false: no discrete states).
    pub discrete_states_need_update: *mut Fmi3Boolean,
    /// `terminateSimulation`.
    pub terminate_simulation: *mut Fmi3Boolean,
    /// `nominalsOfContinuousStatesChanged` (always false).
    pub nominals_changed: *mut Fmi3Boolean,
    /// `valuesOfContinuousStatesChanged` (always false).
    pub values_changed: *mut Fmi3Boolean,
    /// `nextEventTimeDefined`.
    pub next_event_time_defined: *mut Fmi3Boolean,
    /// `nextEventTime`, s.
    pub next_event_time: *mut f64,
}

/// `fmi3UpdateDiscreteStates`: one event iteration, reporting what FMI
/// 2.0's `fmi2NewDiscreteStates` does (the next time event, if any); NULL
/// out-pointers are refused before anything changes.
///
/// # Safety
/// See the module documentation.
pub unsafe fn update_discrete_states<M: Model>(
    c: Handle<'_, M>,
    out: DiscreteResults,
) -> Fmi3Status {
    let f = "fmi3UpdateDiscreteStates";
    let body = |comp: &mut Component<M>| {
        needed(
            out.discrete_states_need_update,
            f,
            "discreteStatesNeedUpdate",
        )?;
        needed(out.terminate_simulation, f, "terminateSimulation")?;
        needed(out.nominals_changed, f, "nominalsOfContinuousStatesChanged")?;
        needed(out.values_changed, f, "valuesOfContinuousStatesChanged")?;
        needed(out.next_event_time_defined, f, "nextEventTimeDefined")?;
        needed(out.next_event_time, f, "nextEventTime")?;
        let e = comp.model.new_discrete_states().map_err(|e| e.context(f))?;
        // SAFETY: each is non-NULL and writable by contract.
        unsafe {
            put(out.discrete_states_need_update, FMI3_FALSE, f)?;
            put(out.terminate_simulation, flag(e.terminate), f)?;
            put(out.nominals_changed, FMI3_FALSE, f)?;
            put(out.values_changed, FMI3_FALSE, f)?;
            put(
                out.next_event_time_defined,
                flag(e.next_event_time.is_some()),
                f,
            )?;
            put(out.next_event_time, e.next_event_time.unwrap_or(0.0), f)?;
        }
        Ok(Status::Ok)
    };
    guarded(c, Call::NewDiscreteStates, f, format_args!(""), body)
}

/// `fmi3CompletedIntegratorStep`: refuses NULL out-pointers.
///
/// # Safety
/// See the module documentation.
pub unsafe fn completed_integrator_step<M: Model>(
    c: Handle<'_, M>,
    no_set_fmu_state_prior: Fmi3Boolean,
    enter_event_mode: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
) -> Fmi3Status {
    let f = "fmi3CompletedIntegratorStep";
    let args = format_args!("noSetFMUStatePriorToCurrentPoint = {no_set_fmu_state_prior}");
    let body = |comp: &mut Component<M>| {
        needed(enter_event_mode, f, "enterEventMode")?;
        needed(terminate_simulation, f, "terminateSimulation")?;
        let step = comp
            .model
            .completed_integrator_step()
            .map_err(|e| e.context(f))?;
        // SAFETY: both are non-NULL and writable by contract.
        unsafe {
            put(enter_event_mode, flag(step.enter_event_mode), f)?;
            put(terminate_simulation, FMI3_FALSE, f)?;
        }
        Ok(warn(comp, &step.warnings))
    };
    guarded(c, Call::CompletedIntegratorStep, f, args, body)
}

/// What `fmi3GetNumberOf*` counts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Count {
    /// `fmi3GetNumberOfContinuousStates`: [`Model::NX`].
    ContinuousStates,
    /// `fmi3GetNumberOfEventIndicators`: [`Model::NZ`].
    EventIndicators,
}

/// `fmi3GetNumberOfContinuousStates` and `fmi3GetNumberOfEventIndicators`
/// (model exchange, in any state but `Fatal`, as the Reference FMUs'
/// masks have them).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_number<M: Model>(c: Handle<'_, M>, which: Count, n: *mut usize) -> Fmi3Status {
    let (f, value) = match which {
        Count::ContinuousStates => ("fmi3GetNumberOfContinuousStates", M::NX),
        Count::EventIndicators => ("fmi3GetNumberOfEventIndicators", M::NZ),
    };
    // SAFETY: a non-NULL `n` is writable by contract.
    let body = |_: &mut Component<M>| unsafe { put(n, value, f) }.map(|()| Status::Ok);
    guarded(c, Call::GetNumber, f, format_args!(""), body)
}

/// A function this FMU does not provide, refused in every state but
/// `Fatal` with `why` (after the function's name), the instance unchanged.
pub fn refused<M: Model>(c: Handle<'_, M>, function: &'static str, why: &str) -> Fmi3Status {
    let body = |_: &mut Component<M>| Err(FmuError::refused(format!("{function}: {why}")));
    // The legality of fmi3SetDebugLogging: every state but Fatal.
    guarded(c, Call::SetDebugLogging, function, format_args!(""), body)
}

/// The getters and setters of a variable type no model of this layer has
/// (`Float32`, `Int8` ... `UInt64` but `Int32`, `Binary`), named
/// `function` for type `type_name`: nothing to do for no value reference
/// and as many values (`n_values`), otherwise refused, naming the first
/// value reference and what it is, or the numbers that differ.
///
/// # Safety
/// A non-NULL `vr` holds `nvr` value references.
pub unsafe fn absent_type<M: Model>(
    c: Handle<'_, M>,
    function: &'static str,
    type_name: &'static str,
    setter: bool,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    n_values: usize,
) -> Fmi3Status {
    let body = |_: &mut Component<M>| {
        check_values(function, nvr, n_values)?;
        // SAFETY: `vr` holds nvr elements by contract.
        let vrs = unsafe { slice(vr, nvr, format_args!("{function}: vr")) }?;
        let Some(&v) = vrs.first() else {
            return Ok(Status::Ok);
        };
        let var = M::access(v)
            .ok_or_else(|| FmuError::refused(format!("{function}: unknown value reference {v}")))?;
        Err(FmuError::refused(format!(
            "{function}: value reference {v} ({}) is a {}, and this FMU has no {type_name} variables",
            var.name,
            Fmi3::type_name(var.scalar_type)
        )))
    };
    let call = if setter { Call::Set } else { Call::Get };
    guarded(c, call, function, format_args!("nvr = {nvr}"), body)
}

//! The FMI 2.0 functions common to both interfaces, and those of
//! co-simulation, over any [`Model`], written once:
//! each takes the instance as a [`Handle`] and the other C arguments, runs
//! through [`guarded`] and converts values. The exported `extern "C"`
//! symbols (crate root `exports`) bind these to one model.
//!
//! # Safety
//! The functions that take pointers other than the instance are `unsafe`
//! with the contract of the FMI function they implement: every pointer is
//! NULL or valid for the number of elements the standard gives (`nvr`
//! values, a NUL-terminated string, one output value). The instance's own
//! contract is [`Handle::from_raw`]'s.

use std::ffi::CString;
use std::panic::{catch_unwind, AssertUnwindSafe};

use auv_core::fmt::Num;

use super::cabi::{put, slice, slice_mut, string};
use super::component::{guarded, Component, Handle};
use super::error::FmuError;
use super::logger::{Category, Logger};
use super::machine::{Call, Interface};
use super::model::{Model, StepOutcome, Warnings};
use super::types::*;
use super::variable::{Causality, Scalar, ScalarType, Value, Variability};

fn ok(r: Result<(), FmuError>) -> Result<Status, FmuError> {
    r.map(|()| Status::Ok)
}

/// Logs each of `warnings` in `logStatusWarning`: `fmi2Warning` if there
/// are any, whether or not the category is on; `fmi2OK` otherwise.
pub fn warn<M: Model>(comp: &Component<M>, warnings: &Warnings) -> Status {
    for message in warnings {
        comp.logger
            .log(&comp.name, Category::Warning, Status::Warning, message);
    }
    if warnings.is_empty() {
        Status::Ok
    } else {
        Status::Warning
    }
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_debug_logging<M: Model>(
    c: Handle<'_, M>,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { set_debug_logging_as(c, "fmi2SetDebugLogging", logging_on, n, categories) }
}

/// [`set_debug_logging`] as `f` (FMI 3.0's name of the function).
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_debug_logging_as<M: Model>(
    c: Handle<'_, M>,
    f: &'static str,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    let args = format_args!("loggingOn = {logging_on}, n = {n}");
    let body = |comp: &mut Component<M>| {
        // SAFETY: `categories` holds n strings by contract.
        let ptrs = unsafe { slice(categories, n, format_args!("{f}: categories")) }?;
        let mut names = Vec::with_capacity(n);
        for &p in ptrs {
            // SAFETY: each is a NUL-terminated string by contract.
            names.push(unsafe { string(p, format_args!("{f}: a category")) }?);
        }
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        let set = comp.logger.set_debug_logging(logging_on != 0, &names);
        ok(set.map_err(|e| e.context(f)))
    };
    guarded(c, Call::SetDebugLogging, f, args, body)
}

/// Refuses an instance name that is empty or white space only: both
/// standards require of `instanceName` at least one other character (it
/// names the instance in its messages).
pub(crate) fn nonblank_name(name: String, function: &str) -> Result<String, FmuError> {
    if name.trim().is_empty() {
        return Err(FmuError::refused(format!(
            "{function}: instanceName {name:?} refused: it must hold a character other than white space"
        )));
    }
    Ok(name)
}

/// `fmi2Instantiate`: NULL, with a logged reason where a logger was given,
/// for a wrong GUID, an interface this model does not have, a NULL or
/// blank name, or a NULL GUID or callback structure.
///
/// # Safety
/// Non-NULL strings are NUL-terminated; a non-NULL `functions` points to a
/// valid `fmi2CallbackFunctions` whose logger and environment stay valid
/// until `fmi2FreeInstance`.
pub unsafe fn instantiate<M: Model>(
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    guid: Fmi2String,
    functions: *const CallbackFunctions,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let made = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: a non-NULL `functions` is valid by contract.
        let cb = unsafe { functions.as_ref() }?;
        // SAFETY: the logger and environment stay valid by contract.
        let logger = unsafe { Logger::new(cb.logger, cb.component_environment, logging_on != 0) };
        // SAFETY: NUL-terminated by contract.
        let name = unsafe { string(instance_name, "fmi2Instantiate: instanceName") };
        // SAFETY: NUL-terminated by contract.
        let guid = unsafe { string(guid, "fmi2Instantiate: fmuGUID") };
        let interface = match fmu_type {
            FMI2_MODEL_EXCHANGE => Ok(Interface::ModelExchange),
            FMI2_COSIMULATION => Ok(Interface::CoSimulation),
            _ => Err(FmuError::refused(format!(
                "fmi2Instantiate: fmuType = {fmu_type} is neither fmi2ModelExchange ({FMI2_MODEL_EXCHANGE}) nor fmi2CoSimulation ({FMI2_COSIMULATION})"
            ))),
        };
        let request = Request {
            function: "fmi2Instantiate",
            name,
            token: guid,
            token_name: "GUID",
            interface,
            exchange_refused: "fmuType = fmi2ModelExchange refused: ",
        };
        Some(new_instance::<M>(logger, request))
    }));
    made.ok().flatten().unwrap_or(std::ptr::null_mut())
}

/// What an instantiation function of either standard was asked, read from
/// the host's arguments (each `Err` the reason it cannot be read).
pub(crate) struct Request<'a> {
    /// The function, for messages.
    pub function: &'a str,
    /// `instanceName`.
    pub name: Result<String, FmuError>,
    /// The model description's `guid` (FMI 2.0) or `instantiationToken`
    /// (FMI 3.0) the host passed.
    pub token: Result<String, FmuError>,
    /// What the standard calls the token, for messages.
    pub token_name: &'a str,
    /// The interface asked for, or why it is refused.
    pub interface: Result<Interface, FmuError>,
    /// Said before "this FMU provides co-simulation only" when model
    /// exchange is asked of an FMU without it.
    pub exchange_refused: &'a str,
}

/// The instance `request` asks for, checked in this order: a non-blank
/// name, a token, an interface the model has, the model's token; or NULL,
/// the first reason logged through `logger` (both standards' instantiation
/// functions).
pub(crate) fn new_instance<M: Model>(logger: Logger, request: Request<'_>) -> Fmi2Component {
    let Request {
        function,
        name,
        token,
        token_name,
        interface,
        exchange_refused,
    } = request;
    let shown = name.clone().unwrap_or_default();
    let checked = name
        .and_then(|name| nonblank_name(name, function))
        .and_then(|name| {
            let token = token?;
            let interface = interface?;
            if interface == Interface::ModelExchange && !M::MODEL_EXCHANGE {
                return Err(FmuError::refused(format!(
                    "{function}: {exchange_refused}this FMU provides co-simulation only (its model description has no <ModelExchange>)"
                )));
            }
            if token != M::GUID {
                return Err(FmuError::refused(format!(
                    "{function}: wrong {token_name} {token:?}; this FMU has {} (modelDescription.xml from another version?)",
                    M::GUID
                )));
            }
            Ok((name, interface))
        });
    match checked {
        Ok((name, interface)) => Component::<M>::new(name, logger, interface).into_raw(),
        Err(e) => {
            logger.error(&shown, &e);
            std::ptr::null_mut()
        }
    }
}

/// `fmi2FreeInstance`: frees the instance and its FMU states; NULL is
/// ignored.
///
/// # Safety
/// As for [`Component::free`].
pub unsafe fn free_instance<M: Model>(c: Fmi2Component) {
    // SAFETY: forwarded contract.
    let _ = catch_unwind(|| unsafe { Component::<M>::free(c) });
}

/// `fmi2SetupExperiment`: the tolerance is ignored (fixed steps).
pub fn setup_experiment<M: Model>(
    c: Handle<'_, M>,
    tolerance_defined: Fmi2Boolean,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi2Boolean,
    stop_time: f64,
) -> Fmi2Status {
    let f = "fmi2SetupExperiment";
    let args = format_args!(
        "toleranceDefined = {tolerance_defined}, tolerance = {}, startTime = {}, \
         stopTimeDefined = {stop_time_defined}, stopTime = {}",
        Num(tolerance),
        Num(start_time),
        Num(stop_time)
    );
    let stop = (stop_time_defined != 0).then_some(stop_time);
    let body = |comp: &mut Component<M>| ok(comp.model.setup_experiment(start_time, stop));
    guarded(c, Call::SetupExperiment, f, args, body)
}

/// `fmi2EnterInitializationMode`, `fmi2ExitInitializationMode`,
/// `fmi2Terminate` and `fmi2Reset`: the calls without arguments.
/// `fmi2ExitInitializationMode` returns `fmi2Warning` when the model
/// reports [`Warnings`].
pub fn plain_call<M: Model>(c: Handle<'_, M>, call: Call) -> Fmi2Status {
    plain_call_as(c, call, call.name())
}

/// [`plain_call`] as `f` (FMI 3.0's name of the function).
pub fn plain_call_as<M: Model>(c: Handle<'_, M>, call: Call, f: &'static str) -> Fmi2Status {
    let body = |comp: &mut Component<M>| match call {
        Call::EnterInitializationMode => ok(comp.model.enter_initialization_mode()),
        Call::ExitInitializationMode => {
            let warnings = comp.model.exit_initialization_mode()?;
            Ok(warn(comp, &warnings))
        }
        Call::Terminate => ok(comp.model.terminate()),
        Call::Reset => {
            comp.model = M::new();
            Ok(Status::Ok)
        }
        _ => Err(FmuError::fatal(format!("{f}: not a plain call"))),
    };
    guarded(c, call, f, format_args!(""), body)
}

/// Checks that `vr` names a variable reached by `T`'s function.
fn variable<M: Model, T: Scalar>(vr: u32, function: &str) -> Result<super::Access, FmuError> {
    variable_of::<M>(vr, function, T::TYPE)
}

/// Checks that `vr` names a variable of type `ty`, reached by `function`.
fn variable_of<M: Model>(
    vr: u32,
    function: &str,
    ty: ScalarType,
) -> Result<super::Access, FmuError> {
    let var = M::access(vr).ok_or_else(|| {
        if M::TIME_VALUE_REFERENCE == Some(vr) && function.starts_with("fmi3") {
            FmuError::refused(format!(
                "{function}: value reference {vr} is the independent variable time, \
                 which fmi3GetFloat64 reads and nothing sets"
            ))
        } else {
            FmuError::refused(format!("{function}: unknown value reference {vr}"))
        }
    })?;
    if var.scalar_type != ty {
        // The types as the standard of `function` names them.
        let name = |t: ScalarType| {
            if function.starts_with("fmi3") {
                crate::fmi3::variable::type_name(t)
            } else {
                t.name()
            }
        };
        return Err(FmuError::refused(format!(
            "{function}: value reference {vr} ({}) is a {}, not a {}",
            var.name,
            name(var.scalar_type),
            name(ty)
        )));
    }
    Ok(var)
}

/// Refuses to set `var` in the instance's state: outputs and locals never,
/// fixed parameters not after initialization, and in continuous-time mode
/// only continuous inputs.
fn settable<M: Model>(
    comp: &Component<M>,
    var: &super::Access,
    function: &str,
) -> Result<(), FmuError> {
    let settable = match (var.causality, var.variability) {
        (Causality::Output, _) => Err("is an output and cannot be set"),
        (Causality::Local, _) => Err("is computed by the FMU and cannot be set"),
        (Causality::Input, Variability::Continuous) => Ok(()),
        _ if comp.state == super::ModelState::ContinuousTimeMode => Err(
            "is not a continuous-time input; in continuous-time mode only those \
             can be set (tunable parameters change in event mode)",
        ),
        (Causality::Input, _) | (Causality::Parameter, Variability::Tunable) => Ok(()),
        (Causality::Parameter, _) if comp.state.running() => {
            Err("is a fixed parameter and cannot be set after initialization")
        }
        (Causality::Parameter, _) => Ok(()),
    };
    settable.map_err(|why| FmuError::refused(format!("{function}: {} {why}", var.name)))
}

/// `fmi2GetReal`, `fmi2GetInteger`, `fmi2GetBoolean`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get<M: Model, T: Scalar>(
    c: Handle<'_, M>,
    function: &'static str,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut T,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { get_n(c, function, vr, nvr, value, nvr, None) }
}

/// Refuses a number of values other than the number of value references
/// (FMI 3.0's `nValues`: every variable of these models is a scalar).
pub(crate) fn check_values(function: &str, nvr: usize, n_values: usize) -> Result<(), FmuError> {
    if n_values == nvr {
        return Ok(());
    }
    Err(FmuError::refused(format!(
        "{function}: nValues = {n_values} differs from nValueReferences = {nvr} \
         (every variable of this FMU is a scalar)"
    )))
}

/// [`get`] with FMI 3.0's `nValues`, which must equal `nvr`, and FMI
/// 3.0's independent variable: `time_vr`, if any, reads
/// [`Model::last_successful_time`] (s).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_n<M: Model, T: Scalar>(
    c: Handle<'_, M>,
    function: &'static str,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    n_values: usize,
    time_vr: Option<u32>,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        check_values(function, nvr, n_values)?;
        // SAFETY: `vr` and `value` hold nvr elements by contract.
        let vrs = unsafe { slice(vr, nvr, format_args!("{function}: vr")) }?;
        // SAFETY: as above; `value` is writable and not aliased.
        let out = unsafe { slice_mut(value, nvr, format_args!("{function}: value")) }?;
        let is_time = |v: u32| time_vr == Some(v);
        for &v in vrs.iter().filter(|&&v| !is_time(v)) {
            variable::<M, T>(v, function)?;
        }
        for (o, &v) in out.iter_mut().zip(vrs) {
            let got = if is_time(v) {
                Value::Real(comp.model.last_successful_time())
            } else {
                comp.model.get(v).map_err(|e| e.context(function))?
            };
            *o = T::from_value(got).ok_or_else(|| {
                FmuError::fatal(format!("{function}: value reference {v} holds {got:?}"))
            })?;
        }
        Ok(Status::Ok)
    };
    // Of the getters only fmi2GetReal may discard (`Call::may_discard`).
    let call = match T::TYPE {
        ScalarType::Real => Call::GetReal,
        _ => Call::Get,
    };
    guarded(c, call, function, format_args!("nvr = {nvr}"), body)
}

/// `fmi2SetReal`, `fmi2SetInteger`, `fmi2SetBoolean`: all values are set
/// or none; outputs are refused, and fixed parameters after
/// initialization.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set<M: Model, T: Scalar>(
    c: Handle<'_, M>,
    function: &'static str,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const T,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { set_n(c, function, vr, nvr, value, nvr) }
}

/// [`set`] with FMI 3.0's `nValues`, which must equal `nvr`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_n<M: Model, T: Scalar>(
    c: Handle<'_, M>,
    function: &'static str,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const T,
    n_values: usize,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        check_values(function, nvr, n_values)?;
        // SAFETY: `vr` and `value` hold nvr elements by contract.
        let vrs = unsafe { slice(vr, nvr, format_args!("{function}: vr")) }?;
        // SAFETY: as above.
        let vals = unsafe { slice(value, nvr, format_args!("{function}: value")) }?;
        let mut changes = Vec::with_capacity(nvr);
        for (&v, &x) in vrs.iter().zip(vals) {
            let var = variable::<M, T>(v, function)?;
            settable(comp, &var, function)?;
            let x = x.to_value(v).map_err(|e| e.context(function))?;
            changes.push((v, x));
        }
        let state = comp.state;
        ok(comp
            .model
            .set(state, &changes)
            .map_err(|e| e.context(function)))
    };
    guarded(c, Call::Set, function, format_args!("nvr = {nvr}"), body)
}

/// `fmi2GetString`: the strings stay valid until the next `fmi2GetString`
/// on the instance, or until it is freed (the instance owns them).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_string<M: Model>(
    c: Handle<'_, M>,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { get_string_n(c, "fmi2GetString", vr, nvr, value, nvr) }
}

/// [`get_string`] as `function`, with FMI 3.0's `nValues`, which must
/// equal `nvr`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_string_n<M: Model>(
    c: Handle<'_, M>,
    function: &'static str,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2String,
    n_values: usize,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        check_values(function, nvr, n_values)?;
        // SAFETY: `vr` and `value` hold nvr elements by contract.
        let vrs = unsafe { slice(vr, nvr, format_args!("{function}: vr")) }?;
        // SAFETY: as above; `value` is writable and not aliased.
        let out = unsafe { slice_mut(value, nvr, format_args!("{function}: value")) }?;
        for &v in vrs {
            variable_of::<M>(v, function, ScalarType::String)?;
        }
        let mut strings = Vec::with_capacity(nvr);
        for &v in vrs {
            let text = comp.model.get_string(v).map_err(|e| e.context(function))?;
            let text = CString::new(text).map_err(|_| {
                FmuError::fatal(format!("{function}: value reference {v} holds a NUL byte"))
            })?;
            strings.push(text);
        }
        comp.strings = strings;
        for (o, text) in out.iter_mut().zip(&comp.strings) {
            *o = text.as_ptr();
        }
        Ok(Status::Ok)
    };
    guarded(c, Call::Get, function, format_args!("nvr = {nvr}"), body)
}

/// `fmi2SetString`: all values are set or none, under the rules of
/// [`set`]; a NULL string is refused.
///
/// # Safety
/// See the module documentation; each non-NULL string is NUL-terminated.
pub unsafe fn set_string<M: Model>(
    c: Handle<'_, M>,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { set_string_n(c, "fmi2SetString", vr, nvr, value, nvr) }
}

/// [`set_string`] as `function`, with FMI 3.0's `nValues`, which must
/// equal `nvr`.
///
/// # Safety
/// See the module documentation; each non-NULL string is NUL-terminated.
pub unsafe fn set_string_n<M: Model>(
    c: Handle<'_, M>,
    function: &'static str,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2String,
    n_values: usize,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        check_values(function, nvr, n_values)?;
        // SAFETY: `vr` and `value` hold nvr elements by contract.
        let vrs = unsafe { slice(vr, nvr, format_args!("{function}: vr")) }?;
        // SAFETY: as above.
        let vals = unsafe { slice(value, nvr, format_args!("{function}: value")) }?;
        let mut changes = Vec::with_capacity(nvr);
        for (&v, &p) in vrs.iter().zip(vals) {
            let var = variable_of::<M>(v, function, ScalarType::String)?;
            settable(comp, &var, function)?;
            // SAFETY: NULL or NUL-terminated by contract.
            let text = unsafe { string(p, format_args!("{function}: the value of {}", var.name)) }?;
            changes.push((v, text));
        }
        if changes.is_empty() {
            // A request of no variables changes nothing in any state; it
            // never reaches the model, which may refuse any change of its
            // strings after initialization.
            return Ok(Status::Ok);
        }
        let state = comp.state;
        ok(comp
            .model
            .set_strings(state, &changes)
            .map_err(|e| e.context(function)))
    };
    guarded(c, Call::Set, function, format_args!("nvr = {nvr}"), body)
}

/// A function of the standard this layer does not implement: the guard
/// refuses it, after the state check of `call`, with the reason the
/// model's [`Capabilities`](super::Capabilities) give, and no model can
/// declare it ([`Capabilities::check`](super::Capabilities::check)).
pub fn not_provided<M: Model>(c: Handle<'_, M>, call: Call) -> Fmi2Status {
    let function = call.name();
    let body = |_: &mut Component<M>| {
        Err(FmuError::fatal(format!(
            "{function}: not implemented, although the capabilities provide it"
        )))
    };
    guarded(c, call, function, format_args!(""), body)
}

/// `fmi2DoStep`: `fmi2Warning` when the model reports one, whether or not
/// `logStatusWarning` is on.
pub fn do_step<M: Model>(
    c: Handle<'_, M>,
    t: f64,
    h: f64,
    no_set_fmu_state_prior: Fmi2Boolean,
) -> Fmi2Status {
    let f = "fmi2DoStep";
    let args = format_args!(
        "currentCommunicationPoint = {}, communicationStepSize = {}, \
         noSetFMUStatePriorToCurrentPoint = {no_set_fmu_state_prior}",
        Num(t),
        Num(h)
    );
    let body = |comp: &mut Component<M>| match comp.model.do_step(t, h) {
        Ok(StepOutcome::Completed) => Ok(Status::Ok),
        Ok(StepOutcome::Warning(message)) => Ok(warn(comp, &vec![message])),
        Err(e) => Err(e.context(f)),
    };
    guarded(c, Call::DoStep, f, args, body)
}

/// `fmi2CancelStep`: steps are never asynchronous, so the call is illegal
/// in every state.
pub fn cancel_step<M: Model>(c: Handle<'_, M>) -> Fmi2Status {
    let body = |_: &mut Component<M>| Ok(Status::Ok);
    guarded(
        c,
        Call::CancelStep,
        "fmi2CancelStep",
        format_args!(""),
        body,
    )
}

/// What a status inquiry answers.
pub enum StatusValue {
    /// `fmi2GetStatus(fmi2DoStepStatus)`: always `fmi2OK`.
    Status(*mut Fmi2Status),
    /// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
    Real(*mut f64),
    /// `fmi2GetIntegerStatus`: nothing defined.
    Integer,
    /// `fmi2GetBooleanStatus`: `fmi2Terminated`, always false.
    Boolean(*mut Fmi2Boolean),
    /// `fmi2GetStringStatus`: nothing pending.
    String,
}

/// `fmi2GetStatus` and its typed variants: a kind this FMU does not answer
/// returns `fmi2Discard` with a logged reason.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_status<M: Model>(
    c: Handle<'_, M>,
    function: &'static str,
    kind: Fmi2StatusKind,
    value: StatusValue,
) -> Fmi2Status {
    let body = |comp: &mut Component<M>| {
        let answered = match (kind, value) {
            // SAFETY: the output pointer is NULL or writable by contract.
            (FMI2_DO_STEP_STATUS, StatusValue::Status(p)) => unsafe {
                put(p, Status::Ok.code(), function)
            },
            // SAFETY: the output pointer is NULL or writable by contract.
            (FMI2_LAST_SUCCESSFUL_TIME, StatusValue::Real(p)) => unsafe {
                put(p, comp.model.last_successful_time(), function)
            },
            // SAFETY: the output pointer is NULL or writable by contract.
            (FMI2_TERMINATED, StatusValue::Boolean(p)) => unsafe { put(p, FMI2_FALSE, function) },
            _ => {
                let why = format!("{function}: status kind {kind} is not available from this FMU");
                let name = &comp.name;
                comp.logger
                    .log(name, Category::Discard, Status::Discard, &why);
                return Ok(Status::Discard);
            }
        };
        answered.map(|()| Status::Ok)
    };
    guarded(
        c,
        Call::GetStatus,
        function,
        format_args!("s = {kind}"),
        body,
    )
}

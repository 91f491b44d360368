//! The functions both standards share, over any [`Model`], written once and
//! each told the name of the function it implements (`fmi2SetReal`,
//! `fmi3SetFloat64`, ...): each takes the instance as a [`Handle`] and the
//! other C arguments, runs through [`guarded`] and converts values. What a
//! standard says differently of them (how it names a variable type, what
//! it reads at a value reference no variable has) it says through
//! [`Standard`]; what only one standard has (FMI 3.0's `nValues`, its time
//! variable) its own module adds around the bodies ([`read`], [`write()`],
//! [`read_strings`], [`write_strings`]).
//!
//! # Safety
//! The functions that take pointers other than the instance are `unsafe`
//! with the contract of the FMI function they implement: every pointer is
//! NULL or valid for the number of elements the standard gives (`nvr`
//! values, a NUL-terminated string, one output value). The instance's own
//! contract is [`Handle::from_raw`]'s.

use std::ffi::{c_int, CString};
use std::panic::catch_unwind;

use super::cabi::{slice, slice_mut, string};
use super::component::{guarded, Component, Handle};
use super::error::FmuError;
use super::logger::{Category, Logger};
use super::machine::{Call, Interface, ModelState};
use super::model::{Model, Warnings};
use super::types::{Instance, Status, StatusCode, Text, ValueReference};
use super::variable::{Access, Causality, Scalar, ScalarType, Value, Variability};

/// What the shared getters and setters ask of the standard whose function
/// they run as.
pub trait Standard {
    /// How the standard names variable type `t` in its messages.
    fn type_name(t: ScalarType) -> &'static str;

    /// The refusal of value reference `vr`, which names no variable of
    /// `M`, by `function`.
    fn unknown<M: Model>(function: &str, vr: u32) -> FmuError {
        FmuError::refused(format!("{function}: unknown value reference {vr}"))
    }

    /// Whether a getter of type `ty` reads `vr` as the independent variable
    /// (the model's last successful time, s) instead of the model's table.
    fn reads_time<M: Model>(_vr: u32, _ty: ScalarType) -> bool {
        false
    }
}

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

/// `fmi2SetDebugLogging` and `fmi3SetDebugLogging` (named `f`).
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_debug_logging<M: Model>(
    c: Handle<'_, M>,
    f: &'static str,
    logging_on: c_int,
    n: usize,
    categories: *const Text,
) -> StatusCode {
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

/// What an instantiation function of either standard was asked, read from
/// the host's arguments (each `Err` the reason it cannot be read).
pub struct Request<'a> {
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
pub fn new_instance<M: Model>(logger: Logger, request: Request<'_>) -> Instance {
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

/// `fmi2FreeInstance` and `fmi3FreeInstance`: frees the instance and its FMU states; NULL is
/// ignored.
///
/// # Safety
/// As for [`Component::free`].
pub unsafe fn free_instance<M: Model>(c: Instance) {
    // SAFETY: forwarded contract.
    let _ = catch_unwind(|| unsafe { Component::<M>::free(c) });
}

/// Entering and leaving initialization mode, terminating and resetting
/// (named `f`): the calls without arguments.
/// Leaving initialization mode returns a warning when the model
/// reports [`Warnings`].
pub fn plain_call<M: Model>(c: Handle<'_, M>, call: Call, f: &'static str) -> StatusCode {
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

/// Checks that `vr` names a variable of type `ty`, reached by `function`
/// of standard `S`.
fn variable<M: Model, S: Standard>(
    vr: u32,
    function: &str,
    ty: ScalarType,
) -> Result<Access, FmuError> {
    let var = M::access(vr).ok_or_else(|| S::unknown::<M>(function, vr))?;
    if var.scalar_type != ty {
        return Err(FmuError::refused(format!(
            "{function}: value reference {vr} ({}) is a {}, not a {}",
            var.name,
            S::type_name(var.scalar_type),
            S::type_name(ty)
        )));
    }
    Ok(var)
}

/// Refuses to set `var` in the instance's state: outputs and locals never,
/// fixed parameters not after initialization, and in continuous-time mode
/// only continuous inputs.
fn settable<M: Model>(comp: &Component<M>, var: &Access, function: &str) -> Result<(), FmuError> {
    let settable = match (var.causality, var.variability) {
        (Causality::Output, _) => Err("is an output and cannot be set"),
        (Causality::Local, _) => Err("is computed by the FMU and cannot be set"),
        (Causality::Input, Variability::Continuous) => Ok(()),
        _ if comp.state == ModelState::ContinuousTimeMode => Err(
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

/// The body of a getter of `T` named `function` of standard `S`, run
/// inside the guard: checks every value reference, then writes the values.
///
/// # Safety
/// See the module documentation.
pub unsafe fn read<M: Model, T: Scalar, S: Standard>(
    comp: &mut Component<M>,
    function: &str,
    vr: *const ValueReference,
    nvr: usize,
    value: *mut T,
) -> Result<Status, FmuError> {
    // SAFETY: `vr` and `value` hold nvr elements by contract.
    let vrs = unsafe { slice(vr, nvr, format_args!("{function}: vr")) }?;
    // SAFETY: as above; `value` is writable and not aliased.
    let out = unsafe { slice_mut(value, nvr, format_args!("{function}: value")) }?;
    let is_time = |v: u32| S::reads_time::<M>(v, T::TYPE);
    for &v in vrs.iter().filter(|&&v| !is_time(v)) {
        variable::<M, S>(v, function, T::TYPE)?;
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
}

/// The [`Call`] whose legality a getter of `T` has: of the getters only
/// the one of reals may discard (`Call::may_discard`).
pub fn get_call<T: Scalar>() -> Call {
    match T::TYPE {
        ScalarType::Real => Call::GetReal,
        _ => Call::Get,
    }
}

/// `fmi2GetReal`, `fmi2GetInteger`, `fmi2GetBoolean` and the getters of
/// other standards without more arguments (named `function`).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get<M: Model, T: Scalar, S: Standard>(
    c: Handle<'_, M>,
    function: &'static str,
    vr: *const ValueReference,
    nvr: usize,
    value: *mut T,
) -> StatusCode {
    // SAFETY: forwarded contract.
    let body = |comp: &mut Component<M>| unsafe { read::<M, T, S>(comp, function, vr, nvr, value) };
    guarded(
        c,
        get_call::<T>(),
        function,
        format_args!("nvr = {nvr}"),
        body,
    )
}

/// The body of a setter of `T` named `function` of standard `S`, run
/// inside the guard: all values are set or none; outputs are refused, and
/// fixed parameters after initialization.
///
/// # Safety
/// See the module documentation.
pub unsafe fn write<M: Model, T: Scalar, S: Standard>(
    comp: &mut Component<M>,
    function: &str,
    vr: *const ValueReference,
    nvr: usize,
    value: *const T,
) -> Result<Status, FmuError> {
    // SAFETY: `vr` and `value` hold nvr elements by contract.
    let vrs = unsafe { slice(vr, nvr, format_args!("{function}: vr")) }?;
    // SAFETY: as above.
    let vals = unsafe { slice(value, nvr, format_args!("{function}: value")) }?;
    let mut changes = Vec::with_capacity(nvr);
    for (&v, &x) in vrs.iter().zip(vals) {
        let var = variable::<M, S>(v, function, T::TYPE)?;
        settable(comp, &var, function)?;
        let x = x.to_value(v).map_err(|e| e.context(function))?;
        changes.push((v, x));
    }
    let state = comp.state;
    ok(comp
        .model
        .set(state, &changes)
        .map_err(|e| e.context(function)))
}

/// `fmi2SetReal`, `fmi2SetInteger`, `fmi2SetBoolean` and the setters of
/// other standards without more arguments (named `function`), as
/// [`write()`].
///
/// # Safety
/// See the module documentation.
pub unsafe fn set<M: Model, T: Scalar, S: Standard>(
    c: Handle<'_, M>,
    function: &'static str,
    vr: *const ValueReference,
    nvr: usize,
    value: *const T,
) -> StatusCode {
    // SAFETY: forwarded contract.
    let body =
        |comp: &mut Component<M>| unsafe { write::<M, T, S>(comp, function, vr, nvr, value) };
    guarded(c, Call::Set, function, format_args!("nvr = {nvr}"), body)
}

/// The body of a string getter named `function` of standard `S`, run
/// inside the guard: the strings stay valid until the next string getter
/// on the instance, or until it is freed (the instance owns them).
///
/// # Safety
/// See the module documentation.
pub unsafe fn read_strings<M: Model, S: Standard>(
    comp: &mut Component<M>,
    function: &str,
    vr: *const ValueReference,
    nvr: usize,
    value: *mut Text,
) -> Result<Status, FmuError> {
    // SAFETY: `vr` and `value` hold nvr elements by contract.
    let vrs = unsafe { slice(vr, nvr, format_args!("{function}: vr")) }?;
    // SAFETY: as above; `value` is writable and not aliased.
    let out = unsafe { slice_mut(value, nvr, format_args!("{function}: value")) }?;
    for &v in vrs {
        variable::<M, S>(v, function, ScalarType::String)?;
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
}

/// `fmi2GetString` and the string getters of other standards without more
/// arguments (named `function`), as [`read_strings`].
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_string<M: Model, S: Standard>(
    c: Handle<'_, M>,
    function: &'static str,
    vr: *const ValueReference,
    nvr: usize,
    value: *mut Text,
) -> StatusCode {
    // SAFETY: forwarded contract.
    let body =
        |comp: &mut Component<M>| unsafe { read_strings::<M, S>(comp, function, vr, nvr, value) };
    guarded(c, Call::Get, function, format_args!("nvr = {nvr}"), body)
}

/// The body of a string setter named `function` of standard `S`, run
/// inside the guard: all values are set or none, under the rules of
/// [`write()`]; a NULL string is refused.
///
/// # Safety
/// See the module documentation; each non-NULL string is NUL-terminated.
pub unsafe fn write_strings<M: Model, S: Standard>(
    comp: &mut Component<M>,
    function: &str,
    vr: *const ValueReference,
    nvr: usize,
    value: *const Text,
) -> Result<Status, FmuError> {
    // SAFETY: `vr` and `value` hold nvr elements by contract.
    let vrs = unsafe { slice(vr, nvr, format_args!("{function}: vr")) }?;
    // SAFETY: as above.
    let vals = unsafe { slice(value, nvr, format_args!("{function}: value")) }?;
    let mut changes = Vec::with_capacity(nvr);
    for (&v, &p) in vrs.iter().zip(vals) {
        let var = variable::<M, S>(v, function, ScalarType::String)?;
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
}

/// `fmi2SetString` and the string setters of other standards without more
/// arguments (named `function`), as [`write_strings`].
///
/// # Safety
/// See the module documentation; each non-NULL string is NUL-terminated.
pub unsafe fn set_string<M: Model, S: Standard>(
    c: Handle<'_, M>,
    function: &'static str,
    vr: *const ValueReference,
    nvr: usize,
    value: *const Text,
) -> StatusCode {
    // SAFETY: forwarded contract.
    let body =
        |comp: &mut Component<M>| unsafe { write_strings::<M, S>(comp, function, vr, nvr, value) };
    guarded(c, Call::Set, function, format_args!("nvr = {nvr}"), body)
}

//! The FMI 2.0 functions whose form is FMI 2.0's own, over any [`Model`]:
//! `fmi2Instantiate`, `fmi2SetupExperiment`, `fmi2DoStep`,
//! `fmi2CancelStep`, the status inquiries and the refusal of what the
//! layer does not implement; and [`Fmi2`], how FMI 2.0 says what the shared
//! functions of [`crate::base::api`] say (they take FMI 2.0's names from
//! the export macro).
//!
//! # Safety
//! As in [`crate::base::api`]: the functions that take pointers other than
//! the instance are `unsafe` with the contract of the FMI 2.0 function they
//! implement.

use std::panic::{catch_unwind, AssertUnwindSafe};

use auv_core::fmt::Num;

use super::types::*;
use crate::base::api::{new_instance, warn, Request, Standard};
use crate::base::cabi::{put, string};
use crate::base::component::{guarded, Component, Handle};
use crate::base::error::FmuError;
use crate::base::logger::{Category, Logger};
use crate::base::machine::{Call, Interface};
use crate::base::model::{Model, StepOutcome};
use crate::base::variable::ScalarType;

/// FMI 2.0's names of the variable types (`Real`, `Integer`, `Boolean`,
/// `String`) in the messages of the shared getters and setters.
pub struct Fmi2;

impl Standard for Fmi2 {
    fn type_name(t: ScalarType) -> &'static str {
        t.name()
    }
}

fn ok(r: Result<(), FmuError>) -> Result<Status, FmuError> {
    r.map(|()| Status::Ok)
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

/// A function of the standard this layer does not implement: the guard
/// refuses it, after the state check of `call`, with the reason the
/// model's [`Capabilities`](crate::base::capabilities::Capabilities) give, and no model can
/// declare it ([`Capabilities::check`](crate::base::capabilities::Capabilities::check)).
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

//! What an `fmi2Component` points to, and the guard every FMI function runs
//! through: the instance is looked up where the host's pointer enters (a
//! [`Handle`]), then the call logged (`logCalls`), its legality checked in
//! the current state and against the model's
//! [`Capabilities`](super::capabilities::Capabilities), the body run inside
//! `catch_unwind`, an error logged and the state moved as the error's
//! severity says. No panic crosses the C boundary.

use std::fmt;
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::error::{FmuError, Severity};
use super::logger::{Category, Logger};
use super::machine::{Call, Interface, ModelState};
use super::model::Model;
use super::store::StateStore;
use super::types::{Instance, Status, StatusCode};

const COMPONENT_MAGIC: u64 = 0x464d_4932_434f_4d50; // "FMI2COMP"

/// A saved FMU state: the state machine's state and the model's.
#[derive(Clone)]
pub struct Saved<S> {
    /// State of the state machine when saved.
    pub state: ModelState,
    /// The model's part.
    pub model: S,
}

/// One instance: its name, logger, state-machine state, model and saved
/// FMU states. `repr(C)` with the magic first, so that the check in
/// [`Component::from_raw`] reads the same offset whatever the pointer turns
/// out to be.
#[repr(C)]
pub struct Component<M: Model> {
    magic: u64,
    /// Instance name given at instantiation.
    pub name: String,
    /// The host's logger.
    pub logger: Logger,
    /// The interface it was instantiated for.
    pub interface: Interface,
    /// State of the state machine.
    pub state: ModelState,
    /// The model.
    pub model: M,
    /// FMU states made by this instance and not yet freed; freed with it.
    pub states: StateStore<Saved<M::State>>,
    /// The strings the last `fmi2GetString` returned, owned here until the
    /// next one or until the instance is freed.
    pub strings: Vec<std::ffi::CString>,
}

impl<M: Model> Component<M> {
    /// A new instance of `interface` in state `Instantiated`.
    pub fn new(name: String, logger: Logger, interface: Interface) -> Self {
        Self {
            magic: COMPONENT_MAGIC,
            name,
            logger,
            interface,
            state: ModelState::Instantiated,
            model: M::new(),
            states: StateStore::default(),
            strings: Vec::new(),
        }
    }

    /// Hands the instance to the host.
    pub fn into_raw(self) -> Instance {
        Box::into_raw(Box::new(self)) as Instance
    }

    /// The instance behind `c`, or `None` for NULL or a pointer without the
    /// magic of a live instance.
    ///
    /// # Safety
    /// `c` must be NULL or a pointer from [`Component::into_raw`] of this
    /// model that has not been freed, not used by another thread at the
    /// same time (the standard's rule for one instance).
    pub unsafe fn from_raw<'a>(c: Instance) -> Option<&'a mut Self> {
        // SAFETY: by the caller's contract a non-NULL `c` points to a live
        // `Component<M>` that nothing else reaches during the call.
        let comp = unsafe { (c as *mut Self).as_mut()? };
        (comp.magic == COMPONENT_MAGIC).then_some(comp)
    }

    /// Frees the instance behind `c` with its saved states; NULL and
    /// pointers without the magic are ignored.
    ///
    /// # Safety
    /// As for [`Component::from_raw`]; `c` is not used afterwards.
    pub unsafe fn free(c: Instance) {
        // SAFETY: forwarded contract.
        if let Some(comp) = unsafe { Self::from_raw(c) } {
            comp.magic = 0;
            // SAFETY: `c` came from Box::into_raw in `into_raw` and is live.
            drop(unsafe { Box::from_raw(c as *mut Self) });
        }
    }

    /// Refuses `call` unless it is legal in the current state.
    pub fn check(&self, call: Call, function: &str) -> Result<(), FmuError> {
        let legal = if self.logger.is_fmi3() {
            call.allowed_in_fmi3(self.interface, self.state)
        } else {
            call.allowed_in(self.interface, self.state)
        };
        if legal {
            return Ok(());
        }
        // FMI 3.0 names FMI 2.0's StepComplete step mode.
        let state = match self.state {
            ModelState::StepComplete if self.logger.is_fmi3() => "StepMode".to_owned(),
            s => format!("{s:?}"),
        };
        Err(FmuError::refused(format!(
            "{function}: Illegal call sequence (instance is in state {state} of {:?}).",
            self.interface
        )))
    }

    /// Logs a failed call and moves the state as its severity says.
    pub fn report(&mut self, e: &FmuError) {
        match e.severity {
            Severity::Refused | Severity::Discard => {}
            Severity::Error => self.state = ModelState::Error,
            Severity::Fatal => self.state = ModelState::Fatal,
        }
        self.logger.error(&self.name, e);
    }
}

/// The instance an `fmi2Component` names, looked up once where the host's
/// pointer enters: the functions of the standard take it instead of the
/// pointer, so that only the lookup relies on the host's contract.
pub struct Handle<'a, M: Model>(Option<&'a mut Component<M>>);

impl<'a, M: Model> Handle<'a, M> {
    /// The instance behind `c`; none for NULL or a pointer without the
    /// magic of a live instance (every call on it is then `fmi2Error`).
    ///
    /// # Safety
    /// As for [`Component::from_raw`], for as long as the handle lives.
    pub unsafe fn from_raw(c: Instance) -> Self {
        // SAFETY: forwarded contract.
        Self(unsafe { Component::from_raw(c) })
    }
}

/// Runs `body` on the instance of `handle` as `call` (named `function` in
/// messages, logged with `args`): see the module documentation. A successful
/// call moves the state to [`Call::next_state`]; without an instance the
/// call is `fmi2Error`.
pub fn guarded<M: Model>(
    handle: Handle<'_, M>,
    call: Call,
    function: &'static str,
    args: fmt::Arguments<'_>,
    body: impl FnOnce(&mut Component<M>) -> Result<Status, FmuError>,
) -> StatusCode {
    // The flags this layer cannot honour fail the build.
    const { M::CAPABILITIES.check() };
    let Some(comp) = handle.0 else {
        return Status::Error.code();
    };
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        if comp.logger.enabled(Category::Calls) {
            let text = format!("{function}({args})");
            comp.logger
                .log(&comp.name, Category::Calls, Status::Ok, &text);
        }
        comp.check(call, function)?;
        if let Some(e) = M::CAPABILITIES.refusal(call, function) {
            return Err(e);
        }
        let status = body(comp)?;
        if let Some(next) = call.next_state(comp.interface) {
            comp.state = next;
        }
        Ok(status)
    }));
    let e = match outcome {
        Ok(Ok(status)) => return status.code(),
        Ok(Err(e)) => e,
        Err(_) => FmuError::fatal(format!(
            "{function}: internal error (panic); the instance is unusable"
        )),
    };
    let e = e.for_call(call.may_discard(comp.interface));
    comp.report(&e);
    e.status().code()
}

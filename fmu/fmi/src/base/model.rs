//! What a model provides to the FMI layer. The layer does everything the
//! standard requires of every FMU (C types, the state machine, access
//! rules, logging, panics, saved FMU states and their byte envelope); the
//! model holds the values and the physics.

use super::capabilities::Capabilities;
use super::error::FmuError;
use super::machine::ModelState;
use super::variable::{Access, Value};

/// How a successful `fmi2DoStep` ended.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StepOutcome {
    /// `fmi2OK`.
    Completed,
    /// `fmi2Warning`, whether or not the warning category is logged; the
    /// message goes to `logStatusWarning`.
    Warning(String),
}

/// Warnings of an `fmi2ExitInitializationMode` that succeeded, such as a
/// start value that was set but is not used. Each message goes to
/// `logStatusWarning`; any makes the call return `fmi2Warning`, whether or
/// not that category is logged. Empty: `fmi2OK`.
pub type Warnings = Vec<String>;

/// What `fmi2CompletedIntegratorStep` reports.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct CompletedStep {
    /// `enterEventMode`: an event is due at this point.
    pub enter_event_mode: bool,
    /// As for [`Warnings`]: each to `logStatusWarning`, any makes the call
    /// return `fmi2Warning`.
    pub warnings: Warnings,
}

/// What `fmi2NewDiscreteStates` reports of an event iteration (model
/// exchange). The model has no discrete states, so one iteration always
/// suffices.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventInfo {
    /// `nextEventTimeDefined` and `nextEventTime`: the next time event, s.
    pub next_event_time: Option<f64>,
    /// `terminateSimulation`.
    pub terminate: bool,
}

/// A model behind the FMI layer, for co-simulation and model exchange.
pub trait Model: Sized {
    /// The model description's `guid`.
    const GUID: &'static str;
    /// The capability flags of the model description; the layer refuses the
    /// functions they leave out.
    const CAPABILITIES: Capabilities;
    /// Size in bytes of [`Model::serialize`]'s output.
    const SERIALIZED_SIZE: usize;
    /// Format version of a serialized state, written in its envelope: to
    /// be raised whenever the layout of [`Model::serialize`] changes, so
    /// that a state of another layout is refused by its version.
    const SERIAL_VERSION: u32;
    /// A saved FMU state (what `fmi2GetFMUstate` copies).
    type State: Clone;
    /// Whether the FMU provides model exchange (its model description
    /// has a `<ModelExchange>`); without it `fmi2Instantiate` refuses
    /// `fmi2ModelExchange`. Every FMU of this layer provides co-simulation.
    const MODEL_EXCHANGE: bool = true;
    /// FMI 3.0: the value reference of the independent variable `time`
    /// (its model description declares it; FMI 2.0's does not), which
    /// `fmi3GetFloat64` reads as [`Model::last_successful_time`]. None: the
    /// FMI 3.0 getters know no such value reference.
    const TIME_VALUE_REFERENCE: Option<u32> = None;
    /// Number of continuous states (model exchange, `nx`).
    const NX: usize;
    /// Number of event indicators (`numberOfEventIndicators`, `ni`).
    const NZ: usize;

    /// A new instance with every variable at its start value.
    fn new() -> Self;

    /// The variable with value reference `vr`, if any.
    fn access(vr: u32) -> Option<Access>;

    /// `fmi2SetupExperiment`: start time and optional stop time, s.
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), FmuError>;

    /// `fmi2EnterInitializationMode`.
    fn enter_initialization_mode(&mut self) -> Result<(), FmuError>;

    /// `fmi2ExitInitializationMode`: how the values fit together is
    /// checked here; an error enters the `Error` state. What is accepted
    /// but worth telling the user comes back as [`Warnings`].
    fn exit_initialization_mode(&mut self) -> Result<Warnings, FmuError>;

    /// `fmi2Terminate`.
    fn terminate(&mut self) -> Result<(), FmuError>;

    /// The value of variable `vr`, whose type the layer has checked.
    fn get(&mut self, vr: u32) -> Result<Value, FmuError>;

    /// Sets the variables `changes` all at once or not at all; the layer
    /// has checked that each exists, has the value's type and may be set in
    /// `state`.
    fn set(&mut self, state: ModelState, changes: &[(u32, Value)]) -> Result<(), FmuError>;

    /// `fmi2DoStep` from communication point `t` by `h`, s.
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, FmuError>;

    /// The value of the String variable `vr` (the layer has checked that it
    /// is one). A model without String variables keeps the default.
    fn get_string(&mut self, vr: u32) -> Result<String, FmuError> {
        Err(FmuError::fatal(format!(
            "value reference {vr}: the model has no String variables (internal error)"
        )))
    }

    /// Sets the String variables of `changes` in machine state `state`, all
    /// or none (the layer has checked that each is a String it may set).
    fn set_strings(
        &mut self,
        state: ModelState,
        changes: &[(u32, String)],
    ) -> Result<(), FmuError> {
        let _ = (state, changes);
        Err(FmuError::fatal(
            "the model has no String variables (internal error)",
        ))
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`, s.
    fn last_successful_time(&self) -> f64;

    /// A copy of everything needed to resume.
    fn save(&self) -> Self::State;

    /// Resumes from `saved`, bit for bit; on error nothing changes.
    fn restore(&mut self, saved: &Self::State) -> Result<(), FmuError>;

    /// Appends exactly [`Model::SERIALIZED_SIZE`] bytes describing `saved`.
    fn serialize(saved: &Self::State, out: &mut Vec<u8>);

    /// Reads what [`Model::serialize`] wrote, saved in `state`, checking
    /// every field as if it were set through the API; the error says which
    /// check refused it.
    fn deserialize(bytes: &[u8], state: ModelState) -> Result<Self::State, String>;

    /// `fmi2SetTime`: the independent variable, s (finite, checked).
    fn set_time(&mut self, t: f64) -> Result<(), FmuError>;

    /// `fmi2SetContinuousStates`: [`Model::NX`] finite values (checked).
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), FmuError>;

    /// `fmi2GetContinuousStates` into [`Model::NX`] values.
    fn continuous_states(&mut self, x: &mut [f64]) -> Result<(), FmuError>;

    /// `fmi2GetDerivatives` into [`Model::NX`] values, at the time and
    /// states set.
    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), FmuError>;

    /// `fmi2GetNominalsOfContinuousStates` into [`Model::NX`] values.
    fn nominals(&self, x: &mut [f64]);

    /// `fmi2GetEventIndicators` into [`Model::NZ`] values.
    fn event_indicators(&mut self, z: &mut [f64]) -> Result<(), FmuError>;

    /// `fmi2NewDiscreteStates`: one event iteration at the current time.
    fn new_discrete_states(&mut self) -> Result<EventInfo, FmuError>;

    /// `fmi2CompletedIntegratorStep` at an accepted point of the host's
    /// solver.
    fn completed_integrator_step(&mut self) -> Result<CompletedStep, FmuError>;
}

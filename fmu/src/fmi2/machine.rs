//! The FMI 2.0 co-simulation state machine (section 4.2.4 of the standard):
//! the states, and in which of them each function may be called.

/// States of an instance. `StepInProgress` and `StepCanceled` never occur:
/// `fmi2DoStep` always completes synchronously.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelState {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Ready for `fmi2DoStep`.
    StepComplete,
    /// After `fmi2Terminate`.
    Terminated,
    /// After a call failed part-way.
    Error,
    /// After a call returned `fmi2Fatal`.
    Fatal,
}

impl ModelState {
    const ALL: [Self; 6] = [
        Self::Instantiated,
        Self::InitializationMode,
        Self::StepComplete,
        Self::Terminated,
        Self::Error,
        Self::Fatal,
    ];

    const fn bit(self) -> u8 {
        1 << self as u8
    }

    /// The one-byte code of a serialized FMU state.
    pub const fn code(self) -> u8 {
        self.bit()
    }

    /// The state of a code from [`ModelState::code`].
    pub fn from_code(c: u8) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.bit() == c)
    }
}

/// The FMI functions whose legality depends on the state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    /// `fmi2SetDebugLogging`.
    SetDebugLogging,
    /// `fmi2SetupExperiment`.
    SetupExperiment,
    /// `fmi2EnterInitializationMode`.
    EnterInitializationMode,
    /// `fmi2ExitInitializationMode`.
    ExitInitializationMode,
    /// `fmi2Terminate`.
    Terminate,
    /// `fmi2Reset`.
    Reset,
    /// `fmi2GetReal`, `fmi2GetInteger`, `fmi2GetBoolean`, `fmi2GetString`.
    Get,
    /// `fmi2SetReal`, `fmi2SetInteger`, `fmi2SetBoolean`, `fmi2SetString`.
    Set,
    /// `fmi2GetFMUstate`, `fmi2SetFMUstate` and the serialization functions.
    FmuState,
    /// `fmi2FreeFMUstate`: in every state, so that no saved state leaks.
    FreeFmuState,
    /// `fmi2GetDirectionalDerivative`.
    DirectionalDerivative,
    /// `fmi2SetRealInputDerivatives`.
    SetInputDerivatives,
    /// `fmi2GetRealOutputDerivatives`.
    GetOutputDerivatives,
    /// `fmi2DoStep`.
    DoStep,
    /// `fmi2CancelStep`.
    CancelStep,
    /// `fmi2GetStatus` and its typed variants.
    GetStatus,
}

impl Call {
    /// FMI name of the call, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::Get => "fmi2Get*",
            Call::Set => "fmi2Set*",
            Call::FmuState => "fmi2*FMUstate",
            Call::FreeFmuState => "fmi2FreeFMUstate",
            Call::DirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2GetStatus",
        }
    }

    /// Whether the call is legal in `state` (FMI 2.0, section 4.2.4).
    pub fn allowed_in(self, state: ModelState) -> bool {
        use ModelState::*;
        let bits = |states: &[ModelState]| states.iter().fold(0, |m, s| m | s.bit());
        let mask = match self {
            Call::SetDebugLogging | Call::Reset | Call::FmuState => bits(&[
                Instantiated,
                InitializationMode,
                StepComplete,
                Terminated,
                Error,
            ]),
            Call::FreeFmuState => bits(&ModelState::ALL),
            Call::SetupExperiment | Call::EnterInitializationMode => bits(&[Instantiated]),
            Call::ExitInitializationMode => bits(&[InitializationMode]),
            Call::Terminate => bits(&[StepComplete]),
            Call::Get | Call::DirectionalDerivative => {
                bits(&[InitializationMode, StepComplete, Terminated, Error])
            }
            Call::Set | Call::SetInputDerivatives => {
                bits(&[Instantiated, InitializationMode, StepComplete])
            }
            Call::GetOutputDerivatives => bits(&[StepComplete, Terminated, Error]),
            Call::DoStep => bits(&[StepComplete]),
            Call::CancelStep => 0,
            Call::GetStatus => bits(&[StepComplete, Terminated]),
        };
        mask & state.bit() != 0
    }

    /// The state a successful call leads to, where it changes the state.
    pub fn next_state(self) -> Option<ModelState> {
        match self {
            Call::EnterInitializationMode => Some(ModelState::InitializationMode),
            Call::ExitInitializationMode => Some(ModelState::StepComplete),
            Call::Terminate => Some(ModelState::Terminated),
            Call::Reset => Some(ModelState::Instantiated),
            _ => None,
        }
    }
}

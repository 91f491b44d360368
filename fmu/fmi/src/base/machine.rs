//! The FMI 2.0 state machines of co-simulation (section 4.2.4 of the
//! standard) and model exchange (section 3.2.3): the states, the interface
//! an instance was made for, and in which state each function may be
//! called.

/// The interface an instance was instantiated for (`fmi2Type`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    /// `fmi2ModelExchange`.
    ModelExchange,
    /// `fmi2CoSimulation`.
    CoSimulation,
}

/// States of an instance. `StepInProgress` and `StepCanceled` never occur:
/// `fmi2DoStep` always completes synchronously.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelState {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Co-simulation: ready for `fmi2DoStep`.
    StepComplete,
    /// After `fmi2Terminate`.
    Terminated,
    /// After a call failed part-way.
    Error,
    /// After a call returned `fmi2Fatal`.
    Fatal,
    /// Model exchange: after `fmi2ExitInitializationMode` or
    /// `fmi2EnterEventMode`.
    EventMode,
    /// Model exchange: after `fmi2EnterContinuousTimeMode`, while the
    /// host's solver integrates.
    ContinuousTimeMode,
}

impl ModelState {
    const ALL: [Self; 8] = [
        Self::Instantiated,
        Self::InitializationMode,
        Self::StepComplete,
        Self::Terminated,
        Self::Error,
        Self::Fatal,
        Self::EventMode,
        Self::ContinuousTimeMode,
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

    /// Whether an instance of `interface` can be in this state.
    pub fn belongs_to(self, interface: Interface) -> bool {
        match self {
            Self::StepComplete => interface == Interface::CoSimulation,
            Self::EventMode | Self::ContinuousTimeMode => interface == Interface::ModelExchange,
            _ => true,
        }
    }

    /// Whether initialization has ended and the instance runs: values set
    /// now take effect at once, and fixed parameters can no longer change.
    pub fn running(self) -> bool {
        matches!(
            self,
            Self::StepComplete | Self::EventMode | Self::ContinuousTimeMode
        )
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
    /// `fmi2GetReal`.
    GetReal,
    /// `fmi2GetInteger`, `fmi2GetBoolean`, `fmi2GetString`.
    Get,
    /// `fmi2SetReal`, `fmi2SetInteger`, `fmi2SetBoolean`, `fmi2SetString`.
    Set,
    /// `fmi2GetFMUstate`, `fmi2SetFMUstate`.
    FmuState,
    /// `fmi2SerializedFMUstateSize`, `fmi2SerializeFMUstate`,
    /// `fmi2DeSerializeFMUstate`: in the states of [`Call::FmuState`].
    SerializeFmuState,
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
    /// `fmi2EnterEventMode`.
    EnterEventMode,
    /// `fmi2NewDiscreteStates`.
    NewDiscreteStates,
    /// `fmi2EnterContinuousTimeMode`.
    EnterContinuousTimeMode,
    /// `fmi2CompletedIntegratorStep`.
    CompletedIntegratorStep,
    /// `fmi2SetTime`.
    SetTime,
    /// `fmi2SetContinuousStates`.
    SetContinuousStates,
    /// `fmi2GetDerivatives`, `fmi2GetEventIndicators`,
    /// `fmi2GetContinuousStates`.
    GetContinuous,
    /// `fmi2GetNominalsOfContinuousStates`.
    GetNominals,
    /// FMI 3.0's `fmi3GetNumberOfContinuousStates` and
    /// `fmi3GetNumberOfEventIndicators` (model exchange): constants of the
    /// model, read in any state but `Fatal`.
    GetNumber,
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
            Call::GetReal => "fmi2GetReal",
            Call::Get => "fmi2Get*",
            Call::Set => "fmi2Set*",
            Call::FmuState => "fmi2*FMUstate",
            Call::SerializeFmuState => "fmi2*SerializeFMUstate",
            Call::FreeFmuState => "fmi2FreeFMUstate",
            Call::DirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2GetStatus",
            Call::EnterEventMode => "fmi2EnterEventMode",
            Call::NewDiscreteStates => "fmi2NewDiscreteStates",
            Call::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            Call::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            Call::SetTime => "fmi2SetTime",
            Call::SetContinuousStates => "fmi2SetContinuousStates",
            Call::GetContinuous => "fmi2GetDerivatives",
            Call::GetNominals => "fmi2GetNominalsOfContinuousStates",
            Call::GetNumber => "fmi3GetNumberOf*",
        }
    }

    /// Whether the call is part of `interface`.
    fn part_of(self, interface: Interface) -> bool {
        use Call::*;
        match self {
            SetInputDerivatives | GetOutputDerivatives | DoStep | CancelStep | GetStatus => {
                interface == Interface::CoSimulation
            }
            EnterEventMode
            | NewDiscreteStates
            | EnterContinuousTimeMode
            | CompletedIntegratorStep
            | SetTime
            | SetContinuousStates
            | GetContinuous
            | GetNominals
            | GetNumber => interface == Interface::ModelExchange,
            _ => true,
        }
    }

    /// Whether the call is legal in `state` of an instance of `interface`
    /// (FMI 2.0, sections 3.2.3 and 4.2.4). A state of the other interface
    /// never occurs, so the masks list the states of both.
    pub fn allowed_in(self, interface: Interface, state: ModelState) -> bool {
        use ModelState::*;
        if !self.part_of(interface) {
            return false;
        }
        let bits = |states: &[ModelState]| states.iter().fold(0, |m, s| m | s.bit());
        let running = [StepComplete, EventMode, ContinuousTimeMode];
        let mask = match self {
            Call::SetDebugLogging
            | Call::Reset
            | Call::FmuState
            | Call::SerializeFmuState
            | Call::GetNumber => {
                bits(&[Instantiated, InitializationMode, Terminated, Error]) | bits(&running)
            }
            Call::FreeFmuState => bits(&ModelState::ALL),
            Call::SetupExperiment | Call::EnterInitializationMode => bits(&[Instantiated]),
            Call::ExitInitializationMode => bits(&[InitializationMode]),
            Call::Terminate => bits(&running),
            Call::GetReal | Call::Get | Call::DirectionalDerivative | Call::GetContinuous => {
                bits(&[InitializationMode, Terminated, Error]) | bits(&running)
            }
            Call::GetNominals => {
                bits(&[Instantiated, InitializationMode, Terminated, Error]) | bits(&running)
            }
            Call::Set => bits(&[Instantiated, InitializationMode]) | bits(&running),
            Call::SetInputDerivatives => bits(&[Instantiated, InitializationMode, StepComplete]),
            Call::GetOutputDerivatives => bits(&[StepComplete, Terminated, Error]),
            Call::DoStep => bits(&[StepComplete]),
            Call::CancelStep => 0,
            Call::GetStatus => bits(&[StepComplete, Terminated]),
            Call::EnterEventMode | Call::SetTime => bits(&[EventMode, ContinuousTimeMode]),
            Call::NewDiscreteStates | Call::EnterContinuousTimeMode => bits(&[EventMode]),
            Call::CompletedIntegratorStep | Call::SetContinuousStates => {
                bits(&[ContinuousTimeMode])
            }
        };
        mask & state.bit() != 0
    }

    /// Whether the call is legal in `state` under FMI 3.0's machines, which
    /// the FMI 3.0 layer shares with FMI 2.0's apart from two masks (the
    /// Reference FMUs' `MASK_fmi3*`): values may be read in `Instantiated`
    /// (the start values), and the nominals are not read before
    /// initialization. `fmi3EnterEventMode` in event mode is refused by the
    /// FMI 3.0 layer itself. One mask stays FMI 2.0's on purpose: a value
    /// set in `Terminated` would have no run left to act on, and a model
    /// may rebuild its run from the values set (the AUV does), which would
    /// lose the results the host is reading; it is refused as an illegal
    /// call sequence.
    pub fn allowed_in_fmi3(self, interface: Interface, state: ModelState) -> bool {
        use ModelState::*;
        match (self, state) {
            (Call::GetReal | Call::Get, Instantiated) => true,
            (Call::GetNominals, Instantiated) => false,
            _ => self.allowed_in(interface, state),
        }
    }

    /// The state a successful call leads to in an instance of `interface`,
    /// where it changes the state.
    pub fn next_state(self, interface: Interface) -> Option<ModelState> {
        match self {
            Call::EnterInitializationMode => Some(ModelState::InitializationMode),
            Call::ExitInitializationMode => Some(match interface {
                Interface::CoSimulation => ModelState::StepComplete,
                Interface::ModelExchange => ModelState::EventMode,
            }),
            Call::Terminate => Some(ModelState::Terminated),
            Call::Reset => Some(ModelState::Instantiated),
            Call::EnterEventMode => Some(ModelState::EventMode),
            Call::EnterContinuousTimeMode => Some(ModelState::ContinuousTimeMode),
            _ => None,
        }
    }

    /// Whether the call may return `fmi2Discard` in an instance of
    /// `interface` (FMI 2.0, section 2.1.3: model exchange the setters,
    /// `fmi2SetContinuousStates`, `fmi2GetReal`, `fmi2GetDerivatives`,
    /// `fmi2GetContinuousStates` and `fmi2GetEventIndicators`;
    /// co-simulation the setters, `fmi2DoStep` and the status getters).
    pub fn may_discard(self, interface: Interface) -> bool {
        match interface {
            Interface::ModelExchange => matches!(
                self,
                Call::Set | Call::SetContinuousStates | Call::GetReal | Call::GetContinuous
            ),
            Interface::CoSimulation => {
                matches!(self, Call::Set | Call::DoStep | Call::GetStatus)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use Interface::*;
    use ModelState::*;

    const CALLS: [Call; 27] = [
        Call::SetDebugLogging,
        Call::SetupExperiment,
        Call::EnterInitializationMode,
        Call::ExitInitializationMode,
        Call::Terminate,
        Call::Reset,
        Call::GetReal,
        Call::Get,
        Call::Set,
        Call::FmuState,
        Call::SerializeFmuState,
        Call::FreeFmuState,
        Call::DirectionalDerivative,
        Call::SetInputDerivatives,
        Call::GetOutputDerivatives,
        Call::DoStep,
        Call::CancelStep,
        Call::GetStatus,
        Call::EnterEventMode,
        Call::NewDiscreteStates,
        Call::EnterContinuousTimeMode,
        Call::CompletedIntegratorStep,
        Call::SetTime,
        Call::SetContinuousStates,
        Call::GetContinuous,
        Call::GetNominals,
        Call::GetNumber,
    ];

    #[test]
    fn fmi3_reads_start_values_but_no_nominals_before_initialization() {
        for i in [ModelExchange, CoSimulation] {
            assert!(Call::GetReal.allowed_in_fmi3(i, Instantiated));
            assert!(!Call::GetReal.allowed_in(i, Instantiated));
            assert!(Call::Get.allowed_in_fmi3(i, Instantiated));
            assert!(!Call::Set.allowed_in_fmi3(i, Terminated));
        }
        assert!(Call::GetNominals.allowed_in(ModelExchange, Instantiated));
        assert!(!Call::GetNominals.allowed_in_fmi3(ModelExchange, Instantiated));
        assert!(Call::GetNominals.allowed_in_fmi3(ModelExchange, InitializationMode));
        // Everything else as FMI 2.0.
        for c in CALLS {
            for s in ModelState::ALL {
                for i in [ModelExchange, CoSimulation] {
                    let differs = matches!(
                        (c, s),
                        (Call::GetReal | Call::Get | Call::GetNominals, Instantiated)
                    );
                    if !differs {
                        assert_eq!(c.allowed_in_fmi3(i, s), c.allowed_in(i, s), "{c:?} {s:?}");
                    }
                }
            }
        }
    }

    /// Follows the calls from `Instantiated`, checking each is legal.
    fn walk(interface: Interface, calls: &[Call]) -> ModelState {
        calls.iter().fold(Instantiated, |s, &c| {
            assert!(c.allowed_in(interface, s), "{c:?} in {s:?}");
            c.next_state(interface).unwrap_or(s)
        })
    }

    #[test]
    fn model_exchange_runs_through_event_and_continuous_time_mode() {
        use Call::*;
        let s = walk(
            ModelExchange,
            &[
                SetupExperiment,
                EnterInitializationMode,
                Set,
                ExitInitializationMode,
            ],
        );
        assert_eq!(s, EventMode);
        let s = walk(
            ModelExchange,
            &[
                EnterInitializationMode,
                ExitInitializationMode,
                NewDiscreteStates,
                EnterContinuousTimeMode,
            ],
        );
        assert_eq!(s, ContinuousTimeMode);
        for c in [
            SetTime,
            SetContinuousStates,
            GetContinuous,
            CompletedIntegratorStep,
            GetReal,
            Get,
            Set,
            FmuState,
            SerializeFmuState,
        ] {
            assert!(c.allowed_in(ModelExchange, ContinuousTimeMode), "{c:?}");
        }
        assert!(!NewDiscreteStates.allowed_in(ModelExchange, ContinuousTimeMode));
        assert!(!SetContinuousStates.allowed_in(ModelExchange, EventMode));
        assert!(!CompletedIntegratorStep.allowed_in(ModelExchange, EventMode));
        assert!(!EnterContinuousTimeMode.allowed_in(ModelExchange, ContinuousTimeMode));
        assert_eq!(EnterEventMode.next_state(ModelExchange), Some(EventMode));
        assert!(EnterEventMode.allowed_in(ModelExchange, ContinuousTimeMode));
        assert!(Terminate.allowed_in(ModelExchange, EventMode));
        assert!(Terminate.allowed_in(ModelExchange, ContinuousTimeMode));
        assert!(GetNominals.allowed_in(ModelExchange, Instantiated));
        assert!(!GetContinuous.allowed_in(ModelExchange, Instantiated));
    }

    #[test]
    fn each_interface_refuses_the_other_ones_functions() {
        use Call::*;
        for s in ModelState::ALL {
            for c in [
                DoStep,
                CancelStep,
                GetStatus,
                SetInputDerivatives,
                GetOutputDerivatives,
            ] {
                assert!(!c.allowed_in(ModelExchange, s), "{c:?} in {s:?}");
            }
            for c in [
                EnterEventMode,
                NewDiscreteStates,
                EnterContinuousTimeMode,
                CompletedIntegratorStep,
                SetTime,
                SetContinuousStates,
                GetContinuous,
                GetNominals,
            ] {
                assert!(!c.allowed_in(CoSimulation, s), "{c:?} in {s:?}");
            }
        }
        assert_eq!(
            Call::ExitInitializationMode.next_state(CoSimulation),
            Some(StepComplete)
        );
    }

    #[test]
    fn nothing_but_freeing_is_legal_after_fatal_and_states_stay_in_their_interface() {
        for i in [ModelExchange, CoSimulation] {
            for c in CALLS {
                assert_eq!(c.allowed_in(i, Fatal), c == Call::FreeFmuState, "{c:?}");
                if let Some(next) = c.next_state(i).filter(|_| c.part_of(i)) {
                    assert!(next.belongs_to(i), "{c:?} leads to {next:?}");
                }
            }
        }
        for s in ModelState::ALL {
            assert_eq!(ModelState::from_code(s.code()), Some(s));
            assert!(s.belongs_to(ModelExchange) || s.belongs_to(CoSimulation));
        }
        assert!(!StepComplete.belongs_to(ModelExchange));
        assert!(!EventMode.belongs_to(CoSimulation));
        // The codes of the co-simulation states are those of earlier versions.
        assert_eq!(StepComplete.code(), 4);
        assert_eq!(Error.code(), 16);
    }

    #[test]
    fn discard_only_where_the_standard_lists_it() {
        let me: Vec<Call> = CALLS
            .into_iter()
            .filter(|c| c.may_discard(ModelExchange))
            .collect();
        let cs: Vec<Call> = CALLS
            .into_iter()
            .filter(|c| c.may_discard(CoSimulation))
            .collect();
        assert_eq!(
            me,
            [
                Call::GetReal,
                Call::Set,
                Call::SetContinuousStates,
                Call::GetContinuous
            ]
        );
        assert_eq!(cs, [Call::Set, Call::DoStep, Call::GetStatus]);
    }
}

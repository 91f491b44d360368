//! The capability flags of the model description's `<ModelExchange>` and
//! `<CoSimulation>` elements, as one value of the model
//! ([`super::model::Model::CAPABILITIES`]): the model description is written from
//! it, and the functions of the standard read it, so that what the FMU
//! declares and what it does cannot drift apart.

use super::error::FmuError;
use super::machine::Call;

/// What an FMU declares it can do (FMI 2.0, sections 3.3.1 and 4.3.1),
/// for both interfaces. The layer implements one value of some flags only;
/// [`Capabilities::check`] refuses the others when the crate is built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Capabilities {
    /// `needsExecutionTool`: the FMU needs a tool to run (this layer
    /// cannot declare it: false).
    pub needs_execution_tool: bool,
    /// `canBeInstantiatedOnlyOncePerProcess`: at most one instance per
    /// process.
    pub can_be_instantiated_only_once_per_process: bool,
    /// `canNotUseMemoryManagementFunctions`: the host's `allocateMemory` and
    /// `freeMemory` are not used (this layer never calls them: true).
    pub can_not_use_memory_management_functions: bool,
    /// `canGetAndSetFMUstate`: `fmi2GetFMUstate`, `fmi2SetFMUstate` and
    /// `fmi2FreeFMUstate` work; refused when false.
    pub can_get_and_set_fmu_state: bool,
    /// `canSerializeFMUstate`: the serialization functions work; refused
    /// when false.
    pub can_serialize_fmu_state: bool,
    /// `providesDirectionalDerivative` (this layer provides none: false).
    pub provides_directional_derivative: bool,
    /// Model exchange, `completedIntegratorStepNotNeeded`: whether the host
    /// may leave out `fmi2CompletedIntegratorStep`.
    pub completed_integrator_step_not_needed: bool,
    /// Co-simulation, `canHandleVariableCommunicationStepSize`: `fmi2DoStep`
    /// takes any step size (this layer passes every size on: true).
    pub can_handle_variable_communication_step_size: bool,
    /// Co-simulation, `canInterpolateInputs` (this layer cannot: false).
    pub can_interpolate_inputs: bool,
    /// Co-simulation, `maxOutputDerivativeOrder` (this layer provides no
    /// output derivatives: 0).
    pub max_output_derivative_order: u32,
    /// Co-simulation, `canRunAsynchronuously` (the standard's spelling; this
    /// layer steps synchronously: false).
    pub can_run_asynchronuously: bool,
}

impl Capabilities {
    /// Fails the build (in a `const` evaluation) for a value of a flag that
    /// this layer does not implement: see the fields.
    pub const fn check(&self) {
        assert!(!self.needs_execution_tool, "needsExecutionTool");
        assert!(
            self.can_not_use_memory_management_functions,
            "canNotUseMemoryManagementFunctions"
        );
        assert!(
            !self.provides_directional_derivative,
            "providesDirectionalDerivative"
        );
        assert!(
            self.can_handle_variable_communication_step_size,
            "canHandleVariableCommunicationStepSize"
        );
        assert!(!self.can_interpolate_inputs, "canInterpolateInputs");
        assert!(
            self.max_output_derivative_order == 0,
            "maxOutputDerivativeOrder"
        );
        assert!(!self.can_run_asynchronuously, "canRunAsynchronuously");
        assert!(
            self.can_get_and_set_fmu_state || !self.can_serialize_fmu_state,
            "canSerializeFMUstate without canGetAndSetFMUstate"
        );
    }

    /// The flags of both interfaces, as `(attribute, value)`.
    fn common(&self) -> [(&'static str, String); 6] {
        [
            ("needsExecutionTool", self.needs_execution_tool.to_string()),
            (
                "canBeInstantiatedOnlyOncePerProcess",
                self.can_be_instantiated_only_once_per_process.to_string(),
            ),
            (
                "canNotUseMemoryManagementFunctions",
                self.can_not_use_memory_management_functions.to_string(),
            ),
            (
                "canGetAndSetFMUstate",
                self.can_get_and_set_fmu_state.to_string(),
            ),
            (
                "canSerializeFMUstate",
                self.can_serialize_fmu_state.to_string(),
            ),
            (
                "providesDirectionalDerivative",
                self.provides_directional_derivative.to_string(),
            ),
        ]
    }

    /// The attributes of `<ModelExchange>` after `modelIdentifier`, in the
    /// order of the standard's schema, as `(attribute, value)`.
    pub fn model_exchange(&self) -> Vec<(&'static str, String)> {
        let [tool, once, memory, state, serialize, derivative] = self.common();
        let not_needed = (
            "completedIntegratorStepNotNeeded",
            self.completed_integrator_step_not_needed.to_string(),
        );
        vec![tool, not_needed, once, memory, state, serialize, derivative]
    }

    /// The attributes of `<CoSimulation>` after `modelIdentifier`, in the
    /// order of the standard's schema, as `(attribute, value)`.
    pub fn co_simulation(&self) -> Vec<(&'static str, String)> {
        let [tool, once, memory, state, serialize, derivative] = self.common();
        vec![
            tool,
            (
                "canHandleVariableCommunicationStepSize",
                self.can_handle_variable_communication_step_size.to_string(),
            ),
            (
                "canInterpolateInputs",
                self.can_interpolate_inputs.to_string(),
            ),
            (
                "maxOutputDerivativeOrder",
                self.max_output_derivative_order.to_string(),
            ),
            (
                "canRunAsynchronuously",
                self.can_run_asynchronuously.to_string(),
            ),
            once,
            memory,
            state,
            serialize,
            derivative,
        ]
    }

    /// The refusal of `call` (named `function`) when a flag says the FMU
    /// does not provide it; `None` when it does. The message names the
    /// flag.
    pub fn refusal(&self, call: Call, function: &str) -> Option<FmuError> {
        let why = match call {
            Call::FmuState | Call::FreeFmuState if !self.can_get_and_set_fmu_state => {
                "FMU states are not provided by this FMU (canGetAndSetFMUstate = false)"
            }
            Call::SerializeFmuState if !self.can_serialize_fmu_state => {
                "FMU states cannot be serialized by this FMU (canSerializeFMUstate = false)"
            }
            Call::DirectionalDerivative if !self.provides_directional_derivative => {
                "not provided by this FMU (providesDirectionalDerivative = false)"
            }
            Call::SetInputDerivatives if !self.can_interpolate_inputs => {
                "this FMU does not interpolate inputs (canInterpolateInputs = false)"
            }
            Call::GetOutputDerivatives if self.max_output_derivative_order == 0 => {
                "output derivatives are not provided (maxOutputDerivativeOrder = 0)"
            }
            _ => return None,
        };
        Some(FmuError::refused(format!("{function}: {why}")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Everything this layer implements.
    const FULL: Capabilities = Capabilities {
        needs_execution_tool: false,
        can_be_instantiated_only_once_per_process: false,
        can_not_use_memory_management_functions: true,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: false,
        completed_integrator_step_not_needed: false,
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: false,
        max_output_derivative_order: 0,
        can_run_asynchronuously: false,
    };

    fn names(attributes: &[(&'static str, String)]) -> Vec<&'static str> {
        attributes.iter().map(|(n, _)| *n).collect()
    }

    #[test]
    fn attributes_follow_the_schema_order_of_each_interface() {
        assert_eq!(
            names(&FULL.model_exchange()),
            [
                "needsExecutionTool",
                "completedIntegratorStepNotNeeded",
                "canBeInstantiatedOnlyOncePerProcess",
                "canNotUseMemoryManagementFunctions",
                "canGetAndSetFMUstate",
                "canSerializeFMUstate",
                "providesDirectionalDerivative",
            ]
        );
        let cs = FULL.co_simulation();
        assert_eq!(cs.len(), 10);
        assert_eq!(
            cs[1],
            ("canHandleVariableCommunicationStepSize", "true".into())
        );
        assert_eq!(cs[3], ("maxOutputDerivativeOrder", "0".into()));
        assert_eq!(cs[6], ("canNotUseMemoryManagementFunctions", "true".into()));
    }

    #[test]
    fn each_flag_that_is_off_refuses_its_functions() {
        FULL.check();
        let why = |caps: Capabilities, call| caps.refusal(call, "f").map(|e| e.message);
        assert_eq!(why(FULL, Call::FmuState), None);
        assert_eq!(why(FULL, Call::DoStep), None);
        assert_eq!(
            why(FULL, Call::DirectionalDerivative).as_deref(),
            Some("f: not provided by this FMU (providesDirectionalDerivative = false)")
        );
        let no_states = Capabilities {
            can_get_and_set_fmu_state: false,
            can_serialize_fmu_state: false,
            ..FULL
        };
        for call in [Call::FmuState, Call::FreeFmuState] {
            assert!(why(no_states, call)
                .unwrap()
                .contains("canGetAndSetFMUstate = false"));
        }
        assert_eq!(why(FULL, Call::SerializeFmuState), None);
        let refused = why(no_states, Call::SerializeFmuState).unwrap();
        assert!(
            refused.contains("canSerializeFMUstate = false"),
            "{refused}"
        );
    }

    #[test]
    #[should_panic(expected = "providesDirectionalDerivative")]
    fn a_flag_the_layer_does_not_implement_is_refused() {
        Capabilities {
            provides_directional_derivative: true,
            ..FULL
        }
        .check();
    }
}

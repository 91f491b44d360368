//! The capability flags of FMI 3.0's `<ModelExchange>` and
//! `<CoSimulation>`, written from the same
//! [`Capabilities`] value as FMI 2.0's, with
//! what FMI 3.0 adds fixed at what this layer does: no adjoint
//! derivatives, no per-element dependencies, no `fmi3EvaluateDiscreteStates`,
//! no event mode in co-simulation, no intermediate update and no early
//! return (the functions that need them are refused with a message,
//! [`super::api`]).

use crate::base::capabilities::Capabilities;

/// The attributes both interfaces share, after `modelIdentifier`, in the
/// order of the schema (`fmi3InterfaceType`).
fn common(c: &Capabilities) -> Vec<(&'static str, String)> {
    vec![
        ("needsExecutionTool", c.needs_execution_tool.to_string()),
        (
            "canBeInstantiatedOnlyOncePerProcess",
            c.can_be_instantiated_only_once_per_process.to_string(),
        ),
        (
            "canGetAndSetFMUState",
            c.can_get_and_set_fmu_state.to_string(),
        ),
        (
            "canSerializeFMUState",
            c.can_serialize_fmu_state.to_string(),
        ),
        (
            "providesDirectionalDerivatives",
            c.provides_directional_derivative.to_string(),
        ),
        ("providesAdjointDerivatives", false.to_string()),
        ("providesPerElementDependencies", false.to_string()),
    ]
}

/// The attributes of `<ModelExchange>` after `modelIdentifier`, as
/// `(attribute, value)`.
pub fn model_exchange(c: &Capabilities) -> Vec<(&'static str, String)> {
    let mut a = common(c);
    a.push((
        "needsCompletedIntegratorStep",
        (!c.completed_integrator_step_not_needed).to_string(),
    ));
    a.push(("providesEvaluateDiscreteStates", false.to_string()));
    a
}

/// The attributes of `<CoSimulation>` after `modelIdentifier`, as
/// `(attribute, value)`.
pub fn co_simulation(c: &Capabilities) -> Vec<(&'static str, String)> {
    let mut a = common(c);
    a.extend([
        (
            "canHandleVariableCommunicationStepSize",
            c.can_handle_variable_communication_step_size.to_string(),
        ),
        (
            "maxOutputDerivativeOrder",
            c.max_output_derivative_order.to_string(),
        ),
        ("providesIntermediateUpdate", false.to_string()),
        ("mightReturnEarlyFromDoStep", false.to_string()),
        ("canReturnEarlyAfterIntermediateUpdate", false.to_string()),
        ("hasEventMode", false.to_string()),
        ("providesEvaluateDiscreteStates", false.to_string()),
    ]);
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    const CAPS: Capabilities = Capabilities {
        needs_execution_tool: false,
        can_be_instantiated_only_once_per_process: false,
        can_not_use_memory_management_functions: true,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: false,
        completed_integrator_step_not_needed: true,
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: false,
        max_output_derivative_order: 0,
        can_run_asynchronuously: false,
    };

    #[test]
    fn fmi3_names_its_flags_and_fixes_what_it_adds() {
        let me = model_exchange(&CAPS);
        assert_eq!(me[2], ("canGetAndSetFMUState", "true".into()));
        assert_eq!(me[7], ("needsCompletedIntegratorStep", "false".into()));
        let cs = co_simulation(&CAPS);
        assert_eq!(cs.len(), 14);
        assert!(cs.contains(&("hasEventMode", "false".into())));
        assert!(cs.contains(&("canHandleVariableCommunicationStepSize", "true".into())));
    }
}

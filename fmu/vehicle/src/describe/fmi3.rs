//! FMI 3.0's `modelDescription.xml`, by the layer's writer over the same
//! table as FMI 2.0's ([`super::description`]), and
//! `terminalsAndIcons.xml`.

use crate::table::variables::VARIABLES;
use fmi_layer::fmi3;
use fmi_layer::fmi3::xml::Terminal;

/// The complete FMI 3.0 `modelDescription.xml`, by the layer's FMI 3.0
/// writer.
pub fn model_description() -> String {
    let tool = super::generation_tool();
    fmi3::describe::model_description(&super::description(&tool))
}

/// The terminals: the groups of the OSP model description, by the same
/// names, each with the variables of the table that belong to it (a group
/// none of whose variables exists yet is left out).
const TERMINALS: [(&str, &str, &str, &[&str]); 5] = [
    (
        "reference",
        "plug",
        "the reference the law tracks, from another FMU (position, velocity, acceleration, jerk, which the law needs, and snap, with which a step extends them)",
        &[
            "x_ref", "y_ref", "vx_ref", "vy_ref", "ax_ref", "ay_ref", "jx_ref", "jy_ref", "sx_ref",
            "sy_ref",
        ],
    ),
    (
        "position_3dof",
        "bus",
        "the vehicle's position and heading in the earth frame",
        &["x", "y", "psi"],
    ),
    (
        "velocity_3dof",
        "bus",
        "the vehicle's velocity in the body frame (surge, sway, yaw rate)",
        &["u", "v", "r"],
    ),
    (
        "disturbance_3dof",
        "bus",
        "the disturbance force and moment on the body",
        &["tau_dis_u", "tau_dis_v", "tau_dis_r"],
    ),
    (
        "current",
        "bus",
        "the earth-fixed water current",
        &["current_speed", "current_direction"],
    ),
];

/// The complete `terminalsAndIcons.xml`.
pub fn terminals_and_icons() -> String {
    let terminals: Vec<Terminal> = TERMINALS
        .iter()
        .map(|&(name, rule, description, members)| Terminal {
            name,
            kind: name,
            matching_rule: rule,
            description,
            members: members
                .iter()
                .copied()
                .filter(|m| VARIABLES.iter().any(|v| v.name == *m))
                .collect(),
        })
        .collect();
    fmi3::xml::terminals_and_icons(&terminals)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::vr;
    use fmi_layer::fmi3::xml;

    /// The committed files, as `make fmu` packages them.
    const COMMITTED: &str = include_str!("../../../../modelDescription/fmi3/modelDescription.xml");
    const COMMITTED_TERMINALS: &str =
        include_str!("../../../../modelDescription/fmi3/terminalsAndIcons.xml");

    #[test]
    fn the_committed_fmi3_files_are_the_generated_ones() {
        assert!(
            COMMITTED == model_description(),
            "modelDescription/fmi3/modelDescription.xml drifted from the variable table: \
             cargo run --release -p auv-fmu --bin auv-fmu-files -- model-description-fmi3 \
             > modelDescription/fmi3/modelDescription.xml"
        );
        assert!(
            COMMITTED_TERMINALS == terminals_and_icons(),
            "modelDescription/fmi3/terminalsAndIcons.xml drifted: cargo run --release -p auv-fmu \
             --bin auv-fmu-files -- terminals-fmi3 > modelDescription/fmi3/terminalsAndIcons.xml"
        );
    }

    #[test]
    fn every_variable_is_declared_once_with_its_fmi3_type_and_the_time() {
        let text = model_description();
        for v in &VARIABLES {
            let element = xml::element(v.kind.scalar_type());
            let needle = format!("<{element} name=\"{}\" valueReference=\"{}\"", v.name, v.vr);
            assert_eq!(text.matches(&needle).count(), 1, "{needle}");
        }
        assert_eq!(text.matches("causality=\"independent\"").count(), 1);
        assert!(!text.contains("<Real ") && !text.contains("<Integer "));
        assert_eq!(
            text.matches("<ContinuousStateDerivative ").count(),
            vr::DERIVATIVES.len()
        );
        // A derivative names its state by value reference: der_x is x's.
        let der_x = VARIABLES[vr::DERIVATIVES[0] as usize];
        let needle = format!("derivative=\"{}\"", vr::STATES[0]);
        assert!(text.contains(&needle), "{}", der_x.name);
    }

    #[test]
    fn the_terminals_hold_the_table_s_variables() {
        let text = terminals_and_icons();
        for group in [
            "position_3dof",
            "velocity_3dof",
            "disturbance_3dof",
            "current",
        ] {
            assert!(
                text.contains(&format!("<Terminal name=\"{group}\"")),
                "{group}"
            );
        }
        assert!(text.contains("variableName=\"psi\""));
        assert!(text.contains("variableName=\"current_direction\""));
    }
}

//! Generation of FMI 3.0's `modelDescription.xml` and
//! `terminalsAndIcons.xml` from the same variable table as FMI 2.0's
//! ([`super::xml`]): the same variables, value references, units, display
//! units, bounds, start values and dependencies, as `Float64`, `Int32`,
//! `Boolean` and `String`, with FMI 3.0's independent variable `time` and
//! its model structure by value reference.

use super::fmi2::{AUTHOR, COPYRIGHT, DESCRIPTION, LICENSE, VERSION};
use crate::model::CAPABILITIES;
use crate::table::states::NOMINALS;
use crate::table::units::UNITS;
use crate::table::var::{Kind, Var};
use crate::table::variables::{direct_inputs, GUID, MODEL_IDENTIFIER, VARIABLES};
use crate::table::vr;
use fmi_layer::base::variable::{Causality, Variability};
use fmi_layer::base::xml::{self as shared, real, value};
use fmi_layer::fmi3::capabilities;
use fmi_layer::fmi3::xml::{self, Terminal, Variable};

/// The complete FMI 3.0 `modelDescription.xml`.
pub fn model_description() -> String {
    let mut out = String::new();
    let tool = format!("auv-fmu {VERSION}");
    xml::header(
        &mut out,
        &xml::Header {
            model_identifier: MODEL_IDENTIFIER,
            instantiation_token: GUID,
            description: DESCRIPTION,
            author: AUTHOR,
            version: VERSION,
            copyright: COPYRIGHT,
            license: LICENSE,
            generation_tool: &tool,
        },
    );
    let me = capabilities::model_exchange(&CAPABILITIES);
    shared::interface(&mut out, "ModelExchange", MODEL_IDENTIFIER, &me);
    let cs = capabilities::co_simulation(&CAPABILITIES);
    shared::interface(&mut out, "CoSimulation", MODEL_IDENTIFIER, &cs);
    shared::unit_definitions(&mut out, &UNITS);
    // The categories are FMI 2.0's, switched by fmi3SetDebugLogging.
    let mut categories = String::new();
    shared::log_categories(&mut categories);
    out.push_str(&categories.replace("fmi2", "fmi3"));
    shared::default_experiment(&mut out, 0.0, 500.0, 0.01);
    out.push_str("  <ModelVariables>\n");
    xml::variable(
        &mut out,
        &Variable {
            name: "time",
            vr: vr::TIME,
            description: "simulation time",
            scalar_type: fmi_layer::base::variable::ScalarType::Real,
            causality: None,
            variability: Variability::Continuous,
            attributes: vec![("unit", "s".to_owned())],
            string: None,
        },
    );
    for v in &VARIABLES {
        // A description that names a function names FMI 3.0's of that name.
        let description = v.full_description().replace("fmi2", "fmi3");
        xml::variable(&mut out, &row(v, &description));
    }
    out.push_str("  </ModelVariables>\n");
    let vr_of = |name: &str| VARIABLES.iter().find(|v| v.name == name).unwrap().vr;
    let outputs: Vec<(u32, Vec<u32>)> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| (v.vr, direct_inputs(v).iter().map(|n| vr_of(n)).collect()))
        .collect();
    // Outputs, then the states that are not outputs and the derivatives,
    // all calculated, in the table's order.
    let initial: Vec<u32> = VARIABLES
        .iter()
        .filter(|v| v.causality.computed())
        .map(|v| v.vr)
        .collect();
    xml::model_structure(&mut out, &outputs, &vr::DERIVATIVES, &initial);
    out.push_str(xml::END);
    out
}

/// The row of `v` as FMI 3.0 writes it, with its `description`.
fn row<'a>(v: &'a Var, description: &'a str) -> Variable<'a> {
    let mut a: Vec<(&'static str, String)> = Vec::new();
    let mut string = None;
    match v.kind {
        Kind::Real => {
            a.extend(v.unit.map(|u| ("unit", u.to_owned())));
            a.extend(v.display_unit.map(|d| ("displayUnit", d.to_owned())));
            a.extend(v.min.map(|m| ("min", real(m))));
            a.extend(v.max.map(|m| ("max", real(m))));
            if let Some(k) = vr::STATES.iter().position(|&s| s == v.vr) {
                a.push(("nominal", real(NOMINALS[k])));
            }
            if let Some(k) = vr::DERIVATIVES.iter().position(|&d| d == v.vr) {
                a.push(("derivative", vr::STATES[k].to_string()));
            }
        }
        Kind::Choice(c) => {
            a.push(("min", "1".to_owned()));
            a.push(("max", c.max().to_string()));
        }
        Kind::Boolean => {}
        Kind::Count => {
            let (lo, hi) = (v.min.unwrap_or_default(), v.max.unwrap_or_default());
            a.push(("min", lo.to_string()));
            a.push(("max", hi.to_string()));
        }
        Kind::Text(text) => string = Some(text),
    }
    a.extend(v.start.map(|s| ("start", value(s))));
    Variable {
        name: v.name,
        vr: v.vr,
        description,
        scalar_type: v.kind.scalar_type(),
        causality: Some(v.causality),
        variability: v.variability,
        attributes: a,
        string,
    }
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
    xml::terminals_and_icons(&terminals)
}

#[cfg(test)]
mod tests {
    use super::*;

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

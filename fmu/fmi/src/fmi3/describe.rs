//! FMI 3.0's `modelDescription.xml` of a model's
//! [`Description`], from the same table
//! as FMI 2.0's: the same variables, value references, units, display
//! units, bounds, start values and dependencies, as `Float64`, `Int32`,
//! `Boolean` and `String`, with FMI 3.0's independent variable `time` and
//! its model structure by value reference. The one writer every FMU of the
//! layer uses.

use crate::base::table::{Description, Kind, States, Var, AUTHOR, COPYRIGHT, LICENSE, VERSION};
use crate::base::variable::{Causality, ScalarType, Variability};
use crate::base::xml::{self as shared, real, value};

use super::capabilities;
use super::xml::{self, Variable};

/// The complete FMI 3.0 `modelDescription.xml` of `d`.
pub fn model_description(d: &Description) -> String {
    let mut out = String::new();
    xml::header(
        &mut out,
        &xml::Header {
            model_identifier: d.model_identifier,
            instantiation_token: d.guid,
            description: d.description,
            author: AUTHOR,
            version: VERSION,
            copyright: COPYRIGHT,
            license: LICENSE,
            generation_tool: d.generation_tool,
        },
    );
    if d.model_exchange {
        let me = capabilities::model_exchange(d.capabilities);
        shared::interface(&mut out, "ModelExchange", d.model_identifier, &me);
    }
    let cs = capabilities::co_simulation(d.capabilities);
    shared::interface(&mut out, "CoSimulation", d.model_identifier, &cs);
    shared::unit_definitions(&mut out, d.units);
    // The categories are FMI 2.0's, switched by fmi3SetDebugLogging.
    let mut categories = String::new();
    shared::log_categories(&mut categories);
    out.push_str(&categories.replace("fmi2", "fmi3"));
    let (start, stop, step) = d.experiment;
    shared::default_experiment(&mut out, start, stop, step);
    out.push_str("  <ModelVariables>\n");
    xml::variable(
        &mut out,
        &Variable {
            name: "time",
            vr: d.time_vr,
            description: "simulation time",
            scalar_type: ScalarType::Real,
            causality: None,
            variability: Variability::Continuous,
            attributes: vec![("unit", "s".to_owned())],
            string: None,
        },
    );
    for v in d.variables {
        // A description that names a function names FMI 3.0's of that name.
        let description = v.full_description().replace("fmi2", "fmi3");
        xml::variable(&mut out, &row(v, &description, &d.states));
    }
    out.push_str("  </ModelVariables>\n");
    let vr_of = |name: &str| d.variables.iter().find(|v| v.name == name).unwrap().vr;
    let outputs: Vec<(u32, Vec<u32>)> = d
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| {
            let deps = (d.direct_inputs)(v).iter().map(|n| vr_of(n));
            (v.vr, deps.collect())
        })
        .collect();
    // Outputs, then the states that are not outputs and the derivatives,
    // all calculated, in the table's order.
    let initial: Vec<u32> = d
        .variables
        .iter()
        .filter(|v| v.causality.computed())
        .map(|v| v.vr)
        .collect();
    xml::model_structure(&mut out, &outputs, d.states.derivatives, &initial);
    out.push_str(xml::END);
    out
}

/// The row of `v` as FMI 3.0 writes it, with its `description`.
fn row<'a>(v: &'a Var, description: &'a str, states: &States) -> Variable<'a> {
    let mut a: Vec<(&'static str, String)> = Vec::new();
    let mut string = None;
    match v.kind {
        Kind::Real => {
            a.extend(v.unit.map(|u| ("unit", u.to_owned())));
            a.extend(v.display_unit.map(|d| ("displayUnit", d.to_owned())));
            a.extend(v.min.map(|m| ("min", real(m))));
            a.extend(v.max.map(|m| ("max", real(m))));
            if let Some(k) = states.state(v.vr) {
                a.push(("nominal", real(states.nominals[k])));
            }
            if let Some(k) = states.derivative_of(v.vr) {
                a.push(("derivative", states.states[k].to_string()));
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

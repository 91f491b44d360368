//! FMI 2.0's `modelDescription.xml` of a model's
//! [`Description`]: the one writer every
//! FMU of the layer uses, over its variable table.

use crate::base::table::{Description, Kind, States, Var, AUTHOR, COPYRIGHT, LICENSE, VERSION};
use crate::base::variable::Causality;
use crate::base::xml::{self as shared, escape, real, value};

use super::xml::{self, ScalarVariable};

/// The complete FMI 2.0 `modelDescription.xml` of `d`.
pub fn model_description(d: &Description) -> String {
    let mut out = String::new();
    xml::header(
        &mut out,
        &xml::Header {
            model_identifier: d.model_identifier,
            guid: d.guid,
            description: d.description,
            author: AUTHOR,
            version: VERSION,
            copyright: COPYRIGHT,
            license: LICENSE,
            generation_tool: d.generation_tool,
            event_indicators: 0,
        },
    );
    // The schema's order: the FMI Library (libcosim, OMSimulator, PyFMI)
    // skips a <ModelExchange> that follows <CoSimulation>.
    if d.model_exchange {
        let me = d.capabilities.model_exchange();
        shared::interface(&mut out, "ModelExchange", d.model_identifier, &me);
    }
    let cs = d.capabilities.co_simulation();
    shared::interface(&mut out, "CoSimulation", d.model_identifier, &cs);
    shared::unit_definitions(&mut out, d.units);
    shared::log_categories(&mut out);
    let (start, stop, step) = d.experiment;
    shared::default_experiment(&mut out, start, stop, step);
    out.push_str("  <ModelVariables>\n");
    let index_of = |vr: u32| d.variables.iter().position(|v| v.vr == vr).unwrap() + 1;
    for (i, v) in d.variables.iter().enumerate() {
        let description = v.full_description();
        xml::scalar_variable(&mut out, i + 1, &row(v, &description, &d.states, index_of));
    }
    out.push_str("  </ModelVariables>\n");
    let index_named = |name: &str| d.variables.iter().position(|v| v.name == name).unwrap() + 1;
    let outputs: Vec<(usize, Vec<usize>)> = d
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| {
            let deps = (d.direct_inputs)(v).iter().map(|n| index_named(n));
            (i + 1, deps.collect())
        })
        .collect();
    let derivatives: Vec<usize> = d.states.derivatives.iter().map(|&v| index_of(v)).collect();
    // Outputs, then the states that are not outputs and the derivatives,
    // all calculated: in index order.
    let initial: Vec<usize> = (0..d.variables.len())
        .filter(|&i| d.variables[i].causality.computed())
        .map(|i| i + 1)
        .collect();
    xml::model_structure(&mut out, &outputs, &derivatives, &initial);
    out.push_str(xml::END);
    out
}

/// The row of `v` as the model description writes it: its type element's
/// attributes from its kind, unit, bounds, nominal, derivative (the index
/// of its state, `index_of` its value reference) and start, with its
/// `description`.
fn row<'a>(
    v: &'a Var,
    description: &'a str,
    states: &States,
    index_of: impl Fn(u32) -> usize,
) -> ScalarVariable<'a> {
    let mut a: Vec<(&'static str, String)> = Vec::new();
    let start = v.start.map(value);
    let type_name = match v.kind {
        Kind::Real => {
            a.extend(v.unit.map(|u| ("unit", u.to_owned())));
            a.extend(v.display_unit.map(|d| ("displayUnit", d.to_owned())));
            a.extend(v.min.map(|m| ("min", real(m))));
            a.extend(v.max.map(|m| ("max", real(m))));
            if let Some(k) = states.state(v.vr) {
                a.push(("nominal", real(states.nominals[k])));
            }
            if let Some(k) = states.derivative_of(v.vr) {
                a.push(("derivative", index_of(states.states[k]).to_string()));
            }
            a.extend(start.map(|s| ("start", s)));
            "Real"
        }
        Kind::Choice(c) => {
            a.push(("min", "1".to_owned()));
            a.push(("max", c.max().to_string()));
            a.extend(start.map(|s| ("start", s)));
            "Integer"
        }
        Kind::Boolean => {
            a.extend(start.map(|s| ("start", s)));
            "Boolean"
        }
        Kind::Count => {
            let (lo, hi) = (v.min.unwrap_or_default(), v.max.unwrap_or_default());
            a.push(("min", lo.to_string()));
            a.push(("max", hi.to_string()));
            "Integer"
        }
        Kind::Text(text) => {
            a.push(("start", escape(text)));
            "String"
        }
    };
    ScalarVariable {
        name: v.name,
        vr: v.vr,
        description,
        causality: v.causality,
        variability: v.variability,
        type_name,
        attributes: a,
    }
}

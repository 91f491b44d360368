//! Generation of `modelDescription.xml` and `documentation/index.html` from
//! the variable table, through the generic layer's writer
//! ([`fmi_layer::base::xml`], [`fmi_layer::fmi2::xml`]).

use std::fmt::Write;

use fmi_layer::base::variable::Causality;
use fmi_layer::base::xml::{self as shared, escape, real};
use fmi_layer::fmi2::xml::{self, ScalarVariable};

use crate::model::CAPABILITIES;
use crate::variables::{
    Kind, Var, GUID, MODEL_IDENTIFIER, SCENARIOS, UNITS, VARIABLES, WAYPOINTS_START,
};

/// The FMU's version, the crate's (`version` in the model description).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// The FMU's license, the workspace's SPDX expression.
pub const LICENSE: &str = env!("CARGO_PKG_LICENSE");

/// `author` in the model description: the workspace's authors.
pub const AUTHOR: &str = env!("CARGO_PKG_AUTHORS");

/// `copyright` in the model description.
pub const COPYRIGHT: &str = concat!("Copyright 2026 ", env!("CARGO_PKG_AUTHORS"));

/// One line on the model (`description` in the model description).
pub const DESCRIPTION: &str = "Reference trajectory of the JUBILEE AUV (a preset or a waypoint mission) as the vehicle FMU's reference inputs";

/// Length of the default experiment, s: past the end of the survey
/// (826.7 s).
pub const STOP_TIME: f64 = 900.0;

/// The row of `v` as the model description writes it, with `description`.
fn row<'a>(v: &'a Var, description: &'a str) -> ScalarVariable<'a> {
    let mut a: Vec<(&'static str, String)> = Vec::new();
    let type_name = match v.kind {
        Kind::Real {
            unit,
            display,
            start,
            bounds,
        } => {
            a.push(("unit", unit.to_owned()));
            a.extend(display.map(|d| ("displayUnit", d.to_owned())));
            if let Some((lo, hi)) = bounds {
                a.push(("min", real(lo)));
                a.push(("max", real(hi)));
            }
            a.extend(start.map(|s| ("start", real(s))));
            "Real"
        }
        Kind::Scenario => {
            a.push(("min", "1".to_owned()));
            a.push(("max", SCENARIOS.max().to_string()));
            a.push(("start", "1".to_owned()));
            "Integer"
        }
        Kind::Count(max) => {
            a.push(("min", "0".to_owned()));
            a.push(("max", max.to_string()));
            "Integer"
        }
        Kind::Boolean => "Boolean",
        Kind::Text => {
            a.push(("start", escape(WAYPOINTS_START)));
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

/// The complete `modelDescription.xml`: co-simulation only.
pub fn model_description() -> String {
    let mut out = String::new();
    let tool = format!("auv-mission {VERSION}");
    xml::header(
        &mut out,
        &xml::Header {
            model_identifier: MODEL_IDENTIFIER,
            guid: GUID,
            description: DESCRIPTION,
            author: AUTHOR,
            version: VERSION,
            copyright: COPYRIGHT,
            license: LICENSE,
            generation_tool: &tool,
            event_indicators: 0,
        },
    );
    let cs = CAPABILITIES.co_simulation();
    shared::interface(&mut out, "CoSimulation", MODEL_IDENTIFIER, &cs);
    shared::unit_definitions(&mut out, &UNITS);
    shared::log_categories(&mut out);
    shared::default_experiment(&mut out, 0.0, STOP_TIME, 0.01);
    out.push_str("  <ModelVariables>\n");
    for (i, v) in VARIABLES.iter().enumerate() {
        xml::scalar_variable(&mut out, i + 1, &row(v, &v.full_description()));
    }
    out.push_str("  </ModelVariables>\n");
    // The outputs depend on the parameters and the time only.
    let outputs: Vec<usize> = (0..VARIABLES.len())
        .filter(|&i| VARIABLES[i].causality == Causality::Output)
        .map(|i| i + 1)
        .collect();
    let listed: Vec<(usize, Vec<usize>)> = outputs.iter().map(|&i| (i, Vec::new())).collect();
    xml::model_structure(&mut out, &listed, &[], &outputs);
    out.push_str(xml::END);
    out
}

/// `documentation/index.html`: what the FMU computes, its scenarios and
/// its variables. It refers to nothing outside the FMU.
pub fn documentation() -> String {
    let mut out = String::new();
    shared::html_start(
        &mut out,
        "AuvMission FMU",
        "AuvMission: the reference trajectory of the JUBILEE AUV",
    );
    out.push_str(concat!(
        "<p>An FMI 2.0 co-simulation FMU (no model exchange) whose outputs are a planar reference trajectory ",
        "and its first three time derivatives, <code>x_ref</code> .. <code>jy_ref</code>, named as the reference ",
        "inputs of the AuvTracking vehicle FMU: connected to them (with the vehicle's <code>scenario = external</code>) ",
        "it is the guidance block of a system. The trajectory is one of the vehicle's presets or a waypoint mission, ",
        "computed by the same code as the vehicle's own reference, so that its outputs are bit for bit the vehicle's ",
        "<code>x_d</code>, <code>y_d</code>, <code>psi_d</code> and <code>leg</code> for the same parameters.</p>\n",
        "<p>The outputs are those of the communication time: after <code>fmi2ExitInitializationMode</code> of ",
        "<code>startTime</code>, after <code>fmi2DoStep(t, h)</code> of <code>t + h</code>; the path parameter is ",
        "<code>s = t - startTime</code>. Over a run of equal steps <code>h</code> the FMU keeps <code>s</code> as ",
        "<code>s0 + n h</code>, as the vehicle keeps its clock on its step grid, so no rounding accumulates. ",
        "<code>psi_d</code> is <code>atan2</code> of the reference's velocity (eq. 14), in (-pi, pi]. <code>leg</code> is ",
        "the waypoint leg of the reference (0 without waypoints), and <code>done</code> is true from the time the ",
        "reference passes the last waypoint on (after it, the reference goes on straight along the last leg at the ",
        "cruise speed); on the endless trajectories it stays false.</p>\n",
        "<h2>Errors</h2>\n<p>A value that is not finite or outside its bounds, a <code>scenario</code> that is not ",
        "one of its values and a <code>waypoints</code> text that does not parse are refused when set ",
        "(<code>fmi2Error</code>, with a message naming the variable, the value and for the text the character and ",
        "the point); a mission the trajectory cannot follow (too few points, a turn sharper than 150 deg, legs too ",
        "short for their turns) is refused by <code>fmi2ExitInitializationMode</code>, naming the waypoint.</p>\n",
    ));
    let _ = writeln!(
        out,
        "<p>Version {VERSION}, GUID <code>{GUID}</code>. License: {LICENSE} ({COPYRIGHT}). Platforms: \
         <code>linux64</code> (x86-64 Linux with glibc 2.17 or later), <code>win64</code> (64-bit Windows 10 or later); \
         the <code>binaries/</code> folder of this FMU holds the ones it was built with.</p>"
    );
    out.push_str("<h2>Scenario</h2>\n");
    SCENARIOS.html(&mut out, "scenario");
    out.push_str("<h2>Variables</h2>\n");
    let rows = VARIABLES.iter().map(|v| {
        let (unit, start, min, max) = match v.kind {
            Kind::Real {
                unit,
                start,
                bounds,
                ..
            } => (
                unit,
                start.map(|s| format!("{s}")).unwrap_or_default(),
                bounds.map(|b| format!("{}", b.0)).unwrap_or_default(),
                bounds.map(|b| format!("{}", b.1)).unwrap_or_default(),
            ),
            Kind::Scenario => ("", "1".into(), "1".into(), SCENARIOS.max().to_string()),
            Kind::Count(max) => ("", String::new(), "0".into(), max.to_string()),
            Kind::Text => (
                "",
                format!("{WAYPOINTS_START:?}"),
                String::new(),
                String::new(),
            ),
            Kind::Boolean => ("", String::new(), String::new(), String::new()),
        };
        vec![
            v.name.to_owned(),
            v.vr.to_string(),
            shared::causality(v.causality).to_owned(),
            shared::variability(v.variability).to_owned(),
            unit.to_owned(),
            escape(&start),
            min,
            max,
            escape(&v.full_description()),
        ]
    });
    let header = [
        "name",
        "vr",
        "causality",
        "variability",
        "unit",
        "start",
        "min",
        "max",
        "description",
    ];
    shared::html_table(&mut out, &header, rows);
    out.push_str(shared::HTML_END);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn co_simulation_only_and_nothing_outside_the_fmu() {
        let md = model_description();
        assert!(!md.contains("<ModelExchange"));
        assert!(md.contains("<CoSimulation\n    modelIdentifier=\"AuvMission\""));
        assert!(!md.contains("<Derivatives>"));
        let html = documentation();
        for outside in ["docs/", ".md", "href=", "src="] {
            assert!(!html.contains(outside), "{outside}");
        }
        assert!(html.contains(VERSION) && html.contains(GUID));
        assert!(html.contains("<li>6 <code>survey</code>: waypoint mission"));
        assert!(html.contains("<tr><td>done</td><td>21</td><td>output</td>"));
    }
}

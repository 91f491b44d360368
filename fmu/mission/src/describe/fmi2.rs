//! FMI 2.0's `modelDescription.xml`, by the layer's writer over the
//! variable table ([`super::description`]), and `documentation/index.html`.

use std::fmt::Write;

use fmi_layer::base::table::{Kind, COPYRIGHT, LICENSE, VERSION};
use fmi_layer::base::variable::Value;
use fmi_layer::base::xml::{self as shared, escape};
use fmi_layer::fmi2;

use crate::table::variables::{GUID, SCENARIOS, VARIABLES};

/// The complete `modelDescription.xml`, by the layer's FMI 2.0 writer:
/// co-simulation only.
pub fn model_description() -> String {
    let tool = super::generation_tool();
    fmi2::describe::model_description(&super::description(&tool))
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
    variables_table(&mut out);
    out.push_str(shared::HTML_END);
    out
}

/// The table of every variable, from the variable table.
fn variables_table(out: &mut String) {
    out.push_str("<h2>Variables</h2>\n");
    let rows = VARIABLES.iter().map(|v| {
        let shown = |x: Option<f64>| x.map(|x| format!("{x}")).unwrap_or_default();
        let (unit, start, min, max) = match v.kind {
            Kind::Real => {
                let start = match v.start {
                    Some(Value::Real(s)) => Some(s),
                    _ => None,
                };
                (
                    v.unit.unwrap_or(""),
                    shown(start),
                    shown(v.min),
                    shown(v.max),
                )
            }
            Kind::Choice(c) => ("", "1".into(), "1".into(), c.max().to_string()),
            Kind::Count => ("", String::new(), shown(v.min), shown(v.max)),
            Kind::Text(text) => ("", format!("{text:?}"), String::new(), String::new()),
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
    shared::html_table(out, &header, rows);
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

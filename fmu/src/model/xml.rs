//! Generation of `modelDescription.xml` and `documentation/index.html` from
//! the variable table.

use std::fmt::Write;

use super::variables::{
    feeds_through, EnumType, Kind, Var, CONTROLLER_TYPE, GUID, MODEL_IDENTIFIER, SCENARIO_TYPE,
    UNITS, VARIABLES,
};
use crate::fmi2::{Causality, Value, Variability, LOG_CATEGORIES};

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Shortest text that parses back to the same `f64`.
fn real(x: f64) -> String {
    format!("{x:?}")
}

/// A start value as the model description writes it.
fn shown(v: Value) -> String {
    match v {
        Value::Real(x) => real(x),
        Value::Integer(k) => k.to_string(),
        Value::Boolean(b) => b.to_string(),
    }
}

fn causality(v: &Var) -> &'static str {
    match v.causality {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

fn variability(v: &Var) -> &'static str {
    match v.variability {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Continuous => "continuous",
        Variability::Discrete => "discrete",
    }
}

fn enumeration(out: &mut String, t: &EnumType) {
    let _ = writeln!(
        out,
        "    <SimpleType name=\"{}\" description=\"{}\">\n      <Enumeration>",
        t.name,
        esc(t.description)
    );
    for (item, value, d) in t.items {
        let _ = writeln!(
            out,
            "        <Item name=\"{item}\" value=\"{value}\" description=\"{}\"/>",
            esc(d)
        );
    }
    out.push_str("      </Enumeration>\n    </SimpleType>\n");
}

/// The complete `modelDescription.xml`.
pub fn model_description() -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="{MODEL_IDENTIFIER}"
  guid="{GUID}"
  description="JUBILEE AUV in the horizontal plane with a backstepping trajectory-tracking controller"
  generationTool="auv-fmu {}"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="{MODEL_IDENTIFIER}"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>"#,
        env!("CARGO_PKG_VERSION")
    );
    out.push_str("  <UnitDefinitions>\n");
    for (name, [kg, m, s, rad], factor, display) in UNITS {
        let _ = write!(out, "    <Unit name=\"{name}\">\n      <BaseUnit");
        for (attr, e) in [("kg", kg), ("m", m), ("s", s), ("rad", rad)] {
            if e != 0 {
                let _ = write!(out, " {attr}=\"{e}\"");
            }
        }
        if factor != 1.0 {
            let _ = write!(out, " factor=\"{}\"", real(factor));
        }
        out.push_str("/>\n");
        if let Some((d, f)) = display {
            let _ = writeln!(
                out,
                "      <DisplayUnit name=\"{d}\" factor=\"{}\"/>",
                real(f)
            );
        }
        out.push_str("    </Unit>\n");
    }
    out.push_str("  </UnitDefinitions>\n  <TypeDefinitions>\n");
    enumeration(&mut out, &SCENARIO_TYPE);
    enumeration(&mut out, &CONTROLLER_TYPE);
    out.push_str("  </TypeDefinitions>\n");
    out.push_str("  <LogCategories>\n");
    for (name, d) in LOG_CATEGORIES {
        let _ = writeln!(
            out,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            esc(d)
        );
    }
    out.push_str("  </LogCategories>\n");
    let _ = writeln!(
        out,
        "  <DefaultExperiment startTime=\"0.0\" stopTime=\"500.0\" stepSize=\"0.01\"/>"
    );
    out.push_str("  <ModelVariables>\n");
    for (i, v) in VARIABLES.iter().enumerate() {
        let _ = writeln!(out, "    <!-- index {} -->", i + 1);
        let _ = write!(
            out,
            "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
            v.name,
            v.vr,
            esc(v.description),
            causality(v),
            variability(v)
        );
        if v.causality == Causality::Parameter {
            out.push_str(" initial=\"exact\"");
        }
        out.push_str(">\n      ");
        let start = match v.start {
            Some(x) => format!(" start=\"{}\"", shown(x)),
            None => String::new(),
        };
        match v.kind {
            Kind::Real => {
                out.push_str("<Real");
                if let Some(u) = v.unit {
                    let _ = write!(out, " unit=\"{u}\"");
                }
                if let Some(m) = v.min {
                    let _ = write!(out, " min=\"{}\"", real(m));
                }
                if let Some(m) = v.max {
                    let _ = write!(out, " max=\"{}\"", real(m));
                }
                let _ = writeln!(out, "{start}/>");
            }
            Kind::Enumeration(t) => {
                let _ = writeln!(out, "<Enumeration declaredType=\"{}\"{start}/>", t.name);
            }
            Kind::Boolean => {
                let _ = writeln!(out, "<Boolean{start}/>");
            }
        }
        out.push_str("    </ScalarVariable>\n");
    }
    out.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    let index_of = |name: &str| VARIABLES.iter().position(|v| v.name == name).unwrap() + 1;
    let feedthrough = format!("{} {}", index_of("tau_u_in"), index_of("tau_r_in"));
    let outputs: Vec<_> = VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .collect();
    for (i, v) in &outputs {
        let deps = if feeds_through(v) {
            feedthrough.as_str()
        } else {
            ""
        };
        let _ = writeln!(
            out,
            "      <Unknown index=\"{}\" dependencies=\"{deps}\"/>",
            i + 1
        );
    }
    out.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for (i, _) in &outputs {
        let _ = writeln!(out, "      <Unknown index=\"{}\"/>", i + 1);
    }
    out.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    out
}

/// `documentation/index.html`: the model, its variables and its sources.
pub fn documentation() -> String {
    let mut out = String::new();
    out.push_str(concat!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\">",
        "<title>AuvTracking FMU</title>\n<style>body{font-family:sans-serif;max-width:70em;margin:2em auto}",
        "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:0.2em 0.5em;text-align:left}</style>",
        "</head>\n<body>\n<h1>AuvTracking: JUBILEE AUV with backstepping tracking control</h1>\n",
    ));
    out.push_str(concat!(
        "<p>An FMI 2.0 co-simulation FMU of an underactuated autonomous underwater vehicle in the ",
        "horizontal plane (surge, sway, yaw; eqs. 1-2 of the paper) with the backstepping trajectory-tracking ",
        "controller of eqs. (6)-(20), after <em>Planar Tracking Control of an Underactuated Autonomous ",
        "Underwater Vehicle</em> (JUBILEE AUV, after Do and Pan). Parameters default to Table II of the paper. ",
        "Each <code>fmi2DoStep</code> integrates the closed loop with fixed-step RK4 in ",
        "<code>ceil(h / step)</code> equal substeps.</p>\n",
        "<p>The paper's text has misprints; how this model reads it (sign convention of Table II, the repaired ",
        "control law, the default trajectories and why K2 defaults to 0.5 instead of the printed 2) is ",
        "documented in <code>docs/paper-notes.md</code> of the source distribution.</p>\n",
        "<h2>Errors</h2>\n<p>Invalid values (NaN, infinite, non-physical) are refused with <code>fmi2Error</code> ",
        "and a message naming the variable. When the controller margin <code>D_r</code> falls below 0.1 ",
        "(for example with the printed gain K2 = 2), <code>fmi2DoStep</code> returns <code>fmi2Error</code> ",
        "with a message; the step is not taken and the outputs stay readable at the last good ",
        "communication point.</p>\n",
        "<h2>Time and initialization</h2>\n<p>The scenario starts at <code>startTime</code> ",
        "(the path parameter is <code>s = t - startTime</code>). Values are checked one by one when ",
        "set; how they fit together is checked at <code>fmi2ExitInitializationMode</code>. FMU states ",
        "belong to the instance that made them and are freed with it; serialize a state to move it ",
        "to another instance. At most 10<sup>6</sup> internal steps are taken per ",
        "<code>fmi2DoStep</code>.</p>\n",
    ));
    let _ = writeln!(
        out,
        "<p>GUID <code>{GUID}</code>, version {}.</p>",
        env!("CARGO_PKG_VERSION")
    );
    out.push_str("<h2>Variables</h2>\n<table>\n<tr><th>name</th><th>vr</th><th>causality</th><th>variability</th><th>unit</th><th>start</th><th>description</th></tr>\n");
    for v in &VARIABLES {
        let start = v.start.map(shown).unwrap_or_default();
        let _ = writeln!(
            out,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            v.name,
            v.vr,
            causality(v),
            variability(v),
            v.unit.unwrap_or(""),
            start,
            esc(v.description)
        );
    }
    out.push_str("</table>\n<h2>Enumerations</h2>\n<ul>\n");
    for (name, value, d) in SCENARIO_TYPE.items.iter().chain(CONTROLLER_TYPE.items) {
        let _ = writeln!(out, "<li><code>{name}</code> = {value}: {}</li>", esc(d));
    }
    out.push_str("</ul>\n</body>\n</html>\n");
    out
}

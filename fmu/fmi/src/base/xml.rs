//! The parts of a `modelDescription.xml` that both standards' model
//! descriptions write alike, and of the documentation page: escaping,
//! numbers, the names of causality and variability, the interface elements
//! with their capability flags, the unit definitions, the log categories,
//! the default experiment, the page's head and tables. Each appends to a
//! `String`; a model description is written by its standard's module
//! (`fmi2::xml`, `fmi3::xml`) over these.

use std::fmt::Write;

use super::logger::LOG_CATEGORIES;
use super::variable::{Causality, Value, Variability};

/// `s` with the five characters XML reserves in attribute values escaped
/// (`&`, `<`, `>`, `"`; `'` needs none inside `"`).
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The shortest text that parses back to the same `f64` (`1.0`, `0.01`,
/// `1e-10`).
pub fn real(x: f64) -> String {
    format!("{x:?}")
}

/// A start value as a model description writes it.
pub fn value(v: Value) -> String {
    match v {
        Value::Real(x) => real(x),
        Value::Integer(k) => k.to_string(),
        Value::Boolean(b) => b.to_string(),
    }
}

/// The `causality` attribute of `c`.
pub const fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

/// The `variability` attribute of `v`.
pub const fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Continuous => "continuous",
        Variability::Discrete => "discrete",
    }
}

/// The element of one interface, `name` (`ModelExchange`, `CoSimulation`),
/// with `modelIdentifier` and the capability flags `attributes`
/// ([`super::capabilities::Capabilities::co_simulation`] and its kin), one to a line.
/// A model with both writes `ModelExchange` first: the FMI Library
/// (libcosim, OMSimulator, PyFMI) skips one that follows `CoSimulation`.
pub fn interface(
    out: &mut String,
    name: &str,
    model_identifier: &str,
    attributes: &[(&str, String)],
) {
    let _ = write!(out, "  <{name}\n    modelIdentifier=\"{model_identifier}\"");
    for (attribute, value) in attributes {
        let _ = write!(out, "\n    {attribute}=\"{value}\"");
    }
    out.push_str("/>\n");
}

/// A unit of the model description.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    /// Name, as the variables' `unit` attribute names it.
    pub name: &'static str,
    /// Exponents of the SI base units kg, m, s and of rad.
    pub base: [i32; 4],
    /// Value in base units of one of this unit (`BaseUnit factor`).
    pub factor: f64,
    /// Display units: (name, factor), a value shown in the display unit
    /// being `factor` times the value in this unit.
    pub display: &'static [(&'static str, f64)],
}

impl Unit {
    /// The unit `name` of the SI base exponents `base` (kg, m, s, rad),
    /// factor 1, without display units.
    pub const fn si(name: &'static str, base: [i32; 4]) -> Self {
        Self {
            name,
            base,
            factor: 1.0,
            display: &[],
        }
    }
}

/// `<UnitDefinitions>` of `units`, in their order.
pub fn unit_definitions(out: &mut String, units: &[Unit]) {
    out.push_str("  <UnitDefinitions>\n");
    for u in units {
        let _ = write!(out, "    <Unit name=\"{}\">\n      <BaseUnit", u.name);
        let [kg, m, s, rad] = u.base;
        for (attr, e) in [("kg", kg), ("m", m), ("s", s), ("rad", rad)] {
            if e != 0 {
                let _ = write!(out, " {attr}=\"{e}\"");
            }
        }
        if u.factor != 1.0 {
            let _ = write!(out, " factor=\"{}\"", real(u.factor));
        }
        out.push_str("/>\n");
        for (d, f) in u.display {
            let _ = writeln!(
                out,
                "      <DisplayUnit name=\"{d}\" factor=\"{}\"/>",
                real(*f)
            );
        }
        out.push_str("    </Unit>\n");
    }
    out.push_str("  </UnitDefinitions>\n");
}

/// `<LogCategories>`: the layer's [`LOG_CATEGORIES`].
pub fn log_categories(out: &mut String) {
    out.push_str("  <LogCategories>\n");
    for (name, d) in LOG_CATEGORIES {
        let _ = writeln!(
            out,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            escape(d)
        );
    }
    out.push_str("  </LogCategories>\n");
}

/// `<DefaultExperiment>` from `start` to `stop` by `step`, s.
pub fn default_experiment(out: &mut String, start: f64, stop: f64, step: f64) {
    let _ = writeln!(
        out,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>",
        real(start),
        real(stop),
        real(step)
    );
}

/// The start of an FMU's `documentation/index.html`: the head with
/// `title` and the style, the body's `<h1>` `heading` (both escaped).
pub fn html_start(out: &mut String, title: &str, heading: &str) {
    let _ = writeln!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{}</title>\n\
         <style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}\
         table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:0.2em 0.5em;text-align:left}}</style>\
         </head>\n<body>\n<h1>{}</h1>",
        escape(title),
        escape(heading)
    );
}

/// An HTML table of the `header` cells and the `rows`, each cell written
/// as given (escape text with [`escape`]).
pub fn html_table(out: &mut String, header: &[&str], rows: impl IntoIterator<Item = Vec<String>>) {
    out.push_str("<table>\n<tr>");
    for h in header {
        let _ = write!(out, "<th>{h}</th>");
    }
    out.push_str("</tr>\n");
    for row in rows {
        out.push_str("<tr>");
        for cell in row {
            let _ = write!(out, "<td>{cell}</td>");
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</table>\n");
}

/// The end of `documentation/index.html`.
pub const HTML_END: &str = "</body>\n</html>\n";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_and_numbers_as_xml_writes_them() {
        assert_eq!(
            escape(r#"a < b & "c" > d"#),
            "a &lt; b &amp; &quot;c&quot; &gt; d"
        );
        assert_eq!(real(0.01), "0.01");
        assert_eq!(real(500.0), "500.0");
        assert_eq!(real(1e-10), "1e-10");
        assert_eq!(value(Value::Integer(-3)), "-3");
        assert_eq!(value(Value::Boolean(true)), "true");
    }

    #[test]
    fn units_with_display_units_and_factors() {
        let mut out = String::new();
        unit_definitions(
            &mut out,
            &[Unit {
                display: &[("deg", 2.0)],
                factor: 0.5,
                ..Unit::si("rad", [0, 0, 0, 1])
            }],
        );
        assert_eq!(
            out,
            "  <UnitDefinitions>\n    <Unit name=\"rad\">\n      <BaseUnit rad=\"1\" factor=\"0.5\"/>\n      \
             <DisplayUnit name=\"deg\" factor=\"2.0\"/>\n    </Unit>\n  </UnitDefinitions>\n"
        );
    }
}

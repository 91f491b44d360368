//! The parts of an FMI 3.0 `modelDescription.xml` and
//! `terminalsAndIcons.xml` that every model writes the same way: the root
//! element, one variable element, the model structure by value reference,
//! and the terminals. What FMI 3.0 writes as FMI 2.0 does (escaping,
//! numbers, the interface elements, units, log categories, the default
//! experiment) is [`crate::base::xml`]'s.

use std::fmt::Write;

use crate::base::variable::{Causality, ScalarType, Variability};
use crate::base::xml::escape;

/// The attributes of FMI 3.0's `<fmiModelDescription>` a model chooses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Header<'a> {
    /// `modelName`, also the `modelIdentifier` of the interfaces.
    pub model_identifier: &'a str,
    /// `instantiationToken` (the FMI 2.0 description's `guid`).
    pub instantiation_token: &'a str,
    /// `description` (escaped when written).
    pub description: &'a str,
    /// `author`.
    pub author: &'a str,
    /// `version`.
    pub version: &'a str,
    /// `copyright`.
    pub copyright: &'a str,
    /// `license`.
    pub license: &'a str,
    /// `generationTool`.
    pub generation_tool: &'a str,
}

/// The XML declaration and the opening `<fmiModelDescription
/// fmiVersion="3.0">` with one attribute to a line
/// (`variableNamingConvention="flat"`).
pub fn header(out: &mut String, h: &Header) {
    let _ = writeln!(
        out,
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="{}"
  instantiationToken="{}"
  description="{}"
  author="{}"
  version="{}"
  copyright="{}"
  license="{}"
  generationTool="{}"
  variableNamingConvention="flat">"#,
        h.model_identifier,
        h.instantiation_token,
        escape(h.description),
        escape(h.author),
        h.version,
        escape(h.copyright),
        h.license,
        escape(h.generation_tool),
    );
}

/// The element name of a variable of `t` (`Float64`, `Int32`, `Boolean`,
/// `String`).
pub const fn element(t: ScalarType) -> &'static str {
    super::variable::type_name(t)
}

/// One variable as FMI 3.0 writes it.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable<'a> {
    /// `name`.
    pub name: &'a str,
    /// `valueReference`.
    pub vr: u32,
    /// `description` (escaped when written).
    pub description: &'a str,
    /// The type of the element.
    pub scalar_type: ScalarType,
    /// `causality`; `None` for the independent variable.
    pub causality: Option<Causality>,
    /// `variability`.
    pub variability: Variability,
    /// Further attributes in order (`unit`, `min`, `derivative`, `start`
    /// ...), their values as written; a String's start goes to `string`.
    pub attributes: Vec<(&'static str, String)>,
    /// A String variable's start value (unescaped), written as its
    /// `<Start value="..."/>` child.
    pub string: Option<&'a str>,
}

/// The element of `v` in `<ModelVariables>`; a parameter is written
/// `initial="exact"`.
pub fn variable(out: &mut String, v: &Variable) {
    let causality = match v.causality {
        None => "independent",
        Some(c) => crate::base::xml::causality(c),
    };
    let _ = write!(
        out,
        "    <{} name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{causality}\" variability=\"{}\"",
        element(v.scalar_type),
        v.name,
        v.vr,
        escape(v.description),
        crate::base::xml::variability(v.variability)
    );
    if v.causality == Some(Causality::Parameter) {
        out.push_str(" initial=\"exact\"");
    }
    for (attribute, value) in &v.attributes {
        let _ = write!(out, " {attribute}=\"{value}\"");
    }
    match v.string {
        Some(text) => {
            let _ = writeln!(
                out,
                ">\n      <Start value=\"{}\"/>\n    </{}>",
                escape(text),
                element(v.scalar_type)
            );
        }
        None => out.push_str("/>\n"),
    }
}

/// `<ModelStructure>` by value reference: the outputs (each with the value
/// references it depends on directly), the continuous-state derivatives
/// and the initial unknowns.
pub fn model_structure(
    out: &mut String,
    outputs: &[(u32, Vec<u32>)],
    derivatives: &[u32],
    initial_unknowns: &[u32],
) {
    out.push_str("  <ModelStructure>\n");
    for (vr, deps) in outputs {
        let deps: Vec<String> = deps.iter().map(u32::to_string).collect();
        let _ = writeln!(
            out,
            "    <Output valueReference=\"{vr}\" dependencies=\"{}\"/>",
            deps.join(" ")
        );
    }
    for (element, list) in [
        ("ContinuousStateDerivative", derivatives),
        ("InitialUnknown", initial_unknowns),
    ] {
        for vr in list {
            let _ = writeln!(out, "    <{element} valueReference=\"{vr}\"/>");
        }
    }
    out.push_str("  </ModelStructure>\n");
}

/// The end of the model description, after [`model_structure`].
pub const END: &str = "</fmiModelDescription>\n";

/// A terminal of `terminalsAndIcons.xml`: a named group of variables
/// connected together (`terminalKind`, `matchingRule`, its members by
/// variable name).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Terminal<'a> {
    /// `name`.
    pub name: &'a str,
    /// `terminalKind`, a tool-defined kind.
    pub kind: &'a str,
    /// `matchingRule`: `plug` (members matched by their order and name),
    /// `bus` (by name, any subset) or `sequence` (by order).
    pub matching_rule: &'a str,
    /// `description` (escaped when written).
    pub description: &'a str,
    /// The variables, by name (the member name is the variable's).
    pub members: Vec<&'a str>,
}

/// The complete `terminalsAndIcons.xml` (FMI 3.0 section 2.5) with
/// `terminals`; one without members is left out.
pub fn terminals_and_icons(terminals: &[Terminal]) -> String {
    let mut out = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiTerminalsAndIcons fmiVersion=\"3.0\">\n  <Terminals>\n",
    );
    for t in terminals.iter().filter(|t| !t.members.is_empty()) {
        let _ = writeln!(
            out,
            "    <Terminal name=\"{}\" terminalKind=\"{}\" matchingRule=\"{}\" description=\"{}\">",
            t.name,
            t.kind,
            t.matching_rule,
            escape(t.description)
        );
        for m in &t.members {
            let _ = writeln!(
                out,
                "      <TerminalMemberVariable variableName=\"{m}\" memberName=\"{m}\" variableKind=\"signal\"/>"
            );
        }
        out.push_str("    </Terminal>\n");
    }
    out.push_str("  </Terminals>\n</fmiTerminalsAndIcons>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_string_start_is_a_child_and_the_independent_variable_has_its_causality() {
        let mut out = String::new();
        variable(
            &mut out,
            &Variable {
                name: "w",
                vr: 7,
                description: "a < b",
                scalar_type: ScalarType::String,
                causality: Some(Causality::Parameter),
                variability: Variability::Fixed,
                attributes: vec![],
                string: Some("0, 0; 1, 1"),
            },
        );
        assert_eq!(
            out,
            "    <String name=\"w\" valueReference=\"7\" description=\"a &lt; b\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\">\n      <Start value=\"0, 0; 1, 1\"/>\n    </String>\n"
        );
        let mut out = String::new();
        variable(
            &mut out,
            &Variable {
                name: "time",
                vr: 9,
                description: "t",
                scalar_type: ScalarType::Real,
                causality: None,
                variability: Variability::Continuous,
                attributes: vec![("unit", "s".into())],
                string: None,
            },
        );
        assert!(out.starts_with("    <Float64 name=\"time\""), "{out}");
        assert!(out.contains("causality=\"independent\""), "{out}");
    }

    #[test]
    fn an_empty_terminal_is_left_out() {
        let t = |name, members| Terminal {
            name,
            kind: "k",
            matching_rule: "bus",
            description: "d",
            members,
        };
        let text = terminals_and_icons(&[t("a", vec!["x", "y"]), t("b", vec![])]);
        assert!(text.contains("<Terminal name=\"a\""));
        assert!(!text.contains("name=\"b\""));
        assert_eq!(text.matches("TerminalMemberVariable").count(), 2);
    }
}

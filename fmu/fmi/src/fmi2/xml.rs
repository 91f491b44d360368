//! The parts of an FMI 2.0 `modelDescription.xml` that are FMI 2.0's own:
//! the root element, one `<ScalarVariable>` and the model structure (the
//! rest is [`crate::base::xml`]'s). Each appends to a `String`; a model
//! writes its description by calling them in the schema's order with its
//! own table.

use std::fmt::Write;

use crate::base::variable::{Causality, Variability};
use crate::base::xml::{causality, escape, variability};

/// The attributes of `<fmiModelDescription>` a model chooses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Header<'a> {
    /// `modelName`, also the `modelIdentifier` of the interfaces.
    pub model_identifier: &'a str,
    /// `guid`.
    pub guid: &'a str,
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
    /// `numberOfEventIndicators`.
    pub event_indicators: usize,
}

/// The XML declaration and the opening `<fmiModelDescription>` with one
/// attribute to a line (`variableNamingConvention="flat"`).
pub fn header(out: &mut String, h: &Header) {
    let _ = writeln!(
        out,
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="{}"
  guid="{}"
  description="{}"
  author="{}"
  version="{}"
  copyright="{}"
  license="{}"
  generationTool="{}"
  variableNamingConvention="flat"
  numberOfEventIndicators="{}">"#,
        h.model_identifier,
        h.guid,
        escape(h.description),
        escape(h.author),
        h.version,
        escape(h.copyright),
        h.license,
        escape(h.generation_tool),
        h.event_indicators
    );
}

/// One row of a model's table as the model description writes it.
#[derive(Clone, Debug, PartialEq)]
pub struct ScalarVariable<'a> {
    /// `name`.
    pub name: &'a str,
    /// `valueReference`.
    pub vr: u32,
    /// `description` (escaped when written).
    pub description: &'a str,
    /// `causality`; a parameter is written `initial="exact"`.
    pub causality: Causality,
    /// `variability`.
    pub variability: Variability,
    /// The type element's name: `Real`, `Integer`, `Boolean` or `String`.
    pub type_name: &'static str,
    /// The type element's attributes in order (`unit`, `min`, `start`
    /// ...), their values as written (escape text with [`escape`]).
    pub attributes: Vec<(&'static str, String)>,
}

/// `<ScalarVariable>` of `v`, the `index`-th (from 1) of
/// `<ModelVariables>`, after a comment giving the index.
pub fn scalar_variable(out: &mut String, index: usize, v: &ScalarVariable) {
    let _ = writeln!(out, "    <!-- index {index} -->");
    let _ = write!(
        out,
        "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
        v.name,
        v.vr,
        escape(v.description),
        causality(v.causality),
        variability(v.variability)
    );
    if v.causality == Causality::Parameter {
        out.push_str(" initial=\"exact\"");
    }
    let _ = write!(out, ">\n      <{}", v.type_name);
    for (attribute, value) in &v.attributes {
        let _ = write!(out, " {attribute}=\"{value}\"");
    }
    out.push_str("/>\n    </ScalarVariable>\n");
}

/// `<ModelStructure>`: the outputs (index, the indices they depend on
/// directly), the derivatives and the initial unknowns, by index from 1.
/// A list that is empty is left out, as the schema wants at least one
/// `<Unknown>` in each element written.
pub fn model_structure(
    out: &mut String,
    outputs: &[(usize, Vec<usize>)],
    derivatives: &[usize],
    initial_unknowns: &[usize],
) {
    out.push_str("  <ModelStructure>\n");
    if !outputs.is_empty() {
        out.push_str("    <Outputs>\n");
        for (i, deps) in outputs {
            let deps: Vec<String> = deps.iter().map(usize::to_string).collect();
            let _ = writeln!(
                out,
                "      <Unknown index=\"{i}\" dependencies=\"{}\"/>",
                deps.join(" ")
            );
        }
        out.push_str("    </Outputs>\n");
    }
    for (element, list) in [
        ("Derivatives", derivatives),
        ("InitialUnknowns", initial_unknowns),
    ] {
        if list.is_empty() {
            continue;
        }
        let _ = writeln!(out, "    <{element}>");
        for i in list {
            let _ = writeln!(out, "      <Unknown index=\"{i}\"/>");
        }
        let _ = writeln!(out, "    </{element}>");
    }
    out.push_str("  </ModelStructure>\n");
}

/// The end of the model description, after [`model_structure`].
pub const END: &str = "</fmiModelDescription>\n";

#[cfg(test)]
mod tests {
    use super::*;
    use crate::base::xml::real;

    #[test]
    fn one_scalar_variable_with_its_type_element() {
        let mut out = String::new();
        scalar_variable(
            &mut out,
            2,
            &ScalarVariable {
                name: "k",
                vr: 7,
                description: "gain \"k\" < 1",
                causality: Causality::Parameter,
                variability: Variability::Fixed,
                type_name: "Real",
                attributes: vec![("unit", "1/s".into()), ("start", real(0.5))],
            },
        );
        assert_eq!(
            out,
            "    <!-- index 2 -->\n    <ScalarVariable name=\"k\" valueReference=\"7\" \
             description=\"gain &quot;k&quot; &lt; 1\" causality=\"parameter\" variability=\"fixed\" \
             initial=\"exact\">\n      <Real unit=\"1/s\" start=\"0.5\"/>\n    </ScalarVariable>\n"
        );
    }

    #[test]
    fn empty_lists_of_the_model_structure_are_left_out() {
        let mut out = String::new();
        model_structure(&mut out, &[(3, vec![1, 2])], &[], &[3]);
        assert_eq!(
            out,
            "  <ModelStructure>\n    <Outputs>\n      <Unknown index=\"3\" dependencies=\"1 2\"/>\n    \
             </Outputs>\n    <InitialUnknowns>\n      <Unknown index=\"3\"/>\n    </InitialUnknowns>\n  \
             </ModelStructure>\n"
        );
    }
}

//! The type of a row of the variable table ([`super::variables::VARIABLES`]):
//! a variable's declared type, causality, variability, unit, start, bounds
//! and description.

use std::borrow::Cow;

use super::choices::Choices;
use fmi_layer::base::variable::{Access, Causality, ScalarType, Value, Variability};

/// Declared type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// fmi2Real.
    Real,
    /// fmi2Integer selecting one of `choices`, numbered from 1.
    Choice(&'static Choices),
    /// fmi2Boolean.
    Boolean,
    /// fmi2Integer counting something (an output), no choices.
    Count,
    /// fmi2String, with its start value; the text is held apart from the
    /// numbers (`Values::text`).
    Text(&'static str),
}

impl Kind {
    /// The `fmi2Get*`/`fmi2Set*` type that reaches the variable.
    pub const fn scalar_type(self) -> ScalarType {
        match self {
            Kind::Real => ScalarType::Real,
            Kind::Choice(_) => ScalarType::Integer,
            Kind::Boolean => ScalarType::Boolean,
            Kind::Count => ScalarType::Integer,
            Kind::Text(_) => ScalarType::String,
        }
    }
}

/// One model variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Var {
    /// Name in the model description.
    pub name: &'static str,
    /// Value reference (equal to the row's index in
    /// [`VARIABLES`](super::variables::VARIABLES)).
    pub vr: u32,
    /// Declared type.
    pub kind: Kind,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Unit name from [`UNITS`](super::units::UNITS), if any.
    pub unit: Option<&'static str>,
    /// Display unit of `unit` (from its
    /// [`Unit::display`](fmi_layer::base::xml::Unit::display)) in which tools
    /// should show the value, if not the unit itself.
    pub display_unit: Option<&'static str>,
    /// Start value; outputs have none (initial = "calculated").
    pub start: Option<Value>,
    /// Lower bound, if any (values below are refused).
    pub min: Option<f64>,
    /// Upper bound, if any (values above are refused).
    pub max: Option<f64>,
    /// Description; a [`Kind::Choice`] variable's values are appended by
    /// [`Var::full_description`].
    pub description: &'static str,
}

impl Var {
    /// The description as the model description gives it: for a selector,
    /// followed by its values (`reference trajectory: 1 circle, ...`).
    pub fn full_description(&self) -> Cow<'static, str> {
        match self.kind {
            Kind::Choice(c) => Cow::Owned(c.description()),
            _ => Cow::Borrowed(self.description),
        }
    }

    /// What the FMI layer checks access against.
    pub const fn access(&self) -> Access {
        Access {
            name: self.name,
            scalar_type: self.kind.scalar_type(),
            causality: self.causality,
            variability: self.variability,
        }
    }
}

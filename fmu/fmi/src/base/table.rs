//! The one type of a model's variable table, which both standards' model
//! descriptions are written from ([`crate::fmi2::describe`],
//! [`crate::fmi3::describe`]): a row per variable with its declared type,
//! causality, variability, unit, start, bounds and description; what a
//! model description says of the model beside its variables
//! ([`Description`]); and the metadata every FMU of the workspace shares.

use std::borrow::Cow;

use super::capabilities::Capabilities;
use super::choices::Choices;
use super::variable::{Access, Causality, ScalarType, Value, Variability};
use super::xml::Unit;

/// The FMUs' version, the workspace's (`version` in the model
/// description).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// The FMUs' license, the workspace's SPDX expression.
pub const LICENSE: &str = env!("CARGO_PKG_LICENSE");

/// `author` in the model description: the workspace's authors.
pub const AUTHOR: &str = env!("CARGO_PKG_AUTHORS");

/// `copyright` in the model description.
pub const COPYRIGHT: &str = concat!("Copyright 2026 ", env!("CARGO_PKG_AUTHORS"));

/// Declared type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// fmi2Real.
    Real,
    /// fmi2Integer selecting one of `choices`, numbered from 1.
    Choice(&'static Choices),
    /// fmi2Boolean.
    Boolean,
    /// fmi2Integer counting something (an output), no choices, from
    /// [`Var::min`] to [`Var::max`].
    Count,
    /// fmi2String, with its start value.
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
    /// Value reference (in the models of this layer, the row's index in
    /// its table).
    pub vr: u32,
    /// Declared type.
    pub kind: Kind,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Unit name, one of the model description's units, if any.
    pub unit: Option<&'static str>,
    /// Display unit of `unit` (from its
    /// [`Unit::display`](super::xml::Unit::display)) in which tools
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

/// The continuous states of model exchange as a model description gives
/// them: the value references of the states and of their derivatives, and
/// the states' nominal values, in the same order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct States<'a> {
    /// Value references of the states.
    pub states: &'a [u32],
    /// Value references of their derivatives.
    pub derivatives: &'a [u32],
    /// Nominal values of the states (each in its state's unit).
    pub nominals: &'a [f64],
}

impl States<'_> {
    /// No continuous states (a co-simulation-only model).
    pub const NONE: States<'static> = States {
        states: &[],
        derivatives: &[],
        nominals: &[],
    };

    /// The position among the states of the state `vr`, if it is one.
    pub fn state(&self, vr: u32) -> Option<usize> {
        self.states.iter().position(|&s| s == vr)
    }

    /// The position among the states of the state whose derivative `vr`
    /// is, if it is one.
    pub fn derivative_of(&self, vr: u32) -> Option<usize> {
        self.derivatives.iter().position(|&d| d == vr)
    }
}

/// What a model description says of a model: its identity, interfaces,
/// units, default experiment, variables, states and dependencies. Each
/// standard's writer makes its `modelDescription.xml` of it.
pub struct Description<'a> {
    /// `modelIdentifier`, the shared library's base name.
    pub model_identifier: &'a str,
    /// FMI 2.0's `guid`, FMI 3.0's `instantiationToken`.
    pub guid: &'a str,
    /// One line on the model.
    pub description: &'a str,
    /// `generationTool` (the generating crate and its version).
    pub generation_tool: &'a str,
    /// The capability flags of both interfaces.
    pub capabilities: &'a Capabilities,
    /// Whether the model has model exchange (else co-simulation only).
    pub model_exchange: bool,
    /// The unit definitions, in their order.
    pub units: &'a [Unit],
    /// The default experiment's start time, stop time and step size, s.
    pub experiment: (f64, f64, f64),
    /// The variable table, indexed by value reference.
    pub variables: &'a [Var],
    /// The continuous states ([`States::NONE`] without model exchange).
    pub states: States<'a>,
    /// The inputs (by name) an output depends on directly.
    pub direct_inputs: fn(&Var) -> &'static [&'static str],
    /// FMI 3.0's independent variable `time`: its value reference.
    pub time_vr: u32,
}

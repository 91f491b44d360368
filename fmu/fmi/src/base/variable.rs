//! What the FMI layer knows of a model's variables: their type, causality
//! and variability (which decide who may set them when), and typed values.

use std::ffi::c_int;

use super::error::FmuError;

/// Base type of a variable, as the `fmi2Get*`/`fmi2Set*` function that
/// reaches it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ScalarType {
    /// `fmi2Real`.
    Real,
    /// `fmi2Integer` (also enumerations).
    Integer,
    /// `fmi2Boolean`.
    Boolean,
    /// `fmi2String`.
    String,
}

impl ScalarType {
    /// The type's name in the standard.
    pub fn name(self) -> &'static str {
        match self {
            ScalarType::Real => "Real",
            ScalarType::Integer => "Integer",
            ScalarType::Boolean => "Boolean",
            ScalarType::String => "String",
        }
    }
}

/// A typed value of a Real, Integer or Boolean variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    /// A Real.
    Real(f64),
    /// An Integer or enumeration item.
    Integer(i32),
    /// A Boolean.
    Boolean(bool),
}

impl Value {
    /// The base type of the value.
    pub fn scalar_type(self) -> ScalarType {
        match self {
            Value::Real(_) => ScalarType::Real,
            Value::Integer(_) => ScalarType::Integer,
            Value::Boolean(_) => ScalarType::Boolean,
        }
    }
}

/// FMI causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Set before initialization (fixed) or between steps (tunable).
    Parameter,
    /// Set by the master between steps.
    Input,
    /// Computed by the FMU.
    Output,
    /// Computed by the FMU and not an output: model-exchange states that
    /// are not outputs, and the state derivatives.
    Local,
}

impl Causality {
    /// Whether the FMU computes the variable (output or local): it has no
    /// start value and cannot be set.
    pub const fn computed(self) -> bool {
        matches!(self, Causality::Output | Causality::Local)
    }
}

/// FMI variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Constant after initialization.
    Fixed,
    /// May change between steps.
    Tunable,
    /// Continuous-time.
    Continuous,
    /// Changes only at communication points.
    Discrete,
}

/// The part of a variable's declaration that the FMI layer checks access
/// against.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Access {
    /// Name in the model description.
    pub name: &'static str,
    /// Base type.
    pub scalar_type: ScalarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
}

/// A C type that a getter or setter (`fmi2GetReal`, `fmi3SetInt32`, ...)
/// moves: the conversions
/// between it and [`Value`], so that get and set are written once for the
/// three numeric types (strings have their own pair, `api::get_string`
/// and `api::set_string`, since the instance owns what it returns).
pub trait Scalar: Copy {
    /// The variables this C type reaches.
    const TYPE: ScalarType;
    /// The value a host passes in, checked (`vr` names it in a message).
    fn to_value(self, vr: u32) -> Result<Value, FmuError>;
    /// The C form of `v`, or `None` when `v` is not of this type.
    fn from_value(v: Value) -> Option<Self>;
}

impl Scalar for f64 {
    const TYPE: ScalarType = ScalarType::Real;
    fn to_value(self, _vr: u32) -> Result<Value, FmuError> {
        Ok(Value::Real(self))
    }
    fn from_value(v: Value) -> Option<Self> {
        match v {
            Value::Real(x) => Some(x),
            _ => None,
        }
    }
}

/// `fmi2Integer` and `fmi3Int32`, an `int` in C (FMI 2.0's `fmi2Boolean`
/// is one too: its side is `fmi2::variable::Boolean`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(transparent)]
pub struct Integer(pub c_int);

impl Scalar for Integer {
    const TYPE: ScalarType = ScalarType::Integer;
    fn to_value(self, _vr: u32) -> Result<Value, FmuError> {
        Ok(Value::Integer(self.0))
    }
    fn from_value(v: Value) -> Option<Self> {
        match v {
            Value::Integer(k) => Some(Integer(k)),
            _ => None,
        }
    }
}

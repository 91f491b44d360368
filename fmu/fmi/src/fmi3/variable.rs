//! FMI 3.0's names of the variable types and its `bool` Boolean, moved by
//! the FMI 2.0 layer's generic get and set ([`crate::base::variable::Scalar`]).

use super::types::{Fmi3Boolean, FMI3_FALSE, FMI3_TRUE};
use crate::base::error::FmuError;
use crate::base::variable::{Scalar, ScalarType, Value};

/// The FMI 3.0 type of the variables of a [`ScalarType`]: a Real is a
/// `Float64`, an Integer an `Int32`.
pub const fn type_name(t: ScalarType) -> &'static str {
    match t {
        ScalarType::Real => "Float64",
        ScalarType::Integer => "Int32",
        ScalarType::Boolean => "Boolean",
        ScalarType::String => "String",
    }
}

/// `fmi3Boolean` as its byte: only `fmi3True` (1) and `fmi3False` (0) are
/// accepted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(transparent)]
pub struct Bool(pub Fmi3Boolean);

impl Scalar for Bool {
    const TYPE: ScalarType = ScalarType::Boolean;
    fn to_value(self, vr: u32) -> Result<Value, FmuError> {
        match self.0 {
            FMI3_TRUE => Ok(Value::Boolean(true)),
            FMI3_FALSE => Ok(Value::Boolean(false)),
            x => Err(FmuError::refused(format!(
                "value {x} for value reference {vr} is neither true (1) nor false (0)"
            ))),
        }
    }
    fn from_value(v: Value) -> Option<Self> {
        match v {
            Value::Boolean(b) => Some(Bool(super::types::flag(b))),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_boolean_byte_other_than_0_and_1_is_refused() {
        assert_eq!(Bool(1).to_value(3), Ok(Value::Boolean(true)));
        assert_eq!(Bool(0).to_value(3), Ok(Value::Boolean(false)));
        let e = Bool(2).to_value(36).unwrap_err();
        assert_eq!(
            e.message,
            "value 2 for value reference 36 is neither true (1) nor false (0)"
        );
        assert_eq!(Bool::from_value(Value::Boolean(true)), Some(Bool(1)));
        assert_eq!(Bool::from_value(Value::Real(1.0)), None);
    }
}

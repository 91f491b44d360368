//! FMI 2.0's Boolean as its functions pass it: an `int`, of which only
//! `fmi2True` and `fmi2False` are accepted.

use super::types::{Fmi2Boolean, FMI2_FALSE, FMI2_TRUE};
use crate::base::error::FmuError;
use crate::base::variable::{Scalar, ScalarType, Value};

/// The Boolean side of `int`: only `fmi2True` and `fmi2False` are accepted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(transparent)]
pub struct Boolean(pub Fmi2Boolean);

impl Scalar for Boolean {
    const TYPE: ScalarType = ScalarType::Boolean;
    fn to_value(self, vr: u32) -> Result<Value, FmuError> {
        match self.0 {
            FMI2_TRUE => Ok(Value::Boolean(true)),
            FMI2_FALSE => Ok(Value::Boolean(false)),
            x => Err(FmuError::refused(format!(
                "value {x} for value reference {vr} is neither fmi2True (1) nor fmi2False (0)"
            ))),
        }
    }
    fn from_value(v: Value) -> Option<Self> {
        match v {
            Value::Boolean(b) => Some(Boolean(if b { FMI2_TRUE } else { FMI2_FALSE })),
            _ => None,
        }
    }
}

#![doc = include_str!("../README.md")]

pub mod exports;
pub mod model;
pub mod variables;
pub mod xml;

pub use variables::{GUID, MODEL_IDENTIFIER};

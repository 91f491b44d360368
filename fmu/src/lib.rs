#![doc = include_str!("../README.md")]

pub mod exports;
pub mod exports_me;
pub mod fmi2;
pub mod model;

pub use model::variables::{GUID, MODEL_IDENTIFIER};

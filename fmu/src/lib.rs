#![doc = include_str!("../README.md")]

pub mod exports;
pub mod exports3;
pub mod model;

pub use model::variables::{GUID, MODEL_IDENTIFIER};

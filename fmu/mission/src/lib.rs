#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]

pub mod describe;
pub mod exports;
pub mod exports3;
pub mod model;
pub mod table;

pub use table::variables::{GUID, MODEL_IDENTIFIER};

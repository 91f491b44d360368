#![doc = include_str!("../README.md")]

pub mod exports;
pub mod fmi2;
pub mod model;

pub use model::GUID;

/// `modelIdentifier` and base name of the shared library.
pub const MODEL_IDENTIFIER: &str = "AuvTracking";

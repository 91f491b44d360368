#![doc = include_str!("../README.md")]

pub mod ffi;
pub mod instance;
pub mod logger;
pub mod serialize;
pub mod variables;
pub mod xml;

pub use logger::LOG_CATEGORIES;

/// `modelIdentifier` and base name of the shared library.
pub const MODEL_IDENTIFIER: &str = "AuvTracking";

/// GUID of this model interface; changes whenever the variables change.
pub const GUID: &str = "{a3f23dfc-4738-4aed-84d6-0b490266333b}";

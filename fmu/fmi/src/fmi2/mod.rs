//! A generic FMI 2.0 layer for co-simulation and model exchange: everything the standard asks of
//! every FMU, over any [`Model`]. It knows nothing of the AUV.
//!
//! From the bottom up: the C types and status codes ([`types`]); errors
//! ([`error`]); the logger and its categories ([`logger`]); the state
//! machine ([`machine`]); variable access rules and typed values
//! ([`variable`]); the capability flags ([`capabilities`]); the [`Model`]
//! trait; saved FMU states ([`store`]) and their byte envelope
//! ([`serial`]); C array and string views ([`cabi`]);
//! the instance and the guard each call runs through ([`component`]); and
//! the functions of the standard written once over a model ([`api`],
//! [`state_api`] for the FMU states and [`me_api`] for model exchange).

pub mod api;
pub mod cabi;
pub mod capabilities;
pub mod check;
pub mod choices;
pub mod component;
pub mod error;
pub mod exports;
pub mod logger;
pub mod machine;
pub mod me_api;
pub mod model;
pub mod serial;
pub mod state_api;
pub mod store;
pub mod types;
pub mod variable;
pub mod xml;

pub use capabilities::Capabilities;
pub use error::{FmuError, Severity};
pub use logger::{Category, Logger, LOG_CATEGORIES};
pub use machine::{Call, Interface, ModelState};
pub use model::{CompletedStep, EventInfo, Model, StepOutcome, Warnings};
pub use types::Status;
pub use variable::{Access, Causality, ScalarType, Value, Variability};

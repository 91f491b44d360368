//! What both standards share, over any [`Model`](model::Model): the layer
//! below [`crate::fmi2`] and [`crate::fmi3`], which import it and never
//! each other. It knows nothing of the AUV.
//!
//! From the bottom up: the C types both standards pass alike ([`types`]);
//! errors ([`error`]); the logger and its categories ([`logger`]); the
//! state machine ([`machine`]); variable access rules and typed values
//! ([`variable`]); the capability flags ([`capabilities`]); the
//! [`Model`](model::Model) trait ([`model`]); saved FMU states ([`store`])
//! and their byte envelope ([`serial`]); C array and string views
//! ([`cabi`]); the instance, its handle and the guard each call runs
//! through ([`component`]); the operations both standards share, each told
//! its function's name ([`api`], [`state_api`] for the FMU states and
//! [`me_api`] for model exchange); and what every model description,
//! documentation page and model share ([`xml`], [`check`], [`choices`]).

pub mod api;
pub mod cabi;
pub mod capabilities;
pub mod check;
pub mod choices;
pub mod component;
pub mod error;
#[doc(hidden)]
pub mod export;
pub mod logger;
pub mod machine;
pub mod me_api;
pub mod model;
pub mod serial;
pub mod state_api;
pub mod store;
pub mod table;
pub mod types;
pub mod variable;
pub mod xml;

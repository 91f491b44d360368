//! The FMI 2.0 layer for co-simulation and model exchange, over any
//! [`Model`](crate::base::model::Model) of [`crate::base`]: what is FMI
//! 2.0's own. It knows nothing of the AUV, and nothing of FMI 3.0.
//!
//! The C types and constants of its headers ([`types`]); its `int`
//! Boolean ([`variable`]); the functions whose form is its own ([`api`]:
//! `fmi2Instantiate`, `fmi2SetupExperiment`, `fmi2DoStep`, the status
//! inquiries; [`me_api`]: `fmi2NewDiscreteStates`,
//! `fmi2CompletedIntegratorStep`); its model description's own parts
//! ([`xml`]); and the macro writing every exported function ([`exports`]),
//! which binds the shared functions of [`crate::base`] under FMI 2.0's
//! names.

pub mod api;
pub mod describe;
pub mod exports;
pub mod me_api;
pub mod types;
pub mod variable;
pub mod xml;

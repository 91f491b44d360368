//! The FMI 3.0 layer for co-simulation and model exchange, over the same
//! [`Model`](crate::base::model::Model) as the FMI 2.0 layer, so that a
//! model is written once for both standards. It knows nothing of the AUV,
//! and imports nothing of [`crate::fmi2`].
//!
//! What both standards share is [`crate::base`]'s and used as it is: the
//! model trait, errors, typed values and access rules, the instance
//! ([`Component`](crate::base::component::Component)) with its guard
//! (catch_unwind, the state check, error logging), the store of saved FMU
//! states and their byte envelope, and the functions both standards have,
//! each told FMI 3.0's name. The states of FMI 3.0's machines that an FMU
//! without clocks, event mode in co-simulation or configuration mode
//! reaches are those of FMI 2.0 (FMI 3.0's `StepMode` is FMI 2.0's
//! `StepComplete`), so the masks of
//! [`Call::allowed_in`](crate::base::machine::Call::allowed_in) decide
//! legality for both.
//!
//! Added here: the C types of FMI 3.0 ([`types`]), its `bool` Boolean
//! ([`variable`]), the capability flags as FMI 3.0 names them
//! ([`capabilities`]), the functions whose form is FMI 3.0's own ([`api`]:
//! instantiation, initialization with the experiment, `fmi3DoStep`,
//! `fmi3UpdateDiscreteStates`, `fmi3CompletedIntegratorStep`, the getters
//! and setters with `nValues` and the independent variable time, the types
//! and features this layer refuses) and the macro writing every exported
//! function ([`exports`]).

pub mod api;
pub mod capabilities;
pub mod describe;
pub mod exports;
pub mod refusals;
pub mod types;
pub mod variable;
pub mod xml;

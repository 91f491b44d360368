//! A saved FMU state of the AUV model.

use auv_core::Snapshot;

use super::values::Values;

/// Everything `fmi2GetFMUstate` saves of the model. Outputs are not saved:
/// they are a function of the rest and are recomputed when read.
#[derive(Clone, Debug, PartialEq)]
pub struct AuvState {
    /// Every value (outputs as last computed; they are not serialized).
    pub values: Values,
    /// Communication time, s.
    pub time: f64,
    /// `startTime` of the experiment, s.
    pub start_time: f64,
    /// `stopTime`, if defined, s.
    pub stop_time: Option<f64>,
    /// The simulation's clock and state, once initialized.
    pub sim: Option<Snapshot>,
    /// The path parameter (s) at which the external reference's segment
    /// was given (its inputs are in `values`); 0 without one.
    pub reference_start: f64,
    /// Whether a thruster was at its limit.
    pub saturated: bool,
    /// The variables the host set before initialization ended, bit `vr`.
    pub set_by_host: u128,
}

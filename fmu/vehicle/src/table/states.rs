//! The continuous states of model exchange as the model description and the
//! model both give them: their number and nominal values.

use auv_core::sim::STATE_LEN;

/// Number of continuous states.
pub const NX: usize = STATE_LEN;

/// Nominal values of the states (m, m, rad, m/s, m/s, rad/s, rad, N, N,
/// N m, N, N, N m, m/s, m/s): the size of a typical value, for the
/// solver's absolute tolerance.
pub const NOMINALS: [f64; NX] = [
    10.0, 10.0, 1.0, 1.0, 1.0, 1.0, 1.0, 10.0, 10.0, 10.0, 10.0, 10.0, 10.0, 1.0, 1.0,
];

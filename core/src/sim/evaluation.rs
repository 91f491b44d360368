//! What one evaluation of the closed loop yields for the outputs
//! ([`Eval`]) and the evaluation a simulation keeps at its current time
//! and state ([`Kept`]).

use crate::error::ControlError;
use crate::thruster::Allocation;

use super::state::State;

/// One evaluation of the closed loop: the state derivative and what the
/// outputs need.
#[derive(Clone, Copy, Debug)]
pub(super) struct Eval {
    pub(super) x_dot: State,
    /// `x_d`, `y_d` (m), `psi_d` (rad), `ubar_d` (m/s) and `rbar_d`
    /// (rad/s) of the reference.
    pub(super) reference: [f64; 5],
    /// `x_e`, `y_e` (m), `psi - psi_d` and `psi_e` (rad), eqs. (13), (16).
    pub(super) errors: [f64; 4],
    /// `D_r` and the denominator of eq. (6) (m/s); NaN in open loop.
    pub(super) margins: [f64; 2],
    pub(super) alloc: Allocation,
    /// The observer's estimate (C1), N, N, N m; 0 unless compensated.
    pub(super) tau_hat: [f64; 3],
}

/// The closed loop evaluated at time `t` (s) and the current state.
#[derive(Clone, Copy, Debug)]
pub(super) struct Kept {
    pub(super) t: f64,
    /// The state it was evaluated at, to check that it is the current one
    /// (debug builds).
    pub(super) x: State,
    pub(super) eval: Result<Eval, ControlError>,
}

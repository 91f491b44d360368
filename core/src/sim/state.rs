//! The closed loop's state vector, [`State`], and the names of its
//! entries. A leaf: it names no other module of the simulation.

use nalgebra::SVector;

/// Number of closed-loop states.
pub const STATE_LEN: usize = 15;

/// Closed-loop state, all 15 entries ([`STATE_NAMES`]):
/// `[x, y, psi, u, v, r, delta, z_u, z_v, z_r, b_u, b_v, b_r, c_x, c_y]`
/// (m, m, rad, m/s, m/s, rad/s, rad, N, N, N m, N, N, N m, m/s, m/s): the
/// plant's pose and velocity (eqs. 1-2), the law's `delta` (eq. 6), the
/// disturbance observer of the compensated law (C2), and its extension
/// (C10-C11): the integral part `b` of the estimate and the estimated
/// earth-fixed current `c_hat`. The observer's entries are zero and
/// constant for the other modes, its extension's also while the extension
/// is off.
pub type State = SVector<f64, STATE_LEN>;

/// Names of the entries of [`State`].
pub const STATE_NAMES: [&str; STATE_LEN] = [
    "x", "y", "psi", "u", "v", "r", "delta", "z_u", "z_v", "z_r", "b_u", "b_v", "b_r", "c_x", "c_y",
];

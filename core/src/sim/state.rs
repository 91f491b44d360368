//! The closed loop's state vector, [`State`], and the names of its
//! entries. A leaf: it names no other module of the simulation.

use nalgebra::SVector;

/// Number of closed-loop states.
pub const STATE_LEN: usize = 15;

/// Closed-loop state `[x, y, psi, u, v, r, delta, z_u, z_v, z_r]` (m, m,
/// rad, m/s, m/s, rad/s, rad, N, N, N m): the plant, the law's `delta`
/// (eq. 6) and the disturbance observer of the compensated law (C2; zero
/// and constant for the other modes).
pub type State = SVector<f64, STATE_LEN>;

/// Names of the entries of [`State`].
pub const STATE_NAMES: [&str; STATE_LEN] = [
    "x", "y", "psi", "u", "v", "r", "delta", "z_u", "z_v", "z_r", "b_u", "b_v", "b_r", "c_x", "c_y",
];

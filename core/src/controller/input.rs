//! What one evaluation of the law reads: the instant and the state it is
//! evaluated at ([`Input`]), what the compensated law adds
//! ([`Compensation`]) and, for the stages, the controller's settings and
//! vehicle constants beside them ([`Context`]).

use nalgebra::Vector3;

use crate::reference::frame::PathFrame;

use super::gains::Gains;
use super::vehicle::VehicleConstants;

/// What the compensated law adds to the paper's (docs/compensated.md): the
/// disturbance estimate it cancels and the fade-in of the sway correction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Compensation {
    /// The clipped estimate `[X_c, Y_c, N_c]` of the body-frame disturbance
    /// (C4), N, N, N m.
    pub tau: [f64; 3],
    /// `sigma(U)` of (C8), dimensionless, and its time rate, 1/s.
    pub sigma: f64,
    /// Time rate of `sigma`, 1/s.
    pub sigma_dot: f64,
}

/// What the law is evaluated at.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Input<'a> {
    /// Time, s.
    pub(crate) t: f64,
    /// Pose `eta = [x, y, psi]`, m, m, rad.
    pub(crate) eta: &'a Vector3<f64>,
    /// `sin(psi)` and `cos(psi)` of the heading `eta[2]`.
    pub(crate) sp: f64,
    pub(crate) cp: f64,
    /// Body velocity `nu = [u, v, r]`, m/s, m/s, rad/s.
    pub(crate) nu: &'a Vector3<f64>,
    /// The controller state `delta` (eq. 6), rad.
    pub(crate) delta: f64,
    /// The reference frame at `t`.
    pub(crate) f: &'a PathFrame,
    /// For the compensated law, what it adds; `None` for the paper's law.
    pub(crate) comp: Option<&'a Compensation>,
}

/// What every stage of one evaluation of the law reads: the controller's
/// gains and settings, the vehicle constants and the input.
#[derive(Clone, Copy, Debug)]
pub(super) struct Context<'a> {
    /// The gains.
    pub(super) gains: &'a Gains,
    /// [`crate::Controller::d_r_min`], dimensionless.
    pub(super) d_r_min: f64,
    /// [`crate::Controller::delta_den_min`], m/s.
    pub(super) delta_den_min: f64,
    /// [`crate::Controller::exact_rates`].
    pub(super) exact_rates: bool,
    /// The vehicle constants of [`crate::Controller::coeffs`].
    pub(super) k: &'a VehicleConstants,
    /// What the law is evaluated at.
    pub(super) input: Input<'a>,
}

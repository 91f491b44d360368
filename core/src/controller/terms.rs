//! What one evaluation of the law reports.

/// Everything the law computes at one instant: the controls, the margins,
/// and the intermediate quantities of eqs. (6)-(20).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ControlTerms {
    /// Surge force `tau_u` (eq. 12), N.
    pub tau_u: f64,
    /// Yaw moment `tau_r` (eq. 12), N m.
    pub tau_r: f64,
    /// New surge control `taubar_u` (eq. 19), m/s².
    pub taubar_u: f64,
    /// New yaw control `taubar_r` (eq. 19), rad/s².
    pub taubar_r: f64,
    /// `d delta / dt` (eq. 6), rad/s.
    pub delta_dot: f64,
    /// `d² delta / dt²`, rad/s².
    pub delta_ddot: f64,
    /// Margin `D_r = 1 - K2 (alpha u_d - gamma) / (beta Delta²)` (eq. 20).
    pub d_r: f64,
    /// Denominator of (6), `u_d cos(delta)(1 - alpha) + gamma`, m/s.
    pub delta_den: f64,
    /// Tangential error `x_e` of the transformed point (eq. 13), m.
    pub x_e: f64,
    /// Cross-track error `y_e` of the transformed point (eq. 13), m.
    pub y_e: f64,
    /// Heading error `psibar_e = psi - psi_d` (eq. 13), rad, in (-pi, pi].
    pub psibar_e: f64,
    /// Modified heading error `psi_e = psibar_e + delta` (eq. 16), rad.
    pub psi_e: f64,
    /// Sway velocity error `v_e = vbar - v_d` (eq. 16), m/s.
    pub v_e: f64,
    /// Desired surge velocity `u_d = U cos(delta)`, m/s.
    pub u_d: f64,
    /// Desired transformed sway velocity `v_d = U sin(delta)`, m/s.
    pub v_d: f64,
    /// Desired yaw rate `r_d = rbar_d - delta_dot`, rad/s.
    pub r_d: f64,
    /// `d r_d / dt`, rad/s².
    pub r_d_dot: f64,
    /// Virtual surge control `alpha_u = -K1 x_e + u_d` (eq. 20), m/s.
    pub alpha_u: f64,
    /// Surge error `u_e = u - alpha_u` (eq. 20), m/s.
    pub u_e: f64,
    /// `z1 = y_e + v_e / beta` (eq. 20), m.
    pub z1: f64,
    /// `z2 = psi_e - alpha_psi` (eq. 20), rad.
    pub z2: f64,
    /// `alpha_psi = -asin(K2 z1 / Delta)` (eq. 20), rad.
    pub alpha_psi: f64,
    /// Virtual yaw control `alpha_r` (eq. 20), rad/s.
    pub alpha_r: f64,
    /// `d alpha_r / dt`, rad/s².
    pub alpha_r_dot: f64,
    /// Yaw-rate error `r_e = r - r_d - alpha_r` (eq. 20), rad/s.
    pub r_e: f64,
    /// `beta` of eq. (9) at the measured sway velocity, 1/s.
    pub beta: f64,
    /// `gamma` of eq. (9) at the measured sway velocity and yaw rate, m/s.
    pub gamma: f64,
}

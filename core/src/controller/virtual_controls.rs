//! Stage four of the law: the virtual controls of eq. (20) and the margin
//! `D_r`.

use crate::error::{ControlError, Margin};
use crate::math;

use super::angle::wrap_angle;
use super::desired::Desired;
use super::errors::Errors;
use super::input::{Context, Input};
use super::transform::Transformed;

/// The virtual controls of eq. (20) and the terms their derivatives need.
#[derive(Clone, Copy, Debug)]
pub(super) struct Virtual {
    /// `alpha_u = -K1 x_e + u_d` (m/s), `u_e = u - alpha_u` (m/s),
    /// `d alpha_u/dt` (m/s²).
    pub(super) alpha_u: f64,
    pub(super) u_e: f64,
    pub(super) alpha_u_dot: f64,
    /// `z1 = y_e + v_e/beta` (m), `w = 1/Delta²`,
    /// `alpha_psi = -asin(K2 z1/Delta)` and `z2 = psi_e - alpha_psi` (rad).
    pub(super) z1: f64,
    pub(super) w: f64,
    pub(super) alpha_psi: f64,
    pub(super) z2: f64,
    /// `alpha u_d - gamma` (m/s) and `D_r = 1 - K2 slope w/beta`.
    pub(super) slope: f64,
    pub(super) d_r: f64,
    /// `B = u_d sin(psi_e) - v_d (cos(psi_e) - 1)` (m/s) and its rate.
    pub(super) b: f64,
    pub(super) b_dot: f64,
    /// `1/sqrt(1 + z2²)³`.
    pub(super) inv_root3: f64,
    /// `1/D_r`.
    pub(super) inv_d_r: f64,
    /// `alpha_r = A/D_r` (rad/s) and `r_e = r - r_d - alpha_r` (rad/s).
    pub(super) alpha_r: f64,
    pub(super) r_e: f64,
}

/// Virtual controls of eq. (20): surge `alpha_u`, heading `alpha_psi`,
/// yaw rate `alpha_r`, with the margin `D_r` (refused below
/// [`Controller::d_r_min`](crate::Controller::d_r_min)).
#[inline(always)]
pub(super) fn virtual_controls(
    cx: &Context<'_>,
    tr: &Transformed,
    d: &Desired,
    e: &Errors,
) -> Result<Virtual, ControlError> {
    let k = cx.k;
    let Input { t, nu, .. } = cx.input;
    let g = cx.gains;
    let k2 = g.k2;
    let (u, r) = (nu[0], nu[2]);
    let beta = tr.beta;

    // Surge: alpha_u = -K1 x_e + u_d.
    let alpha_u = -g.k1 * tr.x_e + d.u_d;
    let u_e = u - alpha_u;
    let alpha_u_dot = -g.k1 * e.x_e_dot + d.u_d_dot;

    // Cross-track and heading.
    let z1 = tr.y_e + e.v_e * tr.inv_beta;
    let w = 1.0 / (1.0 + k2 * k2 * z1 * z1); // 1/Delta²
    let alpha_psi = -libm::atan(k2 * z1); // = -asin(K2 z1 / Delta)

    // Wrapped like the heading errors; where |z2| crosses pi, alpha_r
    // jumps by 2 C1 pi / sqrt(1 + pi²) (the derivatives hold on either
    // side, and such an error is far outside the tracking regime).
    let z2 = wrap_angle(e.psi_e - alpha_psi);
    let slope = k.alpha * d.u_d - tr.gamma;
    let d_r = 1.0 - k2 * slope * w * tr.inv_beta;
    if d_r.is_nan() {
        return Err(ControlError::NonFinite { quantity: "D_r", t });
    }
    if d_r < cx.d_r_min {
        return Err(ControlError::MarginViolated {
            margin: Margin::DR,
            value: d_r,
            threshold: cx.d_r_min,
            t,
            u_d: d.u_d,
            k2_bound: beta / (w * slope),
            k2,
            numerator: 0.0,
            delta: cx.input.delta,
        });
    }

    // Yaw rate: alpha_r = A/D_r, A = -C1 z2/sqrt(1 + z2²) - K2/Delta² B.
    let b = d.u_d * e.spe - d.v_d * (e.cpe - 1.0);
    let b_dot = d.u_d_dot * e.spe + d.u_d * e.cpe * e.psi_e_dot - d.v_d_dot * (e.cpe - 1.0)
        + d.v_d * e.spe * e.psi_e_dot;
    // 1/sqrt(1 + z2²) as sqrt(1 + z2²)/(1 + z2²): the square root and
    // the division run side by side.
    let (one_z2, inv_one_z2) = (1.0 + z2 * z2, 1.0 / (1.0 + z2 * z2));
    let inv_root = math::sqrt(one_z2) * inv_one_z2;
    let a = -g.c1 * z2 * inv_root - k2 * w * b;
    let inv_d_r = 1.0 / d_r;
    let alpha_r = a * inv_d_r;
    Ok(Virtual {
        alpha_u,
        u_e,
        alpha_u_dot,
        z1,
        w,
        alpha_psi,
        z2,
        slope,
        d_r,
        b,
        b_dot,
        inv_root3: inv_root * inv_one_z2,
        inv_d_r,
        alpha_r,
        r_e: r - d.r_d - alpha_r,
    })
}

//! Stage three of the law: the error coordinates of eq. (16) and their
//! rates of eq. (15).

use super::angle::wrap_angle;
use super::desired::Desired;
use super::input::{Context, Input};
use super::transform::Transformed;

/// The error coordinates of eq. (16) and their rates from eq. (15).
#[derive(Clone, Copy, Debug)]
pub(super) struct Errors {
    /// `psi_e = psibar_e + delta` (eq. 16), rad, and its sine and cosine.
    pub(super) psi_e: f64,
    pub(super) spe: f64,
    pub(super) cpe: f64,
    /// `v_e = vbar - v_d` (eq. 16), m/s.
    pub(super) v_e: f64,
    /// `x_e_dot`, `y_e_dot` (eq. 15, measured state), m/s.
    pub(super) x_e_dot: f64,
    pub(super) y_e_dot: f64,
    /// `v_e_dot = vbar_dot - v_d_dot` (eqs. 11, 17), m/s².
    pub(super) v_e_dot: f64,
    /// `psi_e_dot = r - r_d`, rad/s.
    pub(super) psi_e_dot: f64,
}

/// The error coordinates of eq. (16) and, from the measured state, their
/// rates of eq. (15) and the disturbance-free sway dynamics of eq. (11).
#[inline(always)]
pub(super) fn errors(cx: &Context<'_>, tr: &Transformed, d: &Desired) -> Errors {
    let Input { nu, f, delta, .. } = cx.input;
    let (u, r) = (nu[0], nu[2]);
    let big_u = f.speed;
    let psi_e = wrap_angle(tr.psibar_e + delta);
    // Sine and cosine of psi_e = psibar_e + delta by the sum formula.
    let spe = tr.spb * d.cd + tr.cpb * d.sd;
    let cpe = tr.cpb * d.cd - tr.spb * d.sd;
    Errors {
        psi_e,
        spe,
        cpe,
        v_e: tr.vbar - d.v_d,
        x_e_dot: u - big_u * tr.cpb + r * tr.y_e,
        y_e_dot: tr.vbar + big_u * tr.spb - r * tr.x_e,
        v_e_dot: tr.vbar_dot - d.v_d_dot,
        psi_e_dot: r - d.r_d,
    }
}

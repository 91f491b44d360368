//! The law, stage by stage, and the controls it ends with: the new controls
//! of eq. (19) and the primary controls of eq. (12).

use crate::error::ControlError;

use super::desired::desired;
use super::errors::errors;
use super::input::{Context, Input};
use super::rates::second_derivatives;
use super::terms::ControlTerms;
use super::transform::transform;
use super::virtual_controls::virtual_controls;

/// The law, stage by stage: the transformation and path-frame errors
/// (eqs. 9-11, 13), the delta dynamics and desired velocities (eqs. 6, 17),
/// the error coordinates and their rates (eqs. 15-16), the virtual controls
/// (eq. 20), the rates of eq. (19), then the new controls (eq. 19) and the
/// primary controls (eq. 12).
#[inline(always)]
pub(super) fn law(cx: &Context<'_>) -> Result<ControlTerms, ControlError> {
    let k = cx.k;
    let Input { t, nu, comp, .. } = cx.input;
    let tr = transform(cx);
    let d = desired(cx, &tr)?;
    let e = errors(cx, &tr, &d);
    let vc = virtual_controls(cx, &tr, &d, &e)?;
    let rates = second_derivatives(cx, &tr, &d, &e, &vc)?;

    // Dynamic backstepping (19) and primary controls (12).
    let g = cx.gains;
    let (r, beta) = (nu[2], tr.beta);
    let taubar_u =
        -g.c2 * vc.u_e + vc.alpha_u_dot + g.k2 * k.alpha * tr.inv_beta * vc.w * vc.z2 * r;
    let (mut tau_u, mut tau_r) = k.primary_controls(nu, taubar_u, rates.taubar_r);
    if let Some(c) = comp {
        // Certainty equivalence in the actuated channels (C6).
        let [x_c, y_c, n_c] = c.tau;
        tau_u -= x_c;
        tau_r += k.m32_m22 * y_c - n_c;
    }

    if !(tau_u.is_finite() && tau_r.is_finite() && d.delta_dot.is_finite()) {
        return Err(ControlError::NonFinite {
            quantity: "control torque",
            t,
        });
    }
    Ok(ControlTerms {
        tau_u,
        tau_r,
        taubar_u,
        taubar_r: rates.taubar_r,
        delta_dot: d.delta_dot,
        delta_ddot: rates.delta_ddot,
        d_r: vc.d_r,
        delta_den: d.delta_den,
        x_e: tr.x_e,
        y_e: tr.y_e,
        psibar_e: tr.psibar_e,
        psi_e: e.psi_e,
        v_e: e.v_e,
        u_d: d.u_d,
        v_d: d.v_d,
        r_d: d.r_d,
        r_d_dot: rates.r_d_dot,
        alpha_u: vc.alpha_u,
        u_e: vc.u_e,
        z1: vc.z1,
        z2: vc.z2,
        alpha_psi: vc.alpha_psi,
        alpha_r: vc.alpha_r,
        alpha_r_dot: rates.alpha_r_dot,
        r_e: vc.r_e,
        beta,
        gamma: tr.gamma,
    })
}

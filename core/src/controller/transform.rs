//! Stage one of the law: the vehicle in the transformed coordinates of
//! eqs. (9)-(11), and the path-frame errors of the transformed point
//! (eq. 13).

use crate::reference::frame::PathFrame;

use super::angle::wrap_angle;
use super::input::{Context, Input};

/// The vehicle in the transformed coordinates (eqs. 9-11) and the
/// path-frame errors of the transformed point (eq. 13).
#[derive(Clone, Copy, Debug)]
pub(super) struct Transformed {
    /// `beta` of eq. (9) at the measured `v` (1/s), and `1/beta` (s).
    pub(super) beta: f64,
    pub(super) inv_beta: f64,
    /// `gamma` of eq. (9) at the measured `v`, `r`, m/s.
    pub(super) gamma: f64,
    /// `vbar = v + eps r` (eq. 10), m/s.
    pub(super) vbar: f64,
    /// `vbar_dot = -alpha u r - beta vbar + gamma r` (eq. 11), m/s².
    pub(super) vbar_dot: f64,
    /// Path-frame errors `x_e`, `y_e` (m) and `psibar_e` (rad) of eq. (13).
    pub(super) x_e: f64,
    pub(super) y_e: f64,
    pub(super) psibar_e: f64,
    /// `cos(psibar_e)`, `sin(psibar_e)`, from those of `psi` and `psi_d`.
    pub(super) cpb: f64,
    pub(super) spb: f64,
}

/// Model terms at the measured velocity (eq. 9), the transformation
/// (eq. 10), the transformed sway dynamics (eq. 11) and the path-frame
/// errors of the transformed point (eq. 13). With `comp`, the model of
/// the sway dynamics includes the estimated sway force (C9).
#[inline(always)]
pub(super) fn transform(cx: &Context<'_>) -> Transformed {
    let k = cx.k;
    let Input {
        eta,
        sp,
        cp,
        nu,
        f,
        comp,
        ..
    } = cx.input;
    let (u, v, r) = (nu[0], nu[1], nu[2]);
    let (av, ar) = (libm::fabs(v), libm::fabs(r));
    let beta = k.beta0 + k.beta_v * av;
    let gamma = k.gamma0 + k.gamma_v * av - k.gamma_r * ar;
    let vbar = v + k.eps * r;
    let (x_e, y_e, psibar_e) = path_errors_trig(k.eps, eta[0], eta[1], eta[2], sp, cp, f);
    let [ct, st] = f.tangent;
    let mut vbar_dot = -k.alpha * u * r - beta * vbar + gamma * r;
    if let Some(c) = comp {
        vbar_dot += c.tau[1] * k.inv_m22;
    }
    Transformed {
        beta,
        inv_beta: 1.0 / beta,
        gamma,
        vbar,
        vbar_dot,
        x_e,
        y_e,
        psibar_e,
        cpb: cp * ct + sp * st,
        spb: sp * ct - cp * st,
    }
}

/// [`path_errors`](super::path_errors) for `eps` (m) and `sin(psi)`, `cos(psi)`.
pub(super) fn path_errors_trig(
    eps: f64,
    x: f64,
    y: f64,
    psi: f64,
    sp: f64,
    cp: f64,
    f: &PathFrame,
) -> (f64, f64, f64) {
    let (dx, dy) = (x + eps * cp - f.p[0], y + eps * sp - f.p[1]);
    (
        cp * dx + sp * dy,
        -sp * dx + cp * dy,
        wrap_angle(psi - f.psi_d),
    )
}

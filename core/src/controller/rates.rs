//! Stage five of the law: the time derivatives that eq. (19) needs,
//! solved for the yaw acceleration that eq. (12) produces.

use crate::error::ControlError;

use super::affine::Affine;
use super::desired::Desired;
use super::errors::Errors;
use super::input::{Context, Input};
use super::transform::Transformed;
use super::virtual_controls::Virtual;

/// The second-derivative terms of eq. (19) at the yaw acceleration that
/// eq. (12) produces.
#[derive(Clone, Copy, Debug)]
pub(super) struct Rates {
    /// `taubar_r = d alpha_r/dt - D_r z2 - C3 r_e + d r_d/dt`, rad/s².
    pub(super) taubar_r: f64,
    /// `d² delta/dt²`, rad/s².
    pub(super) delta_ddot: f64,
    /// `d r_d/dt`, rad/s².
    pub(super) r_d_dot: f64,
    /// `d alpha_r/dt`, rad/s².
    pub(super) alpha_r_dot: f64,
}

/// The time derivatives that eq. (19) needs: `d² delta/dt²` (from eq.
/// 6), `d r_d/dt` and `d alpha_r/dt` (from eq. 20), and `taubar_r`.
///
/// With [`Controller::exact_rates`](crate::Controller::exact_rates) they include the rates of `beta`
/// and `gamma` (eq. 9 depends on `|v|` and `|r|`), which depend on the
/// plant's yaw acceleration `r_dot`; under (12) that acceleration is
/// `taubar_r` itself. Every term is affine in `r_dot`, so one pass
/// gives each as `at0 + per r_dot` ([`Affine`]) and
/// `r_dot = taubar_r(r_dot)` is solved in closed form.
#[inline(always)]
pub(super) fn second_derivatives(
    cx: &Context<'_>,
    tr: &Transformed,
    d: &Desired,
    e: &Errors,
    vc: &Virtual,
) -> Result<Rates, ControlError> {
    let k = cx.k;
    let Input { t, nu, f, comp, .. } = cx.input;
    let g = cx.gains;
    let k2 = g.k2;
    let alpha = k.alpha;
    let (beta, ib) = (tr.beta, tr.inv_beta);
    let (v, r) = (nu[1], nu[2]);

    // Rates of beta and gamma (eq. 9), with v_dot = vbar_dot - eps r_dot.
    let r_dot = Affine::R_DOT;
    let (beta_dot, gamma_dot) = if cx.exact_rates {
        let (sv, sr) = (signum(v), signum(r));
        let v_dot = tr.vbar_dot - r_dot * k.eps;
        (
            v_dot * (k.beta_v * sv),
            v_dot * (k.gamma_v * sv) - r_dot * (k.gamma_r * sr),
        )
    } else {
        (Affine::ZERO, Affine::ZERO)
    };

    // d²delta/dt², differentiating (6).
    let delta_ddot = if d.straight {
        Affine::ZERO
    } else {
        let big_u = f.speed;
        let (u1, u2) = (f.speed_dot, f.speed_ddot);
        let num_dot = beta_dot * (-big_u * d.sd) + gamma_dot * f.rbar
            - (beta * u1 + u2) * d.sd
            - (beta * big_u + u1) * d.cd * d.delta_dot
            - alpha * d.u_d_dot * f.rbar
            - vc.slope * f.rbar_dot;
        // (C7): the estimate is held constant, sigma follows the speed.
        let num_dot = match comp {
            Some(c) => num_dot + c.sigma_dot * c.tau[1] * k.inv_m22,
            None => num_dot,
        };
        let den_dot = gamma_dot + (1.0 - alpha) * d.u_d_dot;
        (num_dot - den_dot * d.delta_dot) * d.inv_den
    };
    let r_d_dot = f.rbar_dot - delta_ddot;

    // Rates of the virtual controls of (20).
    let (z1, w, slope) = (vc.z1, vc.w, vc.slope);
    let z1_dot = e.y_e_dot + e.v_e_dot * ib - beta_dot * (e.v_e * ib * ib);
    let w_dot = z1_dot * (-2.0 * k2 * k2 * z1 * w * w);
    let alpha_psi_dot = z1_dot * (-k2 * w);
    let z2_dot = e.psi_e_dot - alpha_psi_dot;
    let d_r_dot = ((gamma_dot - alpha * d.u_d_dot) * w - w_dot * slope) * (k2 * ib)
        + beta_dot * (k2 * slope * w * ib * ib);
    let a_dot = z2_dot * (-g.c1 * vc.inv_root3) - (w_dot * vc.b + w * vc.b_dot) * k2;
    let alpha_r_dot = (a_dot - d_r_dot * vc.alpha_r) * vc.inv_d_r;
    let taubar_r = alpha_r_dot + (r_d_dot - vc.d_r * vc.z2 - g.c3 * vc.r_e);

    // Solve r_dot = taubar_r(r_dot); taubar_r is that r_dot. (Nothing
    // to solve with held rates: r_dot does not enter.)
    let (r_dot, taubar_r) = if cx.exact_rates {
        let gain = 1.0 - taubar_r.per;
        if gain.is_nan() || libm::fabs(gain) < 1e-3 {
            return Err(ControlError::NonFinite {
                quantity: "yaw acceleration of eq. (19)",
                t,
            });
        }
        let r_dot = taubar_r.at0 / gain;
        (r_dot, r_dot)
    } else {
        (0.0, taubar_r.at0)
    };
    Ok(Rates {
        taubar_r,
        delta_ddot: delta_ddot.at(r_dot),
        r_d_dot: r_d_dot.at(r_dot),
        alpha_r_dot: alpha_r_dot.at(r_dot),
    })
}

fn signum(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

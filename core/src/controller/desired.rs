//! Stage two of the law: the `delta` dynamics of eq. (6) and the desired
//! velocities, with which `v_d` obeys eq. (17).

use crate::error::{ControlError, Margin};
use crate::reference::frame::PathFrame;

use super::input::{Context, Input};
use super::rounding::{DELTA_NUM_ROUNDING, STRAIGHT_DELTA};
use super::transform::Transformed;

/// What eq. (6) makes of the reference: `delta_dot` and the desired
/// velocities, with which `v_d` obeys eq. (17).
#[derive(Clone, Copy, Debug)]
pub(super) struct Desired {
    /// Straight reference with `delta = 0`, or of rounding size with a small
    /// denominator: (6) is taken as 0/0 and `delta` keeps its value.
    pub(super) straight: bool,
    /// `sin(delta)`, `cos(delta)`.
    pub(super) sd: f64,
    pub(super) cd: f64,
    /// `delta_dot = num/den` (eq. 6), rad/s, `den` (m/s) and `1/den`.
    pub(super) delta_dot: f64,
    pub(super) delta_den: f64,
    pub(super) inv_den: f64,
    /// `u_d = U cos(delta)`, `v_d = U sin(delta)` (m/s) and their rates
    /// (m/s²).
    pub(super) u_d: f64,
    pub(super) v_d: f64,
    pub(super) u_d_dot: f64,
    pub(super) v_d_dot: f64,
    /// `r_d = rbar_d - delta_dot`, rad/s.
    pub(super) r_d: f64,
}

/// The delta dynamics (6) and the desired velocities `u_d`, `v_d`,
/// `r_d`; with them `v_d` satisfies (17). Where the denominator of (6) is
/// below its bound, a numerator of rounding size
/// ([`DELTA_NUM_ROUNDING`]) with `delta` of rounding size
/// ([`STRAIGHT_DELTA`]) is the straight start's 0/0 (rate 0), and
/// anything else refused.
#[inline(always)]
pub(super) fn desired(cx: &Context<'_>, tr: &Transformed) -> Result<Desired, ControlError> {
    let k = cx.k;
    let Input {
        t, f, delta, comp, ..
    } = cx.input;
    let (sd, cd) = libm::sincos(delta);
    let (mut num, delta_den) = eq6_trig(k.alpha, f, sd, cd, tr.beta, tr.gamma);
    // The sway correction of (C7), faded in with the speed (C8).
    let sway = comp.map_or(0.0, |c| c.sigma * c.tau[1] * k.inv_m22);
    if comp.is_some() {
        num += sway;
    }
    let small_den = delta_den.is_nan() || libm::fabs(delta_den) < cx.delta_den_min;
    // The straight start's 0/0: on a straight reference with `delta` of
    // rounding size (a variable-step solver's corrector leaves about
    // 1e-24 rad where the exact solution has 0), the numerator is of
    // rounding size too, and (6) would divide it by almost nothing.
    let rounding = libm::fabs(num) <= DELTA_NUM_ROUNDING
        && libm::fabs(delta) <= STRAIGHT_DELTA
        && !delta_den.is_nan();
    if small_den && !rounding {
        return Err(ControlError::MarginViolated {
            margin: Margin::DeltaDenominator,
            value: delta_den,
            threshold: cx.delta_den_min,
            t,
            u_d: f.speed * cd,
            k2_bound: f64::NAN,
            k2: cx.gains.k2,
            numerator: num,
            delta,
        });
    }
    let straight = (small_den && rounding)
        || (f.rbar == 0.0 && f.rbar_dot == 0.0 && sway == 0.0 && delta == 0.0);
    let inv_den = 1.0 / delta_den;
    let delta_dot = if straight { 0.0 } else { num * inv_den };
    let big_u = f.speed;
    Ok(Desired {
        straight,
        sd,
        cd,
        delta_dot,
        delta_den,
        inv_den,
        u_d: big_u * cd,
        v_d: big_u * sd,
        u_d_dot: f.speed_dot * cd - big_u * sd * delta_dot,
        v_d_dot: f.speed_dot * sd + big_u * cd * delta_dot,
        r_d: f.rbar - delta_dot,
    })
}

/// [`eq6`](super::eq6) from `sin(delta)`, `cos(delta)`.
pub(super) fn eq6_trig(
    alpha: f64,
    f: &PathFrame,
    sd: f64,
    cd: f64,
    beta: f64,
    gamma: f64,
) -> (f64, f64) {
    let u = f.speed;
    (
        -(beta * u + f.speed_dot) * sd - (alpha * u * cd - gamma) * f.rbar,
        u * cd * (1.0 - alpha) + gamma,
    )
}

//! The backstepping tracking controller, eqs. (6)-(20) of the paper with the
//! repairs listed in docs/paper-notes.md section 2.
//!
//! The law runs in the transformed coordinates of eq. (10), in which the
//! sway dynamics is diagonal (eq. 11). Time derivatives of the virtual
//! controls are analytic: they use the measured state and the nominal,
//! disturbance-free model `vbar_dot = -alpha u r - beta vbar + gamma r`.
//! By default ([`Controller::exact_rates`]) they include the rates of `beta`
//! and `gamma`, which vary with `|v|` and `|r|`; the paper's list of partial
//! derivatives in (19) holds them constant, which is available too.

use nalgebra::Vector3;

use crate::error::{ControlError, Margin, ParamError};
use crate::math;
use crate::params::Coefficients;
use crate::reference::PathFrame;

mod affine;
mod angle;
mod gains;
mod terms;
mod vehicle;

use affine::Affine;
pub use angle::wrap_angle;
pub use gains::Gains;
pub use terms::ControlTerms;
use vehicle::VehicleConstants;

/// Numerator and denominator of eq. (6), `delta_dot = num / den`:
/// `num = -(beta U + U_dot) sin(delta) - (alpha U cos(delta) - gamma) rbar_d`
/// (m/s², times rad/s), `den = U cos(delta) (1 - alpha) + gamma` (m/s).
pub fn eq6(alpha: f64, f: &PathFrame, delta: f64, beta: f64, gamma: f64) -> (f64, f64) {
    let (sd, cd) = libm::sincos(delta);
    eq6_trig(alpha, f, sd, cd, beta, gamma)
}

/// [`eq6`] from `sin(delta)`, `cos(delta)`.
fn eq6_trig(alpha: f64, f: &PathFrame, sd: f64, cd: f64, beta: f64, gamma: f64) -> (f64, f64) {
    let u = f.speed;
    (
        -(beta * u + f.speed_dot) * sd - (alpha * u * cd - gamma) * f.rbar,
        u * cd * (1.0 - alpha) + gamma,
    )
}

/// Path-frame errors of eq. (13) of the transformed point of eq. (10):
/// `(x_e, y_e, psibar_e)` in m, m, rad (the last wrapped to (-pi, pi]), for
/// pose `(x, y, psi)` (m, m, rad) and reference frame `f`.
pub fn path_errors(c: &Coefficients, x: f64, y: f64, psi: f64, f: &PathFrame) -> (f64, f64, f64) {
    let (sp, cp) = libm::sincos(psi);
    path_errors_trig(c.eps(), x, y, psi, sp, cp, f)
}

/// [`path_errors`] for `eps` (m) and `sin(psi)`, `cos(psi)`.
fn path_errors_trig(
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
struct Context<'a> {
    /// The gains.
    gains: &'a Gains,
    /// [`Controller::d_r_min`], dimensionless.
    d_r_min: f64,
    /// [`Controller::delta_den_min`], m/s.
    delta_den_min: f64,
    /// [`Controller::exact_rates`].
    exact_rates: bool,
    /// The vehicle constants of [`Controller::coeffs`].
    k: &'a VehicleConstants,
    /// What the law is evaluated at.
    input: Input<'a>,
}

/// The controller: model coefficients, gains and the margin thresholds.
///
/// The constant quantities of the law that depend only on the vehicle
/// (`alpha`, `eps`, the coefficients of eq. 12) are computed once, by
/// [`Controller::new`]; if [`Controller::coeffs`] is changed afterwards,
/// [`Controller::evaluate`] notices and derives them again.
#[derive(Clone, Copy, Debug)]
pub struct Controller {
    /// Model coefficients the law is designed with (normally the plant's).
    pub coeffs: Coefficients,
    /// Gains.
    pub gains: Gains,
    /// The law stops when `D_r` falls below this, dimensionless.
    pub d_r_min: f64,
    /// The law stops when `|delta_den|` falls below this while the reference
    /// curves, m/s.
    pub delta_den_min: f64,
    /// Whether the second derivatives in (19) include the rates of `beta`
    /// and `gamma` (exact for the disturbance-free model; default), or hold
    /// them constant as the paper does.
    pub exact_rates: bool,
    /// Derived from `coeffs` by [`Controller::new`].
    vehicle: VehicleConstants,
}

impl PartialEq for Controller {
    /// Equal when every public field is (the derived constants follow).
    fn eq(&self, other: &Self) -> bool {
        self.coeffs == other.coeffs
            && self.gains == other.gains
            && self.d_r_min == other.d_r_min
            && self.delta_den_min == other.delta_den_min
            && self.exact_rates == other.exact_rates
    }
}

/// Default threshold on `D_r`: below it `alpha_r` is amplified more than
/// tenfold and the torque demand grows without bound as `D_r -> 0`.
pub const D_R_MIN: f64 = 0.1;

/// Default threshold on the denominator of eq. (6), m/s.
pub const DELTA_DEN_MIN: f64 = 1e-3;

/// Largest `|delta|` (rad) on a straight reference that is taken as the
/// straight start's `delta = 0` up to rounding, for which the bound
/// [`DELTA_DEN_MIN`] is not applied.
pub const STRAIGHT_DELTA: f64 = 1e-12;

/// The vehicle in the transformed coordinates (eqs. 9-11) and the
/// path-frame errors of the transformed point (eq. 13).
#[derive(Clone, Copy, Debug)]
struct Transformed {
    /// `beta` of eq. (9) at the measured `v` (1/s), and `1/beta` (s).
    beta: f64,
    inv_beta: f64,
    /// `gamma` of eq. (9) at the measured `v`, `r`, m/s.
    gamma: f64,
    /// `vbar = v + eps r` (eq. 10), m/s.
    vbar: f64,
    /// `vbar_dot = -alpha u r - beta vbar + gamma r` (eq. 11), m/s².
    vbar_dot: f64,
    /// Path-frame errors `x_e`, `y_e` (m) and `psibar_e` (rad) of eq. (13).
    x_e: f64,
    y_e: f64,
    psibar_e: f64,
    /// `cos(psibar_e)`, `sin(psibar_e)`, from those of `psi` and `psi_d`.
    cpb: f64,
    spb: f64,
}

/// What eq. (6) makes of the reference: `delta_dot` and the desired
/// velocities, with which `v_d` obeys eq. (17).
#[derive(Clone, Copy, Debug)]
struct Desired {
    /// Straight reference with `delta = 0`, or of rounding size with a small
    /// denominator: (6) is taken as 0/0 and `delta` keeps its value.
    straight: bool,
    /// `sin(delta)`, `cos(delta)`.
    sd: f64,
    cd: f64,
    /// `delta_dot = num/den` (eq. 6), rad/s, `den` (m/s) and `1/den`.
    delta_dot: f64,
    delta_den: f64,
    inv_den: f64,
    /// `u_d = U cos(delta)`, `v_d = U sin(delta)` (m/s) and their rates
    /// (m/s²).
    u_d: f64,
    v_d: f64,
    u_d_dot: f64,
    v_d_dot: f64,
    /// `r_d = rbar_d - delta_dot`, rad/s.
    r_d: f64,
}

/// The error coordinates of eq. (16) and their rates from eq. (15).
#[derive(Clone, Copy, Debug)]
struct Errors {
    /// `psi_e = psibar_e + delta` (eq. 16), rad, and its sine and cosine.
    psi_e: f64,
    spe: f64,
    cpe: f64,
    /// `v_e = vbar - v_d` (eq. 16), m/s.
    v_e: f64,
    /// `x_e_dot`, `y_e_dot` (eq. 15, measured state), m/s.
    x_e_dot: f64,
    y_e_dot: f64,
    /// `v_e_dot = vbar_dot - v_d_dot` (eqs. 11, 17), m/s².
    v_e_dot: f64,
    /// `psi_e_dot = r - r_d`, rad/s.
    psi_e_dot: f64,
}

/// The virtual controls of eq. (20) and the terms their derivatives need.
#[derive(Clone, Copy, Debug)]
struct Virtual {
    /// `alpha_u = -K1 x_e + u_d` (m/s), `u_e = u - alpha_u` (m/s),
    /// `d alpha_u/dt` (m/s²).
    alpha_u: f64,
    u_e: f64,
    alpha_u_dot: f64,
    /// `z1 = y_e + v_e/beta` (m), `w = 1/Delta²`,
    /// `alpha_psi = -asin(K2 z1/Delta)` and `z2 = psi_e - alpha_psi` (rad).
    z1: f64,
    w: f64,
    alpha_psi: f64,
    z2: f64,
    /// `alpha u_d - gamma` (m/s) and `D_r = 1 - K2 slope w/beta`.
    slope: f64,
    d_r: f64,
    /// `B = u_d sin(psi_e) - v_d (cos(psi_e) - 1)` (m/s) and its rate.
    b: f64,
    b_dot: f64,
    /// `1/sqrt(1 + z2²)³`.
    inv_root3: f64,
    /// `1/D_r`.
    inv_d_r: f64,
    /// `alpha_r = A/D_r` (rad/s) and `r_e = r - r_d - alpha_r` (rad/s).
    alpha_r: f64,
    r_e: f64,
}

/// The second-derivative terms of eq. (19) at the yaw acceleration that
/// eq. (12) produces.
#[derive(Clone, Copy, Debug)]
struct Rates {
    /// `taubar_r = d alpha_r/dt - D_r z2 - C3 r_e + d r_d/dt`, rad/s².
    taubar_r: f64,
    /// `d² delta/dt²`, rad/s².
    delta_ddot: f64,
    /// `d r_d/dt`, rad/s².
    r_d_dot: f64,
    /// `d alpha_r/dt`, rad/s².
    alpha_r_dot: f64,
}

impl Controller {
    /// A controller with the default margin thresholds [`D_R_MIN`] and
    /// [`DELTA_DEN_MIN`].
    pub fn new(coeffs: Coefficients, gains: Gains) -> Result<Self, ParamError> {
        gains.validate()?;
        Ok(Self {
            coeffs,
            gains,
            d_r_min: D_R_MIN,
            delta_den_min: DELTA_DEN_MIN,
            exact_rates: true,
            vehicle: VehicleConstants::new(&coeffs),
        })
    }

    /// Evaluates the law at time `t` (s) for pose `eta = [x, y, psi]`
    /// (m, m, rad), body velocity `nu = [u, v, r]` (m/s, m/s, rad/s), the
    /// controller state `delta` (rad) and the reference frame `f` at `t`.
    ///
    /// On a straight reference with `delta = 0` the numerator of (6)
    /// vanishes identically and `delta` stays 0 whatever the denominator;
    /// this is the case in the paper's acceleration phase, where the
    /// denominator passes through zero at about 0.02 m/s. Only a vanishing
    /// denominator on a curved reference, or with `|delta|` above
    /// [`STRAIGHT_DELTA`] (rounding size), is an error.
    pub fn evaluate(
        &self,
        t: f64,
        eta: &Vector3<f64>,
        nu: &Vector3<f64>,
        delta: f64,
        f: &PathFrame,
    ) -> Result<ControlTerms, ControlError> {
        self.evaluate_compensated(t, eta, nu, delta, f, None)
    }

    /// [`Controller::evaluate`] for the compensated law: with `comp`, the
    /// disturbance estimate is cancelled in the surge and yaw controls
    /// (C6), enters the `delta` construction faded in by `sigma` (C7) and
    /// the model of the transformed sway dynamics (C9); without it, the
    /// paper's law.
    pub fn evaluate_compensated(
        &self,
        t: f64,
        eta: &Vector3<f64>,
        nu: &Vector3<f64>,
        delta: f64,
        f: &PathFrame,
        comp: Option<&Compensation>,
    ) -> Result<ControlTerms, ControlError> {
        let (sp, cp) = libm::sincos(eta[2]);
        let input = Input {
            t,
            eta,
            sp,
            cp,
            nu,
            delta,
            f,
            comp,
        };
        if self.vehicle.coeffs == self.coeffs {
            law(&self.context(&self.vehicle, input))
        } else {
            // `coeffs` was changed after `new`.
            let k = VehicleConstants::new(&self.coeffs);
            law(&self.context(&k, input))
        }
    }

    /// [`Controller::evaluate_compensated`] at `input`, whose `sp`, `cp`
    /// are `sin(psi)`, `cos(psi)` of the heading `eta[2]` (the closed loop
    /// shares them with eq. 1), for a controller whose `coeffs` have not
    /// been changed since [`Controller::new`] (as the one a
    /// [`crate::Simulation`] owns).
    #[inline]
    pub(crate) fn evaluate_trig(&self, input: Input<'_>) -> Result<ControlTerms, ControlError> {
        debug_assert!(self.vehicle.coeffs == self.coeffs);
        law(&self.context(&self.vehicle, input))
    }

    /// What the stages of the law read, with the vehicle constants `k`.
    #[inline(always)]
    fn context<'a>(&'a self, k: &'a VehicleConstants, input: Input<'a>) -> Context<'a> {
        Context {
            gains: &self.gains,
            d_r_min: self.d_r_min,
            delta_den_min: self.delta_den_min,
            exact_rates: self.exact_rates,
            k,
            input,
        }
    }
}

/// The law, stage by stage: the transformation and path-frame errors
/// (eqs. 9-11, 13), the delta dynamics and desired velocities (eqs. 6, 17),
/// the error coordinates and their rates (eqs. 15-16), the virtual controls
/// (eq. 20), the rates of eq. (19), then the new controls (eq. 19) and the
/// primary controls (eq. 12).
#[inline(always)]
fn law(cx: &Context<'_>) -> Result<ControlTerms, ControlError> {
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

/// Model terms at the measured velocity (eq. 9), the transformation
/// (eq. 10), the transformed sway dynamics (eq. 11) and the path-frame
/// errors of the transformed point (eq. 13). With `comp`, the model of
/// the sway dynamics includes the estimated sway force (C9).
#[inline(always)]
fn transform(cx: &Context<'_>) -> Transformed {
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

/// The delta dynamics (6) and the desired velocities `u_d`, `v_d`,
/// `r_d`; with them `v_d` satisfies (17). Refuses a vanishing
/// denominator of (6) on a curved reference, or on a straight one with
/// `|delta|` above [`STRAIGHT_DELTA`].
#[inline(always)]
fn desired(cx: &Context<'_>, tr: &Transformed) -> Result<Desired, ControlError> {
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
    let straight_ref = f.rbar == 0.0 && f.rbar_dot == 0.0 && sway == 0.0;
    let small_den = delta_den.is_nan() || libm::fabs(delta_den) < cx.delta_den_min;
    // On a straight reference a `delta` of rounding size (a variable-
    // step solver's corrector leaves about 1e-24 rad where the exact
    // solution has 0) is the straight start's `delta = 0`: with a
    // small denominator it is taken as exactly that (rate 0, where (6)
    // would divide it by almost nothing); otherwise (6) applies, and
    // gives it a rate of at most about 1e-12 / 1e-3 of `beta U`.
    let exempt = straight_ref && libm::fabs(delta) <= STRAIGHT_DELTA;
    let straight = straight_ref && (delta == 0.0 || (exempt && small_den));
    if small_den && !exempt {
        return Err(ControlError::MarginViolated {
            margin: Margin::DeltaDenominator,
            value: delta_den,
            threshold: cx.delta_den_min,
            t,
            u_d: f.speed * cd,
            k2_bound: f64::NAN,
            k2: cx.gains.k2,
        });
    }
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

/// Virtual controls of eq. (20): surge `alpha_u`, heading `alpha_psi`,
/// yaw rate `alpha_r`, with the margin `D_r` (refused below
/// [`Controller::d_r_min`]).
#[inline(always)]
fn virtual_controls(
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

/// The time derivatives that eq. (19) needs: `d² delta/dt²` (from eq.
/// 6), `d r_d/dt` and `d alpha_r/dt` (from eq. 20), and `taubar_r`.
///
/// With [`Controller::exact_rates`] they include the rates of `beta`
/// and `gamma` (eq. 9 depends on `|v|` and `|r|`), which depend on the
/// plant's yaw acceleration `r_dot`; under (12) that acceleration is
/// `taubar_r` itself. Every term is affine in `r_dot`, so one pass
/// gives each as `at0 + per r_dot` ([`Affine`]) and
/// `r_dot = taubar_r(r_dot)` is solved in closed form.
#[inline(always)]
fn second_derivatives(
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

/// The error coordinates of eq. (16) and, from the measured state, their
/// rates of eq. (15) and the disturbance-free sway dynamics of eq. (11).
#[inline(always)]
fn errors(cx: &Context<'_>, tr: &Transformed, d: &Desired) -> Errors {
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

fn signum(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// Primary controls of eq. (12): the surge force and yaw moment that make
/// the disturbance-free plant follow `u_dot = taubar_u`, `r_dot = taubar_r`
/// (m/s², rad/s²), for body velocity `nu = [u, v, r]`. Returns
/// `(tau_u, tau_r)` in N and N m.
pub fn primary_controls(
    c: &Coefficients,
    nu: &Vector3<f64>,
    taubar_u: f64,
    taubar_r: f64,
) -> (f64, f64) {
    VehicleConstants::new(c).primary_controls(nu, taubar_u, taubar_r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::Reference;

    /// Coefficients changed after `new` are used as they are.
    #[test]
    fn changed_coefficients_take_effect() {
        let c = crate::VehicleParams::JUBILEE.validate().unwrap();
        let f = PathFrame::from_sample(&crate::Trajectory::SINUSOID.sample(80.0));
        let (eta, nu) = (Vector3::new(60.0, 1.0, 0.2), Vector3::new(0.9, 0.05, -0.01));
        let mut ctrl = Controller::new(c, Gains::DEFAULT).unwrap();
        let light = Coefficients {
            m22: 60.0,
            dn22: 80.0,
            ..c
        };
        ctrl.coeffs = light;
        let fresh = Controller::new(light, Gains::DEFAULT).unwrap();
        let a = ctrl.evaluate(80.0, &eta, &nu, 0.01, &f).unwrap();
        assert_eq!(a, fresh.evaluate(80.0, &eta, &nu, 0.01, &f).unwrap());
        assert_ne!(
            a,
            Controller::new(c, Gains::DEFAULT)
                .unwrap()
                .evaluate(80.0, &eta, &nu, 0.01, &f)
                .unwrap()
        );
        assert_eq!(ctrl, fresh);
    }
}

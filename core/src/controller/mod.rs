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

use crate::error::{ControlError, ParamError};
use crate::params::Coefficients;
use crate::reference::frame::PathFrame;

mod affine;
mod angle;
mod desired;
mod errors;
pub(crate) mod gains;
pub(crate) mod input;
mod law;
mod rates;
pub(crate) mod rounding;
pub(crate) mod terms;
mod transform;
mod vehicle;
mod virtual_controls;

pub use angle::wrap_angle;
use desired::eq6_trig;
pub use gains::Gains;
pub use input::Compensation;
use input::Context;
pub(crate) use input::Input;
use law::law;
pub use rounding::{DELTA_NUM_ROUNDING, STRAIGHT_DELTA};
pub use terms::ControlTerms;
use transform::path_errors_trig;
use vehicle::VehicleConstants;

/// Numerator and denominator of eq. (6), `delta_dot = num / den`:
/// `num = -(beta U + U_dot) sin(delta) - (alpha U cos(delta) - gamma) rbar_d`
/// (m/s², times rad/s), `den = U cos(delta) (1 - alpha) + gamma` (m/s).
pub fn eq6(alpha: f64, f: &PathFrame, delta: f64, beta: f64, gamma: f64) -> (f64, f64) {
    let (sd, cd) = libm::sincos(delta);
    eq6_trig(alpha, f, sd, cd, beta, gamma)
}

/// Path-frame errors of eq. (13) of the transformed point of eq. (10):
/// `(x_e, y_e, psibar_e)` in m, m, rad (the last wrapped to (-pi, pi]), for
/// pose `(x, y, psi)` (m, m, rad) and reference frame `f`.
pub fn path_errors(c: &Coefficients, x: f64, y: f64, psi: f64, f: &PathFrame) -> (f64, f64, f64) {
    let (sp, cp) = libm::sincos(psi);
    path_errors_trig(c.eps(), x, y, psi, sp, cp, f)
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
    /// denominator passes through zero at about 0.02 m/s. A denominator
    /// below [`DELTA_DEN_MIN`] is an error unless the numerator and
    /// `delta` are of rounding size ([`DELTA_NUM_ROUNDING`],
    /// [`STRAIGHT_DELTA`]).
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
    use crate::reference::sample::Reference;
    use crate::reference::trajectory::Trajectory;

    /// Coefficients changed after `new` are used as they are.
    #[test]
    fn changed_coefficients_take_effect() {
        let c = crate::VehicleParams::JUBILEE.validate().unwrap();
        let f = PathFrame::from_sample(&Trajectory::SINUSOID.sample(80.0));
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

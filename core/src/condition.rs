//! Condition 1 of the paper (eqs. 3-7): sufficient conditions on a
//! reference for the law to apply, checked numerically over a horizon.
//!
//! `delta` is integrated from (6) with `delta(0) = 0` along the reference,
//! with `beta` and `gamma` of eq. (9) evaluated at the nominal motion
//! `v = v_d = U sin(delta)`, `r = rbar_d`. (The exact nominal yaw rate is
//! `r_d = rbar_d - delta_dot`, but `delta_dot` itself depends on `gamma`;
//! `rbar_d` keeps the check explicit, and the two agree wherever `delta`
//! has settled.)

use crate::controller::eq6;
use crate::error::ParamError;
use crate::params::Coefficients;
use crate::reference::frame::PathFrame;
use crate::reference::sample::Reference;

/// The strictly positive constants `eps1..eps4` of Condition 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Epsilons {
    /// Lower bound on `x_d'² + y_d'²` in (3), m²/s².
    pub eps1: f64,
    /// Lower bound in (4), m/s.
    pub eps2: f64,
    /// Lower bound in (5), m/s².
    pub eps3: f64,
    /// Distance of `|delta|` from `pi/4` in (7), rad.
    pub eps4: f64,
}

impl Default for Epsilons {
    fn default() -> Self {
        Self {
            eps1: 1e-3,
            eps2: 1e-3,
            eps3: 1e-3,
            eps4: 1e-3,
        }
    }
}

/// How one inequality fares over the horizon.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inequality {
    /// Smallest slack `lhs - rhs` seen (negative: the inequality fails).
    pub worst_slack: f64,
    /// Path parameter where the smallest slack occurs, s.
    pub worst_at: f64,
    /// First path parameter where the inequality fails, s.
    pub first_failure: Option<f64>,
    /// Last path parameter where it fails, s.
    pub last_failure: Option<f64>,
}

impl Inequality {
    fn new() -> Self {
        Self {
            worst_slack: f64::INFINITY,
            worst_at: f64::NAN,
            first_failure: None,
            last_failure: None,
        }
    }

    fn observe(&mut self, s: f64, slack: f64) {
        if slack < self.worst_slack {
            self.worst_slack = slack;
            self.worst_at = s;
        }
        if slack.is_nan() || slack < 0.0 {
            self.first_failure.get_or_insert(s);
            self.last_failure = Some(s);
        }
    }

    /// Whether the inequality held at every checked point.
    pub fn holds(&self) -> bool {
        self.first_failure.is_none()
    }
}

/// Result of [`check_condition1`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConditionReport {
    /// (3): `x_d'² + y_d'² >= eps1`.
    pub eq3: Inequality,
    /// (4): `0.5 sqrt(2) alpha u_d - |gamma| >= eps2`.
    pub eq4: Inequality,
    /// (5): `beta u_d + u_d_dot >= eps3`.
    pub eq5: Inequality,
    /// (7): `|delta| <= pi/4 - eps4`.
    pub eq7: Inequality,
    /// Where (6) could not be integrated (denominator below 1e-9 m/s with a
    /// non-zero numerator), if anywhere, s.
    pub eq6_singular_at: Option<f64>,
    /// Last `delta` reached, rad.
    pub delta_end: f64,
}

impl ConditionReport {
    /// Whether all of Condition 1 held over the horizon.
    pub fn holds(&self) -> bool {
        self.eq3.holds()
            && self.eq4.holds()
            && self.eq5.holds()
            && self.eq7.holds()
            && self.eq6_singular_at.is_none()
    }
}

/// Most points [`check_condition1`] evaluates (`horizon / h`).
pub const MAX_POINTS: f64 = 1e8;

/// Checks Condition 1 for `reference` and model `c` on `[0, horizon]` with
/// step `h` (s). Refuses a horizon or step that is not finite and positive,
/// or more than [`MAX_POINTS`] points.
pub fn check_condition1(
    c: &Coefficients,
    reference: &impl Reference,
    horizon: f64,
    h: f64,
    eps: Epsilons,
) -> Result<ConditionReport, ParamError> {
    for (name, v) in [("horizon", horizon), ("h", h)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(ParamError::new(name, v, "must be finite and positive"));
        }
    }
    if horizon / h > MAX_POINTS {
        return Err(ParamError::new("h", h, "horizon / h exceeds 1e8 points"));
    }
    let alpha = c.alpha();
    let mut report = ConditionReport {
        eq3: Inequality::new(),
        eq4: Inequality::new(),
        eq5: Inequality::new(),
        eq7: Inequality::new(),
        eq6_singular_at: None,
        delta_end: 0.0,
    };
    // delta_dot of (6) at (s, delta), or None where it is singular.
    let rate = |s: f64, delta: f64| -> Option<(f64, PathFrame)> {
        let f = PathFrame::from_sample(&reference.sample(s));
        if delta == 0.0 && f.rbar == 0.0 {
            return Some((0.0, f));
        }
        let v = f.speed * libm::sin(delta);
        let (num, den) = eq6(alpha, &f, delta, c.beta(v), c.gamma(v, f.rbar));
        (libm::fabs(den) > 1e-9).then_some((num / den, f))
    };
    let n = libm::ceil(horizon / h) as u64;
    let mut delta = 0.0;
    for i in 0..=n {
        let s = i as f64 * h;
        let Some((dd, f)) = rate(s, delta) else {
            report.eq6_singular_at = Some(s);
            break;
        };
        let (sd, cd) = libm::sincos(delta);
        let u_d = f.speed * cd;
        let u_d_dot = f.speed_dot * cd - f.speed * sd * dd;
        let v = f.speed * sd;
        report.eq3.observe(s, f.speed * f.speed - eps.eps1);
        report.eq4.observe(
            s,
            0.5 * core::f64::consts::SQRT_2 * alpha * u_d
                - libm::fabs(c.gamma(v, f.rbar))
                - eps.eps2,
        );
        report.eq5.observe(s, c.beta(v) * u_d + u_d_dot - eps.eps3);
        report.eq7.observe(
            s,
            core::f64::consts::FRAC_PI_4 - eps.eps4 - libm::fabs(delta),
        );
        if i == n {
            break;
        }
        // RK4 on (6).
        let step = |s, d| rate(s, d).map(|(r, _)| r);
        let next = (|| {
            let k1 = dd;
            let k2 = step(s + h / 2.0, delta + h / 2.0 * k1)?;
            let k3 = step(s + h / 2.0, delta + h / 2.0 * k2)?;
            let k4 = step(s + h, delta + h * k3)?;
            Some(delta + h / 6.0 * (k1 + 2.0 * (k2 + k3) + k4))
        })();
        match next {
            Some(d) => delta = d,
            None => {
                report.eq6_singular_at = Some(s);
                break;
            }
        }
    }
    report.delta_end = delta;
    Ok(report)
}

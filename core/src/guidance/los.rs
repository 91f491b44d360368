//! Line-of-sight heading guidance for a straight leg: adaptive LOS (ALOS)
//! and integral LOS (ILOS), and the reference filter between the guidance
//! law and the autopilot.
//!
//! ```text
//! ALOS:  psi_ref = pi_h - beta_hat - atan(y_e / Delta)                   (L1)
//!        beta_hat_dot = gamma Delta y_e / sqrt(Delta^2 + y_e^2)          (L2)
//! ILOS:  psi_ref = pi_h - atan((y_e + kappa y_int) / Delta)              (L3)
//!        y_int_dot = Delta y_e / (Delta^2 + (y_e + kappa y_int)^2)       (L4)
//! ```
//!
//! `beta_hat` (rad) estimates the crab angle, the angle from the heading to
//! the course over ground, which a current or a sway force makes nonzero;
//! (L2) runs under a projection that keeps `|beta_hat| <= beta_max`. ILOS
//! reaches the same steady heading through the integral of the cross-track
//! error. With `y_e = 0` in the steady state, both leave the course on the
//! leg: that is what cancels a constant crab angle.

use crate::controller::wrap_angle;
use crate::math;

/// Which line-of-sight law gives the heading reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LosLaw {
    /// Adaptive LOS: (L1)-(L2), estimating the crab angle.
    Alos,
    /// Integral LOS: (L3)-(L4).
    Ilos,
}

/// The guidance law's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LosGains {
    /// Lookahead distance `Delta`, m.
    pub lookahead: f64,
    /// ALOS adaptation gain `gamma`, 1/s.
    pub gamma: f64,
    /// ILOS integral gain `kappa`, dimensionless.
    pub kappa: f64,
    /// Bound of the projection on `beta_hat`, rad.
    pub beta_max: f64,
    /// Natural frequency of the reference filter, rad/s.
    pub filter_omega: f64,
    /// Largest yaw rate of the reference filter, rad/s (infinite: none):
    /// the turn rate the vehicle can hold, `U / R` on its turn radius.
    pub filter_rate_max: f64,
}

/// The heading reference of (L1) or (L3) and the rate of the law's own
/// state (`beta_hat` for ALOS, rad/s; `y_int` for ILOS, m/s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LosCommand {
    /// Heading reference `psi_ref`, rad, wrapped to `(-pi, pi]`.
    pub psi_ref: f64,
    /// Time derivative of the law's state.
    pub state_rate: f64,
}

impl LosLaw {
    /// The heading reference for a leg at `pi_h` (rad) with cross-track
    /// error `y_e` (m) and the law's state `s` (`beta_hat`, rad, or `y_int`,
    /// m).
    pub fn command(self, g: &LosGains, pi_h: f64, y_e: f64, s: f64) -> LosCommand {
        let d = g.lookahead;
        match self {
            LosLaw::Alos => {
                let psi_ref = wrap_angle(pi_h - s - libm::atan(y_e / d)); // (L1)
                let mut rate = g.gamma * d * y_e / math::sqrt(d * d + y_e * y_e); // (L2)
                                                                                  // Projection: the estimate stops at the bound it would pass.
                if (s >= g.beta_max && rate > 0.0) || (s <= -g.beta_max && rate < 0.0) {
                    rate = 0.0;
                }
                LosCommand {
                    psi_ref,
                    state_rate: rate,
                }
            }
            LosLaw::Ilos => {
                let e = y_e + g.kappa * s;
                LosCommand {
                    psi_ref: wrap_angle(pi_h - libm::atan(e / d)), // (L3)
                    state_rate: d * y_e / (d * d + e * e),         // (L4)
                }
            }
        }
    }

    /// The crab angle the law's state stands for, rad: `beta_hat` for ALOS;
    /// for ILOS the angle its integral term turns the heading by on the
    /// line, `atan(kappa y_int / Delta)`.
    pub fn crab_angle(self, g: &LosGains, s: f64) -> f64 {
        match self {
            LosLaw::Alos => s,
            LosLaw::Ilos => libm::atan(g.kappa * s / g.lookahead),
        }
    }
}

/// The reference filter between the guidance law and the autopilot: a
/// critically damped second-order system on the wrapped heading error,
///
/// ```text
/// psi_d_dot = r_d                                                        (L5)
/// r_d_dot = omega^2 ssa(psi_ref - psi_d) - 2 omega r_d                   (L6)
/// ```
///
/// It turns the step `psi_ref` takes at a leg switch into a smooth turn
/// whose rate and acceleration the autopilot can follow; its value,
/// rate and acceleration are the autopilot's `psi_d`, `r_d` and `r_d_dot`.
/// At `|r_d| = rate_max` the acceleration that would pass the bound is cut,
/// so a large step becomes a turn at the vehicle's rate. Returns
/// `r_d_dot`, rad/s².
pub fn filter_acceleration(omega: f64, rate_max: f64, psi_ref: f64, psi_d: f64, r_d: f64) -> f64 {
    let a = omega * omega * wrap_angle(psi_ref - psi_d) - 2.0 * omega * r_d;
    if (r_d >= rate_max && a > 0.0) || (r_d <= -rate_max && a < 0.0) {
        0.0
    } else {
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: LosGains = LosGains {
        lookahead: 10.0,
        gamma: 0.001,
        kappa: 0.5,
        beta_max: 0.5,
        filter_omega: 0.2,
        filter_rate_max: f64::INFINITY,
    };

    #[test]
    fn on_the_line_the_reference_is_the_leg_less_the_crab_angle() {
        let c = LosLaw::Alos.command(&G, 0.3, 0.0, 0.1);
        assert_eq!(c.psi_ref, 0.3 - 0.1);
        assert_eq!(c.state_rate, 0.0);
        // Left of the line: steer right, and raise the estimate.
        let c = LosLaw::Alos.command(&G, 0.0, 10.0, 0.0);
        assert!((c.psi_ref + core::f64::consts::FRAC_PI_4).abs() < 1e-15);
        assert!((c.state_rate - 0.001 * 100.0 / 200f64.sqrt()).abs() < 1e-15);
        // The projection holds the bound.
        assert_eq!(LosLaw::Alos.command(&G, 0.0, 10.0, 0.5).state_rate, 0.0);
        assert!(LosLaw::Alos.command(&G, 0.0, -10.0, 0.5).state_rate < 0.0);
    }

    #[test]
    fn ilos_turns_by_its_integral() {
        let c = LosLaw::Ilos.command(&G, 0.0, 0.0, 4.0);
        assert!((c.psi_ref + (0.2f64).atan()).abs() < 1e-15);
        assert_eq!(LosLaw::Ilos.crab_angle(&G, 4.0), (0.2f64).atan());
        assert!((c.state_rate).abs() < 1e-18);
    }

    #[test]
    fn the_filter_takes_the_short_way_round() {
        // From 3 rad to -3 rad is 0.28 rad the short way, positive.
        assert!(filter_acceleration(0.2, f64::INFINITY, -3.0, 3.0, 0.0) > 0.0);
        // At the rate bound it stops accelerating, and may slow down.
        assert_eq!(filter_acceleration(0.2, 0.1, 1.0, 0.0, 0.1), 0.0);
        assert!(filter_acceleration(0.2, 0.1, -1.0, 0.0, 0.1) < 0.0);
    }
}

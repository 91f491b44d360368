//! Disturbance observer for the compensated controller
//! (docs/compensated.md, eqs. C1-C4).
//!
//! The plant of eq. (2) with an unknown, slowly varying body-frame
//! disturbance `tau_d = [X, Y, N]` is `M nu_dot = h(nu) + tau + tau_d`,
//! where `h(nu) = -C(nu) nu - D(nu) nu` is known. The observer keeps a state
//! `z` (N, N, N m) and estimates the disturbance in force units:
//!
//! ```text
//! tau_hat = z + l M nu                                   (C1)
//! z_dot   = -l z - l (l M nu + h(nu) + tau)              (C2)
//! ```
//!
//! so that `tau_hat_dot = l (tau_d - tau_hat)` (C3): for a constant
//! disturbance the estimate converges exponentially at the rate `l`,
//! whatever the controller does. `tau` is the thrust the thrusters deliver
//! (after saturation), so the estimate does not wind up when they saturate.
//! The controller uses the estimate clipped to the bounds of
//! [`ObserverGains`] (C4).

use nalgebra::Vector3;

use crate::error::{ParamError, ParamSpec};

/// Tuning of the disturbance observer and the bounds of the estimate the
/// compensated controller uses.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields, default)
)]
pub struct ObserverGains {
    /// Observer bandwidth `l`, 1/s: the estimate of a constant disturbance
    /// converges as `exp(-l t)`.
    #[cfg_attr(feature = "serde", serde(rename = "L_obs"))]
    pub l: f64,
    /// Largest surge and sway force the controller compensates, N.
    #[cfg_attr(feature = "serde", serde(rename = "dis_max_force"))]
    pub max_force: f64,
    /// Largest yaw moment the controller compensates, N m.
    #[cfg_attr(feature = "serde", serde(rename = "dis_max_moment"))]
    pub max_moment: f64,
}

impl Default for ObserverGains {
    fn default() -> Self {
        Self::DEFAULT
    }
}

impl ObserverGains {
    /// Defaults: `l = 1` 1/s (a time constant of 1 s, fast against a
    /// current that changes over minutes; with the paper's disturbance the
    /// start from rest stays within Table I's 0.5 m, which `l = 0.5` misses
    /// by 15 mm at 10.2 s, docs/compensated.md section 7); compensation up
    /// to 20 N and 5 N m, inside what two 28.4 N thrusters on a 0.15 m
    /// lever can oppose.
    pub const DEFAULT: Self = Self {
        l: 1.0,
        max_force: 20.0,
        max_moment: 5.0,
    };

    /// Public name, unit and meaning of each number, in declaration order.
    pub const FIELDS: [ParamSpec; 3] = [
        ParamSpec::new(
            "L_obs",
            "1/s",
            "bandwidth of the disturbance observer of the compensated controller",
        ),
        ParamSpec::new(
            "dis_max_force",
            "N",
            "largest surge or sway disturbance force the compensated controller cancels",
        ),
        ParamSpec::new(
            "dis_max_moment",
            "N.m",
            "largest yaw disturbance moment the compensated controller cancels",
        ),
    ];

    /// The values in the order of [`ObserverGains::FIELDS`].
    pub const fn to_array(&self) -> [f64; 3] {
        [self.l, self.max_force, self.max_moment]
    }

    /// Checks that every number is finite and positive.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (f, v) in Self::FIELDS.iter().zip(self.to_array()) {
            if !v.is_finite() {
                return Err(ParamError::new(f.name, v, "must be a finite number"));
            }
            if v <= 0.0 {
                return Err(ParamError::new(f.name, v, "must be positive"));
            }
        }
        Ok(())
    }

    /// The estimate `z + l M nu` (C1), N, N, N m.
    pub fn estimate(&self, z: &Vector3<f64>, m_nu: &Vector3<f64>) -> Vector3<f64> {
        z + m_nu * self.l
    }

    /// The estimate clipped to the bounds (C4): what the controller uses.
    pub fn clipped(&self, tau_hat: &Vector3<f64>) -> Vector3<f64> {
        let (f, m) = (self.max_force, self.max_moment);
        Vector3::new(
            tau_hat[0].clamp(-f, f),
            tau_hat[1].clamp(-f, f),
            tau_hat[2].clamp(-m, m),
        )
    }

    /// `z_dot` (C2) from the observer state `z`, `M nu` and
    /// `h(nu) + tau = M nu_dot` of the undisturbed plant with the thrust
    /// delivered, all N (N m for the third entry).
    pub fn z_dot(
        &self,
        z: &Vector3<f64>,
        m_nu: &Vector3<f64>,
        h_plus_tau: &Vector3<f64>,
    ) -> Vector3<f64> {
        let l = self.l;
        -(z + m_nu * l + h_plus_tau) * l
    }
}

/// Reference speed below which the sway correction of the `delta`
/// construction is off (C8), m/s.
pub const SWAY_ON: f64 = 0.1;

/// Reference speed from which the sway correction is in full (C8), m/s.
pub const SWAY_FULL: f64 = 0.3;

/// The fade-in `sigma(U)` of the sway correction (C8) at reference speed
/// `speed` (m/s) and its time rate for `speed_dot` (m/s²), 1/s: a C1
/// smoothstep from 0 at [`SWAY_ON`] to 1 at [`SWAY_FULL`].
pub fn sway_fade(speed: f64, speed_dot: f64) -> (f64, f64) {
    let width = SWAY_FULL - SWAY_ON;
    let s = (speed - SWAY_ON) / width;
    if s <= 0.0 {
        (0.0, 0.0)
    } else if s >= 1.0 {
        (1.0, 0.0)
    } else {
        (
            s * s * (3.0 - 2.0 * s),
            6.0 * s * (1.0 - s) * speed_dot / width,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// With the plant reduced to `M nu_dot = tau + tau_d` (h = 0) and no
    /// thrust, the estimate of a constant disturbance follows (C3).
    #[test]
    fn estimate_converges_at_the_bandwidth() {
        let g = ObserverGains::DEFAULT;
        let m = Vector3::new(40.0, 70.0, 6.0);
        let tau_d = Vector3::new(5.0, -5.0, 2.0);
        let (mut nu, mut z) = (Vector3::zeros(), Vector3::zeros());
        let h = 1e-3;
        for _ in 0..2000 {
            // Explicit Euler of the plant and the observer, 2 s.
            let nu_dot = tau_d.component_div(&m);
            let m_nu = nu.component_mul(&m);
            let z_dot = g.z_dot(&z, &m_nu, &Vector3::zeros());
            nu += nu_dot * h;
            z += z_dot * h;
        }
        let est = g.estimate(&z, &nu.component_mul(&m));
        let expected = tau_d * (1.0 - libm::exp(-g.l * 2.0));
        assert!((est - expected).norm() < 1e-2, "{est} vs {expected}");
    }

    #[test]
    fn sway_fade_is_a_c1_step() {
        assert_eq!(sway_fade(0.0, 0.02), (0.0, 0.0));
        assert_eq!(sway_fade(SWAY_ON, 0.02), (0.0, 0.0));
        assert_eq!(sway_fade(1.0, 0.0), (1.0, 0.0));
        let (mid, rate) = sway_fade(0.2, 0.02);
        assert!((mid - 0.5).abs() < 1e-12);
        // d sigma/dt = sigma'(U) U' = 1.5 / 0.2 * 0.02.
        assert!((rate - 0.15).abs() < 1e-12, "{rate}");
        let h = 1e-7;
        let fd = (sway_fade(0.25 + h, 0.0).0 - sway_fade(0.25 - h, 0.0).0) / (2.0 * h);
        assert!((fd - sway_fade(0.25, 1.0).1).abs() < 1e-6);
    }

    #[test]
    fn bounds_clip_and_bad_values_are_named() {
        let g = ObserverGains::DEFAULT;
        let c = g.clipped(&Vector3::new(100.0, -100.0, 9.0));
        assert_eq!(c, Vector3::new(20.0, -20.0, 5.0));
        let bad = ObserverGains { l: 0.0, ..g };
        assert_eq!(bad.validate().unwrap_err().name, "L_obs");
        let bad = ObserverGains {
            max_moment: f64::NAN,
            ..g
        };
        assert_eq!(bad.validate().unwrap_err().name, "dis_max_moment");
    }
}

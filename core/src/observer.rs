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
    /// Rate `k_i` at which the integral part `b` of the estimate takes over
    /// a constant body-frame disturbance (C10), 1/s; 0 turns it off.
    #[cfg_attr(feature = "serde", serde(rename = "K_int"))]
    pub k_int: f64,
    /// Rate `k_c` of the estimate of the earth-fixed current (C11), 1/s;
    /// 0 turns it off.
    #[cfg_attr(feature = "serde", serde(rename = "K_cur"))]
    pub k_cur: f64,
}

impl Default for ObserverGains {
    fn default() -> Self {
        Self::DEFAULT
    }
}

impl ObserverGains {
    /// Defaults: `l = 2` 1/s (a time constant of 0.5 s, fast against a
    /// current that changes over minutes; with the paper's disturbance the
    /// start from rest stays within Table I's 0.5 m, which `l = 0.5` misses
    /// by 15 mm at 10.2 s, and the lag behind a force that turns with the
    /// heading is half that of `l = 1`, docs/compensated.md sections 7 and
    /// 9); compensation up to 20 N and 5 N m, inside what two 28.4 N
    /// thrusters on a 0.15 m lever can oppose; the integral part and the
    /// current estimate at `k_i = 0.02` and `k_c = 0.05` 1/s, slower than the
    /// heading turns on the paper's circle (0.04 rad/s), which is what lets
    /// them tell a force fixed to the body from a current fixed to the
    /// earth (section 9).
    pub const DEFAULT: Self = Self {
        l: 2.0,
        max_force: 20.0,
        max_moment: 5.0,
        k_int: 0.02,
        k_cur: 0.05,
    };

    /// Public name, unit and meaning of each number, in declaration order.
    pub const FIELDS: [ParamSpec; 5] = [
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
        ParamSpec::new(
            "K_int",
            "1/s",
            "rate at which the compensated controller's integral estimate takes over a constant body disturbance (0: off)",
        ),
        ParamSpec::new(
            "K_cur",
            "1/s",
            "rate of the compensated controller's estimate of the earth-fixed current (0: off)",
        ),
    ];

    /// The values in the order of [`ObserverGains::FIELDS`].
    pub const fn to_array(&self) -> [f64; 5] {
        [
            self.l,
            self.max_force,
            self.max_moment,
            self.k_int,
            self.k_cur,
        ]
    }

    /// Checks that every number is finite, the bandwidth and bounds
    /// positive, and the two rates of the extension at least 0.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (i, (f, v)) in Self::FIELDS.iter().zip(self.to_array()).enumerate() {
            if !v.is_finite() {
                return Err(ParamError::new(f.name, v, "must be a finite number"));
            }
            if i < 3 && v <= 0.0 {
                return Err(ParamError::new(f.name, v, "must be positive"));
            }
            if v < 0.0 {
                return Err(ParamError::new(f.name, v, "must be at least 0"));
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

impl ObserverGains {
    /// Whether the extension of the estimate (C10-C11) is on.
    pub fn extended(&self) -> bool {
        self.k_int > 0.0 || self.k_cur > 0.0
    }

    /// The rate of the estimated earth-fixed current `c_hat` (C11), m/s²,
    /// from the proportional estimate `tau_p` (C1) of what the model with
    /// `c_hat` and `b` leaves unexplained, the damping slopes `d_u`, `d_v`
    /// (N s/m) of surge and sway at the estimated relative velocity, the
    /// sway damping `d22` (N s/m) that scales the rate, and the sine `sp`
    /// and cosine `cp` of the heading: the surge and sway residuals, turned
    /// into the earth frame along the gradient of the current's force.
    pub fn current_rate(
        &self,
        tau_p: &Vector3<f64>,
        d_u: f64,
        d_v: f64,
        d22: f64,
        sp: f64,
        cp: f64,
    ) -> [f64; 2] {
        let k = self.k_cur / (d22 * d22);
        let (a, b) = (d_u * tau_p[0] * k, d_v * tau_p[1] * k);
        [cp * a - sp * b, sp * a + cp * b]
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

/// Reference speed below which the law runs in the earth frame (C13), m/s.
pub const WATER_ON: f64 = 0.4;

/// Reference speed from which the law runs wholly in the frame of the
/// estimated current (C13), m/s.
pub const WATER_FULL: f64 = 0.8;

/// The fade-in `sigma_c(U)` of the water frame (C13) at reference speed
/// `speed` (m/s) with its first and second time rates for `speed_dot`
/// (m/s²) and `speed_ddot` (m/s³), 1/s and 1/s²: a C2 smootherstep
/// `6x^5 - 15x^4 + 10x^3` from 0 at [`WATER_ON`] to 1 at [`WATER_FULL`]
/// (C2 because its second rate enters the reference's third derivative).
pub fn water_fade(speed: f64, speed_dot: f64, speed_ddot: f64) -> (f64, f64, f64) {
    let width = WATER_FULL - WATER_ON;
    let x = (speed - WATER_ON) / width;
    if x <= 0.0 {
        (0.0, 0.0, 0.0)
    } else if x >= 1.0 {
        (1.0, 0.0, 0.0)
    } else {
        let (x1, x2) = (speed_dot / width, speed_ddot / width);
        let s = x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
        let ds = 30.0 * x * x * (1.0 - x) * (1.0 - x);
        let dds = 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x);
        (s, ds * x1, dds * x1 * x1 + ds * x2)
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

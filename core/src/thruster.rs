//! Two stern thrusters in differential mode (paper Figs. 6 and 9;
//! docs/paper-notes.md section 6).
//!
//! Body frame x forward, y to starboard: the port thruster sits at
//! `y = -l`, the starboard one at `y = +l`, both pushing along +x. Then
//! `tau_u = T_p + T_s` and `tau_r = (T_p - T_s) l`: more port thrust turns
//! the bow to starboard (positive r). Each thruster gives `T = k n |n|` for
//! shaft speed `n` in rpm.

use crate::error::{ParamError, ParamSpec};
use crate::math;

/// 2.9 kgf, the rating of each JUBILEE thruster (Table I), in N.
pub const RATED_THRUST: f64 = 2.9 * 9.806_65;

/// Smallest accepted lever arm [`Thrusters::lever`], m.
pub const MIN_LEVER: f64 = 1e-3;

/// Smallest accepted thrust coefficient [`Thrusters::k`], N/rpm².
pub const MIN_K: f64 = 1e-12;

/// Thruster geometry, thrust law and optional saturation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Thrusters {
    /// Half the lateral distance between the two thrusters, `l`, m.
    /// The paper does not give it; default 0.15 m (a little outside the
    /// 0.25 m hull).
    pub lever: f64,
    /// Thrust coefficient `k` of `T = k n|n|`, N/rpm². The paper does not
    /// give it; default such that [`RATED_THRUST`] is reached at 1500 rpm.
    pub k: f64,
    /// Largest thrust of one thruster, N (default [`RATED_THRUST`]).
    pub max_thrust: f64,
    /// Whether each thrust is clipped to `±max_thrust` before it acts on the
    /// plant (off by default: the paper applies no saturation).
    pub saturate: bool,
}

impl Default for Thrusters {
    fn default() -> Self {
        Self::JUBILEE
    }
}

/// The result of allocating `(tau_u, tau_r)` to the two thrusters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allocation {
    /// Port thrust `T_p`, N (after saturation, if on).
    pub t_p: f64,
    /// Starboard thrust `T_s`, N (after saturation, if on).
    pub t_s: f64,
    /// Port shaft speed `n_p`, rpm.
    pub n_p: f64,
    /// Starboard shaft speed `n_s`, rpm.
    pub n_s: f64,
    /// Surge force the thrusters deliver, N.
    pub tau_u: f64,
    /// Yaw moment the thrusters deliver, N m.
    pub tau_r: f64,
    /// Whether either thrust was clipped.
    pub saturated: bool,
}

impl Thrusters {
    /// The Real parameters: public name, unit and meaning, in the order
    /// `lever`, `k`, `max_thrust`.
    pub const FIELDS: [ParamSpec; 3] = [
        ParamSpec::new(
            "lever",
            "m",
            "half the lateral distance between the thrusters (assumed; not in the paper)",
        ),
        ParamSpec::new(
            "k_thrust",
            "N/rpm2",
            "thrust coefficient k of T = k n|n| in N/rpm^2 (default: 2.9 kgf at 1500 rpm)",
        ),
        ParamSpec::new(
            "max_thrust",
            "N",
            "largest thrust of one thruster when saturation is on (2.9 kgf)",
        ),
    ];

    /// Default thrusters: l = 0.15 m, 28.44 N at 1500 rpm, no saturation.
    pub const JUBILEE: Self = Self {
        lever: 0.15,
        k: RATED_THRUST / (1500.0 * 1500.0),
        max_thrust: RATED_THRUST,
        saturate: false,
    };

    /// Checks that `lever`, `k` and `max_thrust` are finite and not below
    /// [`MIN_LEVER`], [`MIN_K`] and 0: a smaller lever or thrust coefficient
    /// makes the thrust or the shaft speed overflow to infinity.
    pub fn validate(&self) -> Result<(), ParamError> {
        let [lever, k, max_thrust] = Self::FIELDS.map(|f| f.name);
        for (name, v, min, reason) in [
            (lever, self.lever, MIN_LEVER, "must be at least 1e-3 m"),
            (k, self.k, MIN_K, "must be at least 1e-12 N/rpm^2"),
            (max_thrust, self.max_thrust, 0.0, "must be positive"),
        ] {
            if !v.is_finite() {
                return Err(ParamError::new(name, v, "must be a finite number"));
            }
            if v <= 0.0 || v < min {
                return Err(ParamError::new(name, v, reason));
            }
        }
        Ok(())
    }

    /// Shaft speed in rpm that gives thrust `t` (N): `n = sign(t) sqrt(|t|/k)`.
    pub fn rpm(&self, t: f64) -> f64 {
        libm::copysign(math::sqrt(libm::fabs(t) / self.k), t)
    }

    /// Thrust in N at shaft speed `n` (rpm): `T = k n |n|`.
    pub fn thrust(&self, n: f64) -> f64 {
        self.k * n * libm::fabs(n)
    }

    /// Splits a commanded surge force `tau_u` (N) and yaw moment `tau_r`
    /// (N m) into port and starboard thrust and rpm, saturating if enabled.
    pub fn allocate(&self, tau_u: f64, tau_r: f64) -> Allocation {
        let (t_p, t_s, saturated) = self.thrusts(tau_u, tau_r);
        let (tau_u, tau_r) = self.forces(t_p, t_s);
        Allocation {
            t_p,
            t_s,
            n_p: self.rpm(t_p),
            n_s: self.rpm(t_s),
            tau_u,
            tau_r,
            saturated,
        }
    }

    /// The surge force (N) and yaw moment (N m) the thrusters deliver for
    /// the demand `(tau_u, tau_r)`: [`Thrusters::allocate`]'s `tau_u` and
    /// `tau_r` without the shaft speeds, for the closed loop's RK4 stages,
    /// which need only the forces.
    #[inline(always)]
    pub fn delivered(&self, tau_u: f64, tau_r: f64) -> (f64, f64) {
        let (t_p, t_s, _) = self.thrusts(tau_u, tau_r);
        self.forces(t_p, t_s)
    }

    /// Port and starboard thrust (N) for the demand, saturated if enabled,
    /// and whether either was clipped.
    #[inline(always)]
    fn thrusts(&self, tau_u: f64, tau_r: f64) -> (f64, f64, bool) {
        let t_p = 0.5 * (tau_u + tau_r / self.lever);
        let t_s = 0.5 * (tau_u - tau_r / self.lever);
        if !self.saturate {
            return (t_p, t_s, false);
        }
        let max = self.max_thrust;
        let saturated = libm::fabs(t_p) > max || libm::fabs(t_s) > max;
        (t_p.clamp(-max, max), t_s.clamp(-max, max), saturated)
    }

    /// Surge force and yaw moment of the thrusts `t_p`, `t_s` (N).
    #[inline(always)]
    fn forces(&self, t_p: f64, t_s: f64) -> (f64, f64) {
        (t_p + t_s, (t_p - t_s) * self.lever)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn allocation_round_trips_without_saturation() {
        let th = Thrusters::JUBILEE;
        let a = th.allocate(12.0, -1.5);
        assert!((a.tau_u - 12.0).abs() < 1e-12 && (a.tau_r + 1.5).abs() < 1e-12);
        // -1.5 N m turns to port: starboard pushes harder.
        assert!(a.t_s > a.t_p);
        assert!((th.thrust(a.n_p) - a.t_p).abs() < 1e-12);
        assert!((th.thrust(a.n_s) - a.t_s).abs() < 1e-12);
        assert!(!a.saturated);
    }

    #[test]
    fn rated_thrust_at_1500_rpm() {
        let th = Thrusters::JUBILEE;
        assert!((th.rpm(RATED_THRUST) - 1500.0).abs() < 1e-9);
        assert!((th.rpm(-RATED_THRUST) + 1500.0).abs() < 1e-9);
    }

    #[test]
    fn saturation_clips_each_thruster() {
        let th = Thrusters {
            saturate: true,
            ..Thrusters::JUBILEE
        };
        let a = th.allocate(100.0, 0.0);
        assert!(a.saturated);
        assert_eq!(a.t_p, RATED_THRUST);
        assert_eq!(a.tau_u, 2.0 * RATED_THRUST);
        assert!((a.n_p - 1500.0).abs() < 1e-9);
    }

    #[test]
    fn bad_geometry_is_named() {
        let th = Thrusters {
            lever: 0.0,
            ..Thrusters::JUBILEE
        };
        assert_eq!(th.validate().unwrap_err().name, "lever");
        let th = Thrusters {
            k: f64::NAN,
            ..Thrusters::JUBILEE
        };
        assert_eq!(th.validate().unwrap_err().name, "k_thrust");
        // Regression: a subnormal k made the shaft speed infinite.
        let th = Thrusters {
            k: 5e-324,
            ..Thrusters::JUBILEE
        };
        assert_eq!(th.validate().unwrap_err().name, "k_thrust");
        let th = Thrusters {
            lever: 5e-324,
            ..Thrusters::JUBILEE
        };
        assert_eq!(th.validate().unwrap_err().name, "lever");
    }
}

//! The steady turn of eq. (2) and the turn radius a waypoint mission
//! uses by default (docs/waypoints.md, "The default turn radius").
//!
//! In a steady turn `nu_dot = 0`: with `u` the cruise speed and
//! `r = u / R`, the sway row of eq. (2) with `tau_v = 0`,
//!
//! ```text
//! 0 = -m11 u r - (d22 + dn22 |v|) v - (d23 + dn23 |r|) r,
//! ```
//!
//! gives `v` in closed form, and the surge and yaw rows give the force and
//! moment that hold the turn, `tau = C(nu) nu + D(nu) nu`; the thrusters'
//! allocation (`Thrusters`) splits them into the two thrusts.

use nalgebra::Vector3;

use crate::error::ParamError;
use crate::math;
use crate::params::VehicleParams;
use crate::plant::Plant;
use crate::thruster::{Thrusters, RATED_THRUST};

/// Share of [`RATED_THRUST`] the steady turn of the default radius needs
/// on the busier thruster: 80 %, the rest left to the law's corrections.
pub const TURN_THRUST_SHARE: f64 = 0.8;

/// The steady turn of eq. (2) at surge speed `u` on a circle of radius `R`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteadyTurn {
    /// Surge velocity `u`, m/s.
    pub u: f64,
    /// Sway velocity `v` from the sway row, m/s.
    pub v: f64,
    /// Yaw rate `r = u / R`, rad/s.
    pub r: f64,
    /// Surge force that holds the turn, N.
    pub tau_u: f64,
    /// Yaw moment that holds the turn, N m.
    pub tau_r: f64,
    /// Port and starboard thrust of the allocation, N.
    pub thrusts: [f64; 2],
}

impl SteadyTurn {
    /// The steady turn of `vehicle` at `u` (m/s) on radius `radius` (m),
    /// turning to starboard (`r > 0`; the turn to port is its mirror, with
    /// the thrusts swapped).
    pub fn new(
        vehicle: &VehicleParams,
        thrusters: &Thrusters,
        u: f64,
        radius: f64,
    ) -> Result<Self, ParamError> {
        let plant = Plant::new(vehicle)?;
        let c = plant.coefficients();
        let r = u / radius;
        // (d22 + dn22 |v|) v = b.
        let b = -c.m11 * u * r - (c.d23 + c.dn23 * libm::fabs(r)) * r;
        let v = if c.dn22 > 0.0 {
            let mag =
                (math::sqrt(c.d22 * c.d22 + 4.0 * c.dn22 * libm::fabs(b)) - c.d22) / (2.0 * c.dn22);
            libm::copysign(mag, b)
        } else {
            b / c.d22
        };
        let tau = -plant.forces(&Vector3::new(u, v, r), &Vector3::zeros());
        let a = thrusters.allocate(tau[0], tau[2]);
        Ok(Self {
            u,
            v,
            r,
            tau_u: tau[0],
            tau_r: tau[2],
            thrusts: [a.t_p, a.t_s],
        })
    }

    /// The larger of the two thrusts' magnitudes, N.
    pub fn peak_thrust(&self) -> f64 {
        libm::fmax(libm::fabs(self.thrusts[0]), libm::fabs(self.thrusts[1]))
    }
}

/// The smallest radius (m) whose steady turn at `u` (m/s) needs at most
/// `share` of [`RATED_THRUST`] on either thruster, by bisection on the
/// radius (the peak thrust falls as the radius grows) to 1e-9 relative.
/// Refuses a speed at which even the straight line needs more.
pub fn smallest_radius(
    vehicle: &VehicleParams,
    thrusters: &Thrusters,
    u: f64,
    share: f64,
) -> Result<f64, ParamError> {
    let limit = share * RATED_THRUST;
    let peak =
        |radius: f64| SteadyTurn::new(vehicle, thrusters, u, radius).map(|t| t.peak_thrust());
    let (mut lo, mut hi) = (1e-3, 1e6);
    if peak(hi)? > limit {
        return Err(ParamError::new(
            "cruise_speed",
            u,
            "the straight line at this speed needs more than the thrusters' rating",
        ));
    }
    while hi - lo > 1e-9 * hi {
        let mid = 0.5 * (lo + hi);
        if peak(mid)? > limit {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(hi)
}

/// The default turn radius at cruise speed `u` (m/s), m: the smallest whose
/// steady turn needs at most [`TURN_THRUST_SHARE`] of [`RATED_THRUST`] with
/// [`VehicleParams::JUBILEE`] and [`Thrusters::JUBILEE`] (5.74 m at
/// 1 m/s; docs/waypoints.md).
pub fn default_turn_radius(u: f64) -> Result<f64, ParamError> {
    smallest_radius(
        &VehicleParams::JUBILEE,
        &Thrusters::JUBILEE,
        u,
        TURN_THRUST_SHARE,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The turn found satisfies all three rows of eq. (2) at rest
    /// (`nu_dot = 0`) and needs exactly the share asked for.
    #[test]
    fn the_default_radius_is_a_steady_turn_at_80_percent() {
        let th = Thrusters::JUBILEE;
        let radius = default_turn_radius(1.0).unwrap();
        let turn = SteadyTurn::new(&VehicleParams::JUBILEE, &th, 1.0, radius).unwrap();
        let plant = Plant::new(&VehicleParams::JUBILEE).unwrap();
        let nu = Vector3::new(turn.u, turn.v, turn.r);
        let rest = plant.forces(&nu, &Vector3::new(turn.tau_u, 0.0, turn.tau_r));
        assert!(rest.norm() < 1e-12, "{rest:?}");
        assert!((turn.peak_thrust() / RATED_THRUST - 0.8).abs() < 1e-8);
        // A turn to starboard: more port thrust; the vehicle slips outward.
        assert!(turn.thrusts[0] > turn.thrusts[1] && turn.v < 0.0);
        // The number the documentation gives.
        assert!((radius - 5.7408).abs() < 5e-5, "{radius}");
        // A tighter turn needs more, a wider one less.
        let tight = SteadyTurn::new(&VehicleParams::JUBILEE, &th, 1.0, 0.9 * radius).unwrap();
        assert!(tight.peak_thrust() > 0.8 * RATED_THRUST);
    }

    #[test]
    fn a_speed_the_thrusters_cannot_hold_is_refused() {
        assert_eq!(default_turn_radius(3.0).unwrap_err().name, "cruise_speed");
        assert!(default_turn_radius(2.0).unwrap() > default_turn_radius(1.0).unwrap());
    }
}

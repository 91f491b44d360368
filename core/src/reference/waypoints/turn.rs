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
        Ok(Self::of(&Plant::new(vehicle)?, thrusters, u, radius))
    }

    fn of(plant: &Plant, thrusters: &Thrusters, u: f64, radius: f64) -> Self {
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
        Self {
            u,
            v,
            r,
            tau_u: tau[0],
            tau_r: tau[2],
            thrusts: [a.t_p, a.t_s],
        }
    }

    /// The larger of the two thrusts' magnitudes, N.
    pub fn peak_thrust(&self) -> f64 {
        libm::fmax(libm::fabs(self.thrusts[0]), libm::fabs(self.thrusts[1]))
    }
}

/// Largest radius of the search, m: beyond it the turn is a straight line.
const WIDEST: f64 = 1e4;
/// Smallest radius of the search, m.
const TIGHTEST: f64 = 1e-2;

/// The smallest radius `R` (m) such that the steady turn at `u` (m/s) on
/// `R` and on every wider radius needs at most `share` of [`RATED_THRUST`]
/// on either thruster. The peak thrust need not fall as the radius grows
/// (at 2 m/s the sway-yaw coupling of eq. 2 makes an 8 m turn cheaper
/// than a 15 m one), so the search walks down from 10 km in steps of
/// 1 % until a turn needs more, then bisects that step to 1e-9 relative.
/// Refuses a speed at which even the straight line needs more.
pub fn smallest_radius(
    vehicle: &VehicleParams,
    thrusters: &Thrusters,
    u: f64,
    share: f64,
) -> Result<f64, ParamError> {
    let plant = Plant::new(vehicle)?;
    let limit = share * RATED_THRUST;
    let fits = |radius: f64| SteadyTurn::of(&plant, thrusters, u, radius).peak_thrust() <= limit;
    if !fits(WIDEST) {
        return Err(ParamError::new(
            "cruise_speed",
            u,
            "the straight line at this speed needs more than the thrusters' rating",
        ));
    }
    let mut hi = WIDEST;
    while hi > TIGHTEST && fits(0.99 * hi) {
        hi *= 0.99;
    }
    if hi <= TIGHTEST {
        return Ok(TIGHTEST);
    }
    let mut lo = 0.99 * hi;
    while hi - lo > 1e-9 * hi {
        let mid = 0.5 * (lo + hi);
        if fits(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(hi)
}

/// The default turn radius at cruise speed `u` (m/s), m: the smallest whose
/// steady turn, and that of every wider radius, needs at most
/// [`TURN_THRUST_SHARE`] of [`RATED_THRUST`] with [`VehicleParams::JUBILEE`]
/// and [`Thrusters::JUBILEE`] (5.74 m at 1 m/s; docs/waypoints.md).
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

    /// At 2 m/s an 8 m turn needs less than 80 % but a 15 m one more: the
    /// default is the radius above which every turn fits (33.28 m), not
    /// the first that fits.
    #[test]
    fn every_wider_turn_fits_where_the_thrust_is_not_monotone() {
        let (v, th) = (VehicleParams::JUBILEE, Thrusters::JUBILEE);
        let peak = |radius| SteadyTurn::new(&v, &th, 2.0, radius).unwrap().peak_thrust();
        let limit = TURN_THRUST_SHARE * RATED_THRUST;
        assert!(peak(8.0) < limit && peak(15.0) > limit);
        let radius = default_turn_radius(2.0).unwrap();
        assert!((radius - 33.276).abs() < 1e-3, "{radius}");
        for i in 0..2000 {
            let wider = radius * (1.0 + i as f64 * 0.01);
            assert!(peak(wider) <= limit * (1.0 + 1e-9), "{wider}");
        }
        assert!(peak(0.999 * radius) > limit);
    }
}

//! The units of the model description, and the conversions between the
//! FMU's SI units and the core's thruster units.
//!
//! Every variable of the FMU is in SI units. The core keeps thruster
//! speeds in rpm and the thrust coefficient `k` of `T = k n|n|` in N/rpm²
//! (docs/paper-notes.md section 6); the FMU converts at its boundary:
//! speeds are reported in rad/s ([`RAD_S_PER_RPM`]) and `k_thrust` is set
//! in N/(rad/s)² = N·s²/rad² ([`k_to_core`]), so that `T = k n|n|` holds
//! with the FMU's own `k_thrust`, `n_p` and `n_s`. Display units (`deg`,
//! `deg/s`, `rpm`, `N/rpm2`) let tools show the human units.

use core::f64::consts::PI;

/// rad/s in one rpm: `2π / 60`.
pub const RAD_S_PER_RPM: f64 = PI / 30.0;

/// Degrees in one radian (display factor of `deg` and `deg/s`).
pub const DEG_PER_RAD: f64 = 180.0 / PI;

pub use fmi_layer::base::xml::Unit;

const fn unit(name: &'static str, base: [i32; 4]) -> Unit {
    Unit::si(name, base)
}

/// The SI thrust-coefficient unit of `k_thrust`, N/(rad/s)².
pub const THRUST_COEFFICIENT: &str = "N.s2/rad2";

/// Units of the model description.
pub const UNITS: [Unit; 23] = [
    unit("m", [0, 1, 0, 0]),
    Unit {
        display: &[("deg", DEG_PER_RAD)],
        ..unit("rad", [0, 0, 0, 1])
    },
    unit("s", [0, 0, 1, 0]),
    unit("m/s", [0, 1, -1, 0]),
    unit("m/s2", [0, 1, -2, 0]),
    unit("m/s3", [0, 1, -3, 0]),
    unit("m/s4", [0, 1, -4, 0]),
    Unit {
        display: &[("deg/s", DEG_PER_RAD), ("rpm", 1.0 / RAD_S_PER_RPM)],
        ..unit("rad/s", [0, 0, -1, 1])
    },
    unit("rad/s2", [0, 0, -2, 1]),
    unit("1/s", [0, 0, -1, 0]),
    unit("1/m", [0, -1, 0, 0]),
    unit("N", [1, 1, -2, 0]),
    unit("N.m", [1, 2, -2, 0]),
    unit("N/s", [1, 1, -3, 0]),
    unit("N.m/s", [1, 2, -3, 0]),
    unit("kg", [1, 0, 0, 0]),
    unit("kg.m", [1, 1, 0, 0]),
    unit("kg.m2", [1, 2, 0, 0]),
    unit("kg/s", [1, 0, -1, 0]),
    unit("kg/m", [1, -1, 0, 0]),
    unit("kg.m/s", [1, 1, -1, 0]),
    unit("kg.m2/s", [1, 2, -1, 0]),
    Unit {
        display: &[("N/rpm2", RAD_S_PER_RPM * RAD_S_PER_RPM)],
        ..unit(THRUST_COEFFICIENT, [1, 1, 0, -2])
    },
];

/// The core's thrust coefficient (N/rpm²) of `k` in N/(rad/s)²: with
/// `n = RAD_S_PER_RPM · n_rpm`, `k n² = (k · RAD_S_PER_RPM²) n_rpm²`.
pub const fn k_to_core(k: f64) -> f64 {
    k * RAD_S_PER_RPM * RAD_S_PER_RPM
}

/// The thrust coefficient in N/(rad/s)² of the core's `k_rpm` (N/rpm²):
/// of the doubles next to `k_rpm / RAD_S_PER_RPM²`, the one that
/// [`k_to_core`] takes back to exactly `k_rpm`, so that the FMU's default
/// reaches the core as the core's own default.
pub const fn k_from_core(k_rpm: f64) -> f64 {
    let guess = k_rpm / RAD_S_PER_RPM / RAD_S_PER_RPM;
    let bits = guess.to_bits() as i64;
    let mut d = -4;
    while d <= 4 {
        let k = f64::from_bits((bits + d) as u64);
        if k_to_core(k) == k_rpm {
            return k;
        }
        d += 1;
    }
    guess
}

#[cfg(test)]
mod tests {
    use super::*;
    use auv_core::thruster::Thrusters;

    #[test]
    fn the_default_thrust_coefficient_reaches_the_core_exactly() {
        let k = Thrusters::JUBILEE.k;
        assert_eq!(k_to_core(k_from_core(k)), k);
        // 2.9 kgf at 1500 rpm = 50π rad/s.
        let n = 1500.0 * RAD_S_PER_RPM;
        let t = k_from_core(k) * n * n;
        assert!((t - auv_core::thruster::RATED_THRUST).abs() < 1e-12, "{t}");
    }

    #[test]
    fn display_factors_are_the_conversions() {
        let rpm = UNITS.iter().find(|u| u.name == "rad/s").unwrap().display[1];
        assert_eq!(rpm.0, "rpm");
        assert!((rpm.1 * 2.0 * PI - 60.0).abs() < 1e-12);
        let k = UNITS.iter().find(|u| u.name == THRUST_COEFFICIENT).unwrap();
        assert_eq!(k.display[0].1, k_to_core(1.0));
    }
}

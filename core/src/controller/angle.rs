//! Angles wrapped to one turn.

use core::f64::consts::PI;

use crate::math;

/// Wraps an angle to `(-pi, pi]`, rad.
pub fn wrap_angle(a: f64) -> f64 {
    if a > -PI && a <= PI {
        // Already in range: the usual case for the law's heading errors.
        return a;
    }
    let turns = (a + PI) / (2.0 * PI);
    let w = a - 2.0 * PI * math::floor(turns);
    if w <= -PI {
        w + 2.0 * PI
    } else {
        w
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_angle_range() {
        assert_eq!(wrap_angle(PI), PI);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-15);
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
        assert!((wrap_angle(0.3 - 4.0 * PI) - 0.3).abs() < 1e-14);
    }
}

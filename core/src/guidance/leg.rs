//! A straight leg between two waypoints, the vehicle's errors to it, and
//! the switch to the next one.

use crate::math;

/// The straight line from one waypoint to the next, m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Leg {
    from: [f64; 2],
    /// Unit tangent `[cos pi_h, sin pi_h]`.
    tangent: [f64; 2],
    /// Path-tangential angle `pi_h = atan2(dy, dx)`, rad.
    angle: f64,
    /// Length, m.
    length: f64,
}

/// The vehicle's position in a leg's frame, m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegErrors {
    /// Along-track distance from the leg's start, m (negative before it).
    pub along: f64,
    /// Cross-track error `y_e`, m: positive to the left of the leg (the
    /// side `pi_h + pi/2` points to).
    pub cross: f64,
}

impl Leg {
    /// The leg from `from` to `to` (m), or `None` where they coincide.
    pub fn new(from: [f64; 2], to: [f64; 2]) -> Option<Self> {
        let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
        let length = math::sqrt(dx * dx + dy * dy);
        if length == 0.0 || !length.is_finite() {
            return None;
        }
        Some(Self {
            from,
            tangent: [dx / length, dy / length],
            angle: libm::atan2(dy, dx),
            length,
        })
    }

    /// The path-tangential angle `pi_h`, rad.
    pub fn angle(&self) -> f64 {
        self.angle
    }

    /// The leg's length, m.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Along- and cross-track errors of the position `p` (m):
    /// `x_e = (p - p_k) . t`, `y_e = -(x - x_k) sin pi_h + (y - y_k) cos pi_h`.
    pub fn errors(&self, p: [f64; 2]) -> LegErrors {
        let (dx, dy) = (p[0] - self.from[0], p[1] - self.from[1]);
        let [c, s] = self.tangent;
        LegErrors {
            along: dx * c + dy * s,
            cross: -dx * s + dy * c,
        }
    }
}

/// The leg to follow from position `p` (m) on the mission `points`, given
/// the leg followed until now: the next leg is taken once the along-track
/// distance left on the current one is at most `switch_distance` (m). The
/// last leg is kept to its end and beyond (the vehicle holds its line).
/// `points` has at least two entries, no two consecutive ones equal.
pub fn active_leg(points: &[[f64; 2]], current: usize, p: [f64; 2], switch_distance: f64) -> usize {
    let last = points.len().saturating_sub(2);
    let mut k = current.min(last);
    while k < last {
        let Some(leg) = Leg::new(points[k], points[k + 1]) else {
            break;
        };
        if leg.length() - leg.errors(p).along > switch_distance {
            break;
        }
        k += 1;
    }
    k
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_in_the_leg_frame() {
        let leg = Leg::new([1.0, 1.0], [4.0, 5.0]).unwrap();
        assert_eq!(leg.length(), 5.0);
        // 2 m along, 1 m to the left.
        let p = [1.0 + 0.6 * 2.0 - 0.8, 1.0 + 0.8 * 2.0 + 0.6];
        let e = leg.errors(p);
        assert!((e.along - 2.0).abs() < 1e-15 && (e.cross - 1.0).abs() < 1e-15);
        assert!(Leg::new([2.0, 2.0], [2.0, 2.0]).is_none());
    }

    #[test]
    fn switching_by_along_track_distance() {
        let pts = [[0.0, 0.0], [100.0, 0.0], [100.0, 100.0], [0.0, 100.0]];
        assert_eq!(active_leg(&pts, 0, [50.0, 3.0], 5.0), 0);
        assert_eq!(active_leg(&pts, 0, [95.5, -20.0], 5.0), 1);
        // Two switches at once, the last leg kept beyond its end.
        assert_eq!(active_leg(&pts, 0, [99.0, 99.0], 5.0), 2);
        assert_eq!(active_leg(&pts, 2, [-50.0, 100.0], 5.0), 2);
        // Never back.
        assert_eq!(active_leg(&pts, 1, [0.0, 0.0], 5.0), 1);
    }
}

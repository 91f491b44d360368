//! A waypoint mission, [`Waypoints`]: its construction from
//! the points (legs, corners, the timeline of its pieces) and its
//! sampling as a [`Reference`] that is C3 in time (docs/waypoints.md).
//!
//! The reference starts from rest at the first waypoint with the paper's
//! acceleration (0.02 m/s²), eased into the cruise speed so that the jerk
//! stays continuous; then it runs at the cruise speed `U` on the straight
//! legs, exactly on the line through their waypoints, and turns inside
//! each corner on a polynomial of degree 7 in time per axis whose
//! curvature never exceeds `1/R` (docs/waypoints.md). After the last waypoint it
//! goes on straight along the last leg at `U`.

use crate::error::ParamError;
use crate::params::VehicleParams;
use crate::reference::frame::PathFrame;
use crate::reference::sample::{PathSample, Reference};
use crate::thruster::Thrusters;

use super::blend::{self, Septic, Timed};
use super::limits::{
    ACCEL, CUT_MARGIN, DEFAULT_CRUISE_SPEED, EASE, MAX_CORNERS, MAX_CRUISE_SPEED, MAX_KNOTS,
    MAX_LEGS, MAX_TURN, MAX_TURN_RADIUS, MAX_WAYPOINTS, MIN_CRUISE_SPEED, MIN_CUT, MIN_TURN_RADIUS,
    RAMP,
};
use super::turn::{default_turn_radius, smallest_radius};

/// A waypoint mission as a time-parametrized [`Reference`]. `Copy`, no
/// allocation: fixed arrays sized for [`MAX_WAYPOINTS`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Waypoints {
    n: usize,
    points: [[f64; 2]; MAX_WAYPOINTS],
    /// Unit direction of each leg.
    dirs: [[f64; 2]; MAX_LEGS],
    speed: f64,
    radius: f64,
    /// Where and when (m, s) the straight part of each leg begins.
    line_p: [[f64; 2]; MAX_LEGS],
    line_t: [f64; MAX_LEGS],
    /// When each corner's blend begins (s), one over its duration (1/s),
    /// and its polynomial.
    corner_t: [f64; MAX_CORNERS],
    corner_rate: [f64; MAX_CORNERS],
    corner: [Timed; MAX_CORNERS],
    /// Cut-back, pass distance (m) and largest curvature (1/m) per corner.
    cut: [f64; MAX_CORNERS],
    pass: [f64; MAX_CORNERS],
    kappa: [f64; MAX_CORNERS],
    /// The smallest speed after the start, m/s.
    min_speed: f64,
    /// Start times of the pieces after the start: line 0, corner 0,
    /// line 1, ... (`2 n - 3` of them), s.
    knots: [f64; MAX_KNOTS],
    /// For [`GRID`] equal intervals from the first knot to the last, how
    /// many knots lie at or before the interval's start: where the search
    /// for the piece of a time begins.
    grid: [u8; GRID],
    /// [`GRID`] over the time from the first knot to the last, 1/s.
    grid_rate: f64,
}

/// Intervals of the lookup grid over the knots' times.
const GRID: usize = 256;

/// A refused mission: `waypoints` at the waypoint `index` (0-based).
fn bad_point(index: usize, value: f64, reason: &'static str) -> ParamError {
    ParamError::new("waypoints", value, reason).at(index)
}

impl Waypoints {
    /// A mission through `points` (m) at `cruise_speed` (m/s, in
    /// [[`MIN_CRUISE_SPEED`], [`MAX_CRUISE_SPEED`]]) turning on
    /// `turn_radius` (m, in [[`MIN_TURN_RADIUS`], [`MAX_TURN_RADIUS`]];
    /// `None`: [`default_turn_radius`] at that speed).
    ///
    /// Refused, by name (`waypoints` with the index of the waypoint,
    /// `cruise_speed`, `turn_radius`): fewer than 2 or more than
    /// [`MAX_WAYPOINTS`] points, a coordinate that is not finite, a leg
    /// shorter than the turns at its ends need (the first leg also the
    /// start from rest, [`Self::start_distance`]), a turn sharper than
    /// [`MAX_TURN`], a speed or radius out of range, a radius whose
    /// steady turn needs more than the thrusters' rating.
    pub fn new(
        points: &[[f64; 2]],
        cruise_speed: f64,
        turn_radius: Option<f64>,
    ) -> Result<Self, ParamError> {
        let n = points.len();
        if !(2..=MAX_WAYPOINTS).contains(&n) {
            return Err(ParamError::new(
                "waypoints",
                n as f64,
                "a mission needs 2 to 64 waypoints",
            ));
        }
        let speed = cruise_speed;
        if !(MIN_CRUISE_SPEED..=MAX_CRUISE_SPEED).contains(&speed) {
            return Err(ParamError::new(
                "cruise_speed",
                speed,
                "must be in [0.2, 2] m/s",
            ));
        }
        let radius = Self::checked_radius(turn_radius, speed)?;
        for (i, p) in points.iter().enumerate() {
            for v in *p {
                if !v.is_finite() {
                    return Err(bad_point(i, v, "coordinates must be finite numbers"));
                }
            }
        }
        let mut w = Self::empty(points, speed, radius);
        let lengths = w.legs(points)?;
        let times = w.corners()?;
        w.check_lengths(&lengths)?;
        w.timeline(&lengths, &times);
        w.fill_grid();
        Ok(w)
    }

    /// The turn radius asked for, checked (m), or the default one at
    /// `speed` (m/s).
    fn checked_radius(turn_radius: Option<f64>, speed: f64) -> Result<f64, ParamError> {
        match turn_radius {
            Some(r) => {
                if !(MIN_TURN_RADIUS..=MAX_TURN_RADIUS).contains(&r) {
                    return Err(ParamError::new("turn_radius", r, "must be in [1, 1000] m"));
                }
                let vehicle = VehicleParams::JUBILEE;
                let th = Thrusters::JUBILEE;
                if r < smallest_radius(&vehicle, &th, speed, 1.0)? {
                    return Err(ParamError::new(
                        "turn_radius",
                        r,
                        "its steady turn at the cruise speed needs more than the thrusters' rating",
                    ));
                }
                Ok(r)
            }
            None => default_turn_radius(speed),
        }
    }

    /// The mission through `points` at `speed` (m/s) on `radius` (m)
    /// before its legs, corners and timeline are worked out.
    fn empty(points: &[[f64; 2]], speed: f64, radius: f64) -> Self {
        let n = points.len();
        let mut w = Self {
            n,
            points: [[0.0; 2]; MAX_WAYPOINTS],
            dirs: [[0.0; 2]; MAX_LEGS],
            speed,
            radius,
            line_p: [[0.0; 2]; MAX_LEGS],
            line_t: [0.0; MAX_LEGS],
            corner_t: [0.0; MAX_CORNERS],
            corner_rate: [0.0; MAX_CORNERS],
            corner: [Timed::default(); MAX_CORNERS],
            cut: [0.0; MAX_CORNERS],
            pass: [0.0; MAX_CORNERS],
            kappa: [0.0; MAX_CORNERS],
            min_speed: speed,
            knots: [0.0; MAX_KNOTS],
            grid: [1; GRID],
            grid_rate: 0.0,
        };
        w.points[..n].copy_from_slice(points);
        w
    }

    /// The direction of each leg; gives the legs' lengths (m). Refuses a
    /// waypoint that repeats the one before.
    fn legs(&mut self, points: &[[f64; 2]]) -> Result<[f64; MAX_LEGS], ParamError> {
        let n = self.n;
        let mut lengths = [0.0; MAX_LEGS];
        for i in 0..n - 1 {
            let (a, b) = (points[i], points[i + 1]);
            let len = libm::hypot(b[0] - a[0], b[1] - a[1]);
            if len.is_nan() || len == 0.0 {
                return Err(bad_point(i + 1, 0.0, "a waypoint repeats the one before"));
            }
            lengths[i] = len;
            self.dirs[i] = [(b[0] - a[0]) / len, (b[1] - a[1]) / len];
        }
        Ok(lengths)
    }

    /// The cut-back, pass distance and curvature of each corner, and the
    /// smallest speed; gives each corner's duration (s). Refuses a turn
    /// sharper than [`MAX_TURN`].
    fn corners(&mut self) -> Result<[f64; MAX_CORNERS], ParamError> {
        let (n, speed, radius) = (self.n, self.speed, self.radius);
        let mut times = [0.0; MAX_CORNERS];
        for (k, time) in times.iter_mut().enumerate().take(n.saturating_sub(2)) {
            let (di, dout) = (self.dirs[k], self.dirs[k + 1]);
            let cross = di[0] * dout[1] - di[1] * dout[0];
            let theta = libm::fabs(libm::atan2(cross, di[0] * dout[0] + di[1] * dout[1]));
            if theta > MAX_TURN {
                return Err(bad_point(
                    k + 1,
                    theta.to_degrees(),
                    "the turn (deg) is sharper than 150 deg",
                ));
            }
            let shape = blend::shape(theta);
            let c = radius * shape.kappa.max(MIN_CUT) * (1.0 + CUT_MARGIN);
            self.cut[k] = c;
            self.pass[k] = c * shape.pass;
            self.kappa[k] = shape.kappa / c;
            self.min_speed = self.min_speed.min(speed * shape.min_speed);
            *time = blend::time_ratio(theta) * c / speed;
        }
        Ok(times)
    }

    /// The cut-back at waypoint `j` (m; none at the ends).
    fn cut_at(&self, j: usize) -> f64 {
        if j == 0 || j == self.n - 1 {
            0.0
        } else {
            self.cut[j - 1]
        }
    }

    /// Refuses a leg (of length `lengths`, m) shorter than the turns at
    /// its ends need, on the first leg with the start from rest.
    fn check_lengths(&self, lengths: &[f64; MAX_LEGS]) -> Result<(), ParamError> {
        let start = Self::start_distance_at(self.speed);
        for (i, &len) in lengths.iter().enumerate().take(self.n - 1) {
            let need = self.cut_at(i) + self.cut_at(i + 1) + if i == 0 { start } else { 0.0 };
            if len < need {
                return Err(bad_point(
                    i + 1,
                    len,
                    "too close (m) to the waypoint before: the turns at both ends \
                     (on the first leg also the start from rest) need more",
                ));
            }
        }
        Ok(())
    }

    /// The timeline: where and when each straight begins, each corner's
    /// polynomial, and the knots, from the legs' `lengths` (m) and the
    /// corners' durations `times` (s).
    fn timeline(&mut self, lengths: &[f64; MAX_LEGS], times: &[f64; MAX_CORNERS]) {
        let (n, speed) = (self.n, self.speed);
        let start = Self::start_distance_at(speed);
        let points = self.points;
        let p0 = points[0];
        let d0 = self.dirs[0];
        self.line_p[0] = [p0[0] + start * d0[0], p0[1] + start * d0[1]];
        self.line_t[0] = (RAMP + EASE) * speed / ACCEL;
        for k in 0..n.saturating_sub(2) {
            let straight =
                lengths[k] - self.cut_at(k) - self.cut_at(k + 1) - if k == 0 { start } else { 0.0 };
            let (c, corner, di, dout) =
                (self.cut[k], points[k + 1], self.dirs[k], self.dirs[k + 1]);
            let a = [corner[0] - c * di[0], corner[1] - c * di[1]];
            let b = [corner[0] + c * dout[0], corner[1] + c * dout[1]];
            self.corner_t[k] = self.line_t[k] + straight / speed;
            self.corner_rate[k] = 1.0 / times[k];
            self.corner[k] =
                Septic::new(a, b, di, dout, speed * times[k]).timed(self.corner_rate[k]);
            self.line_t[k + 1] = self.corner_t[k] + times[k];
            self.line_p[k + 1] = b;
        }
        for k in 0..2 * n - 3 {
            self.knots[k] = if k % 2 == 0 {
                self.line_t[k / 2]
            } else {
                self.corner_t[k / 2]
            };
        }
    }

    /// The lookup grid over the knots' times ([`GRID`] intervals).
    fn fill_grid(&mut self) {
        let m = 2 * self.n - 3;
        let span = self.knots[m - 1] - self.knots[0];
        if span > 0.0 {
            self.grid_rate = GRID as f64 / span;
            for (b, g) in self.grid.iter_mut().enumerate() {
                let t = self.knots[0] + b as f64 / self.grid_rate;
                *g = self.knots[..m].partition_point(|&k| k <= t) as u8;
            }
        }
    }

    /// A mission through `points` at the paper's 1 m/s on the default
    /// turn radius (5.74 m).
    pub fn with_defaults(points: &[[f64; 2]]) -> Result<Self, ParamError> {
        Self::new(points, DEFAULT_CRUISE_SPEED, None)
    }

    /// Distance the start from rest takes to reach `speed` (m/s), m:
    /// `0.696 U² / a` (34.8 m at 1 m/s).
    pub(super) fn start_distance_at(speed: f64) -> f64 {
        let (t1, tb) = (RAMP * speed / ACCEL, EASE * speed / ACCEL);
        0.5 * ACCEL * t1 * t1 + ACCEL * t1 * tb + 0.35 * ACCEL * tb * tb
    }

    /// Distance along the first leg the start from rest takes to reach the
    /// cruise speed, m (34.8 m at 1 m/s).
    pub fn start_distance(&self) -> f64 {
        Self::start_distance_at(self.speed)
    }

    /// Time at which the start from rest reaches the cruise speed, s
    /// (`1.2 U / a`, 60 s at 1 m/s).
    pub fn start_time(&self) -> f64 {
        self.line_t[0]
    }

    /// The waypoints, m.
    pub fn points(&self) -> &[[f64; 2]] {
        &self.points[..self.n]
    }

    /// Cruise speed `U`, m/s.
    pub fn cruise_speed(&self) -> f64 {
        self.speed
    }

    /// Turn radius `R`: the bound on the curvature is `1/R`, m.
    pub fn turn_radius(&self) -> f64 {
        self.radius
    }

    /// Unit direction of leg `leg` (1-based: leg 1 joins waypoints 0 and 1).
    pub fn direction(&self, leg: usize) -> [f64; 2] {
        self.dirs[leg - 1]
    }

    /// How far before and after waypoint `index` (0-based) the turn begins
    /// and ends along the legs, m (0 at the first and last waypoint).
    pub fn cut_back(&self, index: usize) -> f64 {
        self.corner_index(index).map_or(0.0, |k| self.cut[k])
    }

    /// How far from waypoint `index` (0-based) the path passes, m: the
    /// distance to the middle of its turn, the closest point (0 at the
    /// first and last waypoint, which the path goes through).
    pub fn pass_distance(&self, index: usize) -> f64 {
        self.corner_index(index).map_or(0.0, |k| self.pass[k])
    }

    /// The blend of waypoint `index` (0-based) as `(start, end)` times, s;
    /// `None` at the first and last waypoint.
    pub fn turn_times(&self, index: usize) -> Option<(f64, f64)> {
        let k = self.corner_index(index)?;
        Some((self.corner_t[k], self.line_t[k + 1]))
    }

    /// The times (s) at which the pieces of the reference meet: the end of
    /// the constant acceleration, the end of the start, and the start and
    /// end of each turn.
    pub fn joints(&self) -> impl Iterator<Item = f64> + '_ {
        core::iter::once(RAMP * self.speed / ACCEL)
            .chain(self.knots[..2 * self.n - 3].iter().copied())
    }

    /// The largest curvature of the path, 1/m: at most `1 / turn_radius`
    /// (0 for a mission of one leg).
    pub fn max_curvature(&self) -> f64 {
        self.kappa[..self.n - 2].iter().fold(0.0, |a, &k| a.max(k))
    }

    /// The smallest speed of the reference after the start, m/s: at least
    /// [`SPEED_FLOOR`](super::limits::SPEED_FLOOR) times the cruise speed.
    pub fn min_speed(&self) -> f64 {
        self.min_speed
    }

    /// Time at which the reference passes the last waypoint, s; after it,
    /// it goes on straight along the last leg at the cruise speed.
    pub fn arrival_time(&self) -> f64 {
        let last = self.n - 2;
        let p = self.line_p[last];
        let end = self.points[self.n - 1];
        self.line_t[last] + libm::hypot(end[0] - p[0], end[1] - p[1]) / self.speed
    }

    /// The leg tracked at time `t` (s), 1-based (leg `i` joins waypoints
    /// `i - 1` and `i`): a turn counts as the leg it leads into, and after
    /// the last waypoint the last leg goes on.
    pub fn leg_at(&self, t: f64) -> usize {
        (self.piece(t) / 2 + 1).min(self.n - 1)
    }

    /// The reference's speed `|p'|` (m/s) and yaw rate (rad/s, speed times
    /// signed curvature): `ubar_d` and `rbar_d` of eq. (8) at time `t` (s).
    pub fn speed_and_yaw_rate(&self, t: f64) -> (f64, f64) {
        let f = PathFrame::from_sample(&self.sample(t));
        (f.speed, f.rbar)
    }

    /// The heading of the first leg, rad, and where the vehicle's body
    /// origin starts so that the transformed point of eq. (10), `eps`
    /// metres ahead of it, sits on the first waypoint: `(x, y, psi)`.
    pub fn start_pose(&self, eps: f64) -> [f64; 3] {
        let (p, d) = (self.points[0], self.dirs[0]);
        [
            p[0] - eps * d[0],
            p[1] - eps * d[1],
            libm::atan2(d[1], d[0]),
        ]
    }

    /// How many knots lie at or before `t` (s): 0 in the start, then
    /// odd on a line, even in a turn. The grid gives where to begin; the
    /// scans make the count exact whatever its rounding.
    #[inline(always)]
    fn piece(&self, t: f64) -> usize {
        let m = 2 * self.n - 3;
        let k0 = self.knots[0];
        // Before the first knot, or NaN: the start.
        if t < k0 || t.is_nan() {
            return 0;
        }
        // Saturating: a time past the last knot lands in the last interval.
        let b = (((t - k0) * self.grid_rate) as usize).min(GRID - 1);
        let mut j = self.grid[b] as usize;
        while j < m && self.knots[j] <= t {
            j += 1;
        }
        while self.knots[j - 1] > t {
            j -= 1;
        }
        j
    }

    fn corner_index(&self, index: usize) -> Option<usize> {
        (1..self.n - 1).contains(&index).then(|| index - 1)
    }

    /// The start from rest along the first leg: distance, speed,
    /// acceleration and jerk at `t` (s).
    #[inline(always)]
    fn start(&self, t: f64) -> [f64; 4] {
        let (a, u) = (ACCEL, self.speed);
        let (t1, tb) = (RAMP * u / a, EASE * u / a);
        if t < t1 {
            return [0.5 * a * t * t, a * t, a, 0.0];
        }
        // a(tau) = a (1 - 3 tau² + 2 tau³): the acceleration eases to 0
        // with zero jerk at both ends.
        let tau = (t - t1) / tb;
        let t2 = tau * tau;
        [
            0.5 * a * t1 * t1
                + a * t1 * tb * tau
                + a * tb * tb * t2 * (0.5 - t2 * (0.25 - 0.1 * tau)),
            a * t1 + a * tb * tau * (1.0 - t2 + 0.5 * t2 * tau),
            a * (1.0 - t2 * (3.0 - 2.0 * tau)),
            a * 6.0 * tau * (tau - 1.0) / tb,
        ]
    }

    /// The start's snap along the first leg at `t` (s), m/s⁴: 0 in the
    /// constant acceleration, `6 a (2 tau - 1) / Tb²` in the ease (the
    /// derivative of its jerk, [`Waypoints::start`]).
    fn start_snap(&self, t: f64) -> f64 {
        let (a, u) = (ACCEL, self.speed);
        let (t1, tb) = (RAMP * u / a, EASE * u / a);
        if t < t1 {
            return 0.0;
        }
        let tau = (t - t1) / tb;
        a * 6.0 * (2.0 * tau - 1.0) / (tb * tb)
    }
}

impl Reference for Waypoints {
    #[inline]
    fn sample(&self, t: f64) -> PathSample {
        let j = self.piece(t);
        if j == 0 {
            let [s, v, a, jerk] = self.start(t);
            let (p, d) = (self.points[0], self.dirs[0]);
            return PathSample {
                p: [p[0] + s * d[0], p[1] + s * d[1]],
                d1: [v * d[0], v * d[1]],
                d2: [a * d[0], a * d[1]],
                d3: [jerk * d[0], jerk * d[1]],
            };
        }
        let i = j - 1;
        if i % 2 == 0 {
            let leg = i / 2;
            let (p, d, u) = (self.line_p[leg], self.dirs[leg], self.speed);
            let s = u * (t - self.line_t[leg]);
            return PathSample {
                p: [p[0] + s * d[0], p[1] + s * d[1]],
                d1: [u * d[0], u * d[1]],
                d2: [0.0; 2],
                d3: [0.0; 2],
            };
        }
        let k = i / 2;
        let [p, d1, d2, d3] = self.corner[k].eval((t - self.corner_t[k]) * self.corner_rate[k]);
        PathSample { p, d1, d2, d3 }
    }

    /// The fourth derivative: of the start's ease, 0 on the lines, of the
    /// corner's septic (`Timed::snap`); the pieces found as
    /// [`Reference::sample`] finds them.
    fn snap(&self, t: f64) -> [f64; 2] {
        let j = self.piece(t);
        if j == 0 {
            let (s, d) = (self.start_snap(t), self.dirs[0]);
            return [s * d[0], s * d[1]];
        }
        let i = j - 1;
        if i % 2 == 0 {
            return [0.0; 2];
        }
        let k = i / 2;
        let rate = self.corner_rate[k];
        self.corner[k].snap((t - self.corner_t[k]) * rate, rate)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mission() -> Waypoints {
        Waypoints::with_defaults(&[[10.0, 5.0], [10.0, 105.0], [60.0, 105.0]]).unwrap()
    }

    /// The start: the paper's acceleration, then the ease, ending at the
    /// cruise speed after the distance and time documented.
    #[test]
    fn the_start_reaches_the_cruise_speed_where_documented() {
        let m = mission();
        assert_eq!(m.start(10.0), [1.0, 0.2, 0.02, 0.0]);
        let [s, v, a, j] = m.start(m.start_time() - 1e-12);
        assert!(
            (s - 34.8).abs() < 1e-9 && (v - 1.0).abs() < 1e-12,
            "{s} {v}"
        );
        assert!(a.abs() < 1e-12 && j.abs() < 1e-12, "{a} {j}");
        // Halfway through the ease the jerk is at its most negative,
        // -1.5 a / Tb.
        let [_, _, a, j] = m.start(50.0);
        assert!((a - 0.01).abs() < 1e-15 && (j + 1.5 * 0.02 / 20.0).abs() < 1e-15);
        // Along the first leg, which points north.
        let p = m.sample(m.start_time()).p;
        assert!(
            (p[0] - 10.0).abs() < 1e-12 && (p[1] - 39.8).abs() < 1e-12,
            "{p:?}"
        );
        assert_eq!(m.start_pose(0.5), [10.0, 4.5, core::f64::consts::FRAC_PI_2]);
    }

    /// The leg convention: the start and the first line are leg 1, the
    /// turn leads into leg 2, which goes on after the last waypoint.
    #[test]
    fn legs_are_numbered_from_one_and_turns_belong_to_the_next() {
        let m = mission();
        let (t0, t1) = m.turn_times(1).unwrap();
        assert_eq!(m.leg_at(0.0), 1);
        assert_eq!(m.leg_at(t0 - 1e-9), 1);
        assert_eq!(m.leg_at(t0), 2);
        assert_eq!(m.leg_at(0.5 * (t0 + t1)), 2);
        assert_eq!(m.leg_at(1e6), 2);
        assert_eq!(m.turn_times(0), None);
        assert_eq!(m.turn_times(2), None);
        assert_eq!((m.cut_back(0), m.pass_distance(2)), (0.0, 0.0));
        // A right turn (north to east): negative yaw rate, at most U/R.
        let (speed, rate) = m.speed_and_yaw_rate(0.5 * (t0 + t1));
        assert!(rate < 0.0 && -rate / speed <= 1.0 / m.turn_radius());
        // The turn lasts k c / U.
        let k = blend::time_ratio(core::f64::consts::FRAC_PI_2);
        assert!((t1 - t0 - k * m.cut_back(1)).abs() < 1e-12);
    }

    /// The grid lookup finds the piece a binary search over the knots
    /// finds, at the knots themselves, one rounding either side of them,
    /// between them and beyond the last.
    #[test]
    fn the_grid_lookup_is_the_binary_search() {
        for m in [Waypoints::survey(), Waypoints::zigzag(), mission()] {
            let knots = &m.knots[..2 * m.n - 3];
            let mut times: [f64; 7] = [-1.0, 0.0, 30.0, 1e4, 1e9, f64::INFINITY, -0.0];
            for &k in knots {
                times[0] = k;
                times[1] = f64::from_bits(k.to_bits() - 1);
                times[2] = f64::from_bits(k.to_bits() + 1);
                times[3] = k + 0.37;
                for &t in &times {
                    assert_eq!(m.piece(t), knots.partition_point(|&k| k <= t), "{t}");
                }
            }
            assert_eq!(m.piece(f64::NAN), 0);
        }
    }

    #[test]
    fn a_mission_is_copy_and_fixed_in_size() {
        let m = mission();
        let copy = m;
        assert_eq!(copy, m);
        assert!(core::mem::size_of::<Waypoints>() < 28 * 1024);
        assert_eq!(copy.points().len(), 3);
    }
}

//! The limits of a waypoint mission and the constants of its start and
//! corners: how many waypoints, which speeds, radii and turns it takes.
//! A leaf.

/// Most waypoints a mission takes.
pub const MAX_WAYPOINTS: usize = 64;
pub(super) const MAX_LEGS: usize = MAX_WAYPOINTS - 1;
pub(super) const MAX_CORNERS: usize = MAX_WAYPOINTS - 2;
pub(super) const MAX_KNOTS: usize = 2 * MAX_CORNERS + 1;

/// Acceleration of the start from rest, m/s² (the paper's 0.02).
pub const ACCEL: f64 = 0.02;
/// Cruise speed when none is given, m/s (the paper's).
pub const DEFAULT_CRUISE_SPEED: f64 = 1.0;
/// Smallest cruise speed accepted, m/s.
pub const MIN_CRUISE_SPEED: f64 = 0.2;
/// Largest cruise speed accepted, m/s (the speed rating, docs/paper-notes.md
/// section 4).
pub const MAX_CRUISE_SPEED: f64 = 2.0;
/// Smallest turn radius accepted, m (a radius whose steady turn needs more
/// than the full thrust rating is refused too).
pub const MIN_TURN_RADIUS: f64 = 1.0;
/// Largest turn radius accepted, m.
pub const MAX_TURN_RADIUS: f64 = 1000.0;
/// Sharpest turn accepted at a corner, rad (150 deg).
pub const MAX_TURN: f64 = 5.0 * core::f64::consts::PI / 6.0;
/// Share of the cruise speed the reference never falls below after the
/// start (eq. 6's denominator needs the speed clear of zero wherever the
/// path curves; at 0.2 m/s cruise this is 0.1 m/s, four times the
/// 0.023 m/s where the denominator vanishes).
pub const SPEED_FLOOR: f64 = 0.5;
/// Constant acceleration of the start lasts `RAMP U / a`, s.
pub(super) const RAMP: f64 = 0.8;
/// The ease from the acceleration into the cruise lasts `EASE U / a`, s.
pub(super) const EASE: f64 = 0.4;
/// Smallest cut-back, as a share of the turn radius. A gentle corner
/// (below about 17 deg) needs less for its curvature; with half the radius
/// its blend lasts at least `R / U`, which keeps its yaw acceleration near
/// that of a 90 deg turn instead of growing as the blend shortens.
pub(super) const MIN_CUT: f64 = 0.5;
/// The cut-back is made this much larger than the curvature bound needs.
pub(super) const CUT_MARGIN: f64 = 1e-6;

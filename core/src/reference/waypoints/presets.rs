//! The missions of the presets: a lawnmower survey
//! ([`Waypoints::survey`], its lines [`SURVEY_LINE`] long and
//! [`SURVEY_SPACING`] apart) and a zigzag ([`Waypoints::zigzag`])
//! (docs/waypoints.md, "Missions").

use super::blend;
use super::limits::{CUT_MARGIN, DEFAULT_CRUISE_SPEED};
use super::mission::Waypoints;
use super::turn::default_turn_radius;

/// Length of each survey line at the cruise speed, m.
pub const SURVEY_LINE: f64 = 100.0;
/// Spacing of the survey lines, m.
pub const SURVEY_SPACING: f64 = 20.0;
/// Number of survey lines.
pub const SURVEY_LINES: usize = 6;

impl Waypoints {
    /// The survey: 6 lines of 100 m, 20 m apart, flown at 1 m/s on the
    /// default turn radius, each line straight at the cruise speed for
    /// `x` in `[0, 100]` m (line `j` at `y = 20 j` m, alternately east and
    /// west). It starts from rest on the first line
    /// at `x = -34.8 m`, so that it reaches the cruise speed at `x = 0`, and
    /// turns around outside `[0, 100]`: each turn-around is two 90 deg
    /// turns, their corners at `x = -c` and `x = 100 + c` with `c` their
    /// cut-back (9.43 m: the 20 m between the lines hold two). After the
    /// last line it goes on west.
    pub fn survey() -> Self {
        let radius = default_turn_radius(DEFAULT_CRUISE_SPEED).expect("1 m/s is in range");
        let c = radius * blend::shape(core::f64::consts::FRAC_PI_2).kappa * (1.0 + CUT_MARGIN);
        let (west, east) = (-c, SURVEY_LINE + c);
        let mut points = [[0.0; 2]; 2 * SURVEY_LINES];
        for i in 0..SURVEY_LINES {
            let y = SURVEY_SPACING * i as f64;
            let (from, to) = if i % 2 == 0 {
                (west, east)
            } else {
                (east, west)
            };
            points[2 * i] = [from, y];
            points[2 * i + 1] = [to, y];
        }
        points[0][0] = -Self::start_distance_at(DEFAULT_CRUISE_SPEED);
        points[2 * SURVEY_LINES - 1][0] = 0.0;
        Self::with_defaults(&points).expect("the survey is a valid mission")
    }

    /// A zigzag: 80 m east, then five legs of 100 m alternately at +60 and
    /// -60 deg (a 60 deg turn, then four of 120 deg), at 1 m/s on the
    /// default turn radius.
    pub fn zigzag() -> Self {
        let (s, c) = libm::sincos(60f64.to_radians());
        let mut points = [[0.0; 2]; 7];
        points[1] = [80.0, 0.0];
        for i in 2..7 {
            let up = if i % 2 == 0 { 1.0 } else { -1.0 };
            let p = points[i - 1];
            points[i] = [p[0] + 100.0 * c, p[1] + up * 100.0 * s];
        }
        Self::with_defaults(&points).expect("the zigzag is a valid mission")
    }
}

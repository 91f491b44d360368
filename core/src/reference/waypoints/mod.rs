//! Waypoint missions: 2 to 64 waypoints in the plane turned into a
//! reference that is C3 in time, straight between the turns
//! (docs/waypoints.md).
//!
//! `mission.rs` holds the mission ([`Waypoints`]), `limits.rs` its
//! limits and constants,
//! `blend.rs` the corner polynomials, `turn.rs` the steady turn and the
//! default turn radius, `presets.rs` the survey and the zigzag, `text.rs`
//! the `"x1, y1; x2, y2"` text of the FMUs' `waypoints` (with `std`).

mod blend;
pub mod limits;
pub mod mission;
mod presets;
#[cfg(feature = "std")]
pub mod text;
mod turn;

pub use limits::{
    ACCEL, DEFAULT_CRUISE_SPEED, MAX_CRUISE_SPEED, MAX_TURN, MAX_TURN_RADIUS, MAX_WAYPOINTS,
    MIN_CRUISE_SPEED, MIN_TURN_RADIUS, SPEED_FLOOR,
};
pub use mission::Waypoints;
pub use presets::{SURVEY_LINE, SURVEY_LINES, SURVEY_SPACING};
pub use turn::{default_turn_radius, smallest_radius, SteadyTurn, TURN_THRUST_SHARE};

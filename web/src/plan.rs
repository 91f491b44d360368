//! Sampled reference paths, for the page to draw: a waypoint mission's
//! planned path before any run ([`plan`]), and the bound on the number of
//! points of any sampled path ([`MAX_PATH_POINTS`], which
//! [`Runner::reference_path`](crate::runner::Runner::reference_path) checks
//! too).

use auv_core::{ParamError, Reference};

use crate::config::Mission;
use crate::error::WebError;

/// Most points [`plan`] and
/// [`Runner::reference_path`](crate::runner::Runner::reference_path)
/// return.
pub const MAX_PATH_POINTS: f64 = 1e6;

/// Refuses a sampling interval `dt` (s) that is not positive or gives more
/// than [`MAX_PATH_POINTS`] over `span` (s).
pub(crate) fn check_dt(dt: f64, span: f64) -> Result<(), ParamError> {
    if !(dt.is_finite() && dt > 0.0 && span / dt <= MAX_PATH_POINTS) {
        return Err(ParamError::new(
            "dt",
            dt,
            "must be positive and give at most 1e6 points",
        ));
    }
    Ok(())
}

/// What the page draws of a mission before it runs it ([`plan`]).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Plan {
    /// The reference position `(x_d, y_d)` (m) every `dt` seconds from 0 to
    /// the arrival at the last waypoint, that last point included, flat
    /// `[x0, y0, x1, y1, ...]`.
    pub path: Vec<f64>,
    /// When the reference passes the last waypoint, s.
    pub arrival_time: f64,
    /// The turn radius in use (the default at the cruise speed if none was
    /// given), m.
    pub turn_radius: f64,
}

/// The planned path of `mission`, sampled every `dt` seconds up to its
/// arrival at the last waypoint; refused as the core refuses the mission,
/// or `dt` when it is not positive or gives more than [`MAX_PATH_POINTS`].
pub fn plan(mission: &Mission, dt: f64) -> Result<Plan, WebError> {
    let m = mission.build()?;
    let arrival = m.arrival_time();
    check_dt(dt, arrival)?;
    let n = (arrival / dt).ceil() as u64;
    let mut path = Vec::with_capacity(2 * (n as usize + 1));
    for i in 0..=n {
        path.extend_from_slice(&m.sample((i as f64 * dt).min(arrival)).p);
    }
    Ok(Plan {
        path,
        arrival_time: arrival,
        turn_radius: m.turn_radius(),
    })
}

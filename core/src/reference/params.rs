//! The parameters of a trajectory as the FMUs set them
//! ([`TrajectoryParam`]: name, unit, description, start value and the
//! bounds a value must keep to), one list for the vehicle's FMU and the
//! mission's ([`Trajectory::PARAMS`]), and the trajectory of their values
//! ([`Trajectory::of_params`]).

use crate::error::{ParamError, ParamSpec};

use super::presets::Preset;
use super::trajectory::{Shape, Trajectory};
use super::waypoints::limits::{
    DEFAULT_CRUISE_SPEED, MAX_CRUISE_SPEED, MAX_TURN_RADIUS, MIN_CRUISE_SPEED,
};
use super::waypoints::mission::Waypoints;

/// One parameter of a trajectory.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrajectoryParam {
    /// Name, unit and meaning.
    pub spec: ParamSpec,
    /// Start value, in `spec.unit`: the default circle's, sinusoid's or
    /// mission's number.
    pub start: f64,
    /// Smallest value accepted, in `spec.unit` (generous physical limits,
    /// so that a mistyped number is refused when set; how the values fit
    /// together is [`Trajectory::validate`]'s and the mission's check).
    pub min: f64,
    /// Largest value accepted, in `spec.unit`.
    pub max: f64,
}

const fn param(
    name: &'static str,
    unit: &'static str,
    start: f64,
    (min, max): (f64, f64),
    description: &'static str,
) -> TrajectoryParam {
    TrajectoryParam {
        spec: ParamSpec::new(name, unit, description),
        start,
        min,
        max,
    }
}

/// Radius (m), rate (rad/s) and offset (m) of the default circle.
const CIRCLE: (f64, f64, f64) = match Trajectory::CIRCLE.shape {
    Shape::Circle {
        radius,
        rate,
        y_offset,
    } => (radius, rate, y_offset),
    _ => (0.0, 0.0, 0.0),
};

/// Amplitude (m) and rate (rad/s) of the default sinusoid.
const SINUSOID: (f64, f64) = match Trajectory::SINUSOID.shape {
    Shape::Sinusoid {
        amplitude,
        wavenumber,
    } => (amplitude, wavenumber),
    _ => (0.0, 0.0),
};

impl Trajectory {
    /// The parameters of the presets' trajectories, in this order: the
    /// acceleration phase (`accel`, `accel_time`), the circle (`radius`,
    /// `rate`, `y_offset`), the sinusoid (`amplitude`, `wavenumber`) and a
    /// waypoint mission (`cruise_speed`, `turn_radius`, 0 for the
    /// default radius at the cruise speed).
    pub const PARAMS: [TrajectoryParam; 9] = [
        param("accel", "m/s2", Trajectory::CIRCLE.accel, (0.0, 100.0), "acceleration of the start phase, x_d = accel s^2 / 2"),
        param("accel_time", "s", Trajectory::CIRCLE.accel_time, (0.0, 1e6), "length of the acceleration phase"),
        param("radius", "m", CIRCLE.0, (0.0, 1e6), "circle radius R (scenario = circle)"),
        param("rate", "rad/s", CIRCLE.1, (-100.0, 100.0), "circle angular rate w (scenario = circle); positive turns towards -y"),
        param("y_offset", "m", CIRCLE.2, (-1e6, 1e6), "offset subtracted from y_d of the circle (scenario = circle); R keeps it continuous"),
        param("amplitude", "m", SINUSOID.0, (-1e6, 1e6), "sinusoid amplitude A (scenario = sinusoid)"),
        param("wavenumber", "rad/s", SINUSOID.1, (-100.0, 100.0), "sinusoid phase rate k in q = s - accel_time (scenario = sinusoid)"),
        param("cruise_speed", "m/s", DEFAULT_CRUISE_SPEED, (MIN_CRUISE_SPEED, MAX_CRUISE_SPEED), "cruise speed of a waypoint mission (scenario = survey, zigzag, waypoints)"),
        param("turn_radius", "m", 0.0, (0.0, MAX_TURN_RADIUS), "turn radius of a waypoint mission, the bound 1/R on its curvature (scenario = survey, zigzag, waypoints); 0: the model's default, the smallest radius whose steady turn at the cruise speed keeps within 80 % of the thrust rating (5.74 m at 1 m/s)"),
    ];

    /// The trajectory of `preset` (`None`: the waypoint mission through
    /// `points`) with `values`, the numbers of [`Trajectory::PARAMS`] in
    /// their order, validated: a preset that is not
    /// [`adjustable`](Preset::adjustable) keeps its shape's numbers, a
    /// mission is built at `cruise_speed` on `turn_radius` (0: the default
    /// radius at that speed) and refused as [`Waypoints::new`] refuses it.
    /// `points` is used only without a preset.
    pub fn of_params(
        preset: Option<&Preset>,
        values: &[f64; 9],
        points: &[[f64; 2]],
    ) -> Result<Self, ParamError> {
        let [accel, accel_time, radius, rate, y_offset, amplitude, wavenumber, speed, turn] =
            *values;
        let turn = (turn != 0.0).then_some(turn);
        let shape = match preset {
            None => Shape::Waypoints(Waypoints::new(points, speed, turn)?),
            Some(p) if !p.adjustable => p.trajectory.shape,
            Some(p) => match p.trajectory.shape {
                Shape::Circle { .. } => Shape::Circle {
                    radius,
                    rate,
                    y_offset,
                },
                Shape::Sinusoid { .. } => Shape::Sinusoid {
                    amplitude,
                    wavenumber,
                },
                Shape::Straight => Shape::Straight,
                ref named => match named.waypoints() {
                    Some(base) => Shape::Waypoints(Waypoints::new(base.points(), speed, turn)?),
                    None => *named,
                },
            },
        };
        let trajectory = Self {
            accel,
            accel_time,
            shape,
        };
        trajectory.validate()?;
        Ok(trajectory)
    }

    /// The parameter called `name` of [`Trajectory::PARAMS`], if any.
    pub fn param(name: &str) -> Option<&'static TrajectoryParam> {
        Self::PARAMS.iter().find(|p| p.spec.name == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn start_values_are_the_defaults_and_within_their_bounds() {
        for p in &Trajectory::PARAMS {
            assert!(p.min <= p.start && p.start <= p.max, "{}", p.spec.name);
        }
        let start = |name| Trajectory::param(name).unwrap().start;
        assert_eq!(start("accel") * start("accel_time"), 1.0);
        assert_eq!(start("radius"), 25.0);
        assert_eq!(start("wavenumber"), 0.032);
        let survey = Waypoints::survey();
        assert_eq!(start("cruise_speed"), survey.cruise_speed());
        assert_eq!(Trajectory::param("x_ref"), None);
    }

    #[test]
    fn the_trajectory_of_the_parameters() {
        let start: [f64; 9] = core::array::from_fn(|i| Trajectory::PARAMS[i].start);
        let circle = Preset::by_name("circle").unwrap();
        assert_eq!(
            Trajectory::of_params(Some(circle), &start, &[]),
            Ok(Trajectory::CIRCLE)
        );
        let survey = Preset::by_name("survey").unwrap();
        let t = Trajectory::of_params(Some(survey), &start, &[]).unwrap();
        assert_eq!(t.shape, Shape::Waypoints(Waypoints::survey()));
        let mut wide = start;
        wide[2] = 40.0;
        let printed = Preset::by_name("circle_as_printed").unwrap();
        assert_eq!(
            Trajectory::of_params(Some(printed), &wide, &[])
                .unwrap()
                .shape,
            Trajectory::CIRCLE_AS_PRINTED.shape
        );
        let mut slow = start;
        slow[0] = 0.0;
        let e = Trajectory::of_params(Some(circle), &slow, &[]).unwrap_err();
        assert_eq!(e.name, "accel");
        let e = Trajectory::of_params(None, &start, &[[0.0, 0.0]]).unwrap_err();
        let refused = Waypoints::new(&[[0.0, 0.0]], 1.0, None).unwrap_err();
        assert_eq!(e, refused);
    }
}

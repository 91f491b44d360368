//! The table of the mission FMU's variables, one row per FMI variable,
//! indexed by value reference. The names, units and descriptions come from
//! the core: the trajectory's parameters from [`Trajectory::PARAMS`], the
//! reference outputs from [`PathSample::FIELDS`], the scenarios from
//! [`PRESETS`]. Its rows are the layer's [`Var`]; both model descriptions
//! and `documentation/index.html` are generated from it
//! ([`crate::describe`]).

use auv_core::waypoints::text::{SCENARIO_ITEMS, SURVEY_TEXT};
use auv_core::waypoints::MAX_WAYPOINTS;
use auv_core::{PathSample, Trajectory, PRESETS};
pub use fmi_layer::base::choices::Choices;
use fmi_layer::base::table::{Kind, Var};
use fmi_layer::base::variable::{Causality, Value, Variability};

/// `modelIdentifier` and base name of the shared library.
///
/// The outputs after [`vr::DONE`] are the reference's fourth derivative
/// (`sx_ref`, `sy_ref`, [`PathSample::SNAP_FIELDS`]), with which the
/// vehicle extends the reference within a step by its quartic Taylor
/// polynomial instead of the cubic.
pub const MODEL_IDENTIFIER: &str = "AuvMission";

/// The GUID of this model interface; changes whenever the variables change.
pub const GUID: &str = "{2c6f8e4a-93d1-4b7e-a5f0-7d18c3e9b642}";

/// Value references, by name.
#[allow(missing_docs)]
pub mod vr {
    pub const SCENARIO: u32 = 0;
    pub const WAYPOINTS: u32 = 1;
    /// First of the trajectory's parameters, in the order of
    /// `Trajectory::PARAMS`.
    pub const PARAMS: u32 = 2;
    /// First of the reference outputs x_ref .. jy_ref, in the order of
    /// `PathSample::FIELDS`.
    pub const REFERENCE: u32 = 11;
    pub const PSI_D: u32 = 19;
    pub const LEG: u32 = 20;
    pub const DONE: u32 = 21;
    /// First of the snap outputs sx_ref, sy_ref, in the order of
    /// `PathSample::SNAP_FIELDS`.
    pub const SNAP: u32 = 22;
    /// Number of variables.
    pub const COUNT: usize = 24;
    /// Value reference of FMI 3.0's independent variable `time` (FMI 2.0
    /// has none): far above the table's. `fmi3GetFloat64` reads it (the
    /// model's time, s); it cannot be set.
    pub const TIME: u32 = 10_000;
}

/// The value of `scenario` after the core's presets: the waypoint mission
/// of the String parameter `waypoints`.
pub const WAYPOINTS_SCENARIO: i32 = PRESETS.len() as i32 + 1;

/// The values of `scenario`: those every FMU of the project has, the
/// core's presets and the mission of `waypoints`, as the vehicle numbers
/// them ([`SCENARIO_ITEMS`]).
pub const SCENARIOS: Choices = Choices {
    what: "reference trajectory",
    items: &SCENARIO_ITEMS,
};

/// The units of the model description: those of the parameters and the
/// outputs.
pub const UNITS: [fmi_layer::base::xml::Unit; 8] = {
    use fmi_layer::base::xml::Unit;
    [
        Unit::si("m", [0, 1, 0, 0]),
        Unit {
            display: &[("deg", 180.0 / core::f64::consts::PI)],
            ..Unit::si("rad", [0, 0, 0, 1])
        },
        Unit::si("s", [0, 0, 1, 0]),
        Unit::si("m/s", [0, 1, -1, 0]),
        Unit::si("m/s2", [0, 1, -2, 0]),
        Unit::si("m/s3", [0, 1, -3, 0]),
        Unit::si("m/s4", [0, 1, -4, 0]),
        Unit {
            display: &[("deg/s", 180.0 / core::f64::consts::PI)],
            ..Unit::si("rad/s", [0, 0, -1, 1])
        },
    ]
};

/// A fixed parameter of `kind` without unit, start, bounds or
/// description (the row fills in what it has).
const fn parameter(name: &'static str, vr: u32, kind: Kind) -> Var {
    Var {
        name,
        vr,
        kind,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: None,
        display_unit: None,
        start: None,
        min: None,
        max: None,
        description: "",
    }
}

/// An output of `kind` and `variability`, without unit, bounds or
/// description (the row fills in what it has).
const fn output(name: &'static str, vr: u32, kind: Kind, variability: Variability) -> Var {
    Var {
        causality: Causality::Output,
        variability,
        ..parameter(name, vr, kind)
    }
}

/// Trajectory parameter `i` of [`Trajectory::PARAMS`]: fixed.
const fn param(i: usize) -> Var {
    let p = Trajectory::PARAMS[i];
    // PARAMS[3], the circle's angular rate, is shown in deg/s as the
    // vehicle shows it (a test checks the name).
    let display = if i == 3 { Some("deg/s") } else { None };
    Var {
        name: p.spec.name,
        vr: vr::PARAMS + i as u32,
        kind: Kind::Real,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: Some(p.spec.unit),
        display_unit: display,
        start: Some(Value::Real(p.start)),
        min: Some(p.min),
        max: Some(p.max),
        description: p.spec.description,
    }
}

/// Reference output `i` of [`PathSample::FIELDS`] then
/// [`PathSample::SNAP_FIELDS`] (from 8).
const fn reference(i: usize) -> Var {
    let (f, vr) = if i < PathSample::FIELDS.len() {
        (PathSample::FIELDS[i], vr::REFERENCE + i as u32)
    } else {
        let k = i - PathSample::FIELDS.len();
        (PathSample::SNAP_FIELDS[k], vr::SNAP + k as u32)
    };
    Var {
        unit: Some(f.unit),
        description: f.description,
        ..output(f.name, vr, Kind::Real, Variability::Continuous)
    }
}

/// Every variable, indexed by value reference.
pub static VARIABLES: [Var; vr::COUNT] = [
    Var {
        start: Some(Value::Integer(1)),
        description: SCENARIOS.what,
        ..parameter("scenario", vr::SCENARIO, Kind::Choice(&SCENARIOS))
    },
    Var {
        description: "the waypoints of scenario = waypoints, in m: \"x1, y1; x2, y2; ...\", 2 to 64 points (default: the survey's)",
        ..parameter("waypoints", vr::WAYPOINTS, Kind::Text(WAYPOINTS_START))
    },
    param(0),
    param(1),
    param(2),
    param(3),
    param(4),
    param(5),
    param(6),
    param(7),
    param(8),
    reference(0),
    reference(1),
    reference(2),
    reference(3),
    reference(4),
    reference(5),
    reference(6),
    reference(7),
    Var {
        unit: Some("rad"),
        display_unit: Some("deg"),
        description: "path heading psi_d (eq. 14), atan2 of the reference's velocity, as the vehicle FMU's output psi_d",
        ..output("psi_d", vr::PSI_D, Kind::Real, Variability::Continuous)
    },
    Var {
        min: Some(0.0),
        max: Some((MAX_WAYPOINTS - 1) as f64),
        description: "the waypoint leg of the reference, 1-based (leg i joins waypoints i - 1 and i; a turn counts as the leg it leads into), as the vehicle FMU's output leg; 0 where the scenario has no waypoints",
        ..output("leg", vr::LEG, Kind::Count, Variability::Discrete)
    },
    Var {
        description: "the mission is over: the reference has passed the last waypoint (scenario = survey, zigzag, waypoints); always false for the endless trajectories",
        ..output("done", vr::DONE, Kind::Boolean, Variability::Discrete)
    },
    reference(8),
    reference(9),
];

/// The variable with value reference `vr`, if any.
pub fn variable(vr: u32) -> Option<&'static Var> {
    VARIABLES.get(vr as usize)
}

/// The start text of `waypoints`: the survey's points.
pub const WAYPOINTS_START: &str = SURVEY_TEXT;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_are_indices_and_names_the_cores() {
        for (i, v) in VARIABLES.iter().enumerate() {
            assert_eq!(v.vr as usize, i, "{}", v.name);
        }
        for (i, f) in PathSample::FIELDS.iter().enumerate() {
            assert_eq!(VARIABLES[vr::REFERENCE as usize + i].name, f.name);
        }
        for (i, f) in PathSample::SNAP_FIELDS.iter().enumerate() {
            assert_eq!(VARIABLES[vr::SNAP as usize + i].name, f.name);
        }
        for (i, p) in Trajectory::PARAMS.iter().enumerate() {
            assert_eq!(VARIABLES[vr::PARAMS as usize + i].name, p.spec.name);
        }
        assert_eq!(VARIABLES[vr::PSI_D as usize].name, "psi_d");
        assert_eq!(VARIABLES[vr::DONE as usize].name, "done");
        let rate = VARIABLES[vr::PARAMS as usize + 3];
        assert_eq!(rate.name, "rate");
        assert!(rate.kind == Kind::Real && rate.display_unit == Some("deg/s"));
        // Every unit used is defined.
        for v in &VARIABLES {
            if let Some(unit) = v.unit {
                assert!(UNITS.iter().any(|u| u.name == unit), "{unit}");
            }
        }
    }

    #[test]
    fn scenarios_are_the_vehicles() {
        assert_eq!(
            VARIABLES[0].full_description(),
            "reference trajectory: 1 circle, 2 sinusoid, 3 circle_as_printed, \
             4 sinusoid_as_printed, 5 straight, 6 survey, 7 zigzag, 8 waypoints"
        );
    }
}

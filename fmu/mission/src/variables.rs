//! The table of the mission FMU's variables, one row per FMI variable,
//! indexed by value reference. The names, units and descriptions come from
//! the core: the trajectory's parameters from [`Trajectory::PARAMS`], the
//! reference outputs from [`PathSample::FIELDS`], the scenarios from
//! [`PRESETS`]. `modelDescription.xml` and `documentation/index.html` are
//! generated from this table ([`super::xml`]).

use auv_core::waypoints::text::{SCENARIO_ITEMS, SURVEY_TEXT};
use auv_core::waypoints::MAX_WAYPOINTS;
use auv_core::{PathSample, Trajectory, PRESETS};
pub use fmi_layer::base::choices::Choices;
use fmi_layer::base::variable::{Access, Causality, ScalarType, Variability};

/// `modelIdentifier` and base name of the shared library.
///
/// The outputs after [`vr::DONE`] are the reference's fourth derivative
/// (`sx_ref`, `sy_ref`, [`PathSample::SNAP_FIELDS`]), with which the
/// vehicle extends the reference within a step by its quartic Taylor
/// polynomial instead of the cubic.
pub const MODEL_IDENTIFIER: &str = "AuvMission";

/// The GUID of this model interface; changes whenever the variables change.
pub const GUID: &str = "{2c6f8e4a-93d1-4b7e-a5f0-7d18c3e9b642}";

/// Declared type of a variable, with what the model description says of
/// it beyond its name.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// fmi2Real in `unit` (shown in `display`, if any), within `[min, max]`
    /// when a parameter, starting at `start` (outputs have none).
    Real {
        /// Unit, as [`UNITS`] names it.
        unit: &'static str,
        /// Display unit of `unit`, if any.
        display: Option<&'static str>,
        /// Start value (parameters).
        start: Option<f64>,
        /// Bounds (parameters).
        bounds: Option<(f64, f64)>,
    },
    /// fmi2Integer selecting a scenario of [`SCENARIOS`], from 1.
    Scenario,
    /// fmi2String, the waypoints' text, starting at the survey's.
    Text,
    /// fmi2Integer counting from 0 to `max` (an output).
    Count(i32),
    /// fmi2Boolean (an output).
    Boolean,
}

/// One model variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Var {
    /// Name in the model description.
    pub name: &'static str,
    /// Value reference (the row's index in [`VARIABLES`]).
    pub vr: u32,
    /// Declared type.
    pub kind: Kind,
    /// Causality: parameter or output.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Description (for `scenario`, what it chooses; the model
    /// description follows it with the values).
    pub description: &'static str,
}

impl Var {
    /// The `fmi2Get*`/`fmi2Set*` type that reaches the variable.
    pub const fn scalar_type(&self) -> ScalarType {
        match self.kind {
            Kind::Real { .. } => ScalarType::Real,
            Kind::Scenario | Kind::Count(_) => ScalarType::Integer,
            Kind::Text => ScalarType::String,
            Kind::Boolean => ScalarType::Boolean,
        }
    }

    /// What the FMI layer checks access against.
    pub const fn access(&self) -> Access {
        Access {
            name: self.name,
            scalar_type: self.scalar_type(),
            causality: self.causality,
            variability: self.variability,
        }
    }

    /// The description as the model description gives it: `scenario`'s
    /// followed by its values.
    pub fn full_description(&self) -> String {
        match self.kind {
            Kind::Scenario => SCENARIOS.description(),
            _ => self.description.to_owned(),
        }
    }
}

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

/// Trajectory parameter `i` of [`Trajectory::PARAMS`]: fixed.
const fn param(i: usize) -> Var {
    let p = Trajectory::PARAMS[i];
    // PARAMS[3], the circle's angular rate, is shown in deg/s as the
    // vehicle shows it (a test checks the name).
    let display = if i == 3 { Some("deg/s") } else { None };
    Var {
        name: p.spec.name,
        vr: vr::PARAMS + i as u32,
        kind: Kind::Real {
            unit: p.spec.unit,
            display,
            start: Some(p.start),
            bounds: Some((p.min, p.max)),
        },
        causality: Causality::Parameter,
        variability: Variability::Fixed,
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
        name: f.name,
        vr,
        kind: Kind::Real {
            unit: f.unit,
            display: None,
            start: None,
            bounds: None,
        },
        causality: Causality::Output,
        variability: Variability::Continuous,
        description: f.description,
    }
}

/// Every variable, indexed by value reference.
pub static VARIABLES: [Var; vr::COUNT] = [
    Var {
        name: "scenario",
        vr: vr::SCENARIO,
        kind: Kind::Scenario,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        description: SCENARIOS.what,
    },
    Var {
        name: "waypoints",
        vr: vr::WAYPOINTS,
        kind: Kind::Text,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        description: "the waypoints of scenario = waypoints, in m: \"x1, y1; x2, y2; ...\", 2 to 64 points (default: the survey's)",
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
        name: "psi_d",
        vr: vr::PSI_D,
        kind: Kind::Real {
            unit: "rad",
            display: Some("deg"),
            start: None,
            bounds: None,
        },
        causality: Causality::Output,
        variability: Variability::Continuous,
        description: "path heading psi_d (eq. 14), atan2 of the reference's velocity, as the vehicle FMU's output psi_d",
    },
    Var {
        name: "leg",
        vr: vr::LEG,
        kind: Kind::Count(MAX_WAYPOINTS as i32 - 1),
        causality: Causality::Output,
        variability: Variability::Discrete,
        description: "the waypoint leg of the reference, 1-based (leg i joins waypoints i - 1 and i; a turn counts as the leg it leads into), as the vehicle FMU's output leg; 0 where the scenario has no waypoints",
    },
    Var {
        name: "done",
        vr: vr::DONE,
        kind: Kind::Boolean,
        causality: Causality::Output,
        variability: Variability::Discrete,
        description: "the mission is over: the reference has passed the last waypoint (scenario = survey, zigzag, waypoints); always false for the endless trajectories",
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
        assert!(matches!(
            rate.kind,
            Kind::Real {
                display: Some("deg/s"),
                ..
            }
        ));
        // Every unit used is defined.
        for v in &VARIABLES {
            if let Kind::Real { unit, .. } = v.kind {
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

//! The configuration object a page passes to `new Sim(config)`, read with
//! serde (serde-wasm-bindgen in the browser). Every field is optional; a
//! missing one takes the core's default. Unknown fields are refused, so a
//! misspelt name is reported instead of silently ignored (`deny_unknown_fields`
//! for deserializers that honour it; serde-wasm-bindgen reads only the fields
//! a struct knows, so `Sim` checks the keys of the object itself).
//!
//! The vocabulary is the core's: scenario names are those of
//! [`auv_core::PRESETS`], controller names those of [`ControlMode::name`]
//! (the closed-loop ones, [`CONTROLLERS`]), gains the object
//! `{C1, C2, C3, K1, K2}` of [`Gains`]' own serde form, the observer's
//! tuning `{L_obs, dis_max_force, dis_max_moment, K_int, K_cur}` that of
//! [`ObserverGains`] and the ocean current `{current_speed,
//! current_direction}` that of [`Current`]. A waypoint mission
//! `{points, cruise_speed, turn_radius}` ([`Mission`]) is built by the
//! core's [`Waypoints::new`] and refused with its errors.

use auv_core::sim::{MAX_STEPS, PAPER_DISTURBANCE};
use auv_core::waypoints::DEFAULT_CRUISE_SPEED;
use auv_core::{
    ControlMode, Current, Gains, ObserverGains, ParamError, Preset, Scenario, Thrusters, Waypoints,
};
use serde::{Deserialize, Serialize};

use crate::error::WebError;
use crate::names::{CONTROLLERS, DEFAULT_PRESET};

/// The controller called `name` (one of [`CONTROLLER_NAMES`](crate::names::CONTROLLER_NAMES)).
pub fn controller(name: &str) -> Result<ControlMode, WebError> {
    CONTROLLERS
        .into_iter()
        .find(|m| m.name() == name)
        .ok_or_else(|| WebError::UnknownController(name.into()))
}

/// The core preset called `name` (one of [`PRESET_NAMES`](crate::names::PRESET_NAMES)).
pub fn preset(name: &str) -> Result<&'static Preset, WebError> {
    Preset::by_name(name).ok_or_else(|| WebError::UnknownScenario(name.into()))
}

/// A waypoint mission as the page gives it: the core's
/// [`Waypoints::new`] builds and checks it (docs/waypoints.md). Keys are the
/// core's public names.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Mission {
    /// The waypoints `[x, y]`, m (2 to [`auv_core::waypoints::MAX_WAYPOINTS`]
    /// = 64); the run starts at rest on the first, heading along the first
    /// leg.
    pub points: Vec<[f64; 2]>,
    /// Speed along the legs, m/s (default
    /// [`DEFAULT_CRUISE_SPEED`], 1 m/s; in [0.2, 2]).
    pub cruise_speed: f64,
    /// Turn radius, m: the bound on the path's curvature is its inverse
    /// (default `None`: the core's
    /// [`default_turn_radius`](auv_core::waypoints::default_turn_radius) at
    /// the cruise speed, 5.74 m at 1 m/s; in [1, 1000]).
    pub turn_radius: Option<f64>,
}

impl Default for Mission {
    fn default() -> Self {
        Self {
            points: Vec::new(),
            cruise_speed: DEFAULT_CRUISE_SPEED,
            turn_radius: None,
        }
    }
}

impl Mission {
    /// The core's mission; refused as the core refuses it (`waypoints` with
    /// the 0-based index of the waypoint concerned, `cruise_speed`,
    /// `turn_radius`).
    pub fn build(&self) -> Result<Waypoints, ParamError> {
        Waypoints::new(&self.points, self.cruise_speed, self.turn_radius)
    }
}

/// Everything that defines a run in the page; JS field names are camelCase.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields, default)]
pub struct Config {
    /// Reference trajectory, by its name in [`auv_core::PRESETS`] (default
    /// `"circle"`).
    #[serde(with = "preset_name")]
    pub scenario: &'static Preset,
    /// Control law, by its name in [`CONTROLLERS`] (default
    /// `"backstepping"`, the paper's; `"compensated"` adds the disturbance
    /// observer of docs/compensated.md).
    #[serde(with = "controller_name")]
    pub controller: ControlMode,
    /// Control gains `{C1, C2, C3, K1, K2}` (default [`Gains::DEFAULT`]; a
    /// missing gain takes its default).
    pub gains: Gains,
    /// Tuning of the compensated law's observer `{L_obs, dis_max_force,
    /// dis_max_moment, K_int, K_cur}` (1/s, N, N m, 1/s, 1/s; default
    /// [`ObserverGains::DEFAULT`], a missing value takes its default).
    /// Unused by the paper's law.
    pub observer: ObserverGains,
    /// Constant body-frame disturbance `[X, Y, N]`, N, N, N m (default 0;
    /// the paper's is [`PAPER_DISTURBANCE`]).
    pub disturbance: [f64; 3],
    /// Earth-fixed ocean current `{current_speed, current_direction}`: m/s,
    /// in `[0, MAX_CURRENT_SPEED]` ([`auv_core::current::MAX_CURRENT_SPEED`],
    /// 2 m/s), and rad, the direction the
    /// water flows towards, measured like `psi` from the earth x axis
    /// (default [`Current::NONE`], still water; a missing value is 0).
    pub current: Current,
    /// Whether each thrust is clipped to the 28.44 N rating (default off).
    pub saturate: bool,
    /// Internal RK4 step, s (default 0.01).
    pub step: f64,
    /// Length of the run, s (default 500). A driver setting: the core's
    /// scenario has no end.
    pub duration: f64,
    /// A frame is recorded every this many internal steps (default 10,
    /// i.e. every 0.1 s at the default step), and at the end of the run.
    pub record_every: u32,
    /// Whether the law differentiates `beta` and `gamma` exactly (default
    /// true) or holds them constant as the paper does.
    pub exact_rates: bool,
    /// A waypoint mission tracked instead of `scenario`'s trajectory
    /// (default none).
    pub waypoints: Option<Mission>,
}

impl Default for Config {
    fn default() -> Self {
        let s = Scenario::circle();
        Self {
            scenario: DEFAULT_PRESET,
            controller: s.mode,
            gains: s.gains,
            observer: s.observer,
            disturbance: s.disturbance,
            current: s.current,
            saturate: s.thrusters.saturate,
            step: s.step,
            duration: 500.0,
            record_every: 10,
            exact_rates: s.exact_rates,
            waypoints: None,
        }
    }
}

impl Config {
    /// The same configuration with the paper's disturbance (5 N, 5 N, 2 N m).
    pub fn with_paper_disturbance(self) -> Self {
        Self {
            disturbance: PAPER_DISTURBANCE,
            ..self
        }
    }

    /// The core scenario, checked together with the run length; the error
    /// names the first bad value.
    pub fn to_scenario(&self) -> Result<Scenario, WebError> {
        if self.record_every == 0 {
            return Err(ParamError::new("recordEvery", 0.0, "must be at least 1").into());
        }
        let scenario = Scenario {
            gains: self.gains,
            trajectory: self.scenario.trajectory,
            thrusters: Thrusters {
                saturate: self.saturate,
                ..Thrusters::JUBILEE
            },
            disturbance: self.disturbance,
            current: self.current,
            step: self.step,
            exact_rates: self.exact_rates,
            mode: self.controller,
            observer: self.observer,
            ..Scenario::circle()
        };
        scenario.validate()?;
        self.check_duration()?;
        Ok(scenario)
    }

    /// The waypoint mission, built and checked by the core, if the
    /// configuration has one.
    pub fn mission(&self) -> Result<Option<Waypoints>, WebError> {
        Ok(self.waypoints.as_ref().map(Mission::build).transpose()?)
    }

    /// Checks `duration` against the (valid) step: finite, positive and at
    /// most [`MAX_STEPS`] internal steps.
    fn check_duration(&self) -> Result<(), ParamError> {
        let d = self.duration;
        if !d.is_finite() {
            return Err(ParamError::new("duration", d, "must be a finite number"));
        }
        if d <= 0.0 {
            return Err(ParamError::new("duration", d, "must be positive"));
        }
        if d / self.step > MAX_STEPS {
            return Err(ParamError::new(
                "duration",
                d,
                "needs more than 1e8 internal steps; raise step or shorten the run",
            ));
        }
        Ok(())
    }
}

/// A preset read and written by its name.
mod preset_name {
    use core::fmt;

    use auv_core::Preset;
    use serde::de::{self, Visitor};
    use serde::{Deserializer, Serializer};

    use crate::names::PRESET_NAMES;

    pub fn serialize<S: Serializer>(p: &&'static Preset, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(p.name)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<&'static Preset, D::Error> {
        struct Name;
        impl Visitor<'_> for Name {
            type Value = &'static Preset;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a scenario name")
            }

            fn visit_str<E: de::Error>(self, v: &str) -> Result<Self::Value, E> {
                Preset::by_name(v).ok_or_else(|| E::unknown_variant(v, &PRESET_NAMES))
            }
        }
        d.deserialize_str(Name)
    }
}

/// A controller read and written by its name.
mod controller_name {
    use core::fmt;

    use auv_core::ControlMode;
    use serde::de::{self, Visitor};
    use serde::{Deserializer, Serializer};

    use crate::names::{CONTROLLERS, CONTROLLER_NAMES};

    pub fn serialize<S: Serializer>(m: &ControlMode, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(m.name())
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<ControlMode, D::Error> {
        struct Name;
        impl Visitor<'_> for Name {
            type Value = ControlMode;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a controller name")
            }

            fn visit_str<E: de::Error>(self, v: &str) -> Result<Self::Value, E> {
                CONTROLLERS
                    .into_iter()
                    .find(|m| m.name() == v)
                    .ok_or_else(|| E::unknown_variant(v, &CONTROLLER_NAMES))
            }
        }
        d.deserialize_str(Name)
    }
}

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::names::{CONTROLLER_NAMES, PRESET_NAMES};
    use auv_core::{Trajectory, PRESETS};

    fn parse(json: &str) -> Result<Config, String> {
        serde_json::from_str(json).map_err(|e| e.to_string())
    }

    #[test]
    fn empty_object_is_the_core_default_circle() {
        let c = parse("{}").unwrap();
        assert_eq!(c, Config::default());
        assert_eq!(c.to_scenario().unwrap(), Scenario::circle());
        assert_eq!(DEFAULT_PRESET.name, "circle");
    }

    #[test]
    fn camel_case_fields_and_partial_gains() {
        let c = parse(
            r#"{"scenario": "sinusoid_as_printed", "gains": {"K2": 2}, "recordEvery": 1,
                "disturbance": [5, 5, 2], "saturate": true, "exactRates": false}"#,
        )
        .unwrap();
        let s = c.to_scenario().unwrap();
        assert_eq!(s.trajectory, Trajectory::SINUSOID_AS_PRINTED);
        assert_eq!(c.gains, Gains::AS_PRINTED);
        assert_eq!(s.disturbance, PAPER_DISTURBANCE);
        assert!(s.thrusters.saturate && !s.exact_rates);
        assert_eq!(c.record_every, 1);
    }

    #[test]
    fn misspelt_field_and_unknown_scenario_are_named() {
        let e = parse(r#"{"gains": {"k2": 1}}"#).unwrap_err();
        assert!(e.contains("unknown field `k2`"), "{e}");
        let e = parse(r#"{"recordevery": 3}"#).unwrap_err();
        assert!(e.contains("`recordevery`"), "{e}");
        let e = parse(r#"{"scenario": "ellipse"}"#).unwrap_err();
        assert!(
            e.contains("unknown variant `ellipse`") && e.contains("`circle_as_printed`"),
            "{e}"
        );
        let e = preset("ellipse").unwrap_err();
        assert_eq!(e.kind(), "config");
        assert!(e.to_string().contains("sinusoid_as_printed"), "{e}");
    }

    #[test]
    fn bad_numbers_are_named_by_the_core() {
        let bad = |c: Config| c.to_scenario().unwrap_err().to_string();
        let mut c = Config::default();
        c.gains.k2 = -1.0;
        assert_eq!(bad(c), "invalid K2 = -1: gain must be positive");
        let mut c = Config::default();
        c.disturbance[2] = f64::NAN;
        assert!(bad(c).starts_with("invalid tau_dis_r = NaN"));
        let c = Config {
            step: 2.0,
            ..Config::default()
        };
        assert!(bad(c).starts_with("invalid step = 2"));
        let c = Config {
            record_every: 0,
            ..Config::default()
        };
        assert_eq!(bad(c), "invalid recordEvery = 0: must be at least 1");
    }

    #[test]
    fn the_run_length_is_checked_here() {
        let bad = |duration: f64| {
            Config {
                duration,
                ..Config::default()
            }
            .to_scenario()
            .unwrap_err()
            .to_string()
        };
        assert_eq!(
            bad(f64::NAN),
            "invalid duration = NaN: must be a finite number"
        );
        assert_eq!(bad(0.0), "invalid duration = 0: must be positive");
        assert_eq!(bad(-5.0), "invalid duration = -5: must be positive");
        assert!(bad(2e6).starts_with("invalid duration = 2000000: needs more than 1e8"));
        // A bad step is named before the duration it would divide.
        let c = Config {
            step: 0.0,
            duration: 0.0,
            ..Config::default()
        };
        assert!(c
            .to_scenario()
            .unwrap_err()
            .to_string()
            .starts_with("invalid step = 0"));
    }

    #[test]
    fn every_preset_round_trips_by_name() {
        for p in &PRESETS {
            let c = parse(&format!(r#"{{"scenario": "{}"}}"#, p.name)).unwrap();
            assert_eq!(c.scenario, p);
            assert_eq!(c.to_scenario().unwrap().trajectory, p.trajectory);
            let json = serde_json::to_value(c).unwrap();
            assert_eq!(json["scenario"], p.name);
            assert_eq!(preset(p.name).unwrap(), p);
        }
        assert_eq!(PRESET_NAMES.len(), PRESETS.len());
    }

    #[test]
    fn controller_and_observer_by_their_public_names() {
        assert_eq!(CONTROLLER_NAMES, ["backstepping", "compensated"]);
        let c = parse(r#"{"controller": "compensated", "observer": {"L_obs": 2}}"#).unwrap();
        let s = c.to_scenario().unwrap();
        assert_eq!(s.mode, ControlMode::Compensated);
        assert_eq!(
            s.observer,
            ObserverGains {
                l: 2.0,
                ..ObserverGains::DEFAULT
            }
        );
        assert_eq!(Config::default().controller, ControlMode::Backstepping);
        assert_eq!(Config::default().observer, ObserverGains::DEFAULT);
        let json = serde_json::to_value(c).unwrap();
        assert_eq!(json["controller"], "compensated");
        let mut keys: Vec<&String> = json["observer"].as_object().unwrap().keys().collect();
        keys.sort_unstable();
        let mut want: Vec<&str> = ObserverGains::FIELDS.iter().map(|f| f.name).collect();
        want.sort_unstable();
        assert_eq!(keys, want);
        for name in ["open_loop", "Compensated", "pid"] {
            let e = parse(&format!(r#"{{"controller": "{name}"}}"#)).unwrap_err();
            assert!(
                e.contains(&format!("unknown variant `{name}`"))
                    && e.contains("expected `backstepping` or `compensated`"),
                "{e}"
            );
        }
        let e = controller("open_loop").unwrap_err();
        assert_eq!(e.kind(), "config");
        assert_eq!(
            e.to_string(),
            "invalid controller = \"open_loop\": expected one of backstepping, compensated"
        );
        assert_eq!(controller("compensated").unwrap(), ControlMode::Compensated);
        let e = parse(r#"{"observer": {"l": 1}}"#).unwrap_err();
        assert!(e.contains("unknown field `l`"), "{e}");
    }

    #[test]
    fn bad_observer_values_are_named_by_the_core() {
        let bad = |observer: ObserverGains| {
            Config {
                observer,
                ..Config::default()
            }
            .to_scenario()
            .unwrap_err()
        };
        let e = bad(ObserverGains {
            l: 0.0,
            ..ObserverGains::DEFAULT
        });
        assert_eq!(e.to_string(), "invalid L_obs = 0: must be positive");
        assert_eq!(
            e.fields(),
            crate::ErrorFields::Param {
                param: "L_obs",
                value: 0.0,
                reason: "must be positive",
                index: None
            }
        );
        let e = bad(ObserverGains {
            max_moment: f64::INFINITY,
            ..ObserverGains::DEFAULT
        });
        assert!(
            e.to_string().starts_with("invalid dis_max_moment = inf"),
            "{e}"
        );
    }

    #[test]
    fn the_current_by_its_public_names() {
        let c = parse(r#"{"current": {"current_speed": 0.3, "current_direction": 1.5}}"#).unwrap();
        assert_eq!(c.to_scenario().unwrap().current, Current::new(0.3, 1.5));
        // A missing value is 0: still water, or water flowing along x.
        let c = parse(r#"{"current": {"current_speed": 0.2}}"#).unwrap();
        assert_eq!(c.current, Current::new(0.2, 0.0));
        assert_eq!(Config::default().current, Current::NONE);
        assert_eq!(
            Config::default().to_scenario().unwrap().current,
            Current::NONE
        );
        let json = serde_json::to_value(c).unwrap();
        let mut keys: Vec<&String> = json["current"].as_object().unwrap().keys().collect();
        keys.sort_unstable();
        let mut want = Current::FIELDS.map(|f| f.name);
        want.sort_unstable();
        assert_eq!(keys, want);
        assert_eq!(json["current"]["current_speed"], 0.2);
        let e = parse(r#"{"current": {"speed": 1}}"#).unwrap_err();
        assert!(e.contains("unknown field `speed`"), "{e}");
    }

    #[test]
    fn bad_currents_are_named_by_the_core() {
        let bad = |speed: f64, direction: f64| {
            Config {
                current: Current::new(speed, direction),
                ..Config::default()
            }
            .to_scenario()
            .unwrap_err()
        };
        let e = bad(3.0, 0.0);
        assert_eq!(
            e.to_string(),
            "invalid current_speed = 3: must be at most 2 m/s, the vehicle's rated speed"
        );
        assert_eq!(
            e.fields(),
            crate::ErrorFields::Param {
                param: "current_speed",
                value: 3.0,
                reason: "must be at most 2 m/s, the vehicle's rated speed",
                index: None
            }
        );
        assert_eq!(
            bad(-0.1, 0.0).to_string(),
            "invalid current_speed = -0.1: must be at least 0 (the direction gives the sense)"
        );
        assert_eq!(
            bad(0.2, f64::NAN).to_string(),
            "invalid current_direction = NaN: must be a finite number"
        );
        // The largest speed is accepted, and any finite direction.
        let c = Config {
            current: Current::new(auv_core::current::MAX_CURRENT_SPEED, -7.0),
            ..Config::default()
        };
        assert_eq!(c.to_scenario().unwrap().current.speed, 2.0);
    }

    #[test]
    fn the_observer_rates_of_the_extension_by_their_public_names() {
        let c = parse(r#"{"observer": {"K_int": 0, "K_cur": 0.1}}"#).unwrap();
        let o = c.to_scenario().unwrap().observer;
        assert_eq!(
            (o.k_int, o.k_cur, o.l),
            (0.0, 0.1, ObserverGains::DEFAULT.l)
        );
        let e = Config {
            observer: ObserverGains {
                k_cur: -0.1,
                ..ObserverGains::DEFAULT
            },
            ..Config::default()
        }
        .to_scenario()
        .unwrap_err();
        assert_eq!(e.to_string(), "invalid K_cur = -0.1: must be at least 0");
        assert_eq!(e.kind(), "param");
    }

    #[test]
    fn gains_serialize_by_their_public_names() {
        let json = serde_json::to_value(Config::default()).unwrap();
        let keys: Vec<&String> = json["gains"].as_object().unwrap().keys().collect();
        let mut want: Vec<&str> = Gains::FIELDS.iter().map(|f| f.name).collect();
        want.sort_unstable();
        assert_eq!(keys, want);
    }

    #[test]
    fn a_mission_by_the_core_public_names_with_its_defaults() {
        let c = parse(r#"{"waypoints": {"points": [[0, 0], [100, 0], [100, 60]]}}"#).unwrap();
        let m = c.mission().unwrap().unwrap();
        assert_eq!(m.points(), [[0.0, 0.0], [100.0, 0.0], [100.0, 60.0]]);
        assert_eq!(m.cruise_speed(), 1.0);
        // The core's default radius at 1 m/s (docs/waypoints.md section 4).
        assert!(
            (m.turn_radius() - 5.7408).abs() < 1e-4,
            "{}",
            m.turn_radius()
        );
        let c = parse(
            r#"{"waypoints": {"points": [[0, 0], [80, 0], [80, 80]],
                "cruise_speed": 0.5, "turn_radius": 8}}"#,
        )
        .unwrap();
        let m = c.mission().unwrap().unwrap();
        assert_eq!((m.cruise_speed(), m.turn_radius()), (0.5, 8.0));
        assert_eq!(Config::default().mission().unwrap(), None);
        let json = serde_json::to_value(&c).unwrap();
        assert_eq!(json["waypoints"]["points"][2][1], 80.0);
        assert_eq!(json["waypoints"]["turn_radius"], 8.0);
        let e = parse(r#"{"waypoints": {"points": [[0, 0], [80, 0]], "speed": 1}}"#).unwrap_err();
        assert!(e.contains("unknown field `speed`"), "{e}");
    }

    #[test]
    fn a_refused_mission_names_the_waypoint_concerned() {
        let refuse = |json: &str| -> WebError {
            parse(json)
                .unwrap()
                .mission()
                .expect_err("the core refuses this mission")
        };
        // Two points 1 m apart: the first leg cannot hold the 34.8 m start.
        let e = refuse(r#"{"waypoints": {"points": [[0, 0], [1, 0]]}}"#);
        match e.fields() {
            crate::ErrorFields::Param {
                param,
                value,
                index,
                ..
            } => {
                assert_eq!((param, index), ("waypoints", Some(1)));
                assert_eq!(value, 1.0, "the leg's length, m");
            }
            f => panic!("{f:?}"),
        }
        // A reversal at waypoint 1: 180 deg, sharper than 150.
        let e = refuse(r#"{"waypoints": {"points": [[0, 0], [100, 0], [0, 0.001]]}}"#);
        assert!(
            matches!(e.fields(), crate::ErrorFields::Param { param: "waypoints", index: Some(1), value, .. } if value > 150.0),
            "{e}"
        );
        let e = refuse(r#"{"waypoints": {"points": [[0, 0]]}}"#);
        assert!(
            matches!(e.fields(), crate::ErrorFields::Param { param: "waypoints", index: None, value, .. } if value == 1.0),
            "{e}"
        );
        let e = refuse(r#"{"waypoints": {"points": [[0, 0], [100, 0]], "cruise_speed": 3}}"#);
        assert!(
            matches!(e.fields(), crate::ErrorFields::Param { param: "cruise_speed", index: None, value, .. } if value == 3.0),
            "{e}"
        );
        let e = refuse(r#"{"waypoints": {"points": [[0, 0], [100, 0]], "turn_radius": 0.5}}"#);
        assert!(
            matches!(
                e.fields(),
                crate::ErrorFields::Param {
                    param: "turn_radius",
                    ..
                }
            ),
            "{e}"
        );
    }
}

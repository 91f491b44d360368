//! The configuration object a page passes to `new Sim(config)`, read with
//! serde (serde-wasm-bindgen in the browser). Every field is optional; a
//! missing one takes the core's default. Unknown fields are refused, so a
//! misspelt name is reported instead of silently ignored (`deny_unknown_fields`
//! for deserializers that honour it; serde-wasm-bindgen reads only the fields
//! a struct knows, so `Sim` checks the keys of the object itself).

use core::fmt;
use core::str::FromStr;

use auv_core::sim::PAPER_DISTURBANCE;
use auv_core::{Gains, ParamError, Scenario, Thrusters, Trajectory};
use serde::{Deserialize, Serialize};

use crate::error::WebError;

/// The reference trajectories of the core, by the names the page uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum ScenarioName {
    /// [`Trajectory::CIRCLE`]: R = 25 m at 1 m/s, continuous at s = 50 s.
    #[default]
    Circle,
    /// [`Trajectory::SINUSOID`]: `y_d = 10 sin(0.032 q)` m.
    Sinusoid,
    /// [`Trajectory::CIRCLE_AS_PRINTED`]: jumps 23 m and to 2 m/s at s = 50 s.
    CircleAsPrinted,
    /// [`Trajectory::SINUSOID_AS_PRINTED`]: `y_d = 10 sin(0.32 q)` m, up to
    /// 3.35 m/s.
    SinusoidAsPrinted,
    /// [`Trajectory::STRAIGHT`]: straight on at 1 m/s.
    Straight,
}

impl ScenarioName {
    /// Every scenario, in the order the page lists them.
    pub const ALL: [Self; 5] = [
        Self::Circle,
        Self::Sinusoid,
        Self::CircleAsPrinted,
        Self::SinusoidAsPrinted,
        Self::Straight,
    ];

    /// The name used in configuration objects and by `setScenario`.
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::Circle => "circle",
            Self::Sinusoid => "sinusoid",
            Self::CircleAsPrinted => "circleAsPrinted",
            Self::SinusoidAsPrinted => "sinusoidAsPrinted",
            Self::Straight => "straight",
        }
    }

    /// The core's trajectory preset.
    pub const fn trajectory(self) -> Trajectory {
        match self {
            Self::Circle => Trajectory::CIRCLE,
            Self::Sinusoid => Trajectory::SINUSOID,
            Self::CircleAsPrinted => Trajectory::CIRCLE_AS_PRINTED,
            Self::SinusoidAsPrinted => Trajectory::SINUSOID_AS_PRINTED,
            Self::Straight => Trajectory::STRAIGHT,
        }
    }
}

impl fmt::Display for ScenarioName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for ScenarioName {
    type Err = WebError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|n| n.as_str() == s)
            .ok_or_else(|| WebError::UnknownScenario(s.into()))
    }
}

/// The five gains of eqs. (19)-(20) as a plain object `{c1, c2, c3, k1, k2}`.
/// A missing gain takes its value in [`Gains::DEFAULT`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GainsConfig {
    /// `C1`, heading-error gain, rad/s.
    pub c1: f64,
    /// `C2`, surge-velocity error gain, 1/s.
    pub c2: f64,
    /// `C3`, yaw-rate error gain, 1/s.
    pub c3: f64,
    /// `K1`, along-track gain, 1/s.
    pub k1: f64,
    /// `K2`, cross-track gain, 1/m (must stay below about 1.5 at 1 m/s).
    pub k2: f64,
}

impl Default for GainsConfig {
    fn default() -> Self {
        Gains::DEFAULT.into()
    }
}

impl From<Gains> for GainsConfig {
    fn from(g: Gains) -> Self {
        Self {
            c1: g.c1,
            c2: g.c2,
            c3: g.c3,
            k1: g.k1,
            k2: g.k2,
        }
    }
}

impl From<GainsConfig> for Gains {
    fn from(g: GainsConfig) -> Self {
        Self {
            c1: g.c1,
            c2: g.c2,
            c3: g.c3,
            k1: g.k1,
            k2: g.k2,
        }
    }
}

/// Everything that defines a run in the page; JS field names are camelCase.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields, default)]
pub struct Config {
    /// Reference trajectory (default `"circle"`).
    pub scenario: ScenarioName,
    /// Control gains (default [`Gains::DEFAULT`]).
    pub gains: GainsConfig,
    /// Constant body-frame disturbance `[X, Y, N]`, N, N, N m (default 0;
    /// the paper's is [`PAPER_DISTURBANCE`]).
    pub disturbance: [f64; 3],
    /// Whether each thrust is clipped to the 28.44 N rating (default off).
    pub saturate: bool,
    /// Internal RK4 step, s (default 0.01).
    pub step: f64,
    /// Length of the run, s (default 500).
    pub duration: f64,
    /// A frame is recorded every this many internal steps (default 10,
    /// i.e. every 0.1 s at the default step), and at the end of the run.
    pub record_every: u32,
    /// Whether the law differentiates `beta` and `gamma` exactly (default
    /// true) or holds them constant as the paper does.
    pub exact_rates: bool,
}

impl Default for Config {
    fn default() -> Self {
        let s = Scenario::circle();
        Self {
            scenario: ScenarioName::Circle,
            gains: s.gains.into(),
            disturbance: s.disturbance,
            saturate: s.thrusters.saturate,
            step: s.step,
            duration: s.duration,
            record_every: 10,
            exact_rates: s.exact_rates,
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

    /// The core scenario, checked; the error names the first bad value.
    pub fn to_scenario(&self) -> Result<Scenario, WebError> {
        if self.record_every == 0 {
            return Err(ParamError::new("recordEvery", 0.0, "must be at least 1").into());
        }
        let scenario = Scenario {
            gains: self.gains.into(),
            trajectory: self.scenario.trajectory(),
            thrusters: Thrusters {
                saturate: self.saturate,
                ..Thrusters::JUBILEE
            },
            disturbance: self.disturbance,
            step: self.step,
            duration: self.duration,
            exact_rates: self.exact_rates,
            ..Scenario::circle()
        };
        scenario.validate()?;
        Ok(scenario)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(json: &str) -> Result<Config, String> {
        serde_json::from_str(json).map_err(|e| e.to_string())
    }

    #[test]
    fn empty_object_is_the_core_default_circle() {
        let c = parse("{}").unwrap();
        assert_eq!(c, Config::default());
        assert_eq!(c.to_scenario().unwrap(), Scenario::circle());
    }

    #[test]
    fn camel_case_fields_and_partial_gains() {
        let c = parse(
            r#"{"scenario": "sinusoidAsPrinted", "gains": {"k2": 2}, "recordEvery": 1,
                "disturbance": [5, 5, 2], "saturate": true, "exactRates": false}"#,
        )
        .unwrap();
        let s = c.to_scenario().unwrap();
        assert_eq!(s.trajectory, Trajectory::SINUSOID_AS_PRINTED);
        assert_eq!(Gains::from(c.gains), Gains::AS_PRINTED);
        assert_eq!(s.disturbance, PAPER_DISTURBANCE);
        assert!(s.thrusters.saturate && !s.exact_rates);
        assert_eq!(c.record_every, 1);
    }

    #[test]
    fn misspelt_field_and_unknown_scenario_are_named() {
        let e = parse(r#"{"gains": {"k3": 1}}"#).unwrap_err();
        assert!(e.contains("unknown field `k3`"), "{e}");
        let e = parse(r#"{"recordevery": 3}"#).unwrap_err();
        assert!(e.contains("`recordevery`"), "{e}");
        let e = parse(r#"{"scenario": "ellipse"}"#).unwrap_err();
        assert!(e.contains("unknown variant `ellipse`"), "{e}");
        let e = "ellipse".parse::<ScenarioName>().unwrap_err().to_string();
        assert!(
            e.contains("\"ellipse\"") && e.contains("sinusoidAsPrinted"),
            "{e}"
        );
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
    fn every_name_round_trips() {
        for n in ScenarioName::ALL {
            assert_eq!(n.as_str().parse::<ScenarioName>().unwrap(), n);
            let json = serde_json::to_string(&n).unwrap();
            assert_eq!(json, format!("\"{n}\""));
        }
    }
}

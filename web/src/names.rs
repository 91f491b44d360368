//! What a page chooses from, by the core's names: the trajectory presets
//! ([`auv_core::PRESETS`]) and the closed-loop control modes
//! ([`ControlMode::ALL`] without the open loop). The configuration reads
//! these names and the errors list them; this module depends on neither.

use auv_core::{ControlMode, Preset, Waypoints, PRESETS};
use serde::Serialize;

/// The preset of the default run, the core's default circle.
pub const DEFAULT_PRESET: &Preset = &PRESETS[0];

/// The names of the core's [`PRESETS`], in order.
pub const PRESET_NAMES: [&str; PRESETS.len()] = {
    let mut names = [""; PRESETS.len()];
    let mut i = 0;
    while i < names.len() {
        names[i] = PRESETS[i].name;
        i += 1;
    }
    names
};

/// The controllers a page can run: the core's [`ControlMode::ALL`] in its
/// order, without [`ControlMode::OpenLoop`], whose thrust the page has no
/// inputs for.
pub const CONTROLLERS: [ControlMode; ControlMode::ALL.len() - 1] = {
    let mut out = [ControlMode::Backstepping; ControlMode::ALL.len() - 1];
    let (mut i, mut j) = (0, 0);
    while i < ControlMode::ALL.len() {
        if !matches!(ControlMode::ALL[i], ControlMode::OpenLoop) {
            out[j] = ControlMode::ALL[i];
            j += 1;
        }
        i += 1;
    }
    out
};

/// The names of [`CONTROLLERS`], in order.
pub const CONTROLLER_NAMES: [&str; CONTROLLERS.len()] = {
    let mut names = [""; CONTROLLERS.len()];
    let mut i = 0;
    while i < names.len() {
        names[i] = CONTROLLERS[i].name();
        i += 1;
    }
    names
};

/// Whether the law `mode` runs the disturbance observer, so that its
/// frames carry the estimates `tau_dis_u_hat`, `tau_dis_v_hat`,
/// `tau_dis_r_hat` (N, N, N m; 0 for the other laws).
pub const fn has_observer(mode: ControlMode) -> bool {
    matches!(mode, ControlMode::Compensated)
}

/// One entry of a page's menu of scenarios or controllers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct MenuEntry {
    /// The public name, as the configuration takes it.
    pub name: &'static str,
    /// One line on what it is.
    pub description: &'static str,
}

/// The scenario menu: the core's [`PRESETS`] in order.
pub fn scenario_menu() -> [MenuEntry; PRESETS.len()] {
    PRESETS.map(|p| MenuEntry {
        name: p.name,
        description: p.description,
    })
}

/// One entry of the controller menu: a [`MenuEntry`] and whether the law
/// runs the disturbance observer ([`has_observer`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct ControllerEntry {
    /// The law's public name ([`ControlMode::name`]).
    pub name: &'static str,
    /// One line on the law ([`ControlMode::description`]).
    pub description: &'static str,
    /// Whether its frames carry the observer's estimates.
    pub observer: bool,
}

/// The controller menu: [`CONTROLLERS`] in order.
pub fn controller_menu() -> [ControllerEntry; CONTROLLERS.len()] {
    CONTROLLERS.map(|m| ControllerEntry {
        name: m.name(),
        description: m.description(),
        observer: has_observer(m),
    })
}

/// A mission the page's editor can start from: the core's own.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MissionPreset {
    /// Its name (`survey`, `zigzag`).
    pub name: &'static str,
    /// What it is, for the page.
    pub description: &'static str,
    /// Its waypoints `[x, y]`, m.
    pub points: Vec<[f64; 2]>,
    /// Its cruise speed, m/s.
    pub cruise_speed: f64,
    /// Its turn radius, m.
    pub turn_radius: f64,
}

/// The core's missions ([`Waypoints::survey`], [`Waypoints::zigzag`]) with
/// their waypoints, in that order.
pub fn mission_presets() -> Vec<MissionPreset> {
    let entry = |name, description, m: Waypoints| MissionPreset {
        name,
        description,
        points: m.points().to_vec(),
        cruise_speed: m.cruise_speed(),
        turn_radius: m.turn_radius(),
    };
    vec![
        entry(
            "survey",
            "Lawnmower survey: 6 lines of 100 m, 20 m apart, at 1 m/s",
            Waypoints::survey(),
        ),
        entry(
            "zigzag",
            "Zigzag: 80 m east, then five 100 m legs at +-60 deg, at 1 m/s",
            Waypoints::zigzag(),
        ),
    ]
}

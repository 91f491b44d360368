//! What a page chooses from, by the core's names: the trajectory presets
//! ([`auv_core::PRESETS`]) and the closed-loop control modes
//! ([`ControlMode::ALL`] without the open loop). The configuration reads
//! these names and the errors list them; this module depends on neither.

use auv_core::{ControlMode, Preset, PRESETS};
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_menus_are_the_core_lists_in_order() {
        assert_eq!(DEFAULT_PRESET.name, "circle");
        assert_eq!(
            PRESET_NAMES,
            [
                "circle",
                "sinusoid",
                "circle_as_printed",
                "sinusoid_as_printed",
                "straight"
            ]
        );
        let scenarios = scenario_menu();
        assert_eq!(scenarios.map(|e| e.name), PRESET_NAMES);
        assert_eq!(scenarios[1].description, PRESETS[1].description);
        assert_eq!(CONTROLLER_NAMES, ["backstepping", "compensated"]);
        let controllers = controller_menu();
        assert_eq!(controllers.map(|e| e.name), CONTROLLER_NAMES);
        assert_eq!(controllers.map(|e| e.observer), [false, true]);
        assert_eq!(
            controllers[1].description,
            ControlMode::Compensated.description()
        );
        assert!(!has_observer(ControlMode::OpenLoop));
    }

    #[test]
    fn a_controller_entry_serializes_by_its_keys() {
        assert_eq!(
            serde_json::to_value(controller_menu()[0]).unwrap(),
            serde_json::json!({
                "name": "backstepping",
                "description": ControlMode::Backstepping.description(),
                "observer": false
            })
        );
    }
}

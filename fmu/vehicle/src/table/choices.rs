//! The selector variables `scenario` and `controller`: Integer variables
//! whose values number the core's trajectory presets ([`PRESETS`]) and
//! control modes ([`ControlMode::ALL`]) from 1, in the core's order.
//!
//! They are the layer's selectors ([`Choices`]): FMI Integers with `min`
//! and `max`, not Enumerations, which libcosim and Ecos ignore. The values
//! and their names are listed in each variable's description, generated
//! from the core's lists, so adding a preset or a mode there adds it here.

use auv_core::waypoints::text::SCENARIO_ITEMS as COMMON_SCENARIOS;
use auv_core::{ControlMode, PRESETS};

pub use fmi_layer::base::choices::{Choices, Item};

/// The values of `scenario`: the core's presets.
pub const SCENARIOS: Choices = Choices {
    what: "reference trajectory",
    items: &SCENARIO_ITEMS,
};

/// The values of `controller`: the core's control modes.
pub const CONTROLLERS: Choices = Choices {
    what: "who sets tau_u and tau_r",
    items: &CONTROLLER_ITEMS,
};

/// The value of `scenario` after the core's presets: the waypoint mission
/// of the String parameter `waypoints`.
pub const WAYPOINTS_SCENARIO: i32 = PRESETS.len() as i32 + 1;

/// The value of `scenario` after [`WAYPOINTS_SCENARIO`]: the reference
/// given by the inputs x_ref .. jy_ref, sx_ref, sy_ref
/// (docs/external-reference.md).
pub const EXTERNAL_SCENARIO: i32 = WAYPOINTS_SCENARIO + 1;

/// Items of [`SCENARIOS`]: the core's presets, numbered from 1, then
/// [`WAYPOINTS_SCENARIO`] (the core's list of the scenarios every FMU of the
/// project has), and [`EXTERNAL_SCENARIO`].
pub const SCENARIO_ITEMS: [Item; PRESETS.len() + 2] = {
    let mut items = [("", 0, ""); PRESETS.len() + 2];
    let mut i = 0;
    while i < COMMON_SCENARIOS.len() {
        items[i] = COMMON_SCENARIOS[i];
        i += 1;
    }
    items[i] = (
        "external",
        EXTERNAL_SCENARIO,
        "the reference of the inputs x_ref, y_ref and their first four time \
         derivatives, extended within a communication step by its quartic Taylor polynomial \
         (the cubic with sx_ref, sy_ref at 0)",
    );
    items
};

// The core's waypoints scenario is this one's.
const _: () = assert!(COMMON_SCENARIOS[PRESETS.len()].1 == WAYPOINTS_SCENARIO);

/// Items of [`CONTROLLERS`]: the core's control modes, numbered from 1.
pub const CONTROLLER_ITEMS: [Item; ControlMode::ALL.len()] = {
    let mut items = [("", 0, ""); ControlMode::ALL.len()];
    let mut i = 0;
    while i < ControlMode::ALL.len() {
        let m = ControlMode::ALL[i];
        items[i] = (m.name(), i as i32 + 1, m.description());
        i += 1;
    }
    items
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn descriptions_list_the_cores_values() {
        assert_eq!(
            SCENARIOS.description(),
            "reference trajectory: 1 circle, 2 sinusoid, 3 circle_as_printed, \
             4 sinusoid_as_printed, 5 straight, 6 survey, 7 zigzag, 8 waypoints, 9 external"
        );
        assert!(CONTROLLERS
            .description()
            .starts_with("who sets tau_u and tau_r: 1 backstepping, 2 open_loop"));
        assert_eq!(CONTROLLERS.max() as usize, ControlMode::ALL.len());
        for (i, m) in ControlMode::ALL.iter().enumerate() {
            assert_eq!(ControlMode::by_index(i as i32 + 1), Some(*m));
            assert_eq!(CONTROLLERS.item(i as i32 + 1).unwrap().0, m.name());
        }
        assert_eq!(SCENARIOS.item(0), None);
        assert_eq!(SCENARIOS.item(9).unwrap().0, "external");
        assert_eq!(SCENARIOS.item(10), None);
    }
}

//! The enumeration types of the model description: the core's trajectory
//! presets and control modes, numbered from 1 in the core's order.

use auv_core::{ControlMode, PRESETS};

/// An enumeration item: (name, value, description).
pub type Item = (&'static str, i32, &'static str);

/// An enumeration type of the model description.
#[derive(Debug, PartialEq, Eq)]
pub struct EnumType {
    /// Type name.
    pub name: &'static str,
    /// Description.
    pub description: &'static str,
    /// Items, numbered from 1.
    pub items: &'static [Item],
}

/// The `Scenario` type: the trajectory presets.
pub const SCENARIO_TYPE: EnumType = EnumType {
    name: "Scenario",
    description: "reference trajectory",
    items: &SCENARIO_ITEMS,
};

/// The `Controller` type: the control modes.
pub const CONTROLLER_TYPE: EnumType = EnumType {
    name: "Controller",
    description: "source of the thrust",
    items: &CONTROLLER_ITEMS,
};

/// Items of the `Scenario` enumeration: the core's presets, numbered from 1.
pub const SCENARIO_ITEMS: [Item; PRESETS.len()] = {
    let mut items = [("", 0, ""); PRESETS.len()];
    let mut i = 0;
    while i < PRESETS.len() {
        items[i] = (PRESETS[i].name, i as i32 + 1, PRESETS[i].description);
        i += 1;
    }
    items
};

/// Items of the `Controller` enumeration: the core's control modes,
/// numbered from 1.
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

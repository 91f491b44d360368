//! What a page chooses from ([`auv_web::names`]): the core's presets and
//! closed-loop controllers, in the core's order, and their menu entries.

use auv_core::{ControlMode, PRESETS};
use auv_web::names::{controller_menu, has_observer, scenario_menu, DEFAULT_PRESET};
use auv_web::{CONTROLLER_NAMES, PRESET_NAMES};

#[test]
fn the_menus_are_the_core_lists_in_order() {
    assert_eq!(DEFAULT_PRESET.name, "circle");
    // The paper's five first; the core may add missions after them.
    assert_eq!(
        PRESET_NAMES[..5],
        [
            "circle",
            "sinusoid",
            "circle_as_printed",
            "sinusoid_as_printed",
            "straight"
        ]
    );
    assert!(PRESET_NAMES.iter().zip(&PRESETS).all(|(n, p)| *n == p.name));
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

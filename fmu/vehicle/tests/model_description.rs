//! The committed `modelDescription/modelDescription.xml` is exactly what the
//! variable table generates, and its DefaultExperiment step equals the
//! internal solver step's start value.

use auv_fmu::table::variables::VARIABLES;
use auv_fmu::table::vr;
use fmi_layer::base::variable::Value;

#[test]
fn committed_model_description_matches_the_variable_table() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/modelDescription.xml"
    );
    let committed = std::fs::read_to_string(path).expect("modelDescription.xml");
    let generated = auv_fmu::describe::fmi2::model_description();
    assert!(
        committed == generated,
        "modelDescription/modelDescription.xml is out of date: run \
         `cargo run -p auv-fmu --bin auv-fmu-files model-description modelDescription/modelDescription.xml`"
    );
}

#[test]
fn default_experiment_step_is_the_solver_step() {
    let xml = auv_fmu::describe::fmi2::model_description();
    let Some(Value::Real(step)) = VARIABLES[vr::STEP as usize].start else {
        panic!("step has no Real start");
    };
    assert!(xml.contains(&format!("stepSize=\"{step:?}\"")));
    assert!(xml.contains("stopTime=\"500.0\""));
    // Every variable appears once, with its value reference.
    for v in &VARIABLES {
        let needle = format!("name=\"{}\" valueReference=\"{}\"", v.name, v.vr);
        assert_eq!(xml.matches(&needle).count(), 1, "{}", v.name);
    }
}

#[test]
fn metadata_comes_from_cargo_and_selectors_are_integers() {
    let xml = auv_fmu::describe::fmi2::model_description();
    for (attr, value) in [
        ("version", env!("CARGO_PKG_VERSION")),
        ("license", env!("CARGO_PKG_LICENSE")),
        (
            "generationTool",
            &format!("auv-fmu {}", env!("CARGO_PKG_VERSION")),
        ),
    ] {
        assert!(xml.contains(&format!("\n  {attr}=\"{value}\"")), "{attr}");
    }
    assert!(xml.contains("\n  author=\"") && xml.contains("\n  copyright=\""));
    // libcosim and Ecos ignore Enumeration variables.
    assert!(!xml.contains("Enumeration") && !xml.contains("TypeDefinitions"));
    let max = auv_core::ControlMode::ALL.len();
    assert!(xml.contains(&format!("<Integer min=\"1\" max=\"{max}\" start=\"1\"/>")));
    assert!(xml.contains("<Real unit=\"rad/s\" displayUnit=\"rpm\"/>"));
}

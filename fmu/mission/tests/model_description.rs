//! The committed `modelDescription/AuvMission/modelDescription.xml` and
//! its FMI 3.0 twin `modelDescription/AuvMission/fmi3/modelDescription.xml`
//! are exactly what the variable table generates.

use auv_mission::table::variables::VARIABLES;

#[test]
fn committed_model_description_matches_the_variable_table() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/AuvMission/modelDescription.xml"
    );
    let committed = std::fs::read_to_string(path).expect("modelDescription.xml");
    let generated = auv_mission::describe::fmi2::model_description();
    assert!(
        committed == generated,
        "modelDescription/AuvMission/modelDescription.xml is out of date: run \
         `cargo run -p auv-mission --bin auv-mission-files model-description \
         modelDescription/AuvMission/modelDescription.xml`"
    );
}

#[test]
fn committed_fmi3_model_description_matches_the_variable_table() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/AuvMission/fmi3/modelDescription.xml"
    );
    let committed = std::fs::read_to_string(path).expect("modelDescription.xml");
    let generated = auv_mission::describe::fmi3::model_description();
    assert!(
        committed == generated,
        "modelDescription/AuvMission/fmi3/modelDescription.xml is out of date: run \
         `cargo run -p auv-mission --bin auv-mission-files model-description-fmi3 \
         modelDescription/AuvMission/fmi3/modelDescription.xml`"
    );
}

#[test]
fn every_variable_once_with_its_value_reference() {
    let xml = auv_mission::describe::fmi2::model_description();
    for v in &VARIABLES {
        let needle = format!("name=\"{}\" valueReference=\"{}\"", v.name, v.vr);
        assert_eq!(xml.matches(&needle).count(), 1, "{}", v.name);
    }
    for (attr, value) in [
        ("version", env!("CARGO_PKG_VERSION")),
        ("license", env!("CARGO_PKG_LICENSE")),
    ] {
        assert!(xml.contains(&format!("\n  {attr}=\"{value}\"")), "{attr}");
    }
    let xml3 = auv_mission::describe::fmi3::model_description();
    for v in &VARIABLES {
        let needle = format!("name=\"{}\" valueReference=\"{}\"", v.name, v.vr);
        assert_eq!(xml3.matches(&needle).count(), 1, "{}", v.name);
    }
    assert!(xml3.contains("name=\"time\" valueReference=\"10000\""));
}

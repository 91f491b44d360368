//! Loads the packaged `dist/AuvMission-fmi3.fmu` with the `fmi-rs` crate
//! (an independent FMI 3.0 importer) and checks it as tests/fmi_import.rs
//! checks its FMI 2.0 twin: its outputs against the core's reference, and
//! against the FMI 2.0 FMU run the same way, bit for bit. Build the FMUs
//! first: `make fmu`.

use std::path::Path;

use auv_core::{PathSample, Reference, Trajectory};
use fmu_testkit::{assert_same_bits, run_fmi2, Fmu3, Setup};

/// The survey (scenario 6).
const SURVEY: Setup = Setup {
    integers: &[("scenario", 6)],
    reals: &[],
};

/// Communication step, s.
const STEP: f64 = 0.01;

fn fmu(scratch: &str) -> Fmu3 {
    // Cargo's scratch folder for integration tests, under target/.
    Fmu3::load(
        "AuvMission-fmi3.fmu",
        &Path::new(env!("CARGO_TARGET_TMPDIR")).join(scratch),
    )
}

/// The ten reference outputs: the sample's fields, then the snap's.
fn reference_outputs() -> Vec<String> {
    PathSample::FIELDS
        .iter()
        .chain(&PathSample::SNAP_FIELDS)
        .map(|f| f.name.to_owned())
        .collect()
}

/// The survey stepped at 0.01 s for 200 s, through its start from rest and
/// its first corner: the ten reference outputs are the core's sample and
/// snap at each communication point, bit for bit.
#[test]
fn the_survey_is_the_cores_reference_at_every_communication_point() {
    let fmu = fmu("fmi3_import_core");
    assert_eq!(fmu.md.fmiVersion, "3.0");
    assert!(fmu.md.modelExchange.is_none(), "co-simulation only");
    let names = reference_outputs();
    assert_eq!(names.len(), 10);
    let rows = fmu.run(&SURVEY, &names, STEP, 20_000);
    let survey = Trajectory::SURVEY.resolved();
    let mut moved = 0.0f64;
    for (k, values) in rows.iter().enumerate() {
        let t = (k + 1) as f64 * STEP;
        let mut core = survey.sample(t).to_array().to_vec();
        core.extend(survey.snap(t));
        assert_eq!(values, &core, "at t = {t} s");
        moved = moved.max(values[0].abs() + values[1].abs());
    }
    // The run went somewhere: past the start and round a corner.
    assert!(moved > 50.0, "{moved}");
}

/// Every Float64 output after every step of 100 s of the survey is the FMI
/// 2.0 FMU's, bit for bit.
#[test]
fn the_survey_is_the_fmi2_fmus_bit_for_bit() {
    let fmu = fmu("fmi3_import_fmi2");
    let mut names = reference_outputs();
    names.push("psi_d".to_owned());
    let three = fmu.run(&SURVEY, &names, STEP, 10_000);
    let two = run_fmi2("AuvMission.fmu", &SURVEY, &names, STEP, 10_000);
    assert_same_bits(&three, &two, &names, STEP);
}

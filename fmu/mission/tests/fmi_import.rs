//! Loads the packaged `dist/AuvMission.fmu` with the `fmi` crate (an
//! independent FMI 2.0 importer) and checks its outputs against the
//! core's reference. Build the FMU first: `make fmu`.

use auv_core::{PathSample, Reference, Trajectory};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;

use fmu_testkit::vr;

fn fmu() -> Fmi2Import {
    fmu_testkit::import("AuvMission.fmu")
}

/// The survey (scenario 6) stepped at 0.01 s for 200 s, through its start
/// from rest and its first corner: the ten reference outputs are the
/// core's sample and snap at each communication point, bit for bit.
#[test]
fn the_survey_is_the_cores_reference_at_every_communication_point() {
    let import = fmu();
    assert_eq!(import.model_description().fmi_version, "2.0");
    let names: Vec<&str> = PathSample::FIELDS
        .iter()
        .chain(&PathSample::SNAP_FIELDS)
        .map(|f| f.name)
        .collect();
    assert_eq!(names.len(), 10);
    let outs: Vec<u32> = names.iter().map(|n| vr(&import, n)).collect();
    let mut inst = import
        .instantiate_cs("fmi-crate", false, false)
        .expect("instantiate");
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_integer(&[vr(&import, "scenario")], &[6]).unwrap();
    inst.exit_initialization_mode().unwrap();

    let survey = Trajectory::SURVEY.resolved();
    let h = 0.01;
    let mut values = vec![0.0; outs.len()];
    let mut moved = 0.0f64;
    for n in 1..=20_000 {
        inst.do_step((n - 1) as f64 * h, h, true).expect("doStep");
        inst.get_real(&outs, &mut values).unwrap();
        let t = n as f64 * h;
        let mut core = survey.sample(t).to_array().to_vec();
        core.extend(survey.snap(t));
        assert_eq!(values, core, "at t = {t} s");
        moved = moved.max(values[0].abs() + values[1].abs());
    }
    // The run went somewhere: past the start and round a corner.
    assert!(moved > 50.0, "{moved}");
    let done = vr(&import, "done");
    let mut flag = [1];
    inst.get_boolean(&[done], &mut flag).unwrap();
    assert_eq!(flag, [0]);
}

//! Loads the packaged `dist/AuvTracking-fmi3.fmu` with the `fmi-rs` crate
//! (an independent FMI 3.0 importer: it unpacks the FMU, reads its model
//! description and loads its x86_64-linux library), runs a paper case in
//! co-simulation to 10 s and checks every Float64 output after every step
//! against the FMI 2.0 FMU run the same way through the `fmi` crate (as
//! tests/fmi_import.rs does): the two interfaces give the same numbers, bit
//! for bit. Build the FMUs first: `make fmu`.

use std::path::Path;

use fmi_rs::model_description::fmi3::{Causality, VariableType};
use fmu_testkit::{assert_same_bits, run_fmi2, Fmu3, Setup};

/// Communication step (s) and the number of steps: to 10 s.
const STEP: f64 = 0.01;
const STEPS: usize = 1000;

/// The sinusoid (scenario 2) with the paper's disturbance.
const SETUP: Setup = Setup {
    integers: &[("scenario", 2)],
    reals: &[("tau_dis_u", 5.0), ("tau_dis_v", 5.0), ("tau_dis_r", 2.0)],
};

#[test]
fn sinusoid_with_disturbance_matches_the_fmi2_fmu_bit_for_bit() {
    // Cargo's scratch folder for integration tests, under target/.
    let scratch = Path::new(env!("CARGO_TARGET_TMPDIR")).join("fmi3_import");
    let fmu = Fmu3::load("AuvTracking-fmi3.fmu", &scratch);
    let names: Vec<String> = fmu
        .md
        .modelVariables
        .iter()
        .filter(|v| {
            matches!(v.variableType, VariableType::Float64 { .. })
                && v.causality == Causality::Output
        })
        .map(|v| v.name.clone())
        .collect();
    assert!(
        names.len() >= 20
            && ["x", "y", "psi", "pos_error", "tau_u"]
                .iter()
                .all(|n| names.iter().any(|m| m == n)),
        "{names:?}"
    );
    let three = fmu.run(&SETUP, &names, STEP, STEPS);
    let two = run_fmi2("AuvTracking.fmu", &SETUP, &names, STEP, STEPS);
    assert_same_bits(&three, &two, &names, STEP);
    // The run did move: the vehicle left its start and the disturbance
    // keeps it off the reference.
    let x = names.iter().position(|n| n == "x").unwrap();
    let pos = names.iter().position(|n| n == "pos_error").unwrap();
    let end = &three[STEPS - 1];
    assert!(end[x] > 1.0, "x = {} m at 10 s", end[x]);
    assert!(
        end[pos] > 1e-3 && end[pos] < 5.0,
        "pos_error = {} m",
        end[pos]
    );
}

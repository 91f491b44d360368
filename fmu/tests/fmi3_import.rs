//! Loads the packaged `dist/AuvTracking-fmi3.fmu` with the `fmi-rs` crate
//! (an independent FMI 3.0 importer: it unpacks the FMU, reads its model
//! description and loads its x86_64-linux library), runs a paper case in
//! co-simulation to 10 s and checks every Float64 output after every step
//! against the FMI 2.0 FMU run the same way through the `fmi` crate (as
//! tests/fmi_import.rs does): the two interfaces give the same numbers, bit
//! for bit. Build the FMUs first: `make fmu`.

use std::path::Path;
use std::sync::Arc;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _};
use fmi::traits::FmiImport;
use fmi_rs::fmi3::log::DefaultLogger;
use fmi_rs::fmi3::native::NativeLibrary;
use fmi_rs::fmi3::types::fmi3Status;
use fmi_rs::fmi3::FMU3;
use fmi_rs::model_description::fmi3::{Causality, ModelDescription, VariableType};

/// Communication step (s) and the number of steps: to 10 s.
const STEP: f64 = 0.01;
const STEPS: usize = 1000;

fn path(name: &str) -> std::path::PathBuf {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../dist")
        .join(name);
    assert!(
        path.exists(),
        "{} is missing: run `make fmu` first",
        path.display()
    );
    path
}

fn vr2(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variables
        .variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no FMI 2.0 variable {name}"))
        .value_reference
}

/// The sinusoid with the paper's disturbance: (scenario, [tau_dis_u,
/// tau_dis_v, tau_dis_r]).
const SCENARIO: i32 = 2;
const DISTURBANCE: [f64; 3] = [5.0, 5.0, 2.0];
const DISTURBANCE_NAMES: [&str; 3] = ["tau_dis_u", "tau_dis_v", "tau_dis_r"];

/// The FMI 3.0 FMU unpacked by fmi-rs, its model description and its
/// x86_64-linux library loaded.
struct Fmu3 {
    md: ModelDescription,
    library: Arc<NativeLibrary>,
}

impl Fmu3 {
    fn load() -> Self {
        // Cargo's scratch folder for integration tests, under target/.
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("fmi3_import");
        let _ = std::fs::remove_dir_all(&dir);
        fmi_rs::zip::extract_zip_archive(path("AuvTracking-fmi3.fmu"), &dir)
            .expect("unzip the FMI 3.0 FMU");
        let md = ModelDescription::from_path(&dir.join("modelDescription.xml"))
            .expect("read its model description");
        let id = &md
            .coSimulation
            .as_ref()
            .expect("co-simulation")
            .modelIdentifier;
        let lib = dir.join("binaries/x86_64-linux").join(format!("{id}.so"));
        let library = NativeLibrary::load(lib).expect("load the library");
        Self { md, library }
    }

    fn vr(&self, name: &str) -> u32 {
        self.md
            .variable_by_name(name)
            .unwrap_or_else(|_| panic!("no FMI 3.0 variable {name}"))
            .valueReference
    }
}

fn ok(status: fmi3Status, what: &str) {
    assert!(matches!(status, fmi3Status::Ok), "{what}: {status:?}");
}

/// The Float64 outputs `names` of the FMI 3.0 FMU after every step.
fn run_fmi3(fmu: &Fmu3, names: &[String]) -> Vec<Vec<f64>> {
    assert_eq!(fmu.md.fmiVersion, "3.0");
    let outs: Vec<u32> = names.iter().map(|n| fmu.vr(n)).collect();
    let inst = FMU3::instantiateCoSimulation(
        Box::new(fmu.library.clone()),
        None,
        "fmi-rs",
        &fmu.md.instantiationToken,
        false,
        false,
        false,
        false,
        Arc::new(DefaultLogger::default()),
        false,
        None,
    )
    .expect("instantiate");
    ok(
        inst.enterInitializationMode(None, 0.0, Some(10.0)),
        "fmi3EnterInitializationMode",
    );
    ok(
        inst.setInt32(&[fmu.vr("scenario")], &[SCENARIO]),
        "fmi3SetInt32",
    );
    let dist = DISTURBANCE_NAMES.map(|n| fmu.vr(n));
    ok(inst.setFloat64(&dist, &DISTURBANCE), "fmi3SetFloat64");
    ok(inst.exitInitializationMode(), "fmi3ExitInitializationMode");
    let mut rows = Vec::with_capacity(STEPS);
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    for k in 0..STEPS {
        let t = k as f64 * STEP;
        ok(
            inst.doStep(
                t,
                STEP,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            ),
            "fmi3DoStep",
        );
        assert!(!event && !terminate && !early, "step {k}");
        assert_eq!(last, t + STEP);
        let mut values = vec![0.0; outs.len()];
        ok(inst.getFloat64(&outs, &mut values), "fmi3GetFloat64");
        rows.push(values);
    }
    ok(inst.terminate(), "fmi3Terminate");
    rows
}

/// The same outputs of the FMI 2.0 FMU run the same way.
fn run_fmi2(names: &[String]) -> Vec<Vec<f64>> {
    let import: Fmi2Import =
        fmi::import::from_path(path("AuvTracking.fmu")).expect("import the FMI 2.0 FMU");
    let outs: Vec<u32> = names.iter().map(|n| vr2(&import, n)).collect();
    let mut inst = import
        .instantiate_cs("fmi2-crate", false, false)
        .expect("instantiate");
    inst.setup_experiment(None, 0.0, Some(10.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_integer(&[vr2(&import, "scenario")], &[SCENARIO])
        .unwrap();
    let dist = DISTURBANCE_NAMES.map(|n| vr2(&import, n));
    inst.set_real(&dist, &DISTURBANCE).unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut rows = Vec::with_capacity(STEPS);
    for k in 0..STEPS {
        inst.do_step(k as f64 * STEP, STEP, true)
            .expect("fmi2DoStep");
        let mut values = vec![0.0; outs.len()];
        inst.get_real(&outs, &mut values).unwrap();
        rows.push(values);
    }
    rows
}

#[test]
fn sinusoid_with_disturbance_matches_the_fmi2_fmu_bit_for_bit() {
    let fmu = Fmu3::load();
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
    let three = run_fmi3(&fmu, &names);
    let two = run_fmi2(&names);
    for (k, (a, b)) in three.iter().zip(&two).enumerate() {
        for ((x, y), name) in a.iter().zip(b).zip(&names) {
            assert_eq!(
                x.to_bits(),
                y.to_bits(),
                "{name} at {} s: FMI 3.0 {x:e}, FMI 2.0 {y:e}",
                (k + 1) as f64 * STEP
            );
        }
    }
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

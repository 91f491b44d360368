//! What the FMU crates' import tests share: the packaged FMUs of `dist/`
//! loaded with importers independent of this project (the `fmi` crate for
//! FMI 2.0, `fmi-rs` for FMI 3.0), and a co-simulation run of either that
//! sets a few inputs in initialization and reads Float64 (Real) outputs
//! after every step. Build the FMUs first: `make fmu`.
#![forbid(unsafe_code)]

use std::path::{Path, PathBuf};
use std::sync::Arc;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _};
use fmi::traits::FmiImport;
use fmi_rs::fmi3::log::DefaultLogger;
use fmi_rs::fmi3::native::NativeLibrary;
use fmi_rs::fmi3::types::fmi3Status;
use fmi_rs::fmi3::FMU3;
use fmi_rs::model_description::fmi3::ModelDescription;

/// The packaged FMU `name` of the workspace's `dist/`; a missing file fails
/// with how to build it.
pub fn dist(name: &str) -> PathBuf {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../dist")
        .join(name);
    assert!(
        path.exists(),
        "{} is missing: run `make fmu` first",
        path.display()
    );
    path
}

/// The FMI 2.0 FMU `name` of `dist/`, imported.
pub fn import(name: &str) -> Fmi2Import {
    fmi::import::from_path(dist(name)).expect("import the FMU")
}

/// The value reference of the FMI 2.0 variable `name`.
pub fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variables
        .variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no FMI 2.0 variable {name}"))
        .value_reference
}

/// What a co-simulation run sets in initialization mode, by name: Integer
/// (Int32) and Real (Float64) values.
#[derive(Clone, Debug, Default)]
pub struct Setup<'a> {
    /// Integer variables and their values.
    pub integers: &'a [(&'a str, i32)],
    /// Real variables and their values.
    pub reals: &'a [(&'a str, f64)],
}

/// The Real `outputs` of the FMI 2.0 FMU `name` of `dist/` after each of
/// `steps` co-simulation steps of `step` s from 0 s, with `setup` set in
/// initialization mode.
pub fn run_fmi2(
    name: &str,
    setup: &Setup,
    outputs: &[String],
    step: f64,
    steps: usize,
) -> Vec<Vec<f64>> {
    let import = import(name);
    let outs: Vec<u32> = outputs.iter().map(|n| vr(&import, n)).collect();
    let mut inst = import
        .instantiate_cs("fmi2-crate", false, false)
        .expect("instantiate");
    let stop = steps as f64 * step;
    inst.setup_experiment(None, 0.0, Some(stop)).unwrap();
    inst.enter_initialization_mode().unwrap();
    for &(n, k) in setup.integers {
        inst.set_integer(&[vr(&import, n)], &[k]).unwrap();
    }
    for &(n, x) in setup.reals {
        inst.set_real(&[vr(&import, n)], &[x]).unwrap();
    }
    inst.exit_initialization_mode().unwrap();
    let mut rows = Vec::with_capacity(steps);
    for k in 0..steps {
        inst.do_step(k as f64 * step, step, true)
            .expect("fmi2DoStep");
        let mut values = vec![0.0; outs.len()];
        inst.get_real(&outs, &mut values).unwrap();
        rows.push(values);
    }
    rows
}

/// An FMI 3.0 FMU unpacked by fmi-rs, its model description and its
/// x86_64-linux library loaded.
pub struct Fmu3 {
    /// Its model description.
    pub md: ModelDescription,
    library: Arc<NativeLibrary>,
}

impl Fmu3 {
    /// The FMU `name` of `dist/`, unpacked into `scratch` (emptied first;
    /// a test's `CARGO_TARGET_TMPDIR` folder).
    pub fn load(name: &str, scratch: &Path) -> Self {
        let _ = std::fs::remove_dir_all(scratch);
        fmi_rs::zip::extract_zip_archive(dist(name), scratch).expect("unzip the FMI 3.0 FMU");
        let md = ModelDescription::from_path(&scratch.join("modelDescription.xml"))
            .expect("read its model description");
        let id = &md
            .coSimulation
            .as_ref()
            .expect("co-simulation")
            .modelIdentifier;
        let lib = scratch
            .join("binaries/x86_64-linux")
            .join(format!("{id}.so"));
        let library = NativeLibrary::load(lib).expect("load the library");
        Self { md, library }
    }

    /// The value reference of the variable `name`.
    pub fn vr(&self, name: &str) -> u32 {
        self.md
            .variable_by_name(name)
            .unwrap_or_else(|_| panic!("no FMI 3.0 variable {name}"))
            .valueReference
    }

    /// The Float64 `outputs` after each of `steps` co-simulation steps of
    /// `step` s from 0 s, with `setup` set in initialization mode; every
    /// call returns `fmi3OK`, and no step asks for event handling,
    /// terminates or returns early.
    pub fn run(&self, setup: &Setup, outputs: &[String], step: f64, steps: usize) -> Vec<Vec<f64>> {
        assert_eq!(self.md.fmiVersion, "3.0");
        let outs: Vec<u32> = outputs.iter().map(|n| self.vr(n)).collect();
        let inst = FMU3::instantiateCoSimulation(
            Box::new(self.library.clone()),
            None,
            "fmi-rs",
            &self.md.instantiationToken,
            false,
            false,
            false,
            false,
            Arc::new(DefaultLogger::default()),
            false,
            None,
        )
        .expect("instantiate");
        let stop = steps as f64 * step;
        ok(
            inst.enterInitializationMode(None, 0.0, Some(stop)),
            "fmi3EnterInitializationMode",
        );
        for &(n, k) in setup.integers {
            ok(inst.setInt32(&[self.vr(n)], &[k]), "fmi3SetInt32");
        }
        for &(n, x) in setup.reals {
            ok(inst.setFloat64(&[self.vr(n)], &[x]), "fmi3SetFloat64");
        }
        ok(inst.exitInitializationMode(), "fmi3ExitInitializationMode");
        let mut rows = Vec::with_capacity(steps);
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        for k in 0..steps {
            let t = k as f64 * step;
            let status = inst.doStep(
                t,
                step,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            );
            ok(status, "fmi3DoStep");
            assert!(!event && !terminate && !early, "step {k}");
            assert_eq!(last, t + step);
            let mut values = vec![0.0; outs.len()];
            ok(inst.getFloat64(&outs, &mut values), "fmi3GetFloat64");
            rows.push(values);
        }
        ok(inst.terminate(), "fmi3Terminate");
        rows
    }
}

/// Fails unless `status` is `fmi3OK`, naming `what`.
pub fn ok(status: fmi3Status, what: &str) {
    assert!(matches!(status, fmi3Status::Ok), "{what}: {status:?}");
}

/// Fails at the first of `a` and `b` (rows of the values of `names` after
/// steps of `step` s) that differ in a bit, naming what and when.
pub fn assert_same_bits(a: &[Vec<f64>], b: &[Vec<f64>], names: &[String], step: f64) {
    assert_eq!(a.len(), b.len());
    for (k, (a, b)) in a.iter().zip(b).enumerate() {
        for ((x, y), name) in a.iter().zip(b).zip(names) {
            assert_eq!(
                x.to_bits(),
                y.to_bits(),
                "{name} at {} s: FMI 3.0 {x:e}, FMI 2.0 {y:e}",
                (k + 1) as f64 * step
            );
        }
    }
}

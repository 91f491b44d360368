//! The packaged FMI 2.0 FMUs of dist/ loaded with the `fmi` crate (an
//! independent importer), for the import tests of the vehicle's and the
//! mission's crates. Build the FMUs first: `make fmu`.

use std::path::Path;

use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;

/// The FMU at `path`, imported; a missing file fails with how to build
/// it.
pub fn import(path: &Path) -> Fmi2Import {
    assert!(
        path.exists(),
        "{} is missing: run `make fmu` first",
        path.display()
    );
    fmi::import::from_path(path).expect("import the FMU")
}

/// The value reference of the variable `name`.
pub fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variables
        .variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

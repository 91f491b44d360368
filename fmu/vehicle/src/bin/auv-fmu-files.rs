//! Writes the generated FMU files: `auv-fmu-files WHAT PATH`, WHAT being
//! `model-description` or `documentation` (FMI 2.0), `model-description-fmi3`
//! or `terminals-fmi3` (FMI 3.0's modelDescription.xml and
//! terminalsAndIcons.xml).

#![forbid(unsafe_code)]

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let (what, path) = match args.as_slice() {
        [_, what, path] => (what.as_str(), path.as_str()),
        _ => {
            eprintln!(
                "usage: auv-fmu-files \
                 (model-description|documentation|model-description-fmi3|terminals-fmi3) PATH"
            );
            return ExitCode::from(2);
        }
    };
    let text = match what {
        "model-description" => auv_fmu::describe::fmi2::model_description(),
        "documentation" => auv_fmu::describe::fmi2::documentation(),
        "model-description-fmi3" => auv_fmu::describe::fmi3::model_description(),
        "terminals-fmi3" => auv_fmu::describe::fmi3::terminals_and_icons(),
        _ => {
            eprintln!(
                "unknown file {what:?}: model-description, documentation, \
                 model-description-fmi3 or terminals-fmi3"
            );
            return ExitCode::from(2);
        }
    };
    if let Err(e) = std::fs::write(path, text) {
        eprintln!("cannot write {path}: {e}");
        return ExitCode::FAILURE;
    }
    ExitCode::SUCCESS
}

//! Writes the generated FMU files: `auv-mission-files model-description
//! PATH`, `auv-mission-files documentation PATH` or `auv-mission-files
//! model-description-fmi3 PATH` (FMI 3.0's modelDescription.xml).

#![forbid(unsafe_code)]

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let (what, path) = match args.as_slice() {
        [_, what, path] => (what.as_str(), path.as_str()),
        _ => {
            eprintln!(
                "usage: auv-mission-files (model-description|documentation|model-description-fmi3) PATH"
            );
            return ExitCode::from(2);
        }
    };
    let text = match what {
        "model-description" => auv_mission::describe::fmi2::model_description(),
        "documentation" => auv_mission::describe::fmi2::documentation(),
        "model-description-fmi3" => auv_mission::describe::fmi3::model_description(),
        _ => {
            eprintln!(
                "unknown file {what:?}: model-description, documentation or model-description-fmi3"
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

//! Writes the generated FMU files: `auv-mission-files model-description
//! PATH` or `auv-mission-files documentation PATH`.

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let (what, path) = match args.as_slice() {
        [_, what, path] => (what.as_str(), path.as_str()),
        _ => {
            eprintln!("usage: auv-mission-files (model-description|documentation) PATH");
            return ExitCode::from(2);
        }
    };
    let text = match what {
        "model-description" => auv_mission::xml::model_description(),
        "documentation" => auv_mission::xml::documentation(),
        _ => {
            eprintln!("unknown file {what:?}: model-description or documentation");
            return ExitCode::from(2);
        }
    };
    if let Err(e) = std::fs::write(path, text) {
        eprintln!("cannot write {path}: {e}");
        return ExitCode::FAILURE;
    }
    ExitCode::SUCCESS
}

//! Writes the generated FMU files: `auv-fmu-files model-description PATH`
//! or `auv-fmu-files documentation PATH`.

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let (what, path) = match args.as_slice() {
        [_, what, path] => (what.as_str(), path.as_str()),
        _ => {
            eprintln!("usage: auv-fmu-files (model-description|documentation) PATH");
            return ExitCode::from(2);
        }
    };
    let text = match what {
        "model-description" => auv_fmu::model::xml::model_description(),
        "documentation" => auv_fmu::model::xml::documentation(),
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

//! Runs a configuration natively through the same [`Runner`] the wasm
//! module wraps, and prints the result as JSON: the final time, integrator
//! state and frame, and with `--frames` every recorded frame. The browser
//! and wasm tests compare the page and the wasm module against it. A stop is
//! printed as `error`: the fields of the `Error` the wasm module throws
//! (`kind`, ...; NaN as `null`) and its `message`.
//!
//! `cargo run --release -p auv-web --example native_run -- '{"duration": 100}' [--frames]`
//!
//! The argument is the same configuration object the page passes to
//! `new Sim(config)`, including `controller` (`"backstepping"` or
//! `"compensated"`) and `observer`.

use std::process::ExitCode;

use auv_web::{Config, Runner, FRAME_FIELDS};
use serde_json::{json, Map, Value};

fn number(v: f64) -> Value {
    // NaN (D_r in open loop) has no JSON form.
    serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let frames_wanted = args.iter().any(|a| a == "--frames");
    let config_text = args
        .iter()
        .find(|a| !a.starts_with("--"))
        .map_or("{}", String::as_str);
    let config: Config = match serde_json::from_str(config_text) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("invalid configuration: {e}");
            return ExitCode::FAILURE;
        }
    };
    let mut run = match Runner::new(config) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::FAILURE;
        }
    };
    let mut frames: Vec<Value> = Vec::new();
    let mut stop = Value::Null;
    while !run.finished() {
        let result = run.step(10_000);
        if frames_wanted {
            let flat = run.take_frames();
            frames.extend(
                flat.chunks(FRAME_FIELDS.len())
                    .map(|f| Value::Array(f.iter().copied().map(number).collect())),
            );
        }
        if let Err(e) = result {
            // The fields the wasm module sets on its thrown Error, and the message.
            stop = serde_json::to_value(e.fields()).expect("error fields serialize");
            stop["message"] = Value::String(e.to_string());
            break;
        }
    }
    let current: Map<String, Value> = FRAME_FIELDS
        .iter()
        .zip(run.current())
        .map(|((name, _), v)| ((*name).to_string(), number(*v)))
        .collect();
    let state: Vec<Value> = run
        .simulation()
        .state()
        .iter()
        .copied()
        .map(number)
        .collect();
    let mut out = json!({
        "t": number(run.time()),
        "state": state,
        "current": current,
        "error": stop,
    });
    if frames_wanted {
        out["frames"] = Value::Array(frames);
    }
    println!("{out}");
    ExitCode::SUCCESS
}

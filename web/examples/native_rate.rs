//! Times natively the loop that `web/bench.mjs` times in the wasm module:
//! the 500 s default circle through the same [`Runner`], stepped 10 000
//! steps a call with every frame recorded and taken at the end. Prints
//! `run_ms=<best> median_ms=<median>` over the runs (default 15), so that
//! the benchmark can report the wasm/native ratio of one and the same code.
//!
//! `cargo run --release -p auv-web --example native_rate [-- RUNS]`

use std::time::Instant;

use auv_web::{Config, Runner};

fn main() {
    let runs: usize = std::env::args()
        .nth(1)
        .map_or(15, |a| a.parse().expect("RUNS is a whole number"));
    let config: Config =
        serde_json::from_str(r#"{"scenario": "circle"}"#).expect("the circle configuration");
    let mut times: Vec<f64> = (0..runs.max(1))
        .map(|_| {
            let t0 = Instant::now();
            let mut run = Runner::new(config.clone()).expect("the circle runs");
            while !run.finished() {
                run.step(10_000).expect("the circle runs to its end");
            }
            std::hint::black_box(run.take_frames());
            t0.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    times.sort_by(f64::total_cmp);
    println!(
        "run_ms={:.3} median_ms={:.3}",
        times[0],
        times[times.len() / 2]
    );
}

//! Prints the core's closed-loop rate on the 500 s default circle, best of
//! five runs, as `steps_per_second=N real_time_factor=F` (used by the FMU
//! benchmark to show the cost of the FMI layer as a ratio).
//!
//! `cargo run --release -p auv-core --example core_rate`

use std::hint::black_box;
use std::time::Instant;

use auv_core::{Scenario, Simulation};

/// Length of the timed run, s.
const DURATION: f64 = 500.0;

fn main() {
    let scenario = Scenario::circle();
    let best = (0..5)
        .map(|_| {
            let start = Instant::now();
            let mut sim = Simulation::new(scenario).expect("valid scenario");
            sim.run_until(DURATION, |o| {
                black_box(o);
            })
            .expect("run");
            start.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min);
    let steps = DURATION / scenario.step;
    println!(
        "steps_per_second={:.6e} real_time_factor={:.6e}",
        steps / best,
        DURATION / best
    );
}

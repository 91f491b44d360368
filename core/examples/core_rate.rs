//! Prints the cost of the core's closed loop on the 500 s default circle
//! (h = 0.01 s, 50 000 RK4 steps), best of several runs each, as two lines:
//!
//! ```text
//! step_ns=<ns per RK4 step, no outputs> run_ms=<ms for the 500 s circle with outputs every step>
//! steps_per_second=<steps per second of that run> real_time_factor=<simulated s per wall s>
//! ```
//!
//! `step_ns` times [`Simulation::step`] alone over the whole circle;
//! `run_ms` times `Simulation::new` plus [`Simulation::run_until`] to
//! 500 s with the outputs of every step handed to the caller. The second
//! line is derived from `run_ms` (the FMU benchmark reads it to show the
//! cost of the FMI layer as a ratio).
//!
//! `cargo run --release -p auv-core --example core_rate`
//!
//! With `--steps N` (or `--steps-with-outputs N`) it times nothing: it takes
//! 10 000 steps of the circle (to t = 100 s), then `N` more (reading the
//! outputs after each), and prints the final state. Run under
//! `valgrind --tool=callgrind` for `N = 0` and `N = 10000`, the difference
//! of the instruction counts over 10 000 is the count per step
//! (docs/performance.md).

use std::hint::black_box;
use std::time::Instant;

use auv_core::{Scenario, Simulation};

/// Length of the timed run, s.
const DURATION: f64 = 500.0;

/// Timed repetitions of each measurement; the best is printed.
const RUNS: usize = 15;

/// Best wall time of `f` over [`RUNS`] runs, s.
fn best_of(mut f: impl FnMut()) -> f64 {
    (0..RUNS)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

/// `--steps N` and `--steps-with-outputs N`: see the module documentation.
fn count_only(args: &[String]) -> Option<(u64, bool)> {
    let outputs = match args.first()?.as_str() {
        "--steps" => false,
        "--steps-with-outputs" => true,
        other => panic!("unknown argument {other}"),
    };
    let n = args
        .get(1)
        .and_then(|n| n.parse().ok())
        .expect("a number of steps");
    Some((n, outputs))
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let Some((n, outputs)) = count_only(&args) {
        let mut sim = Simulation::new(Scenario::circle()).expect("valid scenario");
        for _ in 0..10_000 {
            sim.step().expect("step");
        }
        for _ in 0..n {
            sim.step().expect("step");
            if outputs {
                black_box(sim.outputs().expect("outputs"));
            }
        }
        println!("state={:?}", sim.state().as_slice());
        return;
    }
    let scenario = Scenario::circle();
    let steps = (DURATION / scenario.step).round() as u64;
    let fresh = Simulation::new(scenario).expect("valid scenario");
    let stepping = best_of(|| {
        let mut sim = black_box(fresh.clone());
        for _ in 0..steps {
            sim.step().expect("step");
        }
        black_box(sim.state());
    });
    let run = best_of(|| {
        let mut sim = Simulation::new(black_box(scenario)).expect("valid scenario");
        sim.run_until(DURATION, |o| {
            black_box(o);
        })
        .expect("run");
    });
    println!(
        "step_ns={:.1} run_ms={:.3}",
        stepping / steps as f64 * 1e9,
        run * 1e3
    );
    println!(
        "steps_per_second={:.6e} real_time_factor={:.6e}",
        steps as f64 / run,
        DURATION / run
    );
}

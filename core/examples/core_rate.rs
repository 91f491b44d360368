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
//! A third line times the same circle in an earth-fixed current of 0.2 m/s
//! towards 45 deg (docs/current.md), with the paper's law, and gives its
//! ratio to the step in still water:
//!
//! ```text
//! current_step_ns=<ns per RK4 step in the current> current_ratio=<that / step_ns>
//! ```
//!
//! A fourth line times the waypoint survey (`Waypoints::survey`,
//! docs/waypoints.md) over its first 500 s, with the paper's law, and
//! gives its ratio to the circle; then the cost of sampling each
//! reference alone, at the times of the 500 s run's RK4 stages:
//!
//! ```text
//! survey_step_ns=<ns per RK4 step on the survey> survey_ratio=<that / step_ns>
//! sample_ns circle=<ns per sample of the circle> survey=<ns per sample of the survey> survey_turn=<ns per sample inside its first turn>
//! ```
//!
//! With `--steps N` (or `--steps-with-outputs N`) it times nothing: it takes
//! 10 000 steps of the circle (to t = 100 s), then `N` more (reading the
//! outputs after each), and prints the final state; `--current` as a third
//! argument runs it in the current of the third line, `--survey` on the
//! survey of the fourth. Run under
//! `valgrind --tool=callgrind` for `N = 0` and `N = 10000`, the difference
//! of the instruction counts over 10 000 is the count per step
//! (docs/performance.md).

use std::hint::black_box;
use std::time::Instant;

use auv_core::{Current, Reference, Scenario, Simulation, Trajectory, Waypoints};

/// Length of the timed run, s.
const DURATION: f64 = 500.0;

/// Timed repetitions of each measurement; the best is printed.
const RUNS: usize = 15;

/// The default circle, in the current of the third line if `current`.
fn circle(current: bool) -> Scenario {
    let mut s = Scenario::circle();
    if current {
        s.current = Current::new(0.2, core::f64::consts::FRAC_PI_4);
    }
    s
}

/// Wall time per RK4 step of the 500 s run of `scenario` without outputs,
/// best of [`RUNS`], s.
fn step_time(scenario: Scenario) -> f64 {
    step_time_of(Simulation::new(scenario).expect("valid scenario"))
}

/// Wall time per RK4 step of the 500 s run of `fresh` without outputs,
/// best of [`RUNS`], s.
fn step_time_of(fresh: Simulation) -> f64 {
    let steps = (DURATION / fresh.scenario().step).round() as u64;
    best_of(|| {
        let mut sim = black_box(fresh.clone());
        for _ in 0..steps {
            sim.step().expect("step");
        }
        black_box(sim.state());
    }) / steps as f64
}

/// Wall time per sample of `reference` at the stage times of the 500 s
/// run (every half step), best of [`RUNS`], s.
fn sample_time(reference: &impl Reference) -> f64 {
    sample_time_in(reference, 0.0, DURATION)
}

/// Wall time per sample of `reference` at 100 000 equally spaced times
/// from `t0` to `t1` (s), best of [`RUNS`], s.
fn sample_time_in(reference: &impl Reference, t0: f64, t1: f64) -> f64 {
    let samples = 100_000u64;
    let dt = (t1 - t0) / samples as f64;
    best_of(|| {
        for i in 0..samples {
            black_box(black_box(reference).sample(black_box(t0 + i as f64 * dt)));
        }
    }) / samples as f64
}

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
        let third = args.get(2).map(String::as_str);
        let current = third == Some("--current");
        let mut sim = if third == Some("--survey") {
            Simulation::with_waypoints(circle(false), Waypoints::survey())
        } else {
            Simulation::new(circle(current))
        }
        .expect("valid scenario");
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
    let scenario = circle(false);
    let steps = (DURATION / scenario.step).round() as u64;
    let stepping = step_time(scenario);
    let run = best_of(|| {
        let mut sim = Simulation::new(black_box(scenario)).expect("valid scenario");
        sim.run_until(DURATION, |o| {
            black_box(o);
        })
        .expect("run");
    });
    println!("step_ns={:.1} run_ms={:.3}", stepping * 1e9, run * 1e3);
    println!(
        "steps_per_second={:.6e} real_time_factor={:.6e}",
        steps as f64 / run,
        DURATION / run
    );
    let in_current = step_time(circle(true));
    println!(
        "current_step_ns={:.1} current_ratio={:.3}",
        in_current * 1e9,
        in_current / stepping
    );
    let survey = Simulation::with_waypoints(circle(false), Waypoints::survey()).expect("valid");
    let on_survey = step_time_of(survey);
    println!(
        "survey_step_ns={:.1} survey_ratio={:.3}",
        on_survey * 1e9,
        on_survey / stepping
    );
    let mission = Waypoints::survey();
    let (turn_start, turn_end) = mission.turn_times(1).expect("the survey turns");
    println!(
        "sample_ns circle={:.1} survey={:.1} survey_turn={:.1}",
        sample_time(&Trajectory::CIRCLE) * 1e9,
        sample_time(&mission) * 1e9,
        sample_time_in(&mission, turn_start, turn_end) * 1e9
    );
}

//! Cost of one closed-loop RK4 step (without and with the outputs read
//! after it) and of the 500 s circle scenario at the default 0.01 s step,
//! as steps per second and real-time factor. `examples/core_rate.rs` prints
//! the same two costs on one line; docs/performance.md explains them.
//!
//! `cargo bench -p auv-core --bench closed_loop`

use std::hint::black_box;
use std::time::Instant;

use auv_core::{Scenario, Simulation};

/// Length of the benchmarked run, s.
const DURATION: f64 = 500.0;
use criterion::{criterion_group, Criterion, Throughput};

fn one_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("closed_loop");
    group.throughput(Throughput::Elements(1));
    // A state on the circle, after the transient.
    let mut sim = Simulation::new(Scenario::circle()).expect("valid scenario");
    for _ in 0..10_000 {
        sim.step().expect("step");
    }
    group.bench_function("rk4_step", |b| {
        b.iter_batched_ref(
            || sim.clone(),
            |s| s.step().expect("step"),
            criterion::BatchSize::SmallInput,
        )
    });
    // The outputs after a step come from the evaluation the step kept.
    group.bench_function("rk4_step_and_outputs", |b| {
        b.iter_batched_ref(
            || sim.clone(),
            |s| {
                s.step().expect("step");
                s.outputs().expect("outputs")
            },
            criterion::BatchSize::SmallInput,
        )
    });
    let scenario = Scenario::circle();
    let steps = (DURATION / scenario.step).round() as u64;
    group.throughput(Throughput::Elements(steps));
    group.sample_size(10);
    group.bench_function("circle_500s", |b| {
        b.iter(|| {
            let mut sim = Simulation::new(black_box(scenario)).expect("valid scenario");
            sim.run_until(DURATION, |o| {
                black_box(o);
            })
            .expect("run");
            sim.time()
        })
    });
    group.finish();
}

/// Real-time factor of the 500 s circle (simulated seconds per wall-clock
/// second), best of five runs.
fn real_time_factor() {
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
        "circle 500 s at h = {} s: {:.3} ms wall, {:.3e} steps/s, real-time factor {:.0}",
        scenario.step,
        best * 1e3,
        steps / best,
        DURATION / best
    );
}

criterion_group!(benches, one_step);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    real_time_factor();
}

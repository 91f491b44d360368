//! Closed-loop simulation: plant + controller + thrusters + reference,
//! integrated with fixed-step RK4 over the [`State`] (the plant's, the
//! law's `delta`, the disturbance observer's and its extension's).
//!
//! `state.rs` holds the [`State`] and its names, `scenario.rs` what a run
//! is made of, `simulation.rs` the [`Simulation`] and how it is built,
//! `closed_loop.rs` the closed loop at one state, `evaluation.rs` what of
//! it is kept, `settings.rs` what changes a running simulation from
//! outside, `stepping.rs` how it advances in time, `outputs.rs` what it
//! reports, `metrics.rs` the summary of a run.

mod closed_loop;
mod evaluation;
mod metrics;
mod outputs;
mod scenario;
mod settings;
mod simulation;
mod state;
mod stepping;

pub use crate::error::SimError;
pub use metrics::{run_metrics, RunMetrics, Sampling, StopReason, POS_LIMIT};
pub use outputs::Outputs;
pub use scenario::{ControlMode, Scenario, MAX_STEP, MIN_STEP, PAPER_DISTURBANCE};
pub use settings::Snapshot;
pub use simulation::Simulation;
pub use state::{State, STATE_LEN, STATE_NAMES};
pub use stepping::MAX_STEPS;

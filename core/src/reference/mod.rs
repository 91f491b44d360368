//! Reference trajectories `p(s) = (x_d(s), y_d(s))` with the path parameter
//! equal to time (`s = t`), and the path quantities the controller needs
//! (eqs. 8 and 14).
//!
//! One file per thing, each naming only those below it: `sample.rs` (the
//! [`PathSample`] and the [`Reference`] trait) and `frame.rs` (the
//! [`PathFrame`] of eqs. 8 and 14) at the bottom; `taylor.rs` (the
//! external reference's quartic [`Taylor`] segment); `waypoints/` (the
//! missions); `trajectory.rs` (the paper's [`Trajectory`] and its
//! [`Shape`]); `presets.rs` (the named trajectories, [`PRESETS`], and the
//! numbering of the FMUs' `scenario`); `params.rs` (the trajectory's
//! parameters as the FMUs set them, [`TrajectoryParam`]).

pub mod frame;
pub mod params;
pub mod presets;
pub mod sample;
pub mod taylor;
pub mod trajectory;
pub mod waypoints;

#[cfg(test)]
mod tests;

pub use frame::PathFrame;
pub use params::TrajectoryParam;
pub use presets::{Preset, PRESETS};
pub use sample::{PathSample, Reference};
pub use taylor::Taylor;
pub use trajectory::{Shape, Trajectory};

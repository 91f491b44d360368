#![doc = include_str!("../README.md")]
#![cfg_attr(not(feature = "std"), no_std)]

pub mod condition;
pub mod controller;
pub mod current;
pub mod error;
pub mod fmt;
pub mod guidance;
pub mod integrator;
mod math;
pub mod nav;
pub mod observer;
pub mod params;
pub mod plant;
pub mod reference;
mod reference_params;
pub mod shaft;
pub mod sim;
pub mod thruster;
pub mod waypoints;

pub use controller::{ControlTerms, Controller, Gains};
pub use current::Current;
pub use error::{ControlError, Margin, ParamError, ParamSpec, SimError};
pub use observer::ObserverGains;
pub use params::{Coefficients, VehicleParams};
pub use plant::Plant;
pub use reference::{PathFrame, PathSample, Preset, Reference, Shape, Taylor, Trajectory, PRESETS};
pub use reference_params::TrajectoryParam;
pub use sim::{ControlMode, Outputs, Scenario, Simulation, Snapshot};
pub use thruster::Thrusters;
pub use waypoints::Waypoints;

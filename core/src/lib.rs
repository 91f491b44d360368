#![doc = include_str!("../README.md")]
#![cfg_attr(not(feature = "std"), no_std)]
#![forbid(unsafe_code)]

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
pub mod shaft;
pub mod sim;
pub mod thruster;

pub use controller::{ControlTerms, Controller, Gains};
pub use current::Current;
pub use error::{ControlError, Margin, ParamError, ParamSpec, SimError};
pub use observer::ObserverGains;
pub use params::{Coefficients, VehicleParams};
pub use plant::Plant;
pub use reference::frame::PathFrame;
pub use reference::params::TrajectoryParam;
pub use reference::presets::{Preset, PRESETS};
pub use reference::sample::{PathSample, Reference};
pub use reference::taylor::Taylor;
pub use reference::trajectory::{Shape, Trajectory};
/// The waypoint missions, at their old path (`auv_core::waypoints`).
pub use reference::waypoints;
pub use reference::waypoints::mission::Waypoints;
pub use sim::{ControlMode, Outputs, Scenario, Simulation, Snapshot};
pub use thruster::Thrusters;

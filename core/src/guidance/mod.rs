//! Path following by line of sight: the vehicle keeps to the straight
//! lines between waypoints, at any time, instead of being at a given point
//! at a given time as the tracking laws of [`crate::controller`] ask.
//!
//! Three stages, run in order by [`follow`]:
//!
//! - [`leg`]: the active leg and the vehicle's along- and cross-track
//!   errors to it, and the switch to the next leg;
//! - [`los`]: the heading reference of adaptive LOS (ALOS, Fossen 2023) or
//!   integral LOS (ILOS, Børhaug et al. 2008), which cancel the crab angle a
//!   current or a sway disturbance causes, and the second-order reference
//!   filter that smooths the reference's steps at leg switches;
//! - [`autopilot`]: surge-speed and heading control by computed torque on
//!   eq. (2), for JUBILEE's two thrusters through the existing allocation.
//!
//! docs/path-following.md explains the choices and their gains.

pub mod autopilot;
pub mod follow;
pub mod leg;
pub mod los;

//! Navigation: what the vehicle measures of itself and what it makes of
//! it. [`sensors`] simulates a DVL, a compass, a gyro with a drifting bias
//! and late USBL fixes from one seeded [`noise`] source; [`ekf`] is the
//! extended Kalman filter that dead-reckons on them and corrects with the
//! fixes. docs/navigation.md gives the models and their figures.

pub mod ekf;
pub mod noise;
pub mod sensors;

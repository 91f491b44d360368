#![doc = include_str!("../README.md")]

pub mod fmi2;
pub mod fmi3;

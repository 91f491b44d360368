#![doc = include_str!("../README.md")]

pub mod base;
pub mod fmi2;
pub mod fmi3;

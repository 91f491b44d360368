//! A saved FMU state of the AUV model.

use auv_core::Snapshot;

use super::values::Values;
use crate::table::vr;

/// Words of a [`VarSet`]: one bit for each of the [`vr::COUNT`] variables.
pub const VAR_WORDS: usize = vr::COUNT.div_ceil(64);

/// A set of variables, one bit per value reference (`vr` in word `vr /
/// 64`, bit `vr % 64`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct VarSet(pub [u64; VAR_WORDS]);

impl VarSet {
    /// The empty set.
    pub const EMPTY: Self = Self([0; VAR_WORDS]);

    /// The set with `vr` added.
    pub const fn with(mut self, vr: u32) -> Self {
        self.0[vr as usize / 64] |= 1 << (vr % 64);
        self
    }

    /// Adds `vr`.
    pub fn insert(&mut self, vr: u32) {
        *self = self.with(vr);
    }

    /// Whether `vr` is in the set.
    pub const fn contains(&self, vr: u32) -> bool {
        (vr as usize) < vr::COUNT && self.0[vr as usize / 64] & (1 << (vr % 64)) != 0
    }

    /// The first value reference in the set and not in `other`, if any.
    pub fn first_not_in(&self, other: &Self) -> Option<u32> {
        (0..(VAR_WORDS * 64) as u32)
            .find(|&v| self.0[v as usize / 64] & (1 << (v % 64)) != 0 && !other.contains(v))
    }
}

/// Everything `fmi2GetFMUstate` saves of the model. Outputs are not saved:
/// they are a function of the rest and are recomputed when read.
#[derive(Clone, Debug, PartialEq)]
pub struct AuvState {
    /// Every value (outputs as last computed; they are not serialized).
    pub values: Values,
    /// Communication time, s.
    pub time: f64,
    /// `startTime` of the experiment, s.
    pub start_time: f64,
    /// `stopTime`, if defined, s.
    pub stop_time: Option<f64>,
    /// The simulation's clock and state, once initialized.
    pub sim: Option<Snapshot>,
    /// The path parameter (s) at which the external reference's segment
    /// was given (its inputs are in `values`); 0 without one.
    pub reference_start: f64,
    /// Whether a thruster was at its limit.
    pub saturated: bool,
    /// The variables the host set before initialization ended.
    pub set_by_host: VarSet,
}

//! The external reference's segment: a reference given from outside at
//! one instant, extended in time by its quartic [`Taylor`] polynomial
//! (docs/external-reference.md).

use crate::error::ParamError;

use super::sample::{PathSample, Reference};

/// A reference given from outside at one instant, extended in time by
/// its quartic Taylor polynomial (docs/external-reference.md): at
/// `s = t0 + tau`, `p = p0 + v0 tau + a0 tau²/2 + j0 tau³/6 + s0 tau⁴/24`,
/// whose derivatives are `v0 + a0 tau + j0 tau²/2 + s0 tau³/6`,
/// `a0 + j0 tau + s0 tau²/2`, `j0 + s0 tau` and the constant snap `s0`.
/// It assumes that `at` and `snap` hold the reference and its first four
/// derivatives at `t0`, consistent with each other; the extension is
/// exact for a quartic and leaves `O(tau⁵)` otherwise. With `snap` zero
/// it is the cubic Taylor polynomial, computed as it always was, bit for
/// bit.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Taylor {
    /// Path parameter (= time) at which `at` was given, s.
    pub t0: f64,
    /// The reference and its first three derivatives at `t0`.
    pub at: PathSample,
    /// The fourth derivative at `t0`, `[x, y]`, m/s⁴ (held over the
    /// segment).
    pub snap: [f64; 2],
}

impl Taylor {
    /// The cubic segment of `at` given at `t0` (s): snap zero.
    pub const fn new(t0: f64, at: PathSample) -> Self {
        Self {
            t0,
            at,
            snap: [0.0; 2],
        }
    }

    /// The same segment with the fourth derivative `snap` `[x, y]`
    /// (m/s⁴) at `t0`: the quartic.
    pub const fn with_snap(self, snap: [f64; 2]) -> Self {
        Self { snap, ..self }
    }

    /// The quartic segment of `reference` at `t0` (s): its sample and its
    /// snap there.
    pub fn of(reference: &impl Reference, t0: f64) -> Self {
        Self::new(t0, reference.sample(t0)).with_snap(reference.snap(t0))
    }

    /// Refuses a number that is not finite, under its public name
    /// ([`PathSample::FIELDS`], [`PathSample::SNAP_FIELDS`], or `time` for
    /// `t0`).
    pub fn validate(&self) -> Result<(), ParamError> {
        if !self.t0.is_finite() {
            return Err(ParamError::new("time", self.t0, "must be a finite number"));
        }
        let fields = PathSample::FIELDS.iter().chain(&PathSample::SNAP_FIELDS);
        for (f, v) in fields.zip(self.at.to_array().into_iter().chain(self.snap)) {
            if !v.is_finite() {
                return Err(ParamError::new(f.name, v, "must be a finite number"));
            }
        }
        Ok(())
    }
}

impl Reference for Taylor {
    fn sample(&self, s: f64) -> PathSample {
        let tau = s - self.t0;
        let PathSample { p, d1, d2, d3 } = self.at;
        let (h2, h3) = (0.5 * tau * tau, tau * tau * tau / 6.0);
        if self.snap == [0.0; 2] {
            // The cubic, as it always was: a host that sends no snap gets
            // the same bits (a term 0 tau⁴ could turn a -0 into a +0).
            return PathSample {
                p: core::array::from_fn(|i| p[i] + d1[i] * tau + d2[i] * h2 + d3[i] * h3),
                d1: core::array::from_fn(|i| d1[i] + d2[i] * tau + d3[i] * h2),
                d2: core::array::from_fn(|i| d2[i] + d3[i] * tau),
                d3,
            };
        }
        let (s0, h4) = (self.snap, tau * tau * tau * tau / 24.0);
        PathSample {
            p: core::array::from_fn(|i| p[i] + d1[i] * tau + d2[i] * h2 + d3[i] * h3 + s0[i] * h4),
            d1: core::array::from_fn(|i| d1[i] + d2[i] * tau + d3[i] * h2 + s0[i] * h3),
            d2: core::array::from_fn(|i| d2[i] + d3[i] * tau + s0[i] * h2),
            d3: core::array::from_fn(|i| d3[i] + s0[i] * tau),
        }
    }

    fn snap(&self, _s: f64) -> [f64; 2] {
        self.snap
    }
}

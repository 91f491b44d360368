//! What several of the core's integration tests share.

/// A small deterministic generator (xorshift) of uniform numbers, so that
/// the checks cover many cases, the same on every run, without a
/// dependency.
pub struct Rng(pub u64);

impl Rng {
    /// A number in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

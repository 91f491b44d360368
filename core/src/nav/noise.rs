//! The sensors' noise: a seeded generator and its normal draws, the same
//! bit for bit natively, in wasm and in the FMU.
//!
//! The generator is xoshiro256++ (`rand_xoshiro`); a normal draw is the
//! Box-Muller transform of two uniform draws, with `libm`'s `log` and
//! `sincos` and the correctly rounded square root of `math.rs`, so its
//! arithmetic is IEEE 754 and the same on every target.

use rand_xoshiro::rand_core::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::math;

/// A seeded source of uniform and standard normal draws.
#[derive(Clone, Debug, PartialEq)]
pub struct Noise {
    rng: Xoshiro256PlusPlus,
    /// The second value of the last Box-Muller pair, not used yet.
    spare: Option<f64>,
}

/// A [`Noise`]'s whole state, to save and restore it (e.g. in an FMU
/// state): the generator's 32 bytes and the pending normal draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NoiseState {
    /// The generator's state, little-endian.
    pub generator: [u8; 32],
    /// The pending second value of a Box-Muller pair.
    pub spare: Option<f64>,
}

impl Noise {
    /// A generator from a seed (SplitMix64-expanded, as `rand_core`'s
    /// `seed_from_u64`).
    pub fn new(seed: u64) -> Self {
        Self {
            rng: Xoshiro256PlusPlus::seed_from_u64(seed),
            spare: None,
        }
    }

    /// A uniform draw in `(0, 1)`: 53 random bits, never 0 or 1.
    pub fn uniform(&mut self) -> f64 {
        let bits = self.rng.next_u64() >> 11;
        (bits as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
    }

    /// A standard normal draw (mean 0, standard deviation 1).
    pub fn normal(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        let (u1, u2) = (self.uniform(), self.uniform());
        let radius = math::sqrt(-2.0 * libm::log(u1));
        let (s, c) = libm::sincos(2.0 * core::f64::consts::PI * u2);
        self.spare = Some(radius * s);
        radius * c
    }

    /// The state to restore with [`Noise::restore`].
    pub fn save(&self) -> NoiseState {
        NoiseState {
            generator: self.rng.state(),
            spare: self.spare,
        }
    }

    /// The generator as it was when `state` was saved.
    pub fn restore(state: &NoiseState) -> Self {
        Self {
            rng: Xoshiro256PlusPlus::from_seed(state.generator),
            spare: state.spare,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_draws_have_unit_variance_and_no_mean() {
        let mut n = Noise::new(7);
        let count = 200_000;
        let (mut sum, mut sq, mut fourth) = (0.0, 0.0, 0.0);
        for _ in 0..count {
            let z = n.normal();
            sum += z;
            sq += z * z;
            fourth += z * z * z * z;
        }
        let c = count as f64;
        let mean = sum / c;
        let var = sq / c - mean * mean;
        // Standard errors: 1/sqrt(c) = 2.2e-3 for the mean, sqrt(2/c) =
        // 3.2e-3 for the variance; bounds at 4 of them.
        assert!(mean.abs() < 9e-3, "mean {mean}");
        assert!((var - 1.0).abs() < 1.3e-2, "variance {var}");
        assert!((fourth / c - 3.0).abs() < 0.1, "kurtosis {}", fourth / c);
    }

    #[test]
    fn a_restored_generator_repeats_itself() {
        let mut n = Noise::new(42);
        n.normal(); // leaves a spare
        let saved = n.save();
        let a: Vec<f64> = (0..5).map(|_| n.normal()).collect();
        let mut m = Noise::restore(&saved);
        let b: Vec<f64> = (0..5).map(|_| m.normal()).collect();
        assert_eq!(a, b);
        assert_ne!(Noise::new(1).uniform(), Noise::new(2).uniform());
    }

    #[test]
    fn uniform_draws_stay_inside_the_open_interval() {
        let mut n = Noise::new(0);
        for _ in 0..10_000 {
            let u = n.uniform();
            assert!(u > 0.0 && u < 1.0);
        }
    }
}

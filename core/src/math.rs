//! The exactly rounded operations of the closed loop, at the speed of the
//! target's instructions.
//!
//! IEEE 754 defines `sqrt` to one correctly rounded result for every
//! non-negative input (negative inputs give NaN), so any correct
//! implementation gives the same bits. The `libm` crate uses the processor's
//! instruction for it on x86-64 (SSE2) and aarch64, but on wasm32 it falls
//! back to its portable software routine (unless built with a nightly-only
//! feature), which costs tens of nanoseconds a call where the `f64.sqrt`
//! instruction costs one. With the `std` feature, [`sqrt`] is the standard
//! library's, which is the instruction on every target; without it,
//! `libm`'s. Either way native and wasm builds stay bit-identical: the
//! tests below pin the results against `libm` on the build's target, and
//! `web/tests/wasm_native.test.mjs` compares whole wasm and native runs
//! bit for bit.
//!
//! The transcendental functions (`sin`, `cos`, `atan2`, ...) are not
//! exactly rounded and stay `libm`'s everywhere: the same code on every
//! target is what keeps those identical.

/// Square root, correctly rounded.
#[inline]
pub fn sqrt(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.sqrt()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::sqrt(x)
    }
}

/// The largest integer not greater than `x`, exactly `libm::floor(x)`,
/// without a call for `|x| < 2^52`, where truncation to an integer is exact
/// (x86-64 has no floor instruction before SSE4.1, and `libm` runs its
/// software routine on wasm32).
#[inline]
pub fn floor(x: f64) -> f64 {
    if x == 0.0 {
        x // keeps the sign of zero
    } else if libm::fabs(x) < 4_503_599_627_370_496.0 {
        let i = x as i64 as f64;
        if i > x {
            i - 1.0
        } else {
            i
        }
    } else {
        libm::floor(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CASES: [f64; 22] = [
        0.0,
        -0.0,
        0.5,
        -0.5,
        1.0,
        -1.0,
        2.0,
        2.999,
        -2.999,
        1e15 + 0.5,
        -1e15 - 0.5,
        4.5e15,
        -4.5e15,
        1e300,
        -1e300,
        f64::INFINITY,
        -f64::INFINITY,
        5e-324,
        -5e-324,
        f64::MAX,
        f64::MIN_POSITIVE,
        1.0 + f64::EPSILON,
    ];

    #[test]
    fn floor_is_libm_floor() {
        for x in CASES {
            assert_eq!(floor(x).to_bits(), libm::floor(x).to_bits(), "{x}");
        }
        assert!(floor(f64::NAN).is_nan());
    }

    #[test]
    fn sqrt_is_libm_sqrt() {
        for x in CASES {
            if x >= 0.0 {
                assert_eq!(sqrt(x).to_bits(), libm::sqrt(x).to_bits(), "{x}");
            } else {
                // -0.0 is >= 0.0; below zero only NaN is defined, not its bits.
                assert!(sqrt(x).is_nan() && libm::sqrt(x).is_nan(), "{x}");
            }
        }
        assert!(sqrt(f64::NAN).is_nan());
    }
}

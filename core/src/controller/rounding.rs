//! The sizes of rounding at which eq. (6)'s guard takes the straight
//! start's 0/0: of `delta` and of the numerator. A leaf, so that the
//! error messages can quote them.

/// Largest `|delta|` (rad) taken, where the denominator of eq. (6) is
/// below [`DELTA_DEN_MIN`](super::DELTA_DEN_MIN), as the straight start's
/// `delta = 0` (a variable-step solver's corrector leaves about 1e-24 rad
/// where the exact solution has 0). A larger `delta` there stops the law
/// whatever the numerator: (6) is then 0/0 away from its equilibrium (a
/// reference that came to rest on a curve), or a real rate over nothing.
pub const STRAIGHT_DELTA: f64 = 1e-12;

/// Largest numerator of eq. (6) in magnitude, m/s² (times rad), taken as
/// the 0 of a straight reference where the denominator is below
/// [`DELTA_DEN_MIN`](super::DELTA_DEN_MIN): there (6) is 0/0 and `delta`
/// keeps its value. What is singular is the numerator over a vanishing
/// denominator, so the test is on the numerator's size, not on whether the
/// reference's `rbar_d` is exactly 0. A straight reference at any angle
/// leaves about 1e-19 (the `rbar_d` of -2e-17 rad/s that rounding gave a
/// leg at 5.7 deg, times `gamma`); a variable-step solver's `delta` of
/// 1e-24 rad, about 1e-26; a real curve at the speed where the denominator
/// vanishes (0.023 m/s), the smallest radius of 1000 m, about 1e-6. Above
/// it the law stops with the denominator's margin (docs/paper-notes.md
/// section 2).
pub const DELTA_NUM_ROUNDING: f64 = 1e-12;

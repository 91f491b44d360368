//! The path quantities the law reads, [`PathFrame`]: heading, speed, yaw
//! rate and their derivatives from a [`PathSample`] (eqs. 8 and 14), with
//! their limits at a point of rest.

use crate::math;

use super::sample::PathSample;

/// Path quantities derived from a [`PathSample`]: eqs. (8) and (14).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct PathFrame {
    /// `(x_d, y_d)`, m.
    pub p: [f64; 2],
    /// Path heading `psi_d = atan2(y_d', x_d')` (eq. 14), rad.
    pub psi_d: f64,
    /// Unit tangent `(cos psi_d, sin psi_d)` of the path, `p'/|p'|`.
    pub tangent: [f64; 2],
    /// Reference speed `U = ubar_d = |p'|` (eq. 8), m/s.
    pub speed: f64,
    /// `dU/ds`, m/s².
    pub speed_dot: f64,
    /// `d²U/ds²`, m/s³.
    pub speed_ddot: f64,
    /// Reference yaw rate `rbar_d = (x_d' y_d'' - x_d'' y_d') / U²` (eq. 8),
    /// rad/s.
    pub rbar: f64,
    /// `d rbar_d / ds`, rad/s².
    pub rbar_dot: f64,
}

fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// Relative size, against `|a| |b|`, below which [`cross_exact_zero`] takes
/// a cross product for that of parallel vectors: `4 eps`. Two vectors
/// along one direction `d`, `a = v d` and `b = w d` with every component
/// rounded once, have a computed cross product of at most about
/// `3.5 u |a| |b|` (u = eps/2, the unit roundoff) where the exact one is 0;
/// the bound is twice that. A curved path reaches it only at a curvature
/// below `4 eps |p''| / U²` (2e-14 1/m at the paper's 0.02 m/s² start,
/// 0.02 m/s), a radius of 5e13 m.
const PARALLEL: f64 = 4.0 * f64::EPSILON;

/// The cross product `a × b`, exactly 0 when it is of the size that
/// rounding leaves for parallel vectors ([`PARALLEL`]): a straight piece
/// at any angle (a leg of a mission starting from rest, a straight line
/// sent as an external reference) then has a yaw rate of exactly 0, as
/// along an axis, and eq. (6) leaves `delta` at 0 there.
fn cross_exact_zero(a: [f64; 2], b: [f64; 2]) -> f64 {
    let c = cross(a, b);
    if c * c <= PARALLEL * PARALLEL * dot(a, a) * dot(b, b) {
        0.0
    } else {
        c
    }
}

fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

impl PathFrame {
    /// Heading, speed, yaw rate and their derivatives from the derivatives
    /// of the path.
    ///
    /// At a point of rest (`p' = 0`, as at the start of every paper
    /// trajectory) the formulas of (8) are 0/0; their limits along the path
    /// are used instead. With `p' ≈ p'' s + p''' s²/2` near the rest point:
    /// the heading of `p''`, `U' = |p''|`, `U'' = p''·p'''/|p''|`,
    /// `rbar = (p'' × p''')/(2 |p''|²)`, and `rbar' = 0` (the last would need
    /// the fourth derivative; it is exact for the straight start of the
    /// paper's trajectories).
    pub fn from_sample(sample: &PathSample) -> Self {
        let PathSample { p, d1, d2, d3 } = *sample;
        let u2 = dot(d1, d1);
        if u2 > 0.0 {
            let speed = math::sqrt(u2);
            let (inv_speed, inv_u2) = (1.0 / speed, 1.0 / u2);
            let speed_dot = dot(d1, d2) * inv_speed;
            let speed_ddot = (dot(d2, d2) + dot(d1, d3) - speed_dot * speed_dot) * inv_speed;
            let rbar = cross_exact_zero(d1, d2) * inv_u2;
            let rbar_dot = cross_exact_zero(d1, d3) * inv_u2 - 2.0 * rbar * speed_dot * inv_speed;
            Self {
                p,
                psi_d: libm::atan2(d1[1], d1[0]),
                tangent: [d1[0] * inv_speed, d1[1] * inv_speed],
                speed,
                speed_dot,
                speed_ddot,
                rbar,
                rbar_dot,
            }
        } else {
            let a2 = dot(d2, d2);
            let a = math::sqrt(a2);
            let psi_d = libm::atan2(d2[1], d2[0]);
            let (speed_ddot, rbar, tangent) = if a2 > 0.0 {
                (
                    dot(d2, d3) / a,
                    cross_exact_zero(d2, d3) / (2.0 * a2),
                    [d2[0] / a, d2[1] / a],
                )
            } else {
                (0.0, 0.0, [libm::cos(psi_d), libm::sin(psi_d)])
            };
            Self {
                p,
                psi_d,
                tangent,
                speed: 0.0,
                speed_dot: a,
                speed_ddot,
                rbar,
                rbar_dot: 0.0,
            }
        }
    }
}

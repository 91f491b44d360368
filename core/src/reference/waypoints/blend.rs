//! The corner blend: a polynomial of degree 7 in time per axis
//! (docs/waypoints.md, "The corners").
//!
//! With `tau = (t - t0) / T` in `[0, 1]`, the blend from `A = w - c d_in`
//! to `B = w + c d_out` is
//!
//! ```text
//! p(tau) = A + (B - A) h1(tau) + U T (d_in h2(tau) + d_out h3(tau))
//! h1 = 35 tau^4 - 84 tau^5 + 70 tau^6 - 20 tau^7
//! h2 = tau - 20 tau^4 + 45 tau^5 - 36 tau^6 + 10 tau^7
//! h3 = -15 tau^4 + 39 tau^5 - 34 tau^6 + 10 tau^7
//! ```
//!
//! the septic Hermite interpolant with velocities `U d_in`, `U d_out` and
//! zero acceleration and jerk at both ends: the 16 conditions that join
//! the straight legs in C3. With `T = k c / U`, `k = 1 + cos(theta/2)`,
//! the curve is `c` times one shape that depends on the turn angle `theta`
//! only, so its largest curvature is `kappa1(theta) / c`, its speeds
//! `U` times fixed ratios, and the cut-back `c = R kappa1(theta)` gives
//! largest curvature exactly `1/R`.

use crate::math;

/// Monomial coefficients of `h1` (degrees 4 to 7).
const H1: [f64; 4] = [35.0, -84.0, 70.0, -20.0];
/// Monomial coefficients of `h2` (degrees 4 to 7; plus `tau`).
const H2: [f64; 4] = [-20.0, 45.0, -36.0, 10.0];
/// Monomial coefficients of `h3` (degrees 4 to 7).
const H3: [f64; 4] = [-15.0, 39.0, -34.0, 10.0];

/// Samples of the dense check of one blend shape at construction.
const SAMPLES: usize = 1024;

/// Ratio `U T / c` of a blend of turn angle `theta` (rad): `1 + cos(theta/2)`,
/// 2 (the time the corner takes straight through) for a vanishing turn,
/// `1 + 1/sqrt(2)` at 90 deg. It keeps the blend's speed between 0.59 U and
/// 1.005 U for turns up to [`super::limits::MAX_TURN`] (0.97 U to 1.0003 U at
/// 90 deg).
pub fn time_ratio(theta: f64) -> f64 {
    1.0 + libm::cos(0.5 * theta)
}

/// A corner's polynomial: `p(tau) = a + c1 tau + tau^4 (c4 + c5 tau + c6
/// tau^2 + c7 tau^3)` per axis (`c2 = c3 = 0`: zero acceleration and jerk
/// at the start), m.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Septic {
    /// `[a, c1, c4, c5, c6, c7]` of x, then of y, m.
    pub c: [[f64; 6]; 2],
}

impl Septic {
    /// The blend from `a` (m) along the unit vector `d_in` to `b` (m) along
    /// `d_out`, with `vt = U T` (m): the speed (m/s) times the duration (s),
    /// the velocity's size in units of `tau`.
    pub fn new(a: [f64; 2], b: [f64; 2], d_in: [f64; 2], d_out: [f64; 2], vt: f64) -> Self {
        let axis = |i: usize| {
            let chord = b[i] - a[i];
            let (vi, vo) = (vt * d_in[i], vt * d_out[i]);
            let k = |j: usize| chord * H1[j] + vi * H2[j] + vo * H3[j];
            [a[i], vi, k(0), k(1), k(2), k(3)]
        };
        Self {
            c: [axis(0), axis(1)],
        }
    }

    /// Position and its first three derivatives with respect to `tau`, per
    /// axis: `[p, p', p'', p''']`, m.
    #[inline(always)]
    pub fn eval(&self, tau: f64) -> [[f64; 2]; 4] {
        let t2 = tau * tau;
        let t3 = t2 * tau;
        let axis = |[a, c1, c4, c5, c6, c7]: [f64; 6]| {
            let q0 = c4 + tau * (c5 + tau * (c6 + tau * c7));
            let q1 = 4.0 * c4 + tau * (5.0 * c5 + tau * (6.0 * c6 + tau * (7.0 * c7)));
            let q2 = 12.0 * c4 + tau * (20.0 * c5 + tau * (30.0 * c6 + tau * (42.0 * c7)));
            let q3 = 24.0 * c4 + tau * (60.0 * c5 + tau * (120.0 * c6 + tau * (210.0 * c7)));
            [a + tau * (c1 + t3 * q0), c1 + t3 * q1, t2 * q2, tau * q3]
        };
        let (x, y) = (axis(self.c[0]), axis(self.c[1]));
        [[x[0], y[0]], [x[1], y[1]], [x[2], y[2]], [x[3], y[3]]]
    }
}

/// A corner's polynomial ready for sampling in time: the coefficients of
/// the position and of its three time derivatives, the factors of
/// differentiation and the powers of `1/T` folded in, each as an `[x, y]`
/// pair so that both axes go through the same operations side by side (the
/// compiler evaluates them as one two-lane vector where it can).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Timed {
    /// `[a, c1, c4, c5, c6, c7]` (m), `[c1, 4 c4, 5 c5, 6 c6, 7 c7] / T`
    /// (m/s), `[12 c4, 20 c5, 30 c6, 42 c7] / T²` (m/s²),
    /// `[24 c4, 60 c5, 120 c6, 210 c7] / T³` (m/s³), each `[x, y]`.
    c: [[f64; 2]; 19],
}

impl Default for Timed {
    fn default() -> Self {
        Self { c: [[0.0; 2]; 19] }
    }
}

impl Septic {
    /// The polynomial in time for a blend lasting `1 / rate` s.
    pub fn timed(&self, rate: f64) -> Timed {
        let (w, w2) = (rate, rate * rate);
        let w3 = w2 * rate;
        let axis = |[a, c1, c4, c5, c6, c7]: [f64; 6]| {
            [
                a,
                c1,
                c4,
                c5,
                c6,
                c7,
                c1 * w,
                4.0 * c4 * w,
                5.0 * c5 * w,
                6.0 * c6 * w,
                7.0 * c7 * w,
                12.0 * c4 * w2,
                20.0 * c5 * w2,
                30.0 * c6 * w2,
                42.0 * c7 * w2,
                24.0 * c4 * w3,
                60.0 * c5 * w3,
                120.0 * c6 * w3,
                210.0 * c7 * w3,
            ]
        };
        let (x, y) = (axis(self.c[0]), axis(self.c[1]));
        Timed {
            c: core::array::from_fn(|j| [x[j], y[j]]),
        }
    }
}

/// `a + s b` lane by lane.
#[inline(always)]
fn mad(a: [f64; 2], s: f64, b: [f64; 2]) -> [f64; 2] {
    [a[0] + s * b[0], a[1] + s * b[1]]
}

/// `s a` lane by lane.
#[inline(always)]
fn scale(s: f64, a: [f64; 2]) -> [f64; 2] {
    [s * a[0], s * a[1]]
}

impl Timed {
    /// Position (m) and its first three time derivatives (m/s, m/s²,
    /// m/s³) at `tau` in `[0, 1]`.
    #[inline(always)]
    pub fn eval(&self, tau: f64) -> [[f64; 2]; 4] {
        let k = &self.c;
        let t2 = tau * tau;
        let t3 = t2 * tau;
        // Horner: (k[j] + tau (k[j+1] + tau (... + tau k[last]))).
        let horner = |from: usize, to: usize| {
            let mut acc = k[to];
            for j in (from..to).rev() {
                acc = mad(k[j], tau, acc);
            }
            acc
        };
        [
            mad(k[0], tau, mad(k[1], t3, horner(2, 5))),
            mad(k[6], t3, horner(7, 10)),
            scale(t2, horner(11, 14)),
            scale(tau, horner(15, 18)),
        ]
    }

    /// The fourth time derivative (m/s⁴) at `tau` in `[0, 1]` of a blend
    /// lasting `1 / rate` s: the derivative of the third's
    /// `k15 tau + k16 tau² + k17 tau³ + k18 tau⁴` (`[24 c4, 60 c5,
    /// 120 c6, 210 c7] / T³`), times `rate`, i.e. `(24 c4 + 120 c5 tau +
    /// 360 c6 tau² + 840 c7 tau³) / T⁴`. From the same coefficients, apart
    /// from [`Timed::eval`], which the law's every stage calls.
    pub fn snap(&self, tau: f64, rate: f64) -> [f64; 2] {
        let k = &self.c;
        let q = mad(
            k[15],
            tau,
            mad(
                scale(2.0, k[16]),
                tau,
                mad(scale(3.0, k[17]), tau, scale(4.0, k[18])),
            ),
        );
        scale(rate, q)
    }
}

/// What the dense check finds on the blend shape of one turn angle, for
/// `c = 1` and `U = 1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shape {
    /// Largest curvature, 1/m (the cut-back is `R` times it).
    pub kappa: f64,
    /// Smallest speed over the blend, as a share of `U`.
    pub min_speed: f64,
    /// Largest speed over the blend, as a share of `U`.
    pub max_speed: f64,
    /// Distance from the corner to the blend's middle, its closest point,
    /// as a share of `c`: `2 sin(theta/2) (1/2 - 11 k / 64)`.
    pub pass: f64,
}

/// The blend shape of turn angle `theta` (rad), checked at [`SAMPLES`] + 1
/// points and its curvature maximum refined by golden-section search
/// around the largest sample.
pub fn shape(theta: f64) -> Shape {
    let k = time_ratio(theta);
    let (s, c) = libm::sincos(theta);
    let poly = Septic::new([0.0, 0.0], [1.0 + c, s], [1.0, 0.0], [c, s], k);
    let curvature = |tau: f64| {
        let [_, d1, d2, _] = poly.eval(tau);
        let speed2 = d1[0] * d1[0] + d1[1] * d1[1];
        let cross = libm::fabs(d1[0] * d2[1] - d1[1] * d2[0]);
        (
            cross / (speed2 * math::sqrt(speed2)),
            math::sqrt(speed2) / k,
        )
    };
    let (mut best, mut at) = (0.0, 0.0);
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for j in 0..=SAMPLES {
        let tau = j as f64 / SAMPLES as f64;
        let (kappa, speed) = curvature(tau);
        if kappa > best {
            (best, at) = (kappa, tau);
        }
        lo = lo.min(speed);
        hi = hi.max(speed);
    }
    let step = 1.0 / SAMPLES as f64;
    let (mut a, mut b) = ((at - step).max(0.0), (at + step).min(1.0));
    let g = 0.5 * (math::sqrt(5.0) - 1.0);
    for _ in 0..60 {
        let (x1, x2) = (b - g * (b - a), a + g * (b - a));
        if curvature(x1).0 > curvature(x2).0 {
            b = x2;
        } else {
            a = x1;
        }
    }
    Shape {
        kappa: best.max(curvature(0.5 * (a + b)).0),
        min_speed: lo,
        max_speed: hi,
        pass: 2.0 * libm::sin(0.5 * theta) * (0.5 - 11.0 * k / 64.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 16 conditions: positions, velocities, zero acceleration and
    /// jerk at both ends.
    #[test]
    fn the_polynomial_meets_its_end_conditions() {
        let (a, b) = ([1.0, 2.0], [4.0, 7.0]);
        let (di, dout) = ([1.0, 0.0], [0.6, 0.8]);
        let p = Septic::new(a, b, di, dout, 3.0);
        let [p0, v0, a0, j0] = p.eval(0.0);
        let [p1, v1, a1, j1] = p.eval(1.0);
        for i in 0..2 {
            assert_eq!(p0[i], a[i]);
            assert!((p1[i] - b[i]).abs() < 1e-13);
            assert!((v0[i] - 3.0 * di[i]).abs() < 1e-13);
            assert!((v1[i] - 3.0 * dout[i]).abs() < 1e-12);
            assert_eq!((a0[i], j0[i]), (0.0, 0.0));
            assert!(a1[i].abs() < 1e-11 && j1[i].abs() < 1e-10, "{a1:?} {j1:?}");
        }
    }

    /// The polynomial in time is that in `tau` with its derivatives
    /// divided by `T`, `T²`, `T³`.
    #[test]
    fn the_timed_polynomial_is_the_scaled_one() {
        let p = Septic::new([1.0, 2.0], [4.0, 7.0], [1.0, 0.0], [0.6, 0.8], 3.0);
        let rate = 0.25;
        for tau in [0.0, 0.3, 0.77, 1.0] {
            let (a, b) = (p.eval(tau), p.timed(rate).eval(tau));
            for k in 0..4 {
                for i in 0..2 {
                    let scaled = a[k][i] * libm::pow(rate, k as f64);
                    assert!((scaled - b[k][i]).abs() < 1e-13, "{k} {tau}");
                }
            }
        }
    }

    /// The fourth derivative is the third's rate of change, and that of
    /// the polynomial in `tau` scaled by `1/T⁴`: `24 c4 + 120 c5 tau +
    /// 360 c6 tau² + 840 c7 tau³`.
    #[test]
    fn the_snap_is_the_derivative_of_the_jerk() {
        let p = Septic::new([1.0, 2.0], [4.0, 7.0], [1.0, 0.0], [0.6, 0.8], 3.0);
        let rate = 0.25;
        let timed = p.timed(rate);
        for tau in [0.0, 0.3, 0.77, 1.0] {
            let got = timed.snap(tau, rate);
            let h = 1e-6;
            let (a, b) = (timed.eval(tau - h)[3], timed.eval(tau + h)[3]);
            for i in 0..2 {
                let [_, _, c4, c5, c6, c7] = p.c[i];
                let exact = (24.0 * c4
                    + tau * (120.0 * c5 + tau * (360.0 * c6 + tau * 840.0 * c7)))
                    * libm::pow(rate, 4.0);
                assert!(
                    (got[i] - exact).abs() < 1e-12,
                    "{tau}: {} vs {exact}",
                    got[i]
                );
                let fd = (b[i] - a[i]) / (2.0 * h) * rate;
                assert!((got[i] - fd).abs() < 1e-8, "{tau}: {} vs {fd}", got[i]);
            }
        }
    }

    /// At 90 deg: the numbers docs/waypoints.md gives.
    #[test]
    fn the_right_angle_shape() {
        let s = shape(core::f64::consts::FRAC_PI_2);
        assert!((s.kappa - 1.642).abs() < 1e-3, "{}", s.kappa);
        assert!((s.pass - 0.2922).abs() < 1e-4, "{}", s.pass);
        assert!((s.max_speed - 1.000347).abs() < 1e-6, "{}", s.max_speed);
        assert!((s.min_speed - 0.972495).abs() < 1e-6, "{}", s.min_speed);
        // The middle is the closest point to the corner (1, 0).
        let p = Septic::new(
            [0.0; 2],
            [1.0, 1.0],
            [1.0, 0.0],
            [0.0, 1.0],
            time_ratio(core::f64::consts::FRAC_PI_2),
        );
        let closest = (0..=1000)
            .map(|j| {
                let q = p.eval(j as f64 / 1000.0)[0];
                libm::hypot(q[0] - 1.0, q[1])
            })
            .fold(f64::INFINITY, f64::min);
        assert!((closest - s.pass).abs() < 1e-6, "{closest}");
    }
}

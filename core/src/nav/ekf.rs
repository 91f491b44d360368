//! The navigation filter: an extended Kalman filter that dead-reckons on
//! the DVL and the gyro, corrects its heading with the compass, and its
//! position with the USBL fixes, which arrive late.
//!
//! State `x = [x, y, psi, u, v, b]`: earth position (m), heading (rad),
//! body velocity over ground (m/s) and the gyro's bias (rad/s). It
//! predicts at every gyro sample `omega` over the gyro period `h`:
//!
//! ```text
//! x+   = x + h (u cos psi - v sin psi)                                   (N1)
//! y+   = y + h (u sin psi + v cos psi)                                   (N2)
//! psi+ = psi + h (omega - b)                                             (N3)
//! u+ = u,  v+ = v  (random walk, acceleration density q_a)               (N4)
//! b+   = phi b,  phi = exp(-h / tau_b)  (the gyro's Gauss-Markov bias)   (N5)
//! ```
//!
//! and updates with the DVL's `(u, v)`, the compass's `psi` (innovation
//! wrapped to one turn) and a fix's `(x, y)`, each in Joseph form. A fix
//! describes an instant up to three fix periods back: the filter keeps its
//! recent history (state, covariance, and the measurements of each cycle),
//! applies the fix at the instant it describes and re-propagates to now.
//! The DVL measures over ground (bottom lock), so the current does not
//! enter the navigation; the compensated law's observer estimates it from
//! the filter's output.

use nalgebra::{Matrix2, Matrix6, SMatrix, SVector, Vector2, Vector6};

use crate::controller::wrap_angle;
use crate::error::ParamError;
use crate::nav::sensors::{Fix, Measurements, SensorSettings};

/// The filter's history, in gyro periods: a fix may describe an instant
/// at most `HISTORY - 1` periods back.
pub const HISTORY: usize = 256;

/// The filter's own settings: process noise and the starting uncertainty.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EkfSettings {
    /// Acceleration noise density of the velocity random walk (N4),
    /// m/s²/sqrt(Hz) (default 0.02).
    pub accel_density: f64,
    /// Standard deviation of the starting position per axis, m (default 2).
    pub start_position_sigma: f64,
    /// Standard deviation of the starting heading, rad (default 2 deg).
    pub start_heading_sigma: f64,
    /// Standard deviation of the starting velocity per axis, m/s (default
    /// 0.05).
    pub start_velocity_sigma: f64,
}

impl Default for EkfSettings {
    fn default() -> Self {
        Self {
            accel_density: 0.02,
            start_position_sigma: 2.0,
            start_heading_sigma: 2.0 * core::f64::consts::PI / 180.0,
            start_velocity_sigma: 0.05,
        }
    }
}

/// One cycle of the filter as it was after its measurement updates.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Entry {
    t: f64,
    x: Vector6<f64>,
    p: Matrix6<f64>,
    /// The gyro rate that predicts from this cycle to the next, rad/s.
    gyro: f64,
    dvl: Option<([f64; 2], f64)>,
    compass: Option<f64>,
}

/// The constants a prediction needs.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Model {
    h: f64,
    phi: f64,
    q_psi: f64,
    q_vel: f64,
    q_bias: f64,
    compass_var: f64,
}

/// The extended Kalman filter and its history.
#[derive(Clone, Debug, PartialEq)]
pub struct Ekf {
    model: Model,
    history: [Entry; HISTORY],
    /// Index of the newest entry.
    head: usize,
    /// Entries held.
    len: usize,
}

impl Ekf {
    /// A filter for the sensors `sensors` (their gyro period is its cycle),
    /// starting at time `t0` (s) from the estimate `x0` with the starting
    /// uncertainty of `settings`.
    pub fn new(
        settings: &EkfSettings,
        sensors: &SensorSettings,
        t0: f64,
        x0: Vector6<f64>,
    ) -> Result<Self, ParamError> {
        let h = 1.0 / sensors.heading.gyro_rate;
        let s = settings;
        let nonneg = "must be finite and >= 0";
        for (name, v) in [
            ("nav_accel_density", s.accel_density),
            ("nav_start_position_sigma", s.start_position_sigma),
            ("nav_start_heading_sigma", s.start_heading_sigma),
            ("nav_start_velocity_sigma", s.start_velocity_sigma),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ParamError::new(name, v, nonneg));
            }
        }
        let lat = sensors.usbl.latency;
        if !(lat.is_finite() && lat / h <= (HISTORY - 1) as f64) {
            return Err(ParamError::new(
                "usbl_latency",
                lat,
                "is longer than the navigation filter's history of 255 gyro periods",
            ));
        }
        let hs = &sensors.heading;
        let phi = libm::exp(-h / hs.gyro_bias_tau);
        let model = Model {
            h,
            phi,
            q_psi: h * hs.gyro_noise_density * hs.gyro_noise_density,
            q_vel: h * s.accel_density * s.accel_density,
            q_bias: hs.gyro_bias_sigma * hs.gyro_bias_sigma * (1.0 - phi * phi),
            compass_var: hs.compass_sigma * hs.compass_sigma,
        };
        let (sp, sh, sv, sb) = (
            s.start_position_sigma,
            s.start_heading_sigma,
            s.start_velocity_sigma,
            hs.gyro_bias_sigma,
        );
        let p0 = Matrix6::from_diagonal(&Vector6::new(
            sp * sp,
            sp * sp,
            sh * sh,
            sv * sv,
            sv * sv,
            sb * sb,
        ));
        let first = Entry {
            t: t0,
            x: x0,
            p: p0,
            gyro: 0.0,
            dvl: None,
            compass: None,
        };
        Ok(Self {
            model,
            history: [first; HISTORY],
            head: 0,
            len: 1,
        })
    }

    /// The estimate `[x, y, psi, u, v, b]` now.
    pub fn estimate(&self) -> &Vector6<f64> {
        &self.history[self.head].x
    }

    /// The covariance of the estimate now.
    pub fn covariance(&self) -> &Matrix6<f64> {
        &self.history[self.head].p
    }

    /// The time of the estimate, s.
    pub fn time(&self) -> f64 {
        self.history[self.head].t
    }

    /// One cycle at a gyro sample: the prediction from the last cycle to
    /// time `t` (s), the DVL's and the compass's updates at `t`, then, if
    /// a fix arrived, its update at the instant it describes and the
    /// re-propagation to `t`. `m.gyro` is this cycle's gyro sample.
    ///
    /// The first call after [`Ekf::new`] at the start time only applies its
    /// measurements and stores the gyro sample.
    pub fn cycle(&mut self, t: f64, m: &Measurements) {
        let prev = self.history[self.head];
        let mut e = if t > prev.t {
            let (x, p) = self.model.predict(&prev.x, &prev.p, prev.gyro);
            Entry {
                t,
                x,
                p,
                gyro: 0.0,
                dvl: None,
                compass: None,
            }
        } else {
            prev
        };
        e.gyro = m.gyro.unwrap_or(e.gyro);
        e.dvl = m.dvl;
        e.compass = m.compass;
        self.model.measure(&mut e);
        if t > prev.t {
            self.head = (self.head + 1) % HISTORY;
            self.len = (self.len + 1).min(HISTORY);
        }
        self.history[self.head] = e;
        if let Some(fix) = m.fix {
            self.apply_fix(&fix);
        }
    }

    /// Applies a fix at the cycle it describes and re-propagates to now; a
    /// fix older than the history, or from the future, is dropped.
    fn apply_fix(&mut self, fix: &Fix) {
        let h = self.model.h;
        let back = libm::round((self.time() - fix.time) / h);
        if !(back >= 0.0 && (back as usize) < self.len) {
            return;
        }
        let back = back as usize;
        let mut i = (self.head + HISTORY - back) % HISTORY;
        let e = &mut self.history[i];
        let z = Vector2::new(fix.position[0], fix.position[1]);
        let r = Matrix2::from_diagonal_element(fix.sigma * fix.sigma);
        let mut hm = SMatrix::<f64, 2, 6>::zeros();
        hm[(0, 0)] = 1.0;
        hm[(1, 1)] = 1.0;
        let innovation = z - hm * e.x;
        joseph(&mut e.x, &mut e.p, &hm, &r, &innovation);
        for _ in 0..back {
            let prev = self.history[i];
            i = (i + 1) % HISTORY;
            let (x, p) = self.model.predict(&prev.x, &prev.p, prev.gyro);
            let e = &mut self.history[i];
            e.x = x;
            e.p = p;
            self.model.measure(e);
        }
    }
}

impl Model {
    /// (N1)-(N5) and the covariance `F P F^T + Q`.
    fn predict(
        &self,
        x: &Vector6<f64>,
        p: &Matrix6<f64>,
        gyro: f64,
    ) -> (Vector6<f64>, Matrix6<f64>) {
        let h = self.h;
        let (s, c) = libm::sincos(x[2]);
        let (u, v) = (x[3], x[4]);
        let next = Vector6::new(
            x[0] + h * (u * c - v * s),
            x[1] + h * (u * s + v * c),
            x[2] + h * (gyro - x[5]),
            u,
            v,
            self.phi * x[5],
        );
        let mut f = Matrix6::identity();
        f[(0, 2)] = h * (-u * s - v * c);
        f[(0, 3)] = h * c;
        f[(0, 4)] = -h * s;
        f[(1, 2)] = h * (u * c - v * s);
        f[(1, 3)] = h * s;
        f[(1, 4)] = h * c;
        f[(2, 5)] = -h;
        f[(5, 5)] = self.phi;
        let mut pn = f * p * f.transpose();
        pn[(2, 2)] += self.q_psi;
        pn[(3, 3)] += self.q_vel;
        pn[(4, 4)] += self.q_vel;
        pn[(5, 5)] += self.q_bias;
        (next, pn)
    }

    /// The DVL's and the compass's updates of one cycle.
    fn measure(&self, e: &mut Entry) {
        if let Some((z, sigma)) = e.dvl {
            let mut hm = SMatrix::<f64, 2, 6>::zeros();
            hm[(0, 3)] = 1.0;
            hm[(1, 4)] = 1.0;
            let innovation = Vector2::new(z[0] - e.x[3], z[1] - e.x[4]);
            let r = Matrix2::from_diagonal_element(sigma * sigma);
            joseph(&mut e.x, &mut e.p, &hm, &r, &innovation);
        }
        if let Some(z) = e.compass {
            let mut hm = SMatrix::<f64, 1, 6>::zeros();
            hm[(0, 2)] = 1.0;
            let innovation = SVector::<f64, 1>::new(wrap_angle(z - e.x[2]));
            let r = SMatrix::<f64, 1, 1>::new(self.compass_var);
            joseph(&mut e.x, &mut e.p, &hm, &r, &innovation);
        }
    }
}

/// The Kalman update of `x`, `p` with measurement matrix `hm`, noise `r`
/// and innovation `y`, the covariance in Joseph form
/// `(I - K H) P (I - K H)^T + K R K^T`. A singular innovation covariance
/// (a zero-noise sensor on a state known exactly) leaves both unchanged.
fn joseph<const M: usize>(
    x: &mut Vector6<f64>,
    p: &mut Matrix6<f64>,
    hm: &SMatrix<f64, M, 6>,
    r: &SMatrix<f64, M, M>,
    y: &SVector<f64, M>,
) {
    let s = hm * *p * hm.transpose() + r;
    let Some(s_inv) = s.try_inverse() else {
        return;
    };
    let k = *p * hm.transpose() * s_inv;
    *x += k * y;
    let a = Matrix6::identity() - k * hm;
    *p = a * *p * a.transpose() + k * r * k.transpose();
}

#[cfg(test)]
mod tests;

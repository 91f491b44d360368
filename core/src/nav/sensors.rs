//! What the vehicle measures of itself: a Doppler velocity log (DVL), a
//! compass, a gyro with a drifting bias, and acoustic position fixes
//! (USBL) that arrive late.
//!
//! Every sensor samples on the simulation's step grid: its period is a
//! whole number of gyro periods, and the gyro's a whole number of steps.
//! All noise comes from one seeded [`Noise`], drawn in a fixed order, so a
//! seed gives the same measurements bit for bit on every target.

use crate::error::ParamError;
use crate::math;
use crate::nav::noise::{Noise, NoiseState};

/// The most bottom-lock outages a DVL setting holds.
pub const MAX_OUTAGES: usize = 4;

/// The most USBL fixes in flight at once (latency up to
/// [`MAX_LATENCY_PERIODS`] fix periods).
const IN_FLIGHT: usize = MAX_LATENCY_PERIODS as usize + 1;

/// The longest USBL latency, in fix periods.
pub const MAX_LATENCY_PERIODS: f64 = 3.0;

/// Doppler velocity log: body-frame velocity over ground `(u, v)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DvlSettings {
    /// Sample rate, Hz (default 5).
    pub rate: f64,
    /// Standard deviation per axis proportional to the speed, as a fraction
    /// of it (default 0.01: 1 %).
    pub sigma_speed: f64,
    /// Constant part of the standard deviation per axis, m/s (default
    /// 0.002).
    pub sigma_const: f64,
    /// Bottom-lock outages `[start, end]`, s: no sample in `start <= t <
    /// end`. Unused entries are `[0, 0]`.
    pub outages: [[f64; 2]; MAX_OUTAGES],
}

/// Compass (or AHRS) heading and gyro yaw rate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeadingSettings {
    /// Compass sample rate, Hz (default 10).
    pub compass_rate: f64,
    /// Compass standard deviation, rad (default 0.5 deg).
    pub compass_sigma: f64,
    /// Gyro sample rate, Hz (default 50); the navigation filter predicts at
    /// this rate.
    pub gyro_rate: f64,
    /// Gyro white-noise density, rad/s/sqrt(Hz) (default 3.4e-4): the
    /// standard deviation of one sample is this times sqrt(`gyro_rate`).
    pub gyro_noise_density: f64,
    /// Steady standard deviation of the gyro's first-order Gauss-Markov
    /// bias, rad/s (default 0.5 deg/s); the bias starts at a draw of it.
    pub gyro_bias_sigma: f64,
    /// Correlation time of the bias, s (default 1000).
    pub gyro_bias_tau: f64,
}

/// USBL: earth-frame position fixes from a transponder at a known place.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UsblSettings {
    /// Fix rate, Hz (default 1).
    pub rate: f64,
    /// The transponder's earth position `[x, y]`, m (default the origin).
    pub transponder: [f64; 2],
    /// Vertical distance between the transponder and the vehicle, m
    /// (default 20), in the slant range.
    pub depth: f64,
    /// Standard deviation per axis proportional to the slant range, as a
    /// fraction of it (default 0.005: 0.5 %).
    pub sigma_range: f64,
    /// Constant part of the standard deviation per axis, m (default 0.3).
    pub sigma_const: f64,
    /// Time from the instant a fix describes to its arrival, s (default
    /// 0.5), a whole number of gyro periods.
    pub latency: f64,
    /// Probability that a fix is lost, in `[0, 1)` (default 0).
    pub dropout: f64,
}

/// Every sensor's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorSettings {
    /// The DVL.
    pub dvl: DvlSettings,
    /// Compass and gyro.
    pub heading: HeadingSettings,
    /// The USBL.
    pub usbl: UsblSettings,
}

impl Default for SensorSettings {
    /// Figures of a survey-class vehicle: a DVL at 1 % of speed, a 0.5 deg
    /// compass, an ADIS16448-class gyro, a USBL near 1 m at 1 Hz at 100-150
    /// m with 0.5 s latency (docs/navigation.md).
    fn default() -> Self {
        Self {
            dvl: DvlSettings {
                rate: 5.0,
                sigma_speed: 0.01,
                sigma_const: 0.002,
                outages: [[0.0; 2]; MAX_OUTAGES],
            },
            heading: HeadingSettings {
                compass_rate: 10.0,
                compass_sigma: 0.5 * core::f64::consts::PI / 180.0,
                gyro_rate: 50.0,
                gyro_noise_density: 3.4e-4,
                gyro_bias_sigma: 0.5 * core::f64::consts::PI / 180.0,
                gyro_bias_tau: 1000.0,
            },
            usbl: UsblSettings {
                rate: 1.0,
                transponder: [0.0, 0.0],
                depth: 20.0,
                sigma_range: 0.005,
                sigma_const: 0.3,
                latency: 0.5,
                dropout: 0.0,
            },
        }
    }
}

/// The true motion the sensors see at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Truth {
    /// Earth position `[x, y]`, m.
    pub position: [f64; 2],
    /// Heading, rad.
    pub psi: f64,
    /// Body-frame velocity over ground `[u, v]`, m/s.
    pub velocity: [f64; 2],
    /// Yaw rate, rad/s.
    pub r: f64,
}

/// A USBL position fix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fix {
    /// The instant the fix describes, s.
    pub time: f64,
    /// Measured earth position `[x, y]`, m.
    pub position: [f64; 2],
    /// Its standard deviation per axis, m (from the measured slant range).
    pub sigma: f64,
}

/// What arrives at one step; `None` where a sensor has no sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Measurements {
    /// Gyro yaw rate, rad/s.
    pub gyro: Option<f64>,
    /// Compass heading, rad (not wrapped: the true heading plus noise).
    pub compass: Option<f64>,
    /// DVL velocity `[u, v]`, m/s, and its standard deviation per axis.
    pub dvl: Option<([f64; 2], f64)>,
    /// A USBL fix arriving now (describing an earlier instant).
    pub fix: Option<Fix>,
}

/// Sample periods in steps.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Periods {
    gyro: u64,
    compass: u64,
    dvl: u64,
    usbl: u64,
    latency: u64,
}

/// The sensors of one vehicle: their settings, noise and state.
#[derive(Clone, Debug, PartialEq)]
pub struct Sensors {
    settings: SensorSettings,
    step: f64,
    periods: Periods,
    noise: Noise,
    /// The gyro's bias, rad/s.
    bias: f64,
    /// Fixes in flight: (arrival step, fix).
    in_flight: [Option<(u64, Fix)>; IN_FLIGHT],
}

/// What [`Sensors::save`] keeps: the noise, the bias and the fixes in
/// flight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorState {
    /// The generator's state.
    pub noise: NoiseState,
    /// The gyro's bias, rad/s.
    pub bias: f64,
    /// Fixes in flight: (arrival step, fix).
    in_flight: [Option<(u64, Fix)>; IN_FLIGHT],
}

/// The number of `unit` periods in `period`, if it is a whole number
/// (within 1e-9 of one) of at least 1.
fn whole(period: f64, unit: f64) -> Option<u64> {
    let n = period / unit;
    let k = libm::round(n);
    (k >= 1.0 && libm::fabs(n - k) <= 1e-9 * k).then_some(k as u64)
}

fn check(name: &'static str, value: f64, ok: bool, reason: &'static str) -> Result<(), ParamError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(ParamError::new(name, value, reason))
    }
}

impl SensorSettings {
    /// Checks the noise levels, the dropout, the bias time, the
    /// transponder and the outages, in that order.
    fn check_levels(&self) -> Result<(), ParamError> {
        let (d, h, u) = (&self.dvl, &self.heading, &self.usbl);
        let noise = "must be finite and >= 0";
        check(
            "dvl_sigma_speed",
            d.sigma_speed,
            d.sigma_speed >= 0.0,
            noise,
        )?;
        check(
            "dvl_sigma_const",
            d.sigma_const,
            d.sigma_const >= 0.0,
            noise,
        )?;
        check(
            "compass_sigma",
            h.compass_sigma,
            h.compass_sigma >= 0.0,
            noise,
        )?;
        let density = h.gyro_noise_density;
        check("gyro_noise_density", density, density >= 0.0, noise)?;
        check(
            "gyro_bias_sigma",
            h.gyro_bias_sigma,
            h.gyro_bias_sigma >= 0.0,
            noise,
        )?;
        check(
            "usbl_sigma_range",
            u.sigma_range,
            u.sigma_range >= 0.0,
            noise,
        )?;
        check(
            "usbl_sigma_const",
            u.sigma_const,
            u.sigma_const >= 0.0,
            noise,
        )?;
        check("usbl_depth", u.depth, u.depth >= 0.0, noise)?;
        check(
            "usbl_dropout",
            u.dropout,
            (0.0..1.0).contains(&u.dropout),
            "must be in [0, 1)",
        )?;
        check(
            "gyro_bias_tau",
            h.gyro_bias_tau,
            h.gyro_bias_tau > 0.0,
            "must be finite and > 0",
        )?;
        check(
            "usbl_transponder_x",
            u.transponder[0],
            true,
            "must be finite",
        )?;
        check(
            "usbl_transponder_y",
            u.transponder[1],
            true,
            "must be finite",
        )?;
        for (k, o) in d.outages.iter().enumerate() {
            check("dvl_outages", o[0], o[0].is_finite(), "must be finite")
                .and(check(
                    "dvl_outages",
                    o[1],
                    o[1] >= o[0],
                    "must end at or after its start",
                ))
                .map_err(|e| e.at(k))?;
        }
        Ok(())
    }

    /// Checks every setting for a simulation step `step` (s) and returns
    /// the sample periods in steps, or the first setting at fault.
    fn periods(&self, step: f64) -> Result<Periods, ParamError> {
        self.check_levels()?;
        let (d, h, u) = (&self.dvl, &self.heading, &self.usbl);
        let rate = "must be finite, > 0 and a whole number of steps per sample";
        let gyro = check("gyro_rate", h.gyro_rate, h.gyro_rate > 0.0, rate).and_then(|()| {
            whole(1.0 / h.gyro_rate, step).ok_or(ParamError::new("gyro_rate", h.gyro_rate, rate))
        })?;
        let cycle = gyro as f64 * step;
        let of_gyro = "must be finite, > 0 and a whole number of gyro periods per sample";
        let periods = |name, r: f64| {
            check(name, r, r > 0.0, of_gyro)
                .and_then(|()| whole(1.0 / r, cycle).ok_or(ParamError::new(name, r, of_gyro)))
                .map(|n| n * gyro)
        };
        let compass = periods("compass_rate", h.compass_rate)?;
        let dvl = periods("dvl_rate", d.rate)?;
        let usbl = periods("usbl_rate", u.rate)?;
        let latency = if u.latency == 0.0 {
            0
        } else {
            let lat =
                "must be finite, >= 0, a whole number of gyro periods and at most 3 fix periods";
            check(
                "usbl_latency",
                u.latency,
                u.latency > 0.0 && u.latency * u.rate <= MAX_LATENCY_PERIODS,
                lat,
            )?;
            whole(u.latency, cycle).ok_or(ParamError::new("usbl_latency", u.latency, lat))? * gyro
        };
        Ok(Periods {
            gyro,
            compass,
            dvl,
            usbl,
            latency,
        })
    }

    /// Checks every setting for a simulation step `step` (s): noise levels
    /// finite and `>= 0`, rates `> 0` giving whole numbers of steps (the
    /// gyro) or of gyro periods (the others) per sample, the latency a
    /// whole number of gyro periods of at most three fix periods.
    pub fn validate(&self, step: f64) -> Result<(), ParamError> {
        self.periods(step).map(|_| ())
    }
}

impl Sensors {
    /// The sensors for a simulation of step `step` (s), their noise from
    /// `seed`; the gyro's bias starts at a draw of its steady distribution.
    pub fn new(settings: SensorSettings, step: f64, seed: u64) -> Result<Self, ParamError> {
        let periods = settings.periods(step)?;
        let mut noise = Noise::new(seed);
        let bias = settings.heading.gyro_bias_sigma * noise.normal();
        Ok(Self {
            settings,
            step,
            periods,
            noise,
            bias,
            in_flight: [None; IN_FLIGHT],
        })
    }

    /// The settings.
    pub fn settings(&self) -> &SensorSettings {
        &self.settings
    }

    /// The gyro's period, s: the navigation filter's cycle.
    pub fn gyro_period(&self) -> f64 {
        self.periods.gyro as f64 * self.step
    }

    /// The gyro's bias now, rad/s (the truth the filter estimates).
    pub fn gyro_bias(&self) -> f64 {
        self.bias
    }

    /// The measurements at step `k` (time `k step`) of the motion `truth`
    /// there. Call it once for every step, in order.
    pub fn sample(&mut self, k: u64, truth: &Truth) -> Measurements {
        let t = k as f64 * self.step;
        let p = self.periods;
        let mut m = Measurements::default();
        if k % p.gyro == 0 {
            let h = &self.settings.heading;
            let dt = self.gyro_period();
            let sigma = h.gyro_noise_density * math::sqrt(h.gyro_rate);
            m.gyro = Some(truth.r + self.bias + sigma * self.noise.normal());
            // First-order Gauss-Markov bias, exact discretization.
            let phi = libm::exp(-dt / h.gyro_bias_tau);
            let drive = h.gyro_bias_sigma * math::sqrt(1.0 - phi * phi);
            self.bias = phi * self.bias + drive * self.noise.normal();
        }
        if k % p.compass == 0 {
            let h = &self.settings.heading;
            m.compass = Some(truth.psi + h.compass_sigma * self.noise.normal());
        }
        if k % p.dvl == 0 {
            let d = &self.settings.dvl;
            let [u, v] = truth.velocity;
            let sigma = d.sigma_speed * math::sqrt(u * u + v * v) + d.sigma_const;
            let z = [
                u + sigma * self.noise.normal(),
                v + sigma * self.noise.normal(),
            ];
            let locked = !d.outages.iter().any(|o| o[0] <= t && t < o[1]);
            if locked {
                m.dvl = Some((z, sigma));
            }
        }
        if k % p.usbl == 0 {
            self.ping(k, t, truth);
        }
        for slot in &mut self.in_flight {
            if slot.is_some_and(|(arrival, _)| arrival == k) {
                m.fix = slot.take().map(|(_, fix)| fix);
            }
        }
        m
    }

    /// A fix of the position at `t`, put in flight (or lost).
    fn ping(&mut self, k: u64, t: f64, truth: &Truth) {
        let u = &self.settings.usbl;
        let [x, y] = truth.position;
        let (dx, dy) = (x - u.transponder[0], y - u.transponder[1]);
        let slant = math::sqrt(dx * dx + dy * dy + u.depth * u.depth);
        let sigma = u.sigma_range * slant + u.sigma_const;
        let fix = Fix {
            time: t,
            position: [
                x + sigma * self.noise.normal(),
                y + sigma * self.noise.normal(),
            ],
            sigma,
        };
        let lost = self.noise.uniform() < u.dropout;
        if lost {
            return;
        }
        // At most IN_FLIGHT fixes fly at once: the latency is at most
        // MAX_LATENCY_PERIODS fix periods.
        if let Some(slot) = self.in_flight.iter_mut().find(|s| s.is_none()) {
            *slot = Some((k + self.periods.latency, fix));
        }
    }

    /// The state to restore with [`Sensors::restore`].
    pub fn save(&self) -> SensorState {
        SensorState {
            noise: self.noise.save(),
            bias: self.bias,
            in_flight: self.in_flight,
        }
    }

    /// Puts back a state [`Sensors::save`] returned.
    pub fn restore(&mut self, state: &SensorState) {
        self.noise = Noise::restore(&state.noise);
        self.bias = state.bias;
        self.in_flight = state.in_flight;
    }
}

#[cfg(test)]
mod tests;

//! The filter on motions with known answers, and its consistency over a
//! Monte Carlo of seeds.

use super::*;
use crate::nav::noise::Noise;
use crate::nav::sensors::{Sensors, Truth};

const STEP: f64 = 0.01;

/// A steady turn (or a straight line for `r = 0`) from the origin at
/// heading `psi0`, body velocity over ground `(u, v)`: its exact motion.
#[derive(Clone, Copy)]
struct Turn {
    start: [f64; 2],
    psi0: f64,
    u: f64,
    v: f64,
    r: f64,
}

/// The truth a run follows: the motion at each step, in order.
trait Motion {
    fn at(&mut self, t: f64) -> Truth;
    /// The position at an earlier instant `t`, m.
    fn position_at(&self, t: f64) -> [f64; 2];
}

impl Motion for Turn {
    fn at(&mut self, t: f64) -> Truth {
        self.exact(t)
    }

    fn position_at(&self, t: f64) -> [f64; 2] {
        self.exact(t).position
    }
}

/// A turn whose body velocity over ground wanders as the filter's model
/// (N4) says, a random walk of acceleration density `density`
/// (m/s²/sqrt(Hz)), integrated at the step: the truth against which the
/// filter's covariance can be consistent.
struct Wandering {
    truth: Truth,
    t: f64,
    density: f64,
    noise: Noise,
    /// Positions at each step, for the fixes' instants.
    track: Vec<[f64; 2]>,
}

impl Motion for Wandering {
    fn at(&mut self, t: f64) -> Truth {
        while self.t + 0.5 * STEP < t {
            let w = &mut self.truth;
            let (s, c) = w.psi.sin_cos();
            let [u, v] = w.velocity;
            w.position[0] += STEP * (u * c - v * s);
            w.position[1] += STEP * (u * s + v * c);
            w.psi += STEP * w.r;
            let sd = self.density * STEP.sqrt();
            w.velocity[0] += sd * self.noise.normal();
            w.velocity[1] += sd * self.noise.normal();
            self.t += STEP;
        }
        self.track.push(self.truth.position);
        self.truth
    }

    fn position_at(&self, t: f64) -> [f64; 2] {
        self.track[(t / STEP).round() as usize]
    }
}

impl Turn {
    fn exact(&self, t: f64) -> Truth {
        let (u, v, r) = (self.u, self.v, self.r);
        let psi = self.psi0 + r * t;
        let (s0, c0) = self.psi0.sin_cos();
        let (s, c) = psi.sin_cos();
        let (dx, dy) = if r == 0.0 {
            (t * (u * c0 - v * s0), t * (u * s0 + v * c0))
        } else {
            (
                (u * (s - s0) + v * (c - c0)) / r,
                (-u * (c - c0) + v * (s - s0)) / r,
            )
        };
        Truth {
            position: [self.start[0] + dx, self.start[1] + dy],
            psi,
            velocity: [u, v],
            r,
        }
    }
}

fn state_of(t: &Truth, bias: f64) -> Vector6<f64> {
    Vector6::new(
        t.position[0],
        t.position[1],
        t.psi,
        t.velocity[0],
        t.velocity[1],
        bias,
    )
}

/// Runs sensors and filter over `seconds`; calls `each` at every filter
/// cycle with (time, estimate error, covariance) and at every fix with
/// the fix's own position error.
fn run(
    set: SensorSettings,
    ekf: EkfSettings,
    mut motion: impl Motion,
    seed: u64,
    seconds: f64,
    mut each: impl FnMut(f64, &Vector6<f64>, &Matrix6<f64>),
    mut fixes: impl FnMut(f64, [f64; 2]),
) {
    let mut sensors = Sensors::new(set, STEP, seed).unwrap();
    let truth0 = motion.at(0.0);
    // The start: the truth plus a draw of the starting uncertainty.
    let mut start = Noise::new(seed ^ 0x5eed);
    let sd = [
        ekf.start_position_sigma,
        ekf.start_position_sigma,
        ekf.start_heading_sigma,
        ekf.start_velocity_sigma,
        ekf.start_velocity_sigma,
        0.0,
    ];
    let mut x0 = state_of(&truth0, 0.0);
    for i in 0..6 {
        x0[i] += sd[i] * start.normal();
    }
    let mut filter = Ekf::new(&ekf, &set, 0.0, x0).unwrap();
    let gyro_steps = (sensors.gyro_period() / STEP).round() as u64;
    for k in 0..(seconds / STEP) as u64 {
        let t = k as f64 * STEP;
        let truth = motion.at(t);
        let bias = sensors.gyro_bias();
        let m = sensors.sample(k, &truth);
        if let Some(f) = m.fix {
            let then = motion.position_at(f.time);
            fixes(t, [f.position[0] - then[0], f.position[1] - then[1]]);
        }
        if k % gyro_steps == 0 {
            filter.cycle(t, &m);
            let mut e = filter.estimate() - state_of(&truth, bias);
            e[2] = wrap_angle(e[2]);
            each(t, &e, filter.covariance());
        }
    }
}

fn quiet() -> SensorSettings {
    let mut s = SensorSettings::default();
    s.dvl.sigma_speed = 0.0;
    s.dvl.sigma_const = 0.0;
    s.heading.compass_sigma = 0.0;
    s.heading.gyro_noise_density = 0.0;
    s.heading.gyro_bias_sigma = 0.0;
    s.usbl.sigma_range = 0.0;
    s.usbl.sigma_const = 0.0;
    s
}

#[test]
fn with_exact_sensors_the_first_fix_puts_the_estimate_on_the_line() {
    // A straight line at 1 m/s, the filter started 2 m and 2 deg off:
    // exact DVL and compass take out the velocity and heading errors at
    // once, the first exact fix (of t = 0, arriving at 0.5 s) the
    // position's, and the re-propagation carries it to now exactly.
    let line = Turn {
        start: [10.0, -5.0],
        psi0: 0.7,
        u: 1.0,
        v: 0.0,
        r: 0.0,
    };
    let mut worst_after = 0.0f64;
    let mut first = None;
    run(
        quiet(),
        EkfSettings::default(),
        line,
        4,
        20.0,
        |t, e, _| {
            if t >= 0.5 - 1e-9 {
                first.get_or_insert(t);
                worst_after = worst_after.max(e.fixed_rows::<5>(0).abs().max());
            }
        },
        |_, _| {},
    );
    assert_eq!(first, Some(0.5));
    assert!(
        worst_after < 1e-9,
        "error after the first fix {worst_after}"
    );
}

/// The chi-square quantile for `k` degrees of freedom at the standard
/// normal quantile `z` (Wilson-Hilferty, within 0.1 % for k >= 100).
fn chi2(k: f64, z: f64) -> f64 {
    let a = 2.0 / (9.0 * k);
    k * (1.0 - a + z * a.sqrt()).powi(3)
}

#[test]
fn the_filter_is_consistent_and_beats_the_raw_fixes() {
    // A turn of radius about 50 m at about 1 m/s around (80, 0), ranges
    // 30-130 m from the transponder, default sensors; 100 seeds.
    let turn = |seed: u64| Wandering {
        truth: Turn {
            start: [80.0, -50.0],
            psi0: 0.0,
            u: 1.0,
            v: 0.05,
            r: 0.02,
        }
        .exact(0.0),
        t: 0.0,
        density: EkfSettings::default().accel_density,
        noise: Noise::new(seed ^ 0x7a11),
        track: Vec::new(),
    };
    let seeds = 100;
    let seconds = 600.0;
    let cycles = (seconds * 50.0) as usize;
    let mut nees = vec![0.0; cycles];
    let (mut pos_sq, mut pos_n, mut fix_sq, mut fix_n) = (0.0, 0usize, 0.0, 0usize);
    for seed in 0..seeds {
        let mut i = 0;
        run(
            SensorSettings::default(),
            EkfSettings::default(),
            turn(seed),
            seed,
            seconds,
            |t, e, p| {
                let p_inv = p.try_inverse().unwrap();
                nees[i] += (e.transpose() * p_inv * e)[0];
                if t >= 100.0 {
                    pos_sq += e[0] * e[0] + e[1] * e[1];
                    pos_n += 1;
                }
                i += 1;
            },
            |t, d| {
                if t >= 100.0 {
                    fix_sq += d[0] * d[0] + d[1] * d[1];
                    fix_n += 1;
                }
            },
        );
    }
    // The average NEES of 100 runs times 100 is chi-square with 600
    // degrees of freedom: its 95 % band, which a consistent filter's
    // average leaves 5 % of the time.
    let k = 6.0 * seeds as f64;
    let (lo, hi) = (
        chi2(k, -1.959_964) / seeds as f64,
        chi2(k, 1.959_964) / seeds as f64,
    );
    let inside = nees
        .iter()
        .skip(50)
        .filter(|n| {
            let a = *n / seeds as f64;
            (lo..=hi).contains(&a)
        })
        .count();
    let share = inside as f64 / (cycles - 50) as f64;
    assert!(
        share >= 0.9,
        "average NEES inside [{lo:.2}, {hi:.2}] {:.1} % of the time",
        100.0 * share
    );
    let filter_rms = (pos_sq / pos_n as f64).sqrt();
    let fix_rms = (fix_sq / fix_n as f64).sqrt();
    assert!(
        fix_rms >= 3.0 * filter_rms,
        "filter {filter_rms:.3} m against the fixes' {fix_rms:.3} m"
    );
}

#[test]
fn settings_out_of_range_are_refused() {
    let e = EkfSettings {
        accel_density: -1.0,
        ..EkfSettings::default()
    };
    let err = Ekf::new(&e, &SensorSettings::default(), 0.0, Vector6::zeros()).unwrap_err();
    assert_eq!(err.name, "nav_accel_density");
    let mut s = SensorSettings::default();
    s.usbl.rate = 0.1;
    s.usbl.latency = 6.0;
    let err = Ekf::new(&EkfSettings::default(), &s, 0.0, Vector6::zeros()).unwrap_err();
    assert_eq!(err.name, "usbl_latency");
}

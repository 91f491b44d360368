//! What a study keeps of a run: its [`RunMetrics`] computed step by step
//! as the run goes, so that no trajectory is stored ([`run_metrics`], at
//! the communication points of a [`Sampling`]), why it ended
//! ([`StopReason`]), and Table I's bound [`POS_LIMIT`].

use crate::error::{ControlError, SimError};
use crate::thruster::{Thrusters, RATED_THRUST};

use super::outputs::Outputs;
use super::scenario::ControlMode;
use super::simulation::Simulation;

/// Table I's allowable error in linear displacements, m: the bound of
/// [`RunMetrics::enter_time`].
pub const POS_LIMIT: f64 = 0.5;

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StopReason {
    /// It reached the stop time.
    Completed,
    /// The law stopped at a margin (`D_r` or the denominator of eq. 6).
    Margin,
    /// Anything else: a value that is not finite, a diverged state.
    Error,
    /// The caller cancelled it ([`run_metrics`]'s `drive`).
    Cancelled,
}

impl StopReason {
    /// Public name: `completed`, `margin`, `error` or `cancelled`.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Completed => "completed",
            Self::Margin => "margin",
            Self::Error => "error",
            Self::Cancelled => "cancelled",
        }
    }

    /// The reason of the error `e`.
    pub fn of(e: &SimError) -> Self {
        match e {
            SimError::Control(ControlError::MarginViolated { .. }) => Self::Margin,
            _ => Self::Error,
        }
    }
}

/// The metrics of one run, over its communication points from its start
/// ([`Sampling`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunMetrics {
    /// How it ended.
    pub stop_reason: StopReason,
    /// The time of the step that could not be taken, s (NaN if completed).
    pub stop_time: f64,
    /// The error that stopped it, if one did.
    pub error: Option<SimError>,
    /// Largest position error in the steady window, m (NaN if the run
    /// stopped before the window).
    pub steady_pos_error_max: f64,
    /// Largest `|psi - psi_d|` in the steady window, deg.
    pub steady_heading_error_max: f64,
    /// Largest position error of the whole run, m.
    pub peak_pos_error: f64,
    /// Largest thrust of either thruster, `|k n |n||`, N.
    pub peak_thrust: f64,
    /// Largest shaft speed of the port and of the starboard thruster, rpm.
    pub peak_n: [f64; 2],
    /// Largest thrust of either thruster in the steady window, N.
    pub steady_thrust_max: f64,
    /// The time from which the position error stays within [`POS_LIMIT`]
    /// to the end of the run, s (NaN if it is outside at the end).
    pub enter_time: f64,
    /// Largest error of the compensated law's estimate of the current in
    /// the steady window, `|c_hat - c|`, m/s (NaN for the other laws).
    pub steady_current_estimate_error_max: f64,
    /// Time either thruster's thrust is above [`RATED_THRUST`], s (the
    /// steps above it, each counted for its length).
    pub time_over_rating: f64,
    /// Smallest margin `D_r` (eq. 20); NaN in open loop.
    pub min_d_r: f64,
    /// The leg tracked at the end (waypoint missions, from 1; 0 otherwise).
    pub final_leg: usize,
}

impl RunMetrics {
    /// Largest shaft speed of either thruster, rpm.
    pub fn peak_shaft_speed(&self) -> f64 {
        libm::fmax(self.peak_n[0], self.peak_n[1])
    }
}

/// How a study samples a run: to `stop_time` (s), the steady maxima over
/// `steady` (s, from, to; inclusive to 1e-9 relative, so that a sample
/// whose time rounds just below the window's start is in it), and a
/// sample at every communication point, `interval` (s) apart.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampling {
    /// End of the run, s.
    pub stop_time: f64,
    /// The steady window, s.
    pub steady: (f64, f64),
    /// The communication step, s: the run advances by it as an FMU's
    /// `fmi2DoStep` does ([`Simulation::advance`]), in internal steps of
    /// the scenario's `step`; the metrics are taken at every
    /// communication point. 0: the scenario's internal step.
    pub interval: f64,
}

/// Runs `sim` from its current time as `sampling` says and gives its
/// metrics over the communication points `k * interval` (the first at
/// the current time). `drive(sim, t)` is called at each point before its
/// step (a driver sets inputs there, held over the step, as an FMU host
/// does); it returns `Ok(false)` to cancel the run there
/// ([`StopReason::Cancelled`]) and an error to stop it with that error.
pub fn run_metrics(
    sim: &mut Simulation,
    sampling: &Sampling,
    mut drive: impl FnMut(&mut Simulation, f64) -> Result<bool, SimError>,
) -> RunMetrics {
    let th = sim.scenario().thrusters;
    let h = if sampling.interval > 0.0 {
        sampling.interval
    } else {
        sim.scenario().step
    };
    let mut m = RunMetrics::before(sim.leg());
    let t0 = sim.time();
    let compensated = sim.scenario().mode == ControlMode::Compensated;
    let current = compensated.then(|| sim.scenario().current.earth());
    let window = Window::new(sampling.steady, current);
    let n = libm::round((sampling.stop_time - t0) / h).max(0.0) as u64;
    let mut i = 0u64;
    loop {
        // The communication point's time as a host counts it.
        let t = t0 + i as f64 * h;
        let o = match sim.outputs() {
            Ok(o) => o,
            Err(e) => {
                m.stop(t, e);
                break;
            }
        };
        let thrust = m.take(&o, t, &th, &window);
        if i == n {
            break;
        }
        if thrust > RATED_THRUST {
            m.time_over_rating += h;
        }
        match drive(sim, t) {
            Ok(true) => {}
            Ok(false) => {
                m.stop_reason = StopReason::Cancelled;
                m.stop_time = t;
                break;
            }
            Err(e) => {
                m.stop(t, e);
                break;
            }
        }
        let taken = if sampling.interval > 0.0 {
            sim.advance(h)
        } else {
            sim.step()
        };
        if let Err(e) = taken {
            m.stop(t, e);
            break;
        }
        i += 1;
    }
    m.final_leg = sim.leg();
    m
}

/// The steady window of a run as the metrics test it, s, and the true
/// current (m/s, earth frame) when the compensated law estimates it.
struct Window {
    from: f64,
    to: f64,
    current: Option<[f64; 2]>,
}

impl Window {
    /// The window `(from, to)` (s), widened by a relative 1e-9 so that a
    /// communication point on its edge is inside, with the `current`.
    fn new((steady_from, steady_to): (f64, f64), current: Option<[f64; 2]>) -> Self {
        Self {
            from: steady_from - 1e-9 * libm::fmax(1.0, libm::fabs(steady_from)),
            to: steady_to + 1e-9 * libm::fmax(1.0, libm::fabs(steady_to)),
            current,
        }
    }
}

impl RunMetrics {
    /// The metrics before the first communication point, on waypoint leg
    /// `leg`.
    fn before(leg: usize) -> Self {
        Self {
            stop_reason: StopReason::Completed,
            stop_time: f64::NAN,
            error: None,
            steady_pos_error_max: f64::NAN,
            steady_heading_error_max: f64::NAN,
            peak_pos_error: 0.0,
            peak_thrust: 0.0,
            peak_n: [0.0; 2],
            steady_thrust_max: f64::NAN,
            enter_time: f64::NAN,
            steady_current_estimate_error_max: f64::NAN,
            time_over_rating: 0.0,
            min_d_r: f64::NAN,
            final_leg: leg,
        }
    }

    /// The run stopped at `t` (s) with `e`.
    fn stop(&mut self, t: f64, e: SimError) {
        self.stop_reason = StopReason::of(&e);
        self.stop_time = t;
        self.error = Some(e);
    }

    /// Takes in the outputs `o` at the communication point `t` (s), with
    /// the thrusters `th`; gives the larger of the two thrusts there, N.
    fn take(&mut self, o: &Outputs, t: f64, th: &Thrusters, window: &Window) -> f64 {
        let m = self;
        let (n_p, n_s) = (libm::fabs(o.n_p), libm::fabs(o.n_s));
        let thrust = libm::fmax(libm::fabs(th.thrust(o.n_p)), libm::fabs(th.thrust(o.n_s)));
        m.peak_thrust = libm::fmax(m.peak_thrust, thrust);
        m.peak_n = [libm::fmax(m.peak_n[0], n_p), libm::fmax(m.peak_n[1], n_s)];
        m.peak_pos_error = libm::fmax(m.peak_pos_error, o.pos_error);
        m.min_d_r = libm::fmin(m.min_d_r, o.d_r);
        if o.pos_error > POS_LIMIT {
            m.enter_time = f64::NAN;
        } else if m.enter_time.is_nan() {
            m.enter_time = t;
        }
        if t >= window.from && t <= window.to {
            m.steady_pos_error_max = libm::fmax(m.steady_pos_error_max, o.pos_error);
            m.steady_heading_error_max = libm::fmax(
                m.steady_heading_error_max,
                libm::fabs(o.heading_error).to_degrees(),
            );
            m.steady_thrust_max = libm::fmax(m.steady_thrust_max, thrust);
            if let Some(current) = window.current {
                let e = libm::hypot(o.current_hat[0] - current[0], o.current_hat[1] - current[1]);
                m.steady_current_estimate_error_max =
                    libm::fmax(m.steady_current_estimate_error_max, e);
            }
        }
        thrust
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Gains, Scenario};

    /// The metrics are those of the outputs at every step: the circle's
    /// steady error, the printed gains' stop at the margin with its time.
    #[test]
    fn metrics_of_a_completed_run_and_of_a_margin_stop() {
        let mut sim = Simulation::new(Scenario::circle().with_paper_disturbance()).unwrap();
        let every = Sampling {
            stop_time: 500.0,
            steady: (300.0, 500.0),
            interval: 0.0,
        };
        let m = run_metrics(&mut sim, &every, |_, _| Ok(true));
        assert_eq!((m.stop_reason, m.error), (StopReason::Completed, None));
        assert!(m.stop_time.is_nan() && sim.time() == 500.0);
        let mut again = Simulation::new(Scenario::circle().with_paper_disturbance()).unwrap();
        let (mut steady, mut peak) = (0.0f64, 0.0f64);
        again
            .run_until(500.0, |o| {
                peak = peak.max(o.pos_error);
                if o.t >= 300.0 {
                    steady = steady.max(o.pos_error);
                }
            })
            .unwrap();
        assert_eq!((m.steady_pos_error_max, m.peak_pos_error), (steady, peak));
        assert!(m.min_d_r > 0.1 && m.peak_thrust > 0.0 && m.time_over_rating == 0.0);
        let printed = Scenario {
            gains: Gains::AS_PRINTED,
            ..Scenario::circle()
        };
        let m = run_metrics(&mut Simulation::new(printed).unwrap(), &every, |_, _| {
            Ok(true)
        });
        assert_eq!(m.stop_reason, StopReason::Margin);
        assert!((m.stop_time - 34.0).abs() < 0.5, "{}", m.stop_time);
        assert!(m.steady_pos_error_max.is_nan());
        let m = run_metrics(
            &mut Simulation::new(Scenario::circle()).unwrap(),
            &every,
            |_, t| Ok(t < 30.7),
        );
        assert_eq!(m.stop_reason, StopReason::Cancelled);
        assert!((m.stop_time - 30.7).abs() < 1e-9, "{}", m.stop_time);
        // Sampled every 0.1 s, advanced as fmi2DoStep advances: the same
        // run, its maxima over fewer samples.
        let coarse = Sampling {
            interval: 0.1,
            ..every
        };
        let c = run_metrics(
            &mut Simulation::new(Scenario::circle().with_paper_disturbance()).unwrap(),
            &coarse,
            |_, _| Ok(true),
        );
        assert_eq!(c.stop_reason, StopReason::Completed);
        assert!(c.steady_pos_error_max <= steady && c.steady_pos_error_max > 0.99 * steady);
    }
}

//! [`Runner`]: a [`Simulation`] with the bookkeeping the page needs — the
//! end of the run (its length is the driver's setting, [`Config::duration`]),
//! the stepping, the recorded frames and the current one, the error that
//! stopped it, and the run's reference path. What the page changes during a
//! run is in `runner/settings.rs`. Plain Rust, so that it is tested natively;
//! [`crate::Sim`] only converts types.

mod settings;

use auv_core::{Reference, SimError, Simulation};

use crate::config::Config;
use crate::error::WebError;
use crate::frame::{frame, Frame, FRAME_LEN};
use crate::plan::check_dt;

/// A run as the page drives it.
#[derive(Clone, Debug)]
pub struct Runner {
    /// The configuration, with the run length and the parameters changed
    /// since.
    config: Config,
    sim: Simulation,
    /// Internal steps since the last reset.
    steps: u64,
    /// Internal steps in the whole run.
    total: u64,
    /// Frames recorded since the last [`Runner::take_frames`], flat.
    frames: Vec<f64>,
    /// The outputs at the current state (or the last state where they
    /// could be computed).
    current: Frame,
    /// Why the run stopped; cleared by a reset or a change of parameters.
    error: Option<SimError>,
    /// `steps` at the last recorded frame, so that no state is recorded
    /// twice.
    recorded_at: Option<u64>,
}

impl Runner {
    /// A run at `t = 0` with the initial frame recorded.
    pub fn new(config: Config) -> Result<Self, WebError> {
        let scenario = config.to_scenario()?;
        let sim = match config.mission()? {
            Some(m) => Simulation::with_waypoints(scenario, m)?,
            None => Simulation::new(scenario)?,
        };
        let total = steps_in(config.duration / scenario.step);
        let mut runner = Self {
            config,
            sim,
            steps: 0,
            total,
            frames: Vec::new(),
            current: [f64::NAN; FRAME_LEN],
            error: None,
            recorded_at: None,
        };
        runner.reset();
        Ok(runner)
    }

    /// Back to `t = 0`; keeps the configuration, including changed gains,
    /// observer tuning, disturbance, current and saturation. Drops unread frames and records the
    /// initial one.
    pub fn reset(&mut self) {
        self.sim.reset();
        self.steps = 0;
        self.error = None;
        self.recorded_at = None;
        self.frames.clear();
        self.record();
    }

    /// Replaces the whole configuration and resets.
    pub fn configure(&mut self, config: Config) -> Result<(), WebError> {
        *self = Self::new(config)?;
        Ok(())
    }

    /// The configuration in use.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The simulation.
    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }

    /// Takes up to `n` internal steps, stopping at the end of the run;
    /// returns how many it took. Records a frame every `record_every` steps,
    /// at the end of the run and where an error stopped it; the current
    /// frame is updated either way. If the run has stopped on an error, returns that
    /// error again without stepping, until a reset or a change of
    /// parameters.
    pub fn step(&mut self, n: u32) -> Result<u32, WebError> {
        if let Some(e) = self.error {
            return Err(e.into());
        }
        let n = u64::from(n).min(self.total - self.steps);
        let every = u64::from(self.config.record_every);
        for _ in 0..n {
            if let Err(e) = self.sim.step() {
                // Show where it stopped: the outputs at the last good state,
                // recorded unless they already were.
                if self.recorded_at != Some(self.steps) {
                    self.record();
                }
                self.error = Some(e);
                return Err(e.into());
            }
            self.steps += 1;
            if self.steps % every == 0 || self.steps == self.total {
                self.record();
                if let Some(e) = self.error {
                    return Err(e.into());
                }
            }
        }
        if n > 0 && self.steps % every != 0 && self.steps != self.total {
            self.refresh();
            if let Some(e) = self.error {
                return Err(e.into());
            }
        }
        Ok(n as u32)
    }

    fn record(&mut self) {
        match self.sim.outputs() {
            Ok(o) => {
                self.current = frame(&o);
                self.frames.extend_from_slice(&self.current);
                self.recorded_at = Some(self.steps);
            }
            Err(e) => self.error = Some(e),
        }
    }

    /// Recomputes the current frame (after a change of parameters, or
    /// between two recorded frames) without recording it.
    fn refresh(&mut self) {
        self.error = None;
        match self.sim.outputs() {
            Ok(o) => self.current = frame(&o),
            Err(e) => self.error = Some(e),
        }
    }

    /// The frames recorded since the last call, flat, [`FRAME_LEN`] values
    /// each.
    pub fn take_frames(&mut self) -> Vec<f64> {
        core::mem::take(&mut self.frames)
    }

    /// The outputs at the current time (after a stop: at the last state
    /// where they could be computed).
    pub fn current(&self) -> &Frame {
        &self.current
    }

    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.sim.time()
    }

    /// Length of the run, s.
    pub fn duration(&self) -> f64 {
        self.config.duration
    }

    /// Internal steps taken since the reset.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Internal steps of the whole run, `round(duration / step)`.
    pub fn total_steps(&self) -> u64 {
        self.total
    }

    /// Whether the run has reached its duration.
    pub fn finished(&self) -> bool {
        self.steps >= self.total
    }

    /// The error that stopped the run, if any.
    pub fn error(&self) -> Option<WebError> {
        self.error.map(WebError::Sim)
    }

    /// The leg of the waypoint mission being tracked (1-based: leg `i`
    /// joins waypoints `i - 1` and `i`, a turn counting as the leg it leads
    /// into), or 0 without a mission.
    pub fn leg(&self) -> usize {
        self.sim
            .waypoints()
            .map_or(0, |m| m.leg_at(self.sim.time()))
    }

    /// The reference position `(x_d, y_d)` (m) every `dt` seconds from 0 to
    /// the duration, flat `[x0, y0, x1, y1, ...]`.
    pub fn reference_path(&self, dt: f64) -> Result<Vec<f64>, WebError> {
        let duration = self.config.duration;
        check_dt(dt, duration)?;
        let n = steps_in(duration / dt);
        let traj = self.sim.scenario().trajectory;
        let mission = self.sim.waypoints();
        let mut out = Vec::with_capacity(2 * (n as usize + 1));
        for i in 0..=n {
            let s = (i as f64 * dt).min(duration);
            let p = match mission {
                Some(m) => m.sample(s).p,
                None => traj.sample(s).p,
            };
            out.extend_from_slice(&p);
        }
        Ok(out)
    }
}

/// `round(x)` as a count, for a non-negative `x` known to be at most 1e8
/// ([`Config::to_scenario`] refuses longer runs).
fn steps_in(x: f64) -> u64 {
    (x + 0.5) as u64
}

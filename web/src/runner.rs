//! [`Runner`]: a [`Simulation`] with the bookkeeping the page needs — the
//! end of the run (its length is the driver's setting, [`Config::duration`]),
//! recorded frames, the error that stopped it. Plain Rust,
//! so that it is tested natively; [`crate::Sim`] only converts types.

use auv_core::{
    ControlMode, Current, Gains, ObserverGains, Outputs, Preset, Reference, SimError, Simulation,
};

use crate::config::{Config, Mission};
use crate::error::WebError;

/// Name and unit of each value of a frame, in order: the core's
/// [`Outputs::FIELDS`] (`saturated` is 1 or 0, `D_r` is dimensionless).
pub const FRAME_FIELDS: [(&str, &str); Outputs::FIELDS.len()] = Outputs::FIELDS;

/// Number of values in one frame.
pub const FRAME_LEN: usize = FRAME_FIELDS.len();

/// One frame: the [`Outputs`] in the order of [`FRAME_FIELDS`].
pub type Frame = [f64; FRAME_LEN];

/// The outputs as a frame.
pub fn frame(o: &Outputs) -> Frame {
    o.to_array()
}

/// Most points [`Runner::reference_path`] returns.
pub const MAX_PATH_POINTS: f64 = 1e6;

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

    /// Changes the gains from now on; clears a stop, so that a run halted
    /// at the margin can go on with a safer gain.
    pub fn set_gains(&mut self, gains: Gains) -> Result<(), WebError> {
        self.sim.set_gains(gains)?;
        self.config.gains = gains;
        self.refresh();
        Ok(())
    }

    /// Changes the body-frame disturbance `[X, Y, N]` (N, N, N m) from now on.
    pub fn set_disturbance(&mut self, d: [f64; 3]) -> Result<(), WebError> {
        self.sim.set_disturbance(d)?;
        self.config.disturbance = d;
        self.refresh();
        Ok(())
    }

    /// Changes the earth-fixed ocean current from now on (speed m/s,
    /// direction rad). The state, and so the velocity over the ground, is
    /// kept: the velocity relative to the water changes at once
    /// (docs/current.md section 3).
    pub fn set_current(&mut self, c: Current) -> Result<(), WebError> {
        self.sim.set_current(c)?;
        self.config.current = c;
        self.refresh();
        Ok(())
    }

    /// Turns thruster saturation on or off from now on.
    pub fn set_saturation(&mut self, on: bool) -> Result<(), WebError> {
        let th = auv_core::Thrusters {
            saturate: on,
            ..self.sim.scenario().thrusters
        };
        self.sim.set_thrusters(th)?;
        self.config.saturate = on;
        self.refresh();
        Ok(())
    }

    /// Changes the tuning and bounds of the compensated law's observer from
    /// now on (its state is kept); no effect on the paper's law.
    pub fn set_observer(&mut self, g: ObserverGains) -> Result<(), WebError> {
        self.sim.set_observer(g)?;
        self.config.observer = g;
        self.refresh();
        Ok(())
    }

    /// Switches to another control law (one of
    /// [`crate::names::CONTROLLERS`]) and resets, keeping the scenario,
    /// gains, observer tuning, disturbance, current and saturation.
    pub fn set_controller(&mut self, mode: ControlMode) -> Result<(), WebError> {
        if mode == ControlMode::OpenLoop {
            return Err(WebError::UnknownController(mode.name().into()));
        }
        self.configure(Config {
            controller: mode,
            ..self.config.clone()
        })
    }

    /// Switches to another of the core's reference trajectories and resets,
    /// keeping every other setting but a waypoint mission, which it ends.
    pub fn set_scenario(&mut self, preset: &'static Preset) -> Result<(), WebError> {
        self.configure(Config {
            scenario: preset,
            waypoints: None,
            ..self.config.clone()
        })
    }

    /// Tracks the waypoint mission `mission` (`None`: the scenario's
    /// trajectory again) and resets, keeping every other setting. On a
    /// refusal (the core's, by name and waypoint index) the run is left as
    /// it was.
    pub fn set_waypoints(&mut self, mission: Option<Mission>) -> Result<(), WebError> {
        self.configure(Config {
            waypoints: mission,
            ..self.config.clone()
        })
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
        if !(dt.is_finite() && dt > 0.0 && duration / dt <= MAX_PATH_POINTS) {
            return Err(auv_core::ParamError::new(
                "dt",
                dt,
                "must be positive and give at most 1e6 points",
            )
            .into());
        }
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

/// What the page draws of a mission before it runs it ([`plan`]).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Plan {
    /// The reference position `(x_d, y_d)` (m) every `dt` seconds from 0 to
    /// the arrival at the last waypoint, that last point included, flat
    /// `[x0, y0, x1, y1, ...]`.
    pub path: Vec<f64>,
    /// When the reference passes the last waypoint, s.
    pub arrival_time: f64,
    /// The turn radius in use (the default at the cruise speed if none was
    /// given), m.
    pub turn_radius: f64,
}

/// The planned path of `mission`, sampled every `dt` seconds up to its
/// arrival at the last waypoint; refused as the core refuses the mission,
/// or `dt` when it is not positive or gives more than [`MAX_PATH_POINTS`].
pub fn plan(mission: &Mission, dt: f64) -> Result<Plan, WebError> {
    let m = mission.build()?;
    let arrival = m.arrival_time();
    if !(dt.is_finite() && dt > 0.0 && arrival / dt <= MAX_PATH_POINTS) {
        return Err(auv_core::ParamError::new(
            "dt",
            dt,
            "must be positive and give at most 1e6 points",
        )
        .into());
    }
    let n = (arrival / dt).ceil() as u64;
    let mut path = Vec::with_capacity(2 * (n as usize + 1));
    for i in 0..=n {
        path.extend_from_slice(&m.sample((i as f64 * dt).min(arrival)).p);
    }
    Ok(Plan {
        path,
        arrival_time: arrival,
        turn_radius: m.turn_radius(),
    })
}

/// `round(x)` as a count, for a non-negative `x` known to be at most 1e8
/// ([`Config::to_scenario`] refuses longer runs).
fn steps_in(x: f64) -> u64 {
    (x + 0.5) as u64
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::preset;
    use crate::error::ErrorFields;
    use auv_core::Scenario;

    fn field(name: &str) -> usize {
        FRAME_FIELDS.iter().position(|(n, _)| *n == name).unwrap()
    }

    #[test]
    fn frames_follow_the_core_step_for_step() {
        let mut r = Runner::new(Config::default()).unwrap();
        assert_eq!(r.total_steps(), 50_000);
        assert_eq!(r.take_frames().len(), FRAME_LEN);
        assert_eq!(r.step(25).unwrap(), 25);
        let frames = r.take_frames();
        // Recorded at steps 10 and 20.
        assert_eq!(frames.len(), 2 * FRAME_LEN);
        assert!((frames[field("t") + FRAME_LEN] - 0.2).abs() < 1e-12);
        // The state and the current frame are those of the core at
        // t = 0.25 s, between two recorded frames.
        let mut sim = Simulation::new(Scenario::circle()).unwrap();
        for _ in 0..25 {
            sim.step().unwrap();
        }
        assert_eq!(r.simulation().state(), sim.state());
        assert_eq!(r.current(), &frame(&sim.outputs().unwrap()));
        assert!((r.current()[field("t")] - 0.25).abs() < 1e-12);
        assert!(r.take_frames().is_empty());
    }

    #[test]
    fn run_stops_at_the_duration_and_records_the_last_frame() {
        let cfg = Config {
            duration: 1.234,
            record_every: 50,
            ..Config::default()
        };
        let mut r = Runner::new(cfg).unwrap();
        assert_eq!(r.total_steps(), 123);
        assert_eq!(r.step(1000).unwrap(), 123);
        assert!(r.finished());
        assert_eq!(r.step(10).unwrap(), 0);
        // Frames at t = 0, 0.5, 1.0 and the end, 1.23 s.
        let f = r.take_frames();
        let times: Vec<f64> = f.chunks(FRAME_LEN).map(|c| c[0]).collect();
        assert_eq!(times.len(), 4);
        assert!((times[3] - 1.23).abs() < 1e-12, "{times:?}");
    }

    #[test]
    fn circle_converges_through_the_wrapper() {
        let mut r = Runner::new(Config::default()).unwrap();
        while !r.finished() {
            r.step(10_000).unwrap();
        }
        let c = r.current();
        assert_eq!(c[field("t")], 500.0);
        assert!(c[field("pos_error")] < 1e-9, "{}", c[field("pos_error")]);
        // Steady circle at 1 m/s: the reference speed, crab angle -1.44 deg.
        assert!((c[field("u")] - 1.0).abs() < 1e-3);
        assert!((c[field("heading_error")].to_degrees() + 1.44).abs() < 0.01);
    }

    #[test]
    fn printed_gains_stop_at_the_margin_and_stay_stopped() {
        let cfg = Config {
            gains: Gains::AS_PRINTED,
            ..Config::default()
        };
        let mut r = Runner::new(cfg).unwrap();
        let e = r.step(10_000).unwrap_err();
        assert_eq!(e.kind(), "margin");
        assert!(e.to_string().contains("D_r"), "{e}");
        // The bound the page advises from is a field, the one the text shows.
        let ErrorFields::Margin(m) = e.fields() else {
            panic!("{e:?}")
        };
        assert_eq!(m.k2, 2.0);
        // D_r = 1 - K2 / bound: just below the 0.1 threshold, K2 = 0.9 bound.
        assert!((1.0 - m.k2 / m.k2_bound - m.value).abs() < 1e-9, "{m:?}");
        assert!(m.value < m.threshold);
        assert!(e
            .to_string()
            .contains(&format!("= {:.4}, a bound", m.k2_bound)));
        // docs/paper-notes.md section 3: stops at t = 34.0 s.
        let t = r.time();
        assert!((t - 34.0).abs() < 0.05, "{t}");
        assert!((r.current()[field("t")] - t).abs() < 1e-12);
        assert!(r.current()[field("D_r")] < 0.11);
        // Sticky until the gains change.
        assert_eq!(r.step(1).unwrap_err(), e);
        assert_eq!(r.time(), t);
        r.set_gains(Gains::DEFAULT).unwrap();
        assert!(r.error().is_none());
        assert_eq!(r.step(100).unwrap(), 100);
    }

    /// Regression: a stop right after a recorded frame, and each retry at
    /// the same gains, recorded the last good state again.
    #[test]
    fn a_stop_records_no_state_twice() {
        for k2 in [2.0, 2.013] {
            let gains = Gains {
                k2,
                ..Gains::AS_PRINTED
            };
            let mut r = Runner::new(Config {
                gains,
                ..Config::default()
            })
            .unwrap();
            assert!(r.step(10_000).is_err());
            for _ in 0..3 {
                r.set_gains(gains).unwrap();
                assert!(r.step(10).is_err());
            }
            let times: Vec<f64> = r.take_frames().chunks(FRAME_LEN).map(|c| c[0]).collect();
            assert!(
                times.windows(2).all(|w| w[0] < w[1]),
                "K2 = {k2}: {:?}",
                &times[times.len() - 3..]
            );
        }
    }

    #[test]
    fn changes_take_effect_and_bad_ones_are_refused_by_name() {
        let mut r = Runner::new(Config::default()).unwrap();
        r.step(6000).unwrap();
        let before = r.current()[field("tau_u")];
        r.set_disturbance([5.0, 5.0, 2.0]).unwrap();
        r.step(2000).unwrap();
        // +5 N of surge disturbance: the law needs less thrust.
        assert!(r.current()[field("tau_u")] < before - 2.0);
        let e = r.set_disturbance([0.0, f64::INFINITY, 0.0]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid tau_dis_v = inf: must be a finite number"
        );
        assert_eq!(r.config().disturbance, [5.0, 5.0, 2.0]);
        let e = r
            .set_gains(Gains {
                c3: 0.0,
                ..Gains::DEFAULT
            })
            .unwrap_err();
        assert_eq!(
            e.fields(),
            ErrorFields::Param {
                param: "C3",
                value: 0.0,
                reason: "gain must be positive",
                index: None
            }
        );
        assert!(e.to_string().starts_with("invalid C3 = 0"));
        r.set_saturation(true).unwrap();
        assert!(r.simulation().scenario().thrusters.saturate);
        r.set_scenario(preset("sinusoid").unwrap()).unwrap();
        assert_eq!(r.config().scenario.name, "sinusoid");
        assert_eq!(r.time(), 0.0);
        assert_eq!(r.config().disturbance, [5.0, 5.0, 2.0]);
        assert!(r.config().saturate);
    }

    fn run_to_end(config: Config) -> Runner {
        let mut r = Runner::new(config).unwrap();
        while !r.finished() {
            r.step(10_000).unwrap();
        }
        r
    }

    #[test]
    fn the_compensated_law_removes_the_steady_error_of_the_paper_disturbance() {
        let disturbed = Config::default().with_paper_disturbance();
        let paper = run_to_end(disturbed.clone());
        let comp = run_to_end(Config {
            controller: ControlMode::Compensated,
            ..disturbed
        });
        let e = |r: &Runner| r.current()[field("pos_error")];
        assert!(e(&paper) > 0.5, "paper's law: {}", e(&paper));
        assert!(e(&comp) < 0.01, "compensated: {}", e(&comp));
        // The observer's estimates are frame values; the surge and yaw ones
        // have found the disturbance, the paper's law reports 0.
        let hat = |r: &Runner, n: &str| r.current()[field(n)];
        assert!((hat(&comp, "tau_dis_u_hat") - 5.0).abs() < 0.05);
        assert!((hat(&comp, "tau_dis_r_hat") - 2.0).abs() < 0.05);
        assert_eq!(hat(&paper, "tau_dis_v_hat"), 0.0);
    }

    #[test]
    fn controller_and_observer_change_through_the_runner() {
        let mut r = Runner::new(Config::default().with_paper_disturbance()).unwrap();
        r.step(100).unwrap();
        r.set_controller(ControlMode::Compensated).unwrap();
        assert_eq!(r.time(), 0.0);
        assert_eq!(r.simulation().scenario().mode, ControlMode::Compensated);
        assert_eq!(r.config().disturbance, [5.0, 5.0, 2.0]);
        let e = r.set_controller(ControlMode::OpenLoop).unwrap_err();
        assert_eq!(e.kind(), "config");
        assert_eq!(r.config().controller, ControlMode::Compensated);
        let g = ObserverGains {
            l: 1.0,
            ..ObserverGains::DEFAULT
        };
        r.set_observer(g).unwrap();
        assert_eq!(r.simulation().scenario().observer, g);
        let e = r
            .set_observer(ObserverGains {
                max_force: -1.0,
                ..g
            })
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid dis_max_force = -1: must be positive"
        );
        assert_eq!(r.config().observer, g);
    }

    /// A current of `speed` (m/s) towards +y, across the straight line.
    fn beam(speed: f64) -> Current {
        Current::new(speed, core::f64::consts::FRAC_PI_2)
    }

    #[test]
    fn frames_carry_the_relative_velocity_crab_angle_and_current_estimate() {
        let names: Vec<&str> = ["u_r", "v_r", "crab_angle", "current_x_hat", "current_y_hat"]
            .into_iter()
            .filter(|n| FRAME_FIELDS.iter().any(|f| f.0 == *n))
            .collect();
        assert_eq!(
            names,
            ["u_r", "v_r", "crab_angle", "current_x_hat", "current_y_hat"]
        );
        assert_eq!(FRAME_FIELDS[FRAME_LEN - 1].0, "saturated");
        assert_eq!(FRAME_FIELDS[field("crab_angle")].1, "rad");
        assert_eq!(FRAME_FIELDS[field("current_y_hat")].1, "m/s");
    }

    #[test]
    fn a_beam_current_on_the_straight_line_sets_the_vehicle_crabbing() {
        let config = Config {
            scenario: preset("straight").unwrap(),
            current: beam(0.2),
            ..Config::default()
        };
        let paper = run_to_end(config.clone());
        let comp = run_to_end(Config {
            controller: ControlMode::Compensated,
            ..config
        });
        for r in [&paper, &comp] {
            let at = |n: &str| r.current()[field(n)];
            // At 1 m/s along x over the ground, through water that moves at
            // 0.2 m/s along y: the bow points into the current, along
            // (1, -0.2) (pure surge through the water), so the course leads
            // the heading by atan(0.2) = 11.31 deg and u_r = |(1, -0.2)|.
            assert!(
                (at("crab_angle") - 0.2f64.atan()).abs() < 1e-6,
                "{}",
                at("crab_angle").to_degrees()
            );
            assert!((at("u_r") - 1.04f64.sqrt()).abs() < 1e-6, "{}", at("u_r"));
            assert!(at("v_r").abs() < 1e-6, "{}", at("v_r"));
        }
        // The paper's law holds the line 2.1 m down-current; the compensated
        // law runs in the estimated water and stays on it.
        let e = |r: &Runner| r.current()[field("pos_error")];
        assert!((e(&paper) - 2.1).abs() < 0.01, "paper's law: {}", e(&paper));
        assert!(e(&comp) < 1e-3, "compensated: {}", e(&comp));
        assert_eq!(paper.current()[field("current_y_hat")], 0.0);
    }

    #[test]
    fn the_compensated_law_estimates_the_current_on_the_circle() {
        // On the circle the heading turns, which tells the earth-fixed
        // current from a body force (docs/compensated.md): the estimate
        // finds 0.2 m/s towards +y.
        let r = run_to_end(Config {
            controller: ControlMode::Compensated,
            current: beam(0.2),
            ..Config::default()
        });
        let at = |n: &str| r.current()[field(n)];
        assert!(at("current_x_hat").abs() < 0.005, "{}", at("current_x_hat"));
        assert!(
            (at("current_y_hat") - 0.2).abs() < 0.005,
            "{}",
            at("current_y_hat")
        );
        assert!(at("pos_error") < 1e-3, "{}", at("pos_error"));
    }

    #[test]
    fn the_current_changes_during_a_run_and_keeps_the_state() {
        let mut r = Runner::new(Config::default()).unwrap();
        r.step(6000).unwrap();
        let (state, before) = (*r.simulation().state(), *r.current());
        assert_eq!(before[field("u_r")], before[field("u")]);
        // 0.3 m/s towards -x, from t = 60 s on.
        let c = Current::new(0.3, core::f64::consts::PI);
        r.set_current(c).unwrap();
        assert_eq!(r.simulation().state(), &state);
        assert_eq!(r.time(), 60.0);
        assert_eq!(r.config().current, c);
        assert_eq!(r.simulation().scenario().current, c);
        // The velocity over the ground is kept; that through the water
        // changes by the current in the body frame (K1): the water moving
        // at (-0.3, 0) over the ground is (-0.3 cos psi, 0.3 sin psi) in
        // the body, so u_r = u + 0.3 cos psi, v_r = v - 0.3 sin psi.
        let now = r.current();
        let psi = now[field("psi")];
        assert_eq!(now[field("u")], before[field("u")]);
        let u_r = now[field("u")] + 0.3 * psi.cos();
        let v_r = now[field("v")] - 0.3 * psi.sin();
        assert!((now[field("u_r")] - u_r).abs() < 1e-12, "{u_r}");
        assert!((now[field("v_r")] - v_r).abs() < 1e-12, "{v_r}");
        // A current faster than the vehicle is refused by name; the one in
        // use stays.
        let e = r.set_current(beam(3.0)).unwrap_err();
        assert_eq!(
            e.fields(),
            ErrorFields::Param {
                param: "current_speed",
                value: 3.0,
                reason: "must be at most 2 m/s, the vehicle's rated speed",
                index: None
            }
        );
        let e = r.set_current(Current::new(0.1, f64::INFINITY)).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("invalid current_direction = inf: must be a finite number"),
            "{e}"
        );
        assert_eq!(r.config().current, c);
        assert_eq!(r.simulation().scenario().current, c);
        // It goes on in the new water, and a reset, another law or another
        // scenario keep it.
        assert_eq!(r.step(100).unwrap(), 100);
        r.reset();
        assert_eq!(r.simulation().scenario().current, c);
        r.set_controller(ControlMode::Compensated).unwrap();
        assert_eq!(r.simulation().scenario().current, c);
        r.set_scenario(preset("sinusoid").unwrap()).unwrap();
        assert_eq!(r.simulation().scenario().current, c);
    }

    #[test]
    fn reference_path_is_the_core_trajectory() {
        let r = Runner::new(Config::default()).unwrap();
        let p = r.reference_path(0.5).unwrap();
        assert_eq!(p.len(), 2 * 1001);
        // End of the acceleration phase (s = 50): (25, 0).
        assert_eq!((p[200], p[201]), (25.0, 0.0));
        // Circle of radius 25 m about (25, -25).
        for xy in p[202..].chunks(2) {
            assert!((((xy[0] - 25.0).powi(2) + (xy[1] + 25.0).powi(2)).sqrt() - 25.0).abs() < 1e-9);
        }
        assert_eq!(r.reference_path(0.0).unwrap_err().kind(), "param");
        assert!(r.reference_path(1e-5).is_err());
    }

    fn mission(points: &[[f64; 2]]) -> Mission {
        Mission {
            points: points.to_vec(),
            ..Mission::default()
        }
    }

    /// The survey's waypoints, as the page's editor starts from them.
    fn survey() -> Mission {
        mission(auv_core::Waypoints::survey().points())
    }

    #[test]
    fn a_mission_is_tracked_like_the_core_tracks_it() {
        let config = Config {
            waypoints: Some(survey()),
            duration: 900.0,
            ..Config::default()
        };
        let mut r = Runner::new(config).unwrap();
        let mut sim =
            Simulation::with_waypoints(Scenario::circle(), auv_core::Waypoints::survey()).unwrap();
        assert_eq!(r.leg(), 1);
        let mut worst: f64 = 0.0;
        while !r.finished() {
            r.step(1000).unwrap();
            worst = worst.max(r.current()[field("pos_error")]);
        }
        for _ in 0..90_000 {
            sim.step().unwrap();
        }
        assert_eq!(r.simulation().state(), sim.state());
        // docs/waypoints.md section 5: 8.5e-8 m over the survey.
        assert!(worst < 1e-6, "{worst}");
        // At 900 s the reference is past the last waypoint (826.7 s), on
        // the last leg.
        assert_eq!(r.leg(), 11);
        // The run's reference path is the mission's: it starts on the first
        // waypoint, and at 60 s it is at the end of the start, x = 0.
        let path = r.reference_path(1.0).unwrap();
        assert_eq!(path.len(), 2 * 901);
        assert_eq!([path[0], path[1]], [-34.8, 0.0].map(|v: f64| v));
        assert!(path[120].abs() < 1e-9 && path[121] == 0.0, "{}", path[120]);
    }

    #[test]
    fn the_plan_ends_on_the_last_waypoint() {
        let m = mission(&[[0.0, 0.0], [100.0, 0.0], [100.0, 60.0]]);
        let p = plan(&m, 0.5).unwrap();
        let n = p.path.len();
        assert_eq!([p.path[0], p.path[1]], [0.0, 0.0]);
        let last = [p.path[n - 2], p.path[n - 1]];
        assert!(
            (last[0] - 100.0).abs() < 1e-9 && (last[1] - 60.0).abs() < 1e-9,
            "{last:?}"
        );
        let built = m.build().unwrap();
        assert_eq!(p.arrival_time, built.arrival_time());
        assert_eq!(n / 2, (p.arrival_time / 0.5).ceil() as usize + 1);
        assert!((p.turn_radius - 5.7408).abs() < 1e-4);
        // The corner is cut: no sample comes closer to (100, 0) than the
        // pass distance less the sampling's chord error.
        let pass = built.pass_distance(1);
        let closest = p
            .path
            .chunks(2)
            .map(|q| ((q[0] - 100.0).powi(2) + q[1].powi(2)).sqrt())
            .fold(f64::INFINITY, f64::min);
        assert!(
            closest > 0.95 * pass && closest < 1.05 * pass,
            "{closest} {pass}"
        );
        let e = plan(&m, 0.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid dt = 0: must be positive and give at most 1e6 points"
        );
    }

    #[test]
    fn a_refused_mission_leaves_the_run_as_it_was() {
        let mut r = Runner::new(Config::default()).unwrap();
        r.step(100).unwrap();
        let state = *r.simulation().state();
        let e = r
            .set_waypoints(Some(mission(&[[0.0, 0.0], [100.0, 0.0], [100.5, 0.0]])))
            .unwrap_err();
        assert_eq!(
            e.fields(),
            ErrorFields::Param {
                param: "waypoints",
                value: 0.5,
                reason: e_reason(&e),
                index: Some(2),
            }
        );
        assert_eq!(*r.simulation().state(), state);
        assert_eq!(r.steps(), 100);
        assert_eq!(r.config().waypoints, None);
        let e = plan(&mission(&[[0.0, 0.0], [100.0, 0.0], [100.5, 0.0]]), 1.0).unwrap_err();
        assert!(matches!(
            e.fields(),
            ErrorFields::Param { index: Some(2), .. }
        ));
        // Accepted: the run restarts on the mission; a preset ends it.
        r.set_waypoints(Some(survey())).unwrap();
        assert_eq!(r.steps(), 0);
        assert_eq!(r.simulation().state()[1], 0.0);
        // On the first waypoint (-34.8, 0), less eq. (10)'s offset.
        let eps = r.simulation().plant().coefficients().eps();
        assert!(
            (r.simulation().state()[0] - (-34.8 - eps)).abs() < 1e-9,
            "{}",
            r.simulation().state()
        );
        assert_eq!(r.leg(), 1);
        r.set_scenario(preset("sinusoid").unwrap()).unwrap();
        assert_eq!(r.config().waypoints, None);
        assert_eq!(r.leg(), 0);
        // A change of law keeps the mission.
        r.set_waypoints(Some(survey())).unwrap();
        r.set_controller(ControlMode::Compensated).unwrap();
        assert_eq!(r.config().waypoints, Some(survey()));
        assert!(r.simulation().waypoints().is_some());
    }

    fn e_reason(e: &WebError) -> &'static str {
        match e.fields() {
            ErrorFields::Param { reason, .. } => reason,
            _ => "",
        }
    }
}

//! What the page changes during a run of a [`Runner`]: the gains, the
//! disturbance, the current, the saturation and the observer's tuning from
//! now on (the state is kept, a stop cleared), and the control law, the
//! scenario and the waypoint mission, each of which resets the run.

use auv_core::{ControlMode, Current, Gains, ObserverGains, Preset, Thrusters};

use super::Runner;
use crate::config::{Config, Mission};
use crate::error::WebError;

impl Runner {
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
        let th = Thrusters {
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
}

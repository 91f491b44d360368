//! What changes a running simulation from outside: its clock and state
//! (restored from a save) and its settings (gains, disturbance, thrusters,
//! observer, open-loop controls).

use crate::controller::Gains;
use crate::error::ParamError;
use crate::observer::ObserverGains;
use crate::thruster::Thrusters;

use super::scenario::finite;
use super::{Simulation, State, STATE_NAMES};

/// The clock and state of a [`Simulation`]: time is
/// `t_offset + steps * step`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Snapshot {
    /// Time at which the current run of equal steps began, s.
    pub t_offset: f64,
    /// Steps taken since `t_offset`.
    pub steps: u64,
    /// State (see [`State`]).
    pub x: State,
}

impl Simulation {
    /// Replaces time and state (for restoring a saved state). Refuses
    /// non-finite values.
    pub fn set_state(&mut self, t: f64, x: State) -> Result<(), ParamError> {
        finite("time", t)?;
        for (i, v) in x.iter().enumerate() {
            if !v.is_finite() {
                return Err(ParamError::new(STATE_NAMES[i], *v, "state must be finite"));
            }
        }
        self.x = x;
        self.steps = 0;
        self.t_offset = t;
        self.current = None;
        Ok(())
    }

    /// The integrator's clock and state, for saving and restoring a run bit
    /// for bit.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            t_offset: self.t_offset,
            steps: self.steps,
            x: self.x,
        }
    }

    /// Restores what [`Simulation::snapshot`] saved. Refuses non-finite
    /// values.
    pub fn restore(&mut self, s: &Snapshot) -> Result<(), ParamError> {
        self.set_state(s.t_offset, s.x)?;
        self.steps = s.steps;
        Ok(())
    }

    /// Changes the gains (takes effect at the next step).
    pub fn set_gains(&mut self, gains: Gains) -> Result<(), ParamError> {
        gains.validate()?;
        if gains != self.controller.gains {
            self.current = None;
        }
        self.scenario.gains = gains;
        self.controller.gains = gains;
        Ok(())
    }

    /// Changes the body-frame disturbance `[X, Y, N]` (N, N, N m).
    pub fn set_disturbance(&mut self, d: [f64; 3]) -> Result<(), ParamError> {
        for (name, v) in ["tau_dis_u", "tau_dis_v", "tau_dis_r"].into_iter().zip(d) {
            finite(name, v)?;
        }
        if d.map(f64::to_bits) != self.scenario.disturbance.map(f64::to_bits) {
            self.current = None;
        }
        self.scenario.disturbance = d;
        Ok(())
    }

    /// Changes the thrusters (e.g. saturation on or off).
    pub fn set_thrusters(&mut self, th: Thrusters) -> Result<(), ParamError> {
        th.validate()?;
        if th != self.scenario.thrusters {
            self.current = None;
        }
        self.scenario.thrusters = th;
        Ok(())
    }

    /// Changes the observer tuning and bounds of the compensated law (takes
    /// effect at the next step; the observer's state is kept).
    pub fn set_observer(&mut self, g: ObserverGains) -> Result<(), ParamError> {
        g.validate()?;
        if g != self.scenario.observer {
            self.current = None;
        }
        self.scenario.observer = g;
        Ok(())
    }

    /// Sets the open-loop surge force (N) and yaw moment (N m) used in
    /// [`ControlMode::OpenLoop`].
    pub fn set_open_loop(&mut self, tau_u: f64, tau_r: f64) -> Result<(), ParamError> {
        finite("tau_u_in", tau_u)?;
        finite("tau_r_in", tau_r)?;
        let open_loop = [tau_u, tau_r];
        if open_loop.map(f64::to_bits) != self.open_loop.map(f64::to_bits) {
            self.current = None;
        }
        self.open_loop = open_loop;
        Ok(())
    }
}

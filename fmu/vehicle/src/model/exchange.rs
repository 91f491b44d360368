//! Model exchange of the AUV: the host's solver integrates the closed loop
//! of the core, [`auv_core::Simulation::rhs`], over its state
//! `[x, y, psi, u, v, r, delta, z_u, z_v, z_r, b_u, b_v, b_r, c_x, c_y]`
//! (the plant, the law's `delta`, and the disturbance observer of the
//! compensated law with its integral part and current estimate, constant
//! zero for the others).
//!
//! Discontinuities: the reference switches from the acceleration phase to
//! its shape at `startTime + accel_time`, a time event
//! (`fmi2NewDiscreteStates` gives it as `nextEventTime` until it has
//! passed). A waypoint mission has no such phase: its time events are the
//! joints of its reference instead ([`auv_core::Waypoints::joints`]: the
//! end of the constant acceleration, the end of the start, and the start
//! and end of each turn), where the reference is C3 but not smoother. On a
//! straight leg the closed loop holds `v` and `r` at exactly 0, where the
//! law's exact rates (the signs of `v` and `r` in the rates of eq. 9's
//! `beta` and `gamma`) jump as soon as the reference turns; a solver that
//! stepped into a turn unannounced would extrapolate the straight leg and
//! build its finite-difference Jacobian on that jump (entries of 5e8
//! where they are about 2 off it), with which CVode's Newton iteration
//! leaves `r` at the straight leg's 0 and accepts the step. Restarted at
//! the turn's start, it builds its Jacobian again as the vehicle turns.
//! The external reference (scenario = external) has no time event of
//! its own: its inputs are continuous-time inputs like the others, the
//! derivatives taking them as the reference and its derivatives at the
//! time in force (no extension; the host interpolates), and a jump in them
//! is the host's event.
//! Tunable parameters change only in event mode (the FMI layer
//! refuses them in continuous-time mode), so a solver restarts there; the
//! inputs (disturbance, current, open-loop thrust) are continuous-time
//! inputs that may be set at any time, the derivatives using the values in
//! force, a step in them being the host's event (a current the host ramps
//! adds a rate of its own that the derivatives leave out, docs/current.md
//! section 3); the
//! thrusters' saturation clips the thrust, which stays
//! continuous in the state, so it needs no event. When the law's margin is
//! violated, `fmi2GetDerivatives` (and `fmi2GetReal` of a derivative or an
//! output) returns `fmi2Discard` with the message of co-simulation: the
//! standard's answer for a right-hand side outside its domain, on which a
//! solver should try a smaller step. The instance stays in its state, so a
//! variable-step solver that probed a trial state beyond the margin can go
//! on from an accepted one; along a solution that really crosses the margin
//! every later evaluation is discarded the same way.

use auv_core::fmt::Num;
use auv_core::sim::{State, STATE_NAMES};
use auv_core::{SimError, Simulation};

use super::values::param_error;
use super::AuvModel;
use crate::table::vr;
use fmi_layer::base::{
    error::{FmuError, Severity},
    model::{CompletedStep, EventInfo},
};

impl AuvModel {
    /// The simulation, built from the values set so far before
    /// initialization ends (as for the outputs).
    fn sim_now(&mut self) -> Result<&mut Simulation, FmuError> {
        if self.sim.is_none() {
            self.sim = Some(Self::simulation(&self.values)?);
        }
        self.sim
            .as_mut()
            .ok_or_else(|| FmuError::fatal("no simulation (internal error)"))
    }

    /// Moves the simulation to time `t` (s) and state `x`.
    fn me_place(&mut self, t: f64, x: State) -> Result<(), FmuError> {
        let s = t - self.start_time;
        self.sim_now()?
            .set_state(s, x)
            .map_err(|e| param_error(&e))?;
        // The inputs in force are the reference at this time (tau = 0).
        if let Some(sim) = self.sim.as_mut() {
            Self::anchor_reference(sim, &self.values)?;
        }
        self.time = t;
        self.outputs_fresh = false;
        Ok(())
    }

    /// `fmi2SetTime`.
    pub(super) fn me_set_time(&mut self, t: f64) -> Result<(), FmuError> {
        let x = *self.sim_now()?.state();
        self.me_place(t, x)
    }

    /// `fmi2SetContinuousStates`.
    pub(super) fn me_set_states(&mut self, x: &[f64]) -> Result<(), FmuError> {
        self.me_place(self.time, State::from_column_slice(x))
    }

    /// `fmi2GetContinuousStates`.
    pub(super) fn me_states(&mut self, out: &mut [f64]) -> Result<(), FmuError> {
        out.copy_from_slice(self.sim_now()?.state().as_slice());
        Ok(())
    }

    /// The closed loop's derivative at the current time and state.
    pub(super) fn me_rhs(&mut self) -> Result<State, FmuError> {
        let t = self.time;
        let sim = self.sim_now()?;
        let dx = sim.rhs(sim.time(), sim.state()).map_err(|e| {
            FmuError::discard(format!(
                "{} (scenario time; the derivatives at t = {} were not computed)",
                SimError::Control(e),
                Num(t)
            ))
        })?;
        if let Some(i) = dx.iter().position(|v| !v.is_finite()) {
            return Err(FmuError::failed(format!(
                "the state diverged at t = {}: the derivative of {} is {}",
                Num(t),
                STATE_NAMES[i],
                Num(dx[i])
            )));
        }
        Ok(dx)
    }

    /// The local `vr` (a state that is not an output, or a state
    /// derivative).
    pub(super) fn me_local(&mut self, vr: u32) -> Result<f64, FmuError> {
        if let Some(k) = vr::DERIVATIVES.iter().position(|&d| d == vr) {
            // A diverged state is the derivatives' failure, not this
            // getter's: refused here, the instance stays as it is.
            let dx = self.me_rhs().map_err(|e| match e.severity {
                Severity::Discard => e,
                _ => FmuError::refused(e.message),
            })?;
            return Ok(dx[k]);
        }
        let k = vr::STATES
            .iter()
            .position(|&s| s == vr)
            .ok_or_else(|| FmuError::fatal(format!("local {vr} is no state (internal error)")))?;
        Ok(self.sim_now()?.state()[k])
    }

    /// `fmi2CompletedIntegratorStep`: no event is due between time events
    /// (`nextEventTime` gives those); the warning of co-simulation when a
    /// thruster has just reached its limit. Outputs that cannot be computed
    /// at this point (beyond the margin) give no warning: the next
    /// evaluation of the derivatives reports the margin.
    pub(super) fn me_completed_step(&mut self) -> Result<CompletedStep, FmuError> {
        let warnings = match self.saturation_warning() {
            Ok(w) => w.into_iter().collect(),
            Err(e) if e.severity == Severity::Discard => Vec::new(),
            Err(e) => return Err(e),
        };
        Ok(CompletedStep {
            enter_event_mode: false,
            warnings,
        })
    }

    /// `fmi2GetDerivatives`.
    pub(super) fn me_derivatives(&mut self, out: &mut [f64]) -> Result<(), FmuError> {
        out.copy_from_slice(self.me_rhs()?.as_slice());
        Ok(())
    }

    /// `fmi2NewDiscreteStates`: the next time event still ahead of the
    /// time, if any: the end of the acceleration phase, or on a waypoint
    /// mission the next joint of its reference (see the module
    /// documentation).
    pub(super) fn me_event_info(&self) -> EventInfo {
        let ahead = |t: f64| self.time < t - 1e-9 * t.abs().max(1.0);
        let next_event_time = match self.sim.as_ref().and_then(Simulation::waypoints) {
            // The host's inputs carry the external reference's events.
            None if self.values.external() => None,
            Some(mission) => mission
                .joints()
                .map(|s| self.start_time + s)
                .find(|&t| ahead(t)),
            None => {
                let end = self.start_time + self.values.real(vr::ACCEL_TIME);
                ahead(end).then_some(end)
            }
        };
        EventInfo {
            next_event_time,
            terminate: false,
        }
    }
}

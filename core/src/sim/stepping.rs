//! How a simulation advances in time: RK4 steps of the closed loop, on the
//! step grid or in equal substeps, and runs to an end time, at most
//! [`MAX_STEPS`] steps at a time.

use crate::error::{ControlError, ParamError, SimError};
use crate::integrator::{rk4_from_first_stage, Rhs};
use crate::reference::frame::PathFrame;

use super::evaluation::Kept;
use super::outputs::Outputs;
use super::scenario::finite;
use super::simulation::Simulation;
use super::state::{State, STATE_LEN};

/// Most RK4 steps one call of [`Simulation::advance`] or one scenario may
/// take (10⁸, about a minute of computing); more is refused, not run.
pub const MAX_STEPS: f64 = 1e8;

/// The closed loop as the right-hand side of the RK4 stages after the
/// first, with the reference sampled at their times.
struct Stages<'a> {
    sim: &'a Simulation,
    mid: &'a Stage,
    end: &'a Stage,
}

impl Rhs<STATE_LEN> for Stages<'_> {
    type Error = ControlError;

    #[inline(always)]
    fn eval(&mut self, t: f64, x: &State) -> Result<State, ControlError> {
        let fresh;
        let frame = if t.to_bits() == self.mid.t.to_bits() {
            &self.mid.frame
        } else if t.to_bits() == self.end.t.to_bits() {
            &self.end.frame
        } else {
            fresh = self.sim.frame(t);
            &fresh
        };
        self.sim.stage(t, frame, x)
    }
}

/// The reference frame at one stage time of RK4.
#[derive(Clone, Copy, Debug)]
struct Stage {
    /// Time, s.
    t: f64,
    frame: PathFrame,
}

impl Stage {
    fn at(sim: &Simulation, t: f64) -> Self {
        Self {
            t,
            frame: sim.frame(t),
        }
    }
}

impl Simulation {
    /// One RK4 step of `h` from `(t, self.x)` whose first stage `k1` is
    /// known, given the reference at `t + h/2` (sampled once for the two
    /// stages there) and at `t + h`.
    fn rk4_step(
        &self,
        t: f64,
        h: f64,
        k1: &State,
        mid: &Stage,
        end: &Stage,
    ) -> Result<State, SimError> {
        let mut stages = Stages {
            sim: self,
            mid,
            end,
        };
        let next = rk4_from_first_stage(&mut stages, t, &self.x, k1, h)?;
        if next.iter().all(|v| v.is_finite()) {
            Ok(next)
        } else {
            Err(SimError::Diverged { t })
        }
    }

    /// One RK4 step of `h` from `(t, self.x)`, after which the time will
    /// read `t_next` (s). On success the state is replaced and the closed
    /// loop evaluated there (kept for the outputs and the next step).
    fn step_from(&mut self, t: f64, h: f64, t_next: f64) -> Result<(), SimError> {
        let k1 = match self.kept_at(t) {
            Some(kept) => kept.as_ref().map_err(|e| *e)?.x_dot,
            None => self.rhs(t, &self.x)?,
        };
        let mid = Stage::at(self, t + 0.5 * h);
        let end = Stage::at(self, t + h);
        let next = self.rk4_step(t, h, &k1, &mid, &end)?;
        let fresh;
        let frame = if t_next.to_bits() == end.t.to_bits() {
            &end.frame
        } else {
            fresh = self.frame(t_next);
            &fresh
        };
        self.x = next;
        self.kept = Some(Kept {
            t: t_next,
            x: next,
            eval: self.eval(t_next, frame, &next),
        });
        Ok(())
    }

    /// One internal RK4 step of `scenario.step`. On error the state is
    /// left as it was.
    pub fn step(&mut self) -> Result<(), SimError> {
        let (t, h) = (self.time(), self.scenario.step);
        let t_next = self.t_offset + (self.steps + 1) as f64 * h;
        self.step_from(t, h, t_next)?;
        self.steps += 1;
        Ok(())
    }

    /// Advances by `dt` (s) in `ceil(dt / step)` equal RK4 substeps of at
    /// most `scenario.step`. On error the state is that after the last
    /// successful substep and the error is returned.
    pub fn advance(&mut self, dt: f64) -> Result<(), SimError> {
        finite("dt", dt)?;
        if dt < 0.0 {
            return Err(ParamError::new("dt", dt, "must not be negative").into());
        }
        let h0 = self.scenario.step;
        let ratio = dt / h0;
        if ratio > MAX_STEPS {
            return Err(ParamError::new(
                "dt",
                dt,
                "needs more than 1e8 internal steps in one call; advance in smaller pieces",
            )
            .into());
        }
        let nearest = libm::round(ratio);
        if libm::fabs(ratio - nearest) <= 1e-9 * nearest.max(1.0) {
            // A whole number of internal steps: keep the exact step grid.
            for _ in 0..nearest as u64 {
                self.step()?;
            }
            return Ok(());
        }
        let n = libm::ceil(ratio).max(1.0) as u64;
        let h = dt / n as f64;
        let t_start = self.time();
        for i in 0..n {
            let t = t_start + i as f64 * h;
            // The time the next substep starts from, or that of the end.
            let t_next = if i + 1 == n {
                t_start + dt
            } else {
                t_start + (i + 1) as f64 * h
            };
            self.step_from(t, h, t_next)?;
            self.t_offset = t + h;
            self.steps = 0;
        }
        self.t_offset = t_start + dt;
        Ok(())
    }

    /// Runs from the current time to time `t_end` (s), calling `record`
    /// with the outputs before the first step and after every step. Stops
    /// at the first error. `t_end` is refused (as `t_end`) when it is not
    /// finite or needs more than [`MAX_STEPS`] steps.
    pub fn run_until(
        &mut self,
        t_end: f64,
        mut record: impl FnMut(&Outputs),
    ) -> Result<(), SimError> {
        finite("t_end", t_end)?;
        let n = libm::round((t_end - self.time()) / self.scenario.step);
        if n > MAX_STEPS {
            return Err(ParamError::new(
                "t_end",
                t_end,
                "needs more than 1e8 internal steps; raise step or shorten the run",
            )
            .into());
        }
        record(&self.outputs()?);
        for _ in 0..n.max(0.0) as u64 {
            self.step()?;
            record(&self.outputs()?);
        }
        Ok(())
    }
}

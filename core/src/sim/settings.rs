//! What changes a running simulation from outside: its clock and state
//! (restored from a save, [`Snapshot`]) and its settings (gains,
//! disturbance, current, thrusters, observer, the external reference's
//! segment, open-loop controls), each dropping the kept evaluation only
//! when it changes what the closed loop computes.

use crate::controller::gains::Gains;
use crate::current::Current as OceanCurrent;
use crate::error::ParamError;
use crate::observer::ObserverGains;
use crate::reference::taylor::Taylor;
use crate::reference::trajectory::Shape;
use crate::thruster::Thrusters;

use super::evaluation::Kept;
use super::scenario::{all_finite, finite, DISTURBANCE_NAMES};
use super::simulation::Simulation;
use super::state::{State, STATE_NAMES};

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
        self.kept = None;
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
        change(&mut self.kept, &mut self.controller.gains, gains);
        self.scenario.gains = gains;
        Ok(())
    }

    /// Changes the body-frame disturbance `[X, Y, N]` (N, N, N m).
    pub fn set_disturbance(&mut self, d: [f64; 3]) -> Result<(), ParamError> {
        all_finite(DISTURBANCE_NAMES, d)?;
        change(&mut self.kept, &mut self.scenario.disturbance, d);
        Ok(())
    }

    /// Changes the ocean current (docs/current.md). The state, and so the
    /// velocity over the ground, is kept: the velocity relative to the
    /// water changes at once.
    pub fn set_current(&mut self, c: OceanCurrent) -> Result<(), ParamError> {
        c.validate()?;
        change(&mut self.kept, &mut self.scenario.current, c);
        self.current_earth = c.earth();
        Ok(())
    }

    /// Changes the thrusters (e.g. saturation on or off).
    pub fn set_thrusters(&mut self, th: Thrusters) -> Result<(), ParamError> {
        th.validate()?;
        change(&mut self.kept, &mut self.scenario.thrusters, th);
        Ok(())
    }

    /// Changes the observer tuning and bounds of the compensated law (takes
    /// effect at the next step; the observer's state is kept).
    pub fn set_observer(&mut self, g: ObserverGains) -> Result<(), ParamError> {
        g.validate()?;
        change(&mut self.kept, &mut self.scenario.observer, g);
        Ok(())
    }

    /// Replaces the segment of an external reference
    /// ([`Shape::External`]), at once: the reference from `seg.t0` on is
    /// its quartic Taylor polynomial (the cubic with snap 0). Refuses a
    /// number that is not finite under its public name
    /// ([`PathSample::FIELDS`](crate::PathSample::FIELDS),
    /// [`PathSample::SNAP_FIELDS`](crate::PathSample::SNAP_FIELDS)),
    /// and any segment when the trajectory is not external (as
    /// `scenario`).
    pub fn set_reference(&mut self, seg: Taylor) -> Result<(), ParamError> {
        seg.validate()?;
        match &mut self.scenario.trajectory.shape {
            Shape::External(slot) => {
                change(&mut self.kept, slot, seg);
                Ok(())
            }
            _ => Err(ParamError::new(
                "scenario",
                f64::NAN,
                "has no external reference to set",
            )),
        }
    }

    /// Sets the open-loop surge force (N) and yaw moment (N m) used in
    /// [`ControlMode::OpenLoop`](super::scenario::ControlMode::OpenLoop).
    pub fn set_open_loop(&mut self, tau_u: f64, tau_r: f64) -> Result<(), ParamError> {
        let open_loop = [tau_u, tau_r];
        all_finite(["tau_u_in", "tau_r_in"], open_loop)?;
        change(&mut self.kept, &mut self.open_loop, open_loop);
        Ok(())
    }
}

/// A setting of a running simulation, compared with the one in use.
trait Setting {
    /// Whether the closed loop computes the same bits with `self` as with
    /// `old`.
    fn same(&self, old: &Self) -> bool;
}

impl Setting for Gains {
    fn same(&self, old: &Self) -> bool {
        self == old
    }
}

impl Setting for Thrusters {
    fn same(&self, old: &Self) -> bool {
        self == old
    }
}

/// A current compares by the bits of its speed and direction.
impl Setting for OceanCurrent {
    fn same(&self, old: &Self) -> bool {
        self.to_array().same(&old.to_array())
    }
}

impl Setting for ObserverGains {
    fn same(&self, old: &Self) -> bool {
        self == old
    }
}

/// A segment compares by the bits of its time and numbers.
impl Setting for Taylor {
    fn same(&self, old: &Self) -> bool {
        self.t0.to_bits() == old.t0.to_bits()
            && self.at.to_array().same(&old.at.to_array())
            && self.snap.same(&old.snap)
    }
}

/// Forces and moments compare by their bits: `-0.0` is not `0.0`, which a
/// sum with it can tell apart.
impl<const N: usize> Setting for [f64; N] {
    fn same(&self, old: &Self) -> bool {
        self.map(f64::to_bits) == old.map(f64::to_bits)
    }
}

/// Puts the accepted setting `new` in `slot`. The kept evaluation of the
/// closed loop (`kept`) was made with the old one and is dropped unless
/// the two are the same, so that what is read next is computed with `new`.
fn change<T: Setting>(kept: &mut Option<Kept>, slot: &mut T, new: T) {
    if !new.same(slot) {
        *kept = None;
    }
    *slot = new;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::scenario::Scenario;

    /// A zero of the other sign is another setting; equal values are the
    /// same one.
    #[test]
    fn settings_compare_forces_by_their_bits() {
        assert!(![0.0, 5.0, 2.0].same(&[-0.0, 5.0, 2.0]));
        assert!([0.0, 5.0, 2.0].same(&[0.0, 5.0, 2.0]));
        assert!(!Gains::DEFAULT.same(&Gains::AS_PRINTED));
        assert!(Thrusters::JUBILEE.same(&Thrusters::JUBILEE));
    }

    /// A refused setting names the bad number and leaves the one in use;
    /// an accepted one drops the kept evaluation only when it differs.
    #[test]
    fn a_change_keeps_or_drops_the_kept_evaluation() {
        let mut sim = Simulation::new(Scenario::circle()).unwrap();
        sim.step().unwrap();
        assert!(sim.kept.is_some());
        let e = sim.set_open_loop(1.0, f64::NAN).unwrap_err();
        assert_eq!((e.name, sim.open_loop), ("tau_r_in", [0.0, 0.0]));
        sim.set_disturbance([0.0; 3]).unwrap();
        assert!(sim.kept.is_some(), "the disturbance in use");
        sim.set_disturbance([-0.0, 0.0, 0.0]).unwrap();
        assert!(sim.kept.is_none(), "a zero of the other sign");
        assert_eq!(sim.scenario().disturbance[0].to_bits(), (-0.0f64).to_bits());
    }
}

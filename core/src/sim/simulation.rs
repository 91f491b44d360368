//! The [`Simulation`]: what it holds, how it is built from a
//! [`Scenario`] and put back to its start, and what it tells of itself
//! (time, state, plants, controller, the mission and its leg).

use crate::controller::Controller;
use crate::error::ParamError;
use crate::plant::Plant;
use crate::reference::frame::PathFrame;
use crate::reference::sample::{PathSample, Reference};
use crate::reference::trajectory::{Shape, Trajectory};
use crate::reference::waypoints::mission::Waypoints;

use super::evaluation::Kept;
use super::scenario::Scenario;
use super::state::State;

/// A configured, running simulation.
#[derive(Clone, Debug)]
// The fields in their order, the scenario last and in it the trajectory
// last: a waypoint mission (26 kB) among the fields the step reads and
// writes made the circle's step take 2 % longer for the same
// instructions.
#[repr(C)]
pub struct Simulation {
    pub(super) plant: Plant,
    /// The plant's own dynamics where they differ from the law's model
    /// ([`Scenario::plant`]); otherwise a copy of `plant`.
    pub(super) water: Plant,
    pub(super) controller: Controller,
    pub(super) x: State,
    pub(super) steps: u64,
    pub(super) t_offset: f64,
    pub(super) open_loop: [f64; 2],
    /// The scenario's current as an earth-frame velocity
    /// ([`crate::current::Current::earth`]), m/s.
    pub(super) current_earth: [f64; 2],
    /// The closed loop evaluated at the current time and state, once known:
    /// [`Simulation::outputs`] reads it, and the next step takes it as its
    /// first RK4 stage. Every step leaves it at the new state; whatever
    /// changes the state or a setting clears it.
    pub(super) kept: Option<Kept>,
    pub(super) scenario: Scenario,
}

impl Simulation {
    /// A simulation at `t = 0` in the initial state of `scenario`.
    pub fn new(scenario: Scenario) -> Result<Self, ParamError> {
        Self::build(scenario)
    }

    /// A simulation of `scenario` tracking the waypoint `mission` instead
    /// of `scenario.trajectory` (docs/waypoints.md): that of
    /// `scenario` with the trajectory [`Trajectory::waypoints`].
    /// Without `scenario.initial` the vehicle starts at rest on the first
    /// leg, heading along it, with the transformed point of eq. (10) on the
    /// first waypoint (so does any scenario whose shape is a mission).
    pub fn with_waypoints(scenario: Scenario, mission: Waypoints) -> Result<Self, ParamError> {
        Self::build(Scenario {
            trajectory: Trajectory::waypoints(mission),
            ..scenario
        })
    }

    fn build(mut scenario: Scenario) -> Result<Self, ParamError> {
        scenario.validate()?;
        scenario.trajectory = scenario.trajectory.resolved();
        let plant = Plant::new(&scenario.vehicle)?;
        let water = match &scenario.plant {
            Some(p) => Plant::new(p)?,
            None => plant,
        };
        let mut controller = Controller::new(*plant.coefficients(), scenario.gains)?;
        controller.exact_rates = scenario.exact_rates;
        let mut sim = Self {
            scenario,
            plant,
            water,
            controller,
            x: State::zeros(),
            steps: 0,
            t_offset: 0.0,
            open_loop: [0.0; 2],
            current_earth: scenario.current.earth(),
            kept: None,
        };
        sim.reset();
        Ok(sim)
    }

    /// Back to `t = 0` and the initial state; keeps the scenario.
    pub fn reset(&mut self) {
        let eps = self.plant.coefficients().eps();
        let [x0, y0, psi0] = match (&self.scenario.trajectory.shape, self.waypoints()) {
            (_, Some(m)) => m.start_pose(eps),
            // On the external reference as given at the start: the
            // transformed point of eq. (10) on it, heading along its path
            // heading (eq. 14).
            (Shape::External(seg), None) => {
                let f = PathFrame::from_sample(&seg.sample(0.0));
                [
                    f.p[0] - eps * f.tangent[0],
                    f.p[1] - eps * f.tangent[1],
                    f.psi_d,
                ]
            }
            (_, None) => [-eps, 0.0, 0.0],
        };
        let init = self
            .scenario
            .initial
            .unwrap_or([x0, y0, psi0, 0.0, 0.0, 0.0]);
        self.x = State::from_column_slice(&[
            init[0], init[1], init[2], init[3], init[4], init[5], 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0,
        ]);
        self.steps = 0;
        self.t_offset = 0.0;
        self.kept = None;
    }

    /// The scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The waypoint mission tracked, if any.
    pub fn waypoints(&self) -> Option<&Waypoints> {
        match &self.scenario.trajectory.shape {
            Shape::Waypoints(m) => Some(m),
            _ => None,
        }
    }

    /// The waypoint leg tracked now, 1-based ([`Waypoints::leg_at`]); 0
    /// when the trajectory has no waypoints.
    pub fn leg(&self) -> usize {
        self.waypoints().map_or(0, |m| m.leg_at(self.time()))
    }

    /// The reference at time `t` (s).
    #[inline(always)]
    pub(super) fn sample(&self, t: f64) -> PathSample {
        self.scenario.trajectory.sample(t)
    }

    /// The law's model of the plant (that of [`Scenario::vehicle`]).
    pub fn plant(&self) -> &Plant {
        &self.plant
    }

    /// The plant that moves in the water: that of [`Scenario::plant`] if
    /// set, otherwise the same as [`Simulation::plant`].
    pub fn water_plant(&self) -> &Plant {
        &self.water
    }

    /// The controller.
    pub fn controller(&self) -> &Controller {
        &self.controller
    }

    /// Current time, s. Computed as `t_offset + steps * step` so that a long
    /// run does not accumulate rounding in `t`.
    pub fn time(&self) -> f64 {
        self.t_offset + self.steps as f64 * self.scenario.step
    }

    /// Current state (see [`State`]).
    pub fn state(&self) -> &State {
        &self.x
    }

    /// The reference frame (eqs. 8, 14) at time `t`, s.
    pub(super) fn frame(&self, t: f64) -> PathFrame {
        PathFrame::from_sample(&self.sample(t))
    }
}

//! Closed-loop simulation: plant + controller + thrusters + reference,
//! integrated with fixed-step RK4 over the [`State`] (the plant's, the
//! law's `delta` and the disturbance observer's).
//!
//! This file holds the [`Simulation`] and its closed loop; `scenario.rs`
//! what a run is made of, `settings.rs` what changes it from outside,
//! `stepping.rs` how it advances in time, `outputs.rs` what it reports.

use nalgebra::{SVector, Vector3};

use crate::controller::{path_errors, Compensation, ControlTerms, Controller, Input};
pub use crate::error::SimError;
use crate::error::{ControlError, ParamError};
use crate::observer::{sway_fade, water_fade};
use crate::plant::Plant;
use crate::reference::frame::PathFrame;
use crate::reference::sample::{PathSample, Reference};
use crate::reference::trajectory::{Shape, Trajectory};
use crate::reference::waypoints::mission::Waypoints;
use crate::thruster::Allocation;

mod metrics;
mod outputs;
mod scenario;
mod settings;
mod stepping;

pub use metrics::{run_metrics, RunMetrics, Sampling, StopReason, POS_LIMIT};
pub use outputs::Outputs;
pub use scenario::{ControlMode, Scenario, MAX_STEP, MIN_STEP, PAPER_DISTURBANCE};
pub use settings::Snapshot;

/// Number of closed-loop states.
pub const STATE_LEN: usize = 15;

/// Closed-loop state `[x, y, psi, u, v, r, delta, z_u, z_v, z_r]` (m, m,
/// rad, m/s, m/s, rad/s, rad, N, N, N m): the plant, the law's `delta`
/// (eq. 6) and the disturbance observer of the compensated law (C2; zero
/// and constant for the other modes).
pub type State = SVector<f64, STATE_LEN>;

/// Names of the entries of [`State`].
pub const STATE_NAMES: [&str; STATE_LEN] = [
    "x", "y", "psi", "u", "v", "r", "delta", "z_u", "z_v", "z_r", "b_u", "b_v", "b_r", "c_x", "c_y",
];

/// Most RK4 steps one call of [`Simulation::advance`] or one scenario may
/// take (10⁸, about a minute of computing); more is refused, not run.
pub const MAX_STEPS: f64 = 1e8;

/// A configured, running simulation.
#[derive(Clone, Debug)]
// The fields in their order, the scenario last and in it the trajectory
// last: a waypoint mission (26 kB) among the fields the step reads and
// writes made the circle's step take 2 % longer for the same
// instructions.
#[repr(C)]
pub struct Simulation {
    plant: Plant,
    /// The plant's own dynamics where they differ from the law's model
    /// ([`Scenario::plant`]); otherwise a copy of `plant`.
    water: Plant,
    controller: Controller,
    x: State,
    steps: u64,
    t_offset: f64,
    open_loop: [f64; 2],
    /// The scenario's current as an earth-frame velocity
    /// ([`crate::current::Current::earth`]), m/s.
    current_earth: [f64; 2],
    /// The closed loop evaluated at the current time and state, once known:
    /// [`Simulation::outputs`] reads it, and the next step takes it as its
    /// first RK4 stage. Every step leaves it at the new state; whatever
    /// changes the state or a setting clears it.
    kept: Option<Kept>,
    scenario: Scenario,
}

/// One evaluation of the closed loop: the state derivative and what the
/// outputs need.
#[derive(Clone, Copy, Debug)]
struct Eval {
    x_dot: State,
    /// `x_d`, `y_d` (m), `psi_d` (rad), `ubar_d` (m/s) and `rbar_d`
    /// (rad/s) of the reference.
    reference: [f64; 5],
    /// `x_e`, `y_e` (m), `psi - psi_d` and `psi_e` (rad), eqs. (13), (16).
    errors: [f64; 4],
    /// `D_r` and the denominator of eq. (6) (m/s); NaN in open loop.
    margins: [f64; 2],
    alloc: Allocation,
    /// The observer's estimate (C1), N, N, N m; 0 unless compensated.
    tau_hat: [f64; 3],
}

/// The closed loop evaluated at time `t` (s) and the current state.
#[derive(Clone, Copy, Debug)]
struct Kept {
    t: f64,
    /// The state it was evaluated at, to check that it is the current one
    /// (debug builds).
    x: State,
    eval: Result<Eval, ControlError>,
}

/// One evaluation of the closed loop.
struct Loop {
    x_dot: State,
    terms: Option<ControlTerms>,
    alloc: Option<Allocation>,
    tau_hat: [f64; 3],
    /// Whether the law ran in the frame of the estimated current (C13), so
    /// that its path heading is not that of the reference over the ground.
    in_water: bool,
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
    fn sample(&self, t: f64) -> PathSample {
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
    fn frame(&self, t: f64) -> PathFrame {
        PathFrame::from_sample(&self.sample(t))
    }

    /// The closed loop at `(t, x)` given the reference frame at `t`: the
    /// state derivative, the law's terms (closed loop only), the
    /// thrusters' allocation and the observer's estimate. Without `speeds`
    /// (an RK4 stage after the first) only the delivered force and moment
    /// are computed, not the shaft speeds, and no allocation is returned.
    #[inline(always)]
    fn closed_loop(
        &self,
        t: f64,
        frame: &PathFrame,
        x: &State,
        speeds: bool,
    ) -> Result<Loop, ControlError> {
        let (sp, cp) = libm::sincos(x[2]);
        let eta = Vector3::new(x[0], x[1], x[2]);
        let nu = Vector3::new(x[3], x[4], x[5]);
        let obs = &self.scenario.observer;
        let mut observed = None;
        let mut in_water = false;
        let input = Input {
            t,
            eta: &eta,
            sp,
            cp,
            nu: &nu,
            delta: x[6],
            f: frame,
            comp: None,
        };
        let (terms, tau_u, tau_r) = match self.scenario.mode {
            ControlMode::Backstepping => {
                let terms = self.controller.evaluate_trig(input)?;
                (Some(terms), terms.tau_u, terms.tau_r)
            }
            ControlMode::OpenLoop => (None, self.open_loop[0], self.open_loop[1]),
            ControlMode::Compensated => {
                // The observer's estimate (C1), clipped (C4), and the
                // fade-in of the sway correction (C8); with the extension,
                // the integral part (C10) and the force of the estimated
                // current (C12).
                let z = Vector3::new(x[7], x[8], x[9]);
                let m_nu = self.plant.momentum(&nu);
                let tau_p = obs.estimate(&z, &m_nu);
                let ext = if obs.extended() {
                    let b = Vector3::new(x[10], x[11], x[12]);
                    let c_hat = crate::current::clamped([x[13], x[14]]);
                    let nu_c = crate::current::body(c_hat, sp, cp);
                    Some((b, nu_c, self.plant.current_force(&nu, nu_c)))
                } else {
                    None
                };
                let tau_hat = match ext {
                    Some((b, _, _)) => tau_p + b,
                    None => tau_p,
                };
                // With the extension the law runs in the frame of the
                // estimated current, faded in with the reference speed
                // (C13): velocity relative to that water, the reference's
                // velocity over it, and the force that frame leaves (C14).
                let (law_frame, law_nu, tau_c) = match ext {
                    Some((_, nu_c, g)) => {
                        let c_hat = crate::current::clamped([x[13], x[14]]);
                        let (sc, sc_dot, sc_ddot) =
                            water_fade(frame.speed, frame.speed_dot, frame.speed_ddot);
                        let nu_w = Vector3::new(nu[0] - sc * nu_c[0], nu[1] - sc * nu_c[1], nu[2]);
                        in_water = sc > 0.0;
                        let wf = if sc > 0.0 {
                            let s = self.sample(t);
                            let sub =
                                |d: [f64; 2], k: f64| [d[0] - k * c_hat[0], d[1] - k * c_hat[1]];
                            PathFrame::from_sample(&PathSample {
                                p: s.p,
                                d1: sub(s.d1, sc),
                                d2: sub(s.d2, sc_dot),
                                d3: sub(s.d3, sc_ddot),
                            })
                        } else {
                            *frame
                        };
                        // (C14): g of (C12) less what the water frame takes
                        // out of it, clipped with the estimate (C4): while
                        // the law is still in the earth frame (the start,
                        // sigma_c < 1) the current's sway force can exceed
                        // what eq. (6)'s sway correction survives at low
                        // speed.
                        let zero = Vector3::zeros();
                        let r = nu[2];
                        let w = self.plant.forces(&nu, &zero)
                            - self.plant.forces(&nu_w, &zero)
                            - self.plant.momentum(&Vector3::new(
                                sc * r * nu_c[1] + sc_dot * nu_c[0],
                                -sc * r * nu_c[0] + sc_dot * nu_c[1],
                                0.0,
                            ));
                        (wf, nu_w, obs.clipped(&(tau_hat + g + w)))
                    }
                    None => (*frame, nu, obs.clipped(&tau_hat)),
                };
                let (sigma, sigma_dot) = sway_fade(law_frame.speed, law_frame.speed_dot);
                let comp = Compensation {
                    tau: tau_c.into(),
                    sigma,
                    sigma_dot,
                };
                observed = Some((z, m_nu, tau_p, tau_hat, ext));
                let terms = self.controller.evaluate_trig(Input {
                    nu: &law_nu,
                    f: &law_frame,
                    comp: Some(&comp),
                    ..input
                })?;
                (Some(terms), terms.tau_u, terms.tau_r)
            }
        };
        let (alloc, delivered) = if speeds {
            let a = self.scenario.thrusters.allocate(tau_u, tau_r);
            (Some(a), (a.tau_u, a.tau_r))
        } else {
            (None, self.scenario.thrusters.delivered(tau_u, tau_r))
        };
        let tau = Vector3::new(delivered.0, 0.0, delivered.1);
        let dis = Vector3::from(self.scenario.disturbance);
        // The plant's own dynamics (eq. 2); the law and the observer use
        // the model, which they equal unless the scenario sets a plant.
        let nu_dot = if self.scenario.current.is_none() {
            self.water.nu_dot(&nu, &tau, &dis)
        } else {
            // (K1)-(K4), docs/current.md.
            let nu_c = crate::current::body(self.current_earth, sp, cp);
            self.water.nu_dot_in_current(&nu, nu_c, &tau, &dis)
        };
        // Eq. (1), eta_dot = J(psi) nu (as Plant::eta_dot), with the sine
        // and cosine of psi the law used.
        let eta_dot = [cp * nu[0] - sp * nu[1], sp * nu[0] + cp * nu[1], nu[2]];
        let delta_dot = terms.map_or(0.0, |k| k.delta_dot);
        // The observer (C2), driven by the thrust delivered, and its
        // extension (C10-C11).
        let (z_dot, ext_dot, tau_hat) = match observed {
            Some((z, m_nu, _, tau_hat, None)) => {
                let forces = self.plant.forces(&nu, &tau);
                (obs.z_dot(&z, &m_nu, &forces), [0.0; 5], tau_hat.into())
            }
            Some((z, m_nu, tau_p, tau_hat, Some((b, nu_c, g)))) => {
                let forces = self.plant.forces(&nu, &tau) + g + b;
                let b_dot = tau_p * obs.k_int;
                let c = self.plant.coefficients();
                let (ur, vr) = (libm::fabs(nu[0] - nu_c[0]), libm::fabs(nu[1] - nu_c[1]));
                let c_dot = obs.current_rate(
                    &tau_p,
                    c.d11 + 2.0 * c.dn11 * ur,
                    c.d22 + 2.0 * c.dn22 * vr,
                    c.d22,
                    sp,
                    cp,
                );
                (
                    obs.z_dot(&z, &m_nu, &forces),
                    [b_dot[0], b_dot[1], b_dot[2], c_dot[0], c_dot[1]],
                    tau_hat.into(),
                )
            }
            None => (Vector3::zeros(), [0.0; 5], [0.0; 3]),
        };
        let x_dot = State::from_column_slice(&[
            eta_dot[0], eta_dot[1], eta_dot[2], nu_dot[0], nu_dot[1], nu_dot[2], delta_dot,
            z_dot[0], z_dot[1], z_dot[2], ext_dot[0], ext_dot[1], ext_dot[2], ext_dot[3],
            ext_dot[4],
        ]);
        Ok(Loop {
            x_dot,
            terms,
            alloc,
            tau_hat,
            in_water,
        })
    }

    /// The closed loop at `(t, x)` with everything the outputs need.
    #[inline(always)]
    fn eval(&self, t: f64, frame: &PathFrame, x: &State) -> Result<Eval, ControlError> {
        let Loop {
            x_dot,
            terms,
            alloc,
            tau_hat,
            in_water,
        } = self.closed_loop(t, frame, x, true)?;
        let alloc = alloc.expect("allocated with the shaft speeds");
        let (errors, margins) = match terms {
            // In the frame of the estimated current the law's path heading
            // is the water's; the heading error is that of the path over the
            // ground (the position errors are the same in both frames).
            Some(k) if in_water => {
                let (_, _, psibar_e) =
                    path_errors(self.plant.coefficients(), x[0], x[1], x[2], frame);
                ([k.x_e, k.y_e, psibar_e, k.psi_e], [k.d_r, k.delta_den])
            }
            // The law's path errors are those of path_errors (eq. 13).
            Some(k) => ([k.x_e, k.y_e, k.psibar_e, k.psi_e], [k.d_r, k.delta_den]),
            None => {
                let (x_e, y_e, psibar_e) =
                    path_errors(self.plant.coefficients(), x[0], x[1], x[2], frame);
                ([x_e, y_e, psibar_e, psibar_e], [f64::NAN; 2])
            }
        };
        Ok(Eval {
            x_dot,
            reference: [frame.p[0], frame.p[1], frame.psi_d, frame.speed, frame.rbar],
            errors,
            margins,
            alloc,
            tau_hat,
        })
    }

    /// The kept evaluation, if it is that at time `t` (it is always that
    /// at the current state: whatever changes the state replaces or clears
    /// it).
    fn kept_at(&self, t: f64) -> Option<&Result<Eval, ControlError>> {
        let c = self.kept.as_ref()?;
        debug_assert!(c
            .x
            .iter()
            .zip(self.x.iter())
            .all(|(a, b)| a.to_bits() == b.to_bits()));
        (c.t.to_bits() == t.to_bits()).then_some(&c.eval)
    }

    /// Closed-loop right-hand side `x_dot = f(t, x)`.
    pub fn rhs(&self, t: f64, x: &State) -> Result<State, ControlError> {
        self.closed_loop(t, &self.frame(t), x, false)
            .map(|l| l.x_dot)
    }

    /// The outputs at the current time and state.
    pub fn outputs(&self) -> Result<Outputs, SimError> {
        let t = self.time();
        let x = &self.x;
        let fresh;
        let e = match self.kept_at(t) {
            Some(kept) => kept.as_ref().map_err(|e| *e)?,
            None => {
                fresh = self.eval(t, &self.frame(t), x)?;
                &fresh
            }
        };
        let [x_e, y_e, heading_error, psi_e] = e.errors;
        let [d_r, delta_den] = e.margins;
        let (sp, cp) = libm::sincos(x[2]);
        let nu_c = crate::current::body(self.current_earth, sp, cp);
        Ok(Outputs {
            t,
            x: x[0],
            y: x[1],
            psi: x[2],
            u: x[3],
            v: x[4],
            r: x[5],
            x_d: e.reference[0],
            y_d: e.reference[1],
            psi_d: e.reference[2],
            ubar_d: e.reference[3],
            rbar_d: e.reference[4],
            x_e,
            y_e,
            psi_e,
            heading_error,
            pos_error: libm::hypot(x_e, y_e),
            tau_u: e.alloc.tau_u,
            tau_r: e.alloc.tau_r,
            n_p: e.alloc.n_p,
            n_s: e.alloc.n_s,
            saturated: e.alloc.saturated,
            delta: x[6],
            d_r,
            delta_den,
            tau_dis_hat: e.tau_hat,
            u_r: x[3] - nu_c[0],
            v_r: x[4] - nu_c[1],
            crab_angle: if x[3] == 0.0 && x[4] == 0.0 {
                0.0
            } else {
                libm::atan2(x[4], x[3])
            },
            current_hat: if self.scenario.mode == ControlMode::Compensated {
                crate::current::clamped([x[13], x[14]])
            } else {
                [0.0; 2]
            },
        })
    }

    /// The control terms at the current state: those of the law that runs
    /// (for the compensated law, with its compensation), or in open loop
    /// those the paper's law would compute.
    pub fn control_terms(&self) -> Result<ControlTerms, ControlError> {
        let t = self.time();
        let x = &self.x;
        let frame = self.frame(t);
        match self.closed_loop(t, &frame, x, false)?.terms {
            Some(terms) => Ok(terms),
            None => self.controller.evaluate(
                t,
                &Vector3::new(x[0], x[1], x[2]),
                &Vector3::new(x[3], x[4], x[5]),
                x[6],
                &frame,
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::Gains;
    use crate::integrator::rk4;
    use crate::thruster::Thrusters;

    fn bits(x: &State) -> [u64; STATE_LEN] {
        core::array::from_fn(|i| x[i].to_bits())
    }

    /// Steps, with or without outputs read in between, are plain RK4 on
    /// [`Simulation::rhs`] bit for bit, on the step grid and in the unequal
    /// substeps of `advance`.
    #[test]
    fn kept_evaluations_do_not_change_the_steps() {
        let scenario = Scenario::sinusoid().with_paper_disturbance();
        let mut a = Simulation::new(scenario).unwrap();
        let mut b = Simulation::new(scenario).unwrap();
        for i in 0..3000 {
            let (t, x) = (a.time(), *a.state());
            let expected = rk4(|t, x| a.rhs(t, x), t, &x, scenario.step).unwrap();
            a.step().unwrap();
            assert_eq!(bits(a.state()), bits(&expected), "step {i}");
            if i % 3 == 0 {
                a.outputs().unwrap();
            }
            b.step().unwrap();
        }
        assert_eq!(bits(a.state()), bits(b.state()));
        for _ in 0..40 {
            a.advance(0.0337).unwrap();
            a.outputs().unwrap();
            b.advance(0.0337).unwrap();
        }
        assert_eq!(bits(a.state()), bits(b.state()));
        assert_eq!(a.time().to_bits(), b.time().to_bits());
    }

    /// The outputs and control terms read from the kept evaluation are
    /// those of a fresh one; a changed setting is not read from it.
    #[test]
    fn kept_evaluations_match_fresh_ones_and_follow_settings() {
        let mut sim = Simulation::new(Scenario::circle()).unwrap();
        sim.advance(60.0).unwrap();
        let fresh = |sim: &Simulation| {
            let mut f = Simulation::new(*sim.scenario()).unwrap();
            f.set_state(sim.time(), *sim.state()).unwrap();
            (f.outputs().unwrap(), f.control_terms().unwrap())
        };
        assert_eq!(
            (sim.outputs().unwrap(), sim.control_terms().unwrap()),
            fresh(&sim)
        );
        sim.set_gains(Gains {
            k1: 1.0,
            ..Gains::DEFAULT
        })
        .unwrap();
        assert_eq!(
            (sim.outputs().unwrap(), sim.control_terms().unwrap()),
            fresh(&sim)
        );
        sim.set_disturbance(PAPER_DISTURBANCE).unwrap();
        assert_eq!(sim.outputs().unwrap(), fresh(&sim).0);
        let th = Thrusters {
            saturate: true,
            max_thrust: 1.0,
            ..Thrusters::JUBILEE
        };
        sim.set_thrusters(th).unwrap();
        let o = sim.outputs().unwrap();
        assert!(o.saturated);
        assert_eq!(o, fresh(&sim).0);
        // A step after a restore starts from the restored state.
        let snap = sim.snapshot();
        sim.step().unwrap();
        let once = *sim.state();
        sim.restore(&snap).unwrap();
        sim.step().unwrap();
        assert_eq!(bits(sim.state()), bits(&once));
    }

    /// The forces of the RK4 stages are those of `Thrusters::allocate`.
    #[test]
    fn delivered_forces_are_those_of_the_allocation() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut uniform = |lo: f64, hi: f64| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            lo + (hi - lo) * (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for saturate in [false, true] {
            for _ in 0..10_000 {
                let th = Thrusters {
                    lever: uniform(1e-3, 1.0),
                    max_thrust: uniform(0.1, 50.0),
                    saturate,
                    ..Thrusters::JUBILEE
                };
                let (tau_u, tau_r) = (uniform(-80.0, 80.0), uniform(-20.0, 20.0));
                let a = th.allocate(tau_u, tau_r);
                let (u, r) = th.delivered(tau_u, tau_r);
                assert_eq!(
                    (u.to_bits(), r.to_bits()),
                    (a.tau_u.to_bits(), a.tau_r.to_bits())
                );
            }
        }
        // Non-finite demands give the same values (any NaN being a NaN).
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
        for saturate in [false, true] {
            let th = Thrusters {
                saturate,
                ..Thrusters::JUBILEE
            };
            for (tau_u, tau_r) in [
                (0.0, -0.0),
                (f64::NAN, 1.0),
                (1.0, f64::INFINITY),
                (f64::NEG_INFINITY, 0.0),
                (-1e300, 1e300),
            ] {
                let a = th.allocate(tau_u, tau_r);
                let (u, r) = th.delivered(tau_u, tau_r);
                assert!(same(u, a.tau_u) && same(r, a.tau_r), "{tau_u} {tau_r}");
            }
        }
    }

    /// The closed loop's eq. (1), which shares `sin(psi)` and `cos(psi)`
    /// with the law, is `Plant::eta_dot` bit for bit.
    #[test]
    fn shared_heading_trig_gives_the_plant_kinematics() {
        for scenario in [Scenario::circle(), Scenario::sinusoid()] {
            let mut sim = Simulation::new(scenario).unwrap();
            for _ in 0..6 {
                sim.advance(17.3).unwrap();
                let (t, x) = (sim.time(), *sim.state());
                let nu = Vector3::new(x[3], x[4], x[5]);
                let eta_dot = sim.plant().eta_dot(x[2], &nu);
                let x_dot = sim.rhs(t, &x).unwrap();
                for i in 0..3 {
                    assert_eq!(x_dot[i].to_bits(), eta_dot[i].to_bits(), "t = {t}, {i}");
                }
            }
        }
    }

    /// On the disturbed straight start the denominator of (6) passes
    /// through zero while `delta` is exactly 0. A `delta` of rounding size,
    /// as a variable-step solver leaves it, is that 0: where the
    /// denominator is small its rate is 0, elsewhere (6) gives it a rate of
    /// its own size; a real `delta` still stops the law.
    #[test]
    fn a_rounding_size_delta_on_the_straight_start_is_not_a_margin_stop() {
        let mut sim = Simulation::new(Scenario::circle().with_paper_disturbance()).unwrap();
        let rate_at = |sim: &Simulation, d: f64| {
            let mut y = *sim.state();
            y[6] = d;
            sim.rhs(sim.time(), &y).map(|dx| dx[6])
        };
        let den = sim.outputs().unwrap().delta_den;
        assert!(den.abs() > 1e-2, "den {den} at the start");
        let rate = rate_at(&sim, 1e-24).unwrap();
        assert!(rate != 0.0 && rate.abs() < 1e-20, "delta_dot {rate}");
        while sim.outputs().unwrap().delta_den.abs() >= crate::controller::DELTA_DEN_MIN {
            sim.step().unwrap();
            assert!(sim.time() < 5.0, "the denominator stays away from zero");
        }
        assert_eq!(sim.state()[6], 0.0);
        assert_eq!(rate_at(&sim, 1e-24).expect("evaluated"), 0.0);
        assert_eq!(rate_at(&sim, -1e-12).expect("evaluated"), 0.0);
        assert_eq!(rate_at(&sim, 0.0).unwrap(), 0.0);
        let stop = rate_at(&sim, 1e-6).expect_err("stops");
        assert!(
            matches!(
                stop,
                ControlError::MarginViolated {
                    margin: crate::Margin::DeltaDenominator,
                    ..
                }
            ),
            "{stop}"
        );
    }
}

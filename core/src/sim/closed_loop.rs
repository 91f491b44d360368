//! The closed loop at one state, in the order it runs: the law's demand
//! ([`Simulation::demand`]: the paper's law, the open-loop controls, or
//! the compensated law with its observer and the frame of the estimated
//! current), the thrusters (the force and moment delivered for an RK4
//! stage, the whole allocation for the outputs), and the state derivative
//! ([`Simulation::derivative`]: the plant in the water and its current,
//! eq. (1), `delta` and the observer's rates).

use nalgebra::Vector3;

use crate::controller::input::{Compensation, Input};
use crate::controller::path_errors;
use crate::controller::terms::ControlTerms;
use crate::error::ControlError;
use crate::observer::{sway_fade, water_fade};
use crate::reference::frame::PathFrame;
use crate::reference::sample::PathSample;

use super::evaluation::Eval;
use super::scenario::ControlMode;
use super::simulation::Simulation;
use super::state::State;

/// What the law (or the open loop) demands at one state, with what the
/// later steps of the closed loop take from it.
struct Demand {
    /// Sine and cosine of the heading `psi`, shared by the law, eq. (1)
    /// and the current.
    sp: f64,
    cp: f64,
    /// Body-frame velocity `(u, v, r)` over the ground, m/s, m/s, rad/s.
    nu: Vector3<f64>,
    /// The law's terms; `None` in open loop.
    terms: Option<ControlTerms>,
    /// Surge force demanded, N.
    tau_u: f64,
    /// Yaw moment demanded, N m.
    tau_r: f64,
    /// The compensated law's observer at this state.
    observed: Option<Observed>,
    /// Whether the law ran in the frame of the estimated current (C13), so
    /// that its path heading is not that of the reference over the ground.
    in_water: bool,
}

/// The compensated law's observer at one state.
struct Observed {
    /// Observer state `(z_u, z_v, z_r)`, N, N, N m.
    z: Vector3<f64>,
    /// Momentum `M nu` of the law's model, kg m/s, kg m/s, kg m²/s.
    m_nu: Vector3<f64>,
    /// The proportional estimate (C1), N, N, N m.
    tau_p: Vector3<f64>,
    /// The estimate, with the integral part when extended, N, N, N m.
    tau_hat: Vector3<f64>,
    /// The extension (C10-C12), when on.
    ext: Option<Extension>,
}

/// The extension of the observer at one state (C10-C12).
#[derive(Clone, Copy)]
struct Extension {
    /// Integral part `(b_u, b_v, b_r)` (C10), N, N, N m.
    b: Vector3<f64>,
    /// The estimated current in the body frame, m/s.
    nu_c: [f64; 2],
    /// The force of the estimated current (C12), N, N, N m.
    g: Vector3<f64>,
}

/// The frame the compensated law runs in: the reference's frame, the
/// velocity the law reads (m/s, m/s, rad/s), the compensation's force
/// (N, N, N m) and whether it is the frame of the estimated current.
type LawFrame = (PathFrame, Vector3<f64>, Vector3<f64>, bool);

impl Simulation {
    /// The closed loop's first step at `(t, x)`, given the reference frame
    /// at `t`: the surge force and yaw moment the law of the scenario's
    /// mode demands (or the open-loop controls), with its terms.
    #[inline(always)]
    fn demand(&self, t: f64, frame: &PathFrame, x: &State) -> Result<Demand, ControlError> {
        let (sp, cp) = libm::sincos(x[2]);
        let eta = Vector3::new(x[0], x[1], x[2]);
        let nu = Vector3::new(x[3], x[4], x[5]);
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
        let (terms, tau_u, tau_r, observed, in_water) = match self.scenario.mode {
            ControlMode::Backstepping => {
                let terms = self.controller.evaluate_trig(input)?;
                (Some(terms), terms.tau_u, terms.tau_r, None, false)
            }
            ControlMode::OpenLoop => (None, self.open_loop[0], self.open_loop[1], None, false),
            ControlMode::Compensated => {
                let (terms, observed, in_water) = self.compensated(t, frame, x, input)?;
                (
                    Some(terms),
                    terms.tau_u,
                    terms.tau_r,
                    Some(observed),
                    in_water,
                )
            }
        };
        Ok(Demand {
            sp,
            cp,
            nu,
            terms,
            tau_u,
            tau_r,
            observed,
            in_water,
        })
    }

    /// The compensated law: the observer's estimate (C1), clipped (C4),
    /// and the fade-in of the sway correction (C8); with the extension,
    /// the integral part (C10), the force of the estimated current (C12)
    /// and the frame of that current ([`Simulation::water_frame`]).
    #[inline(always)]
    fn compensated(
        &self,
        t: f64,
        frame: &PathFrame,
        x: &State,
        input: Input,
    ) -> Result<(ControlTerms, Observed, bool), ControlError> {
        let obs = &self.scenario.observer;
        let nu = input.nu;
        let z = Vector3::new(x[7], x[8], x[9]);
        let m_nu = self.plant.momentum(nu);
        let tau_p = obs.estimate(&z, &m_nu);
        let ext = if obs.extended() {
            let b = Vector3::new(x[10], x[11], x[12]);
            let c_hat = crate::current::clamped([x[13], x[14]]);
            let nu_c = crate::current::body(c_hat, input.sp, input.cp);
            Some(Extension {
                b,
                nu_c,
                g: self.plant.current_force(nu, nu_c),
            })
        } else {
            None
        };
        let tau_hat = match ext {
            Some(e) => tau_p + e.b,
            None => tau_p,
        };
        let (law_frame, law_nu, tau_c, in_water) = match ext {
            Some(e) => self.water_frame(t, frame, x, nu, &tau_hat, &e),
            None => (*frame, *nu, obs.clipped(&tau_hat), false),
        };
        let (sigma, sigma_dot) = sway_fade(law_frame.speed, law_frame.speed_dot);
        let comp = Compensation {
            tau: tau_c.into(),
            sigma,
            sigma_dot,
        };
        let terms = self.controller.evaluate_trig(Input {
            nu: &law_nu,
            f: &law_frame,
            comp: Some(&comp),
            ..input
        })?;
        let observed = Observed {
            z,
            m_nu,
            tau_p,
            tau_hat,
            ext,
        };
        Ok((terms, observed, in_water))
    }

    /// With the extension the law runs in the frame of the estimated
    /// current, faded in with the reference speed (C13): velocity relative
    /// to that water, the reference's velocity over it, and the force that
    /// frame leaves (C14).
    #[inline(always)]
    fn water_frame(
        &self,
        t: f64,
        frame: &PathFrame,
        x: &State,
        nu: &Vector3<f64>,
        tau_hat: &Vector3<f64>,
        ext: &Extension,
    ) -> LawFrame {
        let Extension { nu_c, g, .. } = *ext;
        let c_hat = crate::current::clamped([x[13], x[14]]);
        let (sc, sc_dot, sc_ddot) = water_fade(frame.speed, frame.speed_dot, frame.speed_ddot);
        let nu_w = Vector3::new(nu[0] - sc * nu_c[0], nu[1] - sc * nu_c[1], nu[2]);
        let in_water = sc > 0.0;
        let wf = if sc > 0.0 {
            let s = self.sample(t);
            let sub = |d: [f64; 2], k: f64| [d[0] - k * c_hat[0], d[1] - k * c_hat[1]];
            PathFrame::from_sample(&PathSample {
                p: s.p,
                d1: sub(s.d1, sc),
                d2: sub(s.d2, sc_dot),
                d3: sub(s.d3, sc_ddot),
            })
        } else {
            *frame
        };
        // (C14): g of (C12) less what the water frame takes out of it,
        // clipped with the estimate (C4): while the law is still in the
        // earth frame (the start, sigma_c < 1) the current's sway force can
        // exceed what eq. (6)'s sway correction survives at low speed.
        let zero = Vector3::zeros();
        let r = nu[2];
        let w = self.plant.forces(nu, &zero)
            - self.plant.forces(&nu_w, &zero)
            - self.plant.momentum(&Vector3::new(
                sc * r * nu_c[1] + sc_dot * nu_c[0],
                -sc * r * nu_c[0] + sc_dot * nu_c[1],
                0.0,
            ));
        let obs = &self.scenario.observer;
        (wf, nu_w, obs.clipped(&(tau_hat + g + w)), in_water)
    }

    /// The closed loop's last step: the state derivative given the demand
    /// and the surge force (N) and yaw moment (N m) the thrusters deliver,
    /// with the observer's estimate (N, N, N m; 0 unless compensated).
    #[inline(always)]
    fn derivative(&self, d: &Demand, delivered: (f64, f64)) -> (State, [f64; 3]) {
        let Demand { sp, cp, nu, .. } = *d;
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
        let delta_dot = d.terms.map_or(0.0, |k| k.delta_dot);
        let (z_dot, ext_dot, tau_hat) = self.observer_rates(d, &tau);
        let x_dot = State::from_column_slice(&[
            eta_dot[0], eta_dot[1], eta_dot[2], nu_dot[0], nu_dot[1], nu_dot[2], delta_dot,
            z_dot[0], z_dot[1], z_dot[2], ext_dot[0], ext_dot[1], ext_dot[2], ext_dot[3],
            ext_dot[4],
        ]);
        (x_dot, tau_hat)
    }

    /// The observer (C2), driven by the thrust delivered `tau` (N, 0, N m),
    /// and its extension (C10-C11): the rates of `z`, of `b` and of the
    /// estimated current, and the estimate; zeros unless compensated.
    #[inline(always)]
    fn observer_rates(&self, d: &Demand, tau: &Vector3<f64>) -> (Vector3<f64>, [f64; 5], [f64; 3]) {
        let obs = &self.scenario.observer;
        let Demand { sp, cp, nu, .. } = *d;
        match &d.observed {
            Some(Observed {
                z,
                m_nu,
                tau_hat,
                ext: None,
                ..
            }) => {
                let forces = self.plant.forces(&nu, tau);
                (obs.z_dot(z, m_nu, &forces), [0.0; 5], (*tau_hat).into())
            }
            Some(Observed {
                z,
                m_nu,
                tau_p,
                tau_hat,
                ext: Some(Extension { b, nu_c, g }),
            }) => {
                let forces = self.plant.forces(&nu, tau) + g + b;
                let b_dot = tau_p * obs.k_int;
                let c = self.plant.coefficients();
                let (ur, vr) = (libm::fabs(nu[0] - nu_c[0]), libm::fabs(nu[1] - nu_c[1]));
                let c_dot = obs.current_rate(
                    tau_p,
                    c.d11 + 2.0 * c.dn11 * ur,
                    c.d22 + 2.0 * c.dn22 * vr,
                    c.d22,
                    sp,
                    cp,
                );
                (
                    obs.z_dot(z, m_nu, &forces),
                    [b_dot[0], b_dot[1], b_dot[2], c_dot[0], c_dot[1]],
                    (*tau_hat).into(),
                )
            }
            None => (Vector3::zeros(), [0.0; 5], [0.0; 3]),
        }
    }

    /// The state derivative at `(t, x)` given the reference frame at `t`,
    /// as an RK4 stage takes it: the thrusters' delivered force and moment
    /// only, not their shaft speeds.
    #[inline(always)]
    pub(super) fn stage(
        &self,
        t: f64,
        frame: &PathFrame,
        x: &State,
    ) -> Result<State, ControlError> {
        let d = self.demand(t, frame, x)?;
        let delivered = self.scenario.thrusters.delivered(d.tau_u, d.tau_r);
        Ok(self.derivative(&d, delivered).0)
    }

    /// The closed loop at `(t, x)` with everything the outputs need: the
    /// thrusters' whole allocation, the path errors and the margins.
    #[inline(always)]
    pub(super) fn eval(&self, t: f64, frame: &PathFrame, x: &State) -> Result<Eval, ControlError> {
        let d = self.demand(t, frame, x)?;
        let alloc = self.scenario.thrusters.allocate(d.tau_u, d.tau_r);
        let (x_dot, tau_hat) = self.derivative(&d, (alloc.tau_u, alloc.tau_r));
        let (errors, margins) = match d.terms {
            // In the frame of the estimated current the law's path heading
            // is the water's; the heading error is that of the path over the
            // ground (the position errors are the same in both frames).
            Some(k) if d.in_water => {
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
    pub(super) fn kept_at(&self, t: f64) -> Option<&Result<Eval, ControlError>> {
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
        self.stage(t, &self.frame(t), x)
    }

    /// The control terms at the current state: those of the law that runs
    /// (for the compensated law, with its compensation), or in open loop
    /// those the paper's law would compute.
    pub fn control_terms(&self) -> Result<ControlTerms, ControlError> {
        let t = self.time();
        let x = &self.x;
        let frame = self.frame(t);
        match self.demand(t, &frame, x)?.terms {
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
    use crate::controller::gains::Gains;
    use crate::integrator::rk4;
    use crate::sim::scenario::{Scenario, PAPER_DISTURBANCE};
    use crate::sim::state::STATE_LEN;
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

//! Closed-loop checks: derivative identities of the law, convergence on the
//! paper's trajectories, bounded errors under the paper's disturbance, the
//! printed gain set, and the order of the integrator.

use auv_core::condition::{check_condition1, Epsilons};
use auv_core::{
    ControlError, ControlMode, Gains, Margin, Scenario, SimError, Simulation, Trajectory,
    VehicleParams,
};

fn run_to(sim: &mut Simulation, t: f64) {
    while sim.time() < t - 1e-9 {
        sim.step().unwrap();
    }
}

/// JUBILEE without quadratic damping: beta and gamma are constant.
fn linear_jubilee() -> VehicleParams {
    VehicleParams {
        x_uu: 0.0,
        y_vv: 0.0,
        y_rr: 0.0,
        n_vv: 0.0,
        n_rr: 0.0,
        ..VehicleParams::JUBILEE
    }
}

/// Along a closed-loop trajectory, the analytic d(alpha_r)/dt, and the error
/// dynamics u_e_dot = -C2 u_e + K2 alpha/(beta Delta²) z2 r and
/// r_e_dot = -C3 r_e - D_r z2 (eqs. 19-21), match central finite
/// differences of the simulated signals.
fn check_derivatives(vehicle: VehicleParams, exact_rates: bool, scenario: Scenario) -> f64 {
    let h = 1e-3;
    let scenario = Scenario {
        vehicle,
        exact_rates,
        step: h,
        ..scenario
    };
    let mut sim = Simulation::new(scenario).unwrap();
    let alpha = sim.plant().coefficients().alpha();
    let g = scenario.gains;
    let mut worst = 0.0f64;
    // Sample inside the transient after the junction, where all errors move.
    for t0 in [52.0, 55.0, 60.0, 70.0] {
        run_to(&mut sim, t0);
        let before = sim.control_terms().unwrap();
        sim.step().unwrap();
        let m = sim.control_terms().unwrap();
        let r = sim.state()[5];
        sim.step().unwrap();
        let after = sim.control_terms().unwrap();
        let fd = |a: f64, b: f64| (b - a) / (2.0 * h);
        let w = 1.0 / (1.0 + (g.k2 * m.z1).powi(2));
        let u_e_model = -g.c2 * m.u_e + g.k2 * alpha / m.beta * w * m.z2 * r;
        let r_e_model = -g.c3 * m.r_e - m.d_r * m.z2;
        let rel = |fd: f64, model: f64| (fd - model).abs() / (1.0 + model.abs());
        worst = worst
            .max(rel(fd(before.alpha_r, after.alpha_r), m.alpha_r_dot))
            .max(rel(fd(before.u_e, after.u_e), u_e_model))
            .max(rel(fd(before.r_e, after.r_e), r_e_model));
    }
    worst
}

#[test]
fn analytic_derivatives_match_finite_differences() {
    for scenario in [Scenario::circle(), Scenario::sinusoid()] {
        // Exact rates: identities hold with the full quadratic damping.
        let e = check_derivatives(VehicleParams::JUBILEE, true, scenario);
        assert!(e < 1e-6, "exact rates, JUBILEE: {e:e}");
        // The paper's held-constant beta and gamma are exact only without
        // quadratic damping...
        let e = check_derivatives(linear_jubilee(), false, scenario);
        assert!(e < 1e-6, "held rates, linear damping: {e:e}");
        // ...and visibly not with it.
        let e = check_derivatives(VehicleParams::JUBILEE, false, scenario);
        assert!(e > 1e-4, "held rates, JUBILEE: {e:e}");
    }
}

/// Max of `f(outputs)` over `t >= from`, running the whole scenario.
fn steady_max(scenario: Scenario, from: f64, f: impl Fn(&auv_core::Outputs) -> f64) -> f64 {
    let mut sim = Simulation::new(scenario).unwrap();
    let mut worst = 0.0f64;
    sim.run_until(500.0, |o| {
        if o.t >= from {
            worst = worst.max(f(o));
        }
    })
    .unwrap();
    worst
}

#[test]
fn circle_and_sinusoid_converge_without_disturbance() {
    for scenario in [Scenario::circle(), Scenario::sinusoid()] {
        let pos = steady_max(scenario, 300.0, |o| o.pos_error);
        assert!(pos < 1e-6, "{:?}: {pos:e} m", scenario.trajectory.shape);
        let psi_e = steady_max(scenario, 300.0, |o| o.psi_e.abs());
        assert!(psi_e < 1e-6, "psi_e {psi_e:e} rad");
    }
    // On the circle the heading settles at the crab angle -delta, not at
    // psi_d: psi - psi_d = -delta.
    let mut sim = Simulation::new(Scenario::circle()).unwrap();
    run_to(&mut sim, 400.0);
    let o = sim.outputs().unwrap();
    assert!((o.heading_error + o.delta).abs() < 1e-6);
    assert!(o.delta.abs() > 0.01, "delta {}", o.delta);
}

#[test]
fn paper_disturbance_gives_bounded_errors() {
    for scenario in [
        Scenario::circle().with_paper_disturbance(),
        Scenario::sinusoid().with_paper_disturbance(),
    ] {
        let pos = steady_max(scenario, 300.0, |o| o.pos_error);
        let head = steady_max(scenario, 300.0, |o| o.heading_error.abs().to_degrees());
        let tau_r = steady_max(scenario, 0.0, |o| o.tau_r.abs());
        // Bounded, of the order of a metre and several degrees: the law has
        // no disturbance compensation.
        assert!(pos > 0.5 && pos < 2.0, "pos {pos}");
        assert!(head > 2.0 && head < 10.0, "heading {head}");
        assert!(tau_r < 15.0, "tau_r {tau_r}");
    }
}

#[test]
fn printed_gains_stop_at_the_margin() {
    let scenario = Scenario {
        gains: Gains::AS_PRINTED,
        ..Scenario::circle()
    };
    let mut sim = Simulation::new(scenario).unwrap();
    let mut peak_tau_r = 0.0f64;
    let err = sim
        .run_until(500.0, |o| peak_tau_r = peak_tau_r.max(o.tau_r.abs()))
        .unwrap_err();
    let SimError::Control(ControlError::MarginViolated {
        margin: Margin::DR,
        value,
        t,
        u_d,
        k2_bound,
        ..
    }) = err
    else {
        panic!("unexpected error {err}");
    };
    // Early, in the acceleration phase, below 1 m/s, with small torques.
    assert!(value < 0.1 && value > 0.09, "{value}");
    assert!((t - 34.0).abs() < 0.5, "t = {t}");
    assert!((u_d - 0.68).abs() < 0.01, "u_d = {u_d}");
    assert!(k2_bound > 2.0 && k2_bound < 2.3, "{k2_bound}");
    assert!(peak_tau_r < 1.0, "{peak_tau_r}");
    let msg = err.to_string();
    assert!(msg.contains("D_r") && msg.contains("K2 = 2"), "{msg}");
    // The state is kept at the last good step.
    assert!(sim.state().iter().all(|v| v.is_finite()));
    assert!((sim.time() - t).abs() < 0.011);
}

/// RK4 converges at fourth order on the closed loop (circle, no
/// disturbance), over a smooth 10 s stretch starting after the junction.
#[test]
fn rk4_is_fourth_order_on_closed_loop() {
    let mut sim = Simulation::new(Scenario::circle()).unwrap();
    run_to(&mut sim, 52.0);
    let (t0, x0) = (sim.time(), *sim.state());
    let end_state = |h: f64| {
        let mut s = Simulation::new(Scenario {
            step: h,
            ..Scenario::circle()
        })
        .unwrap();
        s.set_state(t0, x0).unwrap();
        let n = (10.0 / h).round() as usize;
        for _ in 0..n {
            s.step().unwrap();
        }
        *s.state()
    };
    let reference = end_state(0.005);
    let e1 = (end_state(0.2) - reference).norm();
    let e2 = (end_state(0.1) - reference).norm();
    let e3 = (end_state(0.05) - reference).norm();
    let (p1, p2) = ((e1 / e2).log2(), (e2 / e3).log2());
    assert!(
        (p1 - 4.0).abs() < 0.3 && (p2 - 4.0).abs() < 0.3,
        "{e1:e} {e2:e} {e3:e}"
    );
}

#[test]
fn condition1_on_the_default_circle() {
    let sim = Simulation::new(Scenario::circle()).unwrap();
    let c = sim.plant().coefficients();
    let report =
        check_condition1(c, &Trajectory::CIRCLE, 500.0, 0.01, Epsilons::default()).unwrap();
    // (3) fails only at the rest point s = 0; (4) fails while the reference
    // is slower than about 0.03 m/s; (5) and (7) hold.
    assert_eq!(report.eq3.first_failure, Some(0.0));
    assert!(report.eq3.last_failure.unwrap() < 1.6);
    assert_eq!(report.eq4.first_failure, Some(0.0));
    let last4 = report.eq4.last_failure.unwrap();
    assert!(last4 > 1.0 && last4 < 2.0, "{last4}");
    assert!(report.eq5.holds(), "{:?}", report.eq5);
    assert!(report.eq7.holds());
    assert!(!report.holds());
    assert!(report.eq6_singular_at.is_none());
    // The delta of the check agrees with the closed loop at steady state.
    let mut sim = Simulation::new(Scenario::circle()).unwrap();
    run_to(&mut sim, 500.0);
    assert!((report.delta_end - sim.state()[6]).abs() < 1e-4);
    // The printed sinusoid comes closest to (7), with |delta| up to 0.40 rad
    // (docs/paper-notes.md section 4): (7) still holds, with less slack than
    // on the default circle. Measured: 0.39527 rad at s = 54.85 s; the note
    // gives two digits, so the tolerance is half a unit of the second.
    let eps = Epsilons::default();
    let printed = check_condition1(c, &Trajectory::SINUSOID_AS_PRINTED, 500.0, 0.01, eps).unwrap();
    assert!(printed.eq7.worst_slack < report.eq7.worst_slack);
    assert!(printed.eq7.holds(), "{:?}", printed.eq7);
    let max_delta = core::f64::consts::FRAC_PI_4 - eps.eps4 - printed.eq7.worst_slack;
    assert!(
        (max_delta - 0.40).abs() < 0.005,
        "|delta| up to {max_delta} rad"
    );
    // A horizon that would never end is refused.
    let e = check_condition1(
        c,
        &Trajectory::CIRCLE,
        f64::INFINITY,
        0.01,
        Epsilons::default(),
    );
    assert_eq!(e.unwrap_err().name, "horizon");
}

#[test]
fn open_loop_surge_reaches_terminal_speed() {
    // d11 u + dn11 u² = tau_u: for tau_u = 9.53 N, u = 1 m/s.
    let mut sim = Simulation::new(Scenario {
        mode: ControlMode::OpenLoop,
        ..Scenario::circle()
    })
    .unwrap();
    sim.set_open_loop(9.53, 0.0).unwrap();
    run_to(&mut sim, 200.0);
    let o = sim.outputs().unwrap();
    assert!((o.u - 1.0).abs() < 1e-9, "{}", o.u);
    assert_eq!((o.v, o.r), (0.0, 0.0));
    assert!(o.d_r.is_nan());
}

//! The earth-fixed current (docs/current.md) in the closed loop: the drift
//! of a vehicle at rest in the water, still water as the paper's plant, and
//! the compensated law's goal under a current (docs/compensated.md
//! section 9).

use auv_core::current::Current;
use auv_core::sim::PAPER_DISTURBANCE;
use auv_core::{ControlMode, Scenario, Simulation};

/// Open loop with no thrust from `initial` in the current `c`.
fn drifting(c: Current, initial: [f64; 6]) -> Simulation {
    let mut s = Scenario::circle();
    s.mode = ControlMode::OpenLoop;
    s.current = c;
    s.initial = Some(initial);
    Simulation::new(s).unwrap()
}

/// At rest relative to the water (`nu = nu_c`) and with no thrust, nothing
/// acts on the vehicle: it drifts with the current,
/// `x = x0 + V_c cos(beta_c) t`, `y = y0 + V_c sin(beta_c) t`, its heading
/// fixed.
#[test]
fn at_rest_in_the_water_it_drifts_with_the_current() {
    for (speed, dir, psi) in [(0.3f64, 0.7f64, 0.0f64), (0.2, -2.0, 1.2), (1.5, 3.0, -2.5)] {
        let c = Current::new(speed, dir);
        let [u_c, v_c] = auv_core::current::body(c.earth(), psi.sin(), psi.cos());
        let mut sim = drifting(c, [3.0, -4.0, psi, u_c, v_c, 0.0]);
        sim.advance(100.0).unwrap();
        let o = sim.outputs().unwrap();
        let (xe, ye) = (
            3.0 + speed * dir.cos() * 100.0,
            -4.0 + speed * dir.sin() * 100.0,
        );
        assert!(
            (o.x - xe).abs() < 1e-9 && (o.y - ye).abs() < 1e-9,
            "{} {}",
            o.x - xe,
            o.y - ye
        );
        assert!((o.psi - psi).abs() < 1e-12 && o.r.abs() < 1e-12);
    }
}

/// A vehicle at rest over the ground in a current is carried off towards
/// the current's direction, and its velocity over the ground tends to the
/// current's as drag takes up the difference.
#[test]
fn at_rest_over_the_ground_it_is_carried_away() {
    let c = Current::new(0.25, 0.5);
    let mut sim = drifting(c, [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    sim.advance(200.0).unwrap();
    let o = sim.outputs().unwrap();
    // The course over ground points the way the water flows.
    let (vx, vy) = (
        o.u * o.psi.cos() - o.v * o.psi.sin(),
        o.u * o.psi.sin() + o.v * o.psi.cos(),
    );
    assert!((vx - 0.25 * 0.5f64.cos()).abs() < 1e-3, "{vx}");
    assert!((vy - 0.25 * 0.5f64.sin()).abs() < 1e-3, "{vy}");
}

/// A current of speed 0 is still water whatever its direction: the runs
/// are bit for bit those without a current.
#[test]
fn a_current_of_speed_zero_is_still_water() {
    for mode in [ControlMode::Backstepping, ControlMode::Compensated] {
        let mut base = Scenario::sinusoid().with_paper_disturbance();
        base.mode = mode;
        let mut still = base;
        still.current = Current::new(0.0, 1.3);
        let (mut a, mut b) = (
            Simulation::new(base).unwrap(),
            Simulation::new(still).unwrap(),
        );
        a.advance(120.0).unwrap();
        b.advance(120.0).unwrap();
        let (xa, xb) = (a.snapshot().x, b.snapshot().x);
        assert_eq!(xa.map(f64::to_bits), xb.map(f64::to_bits));
    }
}

/// Changing the current between steps changes the velocity relative to the
/// water at once and not the state.
#[test]
fn a_new_current_keeps_the_state() {
    let mut sim = Simulation::new(Scenario::circle()).unwrap();
    sim.advance(60.0).unwrap();
    let before = sim.snapshot().x;
    sim.set_current(Current::new(0.2, 1.0)).unwrap();
    assert_eq!(sim.snapshot().x, before);
    let e = sim.set_current(Current::new(-0.2, 1.0)).unwrap_err();
    assert_eq!(e.name, "current_speed");
    assert_eq!(
        sim.scenario().current,
        Current::new(0.2, 1.0),
        "nothing changed"
    );
}

/// Steady position error (300-500 s, m), the time from which the error
/// stays within 0.5 m (s), and the steady thrust of the busier thruster (N).
fn run(s: Scenario) -> (f64, f64, f64) {
    let k = s.thrusters.k;
    let mut sim = Simulation::new(s).unwrap();
    let (mut steady, mut last_out, mut thrust) = (0.0f64, 0.0f64, 0.0f64);
    sim.run_until(500.0, |o| {
        if o.pos_error > 0.5 {
            last_out = o.t;
        }
        if o.t >= 300.0 {
            steady = steady.max(o.pos_error);
            let t = |n: f64| (k * n * n.abs()).abs();
            thrust = thrust.max(t(o.n_p)).max(t(o.n_s));
        }
    })
    .unwrap();
    (steady, last_out, thrust)
}

/// The goal of the compensated law under a current of 0.2 m/s from each of
/// 8 directions, on both paths, with and without the paper's body
/// disturbance: steady error <= 0.01 m, within 0.5 m from 60 s at the
/// latest, steady thrust within the 28.44 N rating. Measured: at most
/// 9.2e-3 m (sinusoid, current along the x axis), within 0.5 m from
/// 53.9 s at the latest, 8.8 N.
#[test]
fn the_compensated_law_holds_the_track_in_a_current() {
    for base in [Scenario::circle(), Scenario::sinusoid()] {
        for dis in [[0.0; 3], PAPER_DISTURBANCE] {
            for k in 0..8 {
                let dir = f64::from(k) * core::f64::consts::FRAC_PI_4;
                let mut s = base;
                s.mode = ControlMode::Compensated;
                s.disturbance = dis;
                s.current = Current::new(0.2, dir);
                let (steady, within, thrust) = run(s);
                let case = format!("{:?} {dis:?} {k}", base.trajectory);
                assert!(steady <= 0.01, "{case}: steady {steady}");
                assert!(within <= 60.0, "{case}: within 0.5 m from {within}");
                assert!(
                    thrust <= auv_core::thruster::RATED_THRUST,
                    "{case}: {thrust}"
                );
            }
        }
    }
}

/// At 0.3 m/s, beyond the goal's speed, the law still runs through from
/// every direction (no margin stop) and keeps the track to centimetres
/// (measured at most 0.015 m, sinusoid).
#[test]
fn a_stronger_current_stops_nothing() {
    for base in [Scenario::circle(), Scenario::sinusoid()] {
        for dis in [[0.0; 3], PAPER_DISTURBANCE] {
            for k in 0..8 {
                let mut s = base;
                s.mode = ControlMode::Compensated;
                s.disturbance = dis;
                s.current = Current::new(0.3, f64::from(k) * core::f64::consts::FRAC_PI_4);
                let (steady, _, _) = run(s);
                assert!(
                    steady <= 0.02,
                    "{:?} {dis:?} {k}: {steady}",
                    base.trajectory
                );
            }
        }
    }
}

/// The paper's law has no way to know the current: it keeps the track only
/// to metres (measured 2.5 m on the circle, 2.3 m on the sinusoid at
/// 0.2 m/s).
#[test]
fn the_papers_law_drifts_off_in_a_current() {
    for base in [Scenario::circle(), Scenario::sinusoid()] {
        let mut s = base;
        s.current = Current::new(0.2, 0.0);
        let (steady, _, _) = run(s);
        assert!(steady > 0.5, "{steady}");
    }
}

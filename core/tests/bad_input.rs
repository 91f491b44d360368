//! Every public constructor and setter refuses NaN, infinite, zero and
//! negative values where they are not physical, naming the value, and no
//! public function panics on them.

use auv_core::thruster::Thrusters;
use auv_core::{Gains, PathFrame, Reference, Scenario, Shape, Simulation, Trajectory};

type Mutation = fn(&mut Scenario, f64);

fn field_cases() -> Vec<(&'static str, Mutation, &'static [f64])> {
    const NAN_INF: &[f64] = &[f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
    const NON_POS: &[f64] = &[f64::NAN, f64::INFINITY, 0.0, -1.0];
    vec![
        ("m", |s, v| s.vehicle.m = v, NON_POS),
        ("Iz", |s, v| s.vehicle.iz = v, NON_POS),
        ("xg", |s, v| s.vehicle.xg = v, NAN_INF),
        (
            "X_udot",
            |s, v| s.vehicle.x_udot = v,
            &[f64::NAN, 39.0, 100.0],
        ),
        ("Y_vdot", |s, v| s.vehicle.y_vdot = v, &[f64::NAN, 39.0]),
        ("N_rdot", |s, v| s.vehicle.n_rdot = v, &[f64::INFINITY, 3.7]),
        ("Y_v", |s, v| s.vehicle.y_v = v, &[f64::NAN, 0.0, 62.45]),
        ("X_u", |s, v| s.vehicle.x_u = v, &[f64::NAN, 2.12]),
        ("N_r", |s, v| s.vehicle.n_r = v, &[f64::NAN, 31.25]),
        ("C1", |s, v| s.gains.c1 = v, NON_POS),
        ("C2", |s, v| s.gains.c2 = v, NON_POS),
        ("C3", |s, v| s.gains.c3 = v, NON_POS),
        ("K1", |s, v| s.gains.k1 = v, NON_POS),
        ("K2", |s, v| s.gains.k2 = v, NON_POS),
        ("accel", |s, v| s.trajectory.accel = v, NON_POS),
        ("accel_time", |s, v| s.trajectory.accel_time = v, NON_POS),
        ("lever", |s, v| s.thrusters.lever = v, NON_POS),
        ("k_thrust", |s, v| s.thrusters.k = v, NON_POS),
        ("max_thrust", |s, v| s.thrusters.max_thrust = v, NON_POS),
        ("tau_dis_u", |s, v| s.disturbance[0] = v, NAN_INF),
        ("tau_dis_r", |s, v| s.disturbance[2] = v, NAN_INF),
        (
            "step",
            |s, v| s.step = v,
            &[f64::NAN, 0.0, -0.01, 2.0, 5e-324],
        ),
        (
            "psi0",
            |s, v| s.initial = Some([0.0, 0.0, v, 0.0, 0.0, 0.0]),
            NAN_INF,
        ),
    ]
}

#[test]
fn scenario_fields_are_refused_by_name() {
    for (name, mutate, values) in field_cases() {
        for &v in values {
            let mut s = Scenario::circle();
            mutate(&mut s, v);
            let err = Simulation::new(s).expect_err(name);
            assert_eq!(err.name, name, "{name} = {v}: {err}");
            let msg = err.to_string();
            assert!(msg.contains(name), "{msg}");
        }
    }
}

#[test]
fn trajectory_shapes_are_refused_by_name() {
    let cases = [
        (
            Shape::Circle {
                radius: 0.0,
                rate: 0.04,
                y_offset: 25.0,
            },
            "radius",
        ),
        (
            Shape::Circle {
                radius: 25.0,
                rate: 0.0,
                y_offset: 25.0,
            },
            "rate",
        ),
        (
            Shape::Circle {
                radius: 25.0,
                rate: f64::NAN,
                y_offset: 25.0,
            },
            "rate",
        ),
        (
            Shape::Sinusoid {
                amplitude: f64::INFINITY,
                wavenumber: 0.032,
            },
            "amplitude",
        ),
        (
            Shape::Sinusoid {
                amplitude: 10.0,
                wavenumber: f64::NAN,
            },
            "wavenumber",
        ),
    ];
    for (shape, name) in cases {
        let s = Scenario {
            trajectory: Trajectory {
                shape,
                ..Trajectory::CIRCLE
            },
            ..Scenario::circle()
        };
        assert_eq!(Simulation::new(s).unwrap_err().name, name);
    }
}

#[test]
fn setters_refuse_and_keep_the_old_value() {
    let mut sim = Simulation::new(Scenario::circle()).unwrap();
    sim.advance(1.0).unwrap();
    let before = *sim.state();
    let snap = sim.snapshot();
    assert_eq!(
        sim.set_disturbance([0.0, f64::NAN, 0.0]).unwrap_err().name,
        "tau_dis_v"
    );
    assert_eq!(sim.scenario().disturbance, [0.0; 3]);
    let bad = Gains {
        k1: -2.0,
        ..Gains::DEFAULT
    };
    assert_eq!(sim.set_gains(bad).unwrap_err().name, "K1");
    assert_eq!(sim.scenario().gains, Gains::DEFAULT);
    let th = Thrusters {
        lever: f64::INFINITY,
        ..Thrusters::JUBILEE
    };
    assert_eq!(sim.set_thrusters(th).unwrap_err().name, "lever");
    assert_eq!(sim.scenario().thrusters, Thrusters::JUBILEE);
    assert_eq!(
        sim.set_open_loop(f64::NAN, 0.0).unwrap_err().name,
        "tau_u_in"
    );
    let mut x = before;
    x[4] = f64::INFINITY;
    assert_eq!(sim.set_state(1.0, x).unwrap_err().name, "v");
    assert_eq!(sim.snapshot(), snap, "refused set_state moved the run");
    for dt in [f64::NAN, f64::INFINITY, -1.0, 1e300] {
        let err = sim.advance(dt).unwrap_err().to_string();
        assert!(err.contains("dt"), "{err}");
        assert_eq!(sim.snapshot(), snap, "refused advance({dt}) moved the run");
    }
    assert_eq!(*sim.state(), before);
    assert_eq!(sim.time(), 1.0);
    // Zero and subnormal advances are no-ops or a single tiny step: either
    // way the clock and the state stay exactly where they were (5e-324 s is
    // far below the resolution of t = 1 s).
    sim.advance(0.0).unwrap();
    assert_eq!(sim.snapshot(), snap, "advance(0) moved the run");
    sim.advance(5e-324).unwrap();
    assert_eq!(*sim.state(), before);
    assert_eq!(sim.time(), 1.0);
}

#[test]
fn public_functions_do_not_panic_on_non_finite_input() {
    for s in [f64::NAN, f64::INFINITY, -1.0, 1e308] {
        for traj in [
            Trajectory::CIRCLE,
            Trajectory::SINUSOID,
            Trajectory::STRAIGHT,
        ] {
            let f = PathFrame::from_sample(&traj.sample(s));
            let all = [
                f.p[0],
                f.p[1],
                f.psi_d,
                f.speed,
                f.speed_dot,
                f.speed_ddot,
                f.rbar,
                f.rbar_dot,
            ];
            if s.is_finite() {
                // Before the start and far along the path: a defined frame.
                assert!(all.iter().all(|v| v.is_finite()), "s = {s}: {f:?}");
            } else {
                // A non-finite path parameter shows in the position instead
                // of giving a plausible point.
                assert!(!f.p.iter().all(|v| v.is_finite()), "s = {s}: {f:?}");
            }
        }
    }
    let th = Thrusters {
        saturate: true,
        ..Thrusters::JUBILEE
    };
    // NaN passes through the saturation instead of being clipped into a
    // plausible thrust...
    let a = th.allocate(f64::NAN, f64::INFINITY);
    for v in [a.t_p, a.t_s, a.n_p, a.n_s, a.tau_u, a.tau_r] {
        assert!(v.is_nan(), "{a:?}");
    }
    // ...while an infinite yaw demand saturates both thrusters, in opposite
    // directions.
    let a = th.allocate(0.0, f64::INFINITY);
    assert!(a.saturated, "{a:?}");
    assert_eq!((a.t_p, a.t_s), (th.max_thrust, -th.max_thrust));
    assert_eq!(a.tau_u, 0.0);
    assert_eq!(a.tau_r, 2.0 * th.max_thrust * th.lever);
    assert!((a.n_p - th.rpm(th.max_thrust)).abs() < 1e-9 && a.n_s == -a.n_p);
    assert!(auv_core::controller::wrap_angle(f64::NAN).is_nan());
    // A state far outside the envelope ends in an error, not a panic.
    let mut sim = Simulation::new(Scenario::circle()).unwrap();
    let mut x = *sim.state();
    x[3] = 1e200;
    x[5] = -1e200;
    sim.set_state(60.0, x).unwrap();
    assert!(sim.step().is_err());
    assert!(sim.outputs().is_err());
}

//! The path-following law closing the loop on JUBILEE's plant (eq. 2) on a
//! straight leg in a current, integrated here with its own RK4.

use core::f64::consts::PI;

use nalgebra::Vector3;

use super::*;
use crate::controller::wrap_angle;
use crate::params::VehicleParams;
use crate::thruster::{Thrusters, RATED_THRUST};

const DT: f64 = 0.05;

fn follower(law: LosLaw) -> PathFollower {
    PathFollower {
        law,
        los: LosGains {
            lookahead: 10.0,
            gamma: 0.002,
            kappa: 0.25,
            beta_max: 0.6,
            filter_omega: 0.2,
            filter_rate_max: f64::INFINITY,
        },
        autopilot: AutopilotGains {
            omega_u: 0.2,
            omega_psi: 0.5,
        },
        cruise_speed: 1.0,
        accel: 0.02,
    }
}

/// `[x, y, psi, u, v, r]` and the law's states.
#[derive(Clone, Copy)]
struct X {
    eta: [f64; 3],
    nu: Vector3<f64>,
    s: FollowerState,
}

struct Run {
    y_e: Vec<f64>,
    last: X,
    crab_hat: f64,
    peak_thrust: f64,
}

fn rates(f: &PathFollower, plant: &Plant, leg: &Leg, current: [f64; 2], x: &X) -> (X, f64) {
    let (s, c) = libm::sincos(x.eta[2]);
    let nu_c = [
        c * current[0] + s * current[1],
        -s * current[0] + c * current[1],
    ];
    let nu_r = Vector3::new(x.nu[0] - nu_c[0], x.nu[1] - nu_c[1], x.nu[2]);
    let out = f.evaluate(plant, leg, x.eta, &nu_r, &x.s);
    let tau = Vector3::new(out.tau_u, 0.0, out.tau_r);
    let nu_dot = plant.nu_dot_in_current(&x.nu, nu_c, &tau, &Vector3::zeros());
    let (u, v, r) = (x.nu[0], x.nu[1], x.nu[2]);
    let a = Thrusters::JUBILEE.allocate(out.tau_u, out.tau_r);
    let d = X {
        eta: [u * c - v * s, u * s + v * c, r],
        nu: nu_dot,
        s: out.rates,
    };
    (d, a.t_p.abs().max(a.t_s.abs()))
}

fn axpy(x: &X, h: f64, d: &X) -> X {
    let s = &x.s;
    let ds = &d.s;
    X {
        eta: [
            x.eta[0] + h * d.eta[0],
            x.eta[1] + h * d.eta[1],
            x.eta[2] + h * d.eta[2],
        ],
        nu: x.nu + d.nu * h,
        s: FollowerState {
            los: s.los + h * ds.los,
            psi_d: s.psi_d + h * ds.psi_d,
            r_d: s.r_d + h * ds.r_d,
            u_d: s.u_d + h * ds.u_d,
            z_u: s.z_u + h * ds.z_u,
            z_psi: s.z_psi + h * ds.z_psi,
        },
    }
}

fn run(law: LosLaw, leg_angle: f64, current: [f64; 2], offset: f64, seconds: f64) -> Run {
    run_with(follower(law), leg_angle, current, offset, seconds)
}

fn run_with(f: PathFollower, leg_angle: f64, current: [f64; 2], offset: f64, seconds: f64) -> Run {
    let plant = Plant::new(&VehicleParams::JUBILEE).unwrap();
    let (s, c) = libm::sincos(leg_angle);
    let leg = Leg::new([0.0, 0.0], [3000.0 * c, 3000.0 * s]).unwrap();
    let nu0 = Vector3::zeros();
    let mut x = X {
        eta: [-offset * s, offset * c, leg_angle],
        nu: nu0,
        s: f.initial_state(leg_angle, &nu0),
    };
    let mut y_e = Vec::new();
    let mut peak_thrust = 0.0f64;
    for _ in 0..(seconds / DT) as usize {
        let (k1, t1) = rates(&f, &plant, &leg, current, &x);
        let (k2, _) = rates(&f, &plant, &leg, current, &axpy(&x, DT / 2.0, &k1));
        let (k3, _) = rates(&f, &plant, &leg, current, &axpy(&x, DT / 2.0, &k2));
        let (k4, _) = rates(&f, &plant, &leg, current, &axpy(&x, DT, &k3));
        peak_thrust = peak_thrust.max(t1);
        let mut n = axpy(&x, DT / 6.0, &k1);
        n = axpy(&n, DT / 3.0, &k2);
        n = axpy(&n, DT / 3.0, &k3);
        x = axpy(&n, DT / 6.0, &k4);
        y_e.push(leg.errors([x.eta[0], x.eta[1]]).cross);
    }
    let crab_hat = f.law.crab_angle(&f.los, x.s.los);
    Run {
        y_e,
        last: x,
        crab_hat,
        peak_thrust,
    }
}

/// The course over ground at `x`, rad (`nu` is the velocity over ground).
fn course(x: &X) -> f64 {
    let (s, c) = libm::sincos(x.eta[2]);
    let (u, v) = (x.nu[0], x.nu[1]);
    libm::atan2(u * s + v * c, u * c - v * s)
}

#[test]
fn alos_holds_the_line_in_a_current_from_eight_directions() {
    for k in 0..8 {
        let dir = k as f64 * PI / 4.0;
        let current = [0.2 * dir.cos(), 0.2 * dir.sin()];
        let leg_angle = 0.4;
        let r = run(LosLaw::Alos, leg_angle, current, 5.0, 900.0);
        let steady = &r.y_e[(600.0 / DT) as usize..];
        let worst = steady.iter().fold(0.0f64, |m, e| m.max(e.abs()));
        assert!(worst <= 0.05, "current towards {k}*45 deg: |y_e| {worst} m");
        // The estimate is the crab angle: the course is the leg's.
        let chi = course(&r.last);
        let crab = wrap_angle(chi - r.last.eta[2]);
        assert!(wrap_angle(chi - leg_angle).abs() < 1e-3, "course {chi}");
        assert!(
            (r.crab_hat - crab).abs() < 2e-3,
            "beta_hat {} crab {crab}",
            r.crab_hat
        );
        assert!(
            r.peak_thrust <= RATED_THRUST,
            "peak thrust {} N",
            r.peak_thrust
        );
        // A cross current needs a crab angle of the current's size.
        let across = 0.2 * (dir - leg_angle).sin();
        if across.abs() > 0.1 {
            assert!(crab.abs() > 0.05, "crab {crab} for {across} m/s across");
        }
    }
}

#[test]
fn ilos_holds_the_line_in_a_cross_current() {
    let current = [0.0, 0.2];
    let r = run(LosLaw::Ilos, 0.0, current, 5.0, 1500.0);
    let steady = &r.y_e[(1200.0 / DT) as usize..];
    let worst = steady.iter().fold(0.0f64, |m, e| m.max(e.abs()));
    assert!(worst <= 0.05, "|y_e| {worst} m");
    let chi = course(&r.last);
    assert!(wrap_angle(chi).abs() < 1e-3, "course {chi}");
    let crab = wrap_angle(chi - r.last.eta[2]);
    assert!(
        (r.crab_hat - crab).abs() < 2e-3,
        "crab_hat {} crab {crab}",
        r.crab_hat
    );
}

#[test]
fn plain_los_would_leave_an_offset_in_a_cross_current() {
    // The check that the adaptation is what holds the line: ALOS with
    // gamma = 0 is plain LOS, which settles off the line.
    let mut f = follower(LosLaw::Alos);
    f.los.gamma = 0.0;
    let r = run_with(f, 0.0, [0.0, 0.2], 0.0, 600.0);
    let y_e = *r.y_e.last().unwrap();
    assert!(y_e > 1.0, "plain LOS offset {y_e} m");
}

#[test]
fn settings_outside_the_stable_bounds_are_refused_by_name() {
    let ok = follower(LosLaw::Ilos);
    assert!(ok.validate().is_ok());
    let cases: [(&str, PathFollower); 6] = [
        (
            "lookahead",
            PathFollower {
                los: LosGains {
                    lookahead: 0.0,
                    ..ok.los
                },
                ..ok
            },
        ),
        (
            "lookahead",
            PathFollower {
                los: LosGains {
                    lookahead: f64::NAN,
                    ..ok.los
                },
                ..ok
            },
        ),
        // U / (4 Delta^2) = 0.0025 1/s at 1 m/s and 10 m.
        (
            "gamma_alos",
            PathFollower {
                los: LosGains {
                    gamma: 0.003,
                    ..ok.los
                },
                ..ok
            },
        ),
        (
            "kappa_ilos",
            PathFollower {
                los: LosGains {
                    kappa: 0.3,
                    ..ok.los
                },
                ..ok
            },
        ),
        (
            "kappa_ilos",
            PathFollower {
                los: LosGains {
                    kappa: 0.0,
                    ..ok.los
                },
                ..ok
            },
        ),
        (
            "cruise_speed",
            PathFollower {
                cruise_speed: -1.0,
                ..ok
            },
        ),
    ];
    for (name, f) in cases {
        assert_eq!(f.validate().unwrap_err().name, name);
    }
    // ALOS does not read kappa.
    let alos = PathFollower {
        law: LosLaw::Alos,
        los: LosGains {
            kappa: 0.0,
            ..ok.los
        },
        ..ok
    };
    assert!(alos.validate().is_ok());
}

//! An ocean current and the paper's disturbance through the [`Runner`]:
//! what its frames show of them (the crab angle, the velocity through the
//! water, the compensated law's estimates of the current and of the
//! disturbance). The core's own tests (core/tests/current.rs,
//! core/tests/compensated.rs) check the tracking errors on the circle and
//! the sinusoid, not these frame values, so they are checked here.

use auv_core::{ControlMode, Current};
use auv_web::config::preset;
use auv_web::{Config, Runner, FRAME_FIELDS};

fn field(name: &str) -> usize {
    FRAME_FIELDS.iter().position(|(n, _)| *n == name).unwrap()
}

fn run_to_end(config: Config) -> Runner {
    let mut r = Runner::new(config).unwrap();
    while !r.finished() {
        r.step(10_000).unwrap();
    }
    r
}

/// A current of `speed` (m/s) towards +y, across the straight line.
fn beam(speed: f64) -> Current {
    Current::new(speed, core::f64::consts::FRAC_PI_2)
}

#[test]
fn a_beam_current_on_the_straight_line_sets_the_vehicle_crabbing() {
    let config = Config {
        scenario: preset("straight").unwrap(),
        current: beam(0.2),
        ..Config::default()
    };
    let paper = run_to_end(config.clone());
    let comp = run_to_end(Config {
        controller: ControlMode::Compensated,
        ..config
    });
    for r in [&paper, &comp] {
        let at = |n: &str| r.current()[field(n)];
        // At 1 m/s along x over the ground, through water that moves at
        // 0.2 m/s along y: the bow points into the current, along
        // (1, -0.2) (pure surge through the water), so the course leads
        // the heading by atan(0.2) = 11.31 deg and u_r = |(1, -0.2)|.
        assert!(
            (at("crab_angle") - 0.2f64.atan()).abs() < 1e-6,
            "{}",
            at("crab_angle").to_degrees()
        );
        assert!((at("u_r") - 1.04f64.sqrt()).abs() < 1e-6, "{}", at("u_r"));
        assert!(at("v_r").abs() < 1e-6, "{}", at("v_r"));
    }
    // The paper's law holds the line 2.1 m down-current; the compensated
    // law runs in the estimated water and stays on it.
    let e = |r: &Runner| r.current()[field("pos_error")];
    assert!((e(&paper) - 2.1).abs() < 0.01, "paper's law: {}", e(&paper));
    assert!(e(&comp) < 1e-3, "compensated: {}", e(&comp));
    assert_eq!(paper.current()[field("current_y_hat")], 0.0);
}

#[test]
fn the_compensated_law_estimates_the_current_on_the_circle() {
    // On the circle the heading turns, which tells the earth-fixed
    // current from a body force (docs/compensated.md): the estimate
    // finds 0.2 m/s towards +y.
    let r = run_to_end(Config {
        controller: ControlMode::Compensated,
        current: beam(0.2),
        ..Config::default()
    });
    let at = |n: &str| r.current()[field(n)];
    assert!(at("current_x_hat").abs() < 0.005, "{}", at("current_x_hat"));
    assert!(
        (at("current_y_hat") - 0.2).abs() < 0.005,
        "{}",
        at("current_y_hat")
    );
    assert!(at("pos_error") < 1e-3, "{}", at("pos_error"));
}

#[test]
fn the_frames_carry_the_compensated_laws_estimate_of_the_disturbance() {
    let disturbed = Config::default().with_paper_disturbance();
    let comp = run_to_end(Config {
        controller: ControlMode::Compensated,
        ..disturbed
    });
    let hat = |n: &str| comp.current()[field(n)];
    assert!(hat("pos_error") < 0.01, "compensated: {}", hat("pos_error"));
    // The surge and yaw estimates have found the disturbance.
    assert!(
        (hat("tau_dis_u_hat") - 5.0).abs() < 0.05,
        "{}",
        hat("tau_dis_u_hat")
    );
    assert!(
        (hat("tau_dis_r_hat") - 2.0).abs() < 0.05,
        "{}",
        hat("tau_dis_r_hat")
    );
}

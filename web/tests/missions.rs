//! The paths the page draws and the waypoint missions it runs: the run's
//! reference path, a mission tracked through the [`Runner`] as the core
//! tracks it, its planned path before any run ([`plan`]), and a refused
//! mission, which leaves the run as it was.

use auv_core::{ControlMode, Scenario, Simulation};
use auv_web::config::preset;
use auv_web::{plan, Config, ErrorFields, Mission, Runner, WebError, FRAME_FIELDS};

fn field(name: &str) -> usize {
    FRAME_FIELDS.iter().position(|(n, _)| *n == name).unwrap()
}

#[test]
fn reference_path_is_the_core_trajectory() {
    let r = Runner::new(Config::default()).unwrap();
    let p = r.reference_path(0.5).unwrap();
    assert_eq!(p.len(), 2 * 1001);
    // End of the acceleration phase (s = 50): (25, 0).
    assert_eq!((p[200], p[201]), (25.0, 0.0));
    // Circle of radius 25 m about (25, -25).
    for xy in p[202..].chunks(2) {
        assert!((((xy[0] - 25.0).powi(2) + (xy[1] + 25.0).powi(2)).sqrt() - 25.0).abs() < 1e-9);
    }
    assert_eq!(r.reference_path(0.0).unwrap_err().kind(), "param");
    assert!(r.reference_path(1e-5).is_err());
}

fn mission(points: &[[f64; 2]]) -> Mission {
    Mission {
        points: points.to_vec(),
        ..Mission::default()
    }
}

/// The survey's waypoints, as the page's editor starts from them.
fn survey() -> Mission {
    mission(auv_core::Waypoints::survey().points())
}

#[test]
fn a_mission_is_tracked_like_the_core_tracks_it() {
    let config = Config {
        waypoints: Some(survey()),
        duration: 900.0,
        ..Config::default()
    };
    let mut r = Runner::new(config).unwrap();
    let mut sim =
        Simulation::with_waypoints(Scenario::circle(), auv_core::Waypoints::survey()).unwrap();
    assert_eq!(r.leg(), 1);
    let mut worst: f64 = 0.0;
    while !r.finished() {
        r.step(1000).unwrap();
        worst = worst.max(r.current()[field("pos_error")]);
    }
    for _ in 0..90_000 {
        sim.step().unwrap();
    }
    assert_eq!(r.simulation().state(), sim.state());
    // docs/waypoints.md section 5: 8.5e-8 m over the survey.
    assert!(worst < 1e-6, "{worst}");
    // At 900 s the reference is past the last waypoint (826.7 s), on
    // the last leg.
    assert_eq!(r.leg(), 11);
    // The run's reference path is the mission's: it starts on the first
    // waypoint, and at 60 s it is at the end of the start, x = 0.
    let path = r.reference_path(1.0).unwrap();
    assert_eq!(path.len(), 2 * 901);
    assert_eq!([path[0], path[1]], [-34.8, 0.0].map(|v: f64| v));
    assert!(path[120].abs() < 1e-9 && path[121] == 0.0, "{}", path[120]);
}

#[test]
fn the_plan_ends_on_the_last_waypoint() {
    let m = mission(&[[0.0, 0.0], [100.0, 0.0], [100.0, 60.0]]);
    let p = plan(&m, 0.5).unwrap();
    let n = p.path.len();
    assert_eq!([p.path[0], p.path[1]], [0.0, 0.0]);
    let last = [p.path[n - 2], p.path[n - 1]];
    assert!(
        (last[0] - 100.0).abs() < 1e-9 && (last[1] - 60.0).abs() < 1e-9,
        "{last:?}"
    );
    let built = m.build().unwrap();
    assert_eq!(p.arrival_time, built.arrival_time());
    assert_eq!(n / 2, (p.arrival_time / 0.5).ceil() as usize + 1);
    assert!((p.turn_radius - 5.7408).abs() < 1e-4);
    // The corner is cut: no sample comes closer to (100, 0) than the
    // pass distance less the sampling's chord error.
    let pass = built.pass_distance(1);
    let closest = p
        .path
        .chunks(2)
        .map(|q| ((q[0] - 100.0).powi(2) + q[1].powi(2)).sqrt())
        .fold(f64::INFINITY, f64::min);
    assert!(
        closest > 0.95 * pass && closest < 1.05 * pass,
        "{closest} {pass}"
    );
    let e = plan(&m, 0.0).unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid dt = 0: must be positive and give at most 1e6 points"
    );
}

#[test]
fn a_refused_mission_leaves_the_run_as_it_was() {
    let mut r = Runner::new(Config::default()).unwrap();
    r.step(100).unwrap();
    let state = *r.simulation().state();
    let e = r
        .set_waypoints(Some(mission(&[[0.0, 0.0], [100.0, 0.0], [100.5, 0.0]])))
        .unwrap_err();
    assert_eq!(
        e.fields(),
        ErrorFields::Param {
            param: "waypoints",
            value: 0.5,
            reason: e_reason(&e),
            index: Some(2),
        }
    );
    assert_eq!(*r.simulation().state(), state);
    assert_eq!(r.steps(), 100);
    assert_eq!(r.config().waypoints, None);
    let e = plan(&mission(&[[0.0, 0.0], [100.0, 0.0], [100.5, 0.0]]), 1.0).unwrap_err();
    assert!(matches!(
        e.fields(),
        ErrorFields::Param { index: Some(2), .. }
    ));
    // Accepted: the run restarts on the mission; a preset ends it.
    r.set_waypoints(Some(survey())).unwrap();
    assert_eq!(r.steps(), 0);
    assert_eq!(r.simulation().state()[1], 0.0);
    // On the first waypoint (-34.8, 0), less eq. (10)'s offset.
    let eps = r.simulation().plant().coefficients().eps();
    assert!(
        (r.simulation().state()[0] - (-34.8 - eps)).abs() < 1e-9,
        "{}",
        r.simulation().state()
    );
    assert_eq!(r.leg(), 1);
    r.set_scenario(preset("sinusoid").unwrap()).unwrap();
    assert_eq!(r.config().waypoints, None);
    assert_eq!(r.leg(), 0);
    // A change of law keeps the mission.
    r.set_waypoints(Some(survey())).unwrap();
    r.set_controller(ControlMode::Compensated).unwrap();
    assert_eq!(r.config().waypoints, Some(survey()));
    assert!(r.simulation().waypoints().is_some());
}

fn e_reason(e: &WebError) -> &'static str {
    match e.fields() {
        ErrorFields::Param { reason, .. } => reason,
        _ => "",
    }
}

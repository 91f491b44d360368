//! The run as the page drives it ([`Runner`]): its stepping and frames, step
//! for step those of the core; the end of the run; a stop, sticky until a
//! change lets the run go on; and the changes of parameters during a run,
//! each applied or refused by its public name.

use auv_core::{ControlMode, Current, Gains, ObserverGains, Scenario, Simulation};
use auv_web::config::preset;
use auv_web::frame::frame;
use auv_web::{Config, ErrorFields, Runner, FRAME_FIELDS, FRAME_LEN};

fn field(name: &str) -> usize {
    FRAME_FIELDS.iter().position(|(n, _)| *n == name).unwrap()
}

#[test]
fn frames_follow_the_core_step_for_step() {
    let mut r = Runner::new(Config::default()).unwrap();
    assert_eq!(r.total_steps(), 50_000);
    assert_eq!(r.take_frames().len(), FRAME_LEN);
    assert_eq!(r.step(25).unwrap(), 25);
    let frames = r.take_frames();
    // Recorded at steps 10 and 20.
    assert_eq!(frames.len(), 2 * FRAME_LEN);
    assert!((frames[field("t") + FRAME_LEN] - 0.2).abs() < 1e-12);
    // The state and the current frame are those of the core at
    // t = 0.25 s, between two recorded frames.
    let mut sim = Simulation::new(Scenario::circle()).unwrap();
    for _ in 0..25 {
        sim.step().unwrap();
    }
    assert_eq!(r.simulation().state(), sim.state());
    assert_eq!(r.current(), &frame(&sim.outputs().unwrap()));
    assert!((r.current()[field("t")] - 0.25).abs() < 1e-12);
    assert!(r.take_frames().is_empty());
}

#[test]
fn run_stops_at_the_duration_and_records_the_last_frame() {
    let cfg = Config {
        duration: 1.234,
        record_every: 50,
        ..Config::default()
    };
    let mut r = Runner::new(cfg).unwrap();
    assert_eq!(r.total_steps(), 123);
    assert_eq!(r.step(1000).unwrap(), 123);
    assert!(r.finished());
    assert_eq!(r.step(10).unwrap(), 0);
    // Frames at t = 0, 0.5, 1.0 and the end, 1.23 s.
    let f = r.take_frames();
    let times: Vec<f64> = f.chunks(FRAME_LEN).map(|c| c[0]).collect();
    assert_eq!(times.len(), 4);
    assert!((times[3] - 1.23).abs() < 1e-12, "{times:?}");
}

#[test]
fn printed_gains_stop_at_the_margin_and_stay_stopped() {
    let cfg = Config {
        gains: Gains::AS_PRINTED,
        ..Config::default()
    };
    let mut r = Runner::new(cfg).unwrap();
    let e = r.step(10_000).unwrap_err();
    assert_eq!(e.kind(), "margin");
    assert!(e.to_string().contains("D_r"), "{e}");
    // The bound the page advises from is a field, the one the text shows.
    let ErrorFields::Margin(m) = e.fields() else {
        panic!("{e:?}")
    };
    assert_eq!(m.k2, 2.0);
    // D_r = 1 - K2 / bound: just below the 0.1 threshold, K2 = 0.9 bound.
    assert!((1.0 - m.k2 / m.k2_bound - m.value).abs() < 1e-9, "{m:?}");
    assert!(m.value < m.threshold);
    assert!(e
        .to_string()
        .contains(&format!("= {:.4}, a bound", m.k2_bound)));
    // docs/paper-notes.md section 3: stops at t = 34.0 s.
    let t = r.time();
    assert!((t - 34.0).abs() < 0.05, "{t}");
    assert!((r.current()[field("t")] - t).abs() < 1e-12);
    assert!(r.current()[field("D_r")] < 0.11);
    // Sticky until the gains change.
    assert_eq!(r.step(1).unwrap_err(), e);
    assert_eq!(r.time(), t);
    r.set_gains(Gains::DEFAULT).unwrap();
    assert!(r.error().is_none());
    assert_eq!(r.step(100).unwrap(), 100);
}

/// Regression: a stop right after a recorded frame, and each retry at
/// the same gains, recorded the last good state again.
#[test]
fn a_stop_records_no_state_twice() {
    for k2 in [2.0, 2.013] {
        let gains = Gains {
            k2,
            ..Gains::AS_PRINTED
        };
        let mut r = Runner::new(Config {
            gains,
            ..Config::default()
        })
        .unwrap();
        assert!(r.step(10_000).is_err());
        for _ in 0..3 {
            r.set_gains(gains).unwrap();
            assert!(r.step(10).is_err());
        }
        let times: Vec<f64> = r.take_frames().chunks(FRAME_LEN).map(|c| c[0]).collect();
        assert!(
            times.windows(2).all(|w| w[0] < w[1]),
            "K2 = {k2}: {:?}",
            &times[times.len() - 3..]
        );
    }
}

#[test]
fn frames_carry_the_relative_velocity_crab_angle_and_current_estimate() {
    let names: Vec<&str> = ["u_r", "v_r", "crab_angle", "current_x_hat", "current_y_hat"]
        .into_iter()
        .filter(|n| FRAME_FIELDS.iter().any(|f| f.0 == *n))
        .collect();
    assert_eq!(
        names,
        ["u_r", "v_r", "crab_angle", "current_x_hat", "current_y_hat"]
    );
    assert_eq!(FRAME_FIELDS[FRAME_LEN - 1].0, "saturated");
    assert_eq!(FRAME_FIELDS[field("crab_angle")].1, "rad");
    assert_eq!(FRAME_FIELDS[field("current_y_hat")].1, "m/s");
}

#[test]
fn changes_take_effect_and_bad_ones_are_refused_by_name() {
    let mut r = Runner::new(Config::default()).unwrap();
    r.step(6000).unwrap();
    let before = r.current()[field("tau_u")];
    r.set_disturbance([5.0, 5.0, 2.0]).unwrap();
    r.step(2000).unwrap();
    // +5 N of surge disturbance: the law needs less thrust.
    assert!(r.current()[field("tau_u")] < before - 2.0);
    let e = r.set_disturbance([0.0, f64::INFINITY, 0.0]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid tau_dis_v = inf: must be a finite number"
    );
    assert_eq!(r.config().disturbance, [5.0, 5.0, 2.0]);
    let e = r
        .set_gains(Gains {
            c3: 0.0,
            ..Gains::DEFAULT
        })
        .unwrap_err();
    assert_eq!(
        e.fields(),
        ErrorFields::Param {
            param: "C3",
            value: 0.0,
            reason: "gain must be positive",
            index: None
        }
    );
    assert!(e.to_string().starts_with("invalid C3 = 0"));
    r.set_saturation(true).unwrap();
    assert!(r.simulation().scenario().thrusters.saturate);
    r.set_scenario(preset("sinusoid").unwrap()).unwrap();
    assert_eq!(r.config().scenario.name, "sinusoid");
    assert_eq!(r.time(), 0.0);
    assert_eq!(r.config().disturbance, [5.0, 5.0, 2.0]);
    assert!(r.config().saturate);
}

#[test]
fn controller_and_observer_change_through_the_runner() {
    let mut r = Runner::new(Config::default().with_paper_disturbance()).unwrap();
    r.step(100).unwrap();
    r.set_controller(ControlMode::Compensated).unwrap();
    assert_eq!(r.time(), 0.0);
    assert_eq!(r.simulation().scenario().mode, ControlMode::Compensated);
    assert_eq!(r.config().disturbance, [5.0, 5.0, 2.0]);
    let e = r.set_controller(ControlMode::OpenLoop).unwrap_err();
    assert_eq!(e.kind(), "config");
    assert_eq!(r.config().controller, ControlMode::Compensated);
    let g = ObserverGains {
        l: 1.0,
        ..ObserverGains::DEFAULT
    };
    r.set_observer(g).unwrap();
    assert_eq!(r.simulation().scenario().observer, g);
    let e = r
        .set_observer(ObserverGains {
            max_force: -1.0,
            ..g
        })
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid dis_max_force = -1: must be positive"
    );
    assert_eq!(r.config().observer, g);
}

/// A current of `speed` (m/s) towards +y, across the straight line.
fn beam(speed: f64) -> Current {
    Current::new(speed, core::f64::consts::FRAC_PI_2)
}

#[test]
fn the_current_changes_during_a_run_and_keeps_the_state() {
    let mut r = Runner::new(Config::default()).unwrap();
    r.step(6000).unwrap();
    let (state, before) = (*r.simulation().state(), *r.current());
    assert_eq!(before[field("u_r")], before[field("u")]);
    // 0.3 m/s towards -x, from t = 60 s on.
    let c = Current::new(0.3, core::f64::consts::PI);
    r.set_current(c).unwrap();
    assert_eq!(r.simulation().state(), &state);
    assert_eq!(r.time(), 60.0);
    assert_eq!(r.config().current, c);
    assert_eq!(r.simulation().scenario().current, c);
    // The velocity over the ground is kept; that through the water
    // changes by the current in the body frame (K1): the water moving
    // at (-0.3, 0) over the ground is (-0.3 cos psi, 0.3 sin psi) in
    // the body, so u_r = u + 0.3 cos psi, v_r = v - 0.3 sin psi.
    let now = r.current();
    let psi = now[field("psi")];
    assert_eq!(now[field("u")], before[field("u")]);
    let u_r = now[field("u")] + 0.3 * psi.cos();
    let v_r = now[field("v")] - 0.3 * psi.sin();
    assert!((now[field("u_r")] - u_r).abs() < 1e-12, "{u_r}");
    assert!((now[field("v_r")] - v_r).abs() < 1e-12, "{v_r}");
    // A current faster than the vehicle is refused by name; the one in
    // use stays.
    let e = r.set_current(beam(3.0)).unwrap_err();
    assert_eq!(
        e.fields(),
        ErrorFields::Param {
            param: "current_speed",
            value: 3.0,
            reason: "must be at most 2 m/s, the vehicle's rated speed",
            index: None
        }
    );
    let e = r.set_current(Current::new(0.1, f64::INFINITY)).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("invalid current_direction = inf: must be a finite number"),
        "{e}"
    );
    assert_eq!(r.config().current, c);
    assert_eq!(r.simulation().scenario().current, c);
    // It goes on in the new water, and a reset, another law or another
    // scenario keep it.
    assert_eq!(r.step(100).unwrap(), 100);
    r.reset();
    assert_eq!(r.simulation().scenario().current, c);
    r.set_controller(ControlMode::Compensated).unwrap();
    assert_eq!(r.simulation().scenario().current, c);
    r.set_scenario(preset("sinusoid").unwrap()).unwrap();
    assert_eq!(r.simulation().scenario().current, c);
}

//! The configuration object as the page gives it ([`Config`]), read as
//! serde-wasm-bindgen reads it (here with serde_json): its keys, the core's
//! public names, their defaults, and every refusal named by its key or
//! parameter.

use auv_core::sim::PAPER_DISTURBANCE;
use auv_core::{ControlMode, Current, Gains, ObserverGains, Scenario, Trajectory, PRESETS};
use auv_web::config::{controller, preset};
use auv_web::names::DEFAULT_PRESET;
use auv_web::{Config, ErrorFields, WebError, CONTROLLER_NAMES, PRESET_NAMES};

fn parse(json: &str) -> Result<Config, String> {
    serde_json::from_str(json).map_err(|e| e.to_string())
}

#[test]
fn empty_object_is_the_core_default_circle() {
    let c = parse("{}").unwrap();
    assert_eq!(c, Config::default());
    assert_eq!(c.to_scenario().unwrap(), Scenario::circle());
    assert_eq!(DEFAULT_PRESET.name, "circle");
}

#[test]
fn camel_case_fields_and_partial_gains() {
    let c = parse(
        r#"{"scenario": "sinusoid_as_printed", "gains": {"K2": 2}, "recordEvery": 1,
            "disturbance": [5, 5, 2], "saturate": true, "exactRates": false}"#,
    )
    .unwrap();
    let s = c.to_scenario().unwrap();
    assert_eq!(s.trajectory, Trajectory::SINUSOID_AS_PRINTED);
    assert_eq!(c.gains, Gains::AS_PRINTED);
    assert_eq!(s.disturbance, PAPER_DISTURBANCE);
    assert!(s.thrusters.saturate && !s.exact_rates);
    assert_eq!(c.record_every, 1);
}

#[test]
fn misspelt_field_and_unknown_scenario_are_named() {
    let e = parse(r#"{"gains": {"k2": 1}}"#).unwrap_err();
    assert!(e.contains("unknown field `k2`"), "{e}");
    let e = parse(r#"{"recordevery": 3}"#).unwrap_err();
    assert!(e.contains("`recordevery`"), "{e}");
    let e = parse(r#"{"scenario": "ellipse"}"#).unwrap_err();
    assert!(
        e.contains("unknown variant `ellipse`") && e.contains("`circle_as_printed`"),
        "{e}"
    );
    let e = preset("ellipse").unwrap_err();
    assert_eq!(e.kind(), "config");
    assert!(e.to_string().contains("sinusoid_as_printed"), "{e}");
}

#[test]
fn bad_numbers_are_named_by_the_core() {
    let bad = |c: Config| c.to_scenario().unwrap_err().to_string();
    let mut c = Config::default();
    c.gains.k2 = -1.0;
    assert_eq!(bad(c), "invalid K2 = -1: gain must be positive");
    let mut c = Config::default();
    c.disturbance[2] = f64::NAN;
    assert!(bad(c).starts_with("invalid tau_dis_r = NaN"));
    let c = Config {
        step: 2.0,
        ..Config::default()
    };
    assert!(bad(c).starts_with("invalid step = 2"));
    let c = Config {
        record_every: 0,
        ..Config::default()
    };
    assert_eq!(bad(c), "invalid recordEvery = 0: must be at least 1");
}

#[test]
fn the_run_length_is_checked_here() {
    let bad = |duration: f64| {
        Config {
            duration,
            ..Config::default()
        }
        .to_scenario()
        .unwrap_err()
        .to_string()
    };
    assert_eq!(
        bad(f64::NAN),
        "invalid duration = NaN: must be a finite number"
    );
    assert_eq!(bad(0.0), "invalid duration = 0: must be positive");
    assert_eq!(bad(-5.0), "invalid duration = -5: must be positive");
    assert!(bad(2e6).starts_with("invalid duration = 2000000: needs more than 1e8"));
    // A bad step is named before the duration it would divide.
    let c = Config {
        step: 0.0,
        duration: 0.0,
        ..Config::default()
    };
    assert!(c
        .to_scenario()
        .unwrap_err()
        .to_string()
        .starts_with("invalid step = 0"));
}

#[test]
fn every_preset_round_trips_by_name() {
    for p in &PRESETS {
        let c = parse(&format!(r#"{{"scenario": "{}"}}"#, p.name)).unwrap();
        assert_eq!(c.scenario, p);
        assert_eq!(c.to_scenario().unwrap().trajectory, p.trajectory);
        let json = serde_json::to_value(c).unwrap();
        assert_eq!(json["scenario"], p.name);
        assert_eq!(preset(p.name).unwrap(), p);
    }
    assert_eq!(PRESET_NAMES.len(), PRESETS.len());
}

#[test]
fn controller_and_observer_by_their_public_names() {
    assert_eq!(CONTROLLER_NAMES, ["backstepping", "compensated"]);
    let c = parse(r#"{"controller": "compensated", "observer": {"L_obs": 2}}"#).unwrap();
    let s = c.to_scenario().unwrap();
    assert_eq!(s.mode, ControlMode::Compensated);
    assert_eq!(
        s.observer,
        ObserverGains {
            l: 2.0,
            ..ObserverGains::DEFAULT
        }
    );
    assert_eq!(Config::default().controller, ControlMode::Backstepping);
    assert_eq!(Config::default().observer, ObserverGains::DEFAULT);
    let json = serde_json::to_value(c).unwrap();
    assert_eq!(json["controller"], "compensated");
    let mut keys: Vec<&String> = json["observer"].as_object().unwrap().keys().collect();
    keys.sort_unstable();
    let mut want: Vec<&str> = ObserverGains::FIELDS.iter().map(|f| f.name).collect();
    want.sort_unstable();
    assert_eq!(keys, want);
    for name in ["open_loop", "Compensated", "pid"] {
        let e = parse(&format!(r#"{{"controller": "{name}"}}"#)).unwrap_err();
        assert!(
            e.contains(&format!("unknown variant `{name}`"))
                && e.contains("expected `backstepping` or `compensated`"),
            "{e}"
        );
    }
    let e = controller("open_loop").unwrap_err();
    assert_eq!(e.kind(), "config");
    assert_eq!(
        e.to_string(),
        "invalid controller = \"open_loop\": expected one of backstepping, compensated"
    );
    assert_eq!(controller("compensated").unwrap(), ControlMode::Compensated);
    let e = parse(r#"{"observer": {"l": 1}}"#).unwrap_err();
    assert!(e.contains("unknown field `l`"), "{e}");
}

#[test]
fn bad_observer_values_are_named_by_the_core() {
    let bad = |observer: ObserverGains| {
        Config {
            observer,
            ..Config::default()
        }
        .to_scenario()
        .unwrap_err()
    };
    let e = bad(ObserverGains {
        l: 0.0,
        ..ObserverGains::DEFAULT
    });
    assert_eq!(e.to_string(), "invalid L_obs = 0: must be positive");
    assert_eq!(
        e.fields(),
        ErrorFields::Param {
            param: "L_obs",
            value: 0.0,
            reason: "must be positive",
            index: None
        }
    );
    let e = bad(ObserverGains {
        max_moment: f64::INFINITY,
        ..ObserverGains::DEFAULT
    });
    assert!(
        e.to_string().starts_with("invalid dis_max_moment = inf"),
        "{e}"
    );
}

#[test]
fn the_current_by_its_public_names() {
    let c = parse(r#"{"current": {"current_speed": 0.3, "current_direction": 1.5}}"#).unwrap();
    assert_eq!(c.to_scenario().unwrap().current, Current::new(0.3, 1.5));
    // A missing value is 0: still water, or water flowing along x.
    let c = parse(r#"{"current": {"current_speed": 0.2}}"#).unwrap();
    assert_eq!(c.current, Current::new(0.2, 0.0));
    assert_eq!(Config::default().current, Current::NONE);
    assert_eq!(
        Config::default().to_scenario().unwrap().current,
        Current::NONE
    );
    let json = serde_json::to_value(c).unwrap();
    let mut keys: Vec<&String> = json["current"].as_object().unwrap().keys().collect();
    keys.sort_unstable();
    let mut want = Current::FIELDS.map(|f| f.name);
    want.sort_unstable();
    assert_eq!(keys, want);
    assert_eq!(json["current"]["current_speed"], 0.2);
    let e = parse(r#"{"current": {"speed": 1}}"#).unwrap_err();
    assert!(e.contains("unknown field `speed`"), "{e}");
}

#[test]
fn bad_currents_are_named_by_the_core() {
    let bad = |speed: f64, direction: f64| {
        Config {
            current: Current::new(speed, direction),
            ..Config::default()
        }
        .to_scenario()
        .unwrap_err()
    };
    let e = bad(3.0, 0.0);
    assert_eq!(
        e.to_string(),
        "invalid current_speed = 3: must be at most 2 m/s, the vehicle's rated speed"
    );
    assert_eq!(
        e.fields(),
        ErrorFields::Param {
            param: "current_speed",
            value: 3.0,
            reason: "must be at most 2 m/s, the vehicle's rated speed",
            index: None
        }
    );
    assert_eq!(
        bad(-0.1, 0.0).to_string(),
        "invalid current_speed = -0.1: must be at least 0 (the direction gives the sense)"
    );
    assert_eq!(
        bad(0.2, f64::NAN).to_string(),
        "invalid current_direction = NaN: must be a finite number"
    );
    // The largest speed is accepted, and any finite direction.
    let c = Config {
        current: Current::new(auv_core::current::MAX_CURRENT_SPEED, -7.0),
        ..Config::default()
    };
    assert_eq!(c.to_scenario().unwrap().current.speed, 2.0);
}

#[test]
fn the_observer_rates_of_the_extension_by_their_public_names() {
    let c = parse(r#"{"observer": {"K_int": 0, "K_cur": 0.1}}"#).unwrap();
    let o = c.to_scenario().unwrap().observer;
    assert_eq!(
        (o.k_int, o.k_cur, o.l),
        (0.0, 0.1, ObserverGains::DEFAULT.l)
    );
    let e = Config {
        observer: ObserverGains {
            k_cur: -0.1,
            ..ObserverGains::DEFAULT
        },
        ..Config::default()
    }
    .to_scenario()
    .unwrap_err();
    assert_eq!(e.to_string(), "invalid K_cur = -0.1: must be at least 0");
    assert_eq!(e.kind(), "param");
}

#[test]
fn gains_serialize_by_their_public_names() {
    let json = serde_json::to_value(Config::default()).unwrap();
    let keys: Vec<&String> = json["gains"].as_object().unwrap().keys().collect();
    let mut want: Vec<&str> = Gains::FIELDS.iter().map(|f| f.name).collect();
    want.sort_unstable();
    assert_eq!(keys, want);
}

#[test]
fn a_mission_by_the_core_public_names_with_its_defaults() {
    let c = parse(r#"{"waypoints": {"points": [[0, 0], [100, 0], [100, 60]]}}"#).unwrap();
    let m = c.mission().unwrap().unwrap();
    assert_eq!(m.points(), [[0.0, 0.0], [100.0, 0.0], [100.0, 60.0]]);
    assert_eq!(m.cruise_speed(), 1.0);
    // The core's default radius at 1 m/s (docs/waypoints.md section 4).
    assert!(
        (m.turn_radius() - 5.7408).abs() < 1e-4,
        "{}",
        m.turn_radius()
    );
    let c = parse(
        r#"{"waypoints": {"points": [[0, 0], [80, 0], [80, 80]],
            "cruise_speed": 0.5, "turn_radius": 8}}"#,
    )
    .unwrap();
    let m = c.mission().unwrap().unwrap();
    assert_eq!((m.cruise_speed(), m.turn_radius()), (0.5, 8.0));
    assert_eq!(Config::default().mission().unwrap(), None);
    let json = serde_json::to_value(&c).unwrap();
    assert_eq!(json["waypoints"]["points"][2][1], 80.0);
    assert_eq!(json["waypoints"]["turn_radius"], 8.0);
    let e = parse(r#"{"waypoints": {"points": [[0, 0], [80, 0]], "speed": 1}}"#).unwrap_err();
    assert!(e.contains("unknown field `speed`"), "{e}");
}

#[test]
fn a_refused_mission_names_the_waypoint_concerned() {
    let refuse = |json: &str| -> WebError {
        parse(json)
            .unwrap()
            .mission()
            .expect_err("the core refuses this mission")
    };
    // Two points 1 m apart: the first leg cannot hold the 34.8 m start.
    let e = refuse(r#"{"waypoints": {"points": [[0, 0], [1, 0]]}}"#);
    match e.fields() {
        ErrorFields::Param {
            param,
            value,
            index,
            ..
        } => {
            assert_eq!((param, index), ("waypoints", Some(1)));
            assert_eq!(value, 1.0, "the leg's length, m");
        }
        f => panic!("{f:?}"),
    }
    // A reversal at waypoint 1: 180 deg, sharper than 150.
    let e = refuse(r#"{"waypoints": {"points": [[0, 0], [100, 0], [0, 0.001]]}}"#);
    assert!(
        matches!(e.fields(), ErrorFields::Param { param: "waypoints", index: Some(1), value, .. } if value > 150.0),
        "{e}"
    );
    let e = refuse(r#"{"waypoints": {"points": [[0, 0]]}}"#);
    assert!(
        matches!(e.fields(), ErrorFields::Param { param: "waypoints", index: None, value, .. } if value == 1.0),
        "{e}"
    );
    let e = refuse(r#"{"waypoints": {"points": [[0, 0], [100, 0]], "cruise_speed": 3}}"#);
    assert!(
        matches!(e.fields(), ErrorFields::Param { param: "cruise_speed", index: None, value, .. } if value == 3.0),
        "{e}"
    );
    let e = refuse(r#"{"waypoints": {"points": [[0, 0], [100, 0]], "turn_radius": 0.5}}"#);
    assert!(
        matches!(
            e.fields(),
            ErrorFields::Param {
                param: "turn_radius",
                ..
            }
        ),
        "{e}"
    );
}

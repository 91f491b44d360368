//! Tests of the AUV model behind the FMI layer.

use auv_core::{ControlMode, Current, Scenario, PRESETS};

use super::*;
use crate::table::mission;

/// A model initialized with `changes` set in initialization mode, and
/// the warnings of `fmi2ExitInitializationMode`.
fn initialized(changes: &[(u32, Value)]) -> (AuvModel, Warnings) {
    let mut m = AuvModel::new();
    m.setup_experiment(0.0, None).unwrap();
    m.enter_initialization_mode().unwrap();
    m.set(ModelState::InitializationMode, changes).unwrap();
    let warnings = m.exit_initialization_mode().unwrap();
    (m, warnings)
}

fn real(m: &mut AuvModel, vr: u32) -> f64 {
    match m.get(vr).unwrap() {
        Value::Real(x) => x,
        v => panic!("{v:?}"),
    }
}

#[test]
fn a_value_set_but_not_used_is_named_with_the_value_that_rules_it_out() {
    let x0 = (vr::INITIAL, Value::Real(5.0));
    let (_, w) = initialized(&[x0]);
    assert_eq!(w, ["x0 = 5 is ignored because start_on_reference = true"]);
    let (mut m, w) = initialized(&[x0, (vr::START_ON_REFERENCE, Value::Boolean(false))]);
    assert!(w.is_empty(), "{w:?}");
    assert_eq!(real(&mut m, vr::FIRST_OUTPUT), 5.0);
    let (_, w) = initialized(&[
        (vr::SCENARIO, Value::Integer(2)),
        (vr::RADIUS, Value::Real(30.0)),
        (vr::AMPLITUDE, Value::Real(5.0)),
    ]);
    assert_eq!(
        w,
        ["radius = 30 is ignored because scenario = 2 (sinusoid)"]
    );
    let (_, w) = initialized(&[
        (vr::CONTROLLER, Value::Integer(2)),
        (vr::K2, Value::Real(2.0)),
    ]);
    assert_eq!(w, ["K2 = 2 is ignored because controller = 2 (open_loop)"]);
    // Values at their defaults that are used, or not set at all: quiet.
    let (_, w) = initialized(&[
        (vr::SCENARIO, Value::Integer(1)),
        (vr::RADIUS, Value::Real(25.0)),
    ]);
    assert!(w.is_empty(), "{w:?}");
    assert!(initialized(&[]).1.is_empty());
}

#[test]
fn the_record_of_values_set_is_cleared_by_reset_and_kept_by_saved_states() {
    let mut m = AuvModel::new();
    m.set(
        ModelState::Instantiated,
        &[(vr::INITIAL + 1, Value::Real(1.0))],
    )
    .unwrap();
    let saved = m.save();
    m = AuvModel::new();
    m.restore(&saved).unwrap();
    m.enter_initialization_mode().unwrap();
    let w = m.exit_initialization_mode().unwrap();
    assert_eq!(w, ["y0 = 1 is ignored because start_on_reference = true"]);
    // A fresh instance (what fmi2Reset makes) has set nothing.
    let mut fresh = AuvModel::new();
    fresh.enter_initialization_mode().unwrap();
    assert!(fresh.exit_initialization_mode().unwrap().is_empty());
}

#[test]
fn every_output_is_finite_in_every_mode_and_scenario() {
    for mode in 1..=ControlMode::ALL.len() as i32 {
        for scenario in 1..=PRESETS.len() as i32 {
            let (mut m, _) = initialized(&[
                (vr::CONTROLLER, Value::Integer(mode)),
                (vr::SCENARIO, Value::Integer(scenario)),
                (vr::TAU_U_IN, Value::Real(5.0)),
            ]);
            // (The printed sinusoid stops at 50 s on D_r.)
            for k in 0..=45 {
                if k > 0 {
                    m.do_step(f64::from(k - 1), 1.0).unwrap();
                }
                for v in vr::FIRST_OUTPUT..vr::SATURATED {
                    let x = real(&mut m, v);
                    let name = VARIABLES[v as usize].name;
                    assert!(
                        x.is_finite(),
                        "{name} = {x} (mode {mode}, scenario {scenario}, t = {k})"
                    );
                }
            }
            let law_runs = ControlMode::by_index(mode) != Some(ControlMode::OpenLoop);
            let (d_r, den) = (real(&mut m, vr::D_R), real(&mut m, vr::DELTA_DEN));
            assert_eq!(law_runs, d_r >= 0.1, "D_r = {d_r}");
            if !law_runs {
                assert_eq!((d_r, den), (0.0, 0.0));
            }
        }
    }
}

#[test]
fn thruster_speeds_are_the_cores_in_rad_per_s() {
    let (mut m, _) = initialized(&[(vr::SCENARIO, Value::Integer(2))]);
    let mut sim = Simulation::new(Scenario::sinusoid()).unwrap();
    for k in 0..60 {
        m.do_step(f64::from(k), 1.0).unwrap();
        sim.advance(1.0).unwrap();
        let o = sim.outputs().unwrap();
        assert_eq!(real(&mut m, vr::N_P), o.n_p * RAD_S_PER_RPM);
        assert_eq!(real(&mut m, vr::N_S), o.n_s * RAD_S_PER_RPM);
        assert_eq!(real(&mut m, vr::D_R), o.d_r);
        assert_eq!(real(&mut m, vr::FIRST_OUTPUT), o.x);
    }
}

/// Messages show numbers as a person reads them (`auv_core::fmt::Num`):
/// three steps of 0.1 s end at 0.30000000000000004 s, shown as 0.3; a
/// value refused at a bound keeps the digits that tell it from the bound.
#[test]
fn messages_show_numbers_to_twelve_significant_digits() {
    let mut m = AuvModel::new();
    m.setup_experiment(0.0, Some(0.25)).unwrap();
    m.enter_initialization_mode().unwrap();
    m.exit_initialization_mode().unwrap();
    m.do_step(0.0, 0.1).unwrap();
    m.do_step(0.1, 0.1).unwrap();
    let message = |r: Result<StepOutcome, FmuError>| r.unwrap_err().message;
    assert_eq!(
        message(m.do_step(0.2, 0.1)),
        "t + h = 0.3 passes the stop time 0.25"
    );
    assert_eq!(m.time, 0.2);
    m.stop_time = None;
    m.do_step(0.2, 0.1).unwrap();
    assert_eq!(m.time, 0.30000000000000004);
    assert_eq!(
        message(m.do_step(5.0, 0.1)),
        "currentCommunicationPoint = 5 does not match the FMU's time 0.3"
    );
    let refused = |x: f64| {
        let changes = [(vr::C1, Value::Real(x))];
        AuvModel::new()
            .set(ModelState::Instantiated, &changes)
            .unwrap_err()
            .message
    };
    assert_eq!(refused(2000.0), "C1 = 2000 refused: above its maximum 1000");
    let above = f64::from_bits(1000f64.to_bits() + 1);
    assert_eq!(
        refused(above),
        "C1 = 1000.0000000000001 refused: above its maximum 1000"
    );
    assert_eq!(
        refused(-1e-300),
        "C1 = -1e-300 refused: below its minimum 0"
    );
}

/// A current set between communication steps applies from the next step,
/// as the core's `set_current` between two advances does, bit for bit; the
/// outputs of the current and of its estimate are the core's. A bad current
/// is refused with a message naming the variable, and nothing changes.
#[test]
// Two runs side by side, compared value by value at each of their steps.
#[allow(clippy::too_many_lines)]
fn a_current_set_between_steps_applies_from_the_next_step() {
    let (mut m, w) = initialized(&[
        (vr::CONTROLLER, Value::Integer(3)),
        (vr::CURRENT, Value::Real(0.2)),
        (vr::CURRENT + 1, Value::Real(2.0)),
    ]);
    assert!(w.is_empty(), "{w:?}");
    let mut sim = Simulation::new(Scenario {
        mode: ControlMode::Compensated,
        current: Current::new(0.2, 2.0),
        ..Scenario::circle()
    })
    .unwrap();
    let names = [
        "u_r",
        "v_r",
        "crab_angle",
        "current_x_hat",
        "current_y_hat",
        "x",
    ];
    for k in 0..300 {
        if k == 60 {
            let changes = [
                (vr::CURRENT, Value::Real(0.4)),
                (vr::CURRENT + 1, Value::Real(-1.0)),
            ];
            m.set(ModelState::StepComplete, &changes).unwrap();
            sim.set_current(Current::new(0.4, -1.0)).unwrap();
        }
        m.do_step(f64::from(k), 1.0).unwrap();
        sim.advance(1.0).unwrap();
        let o = sim.outputs().unwrap();
        let core = [
            o.u_r,
            o.v_r,
            o.crab_angle,
            o.current_hat[0],
            o.current_hat[1],
            o.x,
        ];
        for (name, want) in names.iter().zip(core) {
            let got = real(&mut m, vr::output(name));
            assert_eq!(got.to_bits(), want.to_bits(), "{name} at t = {}", k + 1);
        }
    }
    // The estimate has found the new water 240 s after the change (it is
    // 1.7e-2 m/s off; the change was 0.52 m/s).
    let estimate = [
        real(&mut m, vr::output("current_x_hat")),
        real(&mut m, vr::output("current_y_hat")),
    ];
    let [cx, cy] = Current::new(0.4, -1.0).earth();
    let miss = (estimate[0] - cx).hypot(estimate[1] - cy);
    assert!(miss < 0.03, "{estimate:?} misses the current by {miss} m/s");
    let before = m.save();
    for (v, x, message) in [
        (
            vr::CURRENT,
            -0.1,
            "current_speed = -0.1 refused: below its minimum 0",
        ),
        (
            vr::CURRENT,
            2.5,
            "current_speed = 2.5 refused: above its maximum 2",
        ),
        (
            vr::CURRENT,
            f64::NAN,
            "current_speed = NaN refused: must be a finite number",
        ),
        (
            vr::CURRENT + 1,
            f64::NEG_INFINITY,
            "current_direction = -inf refused: must be a finite number",
        ),
    ] {
        let e = m
            .set(ModelState::StepComplete, &[(v, Value::Real(x))])
            .unwrap_err();
        assert_eq!(e.message, message);
        assert_eq!(m.save(), before);
    }
}

/// The extension's rates are used by the compensated law only, like the
/// observer's other parameters.
#[test]
fn the_extension_rates_are_unused_by_the_other_laws() {
    let (_, w) = initialized(&[(vr::observer(3), Value::Real(0.1))]);
    assert_eq!(
        w,
        ["K_int = 0.1 is ignored because controller = 1 (backstepping)"]
    );
    let (_, w) = initialized(&[
        (vr::CONTROLLER, Value::Integer(3)),
        (vr::observer(4), Value::Real(0.0)),
        (vr::CURRENT, Value::Real(1.0)),
    ]);
    assert!(w.is_empty(), "{w:?}");
}

/// The survey through the FMU: the paper's law tracks it to 1e-6 m (it
/// starts on the reference, heading along the first leg) with each
/// thrust within the rating, `ubar_d` is the cruise speed on the first
/// line and `rbar_d` 0 there, non-zero in the first turn.
#[test]
fn the_survey_is_tracked_within_the_rating() {
    use auv_core::thruster::RATED_THRUST;
    let (mut m, w) = initialized(&[(vr::SCENARIO, Value::Integer(6))]);
    assert!(w.is_empty(), "{w:?}");
    // x = x_d - eps with eps = m23 / m22 = -1/71 m (eq. 10), x_d = -34.8 m.
    assert!((real(&mut m, vr::FIRST_OUTPUT) + 34.8 - 1.0 / 71.0).abs() < 1e-9);
    let k = real(&mut m, vr::K_THRUST);
    let (mut worst, mut peak, mut turn_rate) = (0.0f64, 0.0f64, 0.0f64);
    let mut t = 0.0;
    while t < 900.0 {
        m.do_step(t, 0.5).unwrap();
        t += 0.5;
        worst = worst.max(real(&mut m, vr::output("pos_error")));
        for n in [vr::N_P, vr::N_S] {
            peak = peak.max(k * real(&mut m, n).powi(2));
        }
        let (ubar, rbar) = (
            real(&mut m, vr::output("ubar_d")),
            real(&mut m, vr::output("rbar_d")),
        );
        if t > 65.0 && t < 155.0 {
            assert_eq!((ubar, rbar), (1.0, 0.0), "t = {t}");
        }
        if t > 160.0 && t < 176.0 {
            turn_rate = turn_rate.max(rbar);
        }
    }
    assert!(worst <= 1e-6, "{worst} m");
    assert!(
        peak <= RATED_THRUST && peak > 0.7 * RATED_THRUST,
        "{peak} N"
    );
    assert!(turn_rate > 0.1 && turn_rate <= 1.0 / 5.74, "{turn_rate}");
}

/// A mission that does not fit is refused with the core's message naming
/// the waypoint; a cruise speed or radius out of range is refused when set;
/// a turn radius set for the circle gets the warning.
#[test]
fn a_mission_that_does_not_fit_is_refused_naming_the_waypoint() {
    let mut m = AuvModel::new();
    m.setup_experiment(0.0, None).unwrap();
    m.enter_initialization_mode().unwrap();
    m.set(
        ModelState::InitializationMode,
        &[
            (vr::SCENARIO, Value::Integer(6)),
            (vr::TURN_RADIUS, Value::Real(12.0)),
        ],
    )
    .unwrap();
    let e = m.exit_initialization_mode().unwrap_err();
    assert!(
        e.message
            .starts_with("invalid waypoints[2] = 20: too close (m)"),
        "{}",
        e.message
    );
    let e = m
        .set(
            ModelState::InitializationMode,
            &[(vr::CRUISE_SPEED, Value::Real(3.0))],
        )
        .unwrap_err();
    assert_eq!(e.message, "cruise_speed = 3 refused: above its maximum 2");
    let (_, w) = initialized(&[(vr::TURN_RADIUS, Value::Real(8.0))]);
    assert_eq!(
        w,
        ["turn_radius = 8 is ignored because scenario = 1 (circle)"]
    );
    // A larger radius that fits: the zigzag on 8 m.
    let (mut m, w) = initialized(&[
        (vr::SCENARIO, Value::Integer(7)),
        (vr::TURN_RADIUS, Value::Real(8.0)),
    ]);
    assert!(w.is_empty(), "{w:?}");
    m.do_step(0.0, 100.0).unwrap();
    assert!(real(&mut m, vr::output("pos_error")) < 1e-6);
}

/// A model in initialization mode with `waypoints` set to `text` and
/// `scenario` = waypoints; the result of setting it.
fn with_text(text: &str) -> (AuvModel, Result<(), FmuError>) {
    let mut m = AuvModel::new();
    m.setup_experiment(0.0, None).unwrap();
    m.enter_initialization_mode().unwrap();
    let s = ModelState::InitializationMode;
    m.set(s, &[(vr::SCENARIO, Value::Integer(8))]).unwrap();
    let r = m.set_strings(s, &[(vr::WAYPOINTS, text.to_owned())]);
    (m, r)
}

/// A custom mission through the String parameter: tracked from its first
/// waypoint, `leg` counting up along it (0 on the circle), the text read
/// back as set.
#[test]
fn a_custom_mission_is_tracked_leg_by_leg() {
    let text = "10, 5; 10, 105 ; 60,105";
    let (mut m, r) = with_text(text);
    r.unwrap();
    assert!(m.exit_initialization_mode().unwrap().is_empty());
    assert_eq!(m.get_string(vr::WAYPOINTS).unwrap(), text);
    let leg = |m: &mut AuvModel| match m.get(vr::LEG).unwrap() {
        Value::Integer(k) => k,
        v => panic!("{v:?}"),
    };
    assert_eq!(leg(&mut m), 1);
    let mut legs = vec![1];
    let mut t = 0.0;
    while t < 200.0 {
        m.do_step(t, 1.0).unwrap();
        t += 1.0;
        assert!(real(&mut m, vr::output("pos_error")) < 1e-6, "t = {t}");
        if legs.last() != Some(&leg(&mut m)) {
            legs.push(leg(&mut m));
        }
    }
    assert_eq!(legs, [1, 2]);
    // North along x = 10, then east along y = 105.
    assert!((real(&mut m, vr::output("y_d")) - 105.0).abs() < 1e-9);
    let (mut circle, _) = initialized(&[]);
    assert_eq!(leg(&mut circle), 0);
}

/// Malformed text is refused when set, naming the position; the text
/// before stays. A mission the core refuses is refused at
/// fmi2ExitInitializationMode with the core's message naming the waypoint.
#[test]
fn bad_missions_are_refused_naming_where() {
    let (mut m, r) = with_text("0,0; 100 0");
    assert_eq!(
        r.unwrap_err().message,
        "waypoints refused at character 5 (point 2): no comma in \"100 0\", expected \"x, y\""
    );
    assert_eq!(m.get_string(vr::WAYPOINTS).unwrap(), mission::SURVEY_TEXT);
    let (mut m, r) = with_text("0,0");
    r.unwrap();
    let e = m.exit_initialization_mode().unwrap_err();
    assert_eq!(
        e.message,
        "invalid waypoints = 1: a mission needs 2 to 64 waypoints"
    );
    // The second waypoint 20 m from the first: the start needs 34.8 m.
    let (mut m, r) = with_text("0,0; 20,0; 20,100");
    r.unwrap();
    let e = m.exit_initialization_mode().unwrap_err();
    assert!(
        e.message
            .starts_with("invalid waypoints[1] = 20: too close (m)"),
        "{}",
        e.message
    );
    // Set for another scenario, the text is named in the warning.
    let mut m = AuvModel::new();
    m.enter_initialization_mode().unwrap();
    m.set_strings(
        ModelState::InitializationMode,
        &[(vr::WAYPOINTS, "0,0; 100,0".into())],
    )
    .unwrap();
    assert_eq!(
        m.exit_initialization_mode().unwrap(),
        ["waypoints = \"0,0; 100,0\" is ignored because scenario = 1 (circle)"]
    );
}

/// A state saved mid-mission, serialized and restored in a new instance,
/// replays bit for bit, with the mission's text.
#[test]
fn a_serialized_state_carries_the_mission() {
    let (mut a, r) = with_text("0,0; 100,0; 100,80; 0,80");
    r.unwrap();
    a.exit_initialization_mode().unwrap();
    a.do_step(0.0, 150.0).unwrap();
    let mut bytes = Vec::new();
    AuvModel::serialize(&a.save(), &mut bytes);
    let saved = AuvModel::deserialize(&bytes, ModelState::StepComplete).unwrap();
    let mut b = AuvModel::new();
    b.restore(&saved).unwrap();
    assert_eq!(
        b.get_string(vr::WAYPOINTS).unwrap(),
        "0,0; 100,0; 100,80; 0,80"
    );
    for m in [&mut a, &mut b] {
        m.do_step(150.0, 100.0).unwrap();
    }
    for v in [vr::FIRST_OUTPUT, vr::FIRST_OUTPUT + 1, vr::output("rbar_d")] {
        assert_eq!(real(&mut a, v).to_bits(), real(&mut b, v).to_bits());
    }
    assert_eq!(a.get(vr::LEG).unwrap(), Value::Integer(3));
    assert_eq!(b.get(vr::LEG).unwrap(), Value::Integer(3));
}

//! The mission model without the C layer: its outputs are the core's
//! reference, its clock the vehicle's grid, its refusals the core's.

use super::*;
use auv_core::Waypoints;

fn started(scenario: i32) -> MissionModel {
    let mut m = MissionModel::new();
    m.setup_experiment(0.0, None).unwrap();
    m.set(
        ModelState::Instantiated,
        &[(vr::SCENARIO, Value::Integer(scenario))],
    )
    .unwrap();
    m.exit_initialization_mode().unwrap();
    m
}

fn real(m: &mut MissionModel, v: u32) -> f64 {
    match m.get(v).unwrap() {
        Value::Real(x) => x,
        other => panic!("{other:?}"),
    }
}

#[test]
fn outputs_are_the_cores_reference_on_the_vehicles_grid() {
    let mut m = started(6);
    let survey = Trajectory::SURVEY.resolved();
    let mission = Waypoints::survey();
    let h = 0.01;
    for n in 1..=90_000u64 {
        m.do_step(m.state.time, h).unwrap();
        if n % 997 != 0 {
            continue;
        }
        // The vehicle's clock over its 0.01 s grid: n * step.
        let s = n as f64 * h;
        assert_eq!(m.state.clock.now().to_bits(), s.to_bits());
        let sample = survey.sample(s).to_array();
        for (i, x) in sample.iter().enumerate() {
            assert_eq!(
                real(&mut m, vr::REFERENCE + i as u32).to_bits(),
                x.to_bits()
            );
        }
        let snap = survey.snap(s);
        for (i, x) in snap.iter().enumerate() {
            assert_eq!(real(&mut m, vr::SNAP + i as u32).to_bits(), x.to_bits());
        }
        let psi_d = PathFrame::from_sample(&survey.sample(s)).psi_d;
        assert_eq!(real(&mut m, vr::PSI_D).to_bits(), psi_d.to_bits());
        let leg = mission.leg_at(s) as i32;
        assert_eq!(m.get(vr::LEG).unwrap(), Value::Integer(leg));
        let done = s >= mission.arrival_time();
        assert_eq!(m.get(vr::DONE).unwrap(), Value::Boolean(done));
    }
    assert_eq!(m.get(vr::DONE).unwrap(), Value::Boolean(true));
}

#[test]
fn done_turns_true_at_the_arrival_and_never_on_a_circle() {
    let arrival = Waypoints::survey().arrival_time();
    let mut m = started(6);
    m.do_step(0.0, arrival - 1e-6).unwrap();
    assert_eq!(m.get(vr::DONE).unwrap(), Value::Boolean(false));
    m.do_step(arrival - 1e-6, 1e-6).unwrap();
    assert!(m.state.clock.now() >= arrival - 1e-9);
    let mut c = started(1);
    assert_eq!(c.get(vr::LEG).unwrap(), Value::Integer(0));
    c.do_step(0.0, 1e5).unwrap();
    assert_eq!(c.get(vr::DONE).unwrap(), Value::Boolean(false));
}

#[test]
fn refusals_name_the_variable_and_the_value() {
    let mut m = MissionModel::new();
    let e = m
        .set(
            ModelState::Instantiated,
            &[(vr::SCENARIO, Value::Integer(9))],
        )
        .unwrap_err();
    assert_eq!(
        e.message,
        "scenario = 9 refused: not one of 1..8 (1 circle, 2 sinusoid, 3 circle_as_printed, \
         4 sinusoid_as_printed, 5 straight, 6 survey, 7 zigzag, 8 waypoints)"
    );
    let cruise = vr::PARAMS + 7;
    let e = m
        .set(ModelState::Instantiated, &[(cruise, Value::Real(5.0))])
        .unwrap_err();
    assert_eq!(e.message, "cruise_speed = 5 refused: above its maximum 2");
    let e = m
        .set_strings(
            ModelState::Instantiated,
            &[(vr::WAYPOINTS, "0,0; 100,abc".into())],
        )
        .unwrap_err();
    assert_eq!(
        e.message,
        "waypoints refused at character 9 (point 2): \"abc\" is not a number"
    );
    // A mission the core refuses, at the end of initialization.
    m.set(
        ModelState::Instantiated,
        &[(vr::SCENARIO, Value::Integer(8))],
    )
    .unwrap();
    m.set_strings(
        ModelState::Instantiated,
        &[(vr::WAYPOINTS, "0,0; 0.5,0".into())],
    )
    .unwrap();
    let e = m.exit_initialization_mode().unwrap_err();
    let core = Waypoints::with_defaults(&[[0.0, 0.0], [0.5, 0.0]]).unwrap_err();
    assert_eq!(e.message, core.to_string());
}

#[test]
fn a_serialized_state_comes_back_whole_and_damage_is_refused() {
    let mut m = started(7);
    m.do_step(0.0, 0.25).unwrap();
    m.do_step(0.25, 0.25).unwrap();
    let saved = m.save();
    let mut bytes = Vec::new();
    MissionModel::serialize(&saved, &mut bytes);
    assert_eq!(bytes.len(), SIZE);
    let back = MissionModel::deserialize(&bytes, ModelState::StepComplete).unwrap();
    assert_eq!(back, saved);
    let e = MissionModel::deserialize(&bytes, ModelState::Instantiated).unwrap_err();
    assert!(e.contains("initialized = true"), "{e}");
    let mut bad = bytes.clone();
    bad[4..12].copy_from_slice(&f64::NAN.to_le_bytes());
    let e = MissionModel::deserialize(&bad, ModelState::StepComplete).unwrap_err();
    assert_eq!(e, "accel = NaN refused: must be a finite number");
    let mut other = MissionModel::new();
    other.restore(&back).unwrap();
    assert_eq!(other.get(vr::LEG).unwrap(), m.get(vr::LEG).unwrap());
    assert_eq!(real(&mut other, vr::REFERENCE), real(&mut m, vr::REFERENCE));
}

#[test]
fn a_step_to_a_time_that_is_not_finite_is_refused() {
    let mut m = started(2);
    m.do_step(0.0, 1e308).unwrap();
    let e = m.do_step(1e308, 1e308).unwrap_err();
    assert_eq!(e.message, "t + h = inf is not a finite time");
    assert!(real(&mut m, vr::REFERENCE).is_finite());
    assert_eq!(m.last_successful_time(), 1e308);
}

#[test]
fn the_path_parameter_starts_at_the_start_time() {
    let mut m = MissionModel::new();
    m.setup_experiment(100.0, Some(1000.0)).unwrap();
    m.set(
        ModelState::Instantiated,
        &[(vr::SCENARIO, Value::Integer(6))],
    )
    .unwrap();
    m.exit_initialization_mode().unwrap();
    let survey = Trajectory::SURVEY.resolved();
    assert_eq!(real(&mut m, vr::REFERENCE), survey.sample(0.0).p[0]);
    m.do_step(100.0, 826.0).unwrap();
    assert_eq!(real(&mut m, vr::REFERENCE), survey.sample(826.0).p[0]);
    assert_eq!(m.get(vr::DONE).unwrap(), Value::Boolean(false));
    m.do_step(926.0, 1.0).unwrap();
    assert_eq!(m.get(vr::DONE).unwrap(), Value::Boolean(true));
    let e = m.do_step(927.0, 100.0).unwrap_err();
    assert_eq!(e.message, "t + h = 1027 passes the stop time 1000");
}

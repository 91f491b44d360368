//! Model exchange through the exported C functions, as a host calls them:
//! the state machine, the derivatives against the core's closed loop, the
//! time event at the end of the acceleration phase (on a waypoint mission
//! those at the joints of its reference), the current as a
//! continuous input, refusals of bad input, and FMU states.

use std::ffi::{c_char, CString};
use std::ptr::{null, null_mut};

use auv_core::sim::{State, STATE_LEN};
use auv_core::{ControlMode, Current, Scenario, Simulation, Waypoints};
use auv_fmu::exports::*;
use auv_fmu::table::vr;
use auv_fmu::GUID;
use fmi_layer::fmi2::types::*;

const OK: Fmi2Status = 0;
const WARNING: Fmi2Status = 1;
const DISCARD: Fmi2Status = 2;
const ERROR: Fmi2Status = 3;
const NX: usize = STATE_LEN;

struct Instance {
    c: Fmi2Component,
    _callbacks: Box<CallbackFunctions>,
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: `c` came from fmi2Instantiate and is freed once.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

fn instantiate(fmu_type: Fmi2Type) -> Instance {
    let callbacks = Box::new(CallbackFunctions::NONE);
    let name = CString::new("me").unwrap();
    let guid = CString::new(GUID).unwrap();
    // SAFETY: valid strings and callbacks that outlive the instance.
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmu_type,
            guid.as_ptr(),
            null(),
            &*callbacks,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    Instance {
        c,
        _callbacks: callbacks,
    }
}

/// An instance of model exchange in event mode after initialization with
/// the real parameters `reals`.
fn initialized(reals: &[(u32, f64)]) -> Instance {
    let i = instantiate(FMI2_MODEL_EXCHANGE);
    // SAFETY: a live instance and arrays of the lengths passed.
    unsafe {
        assert_eq!(fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(i.c), OK);
        for &(v, x) in reals {
            assert_eq!(fmi2SetReal(i.c, &v, 1, &x), OK);
        }
        assert_eq!(fmi2ExitInitializationMode(i.c), OK);
    }
    i
}

fn event_info(i: &Instance) -> EventInfoC {
    let mut e = EventInfoC {
        new_discrete_states_needed: 7,
        terminate_simulation: 7,
        nominals_changed: 7,
        values_changed: 7,
        next_event_time_defined: 7,
        next_event_time: -1.0,
    };
    // SAFETY: a live instance; `e` is writable.
    assert_eq!(unsafe { fmi2NewDiscreteStates(i.c, &mut e) }, OK);
    e
}

fn states(i: &Instance) -> [f64; NX] {
    let mut x = [0.0; NX];
    // SAFETY: a live instance; nx values.
    assert_eq!(
        unsafe { fmi2GetContinuousStates(i.c, x.as_mut_ptr(), NX) },
        OK
    );
    x
}

fn derivatives(i: &Instance) -> Result<[f64; NX], Fmi2Status> {
    let mut dx = [0.0; NX];
    // SAFETY: a live instance; nx values.
    match unsafe { fmi2GetDerivatives(i.c, dx.as_mut_ptr(), NX) } {
        OK => Ok(dx),
        s => Err(s),
    }
}

#[test]
fn derivatives_are_the_cores_closed_loop_and_the_acceleration_end_is_a_time_event() {
    let i = initialized(&[(vr::TAU_DIS, 5.0)]);
    let e = event_info(&i);
    assert_eq!(e.next_event_time_defined, FMI2_TRUE);
    assert_eq!(e.next_event_time, 50.0);
    assert_eq!(e.new_discrete_states_needed, FMI2_FALSE);
    assert_eq!(e.terminate_simulation, FMI2_FALSE);
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(i.c) }, OK);
    let mut scenario = Scenario::circle();
    scenario.disturbance[0] = 5.0;
    let sim = Simulation::new(scenario).unwrap();
    assert_eq!(states(&i), sim.state().as_slice());
    let mut x = *sim.state();
    // Explicit Euler by the host to t = 60 s, across the event.
    let h = 0.01;
    for k in 1..=6000 {
        let t = f64::from(k - 1) * h;
        let dx = derivatives(&i).unwrap();
        let core = sim.rhs(t, &x).unwrap();
        assert_eq!(dx, core.as_slice(), "t = {t}");
        x += core * h;
        // SAFETY: a live instance; nx values; out-pointers valid.
        unsafe {
            assert_eq!(fmi2SetTime(i.c, f64::from(k) * h), OK);
            assert_eq!(fmi2SetContinuousStates(i.c, x.as_ptr(), NX), OK);
            let (mut enter, mut stop) = (7, 7);
            assert_eq!(
                fmi2CompletedIntegratorStep(i.c, 1, &mut enter, &mut stop),
                OK
            );
            assert_eq!((enter, stop), (FMI2_FALSE, FMI2_FALSE));
        }
        if k == 5000 {
            // SAFETY: a live instance.
            assert_eq!(unsafe { fmi2EnterEventMode(i.c) }, OK);
            assert_eq!(event_info(&i).next_event_time_defined, FMI2_FALSE);
            // SAFETY: a live instance.
            assert_eq!(unsafe { fmi2EnterContinuousTimeMode(i.c) }, OK);
        }
    }
    let mut got = [0.0; 2];
    let outs = [vr::FIRST_OUTPUT, vr::FIRST_OUTPUT + 1];
    // SAFETY: a live instance; two values.
    assert_eq!(
        unsafe { fmi2GetReal(i.c, outs.as_ptr(), 2, got.as_mut_ptr()) },
        OK
    );
    assert_eq!(got, [x[0], x[1]]);
    let mut nominals = [0.0; NX];
    // SAFETY: a live instance; nx values.
    assert_eq!(
        unsafe { fmi2GetNominalsOfContinuousStates(i.c, nominals.as_mut_ptr(), NX) },
        OK
    );
    assert!(nominals.iter().all(|&n| n > 0.0));
}

/// A waypoint mission has no acceleration phase: its time events are the
/// joints of its reference, from `startTime`, the starts of the turns
/// among them (without them CVode stepped into the survey's first turn
/// from the straight leg's `v = r = 0` and left the reference, 1.3 m by
/// 167 s at rtol 1e-6; tests/test_waypoints.py runs it).
#[test]
fn a_missions_time_events_are_the_joints_of_its_reference() {
    let start = 10.0;
    let i = instantiate(FMI2_MODEL_EXCHANGE);
    // SAFETY: a live instance and arrays of the lengths passed.
    unsafe {
        assert_eq!(fmi2SetupExperiment(i.c, 0, 0.0, start, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(i.c), OK);
        assert_eq!(fmi2SetInteger(i.c, &vr::SCENARIO, 1, &6), OK);
        assert_eq!(fmi2ExitInitializationMode(i.c), OK);
    }
    let survey = Waypoints::survey();
    let joints: Vec<f64> = survey.joints().collect();
    // The end of the constant acceleration and 2 n - 3 knots of 12 waypoints.
    assert_eq!(joints.len(), 22);
    let (turn, _) = survey.turn_times(1).unwrap();
    assert!(
        joints.contains(&turn) && (turn - 160.0).abs() < 1.0,
        "{turn}"
    );
    assert!(!joints.contains(&50.0));
    for &s in &joints {
        let e = event_info(&i);
        assert_eq!(e.next_event_time_defined, FMI2_TRUE);
        assert_eq!(e.next_event_time, start + s);
        // The host integrates to the event and handles it there.
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(fmi2EnterContinuousTimeMode(i.c), OK);
            assert_eq!(fmi2SetTime(i.c, start + s), OK);
            assert_eq!(fmi2EnterEventMode(i.c), OK);
        }
    }
    assert_eq!(event_info(&i).next_event_time_defined, FMI2_FALSE);
}

#[test]
fn bad_input_and_calls_out_of_order_are_refused_and_change_nothing() {
    let i = initialized(&[]);
    let before = states(&i);
    let nan = [f64::NAN; NX];
    let mut buf = [0.0; NX];
    // SAFETY: a live instance; the arrays hold what is passed or NULL.
    unsafe {
        // Event mode: no states may be set, no step may be completed.
        assert_eq!(fmi2SetContinuousStates(i.c, before.as_ptr(), NX), ERROR);
        assert_eq!(fmi2DoStep(i.c, 0.0, 1.0, 1), ERROR);
        assert_eq!(fmi2GetStatus(i.c, 0, null_mut()), ERROR);
        assert_eq!(fmi2EnterContinuousTimeMode(i.c), OK);
        assert_eq!(fmi2NewDiscreteStates(i.c, null_mut()), ERROR);
        assert_eq!(fmi2EnterContinuousTimeMode(i.c), ERROR);
        assert_eq!(fmi2SetContinuousStates(i.c, nan.as_ptr(), NX), ERROR);
        assert_eq!(fmi2SetContinuousStates(i.c, before.as_ptr(), NX - 1), ERROR);
        assert_eq!(fmi2SetContinuousStates(i.c, null(), NX), ERROR);
        assert_eq!(fmi2GetDerivatives(i.c, buf.as_mut_ptr(), NX + 1), ERROR);
        assert_eq!(fmi2GetDerivatives(i.c, null_mut(), NX), ERROR);
        assert_eq!(fmi2GetContinuousStates(i.c, buf.as_mut_ptr(), 0), ERROR);
        assert_eq!(fmi2GetEventIndicators(i.c, null_mut(), 0), OK);
        assert_eq!(fmi2GetEventIndicators(i.c, buf.as_mut_ptr(), 1), ERROR);
        assert_eq!(fmi2SetTime(i.c, f64::INFINITY), ERROR);
        assert_eq!(
            fmi2CompletedIntegratorStep(i.c, 1, null_mut(), null_mut()),
            ERROR
        );
        // A tunable gain changes in event mode only; an input at any time.
        let k1 = vr::GAINS + 3;
        assert_eq!(fmi2SetReal(i.c, &k1, 1, &1.5), ERROR);
        assert_eq!(fmi2SetReal(i.c, &vr::TAU_U_IN, 1, &1.5), OK);
        assert_eq!(fmi2SetReal(i.c, &vr::CURRENT, 1, &0.2), OK);
        assert_eq!(fmi2SetReal(i.c, &vr::CURRENT, 1, &-0.1), ERROR);
        assert_eq!(fmi2SetReal(i.c, &vr::CURRENT, 1, &2.5), ERROR);
        let direction = vr::CURRENT + 1;
        assert_eq!(fmi2SetReal(i.c, &direction, 1, &f64::NAN), ERROR);
        let rates = [vr::OBSERVER_EXT, vr::OBSERVER_EXT + 1];
        assert_eq!(
            fmi2SetReal(i.c, rates.as_ptr(), 2, [0.1, 0.1].as_ptr()),
            ERROR
        );
        assert_eq!(fmi2EnterEventMode(i.c), OK);
        assert_eq!(fmi2SetReal(i.c, &k1, 1, &1.5), OK);
        assert_eq!(fmi2SetReal(i.c, rates.as_ptr(), 2, [0.1, 0.0].as_ptr()), OK);
        let mut speed = 0.0;
        assert_eq!(fmi2GetReal(i.c, &vr::CURRENT, 1, &mut speed), OK);
        assert_eq!(speed, 0.2);
    }
    assert_eq!(states(&i), before);
    assert!(derivatives(&i).is_ok());
    // A co-simulation instance has none of the model-exchange functions.
    let cs = instantiate(FMI2_COSIMULATION);
    // SAFETY: a live instance; the arrays hold what is passed.
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(cs.c), OK);
        assert_eq!(fmi2ExitInitializationMode(cs.c), OK);
        assert_eq!(fmi2GetContinuousStates(cs.c, buf.as_mut_ptr(), NX), ERROR);
        assert_eq!(fmi2EnterEventMode(cs.c), ERROR);
        assert_eq!(fmi2SetTime(cs.c, 1.0), ERROR);
    }
    // An unknown interface is refused.
    let name = CString::new("x").unwrap();
    let guid = CString::new(GUID).unwrap();
    let cb = CallbackFunctions::NONE;
    // SAFETY: valid strings and callbacks.
    let c = unsafe { fmi2Instantiate(name.as_ptr(), 2, guid.as_ptr(), null(), &cb, 0, 0) };
    assert!(c.is_null());
}

#[test]
fn the_margin_stop_discards_the_derivatives_and_the_outputs() {
    // The printed gain K2 = 2 stops the law during the acceleration phase.
    let i = initialized(&[(vr::K2, 2.0)]);
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(i.c) }, OK);
    let mut x = State::from_column_slice(&states(&i));
    let h = 0.01;
    // The last state whose derivatives were evaluated: (time, state).
    let mut good = (0.0, x);
    let mut failed = None;
    for k in 1..=5000 {
        match derivatives(&i) {
            Ok(dx) => {
                good = (f64::from(k - 1) * h, x);
                x += State::from_column_slice(&dx) * h;
            }
            Err(s) => {
                failed = Some(s);
                break;
            }
        }
        // SAFETY: a live instance; nx values.
        unsafe {
            assert_eq!(fmi2SetTime(i.c, f64::from(k) * h), OK);
            assert_eq!(fmi2SetContinuousStates(i.c, x.as_ptr(), NX), OK);
        }
    }
    let status = failed.expect("the margin stops the law before 50 s");
    // fmi2Discard, the standard's "outside its domain, try a smaller step":
    // the instance stays in continuous-time mode, and the same state is
    // discarded again the same way, its outputs and derivative variables
    // too.
    assert_eq!(status, DISCARD);
    assert_eq!(states(&i), x.as_slice());
    assert_eq!(derivatives(&i), Err(DISCARD));
    let mut v = 0.0;
    for r in [vr::D_R, vr::DERIVATIVE] {
        // SAFETY: a live instance; one value.
        assert_eq!(unsafe { fmi2GetReal(i.c, &r, 1, &mut v) }, DISCARD);
    }
    // fmi2GetBoolean may not discard (the standard lists fmi2GetReal only):
    // a refusal, and the instance is as it was.
    let mut sat = FMI2_FALSE;
    // SAFETY: a live instance; one value.
    assert_eq!(
        unsafe { fmi2GetBoolean(i.c, &vr::SATURATED, 1, &mut sat) },
        ERROR
    );
    assert_eq!(derivatives(&i), Err(DISCARD));
    // As a solver going back to its last accepted state: evaluated again.
    let (t, x) = good;
    // SAFETY: a live instance; nx values, one value.
    unsafe {
        assert_eq!(fmi2SetTime(i.c, t), OK);
        assert_eq!(fmi2SetContinuousStates(i.c, x.as_ptr(), NX), OK);
        assert!(derivatives(&i).is_ok());
        assert_eq!(fmi2GetReal(i.c, &vr::D_R, 1, &mut v), OK);
    }
    assert!(v > 0.0, "D_r = {v} at t = {t}");
}

#[test]
fn fmu_states_restore_time_and_states_and_stay_in_their_interface() {
    let i = initialized(&[]);
    let mut saved: Fmi2FmuState = null_mut();
    let x0 = states(&i);
    // SAFETY: a live instance; valid slots and arrays.
    unsafe {
        assert_eq!(fmi2EnterContinuousTimeMode(i.c), OK);
        assert_eq!(fmi2SetTime(i.c, 3.0), OK);
        assert_eq!(fmi2GetFMUstate(i.c, &mut saved), OK);
        let moved = [1.0; NX];
        assert_eq!(fmi2SetContinuousStates(i.c, moved.as_ptr(), NX), OK);
        assert_eq!(fmi2SetTime(i.c, 9.0), OK);
        assert_eq!(fmi2SetFMUstate(i.c, saved), OK);
        // Restored in continuous-time mode: states may be set again.
        assert_eq!(fmi2SetContinuousStates(i.c, x0.as_ptr(), NX), OK);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(i.c, saved, &mut size), OK);
        let mut bytes = vec![0 as c_char; size];
        assert_eq!(
            fmi2SerializeFMUstate(i.c, saved, bytes.as_mut_ptr(), size),
            OK
        );
        // Into a fresh model-exchange instance: the same derivatives.
        let j = instantiate(FMI2_MODEL_EXCHANGE);
        let mut copy: Fmi2FmuState = null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(j.c, bytes.as_ptr(), size, &mut copy),
            OK
        );
        assert_eq!(fmi2SetFMUstate(j.c, copy), OK);
        assert_eq!(derivatives(&i).unwrap(), derivatives(&j).unwrap());
        // A co-simulation instance cannot take a continuous-time state.
        let cs = instantiate(FMI2_COSIMULATION);
        let mut other: Fmi2FmuState = null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(cs.c, bytes.as_ptr(), size, &mut other),
            OK
        );
        assert_eq!(fmi2SetFMUstate(cs.c, other), ERROR);
        assert_eq!(fmi2FreeFMUstate(cs.c, &mut other), OK);
        assert_eq!(fmi2FreeFMUstate(j.c, &mut copy), OK);
        assert_eq!(fmi2FreeFMUstate(i.c, &mut saved), OK);
    }
}

/// The current is a continuous input: set in continuous-time mode, the
/// next derivatives are the core's closed loop under it (the compensated
/// law, whose extension states then move); a current out of range is
/// refused and the derivatives stay those of the current in force.
#[test]
fn the_derivatives_use_the_current_in_force() {
    let i = instantiate(FMI2_MODEL_EXCHANGE);
    let first = [0.3, 1.0];
    let current = [vr::CURRENT, vr::CURRENT + 1];
    // SAFETY: a live instance and arrays of the lengths passed.
    unsafe {
        assert_eq!(fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(i.c), OK);
        assert_eq!(fmi2SetInteger(i.c, &vr::CONTROLLER, 1, &3), OK);
        assert_eq!(fmi2SetReal(i.c, current.as_ptr(), 2, first.as_ptr()), OK);
        assert_eq!(fmi2ExitInitializationMode(i.c), OK);
        assert_eq!(fmi2EnterContinuousTimeMode(i.c), OK);
    }
    let scenario = Scenario {
        mode: ControlMode::Compensated,
        current: Current::new(first[0], first[1]),
        ..Scenario::circle()
    };
    let mut sim = Simulation::new(scenario).unwrap();
    let mut x = State::from_column_slice(&states(&i));
    let h = 0.01;
    // Explicit Euler by the host for 2 s under the first current.
    for k in 1..=200 {
        let dx = derivatives(&i).unwrap();
        assert_eq!(dx, sim.rhs(f64::from(k - 1) * h, &x).unwrap().as_slice());
        x += State::from_column_slice(&dx) * h;
        // SAFETY: a live instance; nx values.
        unsafe {
            assert_eq!(fmi2SetTime(i.c, f64::from(k) * h), OK);
            assert_eq!(fmi2SetContinuousStates(i.c, x.as_ptr(), NX), OK);
        }
    }
    let t = 2.0;
    let before = derivatives(&i).unwrap();
    // The current estimate and the integral part move under a current.
    assert!(
        before[10..].iter().all(|&d| d != 0.0),
        "{:?}",
        &before[10..]
    );
    let second = [0.5, -2.0];
    // SAFETY: a live instance; two values.
    assert_eq!(
        unsafe { fmi2SetReal(i.c, current.as_ptr(), 2, second.as_ptr()) },
        OK
    );
    sim.set_current(Current::new(second[0], second[1])).unwrap();
    let after = derivatives(&i).unwrap();
    assert_eq!(after, sim.rhs(t, &x).unwrap().as_slice());
    assert_ne!(after, before);
    // The state did not move: only the water did.
    assert_eq!(states(&i), x.as_slice());
    for (vr, bad) in [(vr::CURRENT, 2.000001), (vr::CURRENT + 1, f64::INFINITY)] {
        // SAFETY: a live instance; one value.
        assert_eq!(unsafe { fmi2SetReal(i.c, &vr, 1, &bad) }, ERROR);
        assert_eq!(derivatives(&i).unwrap(), after);
    }
    let mut got = [0.0; 2];
    // SAFETY: a live instance; two values.
    assert_eq!(
        unsafe { fmi2GetReal(i.c, current.as_ptr(), 2, got.as_mut_ptr()) },
        OK
    );
    assert_eq!(got, second);
}

fn completed_step(i: &Instance) -> Fmi2Status {
    let (mut enter, mut terminate) = (7, 7);
    // SAFETY: a live instance; writable flags.
    let s = unsafe { fmi2CompletedIntegratorStep(i.c, FMI2_TRUE, &mut enter, &mut terminate) };
    assert_eq!((enter, terminate), (FMI2_FALSE, FMI2_FALSE));
    s
}

/// The sinusoid with the paper's disturbance and clipped thrust: the turn
/// at s = 50 s needs more than the rating. fmi2CompletedIntegratorStep
/// returns fmi2Warning at the first accepted point where a thruster is at
/// its limit, as co-simulation's fmi2DoStep does, and fmi2OK before, while
/// it stays there, and after.
#[test]
fn completed_integrator_step_warns_when_a_thruster_reaches_its_limit() {
    let i = instantiate(FMI2_MODEL_EXCHANGE);
    let dis = [5.0, 5.0, 2.0];
    let vrs = [vr::TAU_DIS, vr::TAU_DIS + 1, vr::TAU_DIS + 2];
    // SAFETY: a live instance and arrays of the lengths passed.
    unsafe {
        assert_eq!(fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(i.c), OK);
        assert_eq!(fmi2SetInteger(i.c, &vr::SCENARIO, 1, &2), OK);
        assert_eq!(fmi2SetBoolean(i.c, &vr::SATURATE, 1, &FMI2_TRUE), OK);
        assert_eq!(fmi2SetReal(i.c, vrs.as_ptr(), 3, dis.as_ptr()), OK);
        assert_eq!(fmi2ExitInitializationMode(i.c), OK);
        assert_eq!(fmi2EnterContinuousTimeMode(i.c), OK);
    }
    let mut x = State::from_column_slice(&states(&i));
    let h = 0.001;
    let (mut warned, mut saturated_points) = (Vec::new(), 0);
    for k in 1..=60_000 {
        x += State::from_column_slice(&derivatives(&i).expect("no margin stop")) * h;
        let t = f64::from(k) * h;
        // SAFETY: a live instance; nx values.
        unsafe {
            assert_eq!(fmi2SetTime(i.c, t), OK);
            assert_eq!(fmi2SetContinuousStates(i.c, x.as_ptr(), NX), OK);
        }
        let status = completed_step(&i);
        assert!(status == OK || status == WARNING, "status {status}");
        if status == WARNING {
            warned.push(t);
        }
        let mut sat = FMI2_FALSE;
        // SAFETY: a live instance; one value.
        assert_eq!(
            unsafe { fmi2GetBoolean(i.c, &vr::SATURATED, 1, &mut sat) },
            OK
        );
        if sat == FMI2_TRUE {
            saturated_points += 1;
        }
    }
    // Co-simulation (RK4, h = 0.01 s) warns once, at t = 50.38 s, and is at
    // the limit at 84 communication points (0.84 s); explicit Euler at 1 ms
    // follows it closely.
    assert_eq!(warned.len(), 1, "warnings at {warned:?}");
    assert!(
        (warned[0] - 50.38).abs() < 0.02,
        "first warning at {}",
        warned[0]
    );
    assert!(
        (700..1000).contains(&saturated_points),
        "{saturated_points} saturated points"
    );
}

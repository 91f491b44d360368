//! The model's part of a serialized FMU state (after the FMI layer's
//! envelope, [`fmi_layer::base::serial`]), all numbers little-endian:
//!
//! ```text
//! f64 time, f64 start time, u8 stop-time flag, f64 stop time (0 if none),
//! every variable that is not computed (output or local) in value-reference order
//!   (Real: f64, Integer: i32, Boolean: u8),
//! u8 simulation flag, f64 t_offset, u64 steps, STATE_LEN x f64 state (0 if none),
//! u8 saturated flag, VAR_WORDS x u64 mask of the variables set by the host
//!   before initialization ended (value reference v: word v / 64, bit v % 64),
//! f64 the path parameter at which the external reference's segment was
//!   given (0 without one),
//! u32 length of the text of `waypoints` in bytes, then MAX_TEXT bytes: the
//!   text (UTF-8), zero after it
//! ```
//!
//! The layout's version is [`FORMAT`], in the envelope; a state of another
//! version is refused by it, before its bytes are read.
//!
//! A payload that passes the envelope's checksum is still checked field by
//! field, as if its values were set through the API: flags 0 or 1, the
//! simulation present exactly when the machine state needs one, every
//! value finite and within its bounds, a valid scenario, the clocks
//! consistent, and no output in the mask of values set. The refusal says which check failed.

use auv_core::fmt::Num;
use auv_core::sim::{State, STATE_LEN};
use auv_core::Snapshot;

use super::state::{AuvState, VarSet, VAR_WORDS};
use super::values::Values;
use crate::table::mission::MAX_TEXT;
use crate::table::variables::VARIABLES;
use crate::table::vr;
use fmi_layer::base::serial::Reader;
use fmi_layer::base::table::Kind;
use fmi_layer::base::{machine::ModelState, variable::Value};

/// Format version of the serialized state (the envelope's and this
/// layout's): 2 had the ten states of the first release and a 64-bit mask;
/// 3 has the 15 states, the current's inputs, K_int and K_cur and a
/// 128-bit mask; 5 also the waypoint missions' `cruise_speed` and
/// `turn_radius` and the String `waypoints`; 6 also the external
/// reference's inputs (among the values) and its segment's time; 7 also
/// its snap inputs sx_ref, sy_ref (among the values); 8 also the plant's
/// own coefficients plant_own, plant_m .. plant_N_rr (among the values)
/// and a mask of three 64-bit words.
pub const FORMAT: u32 = 8;

/// Bytes of one variable's value, 0 for outputs (not saved).
const fn value_size(i: usize) -> usize {
    let var = &VARIABLES[i];
    if var.causality.computed() {
        return 0;
    }
    match var.kind {
        Kind::Real => 8,
        Kind::Choice(_) | Kind::Count => 4,
        Kind::Boolean => 1,
        // Apart, at the end (`at::TEXT`).
        Kind::Text(_) => 0,
    }
}

const VALUES_SIZE: usize = {
    let mut n = 0;
    let mut i = 0;
    while i < VARIABLES.len() {
        n += value_size(i);
        i += 1;
    }
    n
};

/// Offsets of the fields of the model's part (the layout of the module
/// documentation), bytes from its start.
pub mod at {
    use super::{STATE_LEN, VALUES_SIZE};

    /// `f64` communication time.
    pub const TIME: usize = 0;
    /// `f64` start time.
    pub const START_TIME: usize = TIME + 8;
    /// `u8` stop-time flag.
    pub const HAS_STOP: usize = START_TIME + 8;
    /// `f64` stop time, 0 if none.
    pub const STOP_TIME: usize = HAS_STOP + 1;
    /// The values that are not computed, in value-reference order.
    pub const VALUES: usize = STOP_TIME + 8;
    /// `u8` simulation flag.
    pub const HAS_SIM: usize = VALUES + VALUES_SIZE;
    /// `f64` the simulation's time offset.
    pub const T_OFFSET: usize = HAS_SIM + 1;
    /// `u64` the simulation's step count.
    pub const STEPS: usize = T_OFFSET + 8;
    /// `STATE_LEN` x `f64` the simulation's state.
    pub const STATE: usize = STEPS + 8;
    /// `u8` saturated flag.
    pub const SATURATED: usize = STATE + STATE_LEN * 8;
    /// `VAR_WORDS` x `u64` mask of the variables set by the host before
    /// initialization ended.
    pub const SET_BY_HOST: usize = SATURATED + 1;
    /// `f64` the path parameter at which the external reference's
    /// segment was given.
    pub const REFERENCE_START: usize = SET_BY_HOST + 8 * super::VAR_WORDS;
    /// `u32` length of the text of `waypoints`, bytes.
    pub const TEXT_LEN: usize = REFERENCE_START + 8;
    /// The text, [`MAX_TEXT`](super::MAX_TEXT) bytes, zero after it.
    pub const TEXT: usize = TEXT_LEN + 4;
}

/// Size of the model's part, bytes.
pub const SIZE: usize = at::TEXT + MAX_TEXT;

/// The bits of the variables a host can set (those that are not computed).
const SETTABLE: VarSet = {
    let mut mask = VarSet::EMPTY;
    let mut i = 0;
    while i < VARIABLES.len() {
        if !VARIABLES[i].causality.computed() {
            mask = mask.with(i as u32);
        }
        i += 1;
    }
    mask
};

/// Appends `s` to `out`.
pub fn write(s: &AuvState, out: &mut Vec<u8>) {
    let start = out.len();
    out.extend(s.time.to_le_bytes());
    out.extend(s.start_time.to_le_bytes());
    out.push(u8::from(s.stop_time.is_some()));
    out.extend(s.stop_time.unwrap_or(0.0).to_le_bytes());
    for (var, value) in VARIABLES.iter().zip(s.values.as_slice()) {
        if var.causality.computed() || matches!(var.kind, Kind::Text(_)) {
            continue;
        }
        match *value {
            Value::Real(x) => out.extend(x.to_le_bytes()),
            Value::Integer(k) => out.extend(k.to_le_bytes()),
            Value::Boolean(b) => out.push(u8::from(b)),
        }
    }
    debug_assert_eq!(out.len() - start, at::HAS_SIM);
    out.push(u8::from(s.sim.is_some()));
    let snap = s.sim.unwrap_or(Snapshot {
        t_offset: 0.0,
        steps: 0,
        x: State::zeros(),
    });
    out.extend(snap.t_offset.to_le_bytes());
    out.extend(snap.steps.to_le_bytes());
    snap.x.iter().for_each(|x| out.extend(x.to_le_bytes()));
    out.push(u8::from(s.saturated));
    s.set_by_host
        .0
        .iter()
        .for_each(|w| out.extend(w.to_le_bytes()));
    out.extend(s.reference_start.to_le_bytes());
    let text = s.values.text().as_bytes();
    out.extend((text.len() as u32).to_le_bytes());
    out.extend(text);
    out.resize(start + SIZE, 0);
    debug_assert_eq!(out.len() - start, SIZE);
}

/// Reads and checks what [`write()`] wrote, saved in machine state `state`;
/// `bytes` has [`SIZE`] bytes (checked by the envelope).
pub fn read(bytes: &[u8], state: ModelState) -> Result<AuvState, String> {
    if bytes.len() != SIZE {
        return Err(format!(
            "model part of {} bytes, expected {SIZE}",
            bytes.len()
        ));
    }
    let mut r = Reader(bytes);
    let time = r.f64();
    let start_time = r.f64();
    let has_stop = r.flag("stop time")?;
    let stop = r.f64();
    let mut values = Values::start();
    for var in VARIABLES.iter().filter(|v| !v.causality.computed()) {
        let value = match var.kind {
            Kind::Real => Value::Real(r.f64()),
            Kind::Choice(_) | Kind::Count => Value::Integer(r.i32()),
            Kind::Boolean => Value::Boolean(r.flag(var.name)?),
            Kind::Text(_) => continue,
        };
        values.set(var.vr, value).map_err(|e| e.message)?;
    }
    let has_sim = r.flag("simulation")?;
    let t_offset = r.f64();
    let steps = r.u64();
    let x = State::from_fn(|_, _| r.f64());
    let saturated = r.flag("saturated")?;
    let set_by_host = VarSet(core::array::from_fn(|_| r.u64()));
    let reference_start = r.f64();
    let text_len = r.u32() as usize;
    let text = &bytes[at::TEXT..];
    if text_len > MAX_TEXT || text[text_len.min(MAX_TEXT)..].iter().any(|&b| b != 0) {
        return Err(format!(
            "text of waypoints of {text_len} bytes, or not zero after it"
        ));
    }
    let text = std::str::from_utf8(&text[..text_len])
        .map_err(|_| "text of waypoints is not UTF-8".to_owned())?;
    values.set_text(text).map_err(|e| e.message)?;
    if let Some(v) = set_by_host.first_not_in(&SETTABLE) {
        return Err(format!(
            "mask of values set names an output or a local (value reference {v})"
        ));
    }
    check_machine(state, has_sim)?;
    check_times(time, start_time, has_stop.then_some(stop), stop)?;
    if !reference_start.is_finite() || (!(has_sim && values.external()) && reference_start != 0.0) {
        return Err(format!(
            "time of the external reference {} is not finite, or not 0 without one",
            Num(reference_start)
        ));
    }
    let sim = read_snapshot(
        &values,
        has_sim.then_some((time, start_time)),
        t_offset,
        steps,
        x,
    )?;
    Ok(AuvState {
        values,
        time,
        start_time,
        stop_time: has_stop.then_some(stop),
        sim,
        reference_start,
        saturated,
        set_by_host,
    })
}

/// The times: finite, and a stop time (if any, `stop`) not before the
/// start; without one its field (`stop_field`) is zero.
fn check_times(
    time: f64,
    start_time: f64,
    stop: Option<f64>,
    stop_field: f64,
) -> Result<(), String> {
    if !(time.is_finite() && start_time.is_finite()) {
        return Err("time is not finite".into());
    }
    match stop {
        Some(stop) if !(stop.is_finite() && stop >= start_time) => Err(format!(
            "stop time {} before start time {}",
            Num(stop),
            Num(start_time)
        )),
        None if stop_field.to_bits() != 0 => Err("unused stop-time field is not zero".into()),
        _ => Ok(()),
    }
}

/// The simulation's snapshot, checked against the values and the clock
/// (`Some((time, start_time))` when there is a simulation); without one,
/// its fields must be zero.
fn read_snapshot(
    values: &Values,
    clock: Option<(f64, f64)>,
    t_offset: f64,
    steps: u64,
    x: State,
) -> Result<Option<Snapshot>, String> {
    if let Some((time, start_time)) = clock {
        values.scenario().map_err(|e| e.message)?;
        if !t_offset.is_finite() || x.iter().any(|v| !v.is_finite()) {
            return Err("simulation state is not finite".into());
        }
        let step = values.real(vr::STEP);
        let t = start_time + t_offset + steps as f64 * step;
        if t.is_nan() || (t - time).abs() > 1e-9 * time.abs().max(1.0) {
            return Err(format!(
                "communication time {} does not match the simulation clock {}",
                Num(time),
                Num(t)
            ));
        }
        Ok(Some(Snapshot { t_offset, steps, x }))
    } else {
        if t_offset.to_bits() != 0 || steps != 0 || x.iter().any(|v| v.to_bits() != 0) {
            return Err("unused simulation fields are not zero".into());
        }
        Ok(None)
    }
}

/// A simulation exists after initialization and never before it.
fn check_machine(state: ModelState, has_sim: bool) -> Result<(), String> {
    use ModelState::*;
    match (state, has_sim) {
        (StepComplete | EventMode | ContinuousTimeMode | Terminated, false) => {
            Err(format!("model state {state:?} without simulation state"))
        }
        (Instantiated, true) => Err("model state Instantiated with simulation state".into()),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{AuvModel, GUID};
    use fmi_layer::base::serial::{
        self, fnv1a, CHECKSUM_AT, HEADER, MODEL_AT, STATE_AT, VERSION_AT,
    };
    use fmi_layer::base::{error::Severity, model::Model};

    fn stepped() -> AuvModel {
        let mut m = AuvModel::new();
        m.setup_experiment(0.0, None).unwrap();
        m.enter_initialization_mode().unwrap();
        m.exit_initialization_mode().unwrap();
        m.do_step(0.0, 1.0).unwrap();
        m
    }

    fn sealed(s: &AuvState, state: ModelState) -> Vec<u8> {
        let mut body = Vec::new();
        write(s, &mut body);
        serial::seal(GUID, FORMAT, state, &body)
    }

    fn load(bytes: &[u8]) -> Result<(ModelState, AuvState), String> {
        let (state, body) = serial::open(GUID, FORMAT, SIZE, bytes).map_err(|e| e.message)?;
        Ok((state, read(body, state)?))
    }

    /// Re-seals a modified payload with a valid checksum.
    fn reseal(mut bytes: Vec<u8>) -> Vec<u8> {
        let sum = fnv1a(&bytes[HEADER..]);
        bytes[CHECKSUM_AT..CHECKSUM_AT + 8].copy_from_slice(&sum.to_le_bytes());
        bytes
    }

    #[test]
    fn round_trip_is_exact() {
        let s = stepped().save();
        let bytes = sealed(&s, ModelState::StepComplete);
        assert_eq!(bytes.len(), serial::size(SIZE));
        assert_eq!(load(&bytes).unwrap(), (ModelState::StepComplete, s));
    }

    #[test]
    fn every_single_bit_flip_is_refused() {
        let bytes = sealed(&stepped().save(), ModelState::StepComplete);
        for i in 0..bytes.len() {
            for bit in 0..8 {
                let mut b = bytes.clone();
                b[i] ^= 1 << bit;
                assert!(load(&b).is_err(), "byte {i} bit {bit}");
            }
        }
        assert!(load(&bytes[..bytes.len() - 1]).is_err());
        assert!(load(&[bytes.clone(), vec![0]].concat()).is_err());
    }

    /// Offset in the sealed bytes of the model's field at `offset` (one of
    /// [`at`]).
    fn field(offset: usize) -> usize {
        MODEL_AT + offset
    }

    /// Offset in the sealed bytes of the saved value of `vr`.
    fn value_at(vr: u32) -> usize {
        field(at::VALUES) + (0..vr as usize).map(value_size).sum::<usize>()
    }

    #[test]
    fn each_field_is_at_its_offset() {
        let mut s = stepped().save();
        s.stop_time = Some(500.0);
        // A bit past the first 64: the mask has one for every variable.
        let mask = VarSet::EMPTY
            .with(vr::SATURATE)
            .with(vr::CURRENT + 1)
            .with(vr::PLANT + 17);
        s.set_by_host = mask;
        s.values.set(vr::CURRENT, Value::Real(0.25)).unwrap();
        s.values.set(vr::CURRENT + 1, Value::Real(-2.0)).unwrap();
        let bytes = sealed(&s, ModelState::StepComplete);
        let f64_at = |at: usize| f64::from_le_bytes(bytes[at..at + 8].try_into().unwrap());
        let u64_at = |at: usize| u64::from_le_bytes(bytes[at..at + 8].try_into().unwrap());
        let mask_at = |at: usize| {
            VarSet(core::array::from_fn(|i| {
                u64::from_le_bytes(bytes[at + 8 * i..at + 8 * i + 8].try_into().unwrap())
            }))
        };
        let snap = s.sim.unwrap();
        assert_eq!(f64_at(field(at::TIME)), 1.0);
        assert_eq!(f64_at(field(at::START_TIME)), 0.0);
        assert_eq!(bytes[field(at::HAS_STOP)], 1);
        assert_eq!(f64_at(field(at::STOP_TIME)), 500.0);
        assert_eq!(f64_at(value_at(vr::K2)), s.values.real(vr::K2));
        assert_eq!(f64_at(value_at(vr::CURRENT)), 0.25);
        assert_eq!(f64_at(value_at(vr::CURRENT + 1)), -2.0);
        assert_eq!(
            f64_at(value_at(vr::observer(4))),
            auv_core::ObserverGains::DEFAULT.k_cur
        );
        assert_eq!(bytes[field(at::HAS_SIM)], 1);
        assert_eq!(u64_at(field(at::STEPS)), snap.steps);
        assert_eq!(f64_at(field(at::STATE) + 8 * 3), snap.x[3]);
        assert_eq!(f64_at(field(at::STATE) + 8 * 14), snap.x[14]);
        assert_eq!(bytes[field(at::SATURATED)], 0);
        assert_eq!(mask_at(field(at::SET_BY_HOST)), mask);
        let text = s.values.text().as_bytes();
        let len = u32::from_le_bytes(bytes[field(at::TEXT_LEN)..][..4].try_into().unwrap());
        assert_eq!(len as usize, text.len());
        assert_eq!(&bytes[field(at::TEXT)..][..text.len()], text);
        assert_eq!(field(at::TEXT) + MAX_TEXT, bytes.len());
        assert_eq!(
            u32::from_le_bytes(bytes[VERSION_AT..VERSION_AT + 4].try_into().unwrap()),
            FORMAT
        );
    }

    #[test]
    // One case per check of `read`, in its order: a table, not a procedure.
    #[allow(clippy::too_many_lines)]
    fn sealed_but_invalid_payloads_are_refused_by_the_check_that_applies() {
        let s = stepped().save();
        let base = sealed(&s, ModelState::StepComplete);
        let f64_at = |at: usize, x: f64| {
            move |b: &mut Vec<u8>| b[at..at + 8].copy_from_slice(&x.to_le_bytes())
        };
        type Mutation = Box<dyn Fn(&mut Vec<u8>)>;
        let cases: Vec<(&str, Mutation)> = vec![
            (
                "model state Fatal cannot be saved",
                Box::new(|b| b[STATE_AT] = ModelState::Fatal.code()),
            ),
            ("unknown model state", Box::new(|b| b[STATE_AT] = 3)),
            (
                "model state Instantiated with simulation state",
                Box::new(|b| b[STATE_AT] = ModelState::Instantiated.code()),
            ),
            (
                "tau_u_in = NaN refused: must be a finite number",
                Box::new(f64_at(value_at(vr::TAU_U_IN), f64::NAN)),
            ),
            (
                "C1 = 2000 refused: above its maximum 1000",
                Box::new(f64_at(value_at(vr::C1), 2000.0)),
            ),
            (
                "scenario = 10 refused: not one of 1..9 (1 circle, 2 sinusoid,",
                Box::new(|b| {
                    let at = value_at(vr::SCENARIO);
                    b[at..at + 4].copy_from_slice(&10i32.to_le_bytes());
                }),
            ),
            (
                "saturate flag is 2, not 0 or 1",
                Box::new(|b| b[value_at(vr::SATURATE)] = 2),
            ),
            (
                "names an output",
                Box::new(|b| {
                    let mask = field(at::SET_BY_HOST);
                    let v = vr::FIRST_OUTPUT as usize;
                    b[mask + 8 * (v / 64) + (v % 64) / 8] |= 1 << (v % 8);
                }),
            ),
            (
                "names an output or a local",
                Box::new(|b| {
                    let mask = field(at::SET_BY_HOST);
                    let v = vr::EXTENSION as usize;
                    b[mask + 8 * (v / 64) + (v % 64) / 8] |= 1 << (v % 8);
                }),
            ),
            (
                "current_speed = 2.5 refused: above its maximum 2",
                Box::new(f64_at(value_at(vr::CURRENT), 2.5)),
            ),
            (
                "current_direction = inf refused: must be a finite number",
                Box::new(f64_at(value_at(vr::CURRENT + 1), f64::INFINITY)),
            ),
            (
                "K_int = -0.5 refused: below its minimum 0",
                Box::new(f64_at(value_at(vr::observer(3)), -0.5)),
            ),
            (
                "format version 6, this FMU reads version 8",
                Box::new(|b| b[VERSION_AT] = 6),
            ),
            (
                "x_ref = inf refused: must be a finite number",
                Box::new(f64_at(value_at(vr::REFERENCE_INPUT), f64::INFINITY)),
            ),
            (
                "time of the external reference 0.5 is not finite, or not 0 without one",
                Box::new(f64_at(field(at::REFERENCE_START), 0.5)),
            ),
            (
                "waypoints refused at character 0 (point 1): no comma in \"x\"",
                Box::new(|b| {
                    let at = field(at::TEXT_LEN);
                    b[at..at + 4].copy_from_slice(&1u32.to_le_bytes());
                    let text = &mut b[field(at::TEXT)..field(at::TEXT) + MAX_TEXT];
                    text.fill(0);
                    text[0] = b'x';
                }),
            ),
            (
                "text of waypoints of 8193 bytes",
                Box::new(|b| {
                    let at = field(at::TEXT_LEN);
                    b[at..at + 4].copy_from_slice(&8193u32.to_le_bytes());
                }),
            ),
            (
                "does not match the simulation clock",
                Box::new(f64_at(field(at::TIME), 7.0)),
            ),
            (
                "unused stop-time field is not zero",
                Box::new(f64_at(field(at::STOP_TIME), 3.0)),
            ),
            (
                "invalid Y_vdot = 50: m22 = m - Y_vdot must be positive",
                Box::new(f64_at(value_at(vr::VEHICLE + 4), 50.0)),
            ),
        ];
        for (expected, mutate) in cases {
            let mut b = base.clone();
            mutate(&mut b);
            let err = load(&reseal(b)).unwrap_err();
            assert!(err.contains(expected), "expected {expected:?}, got {err:?}");
        }
        // StepComplete without a simulation.
        let bare = AuvState { sim: None, ..s };
        let err = load(&sealed(&bare, ModelState::StepComplete)).unwrap_err();
        assert!(
            err.contains("StepComplete without simulation state"),
            "{err}"
        );
        let err = load(&sealed(&bare, ModelState::ContinuousTimeMode)).unwrap_err();
        assert!(
            err.contains("ContinuousTimeMode without simulation"),
            "{err}"
        );
        // Refusals of the envelope leave nothing changed: they are refusals.
        let e = serial::open(GUID, FORMAT, SIZE, &base[..10]).unwrap_err();
        assert_eq!(e.severity, Severity::Refused);
    }
}

//! Byte format of a serialized FMU state, checked before it is trusted.
//!
//! ```text
//! offset  size  field
//! 0       8     magic "AUVFMUS\0"
//! 8       4     format version (little-endian u32, currently 1)
//! 12      8     FNV-1a 64 hash of the model GUID
//! 20      8     payload length in bytes (u64)
//! 28      8     FNV-1a 64 checksum of the payload
//! 36      ...   payload (all numbers little-endian)
//! ```
//! A state that is truncated, too long, from another model or format
//! version, or corrupted is refused with a message saying which. A payload
//! that passes the checksum is still checked field by field, as if its
//! values were set through the API: the model state must be one
//! `fmi2GetFMUstate` can save, every value finite and within its bounds,
//! the clocks consistent, and unused slots zero.

use auv_core::sim::State;
use auv_core::Snapshot;

use crate::instance::{FmuError, FmuState, ModelState, Values};
use crate::variables::{vr, Kind, VARIABLES};
use crate::GUID;

const MAGIC: &[u8; 8] = b"AUVFMUS\0";
const VERSION: u32 = 1;
const HEADER: usize = 36;

/// FNV-1a, 64 bit.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// Size of the payload: fixed for this model.
const PAYLOAD: usize = 1 + 8 + 8 + 1 + 8 + vr::COUNT * (8 + 4 + 1) + 1 + 8 + 8 + 7 * 8;

/// Total size of a serialized state, bytes.
pub const SIZE: usize = HEADER + PAYLOAD;

/// Serializes `s`.
pub fn serialize(s: &FmuState) -> Vec<u8> {
    let mut p = Vec::with_capacity(PAYLOAD);
    p.push(s.state.code());
    p.extend(s.time.to_le_bytes());
    p.extend(s.start_time.to_le_bytes());
    p.push(u8::from(s.stop_time.is_some()));
    p.extend(s.stop_time.unwrap_or(0.0).to_le_bytes());
    s.values
        .reals
        .iter()
        .for_each(|x| p.extend(x.to_le_bytes()));
    s.values.ints.iter().for_each(|x| p.extend(x.to_le_bytes()));
    s.values.bools.iter().for_each(|&b| p.push(u8::from(b)));
    p.push(u8::from(s.sim.is_some()));
    let snap = s.sim.unwrap_or(Snapshot {
        t_offset: 0.0,
        steps: 0,
        x: State::zeros(),
    });
    p.extend(snap.t_offset.to_le_bytes());
    p.extend(snap.steps.to_le_bytes());
    snap.x.iter().for_each(|x| p.extend(x.to_le_bytes()));
    debug_assert_eq!(p.len(), PAYLOAD);
    let mut out = Vec::with_capacity(SIZE);
    out.extend(MAGIC);
    out.extend(VERSION.to_le_bytes());
    out.extend(fnv1a(GUID.as_bytes()).to_le_bytes());
    out.extend((p.len() as u64).to_le_bytes());
    out.extend(fnv1a(&p).to_le_bytes());
    out.extend(p);
    out
}

struct Reader<'a>(&'a [u8]);

impl Reader<'_> {
    fn take<const N: usize>(&mut self) -> [u8; N] {
        let (head, rest) = self.0.split_at(N);
        self.0 = rest;
        head.try_into().expect("length checked")
    }
    fn u8(&mut self) -> u8 {
        self.take::<1>()[0]
    }
    fn f64(&mut self) -> f64 {
        f64::from_le_bytes(self.take())
    }
    fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.take())
    }
    fn flag(&mut self, what: &str) -> Result<bool, FmuError> {
        match self.u8() {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(refused(&format!("{what} flag is {b}, not 0 or 1"))),
        }
    }
}

fn refused(why: &str) -> FmuError {
    FmuError::error(format!("fmi2DeSerializeFMUstate: state refused: {why}"))
}

/// Parses and checks a serialized state.
pub fn deserialize(bytes: &[u8]) -> Result<FmuState, FmuError> {
    if bytes.len() < HEADER {
        return Err(refused(&format!(
            "truncated: {} bytes, shorter than the {HEADER}-byte header",
            bytes.len()
        )));
    }
    let mut r = Reader(bytes);
    if &r.take::<8>() != MAGIC {
        return Err(refused("not a serialized state of this FMU (bad magic)"));
    }
    let version = u32::from_le_bytes(r.take());
    if version != VERSION {
        return Err(refused(&format!(
            "format version {version}, this FMU reads version {VERSION}"
        )));
    }
    if r.u64() != fnv1a(GUID.as_bytes()) {
        return Err(refused(
            "saved by another model or model version (GUID differs)",
        ));
    }
    let len = r.u64();
    let body = bytes.len() - HEADER;
    if len != PAYLOAD as u64 || body != PAYLOAD {
        let what = if body < PAYLOAD {
            "truncated"
        } else {
            "wrong length"
        };
        return Err(refused(&format!(
            "{what}: payload of {body} bytes, header says {len}, expected {PAYLOAD}"
        )));
    }
    let checksum = r.u64();
    if checksum != fnv1a(r.0) {
        return Err(refused("corrupted (checksum mismatch)"));
    }
    let state = ModelState::from_code(r.u8()).ok_or_else(|| refused("unknown model state"))?;
    let time = r.f64();
    let start_time = r.f64();
    let has_stop = r.flag("stop time")?;
    let stop = r.f64();
    let mut values = Values {
        reals: [0.0; vr::COUNT],
        ints: [0; vr::COUNT],
        bools: [false; vr::COUNT],
    };
    values.reals.iter_mut().for_each(|x| *x = r.f64());
    values
        .ints
        .iter_mut()
        .for_each(|x| *x = i32::from_le_bytes(r.take()));
    for b in values.bools.iter_mut() {
        *b = r.flag("Boolean value")?;
    }
    let has_sim = r.flag("simulation")?;
    let t_offset = r.f64();
    let steps = r.u64();
    let x = State::from_fn(|_, _| r.f64());
    let sim = has_sim.then_some(Snapshot { t_offset, steps, x });
    let saved = FmuState {
        state,
        values,
        time,
        start_time,
        stop_time: has_stop.then_some(stop),
        sim,
    };
    check(&saved, has_stop, stop).map_err(|why| refused(&why))?;
    Ok(saved)
}

/// Field-by-field checks of a parsed state (see the module documentation).
fn check(s: &FmuState, has_stop: bool, stop: f64) -> Result<(), String> {
    use ModelState::*;
    if s.state == Fatal {
        return Err("model state Fatal cannot be saved".into());
    }
    match (s.state, s.sim.is_some()) {
        (StepComplete | Terminated, false) => {
            return Err(format!(
                "model state {:?} without simulation state",
                s.state
            ))
        }
        (Instantiated, true) => return Err("model state Instantiated with simulation state".into()),
        _ => {}
    }
    if !(s.time.is_finite() && s.start_time.is_finite()) {
        return Err("time is not finite".into());
    }
    if has_stop {
        if !(stop.is_finite() && stop >= s.start_time) {
            return Err(format!(
                "stop time {stop} before start time {}",
                s.start_time
            ));
        }
    } else if stop.to_bits() != 0 {
        return Err("unused stop-time field is not zero".into());
    }
    // Every value as if set through the API; unused slots zero.
    s.values.check_each().map_err(|e| e.message)?;
    for (i, var) in VARIABLES.iter().enumerate() {
        let unused_real = !matches!(var.kind, Kind::Real) && s.values.reals[i].to_bits() != 0;
        let unused_int = !matches!(var.kind, Kind::Enumeration(_)) && s.values.ints[i] != 0;
        let unused_bool = !matches!(var.kind, Kind::Boolean) && s.values.bools[i];
        if unused_real || unused_int || unused_bool {
            return Err(format!("unused slot of {} is not zero", var.name));
        }
    }
    if let Some(snap) = &s.sim {
        s.values.scenario().map_err(|e| e.message)?;
        if !snap.t_offset.is_finite() || snap.x.iter().any(|v| !v.is_finite()) {
            return Err("simulation state is not finite".into());
        }
        let step = s.values.reals[vr::STEP as usize];
        let sim_time = snap.t_offset + snap.steps as f64 * step;
        let t = s.start_time + sim_time;
        if t.is_nan() || (t - s.time).abs() > 1e-9 * s.time.abs().max(1.0) {
            return Err(format!(
                "communication time {} does not match the simulation clock {t}",
                s.time
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::instance::Instance;
    use crate::logger::Logger;

    fn stepped() -> Instance {
        let mut inst = Instance::new("t", 1, GUID, Logger::none()).unwrap();
        inst.setup_experiment(0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        inst.do_step(0.0, 1.0).unwrap();
        inst
    }

    /// Re-seals a modified payload with a valid checksum.
    fn reseal(mut bytes: Vec<u8>) -> Vec<u8> {
        let sum = fnv1a(&bytes[HEADER..]);
        bytes[28..36].copy_from_slice(&sum.to_le_bytes());
        bytes
    }

    #[test]
    fn round_trip_is_exact() {
        let s = stepped().get_fmu_state().unwrap();
        let bytes = serialize(&s);
        assert_eq!(bytes.len(), SIZE);
        assert_eq!(deserialize(&bytes).unwrap(), s);
    }

    #[test]
    fn every_single_bit_flip_is_refused() {
        let bytes = serialize(&stepped().get_fmu_state().unwrap());
        for i in 0..bytes.len() {
            for bit in 0..8 {
                let mut b = bytes.clone();
                b[i] ^= 1 << bit;
                assert!(deserialize(&b).is_err(), "byte {i} bit {bit}");
            }
        }
        assert!(deserialize(&bytes[..bytes.len() - 1]).is_err());
        assert!(deserialize(&[bytes.clone(), vec![0]].concat()).is_err());
    }

    #[test]
    fn sealed_but_invalid_payloads_are_refused() {
        let s = stepped().get_fmu_state().unwrap();
        let base = serialize(&s);
        let real_at = |vr: u32| HEADER + 1 + 8 + 8 + 1 + 8 + 8 * vr as usize;
        type Mutation = Box<dyn Fn(&mut Vec<u8>)>;
        let cases: Vec<(&str, Mutation)> = vec![
            ("Fatal", Box::new(|b| b[HEADER] = ModelState::Fatal.code())),
            (
                "NaN input",
                Box::new(move |b| {
                    let at = real_at(vr::TAU_U_IN);
                    b[at..at + 8].copy_from_slice(&f64::NAN.to_le_bytes());
                }),
            ),
            (
                "gain above its maximum",
                Box::new(move |b| {
                    let at = real_at(vr::C1);
                    b[at..at + 8].copy_from_slice(&1e300f64.to_le_bytes());
                }),
            ),
            (
                "clock mismatch",
                Box::new(|b| {
                    let at = HEADER + 1;
                    b[at..at + 8].copy_from_slice(&7.0f64.to_le_bytes());
                }),
            ),
            (
                "unused stop field",
                Box::new(|b| {
                    let at = HEADER + 1 + 8 + 8 + 1;
                    b[at..at + 8].copy_from_slice(&3.0f64.to_le_bytes());
                }),
            ),
            (
                "unused slot",
                Box::new(move |b| {
                    let at = real_at(vr::SCENARIO);
                    b[at..at + 8].copy_from_slice(&1.0f64.to_le_bytes());
                }),
            ),
        ];
        for (what, mutate) in cases {
            let mut b = base.clone();
            mutate(&mut b);
            let err = deserialize(&reseal(b)).unwrap_err();
            assert!(
                err.message.contains("state refused"),
                "{what}: {}",
                err.message
            );
        }
        // StepComplete without a simulation.
        let mut bare = s.clone();
        bare.sim = None;
        assert!(deserialize(&serialize(&bare)).is_err());
    }
}

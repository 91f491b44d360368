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
//! version, or corrupted is refused with a message saying which.

use auv_core::sim::State;
use auv_core::Snapshot;

use crate::instance::{FmuError, FmuState, ModelState, Values};
use crate::variables::vr;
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
const PAYLOAD: usize = 1 + 8 + 1 + 8 + vr::COUNT * (8 + 4 + 1) + 1 + 8 + 8 + 7 * 8;

/// Total size of a serialized state, bytes.
pub const SIZE: usize = HEADER + PAYLOAD;

/// Serializes `s`.
pub fn serialize(s: &FmuState) -> Vec<u8> {
    let mut p = Vec::with_capacity(PAYLOAD);
    p.push(s.state.code());
    p.extend(s.time.to_le_bytes());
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
    if !time.is_finite() || (has_stop && !stop.is_finite()) {
        return Err(refused("time is not finite"));
    }
    // The parameters must describe a valid scenario, as when they were set.
    values.scenario().map_err(|e| refused(&e.message))?;
    let sim = has_sim.then_some(Snapshot { t_offset, steps, x });
    if let Some(s) = &sim {
        if !t_offset.is_finite() || s.x.iter().any(|v| !v.is_finite()) {
            return Err(refused("simulation state is not finite"));
        }
    }
    Ok(FmuState {
        state,
        values,
        time,
        stop_time: has_stop.then_some(stop),
        sim,
    })
}

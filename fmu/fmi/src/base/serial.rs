//! The byte envelope of a serialized FMU state, checked before the model
//! reads its part.
//!
//! ```text
//! offset  size  field
//! 0       8     magic "FMI2STAT"
//! 8       4     format version (little-endian u32, the model's
//!               Model::SERIAL_VERSION: the envelope's layout with the
//!               model's)
//! 12      8     FNV-1a 64 hash of the model GUID
//! 20      8     payload length in bytes (u64)
//! 28      8     FNV-1a 64 checksum of the payload
//! 36      1     state-machine state (ModelState::code)
//! 37      ...   the model's bytes (Model::serialize)
//! ```
//! A state that is truncated, too long, from another model or format
//! version, or corrupted is refused with a message saying which; a state
//! of the machine that cannot have been saved (Fatal, or an unknown code)
//! too. The model then checks its own fields.

use super::error::FmuError;
use super::machine::ModelState;

const MAGIC: &[u8; 8] = b"FMI2STAT";
/// Offset of the format version.
pub const VERSION_AT: usize = MAGIC.len();
/// Offset of the hash of the model GUID.
pub const GUID_AT: usize = VERSION_AT + 4;
/// Offset of the payload length.
pub const LENGTH_AT: usize = GUID_AT + 8;
/// Offset of the checksum in the header.
pub const CHECKSUM_AT: usize = LENGTH_AT + 8;
/// Bytes before the payload.
pub const HEADER: usize = CHECKSUM_AT + 8;
/// Offset of the state-machine state, the payload's first byte.
pub const STATE_AT: usize = HEADER;
/// Offset of the model's bytes, after the state-machine state.
pub const MODEL_AT: usize = STATE_AT + 1;

/// FNV-1a, 64 bit.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// Total size of a serialized state whose model part has `model_size`
/// bytes.
pub const fn size(model_size: usize) -> usize {
    MODEL_AT + model_size
}

/// Seals `model_bytes` of format `version`, saved in `state`, for the
/// model with `guid`.
pub fn seal(guid: &str, version: u32, state: ModelState, model_bytes: &[u8]) -> Vec<u8> {
    let mut payload = Vec::with_capacity(1 + model_bytes.len());
    payload.push(state.code());
    payload.extend_from_slice(model_bytes);
    let mut out = Vec::with_capacity(HEADER + payload.len());
    out.extend(MAGIC);
    out.extend(version.to_le_bytes());
    out.extend(fnv1a(guid.as_bytes()).to_le_bytes());
    out.extend((payload.len() as u64).to_le_bytes());
    out.extend(fnv1a(&payload).to_le_bytes());
    out.extend(payload);
    out
}

/// The refusal of a serialized state, saying why.
pub fn refused(why: &str) -> FmuError {
    FmuError::refused(format!("fmi2DeSerializeFMUstate: state refused: {why}"))
}

fn u64_at(bytes: &[u8], at: usize) -> u64 {
    let mut b = [0; 8];
    b.copy_from_slice(&bytes[at..at + 8]);
    u64::from_le_bytes(b)
}

/// Checks the envelope of `bytes` (format `version` with a model part of
/// `model_size` bytes is expected) and returns the machine state and the
/// model's bytes.
pub fn open<'a>(
    guid: &str,
    version: u32,
    model_size: usize,
    bytes: &'a [u8],
) -> Result<(ModelState, &'a [u8]), FmuError> {
    if bytes.len() < HEADER {
        return Err(refused(&format!(
            "truncated: {} bytes, shorter than the {HEADER}-byte header",
            bytes.len()
        )));
    }
    if &bytes[..8] != MAGIC {
        return Err(refused("not a serialized FMU state (bad magic)"));
    }
    let found = u32::from_le_bytes([0, 1, 2, 3].map(|i| bytes[VERSION_AT + i]));
    if found != version {
        return Err(refused(&format!(
            "format version {found}, this FMU reads version {version} (saved by another version of the FMU)"
        )));
    }
    if u64_at(bytes, GUID_AT) != fnv1a(guid.as_bytes()) {
        return Err(refused(
            "saved by another model or model version (GUID differs)",
        ));
    }
    let expected = 1 + model_size;
    let len = u64_at(bytes, LENGTH_AT);
    let body = bytes.len() - HEADER;
    if len != expected as u64 || body != expected {
        let what = if body < expected {
            "truncated"
        } else {
            "wrong length"
        };
        return Err(refused(&format!(
            "{what}: payload of {body} bytes, header says {len}, expected {expected}"
        )));
    }
    let payload = &bytes[HEADER..];
    if u64_at(bytes, CHECKSUM_AT) != fnv1a(payload) {
        return Err(refused("corrupted (checksum mismatch)"));
    }
    let state = match ModelState::from_code(payload[0]) {
        None => return Err(refused("unknown model state")),
        Some(ModelState::Fatal) => return Err(refused("model state Fatal cannot be saved")),
        Some(s) => s,
    };
    Ok((state, &payload[1..]))
}

/// Reads little-endian numbers from the front of a byte slice whose length
/// has been checked.
pub struct Reader<'a>(pub &'a [u8]);

impl Reader<'_> {
    fn take<const N: usize>(&mut self) -> [u8; N] {
        let (head, rest) = self.0.split_at(N);
        self.0 = rest;
        let mut out = [0; N];
        out.copy_from_slice(head);
        out
    }
    /// A byte.
    pub fn u8(&mut self) -> u8 {
        self.take::<1>()[0]
    }
    /// An `f64`.
    pub fn f64(&mut self) -> f64 {
        f64::from_le_bytes(self.take())
    }
    /// A `u64`.
    pub fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.take())
    }
    /// A `u128`.
    pub fn u128(&mut self) -> u128 {
        u128::from_le_bytes(self.take())
    }
    /// A `u32`.
    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.take())
    }
    /// An `i32`.
    pub fn i32(&mut self) -> i32 {
        i32::from_le_bytes(self.take())
    }
    /// A flag byte, 0 or 1; `what` names it in the refusal.
    pub fn flag(&mut self, what: &str) -> Result<bool, String> {
        match self.u8() {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("{what} flag is {b}, not 0 or 1")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sealed_bytes_open_and_damage_is_named() {
        let bytes = seal("{g}", 5, ModelState::StepComplete, &[7, 8, 9]);
        assert_eq!(bytes.len(), size(3));
        // The layout of the module documentation.
        assert_eq!(
            [
                VERSION_AT,
                GUID_AT,
                LENGTH_AT,
                CHECKSUM_AT,
                STATE_AT,
                MODEL_AT
            ],
            [8, 12, 20, 28, 36, 37]
        );
        assert_eq!(&bytes[MODEL_AT..], &[7, 8, 9]);
        assert_eq!(bytes[STATE_AT], ModelState::StepComplete.code());
        assert_eq!(u64_at(&bytes, LENGTH_AT), 4);
        assert_eq!(
            u32::from_le_bytes(bytes[VERSION_AT..GUID_AT].try_into().unwrap()),
            5
        );
        let (state, body) = open("{g}", 5, 3, &bytes).unwrap();
        assert_eq!((state, body), (ModelState::StepComplete, &[7u8, 8, 9][..]));
        let why = |b: &[u8], guid: &str| open(guid, 5, 3, b).unwrap_err().message;
        assert!(open("{g}", 6, 3, &bytes)
            .unwrap_err()
            .message
            .contains("format version 5, this FMU reads version 6"));
        assert!(why(&bytes, "{other}").contains("GUID differs"));
        assert!(why(&bytes[..10], "{g}").contains("shorter than the 36-byte header"));
        assert!(why(&bytes[..bytes.len() - 1], "{g}").contains("truncated: payload"));
        let mut b = bytes.clone();
        b[0] ^= 1;
        assert!(why(&b, "{g}").contains("bad magic"));
        let mut b = bytes.clone();
        b[VERSION_AT] = 1;
        assert!(why(&b, "{g}").contains("format version 1,"));
        let mut b = bytes.clone();
        *b.last_mut().unwrap() ^= 1;
        assert!(why(&b, "{g}").contains("checksum mismatch"));
        let fatal = seal("{g}", 5, ModelState::Fatal, &[7, 8, 9]);
        assert!(why(&fatal, "{g}").contains("Fatal cannot be saved"));
    }
}

//! The FMU-state functions of FMI 2.0 over any [`Model`]: saving,
//! restoring, freeing and (de)serializing the states an instance owns.
//!
//! # Safety
//! As in [`super::api`]: every `unsafe` function has the contract of the FMI
//! function it implements.

use std::ffi::c_char;

use super::cabi::{put, slice, slice_mut};
use super::component::{guarded, Component, Handle, Saved};
use super::error::FmuError;
use super::machine::Call;
use super::model::Model;
use super::serial;
use super::types::{FmuState, Status, StatusCode};

/// The saved state behind `s`, which must be one this instance made and has
/// not freed.
fn owned<'a, M: Model>(
    comp: &'a Component<M>,
    s: FmuState,
    function: &str,
) -> Result<&'a Saved<M::State>, FmuError> {
    if s.is_null() {
        return Err(FmuError::refused(format!("{function}: FMUstate is NULL")));
    }
    comp.states.get(s).ok_or_else(|| not_owned(function))
}

/// The refusal of an FMU state this instance does not hold.
fn not_owned(function: &str) -> FmuError {
    FmuError::refused(format!(
        "{function}: FMUstate was not made by this instance or was freed \
         (to move a state between instances, serialize it)"
    ))
}

/// Stores `saved` in `*out`: into the state already there, or a new one
/// owned by the instance.
///
/// # Safety
/// `out` is NULL or valid for reading and writing one pointer.
unsafe fn store<M: Model>(
    comp: &mut Component<M>,
    out: *mut FmuState,
    saved: Saved<M::State>,
    function: &str,
) -> Result<(), FmuError> {
    // SAFETY: a non-NULL `out` is readable and writable by contract.
    let slot = unsafe { out.as_mut() }
        .ok_or_else(|| FmuError::refused(format!("{function}: FMUstate pointer is NULL")))?;
    if slot.is_null() {
        *slot = comp.states.insert(saved);
    } else {
        *comp
            .states
            .get_mut(*slot)
            .ok_or_else(|| not_owned(function))? = saved;
    }
    Ok(())
}

/// `fmi2GetFMUstate`: saves the complete state; a non-NULL `*state` is
/// overwritten.
///
/// The caller names the function (`f`): its standard's name.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_fmu_state<M: Model>(
    c: Handle<'_, M>,
    f: &'static str,
    state: *mut FmuState,
) -> StatusCode {
    let body = |comp: &mut Component<M>| {
        let saved = Saved {
            state: comp.state,
            model: comp.model.save(),
        };
        // SAFETY: `state` is NULL or a valid slot by contract.
        unsafe { store(comp, state, saved, f) }?;
        Ok(Status::Ok)
    };
    guarded(c, Call::FmuState, f, format_args!(""), body)
}

/// `fmi2SetFMUstate`: resumes from a saved state, bit for bit.
///
/// The caller names the function (`f`): its standard's name.
pub fn set_fmu_state<M: Model>(c: Handle<'_, M>, f: &'static str, state: FmuState) -> StatusCode {
    let body = |comp: &mut Component<M>| {
        let saved = owned(comp, state, f)?.clone();
        if !saved.state.belongs_to(comp.interface) {
            return Err(FmuError::refused(format!(
                "{f}: the state was saved in {:?}, which an instance of {:?} cannot be in",
                saved.state, comp.interface
            )));
        }
        comp.model.restore(&saved.model).map_err(|e| e.context(f))?;
        comp.state = saved.state;
        Ok(Status::Ok)
    };
    guarded(c, Call::FmuState, f, format_args!(""), body)
}

/// `fmi2FreeFMUstate`: frees `*state` and sets it to NULL; a NULL `*state`
/// is ignored.
///
/// The caller names the function (`f`): its standard's name.
///
/// # Safety
/// See the module documentation.
pub unsafe fn free_fmu_state<M: Model>(
    c: Handle<'_, M>,
    f: &'static str,
    state: *mut FmuState,
) -> StatusCode {
    let body = |comp: &mut Component<M>| {
        // SAFETY: a non-NULL `state` is readable and writable by contract.
        let slot = unsafe { state.as_mut() }
            .ok_or_else(|| FmuError::refused(format!("{f}: FMUstate pointer is NULL")))?;
        if slot.is_null() {
            return Ok(Status::Ok);
        }
        if !comp.states.remove(*slot) {
            return Err(FmuError::refused(format!(
                "{f}: FMUstate was not made by this instance or was freed already"
            )));
        }
        *slot = std::ptr::null_mut();
        Ok(Status::Ok)
    };
    guarded(c, Call::FreeFmuState, f, format_args!(""), body)
}

/// `fmi2SerializedFMUstateSize`.
///
/// The caller names the function (`f`): its standard's name.
///
/// # Safety
/// See the module documentation.
pub unsafe fn serialized_size<M: Model>(
    c: Handle<'_, M>,
    f: &'static str,
    state: FmuState,
    size: *mut usize,
) -> StatusCode {
    let body = |comp: &mut Component<M>| {
        owned(comp, state, f)?;
        // SAFETY: `size` is NULL or writable by contract.
        unsafe { put(size, serial::size(M::SERIALIZED_SIZE), f) }?;
        Ok(Status::Ok)
    };
    guarded(c, Call::SerializeFmuState, f, format_args!(""), body)
}

/// `fmi2SerializeFMUstate`: writes the state into `buffer` of `size` bytes
/// (at least what `fmi2SerializedFMUstateSize` said).
///
/// The caller names the function (`f`): its standard's name.
///
/// # Safety
/// See the module documentation.
pub unsafe fn serialize<M: Model>(
    c: Handle<'_, M>,
    f: &'static str,
    state: FmuState,
    buffer: *mut c_char,
    size: usize,
) -> StatusCode {
    let body = |comp: &mut Component<M>| {
        let saved = owned(comp, state, f)?;
        let need = serial::size(M::SERIALIZED_SIZE);
        if size < need {
            return Err(FmuError::refused(format!(
                "{f}: buffer of {size} bytes is smaller than the {need} needed"
            )));
        }
        let mut model_bytes = Vec::with_capacity(M::SERIALIZED_SIZE);
        M::serialize(&saved.model, &mut model_bytes);
        let bytes = serial::seal(M::GUID, M::SERIAL_VERSION, saved.state, &model_bytes);
        // SAFETY: `buffer` holds `size` writable bytes by contract.
        let out = unsafe { slice_mut(buffer as *mut u8, size, format_args!("{f}: buffer")) }?;
        out[..bytes.len()].copy_from_slice(&bytes);
        Ok(Status::Ok)
    };
    let args = format_args!("size = {size}");
    guarded(c, Call::SerializeFmuState, f, args, body)
}

/// `fmi2DeSerializeFMUstate`: checks and loads a serialized state into
/// `*state` (new, or overwriting a non-NULL one).
///
/// The caller names the function (`f`): its standard's name.
///
/// # Safety
/// See the module documentation.
pub unsafe fn deserialize<M: Model>(
    c: Handle<'_, M>,
    f: &'static str,
    buffer: *const c_char,
    size: usize,
    state: *mut FmuState,
) -> StatusCode {
    let body = |comp: &mut Component<M>| {
        if buffer.is_null() {
            return Err(FmuError::refused(format!("{f}: buffer is NULL")));
        }
        // SAFETY: `buffer` holds `size` readable bytes by contract.
        let bytes = unsafe { slice(buffer as *const u8, size, format_args!("{f}: buffer")) }?;
        // The envelope's refusals name FMI 2.0's function.
        let named = |mut e: FmuError| {
            e.message = e.message.replacen("fmi2DeSerializeFMUstate", f, 1);
            e
        };
        let (machine, model_bytes) =
            serial::open(M::GUID, M::SERIAL_VERSION, M::SERIALIZED_SIZE, bytes).map_err(named)?;
        let model =
            M::deserialize(model_bytes, machine).map_err(|why| named(serial::refused(&why)))?;
        let saved = Saved {
            state: machine,
            model,
        };
        // SAFETY: `state` is NULL or a valid slot by contract.
        unsafe { store(comp, state, saved, f) }?;
        Ok(Status::Ok)
    };
    let args = format_args!("size = {size}");
    guarded(c, Call::SerializeFmuState, f, args, body)
}

//! Views of the C arrays and strings that hosts pass, refusing NULL where a
//! value is needed and lengths that no array can have.

use std::ffi::{c_char, CStr};
use std::fmt::Display;

use super::error::FmuError;

/// Whether a C array of `n` elements at a pointer that `is_null` may be
/// viewed as a slice (`what` names it in a message; it is formatted only
/// then, so `format_args!` costs nothing on success): refuses NULL with `n > 0` and lengths no slice can
/// have. `Ok(false)`: the array is empty.
fn check_array<T>(is_null: bool, n: usize, what: impl Display) -> Result<bool, FmuError> {
    if n == 0 {
        return Ok(false);
    }
    if is_null {
        return Err(FmuError::refused(format!("{what} is NULL with n = {n}")));
    }
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(FmuError::refused(format!("{what}: n = {n} is too large")));
    }
    Ok(true)
}

/// A slice from a C array, refusing NULL with `n > 0`.
///
/// # Safety
/// A non-NULL `p` must point to `n` valid elements that stay unchanged for
/// `'a`.
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: impl Display) -> Result<&'a [T], FmuError> {
    if !check_array::<T>(p.is_null(), n, what)? {
        return Ok(&[]);
    }
    // SAFETY: checked non-NULL and the length fits; the caller guarantees
    // n valid elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// A mutable slice from a C array, refusing NULL with `n > 0`.
///
/// # Safety
/// A non-NULL `p` must point to `n` valid, writable elements that nothing
/// else reaches for `'a`.
pub unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    what: impl Display,
) -> Result<&'a mut [T], FmuError> {
    if !check_array::<T>(p.is_null(), n, what)? {
        return Ok(&mut []);
    }
    // SAFETY: checked non-NULL and the length fits; the caller guarantees
    // n writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A string from C, refusing NULL.
///
/// # Safety
/// A non-NULL `p` must point to a NUL-terminated string.
pub unsafe fn string(p: *const c_char, what: impl Display) -> Result<String, FmuError> {
    if p.is_null() {
        return Err(FmuError::refused(format!("{what} is NULL")));
    }
    // SAFETY: checked non-NULL; NUL-terminated by the caller's contract.
    let s = unsafe { CStr::from_ptr(p) };
    Ok(s.to_string_lossy().into_owned())
}

/// Writes `v` through an out-pointer, refusing NULL.
///
/// # Safety
/// A non-NULL `p` must be valid for writing a `T`.
pub unsafe fn put<T>(p: *mut T, v: T, what: impl Display) -> Result<(), FmuError> {
    // SAFETY: a non-NULL `p` is writable by the caller's contract.
    let r = unsafe { p.as_mut() };
    *r.ok_or_else(|| FmuError::refused(format!("{what}: the output pointer is NULL")))? = v;
    Ok(())
}

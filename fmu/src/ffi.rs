//! The FMI 2.0 co-simulation C interface: all functions the standard
//! requires. Each is a thin shim that checks pointers and lengths, converts
//! C types, runs the safe [`Instance`] method inside `catch_unwind` and
//! turns the result into an `fmi2Status`. No panic crosses this boundary: a
//! panic becomes `fmi2Fatal` (or NULL from `fmi2Instantiate`).

#![allow(non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void, CStr};
use std::fmt;
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::instance::{Call, FmuError, FmuState, Instance, Severity};
use crate::logger::{Category, Logger, LoggerFn};
use crate::serialize;

/// `fmi2Status`.
pub type Fmi2Status = c_int;
/// `fmi2OK`.
pub const FMI2_OK: Fmi2Status = 0;
/// `fmi2Warning`.
pub const FMI2_WARNING: Fmi2Status = 1;
/// `fmi2Discard`.
pub const FMI2_DISCARD: Fmi2Status = 2;
/// `fmi2Error`.
pub const FMI2_ERROR: Fmi2Status = 3;
/// `fmi2Fatal`.
pub const FMI2_FATAL: Fmi2Status = 4;

/// `fmi2Type`.
pub type Fmi2Type = c_int;
/// `fmi2CoSimulation`.
pub const FMI2_COSIMULATION: Fmi2Type = 1;

/// `fmi2StatusKind`.
pub type Fmi2StatusKind = c_int;
const FMI2_DO_STEP_STATUS: Fmi2StatusKind = 0;
const FMI2_LAST_SUCCESSFUL_TIME: Fmi2StatusKind = 2;
const FMI2_TERMINATED: Fmi2StatusKind = 3;

/// `fmi2Boolean` (an `int`: 1 true, 0 false).
pub type Fmi2Boolean = c_int;
/// `fmi2ValueReference`.
pub type Fmi2ValueReference = c_uint;
/// `fmi2Component`.
pub type Fmi2Component = *mut c_void;
/// `fmi2FMUstate`.
pub type Fmi2FmuState = *mut c_void;

/// `fmi2CallbackFunctions`.
#[repr(C)]
pub struct CallbackFunctions {
    /// `logger`.
    pub logger: Option<LoggerFn>,
    /// `allocateMemory` (not used: canNotUseMemoryManagementFunctions).
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    /// `freeMemory` (not used).
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    /// `stepFinished` (not used: no asynchronous steps).
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, Fmi2Status)>,
    /// `componentEnvironment`.
    pub component_environment: *mut c_void,
}

const COMPONENT_MAGIC: u64 = 0x4155_5646_4d55_4331; // "AUVFMUC1"
const STATE_MAGIC: u64 = 0x4155_5646_4d55_5331; // "AUVFMUS1"

/// What an `fmi2Component` points to. `repr(C)` with the magic first, so
/// that the check in [`component`] reads the same offset whatever the
/// pointer turns out to be.
#[repr(C)]
struct Component {
    magic: u64,
    instance: Instance,
    /// FMU states made by this instance and not yet freed; freed with it.
    states: Vec<*mut StateBox>,
}

impl Drop for Component {
    fn drop(&mut self) {
        for s in self.states.drain(..) {
            // SAFETY: every entry came from Box::into_raw in `store_state`
            // and is removed from the list when freed.
            let mut b = unsafe { Box::from_raw(s) };
            b.magic = 0;
        }
    }
}

/// What an `fmi2FMUstate` points to.
#[repr(C)]
struct StateBox {
    magic: u64,
    state: FmuState,
}

fn status_of(e: &FmuError) -> Fmi2Status {
    match e.severity {
        Severity::Error => FMI2_ERROR,
        Severity::Fatal => FMI2_FATAL,
    }
}

/// The instance behind `c`, or None for NULL or a pointer that is not a
/// live instance of this FMU.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` of this
/// library.
unsafe fn component<'a>(c: Fmi2Component) -> Option<&'a mut Component> {
    // SAFETY: by the caller's contract, a non-NULL `c` points to a
    // `Component`; a freed one has its magic cleared.
    let comp = unsafe { (c as *mut Component).as_mut()? };
    (comp.magic == COMPONENT_MAGIC).then_some(comp)
}

/// Runs `f` on the instance behind `c` with the panic guard, logging the
/// call (category logCalls) and any error.
///
/// # Safety
/// As for [`component`].
unsafe fn with_instance(
    c: Fmi2Component,
    args: fmt::Arguments<'_>,
    f: impl FnOnce(&mut Instance) -> Result<Fmi2Status, FmuError>,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { with_component(c, args, |comp| f(&mut comp.instance)) }
}

/// As [`with_instance`], with access to the whole component (for the FMU
/// state functions, which keep the list of the instance's states).
///
/// # Safety
/// As for [`component`].
unsafe fn with_component(
    c: Fmi2Component,
    args: fmt::Arguments<'_>,
    f: impl FnOnce(&mut Component) -> Result<Fmi2Status, FmuError>,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let Some(comp) = (unsafe { component(c) }) else {
        return FMI2_ERROR;
    };
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        let inst = &comp.instance;
        if inst.logger().enabled(Category::Calls) {
            inst.debug(Category::Calls, &args.to_string());
        }
        f(comp)
    }));
    let inst = &mut comp.instance;
    match outcome {
        Ok(Ok(status)) => status,
        Ok(Err(e)) => {
            inst.report(&e);
            status_of(&e)
        }
        Err(_) => {
            let e = FmuError {
                severity: Severity::Fatal,
                message: format!("{args}: internal error (panic); the instance is unusable"),
            };
            inst.report(&e);
            FMI2_FATAL
        }
    }
}

/// Whether a C array of `n` elements at a pointer that `is_null` may be
/// viewed as a slice: refuses NULL with `n > 0` and lengths no slice can
/// have. `Ok(false)`: the array is empty.
fn check_array<T>(is_null: bool, n: usize, what: &str) -> Result<bool, FmuError> {
    if n == 0 {
        return Ok(false);
    }
    if is_null {
        return Err(FmuError::error(format!("{what} is NULL with n = {n}")));
    }
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(FmuError::error(format!("{what}: n = {n} is too large")));
    }
    Ok(true)
}

/// A slice from a C array, refusing NULL with `n > 0`.
///
/// # Safety
/// A non-NULL `p` must point to `n` valid elements.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], FmuError> {
    if !check_array::<T>(p.is_null(), n, what)? {
        return Ok(&[]);
    }
    // SAFETY: checked non-NULL; the caller guarantees n elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// A mutable slice from a C array, refusing NULL with `n > 0`.
///
/// # Safety
/// A non-NULL `p` must point to `n` valid, writable elements.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], FmuError> {
    if !check_array::<T>(p.is_null(), n, what)? {
        return Ok(&mut []);
    }
    // SAFETY: checked non-NULL; the caller guarantees n writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A string from C, refusing NULL.
///
/// # Safety
/// A non-NULL `p` must point to a NUL-terminated string.
unsafe fn string(p: *const c_char, what: &str) -> Result<String, FmuError> {
    if p.is_null() {
        return Err(FmuError::error(format!("{what} is NULL")));
    }
    // SAFETY: checked non-NULL; NUL-terminated by contract.
    Ok(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

fn ok(r: Result<(), FmuError>) -> Result<Fmi2Status, FmuError> {
    r.map(|()| FMI2_OK)
}

// ---------------------------------------------------------------------------
// Common functions
// ---------------------------------------------------------------------------

/// `fmi2GetTypesPlatform`: `"default"`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`; `categories` is NULL or holds
/// `n` pointers to NUL-terminated strings.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const *const c_char,
) -> Fmi2Status {
    // SAFETY: pointer contracts forwarded from the caller.
    unsafe {
        with_instance(
            c,
            format_args!("fmi2SetDebugLogging(loggingOn = {logging_on}, n = {n})"),
            |inst| {
                let ptrs = slice(categories, n, "fmi2SetDebugLogging: categories")?;
                let names = ptrs
                    .iter()
                    .map(|&p| string(p, "fmi2SetDebugLogging: a category"))
                    .collect::<Result<Vec<_>, _>>()?;
                let names: Vec<&str> = names.iter().map(String::as_str).collect();
                ok(inst.set_debug_logging(logging_on != 0, &names))
            },
        )
    }
}

/// `fmi2Instantiate`: returns NULL, with a logged reason where a logger was
/// given, for a wrong GUID, a type other than co-simulation, or a NULL
/// name, GUID or callback structure.
///
/// # Safety
/// Non-NULL strings are NUL-terminated; a non-NULL `functions` points to a
/// valid `fmi2CallbackFunctions` whose logger and environment stay valid
/// until `fmi2FreeInstance`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: *const c_char,
    fmu_type: Fmi2Type,
    guid: *const c_char,
    _resource_location: *const c_char,
    functions: *const CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let made = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: a non-NULL `functions` is valid by contract.
        let cb = unsafe { functions.as_ref() }?;
        // SAFETY: the logger and environment stay valid by contract.
        let logger = unsafe { Logger::new(cb.logger, cb.component_environment, logging_on != 0) };
        // SAFETY: NUL-terminated by contract.
        let name = unsafe { string(instance_name, "fmi2Instantiate: instanceName") };
        let shown = name.clone().unwrap_or_default();
        // SAFETY: NUL-terminated by contract.
        let result = name.and_then(|name| {
            let guid = unsafe { string(guid, "fmi2Instantiate: fmuGUID") }?;
            Instance::new(&name, fmu_type, &guid, logger)
        });
        match result {
            Ok(instance) => Some(Box::into_raw(Box::new(Component {
                magic: COMPONENT_MAGIC,
                instance,
                states: Vec::new(),
            })) as Fmi2Component),
            Err(e) => {
                // SAFETY: as above.
                let logger = unsafe { Logger::new(cb.logger, cb.component_environment, false) };
                logger.error(&shown, e.severity, &e.message);
                None
            }
        }
    }));
    made.ok().flatten().unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`. NULL is ignored.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate` and not yet freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: by contract.
        if let Some(comp) = unsafe { component(c) } {
            comp.magic = 0;
            // SAFETY: `c` came from Box::into_raw in fmi2Instantiate.
            drop(unsafe { Box::from_raw(c as *mut Component) });
        }
    }));
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    tolerance_defined: Fmi2Boolean,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi2Boolean,
    stop_time: f64,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(
            c,
            format_args!(
                "fmi2SetupExperiment(toleranceDefined = {tolerance_defined}, tolerance = {tolerance}, \
                 startTime = {start_time}, stopTimeDefined = {stop_time_defined}, stopTime = {stop_time})"
            ),
            |inst| {
                ok(inst.setup_experiment(
                    start_time,
                    (stop_time_defined != 0).then_some(stop_time),
                ))
            },
        )
    }
}

macro_rules! simple_call {
    ($(#[$doc:meta])* $name:ident, $method:ident) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` is NULL or from `fmi2Instantiate`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: Fmi2Component) -> Fmi2Status {
            // SAFETY: by contract.
            unsafe {
                with_instance(c, format_args!("{}()", stringify!($name)), |inst| {
                    ok(inst.$method())
                })
            }
        }
    };
}

simple_call!(
    /// `fmi2EnterInitializationMode`.
    fmi2EnterInitializationMode,
    enter_initialization_mode
);
simple_call!(
    /// `fmi2ExitInitializationMode`.
    fmi2ExitInitializationMode,
    exit_initialization_mode
);
simple_call!(
    /// `fmi2Terminate`.
    fmi2Terminate,
    terminate
);
simple_call!(
    /// `fmi2Reset`.
    fmi2Reset,
    reset
);

// ---------------------------------------------------------------------------
// Getting and setting values
// ---------------------------------------------------------------------------

/// `fmi2GetReal`.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`; `vr` and `value` are NULL or hold
/// `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut f64,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(c, format_args!("fmi2GetReal(nvr = {nvr})"), |inst| {
            let vrs = slice(vr, nvr, "fmi2GetReal: vr")?;
            let out = slice_mut(value, nvr, "fmi2GetReal: value")?;
            ok(inst.get_real(vrs, out))
        })
    }
}

/// `fmi2GetInteger` (the enumerations).
///
/// # Safety
/// As for [`fmi2GetReal`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut c_int,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(c, format_args!("fmi2GetInteger(nvr = {nvr})"), |inst| {
            let vrs = slice(vr, nvr, "fmi2GetInteger: vr")?;
            let out = slice_mut(value, nvr, "fmi2GetInteger: value")?;
            ok(inst.get_integer(vrs, out))
        })
    }
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// As for [`fmi2GetReal`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(c, format_args!("fmi2GetBoolean(nvr = {nvr})"), |inst| {
            let vrs = slice(vr, nvr, "fmi2GetBoolean: vr")?;
            let out = slice_mut(value, nvr, "fmi2GetBoolean: value")?;
            let mut b = vec![false; nvr];
            inst.get_boolean(vrs, &mut b)?;
            for (o, v) in out.iter_mut().zip(b) {
                *o = Fmi2Boolean::from(v);
            }
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2GetString`: the model has no String variable.
///
/// # Safety
/// As for [`fmi2GetReal`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut *const c_char,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(c, format_args!("fmi2GetString(nvr = {nvr})"), |inst| {
            let vrs = slice(vr, nvr, "fmi2GetString: vr")?;
            slice_mut(value, nvr, "fmi2GetString: value")?;
            ok(inst.get_string(vrs))
        })
    }
}

/// `fmi2SetReal`.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`; `vr` and `value` are NULL or hold
/// `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const f64,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(c, format_args!("fmi2SetReal(nvr = {nvr})"), |inst| {
            let vrs = slice(vr, nvr, "fmi2SetReal: vr")?;
            let vals = slice(value, nvr, "fmi2SetReal: value")?;
            ok(inst.set_real(vrs, vals))
        })
    }
}

/// `fmi2SetInteger` (the enumerations).
///
/// # Safety
/// As for [`fmi2SetReal`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const c_int,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(c, format_args!("fmi2SetInteger(nvr = {nvr})"), |inst| {
            let vrs = slice(vr, nvr, "fmi2SetInteger: vr")?;
            let vals = slice(value, nvr, "fmi2SetInteger: value")?;
            ok(inst.set_integer(vrs, vals))
        })
    }
}

/// `fmi2SetBoolean`: values other than fmi2True (1) and fmi2False (0) are
/// refused.
///
/// # Safety
/// As for [`fmi2SetReal`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(c, format_args!("fmi2SetBoolean(nvr = {nvr})"), |inst| {
            let vrs = slice(vr, nvr, "fmi2SetBoolean: vr")?;
            let vals = slice(value, nvr, "fmi2SetBoolean: value")?;
            let mut b = Vec::with_capacity(nvr);
            for (&v, &x) in vrs.iter().zip(vals) {
                match x {
                    0 | 1 => b.push(x == 1),
                    _ => {
                        return Err(FmuError::error(format!(
                            "fmi2SetBoolean: value {x} for value reference {v} is neither fmi2True (1) nor fmi2False (0)"
                        )))
                    }
                }
            }
            ok(inst.set_boolean(vrs, &b))
        })
    }
}

/// `fmi2SetString`: the model has no String variable.
///
/// # Safety
/// As for [`fmi2SetReal`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const *const c_char,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(c, format_args!("fmi2SetString(nvr = {nvr})"), |inst| {
            let vrs = slice(vr, nvr, "fmi2SetString: vr")?;
            slice(value, nvr, "fmi2SetString: value")?;
            ok(inst.set_string(vrs))
        })
    }
}

// ---------------------------------------------------------------------------
// FMU state
// ---------------------------------------------------------------------------

/// The saved state behind `s`, which must be one this instance made and
/// has not freed: any other pointer is refused without being read, so a
/// stale or foreign pointer cannot be dereferenced.
fn owned_state<'a>(
    comp: &'a mut Component,
    s: Fmi2FmuState,
    what: &str,
) -> Result<&'a mut StateBox, FmuError> {
    if s.is_null() {
        return Err(FmuError::error(format!("{what}: FMUstate is NULL")));
    }
    if !comp.states.iter().any(|&p| p as Fmi2FmuState == s) {
        return Err(FmuError::error(format!(
            "{what}: FMUstate was not made by this instance or was freed \
             (to move a state between instances, serialize it)"
        )));
    }
    // SAFETY: `s` is in this instance's list of live states, each from
    // Box::into_raw and removed when freed.
    let b = unsafe { &mut *(s as *mut StateBox) };
    debug_assert_eq!(b.magic, STATE_MAGIC);
    Ok(b)
}

/// Stores `state` in `*out`, reusing a state already there; a new state
/// is recorded as owned by `comp`.
///
/// # Safety
/// `out` is NULL or writable; `*out` is NULL or a live state of this FMU.
unsafe fn store_state(
    comp: &mut Component,
    out: *mut Fmi2FmuState,
    state: FmuState,
    what: &str,
) -> Result<(), FmuError> {
    if out.is_null() {
        return Err(FmuError::error(format!("{what}: FMUstate pointer is NULL")));
    }
    // SAFETY: checked non-NULL and writable by contract.
    let current = unsafe { *out };
    if current.is_null() {
        let b = Box::into_raw(Box::new(StateBox {
            magic: STATE_MAGIC,
            state,
        }));
        comp.states.push(b);
        // SAFETY: as above.
        unsafe { *out = b as Fmi2FmuState };
    } else {
        owned_state(comp, current, what)?.state = state;
    }
    Ok(())
}

/// `fmi2GetFMUstate`: saves the complete state; a non-NULL `*state` is
/// overwritten.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`; `state` is NULL or writable, and
/// `*state` NULL or a live state of this FMU.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_component(c, format_args!("fmi2GetFMUstate()"), |comp| {
            let saved = comp.instance.get_fmu_state()?;
            store_state(comp, state, saved, "fmi2GetFMUstate")?;
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2SetFMUstate`: restores a saved state, bit for bit.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`; `state` is NULL or a live state of
/// this FMU.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_component(c, format_args!("fmi2SetFMUstate()"), |comp| {
            comp.instance.check(Call::FmuState)?;
            let saved = owned_state(comp, state, "fmi2SetFMUstate")?.state.clone();
            ok(comp.instance.set_fmu_state(&saved))
        })
    }
}

/// `fmi2FreeFMUstate`: frees `*state` and sets it to NULL; a NULL `*state`
/// is ignored.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`; `state` is NULL or writable, and
/// `*state` NULL or a live state of this FMU.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: Fmi2Component,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_component(c, format_args!("fmi2FreeFMUstate()"), |comp| {
            // Allowed in every state, so that no saved state leaks.
            if state.is_null() {
                return Err(FmuError::error(
                    "fmi2FreeFMUstate: FMUstate pointer is NULL",
                ));
            }
            let s = *state;
            if s.is_null() {
                return Ok(FMI2_OK);
            }
            let Some(i) = comp.states.iter().position(|&p| p as Fmi2FmuState == s) else {
                return Err(FmuError::error(
                    "fmi2FreeFMUstate: FMUstate was not made by this instance or was freed already",
                ));
            };
            let b = comp.states.swap_remove(i);
            let mut b = Box::from_raw(b);
            b.magic = 0;
            drop(b);
            *state = std::ptr::null_mut();
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`; `state` NULL or a live state of
/// this FMU; `size` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_component(c, format_args!("fmi2SerializedFMUstateSize()"), |comp| {
            comp.instance.check(Call::FmuState)?;
            owned_state(comp, state, "fmi2SerializedFMUstateSize")?;
            let size = size.as_mut().ok_or_else(|| {
                FmuError::error("fmi2SerializedFMUstateSize: size pointer is NULL")
            })?;
            *size = serialize::SIZE;
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2SerializeFMUstate`: writes the state into `buffer` of `size` bytes
/// (at least [`serialize::SIZE`]).
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`; `state` NULL or a live state of
/// this FMU; `buffer` NULL or `size` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: Fmi2FmuState,
    buffer: *mut c_char,
    size: usize,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_component(
            c,
            format_args!("fmi2SerializeFMUstate(size = {size})"),
            |comp| {
                comp.instance.check(Call::FmuState)?;
                let b = owned_state(comp, state, "fmi2SerializeFMUstate")?;
                if size < serialize::SIZE {
                    return Err(FmuError::error(format!(
                    "fmi2SerializeFMUstate: buffer of {size} bytes is smaller than the {} needed",
                    serialize::SIZE
                )));
                }
                let out = slice_mut(buffer as *mut u8, size, "fmi2SerializeFMUstate: buffer")?;
                let bytes = serialize::serialize(&b.state);
                out[..bytes.len()].copy_from_slice(&bytes);
                Ok(FMI2_OK)
            },
        )
    }
}

/// `fmi2DeSerializeFMUstate`: checks and loads a serialized state into
/// `*state` (new, or overwriting a non-NULL one).
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`; `buffer` NULL or `size` readable
/// bytes; `state` NULL or writable, `*state` NULL or a live state.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    buffer: *const c_char,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_component(
            c,
            format_args!("fmi2DeSerializeFMUstate(size = {size})"),
            |comp| {
                comp.instance.check(Call::FmuState)?;
                if buffer.is_null() {
                    return Err(FmuError::error("fmi2DeSerializeFMUstate: buffer is NULL"));
                }
                let bytes = slice(buffer as *const u8, size, "fmi2DeSerializeFMUstate: buffer")?;
                let loaded = serialize::deserialize(bytes)?;
                store_state(comp, state, loaded, "fmi2DeSerializeFMUstate")?;
                Ok(FMI2_OK)
            },
        )
    }
}

/// `fmi2GetDirectionalDerivative`: not provided
/// (`providesDirectionalDerivative = false`); returns `fmi2Error`.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    _v_unknown: *const Fmi2ValueReference,
    n_unknown: usize,
    _v_known: *const Fmi2ValueReference,
    n_known: usize,
    _dv_known: *const f64,
    _dv_unknown: *mut f64,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(
            c,
            format_args!(
                "fmi2GetDirectionalDerivative(nUnknown = {n_unknown}, nKnown = {n_known})"
            ),
            |inst| {
                inst.check(Call::DirectionalDerivative)?;
                Err(FmuError::error(
                    "fmi2GetDirectionalDerivative: not provided by this FMU (providesDirectionalDerivative = false)",
                ))
            },
        )
    }
}

// ---------------------------------------------------------------------------
// Co-simulation
// ---------------------------------------------------------------------------

/// `fmi2SetRealInputDerivatives`: inputs are not interpolated
/// (`canInterpolateInputs = false`); returns `fmi2Error`.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    nvr: usize,
    _order: *const c_int,
    _value: *const f64,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(
            c,
            format_args!("fmi2SetRealInputDerivatives(nvr = {nvr})"),
            |inst| {
                inst.check(Call::SetInputDerivatives)?;
                Err(FmuError::error(
                "fmi2SetRealInputDerivatives: this FMU does not interpolate inputs (canInterpolateInputs = false)",
            ))
            },
        )
    }
}

/// `fmi2GetRealOutputDerivatives`: not provided
/// (`maxOutputDerivativeOrder = 0`); returns `fmi2Error`.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    nvr: usize,
    _order: *const c_int,
    _value: *mut f64,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(
            c,
            format_args!("fmi2GetRealOutputDerivatives(nvr = {nvr})"),
            |inst| {
                inst.check(Call::GetOutputDerivatives)?;
                Err(FmuError::error(
                "fmi2GetRealOutputDerivatives: output derivatives are not provided (maxOutputDerivativeOrder = 0)",
            ))
            },
        )
    }
}

/// `fmi2DoStep`.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    current_communication_point: f64,
    communication_step_size: f64,
    no_set_fmu_state_prior: Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(
            c,
            format_args!(
                "fmi2DoStep(currentCommunicationPoint = {current_communication_point}, \
                 communicationStepSize = {communication_step_size}, \
                 noSetFMUStatePriorToCurrentPoint = {no_set_fmu_state_prior})"
            ),
            |inst| {
                let warned = inst.do_step(current_communication_point, communication_step_size)?;
                Ok(if warned { FMI2_WARNING } else { FMI2_OK })
            },
        )
    }
}

/// `fmi2CancelStep`: steps are never asynchronous, so there is nothing to
/// cancel; returns `fmi2Error`.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(c, format_args!("fmi2CancelStep()"), |inst| {
            inst.check(Call::CancelStep)?;
            Ok(FMI2_OK)
        })
    }
}

/// Writes through a status out-pointer, refusing NULL.
///
/// # Safety
/// `p` is NULL or writable.
unsafe fn put<T>(p: *mut T, v: T, what: &str) -> Result<(), FmuError> {
    // SAFETY: by contract.
    let r =
        unsafe { p.as_mut() }.ok_or_else(|| FmuError::error(format!("{what}: value is NULL")))?;
    *r = v;
    Ok(())
}

fn discard(inst: &Instance, what: &str, kind: Fmi2StatusKind) -> Result<Fmi2Status, FmuError> {
    inst.logger().discard(
        inst.name(),
        &format!("{what}: status kind {kind} is not available from this FMU"),
    );
    Ok(FMI2_DISCARD)
}

/// `fmi2GetStatus`: `fmi2DoStepStatus` is always `fmi2OK` (steps complete
/// synchronously); other kinds return `fmi2Discard`.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`; `value` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Status,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(c, format_args!("fmi2GetStatus(s = {kind})"), |inst| {
            inst.check(Call::GetStatus)?;
            if kind == FMI2_DO_STEP_STATUS {
                put(value, FMI2_OK, "fmi2GetStatus")?;
                Ok(FMI2_OK)
            } else {
                discard(inst, "fmi2GetStatus", kind)
            }
        })
    }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` gives the time reached.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`; `value` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut f64,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(c, format_args!("fmi2GetRealStatus(s = {kind})"), |inst| {
            inst.check(Call::GetStatus)?;
            if kind == FMI2_LAST_SUCCESSFUL_TIME {
                put(value, inst.last_successful_time(), "fmi2GetRealStatus")?;
                Ok(FMI2_OK)
            } else {
                discard(inst, "fmi2GetRealStatus", kind)
            }
        })
    }
}

/// `fmi2GetIntegerStatus`: no integer status is defined; `fmi2Discard`.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    _value: *mut c_int,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(
            c,
            format_args!("fmi2GetIntegerStatus(s = {kind})"),
            |inst| {
                inst.check(Call::GetStatus)?;
                discard(inst, "fmi2GetIntegerStatus", kind)
            },
        )
    }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is always false (the FMU never
/// asks to end the simulation).
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`; `value` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(
            c,
            format_args!("fmi2GetBooleanStatus(s = {kind})"),
            |inst| {
                inst.check(Call::GetStatus)?;
                if kind == FMI2_TERMINATED {
                    put(value, 0, "fmi2GetBooleanStatus")?;
                    Ok(FMI2_OK)
                } else {
                    discard(inst, "fmi2GetBooleanStatus", kind)
                }
            },
        )
    }
}

/// `fmi2GetStringStatus`: no pending step, so nothing to describe;
/// `fmi2Discard`.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    _value: *mut *const c_char,
) -> Fmi2Status {
    // SAFETY: by contract.
    unsafe {
        with_instance(c, format_args!("fmi2GetStringStatus(s = {kind})"), |inst| {
            inst.check(Call::GetStatus)?;
            discard(inst, "fmi2GetStringStatus", kind)
        })
    }
}

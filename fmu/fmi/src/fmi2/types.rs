//! The C types and constants of the FMI 2.0 headers (`fmi2TypesPlatform.h`,
//! `fmi2FunctionTypes.h`) that the exported functions take and return.

use std::ffi::{c_int, c_void};

use crate::base::types::{FmuState, Instance, StatusCode, Text, ValueReference};
pub use crate::base::types::{LoggerFn, Status};

/// `fmi2Status` as C passes it.
pub type Fmi2Status = StatusCode;

/// `fmi2Type`.
pub type Fmi2Type = c_int;
/// `fmi2ModelExchange`.
pub const FMI2_MODEL_EXCHANGE: Fmi2Type = 0;
/// `fmi2CoSimulation`.
pub const FMI2_COSIMULATION: Fmi2Type = 1;

/// `fmi2StatusKind`.
pub type Fmi2StatusKind = c_int;
/// `fmi2DoStepStatus`.
pub const FMI2_DO_STEP_STATUS: Fmi2StatusKind = 0;
/// `fmi2PendingStatus`.
pub const FMI2_PENDING_STATUS: Fmi2StatusKind = 1;
/// `fmi2LastSuccessfulTime`.
pub const FMI2_LAST_SUCCESSFUL_TIME: Fmi2StatusKind = 2;
/// `fmi2Terminated`.
pub const FMI2_TERMINATED: Fmi2StatusKind = 3;

/// `fmi2Boolean` (an `int`: 1 true, 0 false).
pub type Fmi2Boolean = c_int;
/// `fmi2True`.
pub const FMI2_TRUE: Fmi2Boolean = 1;
/// `fmi2False`.
pub const FMI2_FALSE: Fmi2Boolean = 0;
/// `fmi2ValueReference`.
pub type Fmi2ValueReference = ValueReference;
/// `fmi2Component`.
pub type Fmi2Component = Instance;
/// `fmi2FMUstate`.
pub type Fmi2FmuState = FmuState;
/// `fmi2String`.
pub type Fmi2String = Text;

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

impl CallbackFunctions {
    /// No callbacks at all (the FMU tolerates it: no logger, no memory
    /// functions), as a C host without a logger passes them.
    pub const NONE: Self = Self {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: core::ptr::null_mut(),
    };
}

/// `fmi2EventInfo`.
#[repr(C)]
pub struct EventInfoC {
    /// `newDiscreteStatesNeeded`.
    pub new_discrete_states_needed: Fmi2Boolean,
    /// `terminateSimulation`.
    pub terminate_simulation: Fmi2Boolean,
    /// `nominalsOfContinuousStatesChanged`.
    pub nominals_changed: Fmi2Boolean,
    /// `valuesOfContinuousStatesChanged`.
    pub values_changed: Fmi2Boolean,
    /// `nextEventTimeDefined`.
    pub next_event_time_defined: Fmi2Boolean,
    /// `nextEventTime`.
    pub next_event_time: f64,
}

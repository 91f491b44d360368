//! The exported C symbols of FMI 3.0, every function of its
//! `fmi3Functions.h`, written once for any [`Model`](crate::fmi2::Model)
//! by [`fmi3_exports!`](crate::fmi3_exports): each binds one generic
//! function of [`super::api`] or of the FMI 2.0 layer (those that differ
//! only in their name take FMI 3.0's) to the model. No logic lives here.
//!
//! An FMU crate invokes the macro once, in a module of its own, with a
//! `crate::`-rooted path to its model; the symbols are named `fmi3*`, so
//! one library can export them beside FMI 2.0's `fmi2*`:
//!
//! ```ignore
//! pub mod exports3 {
//!     fmi_layer::fmi3_exports!(crate::model::MyModel);
//! }
//! ```
//!
//! Refused with `fmi3Error` and a logged message, as the standard requires
//! of what the capability flags leave out: the clocks and their intervals
//! and shifts, `fmi3EvaluateDiscreteStates`, configuration mode,
//! `fmi3EnterStepMode` (no event mode in co-simulation),
//! `fmi3ActivateModelPartition`, directional and adjoint derivatives,
//! output derivatives and the per-element dependencies;
//! `fmi3InstantiateScheduledExecution` returns NULL with a logged message,
//! and so does `fmi3InstantiateCoSimulation` with `eventModeUsed`. The
//! getters and setters of the types no variable has (`Float32`, `Int8`,
//! `UInt8`, `Int16`, `UInt16`, `UInt32`, `Int64`, `UInt64`, `Binary`) do
//! nothing for no value reference and refuse any.
//!
//! # Safety
//! Every function has the contract the FMI 3.0 standard gives it: the
//! instance is NULL or one from `fmi3Instantiate*` of this library that has
//! not been freed and is not used by another thread during the call, and
//! every other pointer is NULL or valid for what the standard passes
//! through it. That is the whole contract of what each body calls (one
//! generic function, and
//! [`Handle::from_raw`](crate::fmi2::component::Handle::from_raw) for the
//! instance), so the functions are written by one macro, which states the
//! argument once.

/// Writes the 75 exported `fmi3*` functions of `fmi3Functions.h` for the
/// model `$model` (a `crate::`-rooted path), at the place of the invocation
/// (module documentation of `fmi_layer::fmi3::exports`).
#[macro_export]
macro_rules! fmi3_exports {
    ($model:ty) => {
        use std::ffi::{c_char, c_int};

        use $crate::fmi2::api as api2;
        use $crate::fmi2::component::Handle;
        use $crate::fmi2::me_api::{self, Array};
        use $crate::fmi2::state_api;
        use $crate::fmi2::variable::Integer;
        use $crate::fmi2::{Call, Interface};
        use $crate::fmi3::api::{self, Count, DiscreteResults, StepResults};
        use $crate::fmi3::types::*;
        use $crate::fmi3::variable::Bool;

        /// The model the functions are bound to.
        type M = $model;

        /// The value references a getter or setter takes,
        /// `const fmi3ValueReference valueReferences[]`.
        type Vrs = *const Fmi3ValueReference;

        /// The instance the functions take.
        type I = Fmi3Instance;

        /// `fmi3GetVersion`: `"3.0"`.
        #[unsafe(no_mangle)]
        pub extern "C" fn fmi3GetVersion() -> *const c_char {
            c"3.0".as_ptr()
        }

        $crate::__fmi2_export! { standard = "3.0", module = "fmi_layer::fmi3::exports";
            /// `fmi3SetDebugLogging`.
            fn fmi3SetDebugLogging(
                c: I,
                logging_on: Fmi3Boolean,
                n: usize,
                categories: *const Fmi3String,
            ) -> Fmi3Status {
                let f = "fmi3SetDebugLogging";
                let on = c_int::from(logging_on);
                api2::set_debug_logging_as::<M>(Handle::from_raw(c), f, on, n, categories)
            }

            /// `fmi3InstantiateModelExchange`.
            fn fmi3InstantiateModelExchange(
                instance_name: Fmi3String,
                token: Fmi3String,
                _resource_path: Fmi3String,
                _visible: Fmi3Boolean,
                logging_on: Fmi3Boolean,
                env: Fmi3InstanceEnvironment,
                log: Option<LogMessageFn>,
            ) -> I {
                let f = "fmi3InstantiateModelExchange";
                let i = Ok(Interface::ModelExchange);
                api::instantiate::<M>(f, instance_name, token, logging_on, env, log, i)
            }

            /// `fmi3InstantiateCoSimulation`: NULL with a logged message for
            /// `eventModeUsed` (hasEventMode = false); an early return
            /// allowed is not taken, and no intermediate update is made.
            fn fmi3InstantiateCoSimulation(
                instance_name: Fmi3String,
                token: Fmi3String,
                _resource_path: Fmi3String,
                _visible: Fmi3Boolean,
                logging_on: Fmi3Boolean,
                event_mode_used: Fmi3Boolean,
                _early_return_allowed: Fmi3Boolean,
                _required_intermediate_variables: Vrs,
                n_required_intermediate_variables: usize,
                env: Fmi3InstanceEnvironment,
                log: Option<LogMessageFn>,
                _intermediate_update: Option<IntermediateUpdateFn>,
            ) -> I {
                let f = "fmi3InstantiateCoSimulation";
                let i = if event_mode_used != FMI3_FALSE {
                    Err("eventModeUsed = true, but this FMU has no event mode in co-simulation \
                         (hasEventMode = false)")
                } else if n_required_intermediate_variables != 0 {
                    Err("requiredIntermediateVariables names variables, but this FMU has no \
                         intermediate update (providesIntermediateUpdate = false: no variable \
                         can be set or got during a step)")
                } else {
                    Ok(Interface::CoSimulation)
                };
                api::instantiate::<M>(f, instance_name, token, logging_on, env, log, i)
            }

            /// `fmi3InstantiateScheduledExecution`: NULL with a logged
            /// message (the model description declares no scheduled
            /// execution).
            fn fmi3InstantiateScheduledExecution(
                instance_name: Fmi3String,
                token: Fmi3String,
                _resource_path: Fmi3String,
                _visible: Fmi3Boolean,
                logging_on: Fmi3Boolean,
                env: Fmi3InstanceEnvironment,
                log: Option<LogMessageFn>,
                _clock_update: Option<ClockUpdateFn>,
                _lock_preemption: Option<PreemptionFn>,
                _unlock_preemption: Option<PreemptionFn>,
            ) -> I {
                let f = "fmi3InstantiateScheduledExecution";
                let i = Err("this FMU provides co-simulation and model exchange, not scheduled execution");
                api::instantiate::<M>(f, instance_name, token, logging_on, env, log, i)
            }

            /// `fmi3FreeInstance`.
            fn fmi3FreeInstance(c: I) {
                api2::free_instance::<M>(c)
            }

            /// `fmi3EnterInitializationMode`.
            fn fmi3EnterInitializationMode(
                c: I,
                tolerance_defined: Fmi3Boolean,
                tolerance: f64,
                start_time: f64,
                stop_time_defined: Fmi3Boolean,
                stop_time: f64,
            ) -> Fmi3Status {
                api::enter_initialization_mode::<M>(
                    Handle::from_raw(c),
                    tolerance_defined,
                    tolerance,
                    start_time,
                    stop_time_defined,
                    stop_time,
                )
            }

            /// `fmi3ExitInitializationMode`.
            fn fmi3ExitInitializationMode(c: I) -> Fmi3Status {
                let f = "fmi3ExitInitializationMode";
                api2::plain_call_as::<M>(Handle::from_raw(c), Call::ExitInitializationMode, f)
            }

            /// `fmi3EnterEventMode` (model exchange).
            fn fmi3EnterEventMode(c: I) -> Fmi3Status {
                api::enter_event_mode::<M>(Handle::from_raw(c))
            }

            /// `fmi3Terminate`.
            fn fmi3Terminate(c: I) -> Fmi3Status {
                api2::plain_call_as::<M>(Handle::from_raw(c), Call::Terminate, "fmi3Terminate")
            }

            /// `fmi3Reset`.
            fn fmi3Reset(c: I) -> Fmi3Status {
                api2::plain_call_as::<M>(Handle::from_raw(c), Call::Reset, "fmi3Reset")
            }

            /// `fmi3GetFloat32`: no Float32 variables.
            fn fmi3GetFloat32(c: I, vr: Vrs, nvr: usize, _v: *mut f32, n: usize) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3GetFloat32", "Float32", false, vr, nvr, n)
            }

            /// `fmi3GetFloat64`.
            fn fmi3GetFloat64(c: I, vr: Vrs, nvr: usize, v: *mut f64, n: usize) -> Fmi3Status {
                let (f, time) = ("fmi3GetFloat64", <M as $crate::fmi2::Model>::TIME_VALUE_REFERENCE);
                api2::get_n::<M, f64>(Handle::from_raw(c), f, vr, nvr, v, n, time)
            }

            /// `fmi3GetInt8`: no Int8 variables.
            fn fmi3GetInt8(c: I, vr: Vrs, nvr: usize, _v: *mut i8, n: usize) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3GetInt8", "Int8", false, vr, nvr, n)
            }

            /// `fmi3GetUInt8`: no UInt8 variables.
            fn fmi3GetUInt8(c: I, vr: Vrs, nvr: usize, _v: *mut u8, n: usize) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3GetUInt8", "UInt8", false, vr, nvr, n)
            }

            /// `fmi3GetInt16`: no Int16 variables.
            fn fmi3GetInt16(c: I, vr: Vrs, nvr: usize, _v: *mut i16, n: usize) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3GetInt16", "Int16", false, vr, nvr, n)
            }

            /// `fmi3GetUInt16`: no UInt16 variables.
            fn fmi3GetUInt16(c: I, vr: Vrs, nvr: usize, _v: *mut u16, n: usize) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3GetUInt16", "UInt16", false, vr, nvr, n)
            }

            /// `fmi3GetInt32`.
            fn fmi3GetInt32(c: I, vr: Vrs, nvr: usize, v: *mut i32, n: usize) -> Fmi3Status {
                let v = v.cast::<Integer>();
                api2::get_n::<M, Integer>(Handle::from_raw(c), "fmi3GetInt32", vr, nvr, v, n, None)
            }

            /// `fmi3GetUInt32`: no UInt32 variables.
            fn fmi3GetUInt32(c: I, vr: Vrs, nvr: usize, _v: *mut u32, n: usize) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3GetUInt32", "UInt32", false, vr, nvr, n)
            }

            /// `fmi3GetInt64`: no Int64 variables.
            fn fmi3GetInt64(c: I, vr: Vrs, nvr: usize, _v: *mut i64, n: usize) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3GetInt64", "Int64", false, vr, nvr, n)
            }

            /// `fmi3GetUInt64`: no UInt64 variables.
            fn fmi3GetUInt64(c: I, vr: Vrs, nvr: usize, _v: *mut u64, n: usize) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3GetUInt64", "UInt64", false, vr, nvr, n)
            }

            /// `fmi3GetBoolean`.
            fn fmi3GetBoolean(c: I, vr: Vrs, nvr: usize, v: *mut Fmi3Boolean, n: usize) -> Fmi3Status {
                let v = v.cast::<Bool>();
                api2::get_n::<M, Bool>(Handle::from_raw(c), "fmi3GetBoolean", vr, nvr, v, n, None)
            }

            /// `fmi3GetString`: the strings stay valid until the next
            /// `fmi3GetString` on the instance, or until it is freed.
            fn fmi3GetString(c: I, vr: Vrs, nvr: usize, v: *mut Fmi3String, n: usize) -> Fmi3Status {
                api2::get_string_n::<M>(Handle::from_raw(c), "fmi3GetString", vr, nvr, v, n)
            }

            /// `fmi3GetBinary`: no Binary variables.
            fn fmi3GetBinary(
                c: I,
                vr: Vrs,
                nvr: usize,
                _sizes: *mut usize,
                _v: *mut Fmi3Binary,
                n: usize,
            ) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3GetBinary", "Binary", false, vr, nvr, n)
            }

            /// `fmi3GetClock`: no clocks.
            fn fmi3GetClock(c: I, _vr: Vrs, _nvr: usize, _v: *mut Fmi3Clock) -> Fmi3Status {
                api::refused::<M>(Handle::from_raw(c), "fmi3GetClock", NO_CLOCKS)
            }

            /// `fmi3SetFloat32`: no Float32 variables.
            fn fmi3SetFloat32(c: I, vr: Vrs, nvr: usize, _v: *const f32, n: usize) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3SetFloat32", "Float32", true, vr, nvr, n)
            }

            /// `fmi3SetFloat64`.
            fn fmi3SetFloat64(c: I, vr: Vrs, nvr: usize, v: *const f64, n: usize) -> Fmi3Status {
                api2::set_n::<M, f64>(Handle::from_raw(c), "fmi3SetFloat64", vr, nvr, v, n)
            }

            /// `fmi3SetInt8`: no Int8 variables.
            fn fmi3SetInt8(c: I, vr: Vrs, nvr: usize, _v: *const i8, n: usize) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3SetInt8", "Int8", true, vr, nvr, n)
            }

            /// `fmi3SetUInt8`: no UInt8 variables.
            fn fmi3SetUInt8(c: I, vr: Vrs, nvr: usize, _v: *const u8, n: usize) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3SetUInt8", "UInt8", true, vr, nvr, n)
            }

            /// `fmi3SetInt16`: no Int16 variables.
            fn fmi3SetInt16(c: I, vr: Vrs, nvr: usize, _v: *const i16, n: usize) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3SetInt16", "Int16", true, vr, nvr, n)
            }

            /// `fmi3SetUInt16`: no UInt16 variables.
            fn fmi3SetUInt16(c: I, vr: Vrs, nvr: usize, _v: *const u16, n: usize) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3SetUInt16", "UInt16", true, vr, nvr, n)
            }

            /// `fmi3SetInt32`.
            fn fmi3SetInt32(c: I, vr: Vrs, nvr: usize, v: *const i32, n: usize) -> Fmi3Status {
                let v = v.cast::<Integer>();
                api2::set_n::<M, Integer>(Handle::from_raw(c), "fmi3SetInt32", vr, nvr, v, n)
            }

            /// `fmi3SetUInt32`: no UInt32 variables.
            fn fmi3SetUInt32(c: I, vr: Vrs, nvr: usize, _v: *const u32, n: usize) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3SetUInt32", "UInt32", true, vr, nvr, n)
            }

            /// `fmi3SetInt64`: no Int64 variables.
            fn fmi3SetInt64(c: I, vr: Vrs, nvr: usize, _v: *const i64, n: usize) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3SetInt64", "Int64", true, vr, nvr, n)
            }

            /// `fmi3SetUInt64`: no UInt64 variables.
            fn fmi3SetUInt64(c: I, vr: Vrs, nvr: usize, _v: *const u64, n: usize) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3SetUInt64", "UInt64", true, vr, nvr, n)
            }

            /// `fmi3SetBoolean`: a byte other than 0 and 1 is refused.
            fn fmi3SetBoolean(c: I, vr: Vrs, nvr: usize, v: *const Fmi3Boolean, n: usize) -> Fmi3Status {
                let v = v.cast::<Bool>();
                api2::set_n::<M, Bool>(Handle::from_raw(c), "fmi3SetBoolean", vr, nvr, v, n)
            }

            /// `fmi3SetString`.
            fn fmi3SetString(c: I, vr: Vrs, nvr: usize, v: *const Fmi3String, n: usize) -> Fmi3Status {
                api2::set_string_n::<M>(Handle::from_raw(c), "fmi3SetString", vr, nvr, v, n)
            }

            /// `fmi3SetBinary`: no Binary variables.
            fn fmi3SetBinary(
                c: I,
                vr: Vrs,
                nvr: usize,
                _sizes: *const usize,
                _v: *const Fmi3Binary,
                n: usize,
            ) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3SetBinary", "Binary", true, vr, nvr, n)
            }

            /// `fmi3SetClock`: no clocks.
            fn fmi3SetClock(c: I, _vr: Vrs, _nvr: usize, _v: *const Fmi3Clock) -> Fmi3Status {
                api::refused::<M>(Handle::from_raw(c), "fmi3SetClock", NO_CLOCKS)
            }

            /// `fmi3GetNumberOfVariableDependencies`: the dependencies are
            /// the model description's.
            fn fmi3GetNumberOfVariableDependencies(
                c: I,
                _vr: Fmi3ValueReference,
                _n: *mut usize,
            ) -> Fmi3Status {
                let f = "fmi3GetNumberOfVariableDependencies";
                api::refused::<M>(Handle::from_raw(c), f, NO_DEPENDENCIES)
            }

            /// `fmi3GetVariableDependencies`: the dependencies are the
            /// model description's.
            fn fmi3GetVariableDependencies(
                c: I,
                _dependent: Fmi3ValueReference,
                _element_indices_of_dependent: *mut usize,
                _independents: *mut Fmi3ValueReference,
                _element_indices_of_independents: *mut usize,
                _dependency_kinds: *mut Fmi3DependencyKind,
                _n: usize,
            ) -> Fmi3Status {
                let f = "fmi3GetVariableDependencies";
                api::refused::<M>(Handle::from_raw(c), f, NO_DEPENDENCIES)
            }

            /// `fmi3GetFMUState`.
            fn fmi3GetFMUState(c: I, state: *mut Fmi3FmuState) -> Fmi3Status {
                state_api::get_fmu_state_as::<M>(Handle::from_raw(c), "fmi3GetFMUState", state)
            }

            /// `fmi3SetFMUState`.
            fn fmi3SetFMUState(c: I, state: Fmi3FmuState) -> Fmi3Status {
                state_api::set_fmu_state_as::<M>(Handle::from_raw(c), "fmi3SetFMUState", state)
            }

            /// `fmi3FreeFMUState`.
            fn fmi3FreeFMUState(c: I, state: *mut Fmi3FmuState) -> Fmi3Status {
                state_api::free_fmu_state_as::<M>(Handle::from_raw(c), "fmi3FreeFMUState", state)
            }

            /// `fmi3SerializedFMUStateSize`.
            fn fmi3SerializedFMUStateSize(c: I, state: Fmi3FmuState, size: *mut usize) -> Fmi3Status {
                let f = "fmi3SerializedFMUStateSize";
                state_api::serialized_size_as::<M>(Handle::from_raw(c), f, state, size)
            }

            /// `fmi3SerializeFMUState`.
            fn fmi3SerializeFMUState(
                c: I,
                state: Fmi3FmuState,
                buffer: *mut Fmi3Byte,
                size: usize,
            ) -> Fmi3Status {
                let f = "fmi3SerializeFMUState";
                let buffer = buffer.cast::<c_char>();
                state_api::serialize_as::<M>(Handle::from_raw(c), f, state, buffer, size)
            }

            /// `fmi3DeserializeFMUState`.
            fn fmi3DeserializeFMUState(
                c: I,
                buffer: *const Fmi3Byte,
                size: usize,
                state: *mut Fmi3FmuState,
            ) -> Fmi3Status {
                let f = "fmi3DeserializeFMUState";
                let buffer = buffer.cast::<c_char>();
                state_api::deserialize_as::<M>(Handle::from_raw(c), f, buffer, size, state)
            }

            /// `fmi3GetDirectionalDerivative`: not provided.
            fn fmi3GetDirectionalDerivative(
                c: I,
                _unknowns: Vrs,
                _n_unknowns: usize,
                _knowns: Vrs,
                _n_knowns: usize,
                _seed: *const f64,
                _n_seed: usize,
                _sensitivity: *mut f64,
                _n_sensitivity: usize,
            ) -> Fmi3Status {
                let f = "fmi3GetDirectionalDerivative";
                let why = "not provided by this FMU (providesDirectionalDerivatives = false)";
                api::refused::<M>(Handle::from_raw(c), f, why)
            }

            /// `fmi3GetAdjointDerivative`: not provided.
            fn fmi3GetAdjointDerivative(
                c: I,
                _unknowns: Vrs,
                _n_unknowns: usize,
                _knowns: Vrs,
                _n_knowns: usize,
                _seed: *const f64,
                _n_seed: usize,
                _sensitivity: *mut f64,
                _n_sensitivity: usize,
            ) -> Fmi3Status {
                let f = "fmi3GetAdjointDerivative";
                let why = "not provided by this FMU (providesAdjointDerivatives = false)";
                api::refused::<M>(Handle::from_raw(c), f, why)
            }

            /// `fmi3EnterConfigurationMode`: no structural parameters.
            fn fmi3EnterConfigurationMode(c: I) -> Fmi3Status {
                let f = "fmi3EnterConfigurationMode";
                api::refused::<M>(Handle::from_raw(c), f, NO_CONFIGURATION)
            }

            /// `fmi3ExitConfigurationMode`: no structural parameters.
            fn fmi3ExitConfigurationMode(c: I) -> Fmi3Status {
                let f = "fmi3ExitConfigurationMode";
                api::refused::<M>(Handle::from_raw(c), f, NO_CONFIGURATION)
            }

            /// `fmi3GetIntervalDecimal`: no clocks.
            fn fmi3GetIntervalDecimal(
                c: I,
                _vr: Vrs,
                _nvr: usize,
                _intervals: *mut f64,
                _qualifiers: *mut Fmi3IntervalQualifier,
            ) -> Fmi3Status {
                api::refused::<M>(Handle::from_raw(c), "fmi3GetIntervalDecimal", NO_CLOCKS)
            }

            /// `fmi3GetIntervalFraction`: no clocks.
            fn fmi3GetIntervalFraction(
                c: I,
                _vr: Vrs,
                _nvr: usize,
                _counters: *mut u64,
                _resolutions: *mut u64,
                _qualifiers: *mut Fmi3IntervalQualifier,
            ) -> Fmi3Status {
                api::refused::<M>(Handle::from_raw(c), "fmi3GetIntervalFraction", NO_CLOCKS)
            }

            /// `fmi3GetShiftDecimal`: no clocks.
            fn fmi3GetShiftDecimal(c: I, _vr: Vrs, _nvr: usize, _shifts: *mut f64) -> Fmi3Status {
                api::refused::<M>(Handle::from_raw(c), "fmi3GetShiftDecimal", NO_CLOCKS)
            }

            /// `fmi3GetShiftFraction`: no clocks.
            fn fmi3GetShiftFraction(
                c: I,
                _vr: Vrs,
                _nvr: usize,
                _counters: *mut u64,
                _resolutions: *mut u64,
            ) -> Fmi3Status {
                api::refused::<M>(Handle::from_raw(c), "fmi3GetShiftFraction", NO_CLOCKS)
            }

            /// `fmi3SetIntervalDecimal`: no clocks.
            fn fmi3SetIntervalDecimal(c: I, _vr: Vrs, _nvr: usize, _intervals: *const f64) -> Fmi3Status {
                api::refused::<M>(Handle::from_raw(c), "fmi3SetIntervalDecimal", NO_CLOCKS)
            }

            /// `fmi3SetIntervalFraction`: no clocks.
            fn fmi3SetIntervalFraction(
                c: I,
                _vr: Vrs,
                _nvr: usize,
                _counters: *const u64,
                _resolutions: *const u64,
            ) -> Fmi3Status {
                api::refused::<M>(Handle::from_raw(c), "fmi3SetIntervalFraction", NO_CLOCKS)
            }

            /// `fmi3SetShiftDecimal`: no clocks.
            fn fmi3SetShiftDecimal(c: I, _vr: Vrs, _nvr: usize, _shifts: *const f64) -> Fmi3Status {
                api::refused::<M>(Handle::from_raw(c), "fmi3SetShiftDecimal", NO_CLOCKS)
            }

            /// `fmi3SetShiftFraction`: no clocks.
            fn fmi3SetShiftFraction(
                c: I,
                _vr: Vrs,
                _nvr: usize,
                _counters: *const u64,
                _resolutions: *const u64,
            ) -> Fmi3Status {
                api::refused::<M>(Handle::from_raw(c), "fmi3SetShiftFraction", NO_CLOCKS)
            }

            /// `fmi3EvaluateDiscreteStates`: not provided.
            fn fmi3EvaluateDiscreteStates(c: I) -> Fmi3Status {
                let f = "fmi3EvaluateDiscreteStates";
                let why = "not provided by this FMU (providesEvaluateDiscreteStates = false)";
                api::refused::<M>(Handle::from_raw(c), f, why)
            }

            /// `fmi3UpdateDiscreteStates` (model exchange).
            fn fmi3UpdateDiscreteStates(
                c: I,
                discrete_states_need_update: *mut Fmi3Boolean,
                terminate_simulation: *mut Fmi3Boolean,
                nominals_changed: *mut Fmi3Boolean,
                values_changed: *mut Fmi3Boolean,
                next_event_time_defined: *mut Fmi3Boolean,
                next_event_time: *mut f64,
            ) -> Fmi3Status {
                let out = DiscreteResults {
                    discrete_states_need_update,
                    terminate_simulation,
                    nominals_changed,
                    values_changed,
                    next_event_time_defined,
                    next_event_time,
                };
                api::update_discrete_states::<M>(Handle::from_raw(c), out)
            }

            /// `fmi3EnterContinuousTimeMode`.
            fn fmi3EnterContinuousTimeMode(c: I) -> Fmi3Status {
                let f = "fmi3EnterContinuousTimeMode";
                me_api::mode_call_as::<M>(Handle::from_raw(c), Call::EnterContinuousTimeMode, f)
            }

            /// `fmi3CompletedIntegratorStep`.
            fn fmi3CompletedIntegratorStep(
                c: I,
                no_set_fmu_state_prior: Fmi3Boolean,
                enter_event_mode: *mut Fmi3Boolean,
                terminate_simulation: *mut Fmi3Boolean,
            ) -> Fmi3Status {
                api::completed_integrator_step::<M>(
                    Handle::from_raw(c),
                    no_set_fmu_state_prior,
                    enter_event_mode,
                    terminate_simulation,
                )
            }

            /// `fmi3SetTime`.
            fn fmi3SetTime(c: I, time: f64) -> Fmi3Status {
                me_api::set_time_as::<M>(Handle::from_raw(c), "fmi3SetTime", time)
            }

            /// `fmi3SetContinuousStates`.
            fn fmi3SetContinuousStates(c: I, x: *const f64, nx: usize) -> Fmi3Status {
                let f = "fmi3SetContinuousStates";
                me_api::set_continuous_states_as::<M>(Handle::from_raw(c), f, x, nx)
            }

            /// `fmi3GetContinuousStateDerivatives`.
            fn fmi3GetContinuousStateDerivatives(c: I, dx: *mut f64, nx: usize) -> Fmi3Status {
                let (which, f) = (Array::Derivatives, "fmi3GetContinuousStateDerivatives");
                me_api::get_array_as::<M>(Handle::from_raw(c), which, f, dx, nx)
            }

            /// `fmi3GetEventIndicators`.
            fn fmi3GetEventIndicators(c: I, z: *mut f64, nz: usize) -> Fmi3Status {
                let (which, f) = (Array::EventIndicators, "fmi3GetEventIndicators");
                me_api::get_array_as::<M>(Handle::from_raw(c), which, f, z, nz)
            }

            /// `fmi3GetContinuousStates`.
            fn fmi3GetContinuousStates(c: I, x: *mut f64, nx: usize) -> Fmi3Status {
                let (which, f) = (Array::States, "fmi3GetContinuousStates");
                me_api::get_array_as::<M>(Handle::from_raw(c), which, f, x, nx)
            }

            /// `fmi3GetNominalsOfContinuousStates`.
            fn fmi3GetNominalsOfContinuousStates(c: I, x: *mut f64, nx: usize) -> Fmi3Status {
                let (which, f) = (Array::Nominals, "fmi3GetNominalsOfContinuousStates");
                me_api::get_array_as::<M>(Handle::from_raw(c), which, f, x, nx)
            }

            /// `fmi3GetNumberOfEventIndicators`.
            fn fmi3GetNumberOfEventIndicators(c: I, n: *mut usize) -> Fmi3Status {
                api::get_number::<M>(Handle::from_raw(c), Count::EventIndicators, n)
            }

            /// `fmi3GetNumberOfContinuousStates`.
            fn fmi3GetNumberOfContinuousStates(c: I, n: *mut usize) -> Fmi3Status {
                api::get_number::<M>(Handle::from_raw(c), Count::ContinuousStates, n)
            }

            /// `fmi3EnterStepMode`: no event mode in co-simulation.
            fn fmi3EnterStepMode(c: I) -> Fmi3Status {
                let why = "this FMU has no event mode in co-simulation (hasEventMode = false): \
                           after fmi3ExitInitializationMode it is in step mode";
                api::refused::<M>(Handle::from_raw(c), "fmi3EnterStepMode", why)
            }

            /// `fmi3GetOutputDerivatives`: not provided.
            fn fmi3GetOutputDerivatives(
                c: I,
                _vr: Vrs,
                _nvr: usize,
                _orders: *const i32,
                _values: *mut f64,
                _n: usize,
            ) -> Fmi3Status {
                let why = "output derivatives are not provided (maxOutputDerivativeOrder = 0)";
                api::refused::<M>(Handle::from_raw(c), "fmi3GetOutputDerivatives", why)
            }

            /// `fmi3DoStep`: never returns early, never asks for event
            /// handling.
            fn fmi3DoStep(
                c: I,
                current_communication_point: f64,
                communication_step_size: f64,
                no_set_fmu_state_prior: Fmi3Boolean,
                event_handling_needed: *mut Fmi3Boolean,
                terminate_simulation: *mut Fmi3Boolean,
                early_return: *mut Fmi3Boolean,
                last_successful_time: *mut f64,
            ) -> Fmi3Status {
                let (t, h) = (current_communication_point, communication_step_size);
                let out = StepResults {
                    event_handling_needed,
                    terminate_simulation,
                    early_return,
                    last_successful_time,
                };
                api::do_step::<M>(Handle::from_raw(c), t, h, no_set_fmu_state_prior, out)
            }

            /// `fmi3ActivateModelPartition`: no scheduled execution.
            fn fmi3ActivateModelPartition(
                c: I,
                _clock_reference: Fmi3ValueReference,
                _activation_time: f64,
            ) -> Fmi3Status {
                let why = "this FMU provides no scheduled execution (no model partitions)";
                api::refused::<M>(Handle::from_raw(c), "fmi3ActivateModelPartition", why)
            }
        }

        /// Why the clock functions are refused.
        const NO_CLOCKS: &str = "this FMU declares no Clock variables";
        /// Why the dependency functions are refused.
        const NO_DEPENDENCIES: &str = "the dependencies are those of the model description's \
                                       ModelStructure (providesPerElementDependencies = false)";
        /// Why configuration mode is refused.
        const NO_CONFIGURATION: &str = "this FMU has no structural parameters, hence no \
                                        configuration mode";
    };
}

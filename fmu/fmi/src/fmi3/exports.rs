//! The exported C symbols of FMI 3.0, every function of its
//! `fmi3Functions.h`, written once for any [`Model`](crate::base::model::Model)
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
//! [`Handle::from_raw`](crate::base::component::Handle::from_raw) for the
//! instance), so the functions are written by one macro, which states the
//! argument once.

/// Writes the 75 exported `fmi3*` functions of `fmi3Functions.h` for the
/// model `$model` (a `crate::`-rooted path), at the place of the invocation
/// (module documentation of `fmi_layer::fmi3::exports`).
#[macro_export]
macro_rules! fmi3_exports {
    ($model:ty) => {
        use std::ffi::{c_char, c_int};

        use $crate::base::api as shared;
        use $crate::base::component::Handle;
        use $crate::base::machine::{Call, Interface};
        use $crate::base::me_api::{self, Array};
        use $crate::base::state_api;
        use $crate::base::variable::Integer;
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

        $crate::__fmi_export! { standard = "3.0", module = "fmi_layer::fmi3::exports";
            /// `fmi3SetDebugLogging`.
            fn fmi3SetDebugLogging(
                c: I,
                logging_on: Fmi3Boolean,
                n: usize,
                categories: *const Fmi3String,
            ) -> Fmi3Status {
                let f = "fmi3SetDebugLogging";
                let on = c_int::from(logging_on);
                shared::set_debug_logging::<M>(Handle::from_raw(c), f, on, n, categories)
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
                shared::free_instance::<M>(c)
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
                shared::plain_call::<M>(Handle::from_raw(c), Call::ExitInitializationMode, f)
            }

            /// `fmi3EnterEventMode` (model exchange).
            fn fmi3EnterEventMode(c: I) -> Fmi3Status {
                api::enter_event_mode::<M>(Handle::from_raw(c))
            }

            /// `fmi3Terminate`.
            fn fmi3Terminate(c: I) -> Fmi3Status {
                shared::plain_call::<M>(Handle::from_raw(c), Call::Terminate, "fmi3Terminate")
            }

            /// `fmi3Reset`.
            fn fmi3Reset(c: I) -> Fmi3Status {
                shared::plain_call::<M>(Handle::from_raw(c), Call::Reset, "fmi3Reset")
            }

            /// `fmi3GetFloat64`.
            fn fmi3GetFloat64(c: I, vr: Vrs, nvr: usize, v: *mut f64, n: usize) -> Fmi3Status {
                api::get::<M, f64>(Handle::from_raw(c), "fmi3GetFloat64", vr, nvr, v, n)
            }

            /// `fmi3GetInt32`.
            fn fmi3GetInt32(c: I, vr: Vrs, nvr: usize, v: *mut i32, n: usize) -> Fmi3Status {
                let v = v.cast::<Integer>();
                api::get::<M, Integer>(Handle::from_raw(c), "fmi3GetInt32", vr, nvr, v, n)
            }

            /// `fmi3GetBoolean`.
            fn fmi3GetBoolean(c: I, vr: Vrs, nvr: usize, v: *mut Fmi3Boolean, n: usize) -> Fmi3Status {
                let v = v.cast::<Bool>();
                api::get::<M, Bool>(Handle::from_raw(c), "fmi3GetBoolean", vr, nvr, v, n)
            }

            /// `fmi3GetString`: the strings stay valid until the next
            /// `fmi3GetString` on the instance, or until it is freed.
            fn fmi3GetString(c: I, vr: Vrs, nvr: usize, v: *mut Fmi3String, n: usize) -> Fmi3Status {
                api::get_string::<M>(Handle::from_raw(c), vr, nvr, v, n)
            }

            /// `fmi3SetFloat64`.
            fn fmi3SetFloat64(c: I, vr: Vrs, nvr: usize, v: *const f64, n: usize) -> Fmi3Status {
                api::set::<M, f64>(Handle::from_raw(c), "fmi3SetFloat64", vr, nvr, v, n)
            }

            /// `fmi3SetInt32`.
            fn fmi3SetInt32(c: I, vr: Vrs, nvr: usize, v: *const i32, n: usize) -> Fmi3Status {
                let v = v.cast::<Integer>();
                api::set::<M, Integer>(Handle::from_raw(c), "fmi3SetInt32", vr, nvr, v, n)
            }

            /// `fmi3SetBoolean`: a byte other than 0 and 1 is refused.
            fn fmi3SetBoolean(c: I, vr: Vrs, nvr: usize, v: *const Fmi3Boolean, n: usize) -> Fmi3Status {
                let v = v.cast::<Bool>();
                api::set::<M, Bool>(Handle::from_raw(c), "fmi3SetBoolean", vr, nvr, v, n)
            }

            /// `fmi3SetString`.
            fn fmi3SetString(c: I, vr: Vrs, nvr: usize, v: *const Fmi3String, n: usize) -> Fmi3Status {
                api::set_string::<M>(Handle::from_raw(c), vr, nvr, v, n)
            }

            /// `fmi3GetFMUState`.
            fn fmi3GetFMUState(c: I, state: *mut Fmi3FmuState) -> Fmi3Status {
                state_api::get_fmu_state::<M>(Handle::from_raw(c), "fmi3GetFMUState", state)
            }

            /// `fmi3SetFMUState`.
            fn fmi3SetFMUState(c: I, state: Fmi3FmuState) -> Fmi3Status {
                state_api::set_fmu_state::<M>(Handle::from_raw(c), "fmi3SetFMUState", state)
            }

            /// `fmi3FreeFMUState`.
            fn fmi3FreeFMUState(c: I, state: *mut Fmi3FmuState) -> Fmi3Status {
                state_api::free_fmu_state::<M>(Handle::from_raw(c), "fmi3FreeFMUState", state)
            }

            /// `fmi3SerializedFMUStateSize`.
            fn fmi3SerializedFMUStateSize(c: I, state: Fmi3FmuState, size: *mut usize) -> Fmi3Status {
                let f = "fmi3SerializedFMUStateSize";
                state_api::serialized_size::<M>(Handle::from_raw(c), f, state, size)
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
                state_api::serialize::<M>(Handle::from_raw(c), f, state, buffer, size)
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
                state_api::deserialize::<M>(Handle::from_raw(c), f, buffer, size, state)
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
                me_api::mode_call::<M>(Handle::from_raw(c), Call::EnterContinuousTimeMode, f)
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
                me_api::set_time::<M>(Handle::from_raw(c), "fmi3SetTime", time)
            }

            /// `fmi3SetContinuousStates`.
            fn fmi3SetContinuousStates(c: I, x: *const f64, nx: usize) -> Fmi3Status {
                let f = "fmi3SetContinuousStates";
                me_api::set_continuous_states::<M>(Handle::from_raw(c), f, x, nx)
            }

            /// `fmi3GetContinuousStateDerivatives`.
            fn fmi3GetContinuousStateDerivatives(c: I, dx: *mut f64, nx: usize) -> Fmi3Status {
                let (which, f) = (Array::Derivatives, "fmi3GetContinuousStateDerivatives");
                me_api::get_array::<M>(Handle::from_raw(c), which, f, dx, nx)
            }

            /// `fmi3GetEventIndicators`.
            fn fmi3GetEventIndicators(c: I, z: *mut f64, nz: usize) -> Fmi3Status {
                let (which, f) = (Array::EventIndicators, "fmi3GetEventIndicators");
                me_api::get_array::<M>(Handle::from_raw(c), which, f, z, nz)
            }

            /// `fmi3GetContinuousStates`.
            fn fmi3GetContinuousStates(c: I, x: *mut f64, nx: usize) -> Fmi3Status {
                let (which, f) = (Array::States, "fmi3GetContinuousStates");
                me_api::get_array::<M>(Handle::from_raw(c), which, f, x, nx)
            }

            /// `fmi3GetNominalsOfContinuousStates`.
            fn fmi3GetNominalsOfContinuousStates(c: I, x: *mut f64, nx: usize) -> Fmi3Status {
                let (which, f) = (Array::Nominals, "fmi3GetNominalsOfContinuousStates");
                me_api::get_array::<M>(Handle::from_raw(c), which, f, x, nx)
            }

            /// `fmi3GetNumberOfEventIndicators`.
            fn fmi3GetNumberOfEventIndicators(c: I, n: *mut usize) -> Fmi3Status {
                api::get_number::<M>(Handle::from_raw(c), Count::EventIndicators, n)
            }

            /// `fmi3GetNumberOfContinuousStates`.
            fn fmi3GetNumberOfContinuousStates(c: I, n: *mut usize) -> Fmi3Status {
                api::get_number::<M>(Handle::from_raw(c), Count::ContinuousStates, n)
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
        }

        $crate::__fmi3_refusals!();
    };
}

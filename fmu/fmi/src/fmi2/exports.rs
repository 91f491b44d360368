//! The exported C symbols of FMI 2.0, both interfaces, written once for any
//! [`Model`](crate::base::model::Model) by [`fmi2_exports!`](crate::fmi2_exports):
//! each binds one generic function of [`crate::base`] (named as FMI 2.0
//! names it) or of this standard's [`api`](super::api) and
//! [`me_api`](super::me_api) to the model. No logic lives here.
//!
//! An FMU crate (a `cdylib`) invokes the macro once, in a module of its
//! own, with a `crate::`-rooted path to its model:
//!
//! ```ignore
//! pub mod exports {
//!     fmi_layer::fmi2_exports!(crate::model::MyModel);
//! }
//! ```
//!
//! One library exports one set of `fmi2*` symbols, so each FMU is its own
//! crate.
//!
//! # Safety
//! Every function has the contract the FMI 2.0 standard gives it: `c` is
//! NULL or an instance from `fmi2Instantiate` of this library that has not
//! been freed and is not used by another thread during the call, and every
//! other pointer is NULL or valid for what the standard passes through it.
//! That is the whole contract of what each body calls (one generic
//! function, and [`Handle::from_raw`](crate::base::component::Handle::from_raw)
//! for the instance), so the functions are written by one macro, which
//! states the argument once.

/// Writes the 44 exported `fmi2*` functions of co-simulation and model
/// exchange for the model `$model` (a `crate::`-rooted path), at the place
/// of the invocation (module documentation of `fmi_layer::fmi2::exports`).
/// What the model's capability flags leave out is refused by the layer
/// with a logged message, so every function of the standard is present.
#[macro_export]
macro_rules! fmi2_exports {
    ($model:ty) => {
        use std::ffi::{c_char, c_int};

        use $crate::base::api as shared;
        use $crate::base::component::Handle;
        use $crate::base::machine::Call;
        use $crate::base::me_api::{self as shared_me, Array};
        use $crate::base::state_api;
        use $crate::base::variable::Integer;
        use $crate::fmi2::api::{self, Fmi2, StatusValue};
        use $crate::fmi2::me_api;
        use $crate::fmi2::types::*;
        use $crate::fmi2::variable::Boolean;

        /// The model the functions are bound to.
        type M = $model;

        /// The value references a getter or setter takes,
        /// `const fmi2ValueReference vr[]`.
        type Vrs = *const Fmi2ValueReference;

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

        $crate::__fmi_export! { standard = "2.0", module = "fmi_layer::fmi2::exports";
            /// `fmi2SetDebugLogging`.
            fn fmi2SetDebugLogging(
                c: Fmi2Component,
                logging_on: Fmi2Boolean,
                n: usize,
                categories: *const Fmi2String,
            ) -> Fmi2Status {
                shared::set_debug_logging::<M>(Handle::from_raw(c), "fmi2SetDebugLogging", logging_on, n, categories)
            }

            /// `fmi2Instantiate`: NULL, with a logged reason, for a wrong GUID or
            /// interface; a NULL resource location is accepted (none is needed).
            fn fmi2Instantiate(
                instance_name: Fmi2String,
                fmu_type: Fmi2Type,
                guid: Fmi2String,
                _resource_location: Fmi2String,
                functions: *const CallbackFunctions,
                _visible: Fmi2Boolean,
                logging_on: Fmi2Boolean,
            ) -> Fmi2Component {
                api::instantiate::<M>(instance_name, fmu_type, guid, functions, logging_on)
            }

            /// `fmi2FreeInstance`.
            fn fmi2FreeInstance(c: Fmi2Component) {
                shared::free_instance::<M>(c)
            }

            /// `fmi2SetupExperiment`.
            fn fmi2SetupExperiment(
                c: Fmi2Component,
                tolerance_defined: Fmi2Boolean,
                tolerance: f64,
                start_time: f64,
                stop_time_defined: Fmi2Boolean,
                stop_time: f64,
            ) -> Fmi2Status {
                api::setup_experiment::<M>(
                    Handle::from_raw(c),
                    tolerance_defined,
                    tolerance,
                    start_time,
                    stop_time_defined,
                    stop_time,
                )
            }

            /// `fmi2EnterInitializationMode`.
            fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
                shared::plain_call::<M>(Handle::from_raw(c), Call::EnterInitializationMode, "fmi2EnterInitializationMode")
            }

            /// `fmi2ExitInitializationMode`.
            fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
                shared::plain_call::<M>(Handle::from_raw(c), Call::ExitInitializationMode, "fmi2ExitInitializationMode")
            }

            /// `fmi2Terminate`.
            fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
                shared::plain_call::<M>(Handle::from_raw(c), Call::Terminate, "fmi2Terminate")
            }

            /// `fmi2Reset`.
            fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
                shared::plain_call::<M>(Handle::from_raw(c), Call::Reset, "fmi2Reset")
            }

            /// `fmi2GetReal`.
            fn fmi2GetReal(c: Fmi2Component, vr: Vrs, nvr: usize, value: *mut f64) -> Fmi2Status {
                shared::get::<M, f64, Fmi2>(Handle::from_raw(c), "fmi2GetReal", vr, nvr, value)
            }

            /// `fmi2GetInteger`.
            fn fmi2GetInteger(c: Fmi2Component, vr: Vrs, nvr: usize, value: *mut c_int) -> Fmi2Status {
                shared::get::<M, Integer, Fmi2>(Handle::from_raw(c), "fmi2GetInteger", vr, nvr, value.cast())
            }

            /// `fmi2GetBoolean`.
            fn fmi2GetBoolean(
                c: Fmi2Component,
                vr: Vrs,
                nvr: usize,
                value: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                shared::get::<M, Boolean, Fmi2>(Handle::from_raw(c), "fmi2GetBoolean", vr, nvr, value.cast())
            }

            /// `fmi2GetString`.
            fn fmi2GetString(c: Fmi2Component, vr: Vrs, nvr: usize, value: *mut Fmi2String) -> Fmi2Status {
                shared::get_string::<M, Fmi2>(Handle::from_raw(c), "fmi2GetString", vr, nvr, value)
            }

            /// `fmi2SetReal`.
            fn fmi2SetReal(c: Fmi2Component, vr: Vrs, nvr: usize, value: *const f64) -> Fmi2Status {
                shared::set::<M, f64, Fmi2>(Handle::from_raw(c), "fmi2SetReal", vr, nvr, value)
            }

            /// `fmi2SetInteger`.
            fn fmi2SetInteger(c: Fmi2Component, vr: Vrs, nvr: usize, value: *const c_int) -> Fmi2Status {
                shared::set::<M, Integer, Fmi2>(Handle::from_raw(c), "fmi2SetInteger", vr, nvr, value.cast())
            }

            /// `fmi2SetBoolean`.
            fn fmi2SetBoolean(
                c: Fmi2Component,
                vr: Vrs,
                nvr: usize,
                value: *const Fmi2Boolean,
            ) -> Fmi2Status {
                shared::set::<M, Boolean, Fmi2>(Handle::from_raw(c), "fmi2SetBoolean", vr, nvr, value.cast())
            }

            /// `fmi2SetString`.
            fn fmi2SetString(
                c: Fmi2Component,
                vr: Vrs,
                nvr: usize,
                value: *const Fmi2String,
            ) -> Fmi2Status {
                shared::set_string::<M, Fmi2>(Handle::from_raw(c), "fmi2SetString", vr, nvr, value)
            }

            /// `fmi2GetFMUstate`.
            fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
                state_api::get_fmu_state::<M>(Handle::from_raw(c), "fmi2GetFMUstate", state)
            }

            /// `fmi2SetFMUstate`.
            fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
                state_api::set_fmu_state::<M>(Handle::from_raw(c), "fmi2SetFMUstate", state)
            }

            /// `fmi2FreeFMUstate`.
            fn fmi2FreeFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
                state_api::free_fmu_state::<M>(Handle::from_raw(c), "fmi2FreeFMUstate", state)
            }

            /// `fmi2SerializedFMUstateSize`.
            fn fmi2SerializedFMUstateSize(
                c: Fmi2Component,
                state: Fmi2FmuState,
                size: *mut usize,
            ) -> Fmi2Status {
                state_api::serialized_size::<M>(Handle::from_raw(c), "fmi2SerializedFMUstateSize", state, size)
            }

            /// `fmi2SerializeFMUstate`.
            fn fmi2SerializeFMUstate(
                c: Fmi2Component,
                state: Fmi2FmuState,
                buffer: *mut c_char,
                size: usize,
            ) -> Fmi2Status {
                state_api::serialize::<M>(Handle::from_raw(c), "fmi2SerializeFMUstate", state, buffer, size)
            }

            /// `fmi2DeSerializeFMUstate`.
            fn fmi2DeSerializeFMUstate(
                c: Fmi2Component,
                buffer: *const c_char,
                size: usize,
                state: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                state_api::deserialize::<M>(Handle::from_raw(c), "fmi2DeSerializeFMUstate", buffer, size, state)
            }

            /// `fmi2GetDirectionalDerivative`: not provided.
            fn fmi2GetDirectionalDerivative(
                c: Fmi2Component,
                _v_unknown: *const Fmi2ValueReference,
                _n_unknown: usize,
                _v_known: *const Fmi2ValueReference,
                _n_known: usize,
                _dv_known: *const f64,
                _dv_unknown: *mut f64,
            ) -> Fmi2Status {
                api::not_provided::<M>(Handle::from_raw(c), Call::DirectionalDerivative)
            }

            /// `fmi2SetRealInputDerivatives`: inputs are not interpolated.
            fn fmi2SetRealInputDerivatives(
                c: Fmi2Component,
                _vr: *const Fmi2ValueReference,
                _nvr: usize,
                _order: *const c_int,
                _value: *const f64,
            ) -> Fmi2Status {
                api::not_provided::<M>(Handle::from_raw(c), Call::SetInputDerivatives)
            }

            /// `fmi2GetRealOutputDerivatives`: not provided.
            fn fmi2GetRealOutputDerivatives(
                c: Fmi2Component,
                _vr: *const Fmi2ValueReference,
                _nvr: usize,
                _order: *const c_int,
                _value: *mut f64,
            ) -> Fmi2Status {
                api::not_provided::<M>(Handle::from_raw(c), Call::GetOutputDerivatives)
            }

            /// `fmi2DoStep`.
            fn fmi2DoStep(
                c: Fmi2Component,
                current_communication_point: f64,
                communication_step_size: f64,
                no_set_fmu_state_prior: Fmi2Boolean,
            ) -> Fmi2Status {
                let (t, h) = (current_communication_point, communication_step_size);
                api::do_step::<M>(Handle::from_raw(c), t, h, no_set_fmu_state_prior)
            }

            /// `fmi2CancelStep`: steps are never asynchronous.
            fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
                api::cancel_step::<M>(Handle::from_raw(c))
            }

            /// `fmi2GetStatus`: `fmi2DoStepStatus` is always `fmi2OK`.
            fn fmi2GetStatus(c: Fmi2Component, kind: Fmi2StatusKind, value: *mut Fmi2Status) -> Fmi2Status {
                let value = StatusValue::Status(value);
                api::get_status::<M>(Handle::from_raw(c), "fmi2GetStatus", kind, value)
            }

            /// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
            fn fmi2GetRealStatus(c: Fmi2Component, kind: Fmi2StatusKind, value: *mut f64) -> Fmi2Status {
                let value = StatusValue::Real(value);
                api::get_status::<M>(Handle::from_raw(c), "fmi2GetRealStatus", kind, value)
            }

            /// `fmi2GetIntegerStatus`: no kind defined; `fmi2Discard`.
            fn fmi2GetIntegerStatus(
                c: Fmi2Component,
                kind: Fmi2StatusKind,
                _value: *mut c_int,
            ) -> Fmi2Status {
                let value = StatusValue::Integer;
                api::get_status::<M>(Handle::from_raw(c), "fmi2GetIntegerStatus", kind, value)
            }

            /// `fmi2GetBooleanStatus`: `fmi2Terminated` is always false.
            fn fmi2GetBooleanStatus(
                c: Fmi2Component,
                kind: Fmi2StatusKind,
                value: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                let value = StatusValue::Boolean(value);
                api::get_status::<M>(Handle::from_raw(c), "fmi2GetBooleanStatus", kind, value)
            }

            /// `fmi2GetStringStatus`: nothing pending; `fmi2Discard`.
            fn fmi2GetStringStatus(
                c: Fmi2Component,
                kind: Fmi2StatusKind,
                _value: *mut Fmi2String,
            ) -> Fmi2Status {
                let value = StatusValue::String;
                api::get_status::<M>(Handle::from_raw(c), "fmi2GetStringStatus", kind, value)
            }

            /// `fmi2EnterEventMode`.
            fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
                shared_me::mode_call::<M>(Handle::from_raw(c), Call::EnterEventMode, "fmi2EnterEventMode")
            }

            /// `fmi2NewDiscreteStates`.
            fn fmi2NewDiscreteStates(c: Fmi2Component, info: *mut EventInfoC) -> Fmi2Status {
                me_api::new_discrete_states::<M>(Handle::from_raw(c), info)
            }

            /// `fmi2EnterContinuousTimeMode`.
            fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
                shared_me::mode_call::<M>(Handle::from_raw(c), Call::EnterContinuousTimeMode, "fmi2EnterContinuousTimeMode")
            }

            /// `fmi2CompletedIntegratorStep`.
            fn fmi2CompletedIntegratorStep(
                c: Fmi2Component,
                no_set_fmu_state_prior: Fmi2Boolean,
                enter_event_mode: *mut Fmi2Boolean,
                terminate_simulation: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                let (prior, event, terminate) =
                    (no_set_fmu_state_prior, enter_event_mode, terminate_simulation);
                me_api::completed_integrator_step::<M>(Handle::from_raw(c), prior, event, terminate)
            }

            /// `fmi2SetTime`.
            fn fmi2SetTime(c: Fmi2Component, time: f64) -> Fmi2Status {
                shared_me::set_time::<M>(Handle::from_raw(c), "fmi2SetTime", time)
            }

            /// `fmi2SetContinuousStates`.
            fn fmi2SetContinuousStates(c: Fmi2Component, x: *const f64, nx: usize) -> Fmi2Status {
                shared_me::set_continuous_states::<M>(Handle::from_raw(c), "fmi2SetContinuousStates", x, nx)
            }

            /// `fmi2GetDerivatives`.
            fn fmi2GetDerivatives(c: Fmi2Component, derivatives: *mut f64, nx: usize) -> Fmi2Status {
                shared_me::get_array::<M>(Handle::from_raw(c), Array::Derivatives, "fmi2GetDerivatives", derivatives, nx)
            }

            /// `fmi2GetEventIndicators`: the model has none (`ni` must be 0).
            fn fmi2GetEventIndicators(c: Fmi2Component, indicators: *mut f64, ni: usize) -> Fmi2Status {
                shared_me::get_array::<M>(Handle::from_raw(c), Array::EventIndicators, "fmi2GetEventIndicators", indicators, ni)
            }

            /// `fmi2GetContinuousStates`.
            fn fmi2GetContinuousStates(c: Fmi2Component, x: *mut f64, nx: usize) -> Fmi2Status {
                shared_me::get_array::<M>(Handle::from_raw(c), Array::States, "fmi2GetContinuousStates", x, nx)
            }

            /// `fmi2GetNominalsOfContinuousStates`.
            fn fmi2GetNominalsOfContinuousStates(
                c: Fmi2Component,
                x_nominal: *mut f64,
                nx: usize,
            ) -> Fmi2Status {
                shared_me::get_array::<M>(Handle::from_raw(c), Array::Nominals, "fmi2GetNominalsOfContinuousStates", x_nominal, nx)
            }
        }
    };
}

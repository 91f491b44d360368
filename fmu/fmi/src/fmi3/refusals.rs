//! The exported FMI 3.0 functions of what this layer does not provide,
//! written by [`__fmi3_refusals!`](crate::__fmi3_refusals), which
//! [`fmi3_exports!`](crate::fmi3_exports) invokes: the getters and setters
//! of the types no variable has (`Float32`, `Int8`, `UInt8`, `Int16`,
//! `UInt16`, `UInt32`, `Int64`, `UInt64`, `Binary`), which do nothing for no
//! value reference and refuse any; and, refused with `fmi3Error` and a
//! logged message, the clocks and their intervals and shifts,
//! `fmi3EvaluateDiscreteStates`, configuration mode, `fmi3EnterStepMode`,
//! `fmi3ActivateModelPartition`, directional and adjoint derivatives,
//! output derivatives and the per-element dependencies. No logic lives
//! here; the contract of each function is that of the module
//! documentation of [`super::exports`].

/// Writes the exported `fmi3*` functions this layer refuses, at the place
/// of [`fmi3_exports!`](crate::fmi3_exports)'s invocation, whose imports
/// and the model `M` they use.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_refusals {
    () => {
        $crate::__fmi_export! { standard = "3.0", module = "fmi_layer::fmi3::exports";
            /// `fmi3GetFloat32`: no Float32 variables.
            fn fmi3GetFloat32(c: I, vr: Vrs, nvr: usize, _v: *mut f32, n: usize) -> Fmi3Status {
                api::absent_type::<M>(Handle::from_raw(c), "fmi3GetFloat32", "Float32", false, vr, nvr, n)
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

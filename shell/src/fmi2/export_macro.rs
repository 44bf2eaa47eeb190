//! [`export_fmi2!`]: the `extern "C"` symbols of one FMU's binary, each a call of the shell's
//! generic function for the model.

/// Export the 44 functions of the FMI 2.0 API (common, co-simulation and model exchange) for
/// `$model` from the crate this is invoked in (a `cdylib`). Invoke it once per FMU, in a
/// module of its own; a model without [`crate::Model::MODEL_EXCHANGE`] refuses the model
/// exchange functions with the reason.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        use $crate::call::Call as __Call;
        use $crate::ffi as __f;
        use $crate::fmi2::exports as __x;
        use $crate::fmi2::types::*;

        #[no_mangle]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
            __x::fmi2GetTypesPlatform()
        }

        #[no_mangle]
        pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
            __x::fmi2GetVersion()
        }

        /// # Safety
        /// The FMI 2.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2Instantiate(
            instanceName: fmi2String,
            fmuType: fmi2Type,
            fmuGUID: fmi2String,
            fmuResourceLocation: fmi2String,
            functions: *const fmi2CallbackFunctions,
            visible: fmi2Boolean,
            loggingOn: fmi2Boolean,
        ) -> fmi2Component {
            // the FMU needs no resources and has no window
            let _ = (fmuResourceLocation, visible);
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __x::fmi2Instantiate::<$model>(instanceName, fmuType, fmuGUID, functions, loggingOn)
            }
        }

        /// # Safety
        /// `c` is NULL or an instance of this FMU, not used again afterwards.
        #[no_mangle]
        pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::free_instance::<$model>(c) }
        }

        /// # Safety
        /// The FMI 2.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetDebugLogging(
            c: fmi2Component,
            loggingOn: fmi2Boolean,
            nCategories: usize,
            categories: *const fmi2String,
        ) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __f::set_debug_logging::<$model>(c, loggingOn != FMI2_FALSE, nCategories, categories)
            }
            .into()
        }

        /// # Safety
        /// `c` is NULL or an instance of this FMU.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetupExperiment(
            c: fmi2Component,
            toleranceDefined: fmi2Boolean,
            tolerance: fmi2Real,
            startTime: fmi2Real,
            stopTimeDefined: fmi2Boolean,
            stopTime: fmi2Real,
        ) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __x::fmi2SetupExperiment::<$model>(
                    c,
                    toleranceDefined,
                    tolerance,
                    startTime,
                    stopTimeDefined,
                    stopTime,
                )
            }
        }

        $crate::export_fmi2!(@simple $model, fmi2EnterInitializationMode, EnterInitializationMode);
        $crate::export_fmi2!(@simple $model, fmi2ExitInitializationMode, ExitInitializationMode);
        $crate::export_fmi2!(@simple $model, fmi2Terminate, Terminate);
        $crate::export_fmi2!(@simple $model, fmi2Reset, Reset);
        $crate::export_fmi2!(@simple $model, fmi2CancelStep, CancelStep);

        $crate::export_fmi2!(@array fmi2GetReal, *mut fmi2Real, get_real::<$model>());
        $crate::export_fmi2!(@array fmi2GetInteger, *mut fmi2Integer, get_integer::<$model>());
        $crate::export_fmi2!(@array fmi2GetBoolean, *mut fmi2Boolean,
            get_boolean::<$model, fmi2Boolean>());
        $crate::export_fmi2!(@array fmi2GetString, *mut fmi2String,
            get_none::<$model, fmi2String>(__Call::GetString));
        $crate::export_fmi2!(@array fmi2SetReal, *const fmi2Real, set_real::<$model>());
        $crate::export_fmi2!(@array fmi2SetInteger, *const fmi2Integer, set_integer::<$model>());
        $crate::export_fmi2!(@array fmi2SetBoolean, *const fmi2Boolean,
            set_boolean::<$model, fmi2Boolean>());
        $crate::export_fmi2!(@array fmi2SetString, *const fmi2String,
            set_none::<$model, fmi2String>(__Call::SetString));

        /// # Safety
        /// The FMI 2.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetFMUstate(
            c: fmi2Component,
            FMUstate: *mut fmi2FMUstate,
        ) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::get_fmu_state::<$model>(c, FMUstate) }.into()
        }

        /// # Safety
        /// The FMI 2.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetFMUstate(
            c: fmi2Component,
            FMUstate: fmi2FMUstate,
        ) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::set_fmu_state::<$model>(c, FMUstate) }.into()
        }

        /// # Safety
        /// The FMI 2.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2FreeFMUstate(
            c: fmi2Component,
            FMUstate: *mut fmi2FMUstate,
        ) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::free_fmu_state::<$model>(c, FMUstate) }.into()
        }

        /// # Safety
        /// The FMI 2.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: fmi2Component,
            FMUstate: fmi2FMUstate,
            size: *mut usize,
        ) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::serialized_size::<$model>(c, FMUstate, size) }.into()
        }

        /// # Safety
        /// The FMI 2.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(
            c: fmi2Component,
            FMUstate: fmi2FMUstate,
            serializedState: *mut fmi2Byte,
            size: usize,
        ) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::serialize::<$model>(c, FMUstate, serializedState.cast(), size) }.into()
        }

        /// # Safety
        /// The FMI 2.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: fmi2Component,
            serializedState: *const fmi2Byte,
            size: usize,
            FMUstate: *mut fmi2FMUstate,
        ) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::deserialize::<$model>(c, serializedState.cast(), size, FMUstate) }.into()
        }

        /// # Safety
        /// `c` is NULL or an instance of this FMU; the arrays are NULL or hold `nUnknown`,
        /// `nKnown`, `nKnown` and `nUnknown` elements.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: fmi2Component,
            vUnknown_ref: *const fmi2ValueReference,
            nUnknown: usize,
            vKnown_ref: *const fmi2ValueReference,
            nKnown: usize,
            dvKnown: *const fmi2Real,
            dvUnknown: *mut fmi2Real,
        ) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __f::partial_derivatives::<$model>(
                    c,
                    false,
                    vUnknown_ref,
                    nUnknown,
                    vKnown_ref,
                    nKnown,
                    dvKnown,
                    nKnown,
                    dvUnknown,
                    nUnknown,
                )
            }
            .into()
        }

        /// # Safety
        /// `c` is NULL or an instance of this FMU; the arrays are not read.
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            order: *const fmi2Integer,
            value: *const fmi2Real,
        ) -> fmi2Status {
            let _ = (vr, order, value);
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __x::input_derivatives::<$model>(c, nvr) }
        }

        /// # Safety
        /// `c` is NULL or an instance of this FMU; the arrays are NULL or hold `nvr` elements.
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            order: *const fmi2Integer,
            value: *mut fmi2Real,
        ) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::output_derivatives::<$model>(c, vr, nvr, order, value) }.into()
        }

        /// # Safety
        /// `c` is NULL or an instance of this FMU.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2DoStep(
            c: fmi2Component,
            currentCommunicationPoint: fmi2Real,
            communicationStepSize: fmi2Real,
            noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
        ) -> fmi2Status {
            // the FMU keeps no history either way
            let _ = noSetFMUStatePriorToCurrentPoint;
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __x::fmi2DoStep::<$model>(c, currentCommunicationPoint, communicationStepSize)
            }
        }

        /// # Safety
        /// `c` is NULL or an instance of this FMU.
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::set_time::<$model>(c, time) }.into()
        }

        /// # Safety
        /// `c` is NULL or an instance of this FMU; `x` is NULL or holds `nx` values.
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetContinuousStates(
            c: fmi2Component,
            x: *const fmi2Real,
            nx: usize,
        ) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::set_continuous_states::<$model>(c, x, nx) }.into()
        }

        $crate::export_fmi2!(@exchange_array $model, fmi2GetContinuousStates, GetContinuousStates);
        $crate::export_fmi2!(@exchange_array $model, fmi2GetNominalsOfContinuousStates, GetNominalsOfContinuousStates);
        $crate::export_fmi2!(@exchange_array $model, fmi2GetDerivatives, GetDerivatives);
        $crate::export_fmi2!(@exchange_array $model, fmi2GetEventIndicators, GetEventIndicators);

        /// # Safety
        /// `c` is NULL or an instance of this FMU.
        #[no_mangle]
        pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::simple::<$model>(c, __Call::EnterEventMode) }.into()
        }

        /// # Safety
        /// `c` is NULL or an instance of this FMU.
        #[no_mangle]
        pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::simple::<$model>(c, __Call::EnterContinuousTimeMode) }.into()
        }

        /// # Safety
        /// `c` is NULL or an instance of this FMU; `info` is NULL or valid for one struct.
        #[no_mangle]
        pub unsafe extern "C" fn fmi2NewDiscreteStates(
            c: fmi2Component,
            info: *mut fmi2EventInfo,
        ) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __x::fmi2NewDiscreteStates::<$model>(c, info) }
        }

        /// # Safety
        /// `c` is NULL or an instance of this FMU; the pointers are NULL or valid for one
        /// `fmi2Boolean` each.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
            c: fmi2Component,
            noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
            enterEventMode: *mut fmi2Boolean,
            terminateSimulation: *mut fmi2Boolean,
        ) -> fmi2Status {
            // the FMU keeps no history either way
            let _ = noSetFMUStatePriorToCurrentPoint;
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __x::fmi2CompletedIntegratorStep::<$model>(c, enterEventMode, terminateSimulation) }
        }

        $crate::export_fmi2!(@status_none $model, fmi2GetStatus, fmi2Status, GetStatus);
        $crate::export_fmi2!(@status $model, fmi2GetRealStatus, fmi2Real);
        $crate::export_fmi2!(@status_none $model, fmi2GetIntegerStatus, fmi2Integer, GetIntegerStatus);
        $crate::export_fmi2!(@status $model, fmi2GetBooleanStatus, fmi2Boolean);
        $crate::export_fmi2!(@status_none $model, fmi2GetStringStatus, fmi2String, GetStringStatus);
    };

    (@exchange_array $model:ty, $name:ident, $call:ident) => {
        /// # Safety
        /// `c` is NULL or an instance of this FMU; the array is NULL or holds `n` values.
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi2Component, out: *mut fmi2Real, n: usize) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::exchange_array::<$model>(c, __Call::$call, out, n) }.into()
        }
    };
    (@simple $model:ty, $name:ident, $call:ident) => {
        /// # Safety
        /// `c` is NULL or an instance of this FMU.
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi2Component) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::simple::<$model>(c, __Call::$call) }.into()
        }
    };
    // A function of an instance and an array of values: `$f::<..>(args)` names the generic
    // function and the arguments it takes between `c` and `vr, nvr, value`.
    (@array $name:ident, $value:ty, $f:ident :: <$($g:ty),+> ($($arg:expr),*)) => {
        /// # Safety
        /// The FMI 2.0 pointer contracts of this function.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: $value,
        ) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::$f::<$($g),+>(c, $($arg,)* vr, nvr, value, nvr) }.into()
        }
    };
    (@status_none $model:ty, $name:ident, $t:ty, $call:ident) => {
        /// # Safety
        /// `c` is NULL or an instance of this FMU; `value` is not written.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            s: fmi2StatusKind,
            value: *mut $t,
        ) -> fmi2Status {
            let _ = value;
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __x::status_none::<$model>(c, __Call::$call, s) }
        }
    };
    (@status $model:ty, $name:ident, $t:ty) => {
        /// # Safety
        /// The FMI 2.0 pointer contracts of this function.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            s: fmi2StatusKind,
            value: *mut $t,
        ) -> fmi2Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __x::$name::<$model>(c, s, value) }
        }
    };
}

//! [`export_fmi3!`]: the `extern "C"` symbols of one FMU's FMI 3.0 binary, each a call of the
//! shell's generic function for the model.

/// Export the 75 functions of the FMI 3.0 API for `$model` from the crate this is invoked in
/// (a `cdylib`). Invoke it once per FMU binary, in a module of its own. A packaged binary
/// exports one standard's functions only; the conformance tests link both faces of an FMU
/// into one test program (the names do not collide). What the FMU does not offer
/// (scheduled execution, clocks, configuration, per-element dependencies, Event Mode in
/// co-simulation) is refused with the reason.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        use $crate::call::Call as __Call;
        use $crate::ffi as __f;
        use $crate::fmi3::exports as __x;
        use $crate::fmi3::types::*;

        #[no_mangle]
        pub extern "C" fn fmi3GetVersion() -> *const ::std::ffi::c_char {
            __x::fmi3GetVersion()
        }

        /// # Safety
        /// The FMI 3.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi3SetDebugLogging(
            instance: fmi3Instance,
            loggingOn: fmi3Boolean,
            nCategories: usize,
            categories: *const fmi3String,
        ) -> fmi3Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __f::set_debug_logging::<$model>(instance, loggingOn != FMI3_FALSE, nCategories, categories)
            }
            .into()
        }

        /// # Safety
        /// The FMI 3.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi3InstantiateModelExchange(
            instanceName: fmi3String,
            instantiationToken: fmi3String,
            resourcePath: fmi3String,
            visible: fmi3Boolean,
            loggingOn: fmi3Boolean,
            instanceEnvironment: fmi3InstanceEnvironment,
            logMessage: fmi3LogMessageCallback,
        ) -> fmi3Instance {
            // the FMU needs no resources and has no window
            let _ = (resourcePath, visible);
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __x::fmi3InstantiateModelExchange::<$model>(
                    instanceName,
                    instantiationToken,
                    loggingOn,
                    instanceEnvironment,
                    logMessage,
                )
            }
        }

        /// # Safety
        /// The FMI 3.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
            instanceName: fmi3String,
            instantiationToken: fmi3String,
            resourcePath: fmi3String,
            visible: fmi3Boolean,
            loggingOn: fmi3Boolean,
            eventModeUsed: fmi3Boolean,
            earlyReturnAllowed: fmi3Boolean,
            requiredIntermediateVariables: *const fmi3ValueReference,
            nRequiredIntermediateVariables: usize,
            instanceEnvironment: fmi3InstanceEnvironment,
            logMessage: fmi3LogMessageCallback,
            intermediateUpdate: fmi3IntermediateUpdateCallback,
        ) -> fmi3Instance {
            // no resources, no window, no intermediate update: refused when asked for
            let _ = (resourcePath, visible, requiredIntermediateVariables, intermediateUpdate);
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __x::fmi3InstantiateCoSimulation::<$model>(
                    instanceName,
                    instantiationToken,
                    loggingOn,
                    eventModeUsed,
                    earlyReturnAllowed,
                    nRequiredIntermediateVariables,
                    instanceEnvironment,
                    logMessage,
                )
            }
        }

        /// # Safety
        /// The FMI 3.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
            instanceName: fmi3String,
            instantiationToken: fmi3String,
            resourcePath: fmi3String,
            visible: fmi3Boolean,
            loggingOn: fmi3Boolean,
            instanceEnvironment: fmi3InstanceEnvironment,
            logMessage: fmi3LogMessageCallback,
            clockUpdate: fmi3ClockUpdateCallback,
            lockPreemption: fmi3LockPreemptionCallback,
            unlockPreemption: fmi3UnlockPreemptionCallback,
        ) -> fmi3Instance {
            // refused: the reason goes to the logger
            let _ = (instantiationToken, resourcePath, visible, loggingOn);
            let _ = (clockUpdate, lockPreemption, unlockPreemption);
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __x::fmi3InstantiateScheduledExecution::<$model>(
                    instanceName,
                    instanceEnvironment,
                    logMessage,
                )
            }
        }

        /// # Safety
        /// `instance` is NULL or an instance of this FMU, not used again afterwards.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::free_instance::<$model>(instance) }
        }

        /// # Safety
        /// `instance` is NULL or an instance of this FMU.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi3EnterInitializationMode(
            instance: fmi3Instance,
            toleranceDefined: fmi3Boolean,
            tolerance: fmi3Float64,
            startTime: fmi3Float64,
            stopTimeDefined: fmi3Boolean,
            stopTime: fmi3Float64,
        ) -> fmi3Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __x::fmi3EnterInitializationMode::<$model>(
                    instance,
                    toleranceDefined,
                    tolerance,
                    startTime,
                    stopTimeDefined,
                    stopTime,
                )
            }
        }

        $crate::export_fmi3!(@simple $model, fmi3ExitInitializationMode, ExitInitializationMode);
        $crate::export_fmi3!(@simple $model, fmi3EnterEventMode, EnterEventMode);
        $crate::export_fmi3!(@simple $model, fmi3Terminate, Terminate);
        $crate::export_fmi3!(@simple $model, fmi3Reset, Reset);
        $crate::export_fmi3!(@simple $model, fmi3EnterContinuousTimeMode, EnterContinuousTimeMode);
        $crate::export_fmi3!(@simple $model, fmi3EnterStepMode, EnterStepMode);
        $crate::export_fmi3!(@simple $model, fmi3EnterConfigurationMode,
            Unavailable("fmi3EnterConfigurationMode"));
        $crate::export_fmi3!(@simple $model, fmi3ExitConfigurationMode,
            Unavailable("fmi3ExitConfigurationMode"));
        $crate::export_fmi3!(@simple $model, fmi3EvaluateDiscreteStates,
            Unavailable("fmi3EvaluateDiscreteStates"));

        $crate::export_fmi3!(@values $model, fmi3GetFloat64, *mut fmi3Float64, get_real::<$model>());
        $crate::export_fmi3!(@values $model, fmi3GetInt32, *mut fmi3Int32, get_integer::<$model>());
        $crate::export_fmi3!(@values $model, fmi3GetBoolean, *mut fmi3Boolean,
            get_boolean::<$model, fmi3Boolean>());
        $crate::export_fmi3!(@values $model, fmi3GetString, *mut fmi3String,
            get_none::<$model, fmi3String>(__Call::GetString));
        $crate::export_fmi3!(@get_none $model, fmi3GetFloat32, fmi3Float32);
        $crate::export_fmi3!(@get_none $model, fmi3GetInt8, fmi3Int8);
        $crate::export_fmi3!(@get_none $model, fmi3GetUInt8, fmi3UInt8);
        $crate::export_fmi3!(@get_none $model, fmi3GetInt16, fmi3Int16);
        $crate::export_fmi3!(@get_none $model, fmi3GetUInt16, fmi3UInt16);
        $crate::export_fmi3!(@get_none $model, fmi3GetUInt32, fmi3UInt32);
        $crate::export_fmi3!(@values $model, fmi3GetInt64, *mut fmi3Int64, get_int64::<$model>());
        $crate::export_fmi3!(@get_none $model, fmi3GetUInt64, fmi3UInt64);

        $crate::export_fmi3!(@values $model, fmi3SetFloat64, *const fmi3Float64, set_real::<$model>());
        $crate::export_fmi3!(@values $model, fmi3SetInt32, *const fmi3Int32, set_integer::<$model>());
        $crate::export_fmi3!(@values $model, fmi3SetBoolean, *const fmi3Boolean,
            set_boolean::<$model, fmi3Boolean>());
        $crate::export_fmi3!(@values $model, fmi3SetString, *const fmi3String,
            set_none::<$model, fmi3String>(__Call::SetString));
        $crate::export_fmi3!(@set_none $model, fmi3SetFloat32, fmi3Float32);
        $crate::export_fmi3!(@set_none $model, fmi3SetInt8, fmi3Int8);
        $crate::export_fmi3!(@set_none $model, fmi3SetUInt8, fmi3UInt8);
        $crate::export_fmi3!(@set_none $model, fmi3SetInt16, fmi3Int16);
        $crate::export_fmi3!(@set_none $model, fmi3SetUInt16, fmi3UInt16);
        $crate::export_fmi3!(@set_none $model, fmi3SetUInt32, fmi3UInt32);
        $crate::export_fmi3!(@values $model, fmi3SetInt64, *const fmi3Int64, set_int64::<$model>());
        $crate::export_fmi3!(@set_none $model, fmi3SetUInt64, fmi3UInt64);

        $crate::export_fmi3!(@binary $model, fmi3GetBinary, *mut usize, *mut fmi3Binary, get_none, GetOther);
        $crate::export_fmi3!(@binary $model, fmi3SetBinary, *const usize, *const fmi3Binary, set_none, SetOther);
        $crate::export_fmi3!(@clock $model, fmi3GetClock, *mut fmi3Clock, get_none, GetOther);
        $crate::export_fmi3!(@clock $model, fmi3SetClock, *const fmi3Clock, set_none, SetOther);

        $crate::export_fmi3!(@unavailable $model, fmi3GetNumberOfVariableDependencies,
            (dependent: fmi3ValueReference, nDependencies: *mut usize));
        $crate::export_fmi3!(@unavailable $model, fmi3GetVariableDependencies,
            (dependent: fmi3ValueReference, elementIndicesOfDependent: *mut usize,
             independents: *mut fmi3ValueReference, elementIndicesOfIndependents: *mut usize,
             dependencyKinds: *mut fmi3DependencyKind, nDependencies: usize));
        $crate::export_fmi3!(@unavailable $model, fmi3GetIntervalDecimal,
            (valueReferences: *const fmi3ValueReference, nValueReferences: usize,
             intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier));
        $crate::export_fmi3!(@unavailable $model, fmi3GetIntervalFraction,
            (valueReferences: *const fmi3ValueReference, nValueReferences: usize,
             counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64,
             qualifiers: *mut fmi3IntervalQualifier));
        $crate::export_fmi3!(@unavailable $model, fmi3GetShiftDecimal,
            (valueReferences: *const fmi3ValueReference, nValueReferences: usize,
             shifts: *mut fmi3Float64));
        $crate::export_fmi3!(@unavailable $model, fmi3GetShiftFraction,
            (valueReferences: *const fmi3ValueReference, nValueReferences: usize,
             counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64));
        $crate::export_fmi3!(@unavailable $model, fmi3SetIntervalDecimal,
            (valueReferences: *const fmi3ValueReference, nValueReferences: usize,
             intervals: *const fmi3Float64));
        $crate::export_fmi3!(@unavailable $model, fmi3SetIntervalFraction,
            (valueReferences: *const fmi3ValueReference, nValueReferences: usize,
             counters: *const fmi3UInt64, resolutions: *const fmi3UInt64));
        $crate::export_fmi3!(@unavailable $model, fmi3SetShiftDecimal,
            (valueReferences: *const fmi3ValueReference, nValueReferences: usize,
             shifts: *const fmi3Float64));
        $crate::export_fmi3!(@unavailable $model, fmi3SetShiftFraction,
            (valueReferences: *const fmi3ValueReference, nValueReferences: usize,
             counters: *const fmi3UInt64, resolutions: *const fmi3UInt64));
        $crate::export_fmi3!(@unavailable $model, fmi3ActivateModelPartition,
            (clockReference: fmi3ValueReference, activationTime: fmi3Float64));

        /// # Safety
        /// The FMI 3.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi3GetFMUState(
            instance: fmi3Instance,
            FMUState: *mut fmi3FMUState,
        ) -> fmi3Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::get_fmu_state::<$model>(instance, FMUState) }.into()
        }

        /// # Safety
        /// The FMI 3.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi3SetFMUState(
            instance: fmi3Instance,
            FMUState: fmi3FMUState,
        ) -> fmi3Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::set_fmu_state::<$model>(instance, FMUState) }.into()
        }

        /// # Safety
        /// The FMI 3.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi3FreeFMUState(
            instance: fmi3Instance,
            FMUState: *mut fmi3FMUState,
        ) -> fmi3Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::free_fmu_state::<$model>(instance, FMUState) }.into()
        }

        /// # Safety
        /// The FMI 3.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
            instance: fmi3Instance,
            FMUState: fmi3FMUState,
            size: *mut usize,
        ) -> fmi3Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::serialized_size::<$model>(instance, FMUState, size) }.into()
        }

        /// # Safety
        /// The FMI 3.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi3SerializeFMUState(
            instance: fmi3Instance,
            FMUState: fmi3FMUState,
            serializedState: *mut fmi3Byte,
            size: usize,
        ) -> fmi3Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::serialize::<$model>(instance, FMUState, serializedState, size) }.into()
        }

        /// # Safety
        /// The FMI 3.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi3DeserializeFMUState(
            instance: fmi3Instance,
            serializedState: *const fmi3Byte,
            size: usize,
            FMUState: *mut fmi3FMUState,
        ) -> fmi3Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::deserialize::<$model>(instance, serializedState, size, FMUState) }.into()
        }

        $crate::export_fmi3!(@partial $model, fmi3GetDirectionalDerivative, false);
        $crate::export_fmi3!(@partial $model, fmi3GetAdjointDerivative, true);

        /// # Safety
        /// The FMI 3.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
            instance: fmi3Instance,
            discreteStatesNeedUpdate: *mut fmi3Boolean,
            terminateSimulation: *mut fmi3Boolean,
            nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
            valuesOfContinuousStatesChanged: *mut fmi3Boolean,
            nextEventTimeDefined: *mut fmi3Boolean,
            nextEventTime: *mut fmi3Float64,
        ) -> fmi3Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __x::fmi3UpdateDiscreteStates::<$model>(
                    instance,
                    discreteStatesNeedUpdate,
                    terminateSimulation,
                    nominalsOfContinuousStatesChanged,
                    valuesOfContinuousStatesChanged,
                    nextEventTimeDefined,
                    nextEventTime,
                )
            }
        }

        /// # Safety
        /// The FMI 3.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
            instance: fmi3Instance,
            noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
            enterEventMode: *mut fmi3Boolean,
            terminateSimulation: *mut fmi3Boolean,
        ) -> fmi3Status {
            // the FMU keeps no history either way
            let _ = noSetFMUStatePriorToCurrentPoint;
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __x::fmi3CompletedIntegratorStep::<$model>(instance, enterEventMode, terminateSimulation)
            }
        }

        /// # Safety
        /// `instance` is NULL or an instance of this FMU.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::set_time::<$model>(instance, time) }.into()
        }

        /// # Safety
        /// The FMI 3.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi3SetContinuousStates(
            instance: fmi3Instance,
            continuousStates: *const fmi3Float64,
            nContinuousStates: usize,
        ) -> fmi3Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::set_continuous_states::<$model>(instance, continuousStates, nContinuousStates) }
                .into()
        }

        $crate::export_fmi3!(@exchange_array $model, fmi3GetContinuousStateDerivatives, GetDerivatives);
        $crate::export_fmi3!(@exchange_array $model, fmi3GetEventIndicators, GetEventIndicators);
        $crate::export_fmi3!(@exchange_array $model, fmi3GetContinuousStates, GetContinuousStates);
        $crate::export_fmi3!(@exchange_array $model, fmi3GetNominalsOfContinuousStates,
            GetNominalsOfContinuousStates);
        $crate::export_fmi3!(@number_of $model, fmi3GetNumberOfEventIndicators, GetNumberOfEventIndicators);
        $crate::export_fmi3!(@number_of $model, fmi3GetNumberOfContinuousStates, GetNumberOfContinuousStates);

        /// # Safety
        /// The FMI 3.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi3GetOutputDerivatives(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            orders: *const fmi3Int32,
            values: *mut fmi3Float64,
            nValues: usize,
        ) -> fmi3Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __x::fmi3GetOutputDerivatives::<$model>(
                    instance,
                    valueReferences,
                    nValueReferences,
                    orders,
                    values,
                    nValues,
                )
            }
        }

        /// # Safety
        /// The FMI 3.0 pointer contracts of this function.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3DoStep(
            instance: fmi3Instance,
            currentCommunicationPoint: fmi3Float64,
            communicationStepSize: fmi3Float64,
            noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
            eventHandlingNeeded: *mut fmi3Boolean,
            terminateSimulation: *mut fmi3Boolean,
            earlyReturn: *mut fmi3Boolean,
            lastSuccessfulTime: *mut fmi3Float64,
        ) -> fmi3Status {
            // the FMU keeps no history either way
            let _ = noSetFMUStatePriorToCurrentPoint;
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __x::fmi3DoStep::<$model>(
                    instance,
                    currentCommunicationPoint,
                    communicationStepSize,
                    eventHandlingNeeded,
                    terminateSimulation,
                    earlyReturn,
                    lastSuccessfulTime,
                )
            }
        }
    };

    (@simple $model:ty, $name:ident, $($call:tt)+) => {
        /// # Safety
        /// `instance` is NULL or an instance of this FMU.
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance) -> fmi3Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::simple::<$model>(instance, __Call::$($call)+) }.into()
        }
    };
    // A getter (`values: *mut T`) or setter (`*const T`): `$f::<..>(args)` names the generic
    // function and the arguments it takes between `instance` and `vr, nvr, values, nValues`.
    (@values $model:ty, $name:ident, $values:ty, $f:ident :: <$($g:ty),+> ($($arg:expr),*)) => {
        /// # Safety
        /// `instance` is NULL or an instance of this FMU; the arrays are NULL or hold
        /// `nValueReferences` and `nValues` elements.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: $values,
            nValues: usize,
        ) -> fmi3Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __f::$f::<$($g),+>(instance, $($arg,)* valueReferences, nValueReferences, values, nValues)
            }
            .into()
        }
    };
    // Binary values, which the FMU has none of: the sizes are neither read nor written.
    (@binary $model:ty, $name:ident, $sizes:ty, $values:ty, $f:ident, $call:ident) => {
        /// # Safety
        /// `instance` is NULL or an instance of this FMU; the arrays are NULL or hold
        /// `nValueReferences` and `nValues` elements.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            valueSizes: $sizes,
            values: $values,
            nValues: usize,
        ) -> fmi3Status {
            let _ = valueSizes;
            let which = __Call::$call(stringify!($name));
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __f::$f::<$model, fmi3Binary>(instance, which, valueReferences, nValueReferences, values, nValues)
            }
            .into()
        }
    };
    // Clocks, which the FMU has none of: one value per value reference.
    (@clock $model:ty, $name:ident, $values:ty, $f:ident, $call:ident) => {
        /// # Safety
        /// `instance` is NULL or an instance of this FMU; the arrays are NULL or hold
        /// `nValueReferences` elements.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: $values,
        ) -> fmi3Status {
            let which = __Call::$call(stringify!($name));
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __f::$f::<$model, fmi3Clock>(instance, which, valueReferences, nValueReferences, values, nValueReferences)
            }
            .into()
        }
    };
    (@get_none $model:ty, $name:ident, $t:ty) => {
        $crate::export_fmi3!(@values $model, $name, *mut $t,
            get_none::<$model, $t>(__Call::GetOther(stringify!($name))));
    };
    (@set_none $model:ty, $name:ident, $t:ty) => {
        $crate::export_fmi3!(@values $model, $name, *const $t,
            set_none::<$model, $t>(__Call::SetOther(stringify!($name))));
    };
    // A function of a capability the FMU does not have: its arguments are not read.
    (@unavailable $model:ty, $name:ident, ($($arg:ident : $t:ty),*)) => {
        /// # Safety
        /// `instance` is NULL or an instance of this FMU; the other arguments are not read.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $t),*) -> fmi3Status {
            let _ = ($($arg,)*);
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::simple::<$model>(instance, __Call::Unavailable(stringify!($name))) }.into()
        }
    };
    (@partial $model:ty, $name:ident, $adjoint:expr) => {
        /// # Safety
        /// `instance` is NULL or an instance of this FMU; the arrays are NULL or hold
        /// `nUnknowns`, `nKnowns`, `nSeed` and `nSensitivity` elements.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            unknowns: *const fmi3ValueReference,
            nUnknowns: usize,
            knowns: *const fmi3ValueReference,
            nKnowns: usize,
            seed: *const fmi3Float64,
            nSeed: usize,
            sensitivity: *mut fmi3Float64,
            nSensitivity: usize,
        ) -> fmi3Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe {
                __f::partial_derivatives::<$model>(
                    instance,
                    $adjoint,
                    unknowns,
                    nUnknowns,
                    knowns,
                    nKnowns,
                    seed,
                    nSeed,
                    sensitivity,
                    nSensitivity,
                )
            }
            .into()
        }
    };
    (@exchange_array $model:ty, $name:ident, $call:ident) => {
        /// # Safety
        /// `instance` is NULL or an instance of this FMU; the array is NULL or holds `n` values.
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, values: *mut fmi3Float64, n: usize) -> fmi3Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __f::exchange_array::<$model>(instance, __Call::$call, values, n) }.into()
        }
    };
    (@number_of $model:ty, $name:ident, $call:ident) => {
        /// # Safety
        /// `instance` is NULL or an instance of this FMU; `n` is NULL or valid for one size.
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, n: *mut usize) -> fmi3Status {
            // SAFETY: the caller keeps this function's contract, which is the generic one's.
            unsafe { __x::number_of::<$model>(instance, __Call::$call, n) }
        }
    };
}

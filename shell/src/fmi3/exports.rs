//! The functions of the FMI 3.0 API whose C signatures are FMI 3.0's own, generic over the
//! model; the others are the neutral ones of [`crate::ffi`]. [`export_fmi3!`](crate::export_fmi3)
//! makes the `extern "C"` symbols of one FMU's binary from both.

// Parameter names as in the FMI header, so the signatures read like fmi3Functions.h.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::types::*;
use crate::call::Call;
use crate::error::CallError;
use crate::ffi::{self, call, out, string, Instantiation};
use crate::instance::Instance;
use crate::logger::Callback;
use crate::model::Model;
use crate::status::{Standard, Status};
use std::ffi::c_char;

/// The functions an FMI 3.0 binary exports, and nothing else: the 75 of `fmi3Functions.h`.
/// Packaging checks every platform's binary against this list.
pub const EXPORTS: [&str; 75] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];

pub fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

fn callback(env: fmi3InstanceEnvironment, logMessage: fmi3LogMessageCallback) -> Callback {
    logMessage.map_or(Callback::None, |cb| Callback::Fmi3(cb, env))
}

pub unsafe fn fmi3InstantiateModelExchange<M: Model>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    ffi::instantiate::<M>(Instantiation {
        standard: Standard::Fmi3,
        function: "fmi3InstantiateModelExchange",
        // SAFETY: the strings are NULL or valid during the call (the FMI contract).
        name: unsafe { string(instanceName) },
        // SAFETY: as above.
        token: unsafe { string(instantiationToken) },
        callback: callback(instanceEnvironment, logMessage),
        refused: None,
        exchange: if M::MODEL_EXCHANGE.is_some() {
            Ok(true)
        } else {
            Err("this FMU has no <ModelExchange>: instantiate it for co-simulation".into())
        },
        logging_on: loggingOn != FMI3_FALSE,
        event_mode: false,
        early_return: false,
    })
}

#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3InstantiateCoSimulation<M: Model>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    // With Event Mode and early returns allowed, fmi3DoStep ends at each located event; else
    // every event is handled inside the step, which never returns early.
    let event_mode = eventModeUsed != FMI3_FALSE;
    let refused = if event_mode && !M::EVENT_MODE {
        Some("eventModeUsed = true, but hasEventMode=\"false\": this FMU handles its events inside fmi3DoStep".into())
    } else if nRequiredIntermediateVariables > 0 {
        Some(format!(
            "{nRequiredIntermediateVariables} required intermediate variables, but the FMU has no intermediate update (providesIntermediateUpdate=\"false\")"
        ))
    } else {
        None
    };
    ffi::instantiate::<M>(Instantiation {
        standard: Standard::Fmi3,
        function: "fmi3InstantiateCoSimulation",
        // SAFETY: the strings are NULL or valid during the call (the FMI contract).
        name: unsafe { string(instanceName) },
        // SAFETY: as above.
        token: unsafe { string(instantiationToken) },
        callback: callback(instanceEnvironment, logMessage),
        refused,
        exchange: Ok(false),
        logging_on: loggingOn != FMI3_FALSE,
        event_mode,
        early_return: earlyReturnAllowed != FMI3_FALSE,
    })
}

pub unsafe fn fmi3InstantiateScheduledExecution<M: Model>(
    instanceName: fmi3String,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    ffi::instantiate::<M>(Instantiation {
        standard: Standard::Fmi3,
        function: "fmi3InstantiateScheduledExecution",
        // SAFETY: the string is NULL or valid during the call (the FMI contract).
        name: unsafe { string(instanceName) },
        token: None,
        callback: callback(instanceEnvironment, logMessage),
        refused: Some("the FMU has no <ScheduledExecution>".into()),
        exchange: Ok(false),
        logging_on: false,
        event_mode: false,
        early_return: false,
    })
}

pub unsafe fn fmi3EnterInitializationMode<M: Model>(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    let f = |inst: &mut Instance<M>| {
        // FMI 3.0 sets up the experiment here; a clamped tolerance still answers Warning.
        let setup = inst.setup_experiment(
            (toleranceDefined != FMI3_FALSE).then_some(tolerance),
            startTime,
            (stopTimeDefined != FMI3_FALSE).then_some(stopTime),
        )?;
        Ok(setup.max(inst.enter_initialization_mode()?))
    };
    // SAFETY: instance is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(instance, Call::EnterInitializationMode, f) }.into()
}

pub unsafe fn fmi3UpdateDiscreteStates<M: Model>(
    instance: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::NewDiscreteStates)?;
        // SAFETY: each is NULL or valid for one value (the FMI contract).
        let (update, stop, nominals, values, defined, next) = unsafe {
            (
                out(discreteStatesNeedUpdate, "discreteStatesNeedUpdate")?,
                out(terminateSimulation, "terminateSimulation")?,
                out(
                    nominalsOfContinuousStatesChanged,
                    "nominalsOfContinuousStatesChanged",
                )?,
                out(
                    valuesOfContinuousStatesChanged,
                    "valuesOfContinuousStatesChanged",
                )?,
                out(nextEventTimeDefined, "nextEventTimeDefined")?,
                out(nextEventTime, "nextEventTime")?,
            )
        };
        let u = inst.new_discrete_states()?;
        *update = FMI3_FALSE;
        *stop = u8::from(u.terminate);
        *nominals = u8::from(u.nominals_changed);
        *values = u8::from(u.states_changed);
        *defined = u8::from(u.next_event_time.is_some());
        *next = u.next_event_time.unwrap_or(0.0);
        Ok(Status::Ok)
    };
    // SAFETY: instance is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(instance, Call::NewDiscreteStates, f) }.into()
}

pub unsafe fn fmi3CompletedIntegratorStep<M: Model>(
    instance: fmi3Instance,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::CompletedIntegratorStep)?;
        // SAFETY: both are NULL or valid for one fmi3Boolean (the FMI contract).
        let (event, stop) = unsafe {
            (
                out(enterEventMode, "enterEventMode")?,
                out(terminateSimulation, "terminateSimulation")?,
            )
        };
        *event = u8::from(inst.completed_integrator_step()?);
        *stop = FMI3_FALSE;
        Ok(Status::Ok)
    };
    // SAFETY: instance is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(instance, Call::CompletedIntegratorStep, f) }.into()
}

/// `fmi3GetNumberOfContinuousStates` and `fmi3GetNumberOfEventIndicators`.
pub unsafe fn number_of<M: Model>(
    instance: fmi3Instance,
    which: Call,
    n: *mut usize,
) -> fmi3Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(which)?;
        // SAFETY: n is NULL or valid for one size_t (the FMI contract).
        let n = unsafe { out(n, "the number") }?;
        let sizes =
            M::MODEL_EXCHANGE.ok_or(CallError::Unsupported("this FMU has no <ModelExchange>"))?;
        *n = if which == Call::GetNumberOfEventIndicators {
            sizes.indicators
        } else {
            sizes.states
        };
        Ok(Status::Ok)
    };
    // SAFETY: instance is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(instance, which, f) }.into()
}

/// `fmi3GetOutputDerivatives`: as FMI 2.0's, with the number of values checked.
pub unsafe fn fmi3GetOutputDerivatives<M: Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    if nValues != nValueReferences {
        let f = |inst: &mut Instance<M>| {
            inst.require(Call::GetRealOutputDerivatives)?;
            Err(CallError::Argument(format!(
                "nValues = {nValues}, expected {nValueReferences}: one derivative per value reference"
            ))
            .into())
        };
        // SAFETY: instance is NULL or an instance of this FMU (the FMI contract).
        return unsafe { call(instance, Call::GetRealOutputDerivatives, f) }.into();
    }
    // SAFETY: the caller keeps the FMI contract, which is the neutral function's.
    unsafe {
        ffi::output_derivatives::<M>(instance, valueReferences, nValueReferences, orders, values)
    }
    .into()
}

/// `fmi3DoStep`: the step as FMI 2.0's, its outcome in the four flags. With Event Mode and
/// early returns allowed, a step that ends at a located event says so in both
/// `eventHandlingNeeded` and `earlyReturn`, with the event's time in `lastSuccessfulTime`;
/// otherwise the step handles its events and reaches its end. After a discarded step
/// `lastSuccessfulTime` is where the FMU stays, and `terminateSimulation` says whether
/// nothing can go on from there. A step that needs no solver step, with nothing to log,
/// takes FMI 2.0's quick path ([`Instance::step_quietly`]) and writes the flags of a whole
/// step.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub unsafe fn fmi3DoStep<M: Model>(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let flags = [eventHandlingNeeded, terminateSimulation, earlyReturn];
    if flags.iter().all(|f| !f.is_null()) && !lastSuccessfulTime.is_null() {
        let step = |inst: &mut Instance<M>| {
            if !inst.step_quietly(currentCommunicationPoint, communicationStepSize) {
                return false;
            }
            // SAFETY: each is non-NULL and valid for one value (the FMI contract).
            unsafe {
                *eventHandlingNeeded = 0;
                *earlyReturn = 0;
                *terminateSimulation = u8::from(inst.core.terminated);
                *lastSuccessfulTime = inst.core.last_successful_time;
            }
            true
        };
        // SAFETY: instance is NULL or an instance of this FMU (the FMI contract).
        let quiet = unsafe { ffi::quick::<M>(instance, step) };
        if quiet {
            return fmi3Status::OK;
        }
    }
    // SAFETY: the caller keeps this function's contract.
    unsafe {
        do_step_checked::<M>(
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

/// [`fmi3DoStep`] the whole way.
///
/// # Safety
/// As for [`fmi3DoStep`].
#[allow(clippy::too_many_arguments)]
#[inline(never)]
unsafe fn do_step_checked<M: Model>(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let f = |inst: &mut Instance<M>| {
        // SAFETY: each is NULL or valid for one value (the FMI contract).
        let (event, stop, early, last) = unsafe {
            (
                out(eventHandlingNeeded, "eventHandlingNeeded")?,
                out(terminateSimulation, "terminateSimulation")?,
                out(earlyReturn, "earlyReturn")?,
                out(lastSuccessfulTime, "lastSuccessfulTime")?,
            )
        };
        let r = inst.do_step(currentCommunicationPoint, communicationStepSize);
        *event = u8::from(inst.returned_early);
        *early = u8::from(inst.returned_early);
        *stop = u8::from(inst.core.terminated);
        *last = inst.core.last_successful_time;
        r
    };
    // SAFETY: instance is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(instance, Call::DoStep, f) }.into()
}

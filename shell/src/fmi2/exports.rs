//! The functions of the FMI 2.0 API whose C signatures are FMI 2.0's own, generic over the
//! model; the others are the neutral ones of [`crate::ffi`]. [`export_fmi2!`](crate::export_fmi2)
//! makes the `extern "C"` symbols of one FMU's binary from both.

// Parameter names as in the FMI header, so the signatures read like fmi2Functions.h.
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

/// The functions an FMU's binary exports, and nothing else: the 44 of the FMI 2.0 API
/// (`fmi2FunctionTypes.h`: common, co-simulation and model-exchange parts). Packaging checks
/// every platform's binary against this list.
pub const EXPORTS: [&str; 44] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetDebugLogging",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

pub fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

pub fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

pub unsafe fn fmi2Instantiate<M: Model>(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    functions: *const fmi2CallbackFunctions,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: the importer's struct, valid during this call; copied, as it may go after.
    let callbacks = unsafe { functions.as_ref() }.copied();
    let callback = match callbacks {
        Some(fmi2CallbackFunctions {
            logger: Some(cb),
            componentEnvironment,
            ..
        }) => Callback::Fmi2(cb, componentEnvironment),
        _ => Callback::None,
    };
    let exchange = match fmuType {
        FMI2_COSIMULATION => Ok(false),
        FMI2_MODEL_EXCHANGE if M::MODEL_EXCHANGE.is_some() => Ok(true),
        _ if M::MODEL_EXCHANGE.is_some() => Err(format!(
            "fmuType = {fmuType}, expected fmi2ModelExchange ({FMI2_MODEL_EXCHANGE}) or fmi2CoSimulation ({FMI2_COSIMULATION})"
        )),
        _ => Err(format!(
            "fmuType = {fmuType}, but this FMU supports only fmi2CoSimulation ({FMI2_COSIMULATION})"
        )),
    };
    ffi::instantiate::<M>(Instantiation {
        standard: Standard::Fmi2,
        function: "fmi2Instantiate",
        // SAFETY: instanceName and fmuGUID are NULL or strings valid during the call.
        name: unsafe { string(instanceName) },
        // SAFETY: as above.
        token: unsafe { string(fmuGUID) },
        callback,
        refused: callbacks
            .is_none()
            .then(|| "the callback functions are NULL".into()),
        exchange,
        logging_on: loggingOn != FMI2_FALSE,
        event_mode: false,
        early_return: false,
    })
}

pub unsafe fn fmi2SetupExperiment<M: Model>(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        inst.setup_experiment(
            (toleranceDefined != FMI2_FALSE).then_some(tolerance),
            startTime,
            (stopTimeDefined != FMI2_FALSE).then_some(stopTime),
        )
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SetupExperiment, f) }.into()
}

pub unsafe fn fmi2NewDiscreteStates<M: Model>(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::NewDiscreteStates)?;
        // SAFETY: info is NULL or valid for one fmi2EventInfo (the FMI contract).
        let info = unsafe { out(info, "fmi2EventInfo") }?;
        let u = inst.new_discrete_states()?;
        let b = |x: bool| if x { FMI2_TRUE } else { FMI2_FALSE };
        *info = fmi2EventInfo {
            newDiscreteStatesNeeded: FMI2_FALSE,
            terminateSimulation: b(u.terminate),
            nominalsOfContinuousStatesChanged: b(u.nominals_changed),
            valuesOfContinuousStatesChanged: b(u.states_changed),
            nextEventTimeDefined: b(u.next_event_time.is_some()),
            nextEventTime: u.next_event_time.unwrap_or(0.0),
        };
        Ok(Status::Ok)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::NewDiscreteStates, f) }.into()
}

pub unsafe fn fmi2CompletedIntegratorStep<M: Model>(
    c: fmi2Component,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::CompletedIntegratorStep)?;
        // SAFETY: both are NULL or valid for one fmi2Boolean (the FMI contract).
        let (event, stop) = unsafe {
            (
                out(enterEventMode, "enterEventMode")?,
                out(terminateSimulation, "terminateSimulation")?,
            )
        };
        let e = inst.completed_integrator_step()?;
        *event = if e { FMI2_TRUE } else { FMI2_FALSE };
        *stop = FMI2_FALSE;
        Ok(Status::Ok)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::CompletedIntegratorStep, f) }.into()
}

/// `fmi2SetRealInputDerivatives`: fine for no variables.
pub unsafe fn input_derivatives<M: Model>(c: fmi2Component, nvr: usize) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::SetRealInputDerivatives)?;
        if nvr == 0 {
            return Ok(Status::Ok);
        }
        Err(CallError::Unsupported(
            "canInterpolateInputs=\"false\": inputs are held over each step",
        )
        .into())
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SetRealInputDerivatives, f) }.into()
}

#[inline(always)]
pub unsafe fn fmi2DoStep<M: Model>(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
) -> fmi2Status {
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    let quiet = unsafe {
        ffi::quick::<M>(c, |inst| {
            inst.step_quietly(currentCommunicationPoint, communicationStepSize)
        })
    };
    if quiet {
        return fmi2Status::OK;
    }
    // SAFETY: as above.
    unsafe { do_step_checked::<M>(c, currentCommunicationPoint, communicationStepSize) }
}

/// [`fmi2DoStep`] the whole way.
///
/// # Safety
/// As for [`fmi2DoStep`].
#[inline(never)]
unsafe fn do_step_checked<M: Model>(c: fmi2Component, tc: fmi2Real, h: fmi2Real) -> fmi2Status {
    let f = |inst: &mut Instance<M>| inst.do_step(tc, h);
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::DoStep, f) }.into()
}

/// `fmi2GetStatus`, `fmi2GetIntegerStatus` and `fmi2GetStringStatus`: none is available.
pub unsafe fn status_none<M: Model>(
    c: fmi2Component,
    which: Call,
    s: fmi2StatusKind,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| inst.status_other(which, s);
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, which, f) }.into()
}

pub unsafe fn fmi2GetRealStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        // SAFETY: value is NULL or valid for one fmi2Real (the FMI contract).
        let value = unsafe { out(value, "value") }?;
        let last = inst.core.last_successful_time;
        let known = (FMI2_LAST_SUCCESSFUL_TIME, "fmi2LastSuccessfulTime");
        *value = inst.status_kind(Call::GetRealStatus, s, known, last)?;
        Ok(Status::Ok)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::GetRealStatus, f) }.into()
}

pub unsafe fn fmi2GetBooleanStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        // SAFETY: value is NULL or valid for one fmi2Boolean (the FMI contract).
        let value = unsafe { out(value, "value") }?;
        let known = (FMI2_TERMINATED, "fmi2Terminated");
        let terminated = inst.core.terminated;
        *value = if inst.status_kind(Call::GetBooleanStatus, s, known, terminated)? {
            FMI2_TRUE
        } else {
            FMI2_FALSE
        };
        Ok(Status::Ok)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::GetBooleanStatus, f) }.into()
}

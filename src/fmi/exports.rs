//! The 34 functions of the FMI 2.0 co-simulation API, with the exact header signatures.
//!
//! Each one checks its pointers, turns C arguments into Rust values and calls the instance
//! inside `catch_unwind`: a panic becomes `fmi2Error` with a log line, and leaves the instance
//! usable only for `fmi2Reset` and `fmi2FreeInstance`; other instances are unaffected.

// Parameter names as in the FMI header, so the signatures read like fmi2Functions.h.
#![allow(non_snake_case)]

use super::fmustate::{self, FmuState, TAG};
use super::instance::{allowed, Instance};
use super::logger::{Logger, CATEGORIES};
use super::types::*;
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// What an `fmi2Component` points to; the tag comes first so that it can be checked alone.
#[repr(C)]
struct Component {
    tag: u64,
    inst: Instance,
}

const COMPONENT_TAG: u64 = 0x5056_414c_5645_4649;

/// The instance behind `c`, or `None` for NULL or a pointer that is not one of ours.
///
/// # Safety
/// `c` is NULL or a pointer returned by `fmi2Instantiate` and not yet freed.
unsafe fn component<'a>(c: fmi2Component) -> Option<&'a mut Component> {
    if c.is_null() {
        return None;
    }
    // Read the tag alone before forming a reference to the whole struct, so that a foreign
    // pointer is refused without reading beyond its first word.
    // SAFETY: by the contract above, c points to at least a u64 (our tag comes first).
    let tag = unsafe { c.cast::<u64>().read_unaligned() };
    if tag != COMPONENT_TAG {
        return None;
    }
    // SAFETY: the tag says c is a live Component made by fmi2Instantiate.
    Some(unsafe { &mut *c.cast::<Component>() })
}

/// Run `f` on the instance behind `c`, catching panics.
///
/// # Safety
/// As for [`component`].
unsafe fn call<F>(c: fmi2Component, name: &str, f: F) -> fmi2Status
where
    F: FnOnce(&mut Instance) -> super::instance::Outcome,
{
    // SAFETY: forwarded contract.
    let Some(comp) = (unsafe { component(c) }) else {
        return fmi2Status::Error;
    };
    let inst = &mut comp.inst;
    inst.logger.defer();
    let status = match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(r) => inst.finish(name, r),
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            inst.poisoned = true;
            inst.logger.status(
                fmi2Status::Error,
                &format!("{name}: internal error ({what}); the instance now accepts only fmi2Reset and fmi2FreeInstance"),
            );
            fmi2Status::Error
        }
    };
    // The messages go out after the last use of the instance: an importer that calls back
    // into it from its logger finds it free.
    if let Some((target, messages)) = inst.logger.release() {
        target.send(messages);
    }
    status
}

/// A slice from a C array; an empty one for `n == 0` whatever the pointer.
///
/// # Safety
/// For `n > 0`, `p` is NULL or points to `n` valid elements.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], (fmi2Status, String)> {
    if n == 0 {
        return Ok(&[]);
    }
    check_count(n, what)?;
    if p.is_null() {
        return Err((
            fmi2Status::Error,
            format!("{what} is NULL but {n} elements were announced"),
        ));
    }
    // SAFETY: non-NULL with n elements by the contract.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// Arrays longer than any importer needs (every variable a thousand times over) are refused
/// before anything is read: a count like 2^40 is a bug of the caller, not a request.
const MAX_ELEMENTS: usize = 1 << 20;

fn check_count(n: usize, what: &str) -> Result<(), (fmi2Status, String)> {
    if n > MAX_ELEMENTS {
        return Err((
            fmi2Status::Error,
            format!("{n} elements announced for {what}; at most {MAX_ELEMENTS} are accepted"),
        ));
    }
    Ok(())
}

/// # Safety
/// As for [`slice`], for writing.
unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], (fmi2Status, String)> {
    if n == 0 {
        return Ok(&mut []);
    }
    check_count(n, what)?;
    if p.is_null() {
        return Err((
            fmi2Status::Error,
            format!("{what} is NULL but {n} elements were announced"),
        ));
    }
    // SAFETY: non-NULL with n elements by the contract.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

fn not_supported(inst: &Instance, call: &str, why: &str) -> super::instance::Outcome {
    inst.require(call, allowed::FMU_STATE)?;
    Err((fmi2Status::Error, format!("{call} is not supported: {why}")))
}

// ---------------------------------------------------------------------------------------------
// Inquiry and instance lifecycle

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// Called by an FMI importer with the standard's pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let _ = (fmuResourceLocation, visible); // the FMU needs no resources and has no window
    let r = catch_unwind(AssertUnwindSafe(|| {
        // The callback struct is only valid during this call: copy it.
        let callbacks = if functions.is_null() {
            None
        } else {
            // SAFETY: non-NULL pointer to the importer's struct, valid during the call.
            Some(unsafe { *functions })
        };
        let (cb, env) = callbacks.map_or((None, std::ptr::null_mut()), |f| {
            (f.logger, f.componentEnvironment)
        });
        let name = if instanceName.is_null() {
            None
        } else {
            // SAFETY: a NUL-terminated string valid during the call; copied below.
            Some(unsafe { CStr::from_ptr(instanceName) }.to_owned())
        };
        let shown = name.clone().unwrap_or_else(|| c"(no name)".to_owned());
        let logger = Logger::new(cb, env, shown);
        let fail = |msg: String| -> fmi2Component {
            logger.status(fmi2Status::Error, &format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        };
        let Some(name) = name else {
            return fail("instanceName is NULL".into());
        };
        if name.to_bytes().iter().all(u8::is_ascii_whitespace) {
            return fail("instanceName is empty".into());
        }
        if functions.is_null() {
            return fail("the callback functions are NULL".into());
        }
        if fmuType != FMI2_COSIMULATION {
            return fail(format!(
                "fmuType = {fmuType}, but this FMU supports only fmi2CoSimulation ({FMI2_COSIMULATION})"
            ));
        }
        let mut inst = Instance::new(Logger::new(cb, env, name));
        let guid = if fmuGUID.is_null() {
            String::new()
        } else {
            // SAFETY: NUL-terminated string valid during the call.
            unsafe { CStr::from_ptr(fmuGUID) }
                .to_string_lossy()
                .into_owned()
        };
        if guid != inst.guid() {
            return fail(format!(
                "fmuGUID = \"{guid}\", expected \"{}\"",
                inst.guid()
            ));
        }
        if loggingOn != FMI2_FALSE {
            inst.logger.set_debug(true, None);
        }
        inst.logger.fix_initial();
        Box::into_raw(Box::new(Component {
            tag: COMPONENT_TAG,
            inst,
        }))
        .cast()
    }));
    r.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` is NULL or an instance of this FMU, not used again afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: contract above.
    if unsafe { component(c) }.is_some() {
        let _ = catch_unwind(AssertUnwindSafe(|| {
            // SAFETY: c came from Box::into_raw in fmi2Instantiate.
            let mut b = unsafe { Box::from_raw(c.cast::<Component>()) };
            b.tag = 0;
            drop(b);
        }));
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2SetDebugLogging", |inst| {
            if inst.poisoned {
                inst.require("fmi2SetDebugLogging", &[])?;
            }
            let cats = slice(categories, nCategories, "categories")?;
            let on = loggingOn != FMI2_FALSE;
            if cats.is_empty() {
                inst.logger.set_debug(on, None);
                return Ok(fmi2Status::OK);
            }
            let mut names = Vec::with_capacity(cats.len());
            for p in cats {
                if p.is_null() {
                    return Err((fmi2Status::Error, "a category name is NULL".into()));
                }
                names.push(CStr::from_ptr(*p).to_string_lossy().into_owned());
            }
            let unknown = inst.logger.set_debug(on, Some(&names));
            if unknown.is_empty() {
                return Ok(fmi2Status::OK);
            }
            let known: Vec<&str> = CATEGORIES.iter().map(|c| c.0).collect();
            Err((
                fmi2Status::Warning,
                format!(
                    "unknown log categories {unknown:?} ignored; the FMU has {}",
                    known.join(", ")
                ),
            ))
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2SetupExperiment", |inst| {
            inst.setup_experiment(
                (toleranceDefined != FMI2_FALSE).then_some(tolerance),
                startTime,
                (stopTimeDefined != FMI2_FALSE).then_some(stopTime),
            )
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2EnterInitializationMode", |i| {
            i.enter_initialization_mode()
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2ExitInitializationMode", |i| {
            i.exit_initialization_mode()
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe { call(c, "fmi2Terminate", |i| i.terminate()) }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe { call(c, "fmi2Reset", |i| i.reset()) }
}

// ---------------------------------------------------------------------------------------------
// Getting and setting values

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2GetReal", |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let out = slice_mut(value, nvr, "value")?;
            inst.get_real(vrs, out)
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2GetInteger", |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let out = slice_mut(value, nvr, "value")?;
            inst.get_integer(vrs, out)
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2GetBoolean", |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            slice_mut(value, nvr, "value")?;
            inst.get_other("fmi2GetBoolean", vrs)
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2GetString", |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            slice_mut(value, nvr, "value")?;
            inst.get_other("fmi2GetString", vrs)
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2SetReal", |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let vals = slice(value, nvr, "value")?;
            #[cfg(feature = "panic-injection")]
            if vrs.contains(&PANIC_VR) {
                #[allow(clippy::panic)]
                {
                    panic!("panic injected through value reference {PANIC_VR}");
                }
            }
            inst.set_real(vrs, vals)
        })
    }
}

/// With the `panic-injection` feature, setting this value reference panics inside the FMU.
#[cfg(feature = "panic-injection")]
pub const PANIC_VR: fmi2ValueReference = 0xDEAD;

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2SetInteger", |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            slice(value, nvr, "value")?;
            inst.set_other("fmi2SetInteger", vrs)
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2SetBoolean", |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            slice(value, nvr, "value")?;
            inst.set_other("fmi2SetBoolean", vrs)
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2SetString", |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            slice(value, nvr, "value")?;
            inst.set_other("fmi2SetString", vrs)
        })
    }
}

// ---------------------------------------------------------------------------------------------
// FMU states

/// # Safety
/// `p` is NULL or a pointer handed out by this FMU's state functions and not yet freed.
unsafe fn fmu_state<'a>(p: fmi2FMUstate) -> Result<&'a mut FmuState, (fmi2Status, String)> {
    if p.is_null() {
        return Err((fmi2Status::Error, "FMUstate is NULL".into()));
    }
    // SAFETY: contract above; only the leading tag is read before the type is known.
    let tag = unsafe { p.cast::<u64>().read_unaligned() };
    if tag != TAG {
        return Err((
            fmi2Status::Error,
            "FMUstate was not made by this FMU".into(),
        ));
    }
    // SAFETY: the tag says p is an FmuState handed out by this FMU.
    Ok(unsafe { &mut *p.cast::<FmuState>() })
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2GetFMUstate", |inst| {
            inst.require("fmi2GetFMUstate", allowed::FMU_STATE)?;
            if FMUstate.is_null() {
                return Err((fmi2Status::Error, "the FMUstate pointer is NULL".into()));
            }
            if (*FMUstate).is_null() {
                *FMUstate = Box::into_raw(Box::new(FmuState {
                    tag: TAG,
                    core: inst.core.clone(),
                }))
                .cast();
            } else {
                fmu_state(*FMUstate)?.core = inst.core.clone();
            }
            Ok(fmi2Status::OK)
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2SetFMUstate", |inst| {
            inst.require("fmi2SetFMUstate", allowed::FMU_STATE)?;
            inst.set_core(fmu_state(FMUstate)?.core.clone());
            Ok(fmi2Status::OK)
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2FreeFMUstate", |inst| {
            // Even a poisoned instance frees the importer's saved states: they would leak.
            if !inst.poisoned {
                inst.require("fmi2FreeFMUstate", allowed::FMU_STATE)?;
            }
            if FMUstate.is_null() || (*FMUstate).is_null() {
                return Ok(fmi2Status::OK);
            }
            let s = fmu_state(*FMUstate)?;
            s.tag = 0;
            drop(Box::from_raw((*FMUstate).cast::<FmuState>()));
            *FMUstate = std::ptr::null_mut();
            Ok(fmi2Status::OK)
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2SerializedFMUstateSize", |inst| {
            inst.require("fmi2SerializedFMUstateSize", allowed::FMU_STATE)?;
            if size.is_null() {
                return Err((fmi2Status::Error, "size is NULL".into()));
            }
            *size = fmustate::serialize(&fmu_state(FMUstate)?.core, inst.guid()).len();
            Ok(fmi2Status::OK)
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2SerializeFMUstate", |inst| {
            inst.require("fmi2SerializeFMUstate", allowed::FMU_STATE)?;
            let bytes = fmustate::serialize(&fmu_state(FMUstate)?.core, inst.guid());
            if size < bytes.len() {
                return Err((
                    fmi2Status::Error,
                    format!(
                        "buffer of {size} bytes is too small, expected {}",
                        bytes.len()
                    ),
                ));
            }
            let out = slice_mut(serializedState.cast::<u8>(), bytes.len(), "serializedState")?;
            out.copy_from_slice(&bytes);
            Ok(fmi2Status::OK)
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2DeSerializeFMUstate", |inst| {
            inst.require("fmi2DeSerializeFMUstate", allowed::FMU_STATE)?;
            if FMUstate.is_null() {
                return Err((fmi2Status::Error, "the FMUstate pointer is NULL".into()));
            }
            let bytes = slice(serializedState.cast::<u8>(), size, "serializedState")?;
            let core = fmustate::deserialize(bytes, inst.guid())
                .map_err(|e| (fmi2Status::Error, format!("refused: {e}")))?;
            if (*FMUstate).is_null() {
                *FMUstate = Box::into_raw(Box::new(FmuState { tag: TAG, core })).cast();
            } else {
                fmu_state(*FMUstate)?.core = core;
            }
            Ok(fmi2Status::OK)
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    let _ = (
        vUnknown_ref,
        nUnknown,
        vKnown_ref,
        nKnown,
        dvKnown,
        dvUnknown,
    );
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2GetDirectionalDerivative", |inst| {
            not_supported(
                inst,
                "fmi2GetDirectionalDerivative",
                "providesDirectionalDerivative=\"false\"",
            )
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Co-simulation

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    let _ = (vr, order, value);
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2SetRealInputDerivatives", |inst| {
            inst.require("fmi2SetRealInputDerivatives", allowed::INPUT_DERIVATIVES)?;
            if nvr == 0 {
                return Ok(fmi2Status::OK);
            }
            not_supported(
                inst,
                "fmi2SetRealInputDerivatives",
                "canInterpolateInputs=\"false\": inputs are held over each step",
            )
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let _ = (vr, order, value);
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2GetRealOutputDerivatives", |inst| {
            inst.require("fmi2GetRealOutputDerivatives", allowed::OUTPUT_DERIVATIVES)?;
            if nvr == 0 {
                return Ok(fmi2Status::OK);
            }
            not_supported(
                inst,
                "fmi2GetRealOutputDerivatives",
                "maxOutputDerivativeOrder=\"0\"",
            )
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint; // the FMU keeps no history either way
                                              // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2DoStep", |inst| {
            inst.do_step(currentCommunicationPoint, communicationStepSize)
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2CancelStep", |inst| {
            not_supported(
                inst,
                "fmi2CancelStep",
                "canRunAsynchronuously=\"false\": fmi2DoStep never returns fmi2Pending",
            )
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    let _ = value;
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2GetStatus", |inst| {
            inst.status_other("fmi2GetStatus", s)
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2GetRealStatus", |inst| {
            if value.is_null() {
                return Err((fmi2Status::Error, "value is NULL".into()));
            }
            *value = inst.status_real(s)?;
            Ok(fmi2Status::OK)
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    let _ = value;
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2GetIntegerStatus", |inst| {
            inst.status_other("fmi2GetIntegerStatus", s)
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2GetBooleanStatus", |inst| {
            if value.is_null() {
                return Err((fmi2Status::Error, "value is NULL".into()));
            }
            *value = if inst.status_boolean(s)? {
                FMI2_TRUE
            } else {
                FMI2_FALSE
            };
            Ok(fmi2Status::OK)
        })
    }
}

/// # Safety
/// FMI pointer contracts.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    let _ = value;
    // SAFETY: contracts forwarded.
    unsafe {
        call(c, "fmi2GetStringStatus", |inst| {
            inst.status_other("fmi2GetStringStatus", s)
        })
    }
}

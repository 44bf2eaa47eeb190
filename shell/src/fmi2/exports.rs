//! The 44 functions of the FMI 2.0 API (co-simulation and model exchange), written once for every model: each
//! `fmi2X` here is generic over the model, and [`export_fmi2!`](crate::export_fmi2) makes the
//! `extern "C"` symbols of one FMU's binary from them.
//!
//! Each one checks its pointers, turns C arguments into Rust values and calls the instance
//! inside `catch_unwind`: a panic becomes `fmi2Error` with a log line, and leaves the instance
//! usable only for `fmi2Reset` and `fmi2FreeInstance`; other instances are unaffected.

// Parameter names as in the FMI header, so the signatures read like fmi2Functions.h.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use crate::call::Call;
use crate::error::{CallError, Fail};
use crate::instance::{Instance, Outcome};
use crate::logger::Logger;
use crate::model::Model;
use crate::state::{self, FmuState};
use crate::types::*;
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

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

/// With the `panic-injection` feature, setting this value reference panics inside the FMU.
#[cfg(feature = "panic-injection")]
pub const PANIC_VR: fmi2ValueReference = 0xDEAD;

/// FNV-1a of a name, at compile time: tags that tell one model's pointers from another's.
// A const fn cannot use `get`; the index stays below the length by the loop condition.
#[allow(clippy::indexing_slicing)]
const fn tag_of(name: &str, salt: u64) -> u64 {
    let b = name.as_bytes();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325 ^ salt;
    let mut i = 0;
    while i < b.len() {
        h ^= b[i] as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
        i += 1;
    }
    h
}

/// What an `fmi2Component` points to; the tag comes first so that it can be checked alone.
#[repr(C)]
struct Component<M: Model> {
    tag: u64,
    inst: Instance<M>,
}

impl<M: Model> Component<M> {
    const TAG: u64 = tag_of(M::INFO.identifier, 0x5056_414c_5645_4649);
}

const fn state_tag<M: Model>() -> u64 {
    tag_of(M::INFO.identifier, state::TAG)
}

type Failure<M> = Fail<<M as Model>::Error>;

/// The instance behind `c`, or `None` for NULL or a pointer that is not one of ours.
///
/// # Safety
/// `c` is NULL or a pointer returned by `fmi2Instantiate` and not yet freed.
unsafe fn component<'a, M: Model>(c: fmi2Component) -> Option<&'a mut Component<M>> {
    if c.is_null() {
        return None;
    }
    // Read the tag alone before forming a reference to the whole struct, so that a foreign
    // pointer is refused without reading beyond its first word.
    // SAFETY: by the contract above, c points to at least a u64 (our tag comes first).
    let tag = unsafe { c.cast::<u64>().read_unaligned() };
    if tag != Component::<M>::TAG {
        return None;
    }
    // SAFETY: the tag says c is a live Component of this model made by fmi2Instantiate, and
    // the importer does not call into one instance from two threads at once.
    Some(unsafe { &mut *c.cast::<Component<M>>() })
}

/// Run `f` on the instance behind `c`, catching panics; the error becomes a status and a log
/// line here, and the log lines go out after the instance is let go.
///
/// # Safety
/// As for [`component`].
unsafe fn call<M: Model, F>(c: fmi2Component, name: Call, f: F) -> fmi2Status
where
    F: FnOnce(&mut Instance<M>) -> Outcome<M>,
{
    // SAFETY: the contract of `component` is this function's.
    let Some(comp) = (unsafe { component::<M>(c) }) else {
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
                &format!("{}: internal error ({what}); the instance now accepts only fmi2Reset and fmi2FreeInstance", name.name()),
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

/// Arrays longer than any importer needs (every variable a thousand times over) are refused
/// before anything is read: a count like 2^40 is a bug of the caller, not a request.
const MAX_ELEMENTS: usize = 1 << 20;

#[inline]
fn check_array<E>(null: bool, n: usize, what: &'static str) -> Result<(), Fail<E>> {
    if n > MAX_ELEMENTS {
        return Err(CallError::TooMany {
            what,
            n,
            max: MAX_ELEMENTS,
        }
        .into());
    }
    if null {
        return Err(CallError::NullArray { what, n }.into());
    }
    Ok(())
}

/// A slice from a C array; an empty one for `n == 0` whatever the pointer.
///
/// # Safety
/// For `n > 0`, `p` is NULL or points to `n` valid elements.
#[inline]
unsafe fn slice<'a, T, E>(p: *const T, n: usize, what: &'static str) -> Result<&'a [T], Fail<E>> {
    if n == 0 {
        return Ok(&[]);
    }
    check_array(p.is_null(), n, what)?;
    // SAFETY: non-NULL with n elements by the contract.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// # Safety
/// As for [`slice`], for writing.
#[inline]
unsafe fn slice_mut<'a, T, E>(
    p: *mut T,
    n: usize,
    what: &'static str,
) -> Result<&'a mut [T], Fail<E>> {
    if n == 0 {
        return Ok(&mut []);
    }
    check_array(p.is_null(), n, what)?;
    // SAFETY: non-NULL with n elements by the contract.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A NUL-terminated string the importer passes, copied; `None` for NULL.
///
/// # Safety
/// `p` is NULL or a NUL-terminated string valid during the call.
unsafe fn string(p: fmi2String) -> Option<std::ffi::CString> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the contract above.
    Some(unsafe { CStr::from_ptr(p) }.to_owned())
}

/// A place the FMU writes one value to, checked for NULL.
///
/// # Safety
/// `p` is NULL or valid for writing one `T`.
unsafe fn out<'a, T, E>(p: *mut T, what: &'static str) -> Result<&'a mut T, Fail<E>> {
    // SAFETY: the contract above; NULL becomes None.
    unsafe { p.as_mut() }.ok_or_else(|| CallError::Null(what).into())
}

fn not_supported<M: Model>(inst: &Instance<M>, call: Call, why: &'static str) -> Outcome<M> {
    inst.require(call)?;
    Err(CallError::Unsupported(why).into())
}

// ---------------------------------------------------------------------------------------------
// Inquiry and instance lifecycle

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
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the importer's struct, valid during this call; copied, as it may go after.
        let callbacks = unsafe { functions.as_ref() }.copied();
        let (cb, env) = callbacks.map_or((None, std::ptr::null_mut()), |f| {
            (f.logger, f.componentEnvironment)
        });
        // SAFETY: instanceName is NULL or a string valid during the call.
        let name = unsafe { string(instanceName) };
        let shown = name.clone().unwrap_or_else(|| c"(no name)".to_owned());
        let categories = M::INFO.log_categories;
        let logger = Logger::new(cb, env, shown, categories);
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
        if callbacks.is_none() {
            return fail("the callback functions are NULL".into());
        }
        let exchange = match fmuType {
            FMI2_COSIMULATION => false,
            FMI2_MODEL_EXCHANGE if M::MODEL_EXCHANGE.is_some() => true,
            _ if M::MODEL_EXCHANGE.is_some() => {
                return fail(format!(
                    "fmuType = {fmuType}, expected fmi2ModelExchange ({FMI2_MODEL_EXCHANGE}) or fmi2CoSimulation ({FMI2_COSIMULATION})"
                ))
            }
            _ => {
                return fail(format!(
                    "fmuType = {fmuType}, but this FMU supports only fmi2CoSimulation ({FMI2_COSIMULATION})"
                ))
            }
        };
        let mut inst = Instance::<M>::new(Logger::new(cb, env, name, categories));
        inst.exchange = exchange;
        // SAFETY: fmuGUID is NULL or a string valid during the call.
        let guid = unsafe { string(fmuGUID) }
            .map(|g| g.to_string_lossy().into_owned())
            .unwrap_or_default();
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
            tag: Component::<M>::TAG,
            inst,
        }))
        .cast()
    }));
    r.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn fmi2FreeInstance<M: Model>(c: fmi2Component) {
    // SAFETY: c is NULL or an instance of this FMU, not used again afterwards.
    if unsafe { component::<M>(c) }.is_some() {
        let _ = catch_unwind(AssertUnwindSafe(|| {
            // SAFETY: the tag says c came from Box::into_raw in fmi2Instantiate.
            let mut b = unsafe { Box::from_raw(c.cast::<Component<M>>()) };
            b.tag = 0;
            // The states the importer did not free go with the instance.
            for addr in std::mem::take(&mut b.inst.owned_states) {
                // SAFETY: each address in the list came from Box::into_raw in `store` and was
                // not freed since (fmi2FreeFMUstate takes it off the list).
                unsafe { free_state::<M>(addr) };
            }
            drop(b);
        }));
    }
}

/// Free a state this FMU allocated.
///
/// # Safety
/// `addr` came from `Box::into_raw` of an `FmuState<M>` in `store` and is freed only once.
unsafe fn free_state<M: Model>(addr: usize) {
    let p = addr as *mut FmuState<M>;
    // SAFETY: the contract above.
    let mut b = unsafe { Box::from_raw(p) };
    b.tag = 0;
    drop(b);
}

pub unsafe fn fmi2SetDebugLogging<M: Model>(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::SetDebugLogging)?;
        // SAFETY: categories is NULL or points to nCategories strings (the FMI contract).
        let cats = unsafe { slice(categories, nCategories, "categories") }?;
        let on = loggingOn != FMI2_FALSE;
        if cats.is_empty() {
            inst.logger.set_debug(on, None);
            return Ok(fmi2Status::OK);
        }
        let mut names = Vec::with_capacity(cats.len());
        for p in cats {
            // SAFETY: each entry is NULL or a string valid during the call.
            let name = unsafe { string(*p) }.ok_or(CallError::Null("a category name"))?;
            names.push(name.to_string_lossy().into_owned());
        }
        let unknown = inst.logger.set_debug(on, Some(&names));
        if unknown.is_empty() {
            return Ok(fmi2Status::OK);
        }
        Err(CallError::Refused {
            status: fmi2Status::Warning,
            reason: format!(
                "unknown log categories {unknown:?} ignored; the FMU has {}",
                inst.logger.category_names().join(", ")
            ),
        }
        .into())
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SetDebugLogging, f) }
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
    unsafe { call(c, Call::SetupExperiment, f) }
}

/// A function of one instance and no other arguments.
pub unsafe fn simple<M: Model>(c: fmi2Component, which: Call) -> fmi2Status {
    let f = |inst: &mut Instance<M>| match which {
        Call::EnterInitializationMode => inst.enter_initialization_mode(),
        Call::ExitInitializationMode => inst.exit_initialization_mode(),
        Call::Terminate => inst.terminate(),
        Call::Reset => inst.reset(),
        Call::CancelStep => not_supported(
            inst,
            which,
            "canRunAsynchronuously=\"false\": fmi2DoStep never returns fmi2Pending",
        ),
        _ => Err(CallError::Unsupported("not a function of the instance alone").into()),
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, which, f) }
}

// ---------------------------------------------------------------------------------------------
// Getting and setting values

pub unsafe fn fmi2GetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        // SAFETY: vr and value are NULL or point to nvr elements (the FMI contract).
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        inst.get_real(vrs, out)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::GetReal, f) }
}

pub unsafe fn fmi2GetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        // SAFETY: vr and value are NULL or point to nvr elements (the FMI contract).
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        inst.get_integer(vrs, out)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::GetInteger, f) }
}

/// `fmi2GetBoolean` and `fmi2GetString`: the FMU has no such variables.
pub unsafe fn get_none<M: Model, T>(
    c: fmi2Component,
    which: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        // SAFETY: vr and value are NULL or point to nvr elements (the FMI contract).
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: as above; only checked, nothing is written.
        unsafe { slice_mut::<T, _>(value, nvr, "value") }?;
        inst.get_other(which, vrs)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, which, f) }
}

pub unsafe fn fmi2SetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        // SAFETY: vr and value are NULL or point to nvr elements (the FMI contract).
        let (vrs, vals) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        #[cfg(feature = "panic-injection")]
        if vrs.contains(&PANIC_VR) {
            #[allow(clippy::panic)]
            {
                panic!("panic injected through value reference {PANIC_VR}");
            }
        }
        inst.set_real(vrs, vals)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SetReal, f) }
}

/// `fmi2SetInteger`, `fmi2SetBoolean` and `fmi2SetString`: nothing of these types is settable.
pub unsafe fn set_none<M: Model, T>(
    c: fmi2Component,
    which: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        // SAFETY: vr and value are NULL or point to nvr elements (the FMI contract).
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: as above; only checked, nothing is read.
        unsafe { slice::<T, _>(value, nvr, "value") }?;
        inst.set_other(which, vrs)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, which, f) }
}

// ---------------------------------------------------------------------------------------------
// FMU states

/// # Safety
/// `p` is NULL or a pointer handed out by this FMU's state functions and not yet freed.
unsafe fn fmu_state<'a, M: Model>(p: fmi2FMUstate) -> Result<&'a mut FmuState<M>, Failure<M>> {
    if p.is_null() {
        return Err(CallError::Null("FMUstate").into());
    }
    // SAFETY: the contract above; only the leading tag is read before the type is known.
    let tag = unsafe { p.cast::<u64>().read_unaligned() };
    if tag != state_tag::<M>() {
        return Err(CallError::Argument("FMUstate was not made by this FMU".into()).into());
    }
    // SAFETY: the tag says p is an FmuState of this model handed out by this FMU.
    Ok(unsafe { &mut *p.cast::<FmuState<M>>() })
}

/// Store `core` in the importer's slot: a new state of `inst` if it is NULL, else overwrite
/// the one there.
///
/// # Safety
/// `slot` is valid; `*slot` is NULL or a state of this FMU.
unsafe fn store<M: Model>(
    inst: &mut Instance<M>,
    slot: &mut fmi2FMUstate,
    core: crate::instance::Core<M>,
) -> Outcome<M> {
    if slot.is_null() {
        let p = Box::into_raw(Box::new(FmuState {
            tag: state_tag::<M>(),
            core,
        }));
        inst.owned_states.push(p as usize);
        *slot = p.cast();
    } else {
        // SAFETY: *slot is a state of this FMU by the contract.
        unsafe { fmu_state::<M>(*slot) }?.core = core;
    }
    Ok(fmi2Status::OK)
}

pub unsafe fn fmi2GetFMUstate<M: Model>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::GetFMUstate)?;
        // SAFETY: FMUstate is NULL or valid for one pointer (the FMI contract).
        let slot = unsafe { out(FMUstate, "the FMUstate pointer") }?;
        let core = inst.core.clone();
        // SAFETY: *slot is NULL or a state this FMU handed out (the FMI contract).
        unsafe { store(inst, slot, core) }
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::GetFMUstate, f) }
}

pub unsafe fn fmi2SetFMUstate<M: Model>(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::SetFMUstate)?;
        // SAFETY: FMUstate is NULL or a state this FMU handed out (the FMI contract).
        let core = unsafe { fmu_state::<M>(FMUstate) }?.core.clone();
        inst.set_core(core)?;
        Ok(fmi2Status::OK)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SetFMUstate, f) }
}

pub unsafe fn fmi2FreeFMUstate<M: Model>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        // Even a poisoned instance frees the importer's saved states: they would leak.
        if !inst.poisoned {
            inst.require(Call::FreeFMUstate)?;
        }
        // SAFETY: FMUstate is NULL or valid for one pointer (the FMI contract).
        let Some(slot) = (unsafe { FMUstate.as_mut() }) else {
            return Ok(fmi2Status::OK);
        };
        if slot.is_null() {
            return Ok(fmi2Status::OK);
        }
        // SAFETY: *slot is a state this FMU handed out (the FMI contract); checked by its tag.
        unsafe { fmu_state::<M>(*slot) }?;
        let at = inst.owned_states.iter().position(|a| *a == *slot as usize);
        let Some(at) = at else {
            return Err(CallError::Argument(
                "FMUstate was handed out by another instance: free it with that one".into(),
            )
            .into());
        };
        inst.owned_states.swap_remove(at);
        // SAFETY: the instance's own list says *slot came from Box::into_raw in `store` and
        // was not freed since.
        unsafe { free_state::<M>(*slot as usize) };
        *slot = std::ptr::null_mut();
        Ok(fmi2Status::OK)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::FreeFMUstate, f) }
}

pub unsafe fn fmi2SerializedFMUstateSize<M: Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::SerializedFMUstateSize)?;
        // SAFETY: size is NULL or valid for one usize (the FMI contract).
        let size = unsafe { out(size, "size") }?;
        // SAFETY: FMUstate is NULL or a state this FMU handed out (the FMI contract).
        let s = unsafe { fmu_state::<M>(FMUstate) }?;
        *size = state::serialize(&s.core, inst.guid()).len();
        Ok(fmi2Status::OK)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SerializedFMUstateSize, f) }
}

pub unsafe fn fmi2SerializeFMUstate<M: Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::SerializeFMUstate)?;
        // SAFETY: FMUstate is NULL or a state this FMU handed out (the FMI contract).
        let s = unsafe { fmu_state::<M>(FMUstate) }?;
        let bytes = state::serialize(&s.core, inst.guid());
        if size < bytes.len() {
            return Err(CallError::BufferTooSmall {
                size,
                needed: bytes.len(),
            }
            .into());
        }
        // SAFETY: serializedState holds size >= bytes.len() bytes (the FMI contract).
        let dest =
            unsafe { slice_mut(serializedState.cast::<u8>(), bytes.len(), "serializedState") }?;
        dest.copy_from_slice(&bytes);
        Ok(fmi2Status::OK)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SerializeFMUstate, f) }
}

pub unsafe fn fmi2DeSerializeFMUstate<M: Model>(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::DeSerializeFMUstate)?;
        // SAFETY: FMUstate is NULL or valid for one pointer (the FMI contract).
        let slot = unsafe { out(FMUstate, "the FMUstate pointer") }?;
        // SAFETY: serializedState is NULL or holds size bytes (the FMI contract).
        let bytes = unsafe { slice(serializedState.cast::<u8>(), size, "serializedState") }?;
        let core = state::deserialize::<M>(bytes, inst.guid()).map_err(CallError::StateRefused)?;
        // SAFETY: *slot is NULL or a state this FMU handed out (the FMI contract).
        unsafe { store(inst, slot, core) }
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::DeSerializeFMUstate, f) }
}

pub unsafe fn fmi2GetDirectionalDerivative<M: Model>(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        if !M::DIRECTIONAL_DERIVATIVES {
            return not_supported(
                inst,
                Call::GetDirectionalDerivative,
                "providesDirectionalDerivative=\"false\"",
            );
        }
        inst.require(Call::GetDirectionalDerivative)?;
        // SAFETY: the arrays are NULL or hold nUnknown, nKnown, nKnown and nUnknown elements
        // (the FMI contract).
        let (unknowns, knowns, seed, out) = unsafe {
            (
                slice(vUnknown_ref, nUnknown, "vUnknown_ref")?,
                slice(vKnown_ref, nKnown, "vKnown_ref")?,
                slice(dvKnown, nKnown, "dvKnown")?,
                slice_mut(dvUnknown, nUnknown, "dvUnknown")?,
            )
        };
        inst.get_directional_derivative(unknowns, knowns, seed, out)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::GetDirectionalDerivative, f) }
}

// ---------------------------------------------------------------------------------------------
// Model exchange

pub unsafe fn fmi2SetTime<M: Model>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    let f = |inst: &mut Instance<M>| inst.set_time(time);
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SetTime, f) }
}

pub unsafe fn fmi2SetContinuousStates<M: Model>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::SetContinuousStates)?;
        // SAFETY: x is NULL or holds nx values (the FMI contract).
        let x = unsafe { slice(x, nx, "x") }?;
        inst.set_continuous_states(x)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SetContinuousStates, f) }
}

/// `fmi2GetContinuousStates`, `fmi2GetNominalsOfContinuousStates`, `fmi2GetDerivatives`,
/// `fmi2GetEventIndicators`: an array of `n` values written by the model.
pub unsafe fn exchange_array<M: Model>(
    c: fmi2Component,
    which: Call,
    out: *mut fmi2Real,
    n: usize,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(which)?;
        // SAFETY: out is NULL or holds n values (the FMI contract).
        let out = unsafe { slice_mut(out, n, "the array") }?;
        match which {
            Call::GetContinuousStates => inst.get_continuous_states(out),
            Call::GetNominalsOfContinuousStates => inst.get_nominals(out),
            Call::GetDerivatives => inst.get_derivatives(out, false),
            _ => inst.get_derivatives(out, true),
        }
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, which, f) }
}

/// `fmi2EnterEventMode`, `fmi2EnterContinuousTimeMode`.
pub unsafe fn exchange_mode<M: Model>(c: fmi2Component, which: Call) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        if which == Call::EnterEventMode {
            inst.enter_event_mode()
        } else {
            inst.enter_continuous_time_mode()
        }
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, which, f) }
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
        Ok(fmi2Status::OK)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::NewDiscreteStates, f) }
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
        Ok(fmi2Status::OK)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::CompletedIntegratorStep, f) }
}

// ---------------------------------------------------------------------------------------------
// Co-simulation

/// `fmi2GetRealOutputDerivatives`: the first time derivatives of Real outputs at the FMU's
/// clock (`maxOutputDerivativeOrder="1"`), where the model gives them; fine for no variables
/// where it does not.
pub unsafe fn output_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    if !M::OUTPUT_DERIVATIVES {
        // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
        return unsafe { derivatives::<M>(c, Call::GetRealOutputDerivatives, nvr) };
    }
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::GetRealOutputDerivatives)?;
        // SAFETY: the arrays are NULL or hold nvr elements (the FMI contract).
        let (vrs, orders, out) = unsafe {
            (
                slice(vr, nvr, "vr")?,
                slice(order, nvr, "order")?,
                slice_mut(value, nvr, "value")?,
            )
        };
        inst.get_output_derivatives(vrs, orders, out)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::GetRealOutputDerivatives, f) }
}

/// `fmi2SetRealInputDerivatives` and `fmi2GetRealOutputDerivatives`: fine for no variables.
pub unsafe fn derivatives<M: Model>(c: fmi2Component, which: Call, nvr: usize) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(which)?;
        if nvr == 0 {
            return Ok(fmi2Status::OK);
        }
        let why = if which == Call::SetRealInputDerivatives {
            "canInterpolateInputs=\"false\": inputs are held over each step"
        } else {
            "maxOutputDerivativeOrder=\"0\""
        };
        Err(CallError::Unsupported(why).into())
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, which, f) }
}

pub unsafe fn fmi2DoStep<M: Model>(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| inst.do_step(currentCommunicationPoint, communicationStepSize);
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::DoStep, f) }
}

/// `fmi2GetStatus`, `fmi2GetIntegerStatus` and `fmi2GetStringStatus`: none is available.
pub unsafe fn status_none<M: Model>(
    c: fmi2Component,
    which: Call,
    s: fmi2StatusKind,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| inst.status_other(which, s);
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, which, f) }
}

pub unsafe fn fmi2GetRealStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        // SAFETY: value is NULL or valid for one fmi2Real (the FMI contract).
        let value = unsafe { out(value, "value") }?;
        *value = inst.status_real(s)?;
        Ok(fmi2Status::OK)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::GetRealStatus, f) }
}

pub unsafe fn fmi2GetBooleanStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    let f = |inst: &mut Instance<M>| {
        // SAFETY: value is NULL or valid for one fmi2Boolean (the FMI contract).
        let value = unsafe { out(value, "value") }?;
        *value = if inst.status_boolean(s)? {
            FMI2_TRUE
        } else {
            FMI2_FALSE
        };
        Ok(fmi2Status::OK)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::GetBooleanStatus, f) }
}

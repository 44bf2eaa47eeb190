//! What every face does at the C boundary, whatever its standard: recognising its own instance
//! and FMU-state pointers, running a call on the instance inside `catch_unwind` (a panic
//! becomes an Error with a log line and leaves the instance usable only for Reset and
//! FreeInstance; other instances are unaffected), checking arrays and strings, and the calls
//! whose C signatures the standards share. Each face converts its C types and the [`Status`]
//! returned here.

use crate::call::Call;
use crate::error::{CallError, Fail};
use crate::instance::{Core, Instance, Outcome};
use crate::logger::{Callback, Logger};
use crate::model::Model;
use crate::state::{self, FmuState};
use crate::status::{Standard, Status};
use std::ffi::{c_char, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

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

/// What an instance pointer points to; the tag comes first so that it can be checked alone.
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
/// `c` is NULL or a pointer returned by this FMU's instantiation and not yet freed.
unsafe fn component<'a, M: Model>(c: *mut c_void) -> Option<&'a mut Component<M>> {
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
    // SAFETY: the tag says c is a live Component of this model made by the instantiation,
    // and the importer does not call into one instance from two threads at once.
    Some(unsafe { &mut *c.cast::<Component<M>>() })
}

/// Run `f` on the instance behind `c`, catching panics; the error becomes a status and a log
/// line here, and the log lines go out after the instance is let go.
///
/// # Safety
/// As for [`component`].
pub unsafe fn call<M: Model, F>(c: *mut c_void, name: Call, f: F) -> Status
where
    F: FnOnce(&mut Instance<M>) -> Outcome<M>,
{
    // SAFETY: the contract of `component` is this function's.
    let Some(comp) = (unsafe { component::<M>(c) }) else {
        return Status::Error;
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
            let p = inst.standard.prefix();
            inst.logger.status(
                Status::Error,
                &format!(
                    "{}: internal error ({what}); the instance now accepts only {p}Reset and {p}FreeInstance",
                    name.name(inst.standard)
                ),
            );
            Status::Error
        }
    };
    inst.refresh_quick();
    // The messages go out after the last use of the instance: an importer that calls back
    // into it from its logger finds it free.
    if let Some((target, messages)) = inst.logger.release() {
        target.send(messages);
    }
    status
}

/// A call on the way most calls go, `f` on the instance behind `c`: `true` when `f` did the
/// whole call, with nothing refused and nothing to log; `false` (`c` not an instance, or `f`
/// declined, having changed nothing) sends the call the whole way, [`call`], which checks it
/// again from the start. A panic in `f` is caught and sends it there too.
///
/// # Safety
/// As for [`component`].
#[inline(always)]
pub unsafe fn quick<M: Model>(c: *mut c_void, f: impl FnOnce(&mut Instance<M>) -> bool) -> bool {
    // SAFETY: the contract of `component` is this function's.
    let Some(comp) = (unsafe { component::<M>(c) }) else {
        return false;
    };
    let inst = &mut comp.inst;
    catch_unwind(AssertUnwindSafe(|| f(inst))).unwrap_or(false)
}

/// The references of a quick get or set whose arrays are as a call needs them (as many values
/// as references, at least one, neither array NULL); `None` leaves them to the whole way's
/// checks and messages.
///
/// # Safety
/// `vr` is NULL or holds `nvr` elements.
#[inline(always)]
unsafe fn quick_references<'a>(
    vr: *const u32,
    nvr: usize,
    n_values: usize,
    values_null: bool,
) -> Option<&'a [u32]> {
    if nvr != n_values || nvr == 0 || nvr > MAX_ELEMENTS || vr.is_null() || values_null {
        return None;
    }
    // SAFETY: non-NULL with nvr elements by the contract.
    Some(unsafe { std::slice::from_raw_parts(vr, nvr) })
}

/// Arrays longer than any importer needs (every variable a thousand times over) are refused
/// before anything is read: a count like 2^40 is a bug of the caller, not a request.
const MAX_ELEMENTS: usize = 1 << 20;

#[inline(always)]
fn check_array<E>(null: bool, n: usize, what: &'static str) -> Result<(), Fail<E>> {
    if n > MAX_ELEMENTS || null {
        return Err(array_refused(n, what));
    }
    Ok(())
}

#[cold]
#[inline(never)]
/// Too many elements, or else a NULL array.
fn array_refused<E>(n: usize, what: &'static str) -> Fail<E> {
    if n > MAX_ELEMENTS {
        CallError::TooMany {
            what,
            n,
            max: MAX_ELEMENTS,
        }
        .into()
    } else {
        CallError::NullArray { what, n }.into()
    }
}

/// A slice from a C array; an empty one for `n == 0` whatever the pointer.
///
/// # Safety
/// For `n > 0`, `p` is NULL or points to `n` valid elements.
#[inline(always)]
pub unsafe fn slice<'a, T, E>(
    p: *const T,
    n: usize,
    what: &'static str,
) -> Result<&'a [T], Fail<E>> {
    if n == 0 {
        return Ok(&[]);
    }
    check_array(p.is_null(), n, what)?;
    // SAFETY: non-NULL with n elements by the contract.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// # Safety
/// As for [`slice`], for writing.
#[inline(always)]
pub unsafe fn slice_mut<'a, T, E>(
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
pub unsafe fn string(p: *const c_char) -> Option<CString> {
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
pub unsafe fn out<'a, T, E>(p: *mut T, what: &'static str) -> Result<&'a mut T, Fail<E>> {
    // SAFETY: the contract above; NULL becomes None.
    unsafe { p.as_mut() }.ok_or_else(|| CallError::Null(what).into())
}

/// FMI 3.0 passes the number of values beside the number of value references: with scalar
/// variables only, they must agree (FMI 2.0 passes one number for both).
#[inline]
fn scalars<E>(nvr: usize, n_values: usize) -> Result<(), Fail<E>> {
    if nvr == n_values {
        Ok(())
    } else {
        Err(CallError::Argument(format!(
            "nValues = {n_values}, expected {nvr}: the FMU's variables are scalars, one value per value reference"
        ))
        .into())
    }
}

/// Check the phase of a function whose capability the FMU lacks, then refuse it with why.
pub fn not_supported<M: Model>(inst: &Instance<M>, call: Call, why: &'static str) -> Outcome<M> {
    inst.require(call)?;
    Err(CallError::Unsupported(why).into())
}

// ---------------------------------------------------------------------------------------------
// Instance lifecycle

/// What an instantiation function received, converted by its face.
pub struct Instantiation {
    pub standard: Standard,
    /// the function's name, for messages
    pub function: &'static str,
    pub name: Option<CString>,
    pub token: Option<CString>,
    pub callback: Callback,
    /// the face's reason to refuse before anything else is checked (FMI 2.0: the callback
    /// struct is NULL)
    pub refused: Option<String>,
    /// the interface asked for: `Ok(true)` model exchange, or why it cannot be served
    pub exchange: Result<bool, String>,
    pub logging_on: bool,
    /// FMI 3.0 co-simulation: `eventModeUsed` and `earlyReturnAllowed`
    pub event_mode: bool,
    pub early_return: bool,
}

/// A new instance for the face, or NULL with the reason logged.
pub fn instantiate<M: Model>(req: Instantiation) -> *mut c_void {
    let r = catch_unwind(AssertUnwindSafe(|| {
        let categories = M::INFO.log_categories;
        let shown = req.name.clone().unwrap_or_else(|| c"(no name)".to_owned());
        let logger = Logger::new(req.callback, shown, categories);
        let fail = |msg: String| -> *mut c_void {
            logger.status(Status::Error, &format!("{}: {msg}", req.function));
            std::ptr::null_mut()
        };
        let Some(name) = req.name else {
            return fail("instanceName is NULL".into());
        };
        if name.to_bytes().iter().all(u8::is_ascii_whitespace) {
            return fail("instanceName is empty".into());
        }
        if let Some(why) = req.refused {
            return fail(why);
        }
        let exchange = match req.exchange {
            Ok(e) => e,
            Err(why) => return fail(why),
        };
        let mut inst = Instance::<M>::new(Logger::new(req.callback, name, categories));
        inst.exchange = exchange;
        inst.standard = req.standard;
        inst.event_mode = req.event_mode;
        inst.early_return = req.early_return;
        let token = req
            .token
            .map(|g| g.to_string_lossy().into_owned())
            .unwrap_or_default();
        if token != inst.guid() {
            let what = match req.standard {
                Standard::Fmi2 => "fmuGUID",
                Standard::Fmi3 => "instantiationToken",
            };
            return fail(format!(
                "{what} = \"{token}\", expected \"{}\"",
                inst.guid()
            ));
        }
        if req.logging_on {
            inst.logger.set_debug(true, None);
        }
        inst.logger.fix_initial();
        inst.refresh_quick();
        Box::into_raw(Box::new(Component {
            tag: Component::<M>::TAG,
            inst,
        }))
        .cast()
    }));
    r.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` is NULL or an instance of this FMU, not used again afterwards.
pub unsafe fn free_instance<M: Model>(c: *mut c_void) {
    // SAFETY: c is NULL or an instance of this FMU, not used again afterwards.
    if unsafe { component::<M>(c) }.is_some() {
        let _ = catch_unwind(AssertUnwindSafe(|| {
            // SAFETY: the tag says c came from Box::into_raw in `instantiate`.
            let mut b = unsafe { Box::from_raw(c.cast::<Component<M>>()) };
            b.tag = 0;
            // The states the importer did not free go with the instance.
            for addr in std::mem::take(&mut b.inst.owned_states) {
                // SAFETY: each address in the list came from Box::into_raw in `store` and was
                // not freed since (FreeFMUState takes it off the list).
                unsafe { free_state::<M>(addr) };
            }
            drop(b);
        }));
    }
}

/// # Safety
/// `c` is NULL or an instance of this FMU; `categories` is NULL or holds `n` strings.
pub unsafe fn set_debug_logging<M: Model>(
    c: *mut c_void,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::SetDebugLogging)?;
        // SAFETY: categories is NULL or points to n strings (the FMI contract).
        let cats = unsafe { slice(categories, n, "categories") }?;
        if cats.is_empty() {
            inst.logger.set_debug(on, None);
            return Ok(Status::Ok);
        }
        let mut names = Vec::with_capacity(cats.len());
        for p in cats {
            // SAFETY: each entry is NULL or a string valid during the call.
            let name = unsafe { string(*p) }.ok_or(CallError::Null("a category name"))?;
            names.push(name.to_string_lossy().into_owned());
        }
        let unknown = inst.logger.set_debug(on, Some(&names));
        if unknown.is_empty() {
            return Ok(Status::Ok);
        }
        Err(CallError::Refused {
            status: Status::Warning,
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

/// A function of one instance and no other arguments.
///
/// # Safety
/// `c` is NULL or an instance of this FMU.
pub unsafe fn simple<M: Model>(c: *mut c_void, which: Call) -> Status {
    let f = |inst: &mut Instance<M>| match which {
        Call::EnterInitializationMode => inst.enter_initialization_mode(),
        Call::ExitInitializationMode => inst.exit_initialization_mode(),
        Call::Terminate => inst.terminate(),
        Call::Reset => inst.reset(),
        Call::EnterEventMode => inst.enter_event_mode(),
        Call::EnterContinuousTimeMode => inst.enter_continuous_time_mode(),
        Call::EnterStepMode => inst.enter_step_mode(),
        Call::CancelStep => not_supported(
            inst,
            which,
            "canRunAsynchronuously=\"false\": fmi2DoStep never returns fmi2Pending",
        ),
        Call::Unavailable(why) => not_supported(inst, which, unavailable(why)),
        _ => Err(CallError::Unsupported("not a function of the instance alone").into()),
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, which, f) }
}

/// Why the FMU lacks the capability of function `name`.
fn unavailable(name: &str) -> &'static str {
    if name.contains("Configuration") {
        "the FMU has no structural parameters (no Configuration Mode)"
    } else if name.contains("Dependencies") {
        "providesPerElementDependencies=\"false\": the dependencies are in <ModelStructure>"
    } else if name.contains("ModelPartition") || name.contains("ScheduledExecution") {
        "the FMU has no <ScheduledExecution>"
    } else {
        "the FMU has no clocks"
    }
}

// ---------------------------------------------------------------------------------------------
// Values

/// # Safety
/// `c` is NULL or an instance of this FMU; `vr` and `value` are NULL or hold `nvr` elements.
#[inline(always)]
pub unsafe fn get_real<M: Model>(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *mut f64,
    n_values: usize,
) -> Status {
    // SAFETY: the contract of this function.
    if unsafe { get_real_quick::<M>(c, vr, nvr, value, n_values) } {
        return Status::Ok;
    }
    // SAFETY: as above.
    unsafe { get_real_checked::<M>(c, vr, nvr, value, n_values) }
}

/// # Safety
/// As for [`get_real`].
#[inline(never)]
unsafe fn get_real_checked<M: Model>(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *mut f64,
    n_values: usize,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        scalars(nvr, n_values)?;
        // SAFETY: vr and value are NULL or point to nvr elements (the FMI contract).
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        inst.get_real(vrs, out)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::GetReal, f) }
}

/// # Safety
/// As for [`get_real`].
pub unsafe fn get_integer<M: Model>(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *mut i32,
    n_values: usize,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        scalars(nvr, n_values)?;
        // SAFETY: vr and value are NULL or point to nvr elements (the FMI contract).
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        inst.get_integer(vrs, out)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::GetInteger, f) }
}

/// `fmi3GetInt64`: the Enumerations.
///
/// # Safety
/// As for [`get_real`].
pub unsafe fn get_int64<M: Model>(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *mut i64,
    n_values: usize,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        scalars(nvr, n_values)?;
        // SAFETY: vr and value are NULL or point to nvr elements (the FMI contract).
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        inst.get_enumeration(vrs, out)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::GetInt64, f) }
}

/// A get of Booleans into the face's C type (`fmi2Boolean` is a C `int`, `fmi3Boolean` a
/// byte): the values are written only when every reference passed.
///
/// # Safety
/// As for [`get_real`].
pub unsafe fn get_boolean<M: Model, T: From<bool>>(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *mut T,
    n_values: usize,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        scalars(nvr, n_values)?;
        // SAFETY: vr and value are NULL or point to nvr elements (the FMI contract).
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        let mut got = vec![false; vrs.len()];
        let status = inst.get_boolean(vrs, &mut got)?;
        for (o, g) in out.iter_mut().zip(got) {
            *o = T::from(g);
        }
        Ok(status)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::GetBoolean, f) }
}

/// A getter of a type the FMU has no variables of.
///
/// # Safety
/// As for [`get_real`].
pub unsafe fn get_none<M: Model, T>(
    c: *mut c_void,
    which: Call,
    vr: *const u32,
    nvr: usize,
    value: *mut T,
    n_values: usize,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        scalars(nvr, n_values)?;
        // SAFETY: vr and value are NULL or point to nvr elements (the FMI contract).
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: as above; only checked, nothing is written.
        unsafe { slice_mut::<T, _>(value, nvr, "value") }?;
        inst.get_other(which, vrs)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, which, f) }
}

/// With the `panic-injection` feature, setting this value reference panics inside the FMU.
#[cfg(feature = "panic-injection")]
pub const PANIC_VR: u32 = 0xDEAD;

/// # Safety
/// `c` is NULL or an instance of this FMU; `vr` and `value` are NULL or hold `nvr` elements.
#[inline(always)]
pub unsafe fn set_real<M: Model>(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *const f64,
    n_values: usize,
) -> Status {
    // SAFETY: the contract of this function.
    if unsafe { set_real_held::<M>(c, vr, nvr, value, n_values) } {
        return Status::Ok;
    }
    // SAFETY: as above.
    unsafe { set_real_checked::<M>(c, vr, nvr, value, n_values) }
}

/// The set a master makes at most points: every value valid and held already
/// ([`Instance::holds_all`]), so that there is nothing to write, refuse or log. `false` sends
/// the call the whole way, which checks it again from the start.
///
/// # Safety
/// As for [`set_real`].
#[inline(always)]
unsafe fn set_real_held<M: Model>(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *const f64,
    n_values: usize,
) -> bool {
    // SAFETY: the contract of this function.
    let Some(vrs) = (unsafe { quick_references(vr, nvr, n_values, value.is_null()) }) else {
        return false;
    };
    // SAFETY: non-NULL with nvr elements by the contract.
    let vals = unsafe { std::slice::from_raw_parts(value, nvr) };
    #[cfg(feature = "panic-injection")]
    if vrs.contains(&PANIC_VR) {
        return false;
    }
    // SAFETY: the contract of this function.
    unsafe { quick::<M>(c, |inst| inst.holds_all(vrs, vals)) }
}

/// The get a master makes at most points ([`Instance::read_all`]): `false` sends the call the
/// whole way.
///
/// # Safety
/// As for [`get_real`].
#[inline(always)]
unsafe fn get_real_quick<M: Model>(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *mut f64,
    n_values: usize,
) -> bool {
    // SAFETY: the contract of this function.
    let Some(vrs) = (unsafe { quick_references(vr, nvr, n_values, value.is_null()) }) else {
        return false;
    };
    // SAFETY: non-NULL with nvr elements by the contract.
    let out = unsafe { std::slice::from_raw_parts_mut(value, nvr) };
    // SAFETY: the contract of this function.
    unsafe { quick::<M>(c, |inst| inst.read_all(vrs, out)) }
}

/// # Safety
/// As for [`set_real`].
#[inline(never)]
unsafe fn set_real_checked<M: Model>(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *const f64,
    n_values: usize,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        scalars(nvr, n_values)?;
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

/// `fmi2SetInteger`, `fmi3SetInt32`.
///
/// # Safety
/// As for [`set_real`].
pub unsafe fn set_integer<M: Model>(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *const i32,
    n_values: usize,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        scalars(nvr, n_values)?;
        // SAFETY: vr and value are NULL or point to nvr elements (the FMI contract).
        let (vrs, vals) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        inst.set_integer(vrs, vals)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SetInteger, f) }
}

/// `fmi3SetInt64`: the Enumerations.
///
/// # Safety
/// As for [`set_real`].
pub unsafe fn set_int64<M: Model>(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *const i64,
    n_values: usize,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        scalars(nvr, n_values)?;
        // SAFETY: vr and value are NULL or point to nvr elements (the FMI contract).
        let (vrs, vals) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        inst.set_enumeration(vrs, vals)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SetInt64, f) }
}

/// A set of Booleans from the face's C type: any value other than zero is true, as C's
/// `int` and FMI 3.0's byte both read (an importer's `true` may be any non-zero value).
///
/// # Safety
/// As for [`set_real`].
pub unsafe fn set_boolean<M: Model, T: Copy + Default + PartialEq>(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *const T,
    n_values: usize,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        scalars(nvr, n_values)?;
        // SAFETY: vr and value are NULL or point to nvr elements (the FMI contract).
        let (vrs, vals) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        let vals: Vec<bool> = vals.iter().map(|v| *v != T::default()).collect();
        inst.set_boolean(vrs, &vals)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SetBoolean, f) }
}

/// A setter of a type nothing of which is settable.
///
/// # Safety
/// As for [`set_real`].
pub unsafe fn set_none<M: Model, T>(
    c: *mut c_void,
    which: Call,
    vr: *const u32,
    nvr: usize,
    value: *const T,
    n_values: usize,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        scalars(nvr, n_values)?;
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
unsafe fn fmu_state<'a, M: Model>(p: *mut c_void) -> Result<&'a mut FmuState<M>, Failure<M>> {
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

/// Store `core` in the importer's slot: a new state of `inst` if it is NULL, else overwrite
/// the one there.
///
/// # Safety
/// `*slot` is NULL or a state of this FMU.
unsafe fn store<M: Model>(
    inst: &mut Instance<M>,
    slot: &mut *mut c_void,
    core: Core<M>,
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
    Ok(Status::Ok)
}

/// # Safety
/// `c` is NULL or an instance of this FMU; `state` is NULL or valid for one pointer, which is
/// NULL or a state of this FMU.
pub unsafe fn get_fmu_state<M: Model>(c: *mut c_void, state: *mut *mut c_void) -> Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::GetFMUstate)?;
        // SAFETY: state is NULL or valid for one pointer (the FMI contract).
        let slot = unsafe { out(state, "the FMUstate pointer") }?;
        let core = inst.core.clone();
        // SAFETY: *slot is NULL or a state this FMU handed out (the FMI contract).
        unsafe { store(inst, slot, core) }
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::GetFMUstate, f) }
}

/// # Safety
/// `c` is NULL or an instance of this FMU; `state` is NULL or a state of this FMU.
pub unsafe fn set_fmu_state<M: Model>(c: *mut c_void, state: *mut c_void) -> Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::SetFMUstate)?;
        // SAFETY: state is NULL or a state this FMU handed out (the FMI contract).
        let core = unsafe { fmu_state::<M>(state) }?.core.clone();
        inst.set_core(core)?;
        Ok(Status::Ok)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SetFMUstate, f) }
}

/// # Safety
/// As for [`get_fmu_state`].
pub unsafe fn free_fmu_state<M: Model>(c: *mut c_void, state: *mut *mut c_void) -> Status {
    let f = |inst: &mut Instance<M>| {
        // Even a poisoned instance frees the importer's saved states: they would leak.
        if !inst.poisoned {
            inst.require(Call::FreeFMUstate)?;
        }
        // SAFETY: state is NULL or valid for one pointer (the FMI contract).
        let Some(slot) = (unsafe { state.as_mut() }) else {
            return Ok(Status::Ok);
        };
        if slot.is_null() {
            return Ok(Status::Ok);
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
        Ok(Status::Ok)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::FreeFMUstate, f) }
}

/// # Safety
/// `c` is NULL or an instance of this FMU; `state` is NULL or a state of this FMU; `size` is
/// NULL or valid for one `usize`.
pub unsafe fn serialized_size<M: Model>(
    c: *mut c_void,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::SerializedFMUstateSize)?;
        // SAFETY: size is NULL or valid for one usize (the FMI contract).
        let size = unsafe { out(size, "size") }?;
        // SAFETY: state is NULL or a state this FMU handed out (the FMI contract).
        let s = unsafe { fmu_state::<M>(state) }?;
        *size = state::serialize(&s.core, inst.guid()).len();
        Ok(Status::Ok)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SerializedFMUstateSize, f) }
}

/// # Safety
/// `c` is NULL or an instance of this FMU; `state` is NULL or a state of this FMU; `bytes` is
/// NULL or holds `size` bytes.
pub unsafe fn serialize<M: Model>(
    c: *mut c_void,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::SerializeFMUstate)?;
        // SAFETY: state is NULL or a state this FMU handed out (the FMI contract).
        let s = unsafe { fmu_state::<M>(state) }?;
        let data = state::serialize(&s.core, inst.guid());
        if size < data.len() {
            return Err(CallError::BufferTooSmall {
                size,
                needed: data.len(),
            }
            .into());
        }
        // SAFETY: bytes holds size >= data.len() bytes (the FMI contract).
        let dest = unsafe { slice_mut(bytes, data.len(), "serializedState") }?;
        dest.copy_from_slice(&data);
        Ok(Status::Ok)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SerializeFMUstate, f) }
}

/// # Safety
/// `c` is NULL or an instance of this FMU; `bytes` is NULL or holds `size` bytes; `state` is
/// NULL or valid for one pointer, which is NULL or a state of this FMU.
pub unsafe fn deserialize<M: Model>(
    c: *mut c_void,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::DeSerializeFMUstate)?;
        // SAFETY: state is NULL or valid for one pointer (the FMI contract).
        let slot = unsafe { out(state, "the FMUstate pointer") }?;
        // SAFETY: bytes is NULL or holds size bytes (the FMI contract).
        let data = unsafe { slice(bytes, size, "serializedState") }?;
        let core = state::deserialize::<M>(data, inst.guid()).map_err(CallError::StateRefused)?;
        // SAFETY: *slot is NULL or a state this FMU handed out (the FMI contract).
        unsafe { store(inst, slot, core) }
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::DeSerializeFMUstate, f) }
}

// ---------------------------------------------------------------------------------------------
// Derivatives

/// Directional (`adjoint` false: `out = J seed`) or adjoint (`out = J^T seed`) derivatives of
/// the unknowns by the knowns.
///
/// # Safety
/// `c` is NULL or an instance of this FMU; the arrays are NULL or hold `nu`, `nk`, `ns` and
/// `no` elements.
#[allow(clippy::too_many_arguments)]
pub unsafe fn partial_derivatives<M: Model>(
    c: *mut c_void,
    adjoint: bool,
    unknowns: *const u32,
    nu: usize,
    knowns: *const u32,
    nk: usize,
    seed: *const f64,
    ns: usize,
    sensitivity: *mut f64,
    no: usize,
) -> Status {
    let which = if adjoint {
        Call::GetAdjointDerivative
    } else {
        Call::GetDirectionalDerivative
    };
    let f = |inst: &mut Instance<M>| {
        if !M::DIRECTIONAL_DERIVATIVES {
            let why = if adjoint {
                "providesAdjointDerivatives=\"false\""
            } else {
                "providesDirectionalDerivative=\"false\""
            };
            return not_supported(inst, which, why);
        }
        inst.require(which)?;
        let (n_seed, n_out) = if adjoint { (nu, nk) } else { (nk, nu) };
        if ns != n_seed || no != n_out {
            return Err(CallError::Argument(format!(
                "nSeed = {ns} and nSensitivity = {no}, expected {n_seed} and {n_out} (the numbers of {} and {})",
                if adjoint { "unknowns" } else { "knowns" },
                if adjoint { "knowns" } else { "unknowns" },
            ))
            .into());
        }
        // SAFETY: the arrays are NULL or hold nu, nk, ns and no elements (the FMI contract).
        let (u, k, s, o) = unsafe {
            (
                slice(unknowns, nu, "unknowns")?,
                slice(knowns, nk, "knowns")?,
                slice(seed, ns, "seed")?,
                slice_mut(sensitivity, no, "sensitivity")?,
            )
        };
        inst.get_partial_derivatives(adjoint, u, k, s, o)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, which, f) }
}

/// The first time derivatives of Real outputs at the FMU's clock, where the model gives them
/// (`maxOutputDerivativeOrder="1"`); fine for no variables where it does not.
///
/// # Safety
/// `c` is NULL or an instance of this FMU; the arrays are NULL or hold `nvr` elements.
pub unsafe fn output_derivatives<M: Model>(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    order: *const i32,
    value: *mut f64,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::GetRealOutputDerivatives)?;
        if !M::OUTPUT_DERIVATIVES {
            if nvr == 0 {
                return Ok(Status::Ok);
            }
            return Err(CallError::Unsupported("maxOutputDerivativeOrder=\"0\"").into());
        }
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

// ---------------------------------------------------------------------------------------------
// Model exchange

/// # Safety
/// `c` is NULL or an instance of this FMU.
pub unsafe fn set_time<M: Model>(c: *mut c_void, time: f64) -> Status {
    let f = |inst: &mut Instance<M>| inst.set_time(time);
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SetTime, f) }
}

/// # Safety
/// `c` is NULL or an instance of this FMU; `x` is NULL or holds `nx` values.
pub unsafe fn set_continuous_states<M: Model>(c: *mut c_void, x: *const f64, nx: usize) -> Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::SetContinuousStates)?;
        // SAFETY: x is NULL or holds nx values (the FMI contract).
        let x = unsafe { slice(x, nx, "x") }?;
        inst.set_continuous_states(x)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SetContinuousStates, f) }
}

/// The continuous states, their nominals, their derivatives or the event indicators: an
/// array of `n` values written by the model.
///
/// # Safety
/// `c` is NULL or an instance of this FMU; `out` is NULL or holds `n` values.
pub unsafe fn exchange_array<M: Model>(
    c: *mut c_void,
    which: Call,
    out: *mut f64,
    n: usize,
) -> Status {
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

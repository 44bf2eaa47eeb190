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
/// As for `component`.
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
/// As for `component`.
#[inline(always)]
pub unsafe fn quick<M: Model>(c: *mut c_void, f: impl FnOnce(&mut Instance<M>) -> bool) -> bool {
    // SAFETY: the contract of `component` is this function's.
    let Some(comp) = (unsafe { component::<M>(c) }) else {
        return false;
    };
    let inst = &mut comp.inst;
    let taken = catch_unwind(AssertUnwindSafe(|| f(inst))).unwrap_or(false);
    #[cfg(feature = "path-counters")]
    path_counters::count(taken);
    taken
}

/// How many calls of this thread the quick paths answered ([`quick`] returned `true`) and how
/// many they sent the whole way: a test build's view (feature `path-counters`) that the quick
/// paths are taken where they should be, and not where they must not be. Never in a shipped
/// binary.
#[cfg(feature = "path-counters")]
pub mod path_counters {
    use std::cell::Cell;

    thread_local! {
        static COUNTS: Cell<(u64, u64)> = const { Cell::new((0, 0)) };
    }

    pub(super) fn count(taken: bool) {
        COUNTS.with(|c| {
            let (quick, whole) = c.get();
            c.set(if taken {
                (quick + 1, whole)
            } else {
                (quick, whole + 1)
            });
        });
    }

    /// (answered by a quick path, sent the whole way) since this thread started.
    pub fn counts() -> (u64, u64) {
        COUNTS.with(Cell::get)
    }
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
/// As for [`slice()`], for writing.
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

mod derivatives;
mod exchange;
mod lifecycle;
mod states;
mod values;
pub use derivatives::*;
pub use exchange::*;
pub use lifecycle::*;
pub use states::*;
pub use values::*;

//! The get and set calls of every type, with their quick paths.

use super::*;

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
    // SAFETY: the contract of this function.
    unsafe {
        get_values(
            c,
            Call::GetReal,
            (vr, nvr),
            (value, n_values),
            |i: &mut Instance<M>, v, o| i.get_real(v, o),
        )
    }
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
    // SAFETY: the contract of this function.
    unsafe {
        get_values(
            c,
            Call::GetInteger,
            (vr, nvr),
            (value, n_values),
            |i: &mut Instance<M>, v, o| i.get_integer(v, o),
        )
    }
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
    // SAFETY: the contract of this function.
    unsafe {
        get_values(
            c,
            Call::GetInt64,
            (vr, nvr),
            (value, n_values),
            |i: &mut Instance<M>, v, o| i.get_enumeration(v, o),
        )
    }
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
    // SAFETY: the contract of this function.
    unsafe {
        get_values(
            c,
            Call::GetBoolean,
            (vr, nvr),
            (value, n_values),
            |i: &mut Instance<M>, v, o: &mut [T]| {
                let mut got = vec![false; v.len()];
                let status = i.get_boolean(v, &mut got)?;
                for (o, g) in o.iter_mut().zip(got) {
                    *o = T::from(g);
                }
                Ok(status)
            },
        )
    }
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
        inst.no_such_values(which, vrs)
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
    let set = |inst: &mut Instance<M>, vrs: &[u32], vals: &[f64]| {
        #[cfg(feature = "panic-injection")]
        if vrs.contains(&PANIC_VR) {
            #[allow(clippy::panic)]
            {
                panic!("panic injected through value reference {PANIC_VR}");
            }
        }
        inst.set_real(vrs, vals)
    };
    // SAFETY: the contract of this function.
    unsafe { set_values(c, Call::SetReal, (vr, nvr), (value, n_values), set) }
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
    // SAFETY: the contract of this function.
    unsafe {
        set_values(
            c,
            Call::SetInteger,
            (vr, nvr),
            (value, n_values),
            |i: &mut Instance<M>, v, x| i.set_integer(v, x),
        )
    }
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
    // SAFETY: the contract of this function.
    unsafe {
        set_values(
            c,
            Call::SetInt64,
            (vr, nvr),
            (value, n_values),
            |i: &mut Instance<M>, v, x| i.set_enumeration(v, x),
        )
    }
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
    // SAFETY: the contract of this function.
    unsafe {
        set_values(
            c,
            Call::SetBoolean,
            (vr, nvr),
            (value, n_values),
            |i: &mut Instance<M>, v, x: &[T]| {
                let x: Vec<bool> = x.iter().map(|b| *b != T::default()).collect();
                i.set_boolean(v, &x)
            },
        )
    }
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
        inst.no_such_values(which, vrs)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, which, f) }
}

/// A get of `nvr` values of C type `T` at `vr` into `value` through `get`, after the checks
/// every get makes of its arrays.
///
/// # Safety
/// As for [`get_real`].
#[inline(always)]
unsafe fn get_values<M: Model, T>(
    c: *mut c_void,
    which: Call,
    (vr, nvr): (*const u32, usize),
    (value, n_values): (*mut T, usize),
    get: impl FnOnce(&mut Instance<M>, &[u32], &mut [T]) -> Outcome<M>,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        scalars(nvr, n_values)?;
        // SAFETY: vr and value are NULL or point to nvr elements (the FMI contract).
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        get(inst, vrs, out)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, which, f) }
}

/// A set of `nvr` values of C type `T` at `vr` from `value` through `set`, after the checks
/// every set makes of its arrays.
///
/// # Safety
/// As for [`set_real`].
#[inline(always)]
unsafe fn set_values<M: Model, T>(
    c: *mut c_void,
    which: Call,
    (vr, nvr): (*const u32, usize),
    (value, n_values): (*const T, usize),
    set: impl FnOnce(&mut Instance<M>, &[u32], &[T]) -> Outcome<M>,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        scalars(nvr, n_values)?;
        // SAFETY: vr and value are NULL or point to nvr elements (the FMI contract).
        let (vrs, vals) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        set(inst, vrs, vals)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, which, f) }
}

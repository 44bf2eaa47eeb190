//! Model exchange: time, continuous states, derivatives, event indicators and events.

use super::*;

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

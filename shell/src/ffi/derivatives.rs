//! Directional, adjoint and output derivatives.

use super::*;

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

//! Exact Jacobians of the right-hand side by forward-mode automatic differentiation of
//! [`evaluate`]: `df/dq` for the stiff solver, `df/dd` and `df/dU` for users and tests.

use super::equations::{evaluate, evaluate_with};
use super::mode::Mode;
use super::orifice::Gas;
use super::params::Params;
use super::scalar::{Dual, Scalar};
use super::state::{ND, NQ};

/// `J[i][j] = df_i/dq_j`.
pub type StateJacobian = [[f64; NQ]; NQ];

/// `f` and `df/dq` at one point, in one pass.
pub fn rhs_and_jacobian(
    p: &Params,
    x: &[f64; NQ],
    dist: &[f64; ND],
    u: f64,
    mode: Mode,
) -> ([f64; NQ], StateJacobian) {
    rhs_and_jacobian_with(p, &Gas::new(p.kappa, p.R), x, dist, u, mode)
}

/// [`rhs_and_jacobian`] with precomputed gas constants.
pub fn rhs_and_jacobian_with(
    p: &Params,
    gas: &Gas,
    x: &[f64; NQ],
    dist: &[f64; ND],
    u: f64,
    mode: Mode,
) -> ([f64; NQ], StateJacobian) {
    let xd = Dual::<NQ>::vars(x, 0);
    let dd = dist.map(Dual::<NQ>::cst);
    let f = evaluate_with(p, gas, &xd, &dd, Dual::cst(u), mode).dq;
    (f.map(|fi| fi.v), f.map(|fi| fi.d))
}

/// [`rhs_and_jacobian_with`] with the port flows that leave the valve through the circuit
/// port, the magnet valve's exhaust and the leak, and their gradients `d sigma/dq`: the
/// quadratures of the solver's mass accounting.
#[allow(clippy::type_complexity)]
pub fn rhs_jacobian_and_vents(
    p: &Params,
    gas: &Gas,
    x: &[f64; NQ],
    dist: &[f64; ND],
    u: f64,
    mode: Mode,
) -> ([f64; NQ], StateJacobian, [(f64, [f64; NQ]); 3]) {
    let xd = Dual::<NQ>::vars(x, 0);
    let dd = dist.map(Dual::<NQ>::cst);
    let e = evaluate_with(p, gas, &xd, &dd, Dual::cst(u), mode);
    let vents = [e.sigma_s, e.sigma_mv_exh, e.sigma_leak].map(|s| (s.v, s.d));
    (e.dq.map(|fi| fi.v), e.dq.map(|fi| fi.d), vents)
}

/// `df/dd` (11 x 7) and `df/dU` (11).
pub fn input_jacobians(
    p: &Params,
    x: &[f64; NQ],
    dist: &[f64; ND],
    u: f64,
    mode: Mode,
) -> ([[f64; ND]; NQ], [f64; NQ]) {
    const NI: usize = ND + 1;
    let xd = x.map(Dual::<NI>::cst);
    let mut dd = [Dual::<NI>::cst(0.0); ND];
    for (j, (slot, v)) in dd.iter_mut().zip(dist.iter()).enumerate() {
        *slot = Dual::var(*v, j);
    }
    let f = evaluate(p, &xd, &dd, Dual::var(u, ND), mode).dq;
    let mut dfdd = [[0.0; ND]; NQ];
    let mut dfdu = [0.0; NQ];
    for ((row, du), fi) in dfdd.iter_mut().zip(dfdu.iter_mut()).zip(f.iter()) {
        let (dpart, upart) = fi.d.split_at(ND);
        row.copy_from_slice(dpart);
        // `Dual<{ND + 1}>`: exactly one derivative follows the disturbances'.
        if let [d_u] = upart {
            *du = *d_u;
        }
    }
    (dfdd, dfdu)
}

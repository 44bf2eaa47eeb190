//! The right-hand side `dq/dt = f(q, d, U, mode)` of MODEL.md, written once over [`Scalar`]
//! so that values and exact Jacobians come from the same lines.
//!
//! The located hybrid mode ([`Mode`]) is an argument, not read off the state: within a solver
//! step the stroke-limiter forces and the piecewise port areas keep the formula of the region
//! the step started in, and the solver switches them only at located events. Flow direction
//! and choking are smooth enough to be evaluated from the state (MODEL.md "Hybrid items").

use super::mode::{Mode, MvRegion, PvRegion};
use super::orifice::{orifice, Gas, Orifice, Regime, Side};
use super::params::{Params, MU0};
use super::scalar::Scalar;
use super::state::{ND, NQ};
use std::f64::consts::PI;

/// Every algebraic quantity of the model at one point, and the state derivative.
#[derive(Clone, Copy, Debug)]
pub struct Evaluation<S> {
    /// chamber temperatures `T_i = p_i*V_i/(m_i*R)`
    pub t: [S; 3],
    /// protection valve flow, chamber 1 -> 2
    pub sigma_pv: S,
    /// magnet valve inlet flow, chamber 1 -> 3
    pub sigma_mv_in: S,
    /// magnet valve exhaust flow, chamber 3 -> environment
    pub sigma_mv_exh: S,
    /// leak flow, chamber 2 -> environment (circuit defect)
    pub sigma_leak: S,
    /// flow out of the output chamber into the brake circuit: the input `sigmaS` by flow, the
    /// line's flow to `pCircuit` by pressure
    pub sigma_s: S,
    pub regime_pv: Regime,
    pub regime_mv_in: Regime,
    pub regime_mv_exh: Regime,
    /// gas speed at the protection valve's vena contracta (0 while seated)
    pub s_pv: S,
    /// cone pitch angle (22)
    pub phi: S,
    /// boundary diameter between the p1 and p2 surfaces (23)-(24)
    pub db: S,
    pub f_pv1: S,
    pub f_pv2: S,
    pub f_pv_lim: S,
    pub f_mv_lim: S,
    pub f_mag: S,
    pub a_pv: S,
    pub a_mv_in: S,
    pub a_mv_exh: S,
    pub a_leak: S,
    /// total magnetic resistance `R_sum`
    pub r_sum: S,
    /// inductance `L = N^2/R_sum` (20)
    pub inductance: S,
    /// `dq/dt`
    pub dq: [S; NQ],
}

impl<S: Copy> Evaluation<S> {
    /// The same quantities through `f`: for an evaluation over dual numbers, their values
    /// or one direction's derivatives, which every output's getter then reads as it reads
    /// the values.
    pub fn map<T>(&self, mut f: impl FnMut(S) -> T) -> Evaluation<T> {
        // Fields are visited in the order written here, which `linear::union` relies on.
        Evaluation {
            t: self.t.map(&mut f),
            sigma_pv: f(self.sigma_pv),
            sigma_mv_in: f(self.sigma_mv_in),
            sigma_mv_exh: f(self.sigma_mv_exh),
            sigma_leak: f(self.sigma_leak),
            sigma_s: f(self.sigma_s),
            regime_pv: self.regime_pv,
            regime_mv_in: self.regime_mv_in,
            regime_mv_exh: self.regime_mv_exh,
            s_pv: f(self.s_pv),
            phi: f(self.phi),
            db: f(self.db),
            f_pv1: f(self.f_pv1),
            f_pv2: f(self.f_pv2),
            f_pv_lim: f(self.f_pv_lim),
            f_mv_lim: f(self.f_mv_lim),
            f_mag: f(self.f_mag),
            a_pv: f(self.a_pv),
            a_mv_in: f(self.a_mv_in),
            a_mv_exh: f(self.a_mv_exh),
            a_leak: f(self.a_leak),
            r_sum: f(self.r_sum),
            inductance: f(self.inductance),
            dq: self.dq.map(&mut f),
        }
    }
}

/// Enthalpy flow of a signed mass flow, carried at the upstream temperature:
/// `H(sigma; Ta, Tb) = cp*sigma*Ta` for forward flow, `cp*sigma*Tb` for back-flow.
#[inline]
fn enthalpy_flow<S: Scalar>(cp: f64, sigma: S, forward: bool, ta: S, tb: S) -> S {
    sigma * if forward { ta } else { tb } * cp
}

/// Stroke limiter (1)-(3) in the given contact state: `-c*x` below 0, `-c*(x - xmax)` above.
/// With contact damping `k > 0` (beyond the paper; `Params::zetaPVlim`, `zetaMVlim`) the
/// contact also damps, `-k*v`, and its force never points into the limiter: a damped contact
/// lets go when it stops pushing instead of pulling the body back (Kelvin-Voigt's
/// artefact). `k == 0` is the paper's spring to the bit.
#[inline]
fn limiter_force<S: Scalar>(c: f64, k: f64, x: S, v: S, xmax: f64, below: bool, above: bool) -> S {
    let spring = if below {
        x * -c
    } else if above {
        (x - xmax) * -c
    } else {
        return S::cst(0.0);
    };
    if k == 0.0 {
        return spring;
    }
    let f = spring - v * k;
    // below 0 the limiter pushes up (f >= 0), above xmax down (f <= 0)
    let holds = if below { f.v() > 0.0 } else { f.v() < 0.0 };
    if holds {
        f
    } else {
        S::cst(0.0)
    }
}

/// The damping coefficient of a contact of damping ratio `zeta` for a body of mass `m` on a
/// limiter of stiffness `c`: `2*zeta*sqrt(c*m)`.
#[inline]
fn contact_damping(zeta: f64, c: f64, m: f64) -> f64 {
    if zeta == 0.0 {
        0.0
    } else {
        2.0 * zeta * (c * m).sqrt()
    }
}

/// Evaluate the model at state `x`, disturbances `dist`, voltage `u` in the located `mode`.
pub fn evaluate<S: Scalar>(
    p: &Params,
    x: &[S; NQ],
    dist: &[S; ND],
    u: S,
    mode: Mode,
) -> Evaluation<S> {
    evaluate_with(p, &Gas::new(p.kappa, p.R), x, dist, u, mode)
}

/// The temperature `T = p*V/(m*R)` of chamber `k` (from 0) of mass `m` at pressure `pr`: in
/// [`evaluate`], and alone where a temperature is read without the rest of the model.
#[inline(always)]
pub fn chamber_temperature<S: Scalar>(p: &Params, k: usize, m: S, pr: S) -> S {
    let v = match k {
        0 => p.V1,
        1 => p.V2,
        _ => p.V3,
    };
    pr * v / (m * p.R)
}

/// [`evaluate`] with the gas constants computed once by the caller (the solver's hot path).
/// Inlined so that a caller wanting only `dq` does not pay for assembling every output.
#[inline(always)]
pub fn evaluate_with<S: Scalar>(
    p: &Params,
    gas: &Gas,
    x: &[S; NQ],
    dist: &[S; ND],
    u: S,
    mode: Mode,
) -> Evaluation<S> {
    let gas = *gas;
    let cp = gas.cp();
    let [m1, p1, m2, p2, m3, p3, x_pv, v_pv, x_mv, v_mv, i] = *x;
    let [sigma_c, t_c, sigma_s_in, t_s, t_env, p_env, p_circuit] = *dist;
    let vol = [p.V1, p.V2, p.V3];

    // Chamber temperatures and densities.
    let t = [
        chamber_temperature(p, 0, m1, p1),
        chamber_temperature(p, 1, m2, p2),
        chamber_temperature(p, 2, m3, p3),
    ];
    let chamber = |pr: S, m: S, v: f64, temp: S| Side {
        p: pr,
        rho: m / v,
        t: temp,
    };
    let c1 = chamber(p1, m1, vol[0], t[0]);
    let c2 = chamber(p2, m2, vol[1], t[1]);
    let c3 = chamber(p3, m3, vol[2], t[2]);
    let env = Side {
        p: p_env,
        rho: p_env / (t_env * p.R),
        t: t_env,
    };

    // Streaming cross-sections (25), (33), MODEL.md's curtain areas up to the port area.
    let seated = mode.pv == PvRegion::Seated;
    let a_pv = (!seated).then(|| x_pv * (PI * p.d2));
    let a_mv_in = match mode.mv {
        MvRegion::InletClosing => Some((-x_mv + p.xMVmax) * (PI * p.dMVin)),
        MvRegion::Released => None,
        _ => Some(S::cst(PI * p.dMVin * p.dMVin / 4.0)),
    };
    let a_mv_exh = match mode.mv {
        MvRegion::PulledIn => None,
        MvRegion::ExhaustOpening => Some(x_mv * (PI * p.dMVexh)),
        _ => Some(S::cst(PI * p.dMVexh * p.dMVexh / 4.0)),
    };
    let a_leak = (p.dS > 0.0).then(|| S::cst(PI * p.dS * p.dS / 4.0));

    // Orifice flows (27), (35), (36), (62), all signed a -> b.
    let o_pv: Orifice<S> = orifice(&gas, p.alphaPV, a_pv, &c1, &c2, p.dpLam);
    let o_in = orifice(&gas, p.alphaMV, a_mv_in, &c1, &c3, p.dpLam);
    let o_exh = orifice(&gas, p.alphaMV, a_mv_exh, &c3, &env, p.dpLam);
    let o_leak = orifice(&gas, p.alphaS, a_leak, &c2, &env, p.dpLam);
    let (s_pv_f, s_in, s_exh, s_leak) = (o_pv.flow, o_in.flow, o_exh.flow, o_leak.flow);
    // The circuit port (docs/model.md): by flow, the flow the circuit prescribes; by pressure,
    // the line to the circuit's far end as one more orifice, its back-flow at TS.
    let sigma_s = if p.port_by_pressure() {
        let far = Side {
            p: p_circuit,
            rho: p_circuit / (t_s * p.R),
            t: t_s,
        };
        let a_line = S::cst(PI * p.dLine * p.dLine / 4.0);
        orifice(&gas, p.alphaLine, Some(a_line), &c2, &far, p.dpLam).flow
    } else {
        sigma_s_in
    };
    let zero = S::cst(0.0);
    let (a_pv, a_mv_in, a_mv_exh, a_leak) = (
        a_pv.unwrap_or(zero),
        a_mv_in.unwrap_or(zero),
        a_mv_exh.unwrap_or(zero),
        a_leak.unwrap_or(zero),
    );

    // Mass balances (4)-(6) with the leak of 4.1.2.
    let dm1 = sigma_c - s_pv_f - s_in;
    let dm2 = s_pv_f - sigma_s - s_leak;
    let dm3 = s_in - s_exh;

    // Internal energy balances (7)-(9), upstream enthalpy; heat transfer Q_i = -k_i*A_i*(T_i - Tenv).
    let h_pv = enthalpy_flow(cp, s_pv_f, o_pv.regime.forward(), t[0], t[1]);
    let h_in = enthalpy_flow(cp, s_in, o_in.regime.forward(), t[0], t[2]);
    let h_exh = enthalpy_flow(cp, s_exh, o_exh.regime.forward(), t[2], t_env);
    let h_leak = enthalpy_flow(cp, s_leak, o_leak.regime.forward(), t[1], t_env);
    let h_s = enthalpy_flow(cp, sigma_s, sigma_s.v() >= 0.0, t[1], t_s);
    let q1 = (t[0] - t_env) * (-p.k1 * p.A1);
    let q2 = (t[1] - t_env) * (-p.k2 * p.A2);
    let q3 = (t[2] - t_env) * (-p.k3 * p.A3);
    let du1 = sigma_c * t_c * cp - h_pv - h_in + q1;
    let du2 = h_pv - h_s - h_leak + q2;
    let du3 = h_in - h_exh + q3;
    // dp_i/dt = (kappa-1)/V_i * dU_i/dt (MODEL.md errata for (45)).
    let dp1 = du1 * ((p.kappa - 1.0) / vol[0]);
    let dp2 = du2 * ((p.kappa - 1.0) / vol[1]);
    let dp3 = du3 * ((p.kappa - 1.0) / vol[2]);

    // Protection valve piston (15)-(16), (22)-(24); seated means zero opening.
    let s_pv = if seated { S::cst(0.0) } else { o_pv.speed };
    let phi = s_pv * p.a2 + p.a1;
    let x_open = if seated { S::cst(0.0) } else { x_pv };
    let db = -(x_open * phi.tan() * 2.0) + p.d2;
    let f_pv1 = p1 * (PI / 4.0) * (-(db * db) + p.d1 * p.d1);
    let f_pv2 = p2 * (PI / 4.0) * (db * db);
    let f_pv_lim = limiter_force(
        p.cPVlim,
        contact_damping(p.zetaPVlim, p.cPVlim, p.mPV),
        x_pv,
        v_pv,
        p.xPVmax,
        seated,
        mode.pv == PvRegion::AtStop,
    );
    let dv_pv =
        (f_pv1 + f_pv2 - (x_pv + p.x0PV) * p.cPV - v_pv * p.kPV - p3 * (PI / 4.0 * p.d1 * p.d1)
            + f_pv_lim)
            / p.mPV;

    // Magnet valve body and coil (17)-(21), (29)-(31) with MODEL.md's signs: the magnet pulls
    // the air gap xMV shut, the spring pushes it open.
    let mu_a = MU0 * PI * p.dMB * p.dMB / 4.0;
    let r_sum = x_mv / mu_a + (p.RMF + p.RMP + p.RMC1 + p.RMB);
    let ni = i * p.N;
    let f_mag = ni * ni / (r_sum * r_sum * (2.0 * mu_a));
    let f_mv_lim = limiter_force(
        p.cMVlim,
        contact_damping(p.zetaMVlim, p.cMVlim, p.mMV),
        x_mv,
        v_mv,
        p.xMVmax,
        mode.mv == MvRegion::PulledIn,
        mode.mv == MvRegion::Released,
    );
    let dv_mv = ((-x_mv + p.x0MV) * p.cMV - f_mag - v_mv * p.kMV + f_mv_lim) / p.mMV;
    // Input-affine (43): U enters only here, as R_sum/N^2 * U.
    let di = r_sum / (p.N * p.N) * (u - i * p.Rel) + i * v_mv / (r_sum * mu_a);

    Evaluation {
        t,
        sigma_pv: s_pv_f,
        sigma_mv_in: s_in,
        sigma_mv_exh: s_exh,
        sigma_leak: s_leak,
        sigma_s,
        regime_pv: o_pv.regime,
        regime_mv_in: o_in.regime,
        regime_mv_exh: o_exh.regime,
        s_pv,
        phi,
        db,
        f_pv1,
        f_pv2,
        f_pv_lim,
        f_mv_lim,
        f_mag,
        a_pv,
        a_mv_in,
        a_mv_exh,
        a_leak,
        r_sum,
        inductance: S::cst(p.N * p.N) / r_sum,
        dq: [dm1, dp1, dm2, dp2, dm3, dp3, v_pv, dv_pv, v_mv, dv_mv, di],
    }
}

/// `dq/dt` alone, in `f64`.
pub fn rhs(p: &Params, x: &[f64; NQ], dist: &[f64; ND], u: f64, mode: Mode) -> [f64; NQ] {
    evaluate(p, x, dist, u, mode).dq
}

/// [`rhs`] with precomputed gas constants.
pub fn rhs_with(
    p: &Params,
    gas: &Gas,
    x: &[f64; NQ],
    dist: &[f64; ND],
    u: f64,
    mode: Mode,
) -> [f64; NQ] {
    evaluate_with(p, gas, x, dist, u, mode).dq
}

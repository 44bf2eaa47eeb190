//! State, disturbance and input vectors in the paper's order (37)-(39), and the physical
//! validity check the solver and the FMU apply to a state.

use super::params::Params;

/// Number of states.
pub const NQ: usize = 11;
/// Number of disturbances.
pub const ND: usize = 6;

/// Indices into the state vector `q = [m1, p1, m2, p2, m3, p3, xPV, vPV, xMV, vMV, I]` (37).
pub mod q {
    pub const M1: usize = 0;
    pub const P1: usize = 1;
    pub const M2: usize = 2;
    pub const P2: usize = 3;
    pub const M3: usize = 4;
    pub const P3: usize = 5;
    pub const XPV: usize = 6;
    pub const VPV: usize = 7;
    pub const XMV: usize = 8;
    pub const VMV: usize = 9;
    pub const I: usize = 10;
    pub const NAMES: [&str; super::NQ] = [
        "m1", "p1", "m2", "p2", "m3", "p3", "xPV", "vPV", "xMV", "vMV", "I",
    ];
}

/// Indices into the disturbance vector `d = [sigmaC, TC, sigmaS, TS, Tenv, penv]` (38).
pub mod d {
    pub const SIGMA_C: usize = 0;
    pub const TC: usize = 1;
    pub const SIGMA_S: usize = 2;
    pub const TS: usize = 3;
    pub const TENV: usize = 4;
    pub const PENV: usize = 5;
    pub const NAMES: [&str; super::ND] = ["sigmaC", "TC", "sigmaS", "TS", "Tenv", "penv"];
}

pub type State = [f64; NQ];
pub type Disturbance = [f64; ND];

/// The inputs held over a step: disturbances `d` and the solenoid voltage `U` (39).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Inputs {
    pub d: Disturbance,
    pub u: f64,
}

impl Default for Inputs {
    /// The paper's fill-up disturbances (59) with the magnet valve off.
    fn default() -> Self {
        Inputs {
            d: [0.01, 293.0, 0.0, 293.0, 293.0, 1e5],
            u: 0.0,
        }
    }
}

/// Chamber masses from pressure and temperature, `m_i = p_i*V_i/(R*T_i)`, as MODEL.md asks for
/// every start state.
pub fn with_consistent_masses(mut x: State, p: &Params, t0: [f64; 3]) -> State {
    let v = [p.V1, p.V2, p.V3];
    // The state starts with the (mass, pressure) pairs of the three chambers.
    for ((pair, vol), temp) in x.chunks_exact_mut(2).zip(v).zip(t0) {
        if let [m, pr] = pair {
            *m = *pr * vol / (p.R * temp);
        }
    }
    x
}

/// The state the parameters' start temperatures and the given pressures and mechanics imply.
pub fn start_state(p: &Params, pressures: [f64; 3], mech: [f64; 5]) -> State {
    let mut x = [0.0; NQ];
    x[q::P1] = pressures[0];
    x[q::P2] = pressures[1];
    x[q::P3] = pressures[2];
    x[q::XPV] = mech[0];
    x[q::VPV] = mech[1];
    x[q::XMV] = mech[2];
    x[q::VMV] = mech[3];
    x[q::I] = mech[4];
    with_consistent_masses(x, p, [p.T1_0, p.T2_0, p.T3_0])
}

/// Why a state is not physical.
#[derive(Clone, Debug, PartialEq)]
pub struct InvalidState(pub String);

impl std::fmt::Display for InvalidState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// The quick form of [`check_state`] for the solver's hot path: no message, no allocation.
#[inline]
pub fn is_valid(x: &State, p: &Params) -> bool {
    let finite = x.iter().all(|v| v.is_finite());
    let chamber = |m: f64, pr: f64, v: f64| m > 0.0 && pr > 0.0 && (pr * v / (m * p.R)).is_finite();
    finite
        && chamber(x[q::M1], x[q::P1], p.V1)
        && chamber(x[q::M2], x[q::P2], p.V2)
        && chamber(x[q::M3], x[q::P3], p.V3)
}

/// Masses, pressures and temperatures positive and finite; every component finite.
pub fn check_state(x: &State, p: &Params) -> Result<(), InvalidState> {
    for (name, v) in q::NAMES.iter().zip(x.iter()) {
        if !v.is_finite() {
            return Err(InvalidState(format!("state {name} = {v} is not finite")));
        }
    }
    // With finite positive masses and pressures the temperatures p*V/(m*R) are positive; they
    // can still overflow when a chamber is all but emptied.
    let vols = [p.V1, p.V2, p.V3];
    for (k, (pair, vol)) in x.chunks_exact(2).zip(vols.iter()).enumerate() {
        let &[m, pr] = pair else { continue };
        if m <= 0.0 {
            return Err(InvalidState(format!(
                "chamber {} mass m{} = {m} kg is not positive (the chamber was emptied)",
                k + 1,
                k + 1
            )));
        }
        if pr <= 0.0 {
            return Err(InvalidState(format!(
                "chamber {} pressure p{} = {pr} Pa is not positive",
                k + 1,
                k + 1
            )));
        }
        if !(pr * vol / (m * p.R)).is_finite() {
            return Err(InvalidState(format!(
                "chamber {} temperature T{} is not finite (m{} = {m} kg)",
                k + 1,
                k + 1,
                k + 1
            )));
        }
    }
    Ok(())
}

/// Inputs that the model cannot take: non-finite values, `sigmaC < 0` (A6), non-positive
/// temperatures or environment pressure.
pub fn check_inputs(i: &Inputs) -> Result<(), InvalidState> {
    for (name, v) in d::NAMES.iter().zip(i.d.iter()) {
        if !v.is_finite() {
            return Err(InvalidState(format!("input {name} = {v} is not finite")));
        }
    }
    if !i.u.is_finite() {
        return Err(InvalidState(format!("input U = {} is not finite", i.u)));
    }
    if i.d[d::SIGMA_C] < 0.0 {
        return Err(InvalidState(format!(
            "input sigmaC = {} kg/s is negative (the compressor only delivers, A6)",
            i.d[d::SIGMA_C]
        )));
    }
    for (k, (name, v)) in d::NAMES.iter().zip(i.d.iter()).enumerate() {
        let must_be_positive = matches!(k, d::TC | d::TS | d::TENV | d::PENV);
        if must_be_positive && *v <= 0.0 {
            return Err(InvalidState(format!("input {name} = {v} must be > 0")));
        }
    }
    Ok(())
}

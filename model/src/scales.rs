//! The physical scale of each state: what the solver's absolute tolerance is the relative
//! tolerance times, so that one number (the FMI tolerance) sets the accuracy of every state.
//!
//! - pressures: 1 bar, the scale of every pressure difference in the valve (masses: the
//!   chamber's air at 1 bar and 293 K);
//! - strokes: [`STROKE_SCALE`], so that at the default rtol of 1e-6 strokes are resolved to
//!   0.1 nm, far below the smallest limiter penetration (5 nm);
//! - speeds: the stroke tolerance times the body's limiter frequency `sqrt(c_lim/m)`: in a
//!   limiter contact a stroke error `d` and a speed error `w*d` carry the same energy
//!   (`c*d^2/2 = m*(w*d)^2/2`), so neither is resolved beyond the other;
//! - current: 1 A.

use super::params::Params;
use super::state::{q, State, NQ};

pub const STROKE_SCALE: f64 = 2e-5;
/// Whatever `rtol`, strokes are resolved to this (and speeds to it times the limiter
/// frequency), so that a loose tolerance still sees every limiter contact: penetrations are
/// 5 nm to 0.7 um.
pub const STROKE_CAP: f64 = 1e-9;

/// The scale of each state of a valve with parameters `params`.
pub fn scales(params: &Params) -> State {
    let m_nom = |v: f64| 1e5 * v / (params.R * 293.0);
    let w_pv = (params.cPVlim / params.mPV).sqrt();
    let w_mv = (params.cMVlim / params.mMV).sqrt();
    [
        m_nom(params.V1),
        1e5,
        m_nom(params.V2),
        1e5,
        m_nom(params.V3),
        1e5,
        STROKE_SCALE,
        STROKE_SCALE * w_pv,
        STROKE_SCALE,
        STROKE_SCALE * w_mv,
        1.0,
    ]
}

/// The absolute tolerance of each state for the relative tolerance `rtol`.
pub fn atol(scale: &State, rtol: f64) -> State {
    let mut a = [0.0; NQ];
    for (i, (ai, scale)) in a.iter_mut().zip(scale.iter()).enumerate() {
        *ai = rtol * scale;
        if matches!(i, q::XPV | q::VPV | q::XMV | q::VMV) {
            *ai = ai.min(STROKE_CAP / STROKE_SCALE * scale);
        }
    }
    a
}

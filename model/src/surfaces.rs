//! Switching surfaces (MODEL.md "Hybrid items and their switching surfaces") as continuous
//! event indicators: `x - x_k` for strokes, `pa - pb` for flow directions, `r - rc` for
//! choking. Never a flow: a flow is identically zero while its valve is shut.

use super::mode::{Mode, MvRegion, PvRegion};
use super::orifice::Gas;
use super::params::Params;
use super::state::{d, q, Inputs, State};

/// Whether the solver must stop on a surface.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Handling {
    /// the right-hand side or its Jacobian jumps: locate the crossing and restart there
    Located,
    /// continuous with a kink the error control absorbs: watched, not stopped on
    Tracked,
}

/// One switching surface.
#[derive(Clone, Copy, Debug)]
pub struct Surface {
    pub name: &'static str,
    pub handling: Handling,
}

/// The located surfaces come first, in the order [`located_indicators`] returns them.
pub const SURFACES: [Surface; 15] = [
    located("xPV = 0 (valve seat: opens/shuts, seat limiter)"),
    located("xPV = xPVmax (piston upper stop)"),
    located("xMV = 0 (magnet valve lower stop, exhaust shut)"),
    located("xMV = dMVexh/4 (exhaust area saturates)"),
    located("xMV = xMVmax - dMVin/4 (inlet area saturates)"),
    located("xMV = xMVmax (magnet valve upper stop, inlet shut)"),
    tracked("p1 - p2 = 0 (protection valve flow direction)"),
    tracked("p1 - p3 = 0 (magnet valve inlet flow direction)"),
    tracked("p3 - penv = 0 (exhaust flow direction)"),
    tracked("p2 - penv = 0 (leak flow direction)"),
    tracked("p2/p1 - rc = 0 (protection valve forward choking)"),
    tracked("p1/p2 - rc = 0 (protection valve back-flow choking)"),
    tracked("p3/p1 - rc = 0 (magnet valve inlet forward choking)"),
    tracked("p1/p3 - rc = 0 (magnet valve inlet back-flow choking)"),
    tracked("penv/p3 - rc = 0 (exhaust choking)"),
];

/// Number of located surfaces.
pub const N_LOCATED: usize = 6;

const fn located(name: &'static str) -> Surface {
    Surface {
        name,
        handling: Handling::Located,
    }
}
const fn tracked(name: &'static str) -> Surface {
    Surface {
        name,
        handling: Handling::Tracked,
    }
}

/// The located indicators: strokes against the piston's and the magnet valve's breakpoints.
pub fn located_indicators(x: &State, p: &Params) -> [f64; N_LOCATED] {
    let (xpv, xmv) = (x[q::XPV], x[q::XMV]);
    [
        xpv,
        xpv - p.xPVmax,
        xmv,
        xmv - p.dMVexh / 4.0,
        xmv - (p.xMVmax - p.dMVin / 4.0),
        xmv - p.xMVmax,
    ]
}

/// Every indicator, located ones first (same order as [`SURFACES`]).
pub fn all_indicators(x: &State, inputs: &Inputs, p: &Params) -> [f64; 15] {
    let rc = Gas::new(p.kappa, p.R).rc;
    let (p1, p2, p3) = (x[q::P1], x[q::P2], x[q::P3]);
    let penv = inputs.d[d::PENV];
    let l = located_indicators(x, p);
    [
        l[0],
        l[1],
        l[2],
        l[3],
        l[4],
        l[5],
        p1 - p2,
        p1 - p3,
        p3 - penv,
        p2 - penv,
        p2 / p1 - rc,
        p1 / p2 - rc,
        p3 / p1 - rc,
        p1 / p3 - rc,
        penv / p3 - rc,
    ]
}

/// The mode after located surface `k` was crossed in the given direction.
pub fn mode_after_crossing(mode: Mode, k: usize, upward: bool) -> Mode {
    match k {
        0 | 1 => Mode {
            pv: PvRegion::crossed(k, upward),
            mv: mode.mv,
        },
        _ => Mode {
            pv: mode.pv,
            mv: MvRegion::crossed(k - 2, upward),
        },
    }
}

/// Which side of located surface `k` the mode puts the state on (true = above).
pub fn mode_side(mode: Mode, k: usize) -> bool {
    match k {
        0 => mode.pv != PvRegion::Seated,
        1 => mode.pv == PvRegion::AtStop,
        _ => mode.mv.index() > k - 2,
    }
}

/// The mode of the state `x` reached at an event from `mode`: each located surface the state
/// has reached (to within 1e-10 of the stroke's range, where an importer's root finder leaves
/// it) and is moving across is crossed; the others keep their side.
pub fn mode_at_event(x: &State, mode: Mode, p: &Params) -> Mode {
    let z = located_indicators(x, p);
    let mut m = mode;
    for (k, zk) in z.iter().enumerate() {
        let (range, speed) = if k < 2 {
            (p.xPVmax, x[q::VPV])
        } else {
            (p.xMVmax, x[q::VMV])
        };
        let eps = 1e-10 * range;
        let upper = mode_side(m, k);
        let crossed = if upper {
            *zk < -eps || (zk.abs() <= eps && speed < 0.0)
        } else {
            *zk > eps || (zk.abs() <= eps && speed > 0.0)
        };
        if crossed {
            m = mode_after_crossing(m, k, !upper);
        }
    }
    m
}

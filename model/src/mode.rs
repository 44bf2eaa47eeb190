//! Hybrid modes: the located mode the solver holds fixed within a step, and the report of
//! which of the paper's 34 hybrid states (2.5.1, MODEL.md "Hybrid items") are active.

use super::equations::evaluate;
use super::params::Params;
use super::state::{q, Inputs, State};
use serde::{Deserialize, Serialize};

/// Protection valve piston region: cross-section (2 states) and stroke limiter (3 states) change
/// on the same two surfaces `xPV = 0` and `xPV = xPVmax`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum PvRegion {
    /// `xPV <= 0`: shut, pressed into the seat's limiter
    Seated,
    /// `0 < xPV <= xPVmax`: open, free stroke
    Open,
    /// `xPV > xPVmax`: on the upper stroke limiter
    AtStop,
}

/// Magnet valve body region: the five cross-section states, which contain the three limiter
/// states (`xMV` is the air gap: 0 = pulled in, `xMVmax` = released).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum MvRegion {
    /// `xMV <= 0`: on the lower limiter, exhaust shut, inlet fully open
    PulledIn,
    /// `0 < xMV < dMVexh/4`: exhaust curtain opening
    ExhaustOpening,
    /// `dMVexh/4 <= xMV <= xMVmax - dMVin/4`: both ports at full area
    BothOpen,
    /// `xMVmax - dMVin/4 < xMV < xMVmax`: inlet curtain closing
    InletClosing,
    /// `xMV >= xMVmax`: on the upper limiter, inlet shut
    Released,
}

/// The located part of the hybrid state: what the right-hand side holds fixed within a step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Mode {
    pub pv: PvRegion,
    pub mv: MvRegion,
}

impl PvRegion {
    /// In [`PvRegion::index`] order.
    pub const ALL: [PvRegion; 3] = [PvRegion::Seated, PvRegion::Open, PvRegion::AtStop];
    pub fn of(x: f64, p: &Params) -> Self {
        if x <= 0.0 {
            PvRegion::Seated
        } else if x <= p.xPVmax {
            PvRegion::Open
        } else {
            PvRegion::AtStop
        }
    }
    /// The region after crossing surface `k` (0: `xPV = 0`, 1: `xPV = xPVmax`) upwards or not.
    pub fn crossed(k: usize, upward: bool) -> Self {
        match (k, upward) {
            (0, false) => PvRegion::Seated,
            (0, true) | (_, false) => PvRegion::Open,
            (_, true) => PvRegion::AtStop,
        }
    }
    pub fn index(self) -> usize {
        self as usize
    }
}

impl MvRegion {
    /// In [`MvRegion::index`] order, the order of the air gap.
    pub const ALL: [MvRegion; 5] = [
        MvRegion::PulledIn,
        MvRegion::ExhaustOpening,
        MvRegion::BothOpen,
        MvRegion::InletClosing,
        MvRegion::Released,
    ];
    pub fn of(x: f64, p: &Params) -> Self {
        if x <= 0.0 {
            MvRegion::PulledIn
        } else if x < p.dMVexh / 4.0 {
            MvRegion::ExhaustOpening
        } else if x <= p.xMVmax - p.dMVin / 4.0 {
            MvRegion::BothOpen
        } else if x < p.xMVmax {
            MvRegion::InletClosing
        } else {
            MvRegion::Released
        }
    }
    /// The region after crossing breakpoint `k` (0: `xMV = 0`, 1: `dMVexh/4`,
    /// 2: `xMVmax - dMVin/4`, 3: `xMVmax`) upwards or not.
    pub fn crossed(k: usize, upward: bool) -> Self {
        let idx = if upward { k + 1 } else { k };
        Self::ALL.get(idx).copied().unwrap_or(MvRegion::Released)
    }
    pub fn index(self) -> usize {
        self as usize
    }
}

impl Mode {
    /// The mode a state implies. On a surface itself (a body at rest exactly on its seat, as in
    /// the paper's start states) the side is the one the motion goes to: the sign of the
    /// velocity, else of the acceleration.
    pub fn of_state(x: &State, inputs: &Inputs, p: &Params) -> Self {
        let mut mode = Mode {
            pv: PvRegion::of(x[q::XPV], p),
            mv: MvRegion::of(x[q::XMV], p),
        };
        let f = evaluate(p, x, &inputs.d, inputs.u, mode).dq;
        let heading_up = |v: f64, a: f64| if v != 0.0 { v > 0.0 } else { a > 0.0 };
        for (k, surface) in [0.0, p.xPVmax].into_iter().enumerate() {
            if x[q::XPV] == surface {
                mode.pv = PvRegion::crossed(k, heading_up(x[q::VPV], f[q::VPV]));
            }
        }
        let mv_surfaces = [0.0, p.dMVexh / 4.0, p.xMVmax - p.dMVin / 4.0, p.xMVmax];
        for (k, surface) in mv_surfaces.into_iter().enumerate() {
            if x[q::XMV] == surface {
                mode.mv = MvRegion::crossed(k, heading_up(x[q::VMV], f[q::VMV]));
            }
        }
        mode
    }

    /// A short name for logs.
    pub fn describe(&self) -> String {
        format!("piston {:?}, magnet valve {:?}", self.pv, self.mv)
    }
}

/// The hybrid items of the paper's section 2.5.1, each with its state names. 34 states in all.
pub const HYBRID_ITEMS: [(&str, &[&str]); 10] = [
    (
        "energy, chamber 1",
        &[
            "PV flow forward, MV inlet forward",
            "PV flow forward, MV inlet back",
            "PV flow back, MV inlet forward",
            "PV flow back, MV inlet back",
        ],
    ),
    (
        "energy, chamber 2",
        &[
            "PV flow forward, sigmaS out",
            "PV flow forward, sigmaS back",
            "PV flow back, sigmaS out",
            "PV flow back, sigmaS back",
        ],
    ),
    ("energy, chamber 3", &["MV inlet forward", "MV inlet back"]),
    ("PV cross-section", &["shut", "open"]),
    (
        "MV cross-sections",
        &[
            "pulled in (exhaust shut)",
            "exhaust opening",
            "both ports full",
            "inlet closing",
            "released (inlet shut)",
        ],
    ),
    ("PV stroke limiter", &["seat contact", "free", "upper stop"]),
    ("MV stroke limiter", &["lower stop", "free", "upper stop"]),
    (
        "PV flow and speed",
        &[
            "closed",
            "forward subsonic",
            "forward choked",
            "back subsonic",
            "back choked",
        ],
    ),
    (
        "MV inlet flow",
        &[
            "forward subsonic",
            "forward choked",
            "back subsonic",
            "back choked",
        ],
    ),
    ("MV exhaust flow", &["subsonic", "choked"]),
];

/// The FMU's Integer variables that report the active state of each hybrid item.
pub const HYBRID_VARIABLES: [&str; 10] = [
    "hybrid.energy1",
    "hybrid.energy2",
    "hybrid.energy3",
    "hybrid.pvSection",
    "hybrid.mvSection",
    "hybrid.pvLimiter",
    "hybrid.mvLimiter",
    "hybrid.pvFlow",
    "hybrid.mvInletFlow",
    "hybrid.mvExhaustFlow",
];

/// Items whose every change happens on a located surface (logged with its exact time).
pub const LOCATED_ITEMS: [usize; 4] = [3, 4, 5, 6];

/// Total number of hybrid states.
pub const N_HYBRID_STATES: usize = 34;

/// Which state of each hybrid item is active (index into `HYBRID_ITEMS[k].1`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct HybridReport(pub [usize; 10]);

impl HybridReport {
    /// The hybrid states active at `x` with `inputs`, read off the state (not the held mode).
    pub fn of(x: &State, inputs: &Inputs, p: &Params) -> Self {
        let mode = Mode {
            pv: PvRegion::of(x[q::XPV], p),
            mv: MvRegion::of(x[q::XMV], p),
        };
        let e = evaluate(p, x, &inputs.d, inputs.u, mode);
        let fwd = |s: f64| usize::from(s < 0.0);
        let pv_fwd = fwd(e.sigma_pv);
        let in_fwd = fwd(e.sigma_mv_in);
        let s_fwd = fwd(e.sigma_s);
        let flow4 =
            |r: super::orifice::Regime| usize::from(!r.forward()) * 2 + usize::from(r.choked());
        let xpv = x[q::XPV];
        let xmv = x[q::XMV];
        let limiter = |x: f64, xmax: f64| {
            if x < 0.0 {
                0
            } else if x <= xmax {
                1
            } else {
                2
            }
        };
        let pv_flow = if mode.pv == PvRegion::Seated {
            0
        } else {
            1 + flow4(e.regime_pv)
        };
        HybridReport([
            pv_fwd * 2 + in_fwd,
            pv_fwd * 2 + s_fwd,
            in_fwd,
            usize::from(mode.pv != PvRegion::Seated),
            mode.mv.index(),
            limiter(xpv, p.xPVmax),
            limiter(xmv, p.xMVmax),
            pv_flow,
            flow4(e.regime_mv_in),
            usize::from(e.regime_mv_exh.choked()),
        ])
    }

    /// Global indices 0..34 of the active states.
    pub fn global_indices(&self) -> [usize; 10] {
        let mut out = [0; 10];
        let mut base = 0;
        for ((o, s), (_, names)) in out.iter_mut().zip(self.0).zip(HYBRID_ITEMS.iter()) {
            *o = base + s;
            base += names.len();
        }
        out
    }

    /// "item: state" for each item.
    pub fn names(&self) -> Vec<String> {
        HYBRID_ITEMS
            .iter()
            .zip(self.0)
            .map(|((item, names), s)| format!("{item}: {}", names.get(s).unwrap_or(&"?")))
            .collect()
    }
}

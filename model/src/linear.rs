//! Exact partial derivatives of the state derivative and of the algebraic outputs with
//! respect to the knowns (the states (37) and the inputs (38)-(39)) at one point and hybrid
//! mode, by forward-mode dual numbers through [`evaluate`]: the directional derivatives of the
//! FMU, and the dependency lists of its `ModelStructure`.

use super::equations::{evaluate, Evaluation};
use super::mode::{Mode, MvRegion, PvRegion};
use super::params::Params;
use super::scalar::{Dual, Scalar};
use super::state::{Inputs, ND, NI, NQ};
use std::sync::OnceLock;

/// The number of knowns: the states, then the inputs in `state::INPUTS` order.
pub const NK: usize = NQ + NI;

/// Every quantity of [`evaluate`] differentiated along the direction `dx` of the states and
/// `du` of the inputs (the disturbances, then `U`): `J * [dx; du]` for each of them.
pub fn directional(
    p: &Params,
    x: &[f64; NQ],
    inputs: &Inputs,
    mode: Mode,
    dx: &[f64; NQ],
    du: &[f64; NI],
) -> Evaluation<f64> {
    let dual = |v: f64, d: f64| Dual::<1> { v, d: [d] };
    let mut xd = [Dual::<1>::cst(0.0); NQ];
    for ((slot, v), d) in xd.iter_mut().zip(x).zip(dx) {
        *slot = dual(*v, *d);
    }
    let mut dd = [Dual::<1>::cst(0.0); ND];
    for ((slot, v), d) in dd.iter_mut().zip(&inputs.d).zip(du) {
        *slot = dual(*v, *d);
    }
    let u = dual(inputs.u, du.get(ND).copied().unwrap_or(0.0));
    evaluate(p, &xd, &dd, u, mode).map(|s| s.d[0])
}

/// The dependency pattern over every located mode and both kinds of circuit port: the union
/// of the nonzero derivatives at 24 points spread over each of the 15 modes, with a leak (the
/// default has none) and every flow regime, and at 48 points with the circuit port by
/// pressure in one mode (what the line adds, a flow between chamber 2 and `pCircuit`, does not
/// depend on the located mode). Computed once.
pub fn pattern() -> &'static Evaluation<[bool; NK]> {
    static PATTERN: OnceLock<Evaluation<[bool; NK]>> = OnceLock::new();
    PATTERN.get_or_init(|| {
        let by_flow = Params {
            dS: 2e-3,
            ..Params::default()
        };
        let by_pressure = Params {
            circuitPort: 2.0,
            ..by_flow.clone()
        };
        let mut rng = SplitMix(0x51de_ba55);
        let none = Mode {
            pv: PvRegion::Open,
            mv: MvRegion::BothOpen,
        };
        let flow = pattern_of(&by_flow, &mut rng, &modes(), 24);
        union(&flow, &pattern_of(&by_pressure, &mut rng, &[none], 48))
    })
}

/// The 15 located modes.
fn modes() -> Vec<Mode> {
    PvRegion::ALL
        .into_iter()
        .flat_map(|pv| MvRegion::ALL.map(|mv| Mode { pv, mv }))
        .collect()
}

/// The union of the nonzero derivatives at `per_mode` points in each of `modes`, for `p`.
fn pattern_of(
    p: &Params,
    rng: &mut SplitMix,
    modes: &[Mode],
    per_mode: usize,
) -> Evaluation<[bool; NK]> {
    let none = Mode {
        pv: PvRegion::Open,
        mv: MvRegion::BothOpen,
    };
    let (x0, i0) = sample(rng, p, none);
    let mut acc = evaluate(p, &x0, &i0.d, i0.u, none).map(|_| [false; NK]);
    for &mode in modes {
        for _ in 0..per_mode {
            let (x, inputs) = sample(rng, p, mode);
            let xd = Dual::<NK>::vars(&x, 0);
            let dd = Dual::<NK>::vars(&inputs.d, NQ);
            let e = evaluate(p, &xd, &dd, Dual::var(inputs.u, NQ + ND), mode);
            acc = union(&acc, &e.map(|s| s.d.map(|d| d != 0.0)));
        }
    }
    acc
}

fn union(a: &Evaluation<[bool; NK]>, b: &Evaluation<[bool; NK]>) -> Evaluation<[bool; NK]> {
    // Evaluation::map visits the fields in one fixed order: list both, then refill.
    let fields = |e: &Evaluation<[bool; NK]>| -> Vec<[bool; NK]> {
        let mut v = Vec::new();
        e.map(|f| v.push(f));
        v
    };
    let (fa, fb) = (fields(a), fields(b));
    let mut merged = fa.iter().zip(fb.iter()).map(|(x, y)| {
        let mut m = [false; NK];
        for ((slot, p), q) in m.iter_mut().zip(x).zip(y) {
            *slot = *p || *q;
        }
        m
    });
    a.map(|_| merged.next().unwrap_or([false; NK]))
}

/// A deterministic generator: the pattern is the same on every build.
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn uniform(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

/// A point inside `mode`: pressures on both sides of each other and of the choke ratios,
/// temperatures 200-450 K, flows both ways.
fn sample(rng: &mut SplitMix, p: &Params, mode: Mode) -> ([f64; NQ], Inputs) {
    let mut pressure = || {
        let scale = if rng.next() < 0.3 { 0.5 } else { 1.0 };
        (rng.uniform(1.0e5, 2.0e6) * scale).max(0.6e5)
    };
    let pr = [pressure(), pressure(), pressure()];
    let [m1, m2, m3] = [(pr[0], p.V1), (pr[1], p.V2), (pr[2], p.V3)]
        .map(|(pk, v)| pk * v / (p.R * rng.uniform(200.0, 450.0)));
    let x_pv = match mode.pv {
        PvRegion::Seated => rng.uniform(-1e-6, 0.0),
        PvRegion::Open => rng.uniform(0.0, p.xPVmax),
        PvRegion::AtStop => rng.uniform(p.xPVmax, p.xPVmax + 1e-6),
    };
    let x_mv = match mode.mv {
        MvRegion::PulledIn => rng.uniform(-1e-5, 0.0),
        MvRegion::ExhaustOpening => rng.uniform(0.0, p.dMVexh / 4.0),
        MvRegion::BothOpen => rng.uniform(p.dMVexh / 4.0, p.xMVmax - p.dMVin / 4.0),
        MvRegion::InletClosing => rng.uniform(p.xMVmax - p.dMVin / 4.0, p.xMVmax),
        MvRegion::Released => rng.uniform(p.xMVmax, p.xMVmax + 1e-5),
    };
    let [p1, p2, p3] = pr;
    let x = [
        m1,
        p1,
        m2,
        p2,
        m3,
        p3,
        x_pv,
        rng.uniform(-0.5, 0.5),
        x_mv,
        rng.uniform(-1.0, 1.0),
        rng.uniform(0.0, 1.0),
    ];
    let d = [
        rng.uniform(0.0, 0.02),
        rng.uniform(250.0, 350.0),
        rng.uniform(-0.01, 0.01),
        rng.uniform(250.0, 350.0),
        rng.uniform(250.0, 350.0),
        rng.uniform(0.8e5, 1.2e5),
        // the circuit's far end on both sides of p2 and of its choke ratios
        if p.port_by_pressure() {
            (rng.uniform(1.0e5, 2.0e6) * if rng.next() < 0.3 { 0.5 } else { 1.0 }).max(0.6e5)
        } else {
            1e5
        },
    ];
    (
        x,
        Inputs {
            d,
            u: rng.uniform(0.0, 24.0),
        },
    )
}

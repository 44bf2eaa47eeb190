//! Random points of the model covering every hybrid state, shared by the model's tests and
//! the directional-derivative tests through the C API.
// Each user takes what it needs of this helper.
#![allow(dead_code)]

use protection_valve::model::orifice::Gas;
use protection_valve::model::state::{d, q};
use protection_valve::model::{Inputs, Mode, MvRegion, Params, PvRegion, NQ};

/// SplitMix64: a deterministic generator so every run tests the same states.
pub struct Rng(pub u64);
impl Rng {
    pub fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn uniform(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

pub fn mode_of(x: &[f64; NQ], p: &Params) -> Mode {
    Mode {
        pv: PvRegion::of(x[q::XPV], p),
        mv: MvRegion::of(x[q::XMV], p),
    }
}

/// A random state covering every hybrid state: pressures on both sides of each other and of
/// the choke ratios, strokes in every region, temperatures 200..450 K.
pub fn random_sample(rng: &mut Rng, p: &Params) -> ([f64; NQ], Inputs) {
    let mut x = [0.0; NQ];
    let pick = |rng: &mut Rng| rng.uniform(1.0e5, 2.0e6) * if rng.next() < 0.3 { 0.5 } else { 1.0 };
    x[q::P1] = pick(rng).max(0.6e5);
    x[q::P2] = pick(rng).max(0.6e5);
    x[q::P3] = pick(rng).max(0.6e5);
    let vols = [p.V1, p.V2, p.V3];
    for k in 0..3 {
        let t = rng.uniform(200.0, 450.0);
        x[2 * k] = x[2 * k + 1] * vols[k] / (p.R * t);
    }
    x[q::XPV] = match (rng.next() * 3.0) as u32 {
        0 => rng.uniform(-1e-6, 0.0),
        1 => rng.uniform(0.0, p.xPVmax),
        _ => rng.uniform(p.xPVmax, p.xPVmax + 1e-6),
    };
    x[q::VPV] = rng.uniform(-0.5, 0.5);
    x[q::XMV] = match (rng.next() * 5.0) as u32 {
        0 => rng.uniform(-1e-5, 0.0),
        1 => rng.uniform(0.0, p.dMVexh / 4.0),
        2 => rng.uniform(p.dMVexh / 4.0, p.xMVmax - p.dMVin / 4.0),
        3 => rng.uniform(p.xMVmax - p.dMVin / 4.0, p.xMVmax),
        _ => rng.uniform(p.xMVmax, p.xMVmax + 1e-5),
    };
    x[q::VMV] = rng.uniform(-1.0, 1.0);
    x[q::I] = rng.uniform(0.0, 1.0);
    let inputs = Inputs {
        d: [
            rng.uniform(0.0, 0.02),
            rng.uniform(250.0, 350.0),
            rng.uniform(-0.01, 0.01),
            rng.uniform(250.0, 350.0),
            rng.uniform(250.0, 320.0),
            rng.uniform(0.8e5, 1.2e5),
            // pCircuit, for the pressure port
            rng.uniform(0.6e5, 1.5e6),
        ],
        u: rng.uniform(0.0, 24.0),
    };
    (x, inputs)
}

/// True when the sample sits near a tracked surface (flow reversal, blend edge, choking),
/// where a central difference straddles a kink.
pub fn near_tracked_surface(x: &[f64; NQ], i: &Inputs, p: &Params) -> bool {
    let rc = Gas::new(p.kappa, p.R).rc;
    let penv = i.d[d::PENV];
    let pairs = [
        (x[q::P1], x[q::P2]),
        (x[q::P1], x[q::P3]),
        (x[q::P3], penv),
        (x[q::P2], penv),
    ];
    pairs.iter().any(|&(a, b)| {
        let dp = (a - b).abs();
        let (hi, lo) = if a > b { (a, b) } else { (b, a) };
        dp < 2.0 * p.dpLam || (dp - p.dpLam).abs() < 1.0 || ((lo / hi) - rc).abs() < 1e-4
    }) || i.d[d::SIGMA_S].abs() < 1e-6
}

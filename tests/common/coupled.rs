//! The paper's scenarios with inputs that change at every communication point, run through
//! the C API by [`super::master::Master`]: for the coupling tests and the FMU bench.
// Each user takes what it needs of this helper.
#![allow(dead_code)]

use super::master::{vr, Master};
use protection_valve::fmi::types::fmi2Status;
use protection_valve::model::state::{d, INPUTS, NI};
use protection_valve::simulation::scenario::Scenario;
use protection_valve::simulation::Grid;

pub fn scenario(name: &str) -> Scenario {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("scenarios")
        .join(format!("{name}.json"));
    Scenario::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// How the inputs change from one communication point to the next.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Drive {
    /// the scenario's own inputs, held between their switches
    Held,
    /// `sigmaC` rises by 1 g/s over the run
    Ramp,
    /// `sigmaC` swings by 1 g/s around 1 g/s above the scenario's, ten periods per run
    Sine,
    /// every input off by a few ulps of its nominal at every point (an input at 0 goes
    /// slightly negative too)
    RoundOff,
    /// `U` with +-0.1 V of noise around the scenario's 0 V and 24 V
    NoisyU,
    /// a brake circuit drawing `sigmaS = k*(p2 - 6 bar)`, clipped at 0, from the FMU's own `p2`
    Circuit,
}

pub const DRIVES: [Drive; 5] = [
    Drive::Ramp,
    Drive::Sine,
    Drive::RoundOff,
    Drive::NoisyU,
    Drive::Circuit,
];

/// The circuit's draw per pascal above 6 bar: 3 g/s at 9 bar.
pub const CIRCUIT_K: f64 = 1e-8;

/// A small deterministic generator, so that both tolerances see the same noise.
pub struct Noise(u64);

impl Noise {
    /// Uniform in [-1, 1].
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

pub const RECORDED: [&str; 11] = [
    "p1", "p2", "p3", "T1", "T2", "T3", "m1", "m2", "m3", "xPV", "xMV",
];

/// The recorded outputs at every communication point.
pub struct Trace {
    pub rows: Vec<[f64; 11]>,
    /// the solver counters at the end (`Master::counters`)
    pub counters: [i64; 5],
    /// wall time of the loop: every set, step and get
    pub seconds: f64,
}

pub fn run(scn: &Scenario, drive: Drive, h: f64, tolerance: f64) -> Result<Trace, String> {
    let mut start: Vec<(u32, f64)> = scn
        .parameters
        .iter()
        .chain(scn.start.iter())
        .map(|(k, v)| (vr(k), *v))
        .collect();
    let input_vrs: Vec<u32> = INPUTS.iter().map(|s| vr(s.name)).collect();
    let with_inputs = |vals: [f64; NI]| -> Vec<(u32, f64)> {
        input_vrs.iter().copied().zip(vals).collect::<Vec<_>>()
    };
    start.extend(with_inputs(scn.inputs_at(0.0).values()));
    let name = format!("{}-{drive:?}-{h}-{tolerance}", scn.name);
    let mut m = Master::start(&name, tolerance, scn.stop_time, &start);
    let out_vrs: Vec<u32> = RECORDED.iter().map(|n| vr(n)).collect();
    let record = |m: &Master| -> [f64; 11] {
        let v = m.get(&out_vrs);
        let mut a = [0.0; 11];
        a.copy_from_slice(&v);
        a
    };
    let clock = std::time::Instant::now();
    let mut rows = vec![record(&m)];
    let mut noise = Noise(0x9E37_79B9_7F4A_7C15);
    let points = Grid::Multiply(h).points(scn.stop_time, &scn.switch_times());
    for pair in points.windows(2) {
        let (t, next) = (pair[0], pair[1]);
        let mut u = scn.inputs_at(t).values();
        let p2 = rows.last().map_or(0.0, |r| r[1]);
        let phase = t / scn.stop_time;
        match drive {
            Drive::Held => {}
            Drive::Ramp => u[0] += 1e-3 * phase,
            Drive::Sine => u[0] += 1e-3 * (1.0 + (20.0 * std::f64::consts::PI * phase).sin()),
            Drive::RoundOff => {
                for (v, spec) in u.iter_mut().zip(INPUTS.iter()) {
                    *v += 4.0 * f64::EPSILON * spec.nominal * noise.next();
                }
            }
            Drive::NoisyU => u[NI - 1] += 0.1 * noise.next(),
            Drive::Circuit => u[d::SIGMA_S] = (CIRCUIT_K * (p2 - 6e5)).max(0.0),
        }
        let status = m.set(&with_inputs(u));
        if status != fmi2Status::OK {
            return Err(format!("fmi2SetReal at t = {t}: {status:?}\n{}", m.log()));
        }
        let status = m.step(next - t);
        if status != fmi2Status::OK {
            return Err(format!("fmi2DoStep at t = {t}: {status:?}\n{}", m.log()));
        }
        rows.push(record(&m));
    }
    let seconds = clock.elapsed().as_secs_f64();
    Ok(Trace {
        rows,
        counters: m.counters(),
        seconds,
    })
}

impl Trace {
    /// Largest pointwise difference of recorded column `k` from `reference`, relative to
    /// `scale`, or else to the reference's range (at least 1 kPa, a fiftieth of the limiter's
    /// 500 mbar band, for a pressure that hardly moves).
    pub fn deviation(&self, reference: &Trace, k: usize, scale: Option<f64>) -> f64 {
        let col = |t: &Trace| t.rows.iter().map(|r| r[k]).collect::<Vec<_>>();
        let (x, y) = (col(self), col(reference));
        let hi = y.iter().copied().fold(f64::MIN, f64::max);
        let lo = y.iter().copied().fold(f64::MAX, f64::min);
        let worst = x
            .iter()
            .zip(&y)
            .map(|(u, v)| (u - v).abs())
            .fold(0.0, f64::max);
        worst / scale.unwrap_or((hi - lo).max(1e3))
    }
}

/// `repeats` runs; the last, with the median wall time of all in its `seconds`.
pub fn median_run(
    scn: &Scenario,
    drive: Drive,
    h: f64,
    tolerance: f64,
    repeats: usize,
) -> Result<Trace, String> {
    let mut walls = Vec::new();
    let mut last = None;
    for _ in 0..repeats.max(1) {
        let t = run(scn, drive, h, tolerance)?;
        walls.push(t.seconds);
        last = Some(t);
    }
    walls.sort_by(f64::total_cmp);
    let mut t = last.ok_or("no run")?;
    t.seconds = walls.get(walls.len() / 2).copied().unwrap_or(f64::NAN);
    Ok(t)
}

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

/// The inputs' value references, in `INPUTS` order.
pub fn input_vrs() -> Vec<u32> {
    INPUTS.iter().map(|s| vr(s.name)).collect()
}

/// What a master sets in initialisation mode for the scenario: its parameters, its start
/// values and its inputs at 0 s.
pub fn start_values(scn: &Scenario) -> Vec<(u32, f64)> {
    let mut start: Vec<(u32, f64)> = scn
        .parameters
        .iter()
        .chain(scn.start.iter())
        .map(|(k, v)| (vr(k), *v))
        .collect();
    start.extend(input_vrs().into_iter().zip(scn.inputs_at(0.0).values()));
    start
}

pub fn run(scn: &Scenario, drive: Drive, h: f64, tolerance: f64) -> Result<Trace, String> {
    let input_vrs = input_vrs();
    let with_inputs = |vals: [f64; NI]| -> Vec<(u32, f64)> {
        input_vrs.iter().copied().zip(vals).collect::<Vec<_>>()
    };
    let start = start_values(scn);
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
                    *v += 4.0
                        * f64::EPSILON
                        * protection_valve::model::state::nominal(spec)
                        * noise.next();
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

/// The scenario as a lean master drives it: at every point of the grid `k*h` `U` set, one
/// step to the next point (as [`Grid::points`] places them), `p1` and `p2` read, through the
/// three calls alone; all the inputs are set at the scenario's switches, which are to lie on
/// the grid. `p2` at the end.
pub fn run_lean(scn: &Scenario, h: f64, tolerance: f64) -> Result<f64, String> {
    let input_vrs = input_vrs();
    let mut inputs = scn.inputs_at(0.0).values();
    let start = start_values(scn);
    let m = Master::start(
        &format!("{}-lean", scn.name),
        tolerance,
        scn.stop_time,
        &start,
    );
    let c = m.component();
    let calls = super::master::PointCalls::new();
    let (set, get) = ([vr("U")], [vr("p1"), vr("p2")]);
    let mut out = [0.0; 2];
    let n = (scn.stop_time / h).round() as u32;
    if (f64::from(n) * h - scn.stop_time).abs() > 1e-9 {
        return Err(format!(
            "the stop time {} s is off the grid of {h} s",
            scn.stop_time
        ));
    }
    // the switches as the grid's indices, each point there the switch's own time (as
    // `Grid::points` places it)
    let mut switches = Vec::new();
    for s in scn.switch_times() {
        let k = (s / h).round();
        if (k * h - s).abs() > 1e-9 {
            return Err(format!("the switch at {s} s is off the grid of {h} s"));
        }
        switches.push((k as u32, s));
    }
    let mut ahead = switches.iter().copied().filter(|(k, _)| *k > 0).peekable();
    let mut t = 0.0;
    for k in 1..=n {
        if let Some((_, s)) = ahead.next_if(|(at, _)| *at == k - 1) {
            inputs = scn.inputs_at(s).values();
            // SAFETY: arrays of the announced length; c is live.
            let status = unsafe { (calls.set_real)(c, input_vrs.as_ptr(), NI, inputs.as_ptr()) };
            if status != fmi2Status::OK {
                return Err(format!("fmi2SetReal at t = {t}: {status:?}\n{}", m.log()));
            }
        }
        let to = match ahead.peek() {
            Some(&(at, s)) if at == k => s,
            _ => f64::from(k) * h,
        };
        // SAFETY: as above.
        let ok = unsafe {
            (calls.set_real)(c, set.as_ptr(), 1, &inputs[NI - 1]) == fmi2Status::OK
                && (calls.do_step)(c, t, to - t, 1) == fmi2Status::OK
                && (calls.get_real)(c, get.as_ptr(), 2, out.as_mut_ptr()) == fmi2Status::OK
        };
        if !ok {
            return Err(format!("the point at t = {t} failed\n{}", m.log()));
        }
        t = to;
    }
    Ok(out[1])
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

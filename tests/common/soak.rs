//! The soak: pressure limiting in a closed loop for a long simulated time, through the C API
//! in 10 ms steps. The master models what surrounds the valve simply: a compressor with a
//! governor (10 g/s below 12.5 bar, cut-in again at 11 bar), a 20 L circuit reservoir behind a
//! pipe drawing `sigmaS = K*(p2 - p_res)`, brake applications drawing 4 g/s for 1 s every 10
//! s, and `U` switched on and off at every point (100 switches a second, the hardest a 100 Hz
//! controller can drive the magnet valve) while the reservoir is above 8.5 bar, off below.
// Each user takes what it needs of this helper.
#![allow(dead_code)]

use super::master::{vr, Master};
use protection_valve::fmi::types::fmi2Status;

/// What the soak measured.
#[derive(Debug)]
pub struct Report {
    pub simulated: f64,
    pub wall: f64,
    pub points: u64,
    /// `U` switched (the limiter acted)
    pub switches: u64,
    /// resident memory after the warm-up (the first tenth) and its largest value after it, KiB
    pub rss_warm_kib: u64,
    pub rss_max_kib: u64,
    /// the largest mass imbalance of the valve, relative to the air it held and received
    pub imbalance: f64,
    /// the reservoir's range after it first reached the target, bar
    pub reservoir: (f64, f64),
    /// p1 and p2 ranges after the warm-up, bar
    pub p1: (f64, f64),
    pub p2: (f64, f64),
    /// supplied, drawn by the circuit, exhausted by the magnet valve, kg
    pub through: [f64; 3],
    pub solver_steps: i64,
}

/// Resident memory of this process, KiB (0 where /proc is not there).
pub fn rss_kib() -> u64 {
    std::fs::read_to_string("/proc/self/statm")
        .ok()
        .and_then(|s| s.split_whitespace().nth(1)?.parse::<u64>().ok())
        .map_or(0, |pages| pages * 4)
}

const H: f64 = 0.01;
const RESERVOIR_V: f64 = 0.02;
const PIPE_K: f64 = 2e-8;
const R_AIR: f64 = 287.0;
const TARGET: f64 = 8.5e5;

/// Run the soak for `seconds` of simulated time; the first physical or numerical problem is
/// the error.
pub fn run(seconds: f64) -> Result<Report, String> {
    let start = [
        (vr("p1"), 6e5),
        (vr("p2"), 6e5),
        (vr("sigmaC"), 0.01),
        (vr("TC"), 340.0),
    ];
    let mut m = Master::start("soak", 1e-6, seconds, &start);
    let ins = [vr("sigmaC"), vr("sigmaS"), vr("U")];
    let outs = [
        "p1", "p2", "p3", "T1", "T2", "T3", "m1", "m2", "m3", "mSupply", "mCircuit", "mExhaust",
        "mLeak",
    ]
    .map(vr);
    let first = m.get(&outs);
    let m0: f64 = first.get(6..9).map_or(0.0, |s| s.iter().sum());
    let (mut p_res, mut loading, mut u) = (6e5, true, 0.0);
    let mut p2 = 6e5;
    let mut r = Report {
        simulated: seconds,
        wall: 0.0,
        points: 0,
        switches: 0,
        rss_warm_kib: 0,
        rss_max_kib: 0,
        imbalance: 0.0,
        reservoir: (f64::INFINITY, f64::NEG_INFINITY),
        p1: (f64::INFINITY, f64::NEG_INFINITY),
        p2: (f64::INFINITY, f64::NEG_INFINITY),
        through: [0.0; 3],
        solver_steps: 0,
    };
    let widen = |r: (f64, f64), v: f64| (r.0.min(v / 1e5), r.1.max(v / 1e5));
    let (mut reached, warm_up) = (false, (seconds / 10.0).max(H));
    let clock = std::time::Instant::now();
    let n = (seconds / H).round() as u64;
    for k in 0..n {
        let t = k as f64 * H;
        // U toggled at 100 Hz above the target, off below; governor on p1; brakes 1 s in 10.
        let new_u = if p_res > TARGET && u == 0.0 {
            24.0
        } else {
            0.0
        };
        if new_u != u {
            r.switches += 1;
            u = new_u;
        }
        let sigma_s = PIPE_K * (p2 - p_res);
        let sigma_c = if loading { 0.01 } else { 0.0 };
        let status = m.set(&[(ins[0], sigma_c), (ins[1], sigma_s), (ins[2], u)]);
        if status != fmi2Status::OK {
            return Err(format!("t = {t}: fmi2SetReal {status:?}\n{}", m.log()));
        }
        let status = m.step(H);
        if status != fmi2Status::OK {
            return Err(format!("t = {t}: fmi2DoStep {status:?}\n{}", m.log()));
        }
        let braking = t % 10.0 >= 5.0 && t % 10.0 < 6.0;
        let draw = if braking { 0.004 } else { 0.0 };
        p_res += R_AIR * 293.0 / RESERVOIR_V * (sigma_s - draw) * H;
        let v = m.get(&outs);
        let [p1, p2_now, p3, t1, t2, t3, m1, m2, m3, sup, circ, exh, leak] =
            <[f64; 13]>::try_from(v.as_slice()).map_err(|_| "short read".to_string())?;
        p2 = p2_now;
        let physical = [p1, p2, p3]
            .iter()
            .all(|p| p.is_finite() && (0.5e5..25e5).contains(p))
            && [t1, t2, t3]
                .iter()
                .all(|x| x.is_finite() && (150.0..700.0).contains(x))
            && [m1, m2, m3].iter().all(|x| x.is_finite() && *x > 0.0);
        if !physical {
            return Err(format!(
                "t = {t}: not physical: p = {p1}, {p2}, {p3} Pa, T = {t1}, {t2}, {t3} K, m = {m1}, {m2}, {m3} kg"
            ));
        }
        if p1 > 12.5e5 {
            loading = false;
        } else if p1 < 11e5 {
            loading = true;
        }
        let balance = (m1 + m2 + m3 - m0) - (sup - circ - exh - leak);
        r.imbalance = r.imbalance.max(balance.abs() / (m0 + sup.abs()));
        r.through = [sup, circ, exh];
        reached |= p_res >= TARGET;
        if reached {
            r.reservoir = widen(r.reservoir, p_res);
        }
        if t >= warm_up {
            r.p1 = widen(r.p1, p1);
            r.p2 = widen(r.p2, p2);
            let rss = rss_kib();
            if r.rss_warm_kib == 0 {
                r.rss_warm_kib = rss;
            }
            r.rss_max_kib = r.rss_max_kib.max(rss);
        }
        r.points += 1;
    }
    r.wall = clock.elapsed().as_secs_f64();
    r.solver_steps = m.counters()[0];
    Ok(r)
}

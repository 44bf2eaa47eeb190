//! The same right-hand side and exact Jacobian under diffsol's variable-order BDF, for the
//! method comparison in the README. BDF has no hybrid-mode handling here: the mode is read off
//! the state at every evaluation (what a user plugging the model into a plain ODE solver gets),
//! and the run is split at every input switch.
//!
//! Then the comparison with SUNDIALS CVODE (`cvode.rs`, Debian's `libsundials-dev`) at equal
//! p2 accuracy, next to the FMU through its C API at its default tolerance and at the fastest
//! tolerance with p2 within 1e-4 of its range: wall time, and instructions counted by
//! valgrind's callgrind (the bench runs itself under it).
//!
//! `cargo run --release` (in this folder); `BDF_SCENARIOS=fill-up` picks scenarios;
//! `BENCH_ONLY=cvode` skips diffsol, `BENCH_ONLY=bdf` skips CVODE.

#[path = "../../tests/common/mod.rs"]
mod common;
mod cvode;

use diffsol::{NalgebraLU, NalgebraMat, OdeBuilder, OdeSolverMethod, Vector};
use protection_valve::model::mode::{Mode, MvRegion, PvRegion};
use protection_valve::model::state::{q, State, NQ};
use protection_valve::model::{rhs, rhs_and_jacobian};
use protection_valve::simulation::scenario::Scenario;
use protection_valve::simulation::{run, Grid, ValveSystem};
use protection_valve::solver::System;
use std::time::Instant;

type M = NalgebraMat<f64>;
type LS = NalgebraLU<f64>;

fn mode_of(x: &State, p: &protection_valve::model::Params) -> Mode {
    Mode {
        pv: PvRegion::of(x[q::XPV], p),
        mv: MvRegion::of(x[q::XMV], p),
    }
}

struct Outcome {
    wall: f64,
    steps: usize,
    error_test_failures: usize,
    p2: Vec<f64>,
}

fn run_bdf(scn: &Scenario, rtol: f64, max_steps: usize) -> Result<Outcome, String> {
    let p = scn.params()?;
    let mut x = scn.start_state(&p);
    let mut bounds = vec![0.0];
    bounds.extend(scn.switch_times());
    bounds.push(scn.stop_time);
    bounds.dedup();
    let grid = Grid::Multiply(1e-3).points(scn.stop_time, &scn.switch_times());
    let mut p2 = vec![x[q::P2]];
    let mut gi = 1;
    let (mut steps, mut fails) = (0, 0);
    let start = Instant::now();
    for w in bounds.windows(2) {
        let (a, b) = (w[0], w[1]);
        let inputs = scn.inputs_at(a);
        let sys = ValveSystem::new(p.clone(), inputs);
        let atol = sys.atol(rtol);
        let (pr, pj) = (p.clone(), p.clone());
        let x0 = x;
        let problem = OdeBuilder::<M>::new()
            .t0(a)
            .rtol(rtol)
            .atol(atol)
            .rhs_implicit(
                move |y: &[f64], _: &[f64], _: f64, out: &mut [f64]| {
                    let mut s = [0.0; NQ];
                    s.copy_from_slice(y);
                    out.copy_from_slice(&rhs(&pr, &s, &inputs.d, inputs.u, mode_of(&s, &pr)));
                },
                move |y: &[f64], _: &[f64], _: f64, v: &[f64], out: &mut [f64]| {
                    let mut s = [0.0; NQ];
                    s.copy_from_slice(y);
                    let (_, j) = rhs_and_jacobian(&pj, &s, &inputs.d, inputs.u, mode_of(&s, &pj));
                    for (o, row) in out.iter_mut().zip(j.iter()) {
                        *o = row.iter().zip(v.iter()).map(|(a, b)| a * b).sum();
                    }
                },
            )
            .init(
                move |_: &[f64], _: f64, y: &mut [f64]| y.copy_from_slice(&x0),
                NQ,
            )
            .build()
            .map_err(|e| e.to_string())?;
        let mut solver = problem.bdf::<LS>().map_err(|e| e.to_string())?;
        solver.config_mut().maximum_number_timesteps = max_steps;
        solver.set_stop_time(b).map_err(|e| e.to_string())?;
        loop {
            let reason = solver
                .step()
                .map_err(|e| format!("at t = {}: {e}", solver.state().t))?;
            let t = solver.state().t;
            while gi < grid.len() && grid[gi] <= t + 1e-12 && grid[gi] <= b + 1e-12 {
                let y = solver
                    .interpolate(grid[gi].min(t))
                    .map_err(|e| e.to_string())?;
                p2.push(y.get_index(q::P2));
                gi += 1;
            }
            let st = solver.get_statistics();
            if steps + st.number_of_steps > max_steps {
                return Err(format!("gave up after {max_steps} steps at t = {t} s"));
            }
            if matches!(reason, diffsol::OdeSolverStopReason::TstopReached) {
                break;
            }
        }
        let st = solver.get_statistics();
        steps += st.number_of_steps;
        fails += st.number_of_error_test_failures;
        let y = solver.state().y.clone_as_vec();
        x.copy_from_slice(&y);
    }
    Ok(Outcome {
        wall: start.elapsed().as_secs_f64(),
        steps,
        error_test_failures: fails,
        p2,
    })
}

fn max_deviation(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b.iter())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn row(name: &str, rtol: f64, solver: &str, wall_s: f64, steps: u64, rejected: u64, dev: f64) {
    println!(
        "{:<18} {:>6.0e} {:>8} {:>10.1} {:>9} {:>10} {:>10.2e}",
        name,
        rtol,
        solver,
        wall_s * 1e3,
        steps,
        rejected,
        dev
    );
}

const CASE: &str = "BENCH_FMU_CASE";

/// Instructions of one FMU run through the C API (this program under callgrind), as an
/// importer drives it.
fn fmu_instructions(name: &str, rtol: f64) -> Option<u64> {
    common::callgrind::instructions(CASE, &format!("{name} {rtol:e}"))
}

/// As [`fmu_instructions`], driven lean ([`common::coupled::run_lean`]): `U` set, one step,
/// `p1` and `p2` read at every point.
fn fmu_instructions_lean(name: &str, rtol: f64) -> Option<u64> {
    common::callgrind::instructions(CASE, &format!("{name} {rtol:e} lean"))
}

fn scenario_dir() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios")
}

/// The FMU (through its C API) against CVODE, at equal p2 accuracy.
fn compare_cvode(name: &str, scn: &Scenario, p2_ref: &[f64], range: f64) {
    use common::coupled::{run as fmu_run, Drive};
    let dev = |p2: &[f64]| max_deviation(p2, p2_ref) / range;
    let mut fmu = Vec::new();
    for rtol in [1e-3, 1e-4, 1e-5, 1e-6] {
        let mut best: Option<common::coupled::Trace> = None;
        for _ in 0..3 {
            if let Ok(t) = fmu_run(scn, Drive::Held, 1e-3, rtol) {
                if best.as_ref().is_none_or(|b| t.seconds < b.seconds) {
                    best = Some(t);
                }
            }
        }
        if let Some(t) = best {
            let p2: Vec<f64> = t.rows.iter().map(|r| r[1]).collect();
            fmu.push((rtol, t.seconds, t.counters[0], dev(&p2)));
        }
    }
    let mut cv = Vec::new();
    let orders: Vec<i32> = std::env::var("CVODE_ORDERS")
        .unwrap_or_else(|_| "2,5".into())
        .split(',')
        .filter_map(|s| s.parse().ok())
        .collect();
    for (order, rtol) in orders
        .iter()
        .flat_map(|o| [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9].map(|r| (*o, r)))
    {
        let mut best: Option<cvode::Outcome> = None;
        for _ in 0..3 {
            match cvode::run(scn, rtol, order) {
                Ok(o) => {
                    let slow = o.wall > 1.0;
                    if best.as_ref().is_none_or(|b| o.wall < b.wall) {
                        best = Some(o);
                    }
                    if slow {
                        break; // one run of a second or more is figure enough
                    }
                }
                Err(e) => {
                    println!("{name:<18} CVODE q<={order} {rtol:>6.0e} failed: {e}");
                    break;
                }
            }
        }
        if let Some(o) = best {
            println!(
                "{name:<18} CVODE q<={order} rtol {rtol:>6.0e}: {:>9.1} ms, {:>7} steps, {:>8} rhs, {:>6} error-test failures, {:>5} roots, dev p2 {:.1e}",
                o.wall * 1e3,
                o.steps,
                o.rhs,
                o.error_test_failures,
                o.roots,
                dev(&o.p2)
            );
            cv.push((order, rtol, o.wall, o.steps, dev(&o.p2)));
        }
    }
    // The FMU's cost in instructions (stable), for picking its fastest tolerance.
    let fmu: Vec<(f64, f64, i64, f64, Option<u64>)> = fmu
        .into_iter()
        .map(|(rtol, wall, steps, d)| (rtol, wall, steps, d, fmu_instructions(name, rtol)))
        .collect();
    let show = |label: &str, pick: Option<&(f64, f64, i64, f64, Option<u64>)>, target: f64| {
        let Some(&(rtol, wall, steps, d, instr)) = pick else {
            return;
        };
        let instr = instr.map_or_else(|| "n/a".to_string(), |n| format!("{:.1} M", n as f64 / 1e6));
        let rival = cv
            .iter()
            .filter(|c| c.4 <= target)
            .min_by(|a, b| a.2.total_cmp(&b.2))
            .copied();
        let versus = match rival {
            Some((order, crt, cw, cs, cd)) => format!(
                "CVODE's fastest run as accurate (q<={order}, rtol {crt:.0e}): {:.1} ms, {cs} steps, dev {cd:.1e}: {:.0}x the FMU's time",
                cw * 1e3,
                cw / wall
            ),
            None => match cv.iter().min_by(|a, b| a.4.total_cmp(&b.4)) {
                Some((order, crt, cw, _, cd)) => format!(
                    "no CVODE run is as accurate; its most accurate (q<={order}, rtol {crt:.0e}, dev {cd:.1e}) takes {:.1} ms, {:.0}x the FMU's time",
                    cw * 1e3,
                    cw / wall
                ),
                None => "no CVODE run finished".to_string(),
            },
        };
        println!(
            "{name:<18} FMU {label} (rtol {rtol:.0e}): {:.1} ms, {instr} instructions, {steps} steps, dev p2 {d:.1e}; {versus}",
            wall * 1e3
        );
    };
    let default = fmu.iter().find(|r| r.0 == 1e-6);
    show("default", default, default.map_or(0.0, |r| r.3));
    let fastest = fmu
        .iter()
        .filter(|r| r.3 <= 1e-4)
        .min_by_key(|r| r.4.unwrap_or(u64::MAX));
    show("fastest with p2 within 1e-4", fastest, 1e-4);
    if let Some(&(rtol, ..)) = fastest {
        let lean = fmu_instructions_lean(name, rtol)
            .map_or_else(|| "n/a".to_string(), |n| format!("{:.1} M", n as f64 / 1e6));
        println!(
            "{name:<18} FMU driven lean at that tolerance (U set, one step, p1 and p2 read at every point), the whole process: {lean} instructions"
        );
    }
}

fn main() {
    if let Ok(case) = std::env::var(CASE) {
        // One FMU run for the instruction count.
        let mut parts = case.split(' ');
        let (Some(name), Some(rtol)) = (parts.next(), parts.next().and_then(|r| r.parse().ok()))
        else {
            std::process::exit(2);
        };
        let Ok(scn) = Scenario::load(&scenario_dir().join(format!("{name}.json"))) else {
            std::process::exit(2);
        };
        let failed = if parts.next() == Some("lean") {
            common::coupled::run_lean(&scn, 1e-3, rtol).is_err()
        } else {
            common::coupled::run(&scn, common::coupled::Drive::Held, 1e-3, rtol).is_err()
        };
        std::process::exit(i32::from(failed));
    }
    let dir = scenario_dir();
    let names = std::env::var("BDF_SCENARIOS")
        .unwrap_or_else(|_| "fill-up,circuit-defect,pressure-limiting".into());
    let only_cvode = std::env::var("BENCH_ONLY").as_deref() == Ok("cvode");
    println!(
        "{:<18} {:>6} {:>8} {:>10} {:>9} {:>10} {:>10}",
        "scenario", "rtol", "solver", "wall ms", "steps", "rejected", "dev p2"
    );
    for name in names.split(',') {
        let scn = match Scenario::load(&dir.join(format!("{name}.json"))) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("{e}");
                std::process::exit(1);
            }
        };
        let Ok(reference) = run(&scn, 1e-11, Grid::Multiply(1e-3), None) else {
            eprintln!("{name}: reference run failed");
            std::process::exit(1);
        };
        let p2_ref = reference.column("p2").unwrap_or_default();
        let range = p2_ref.iter().cloned().fold(f64::MIN, f64::max)
            - p2_ref.iter().cloned().fold(f64::MAX, f64::min);
        if std::env::var("BENCH_ONLY").as_deref() != Ok("bdf") {
            compare_cvode(name, &scn, &p2_ref, range);
        }
        if only_cvode {
            continue;
        }
        for rtol in [1e-4, 1e-6] {
            if let Ok(r) = run(&scn, rtol, Grid::Multiply(1e-3), None) {
                let dev = max_deviation(&r.column("p2").unwrap_or_default(), &p2_ref) / range;
                row(
                    name,
                    rtol,
                    protection_valve::solver::Config::default()
                        .method
                        .tableau()
                        .name,
                    r.wall_seconds,
                    r.stats.steps,
                    r.stats.rejected,
                    dev,
                );
            }
            match run_bdf(&scn, rtol, 3_000_000) {
                Ok(o) => {
                    let dev = max_deviation(&o.p2, &p2_ref) / range;
                    row(
                        name,
                        rtol,
                        "BDF",
                        o.wall,
                        o.steps as u64,
                        o.error_test_failures as u64,
                        dev,
                    );
                }
                Err(e) => println!("{name:<18} {rtol:>6.0e} {:>8} failed: {e}", "BDF"),
            }
        }
    }
}

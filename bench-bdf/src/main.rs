//! The same right-hand side and exact Jacobian under diffsol's variable-order BDF, for the
//! method comparison in the README. BDF has no hybrid-mode handling here: the mode is read off
//! the state at every evaluation (what a user plugging the model into a plain ODE solver gets),
//! and the run is split at every input switch.
//!
//! `cargo run --release` (in this folder); `BDF_SCENARIOS=fill-up` picks scenarios.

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

fn main() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios");
    let names = std::env::var("BDF_SCENARIOS")
        .unwrap_or_else(|_| "fill-up,circuit-defect,pressure-limiting".into());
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

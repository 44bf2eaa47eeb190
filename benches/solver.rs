//! Solver figures per paper scenario and tolerance (`cargo bench --bench solver`): wall time
//! (median of repeats, 1 ms communication grid, one core), work counters, events, and the
//! largest deviation of p1 and p2 from an rtol 1e-11 run, relative to the reference's range
//! (pointwise, and for p2 also forgiving a 1 us shift of the valve's snap opening).
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use protection_valve::model::mode::Mode;
use protection_valve::model::state::Inputs;
use protection_valve::model::state::{q, State, NQ};
use protection_valve::model::surfaces::{self, N_LOCATED};
use protection_valve::simulation::scenario::Scenario;
use protection_valve::simulation::{deviation, run, run_with, Grid, ValveSystem};
use protection_valve::solver::{CoSimulation, Config, Driven, Method, StepControl, System};

/// The valve with the flow-direction surfaces `p1 = p2` and `p1 = p3` located as well: each
/// crossing stops the step and restarts, though the right-hand side does not change mode.
/// Measures whether locating the tracked kinks pays off.
struct LocateFlows(ValveSystem);

impl System<NQ, { N_LOCATED + 2 }> for LocateFlows {
    type Mode = (Mode, [bool; 2]);
    fn rhs(&self, x: &State, m: Self::Mode) -> State {
        self.0.rhs(x, m.0)
    }
    fn rhs_and_jacobian(&self, x: &State, m: Self::Mode) -> (State, [[f64; NQ]; NQ]) {
        self.0.rhs_and_jacobian(x, m.0)
    }
    fn indicators(&self, x: &State) -> [f64; N_LOCATED + 2] {
        let l = self.0.indicators(x);
        let mut g = [0.0; N_LOCATED + 2];
        g[..N_LOCATED].copy_from_slice(&l);
        g[N_LOCATED] = x[q::P1] - x[q::P2];
        g[N_LOCATED + 1] = x[q::P1] - x[q::P3];
        g
    }
    fn mode_side(&self, m: Self::Mode, k: usize) -> bool {
        if k < N_LOCATED {
            surfaces::mode_side(m.0, k)
        } else {
            m.1[k - N_LOCATED]
        }
    }
    fn mode_after(&self, m: Self::Mode, k: usize, upward: bool) -> Self::Mode {
        if k < N_LOCATED {
            (surfaces::mode_after_crossing(m.0, k, upward), m.1)
        } else {
            let mut b = m.1;
            b[k - N_LOCATED] = upward;
            (m.0, b)
        }
    }
    fn check(&self, x: &State) -> Result<(), String> {
        self.0.check(x)
    }
    fn atol(&self, rtol: f64) -> State {
        self.0.atol(rtol)
    }
}

impl Driven<NQ, { N_LOCATED + 2 }> for LocateFlows {
    type Inputs = Inputs;
    fn inputs(&self) -> &Inputs {
        self.0.inputs()
    }
    fn set_inputs(&mut self, inputs: Inputs) {
        self.0.set_inputs(inputs)
    }
    fn inputs_differ(a: &Inputs, b: &Inputs) -> bool {
        ValveSystem::inputs_differ(a, b)
    }
}

/// A 1 ms co-simulation loop with the flow surfaces located: (wall s, steps, rejected,
/// events, p2 on the grid).
fn run_locating_flows(scn: &Scenario, rtol: f64) -> Option<(f64, u64, u64, u64, Vec<f64>)> {
    let p = scn.params().ok()?;
    let x0 = scn.start_state(&p);
    let sys = LocateFlows(ValveSystem::new(p, scn.inputs_at(0.0)));
    let mode = (
        sys.0.mode_of(&x0),
        [x0[q::P1] > x0[q::P2], x0[q::P1] > x0[q::P3]],
    );
    let start = std::time::Instant::now();
    let config = Config {
        rtol,
        ..Config::default()
    };
    let mut cosim = CoSimulation::new(sys, config, 0.0, x0, mode);
    let pts = Grid::Multiply(1e-3).points(scn.stop_time, &scn.switch_times());
    let mut p2 = vec![x0[q::P2]];
    let mut t_prev = 0.0;
    for &t in pts.iter().skip(1) {
        let (x, _, _) = cosim
            .step(&scn.inputs_at(t_prev), t_prev, t, scn.stop_time, |_| ())
            .ok()?;
        p2.push(x[q::P2]);
        t_prev = t;
    }
    let integ = &cosim.integrator;
    let s = integ.state.stats;
    Some((
        start.elapsed().as_secs_f64(),
        s.steps,
        s.rejected,
        s.events,
        p2,
    ))
}

/// The step-size controllers side by side: today's default (H211b with the step size
/// remembered per hybrid mode) against the predictive controller and without the memory.
fn step_control(dir: &std::path::Path, repeats: usize) {
    println!("\nStep control (Rodas5P):");
    println!(
        "{:<18} {:>6} {:<22} {:>9} {:>7} {:>6} {:>8} {:>6} {:>9}",
        "scenario", "rtol", "controller", "wall ms", "steps", "rej", "rhs", "events", "dev p2"
    );
    for name in ["fill-up", "circuit-defect", "pressure-limiting"] {
        let Ok(scn) = Scenario::load(&dir.join(format!("{name}.json"))) else {
            continue;
        };
        let Ok(reference) = run(&scn, 1e-11, Grid::Multiply(1e-3), None) else {
            continue;
        };
        for rtol in [1e-4, 1e-6] {
            for (label, step_control, mode_memory) in [
                ("predictive", StepControl::Predictive, false),
                ("predictive + memory", StepControl::Predictive, true),
                ("H211b", StepControl::H211b, false),
                ("H211b + memory", StepControl::H211b, true),
            ] {
                let config = Config {
                    rtol,
                    step_control,
                    mode_memory,
                    ..Config::default()
                };
                let mut walls = Vec::new();
                let mut last = None;
                for _ in 0..repeats {
                    if let Ok(r) = run_with(&scn, config, Grid::Multiply(1e-3), None) {
                        walls.push(r.wall_seconds);
                        last = Some(r);
                    }
                }
                let Some(r) = last else {
                    println!("{name:<18} {rtol:>6.0e} {label:<22} failed");
                    continue;
                };
                walls.sort_by(f64::total_cmp);
                let s = r.stats;
                println!(
                    "{:<18} {:>6.0e} {:<22} {:>9.2} {:>7} {:>6} {:>8} {:>6} {:>9.1e}",
                    name,
                    rtol,
                    label,
                    walls[walls.len() / 2] * 1e3,
                    s.steps,
                    s.rejected,
                    s.rhs,
                    s.events,
                    deviation(&r, &reference, "p2", 0.0).unwrap_or(f64::NAN)
                );
            }
        }
    }
}

fn main() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let repeats: usize = std::env::var("BENCH_REPEATS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(7);
    if std::env::var("BENCH_ONLY").as_deref() == Ok("control") {
        step_control(&dir, repeats);
        return;
    }
    println!(
        "{:<18} {:<8} {:>6} {:>10} {:>7} {:>6} {:>8} {:>7} {:>6} {:>10} {:>10} {:>10}",
        "scenario",
        "method",
        "rtol",
        "wall ms",
        "steps",
        "rej",
        "rhs",
        "jac",
        "events",
        "dev p1",
        "dev p2",
        "p2 1us"
    );
    let mut located = Vec::new();
    for name in ["fill-up", "circuit-defect", "pressure-limiting"] {
        let scn = match Scenario::load(&dir.join(format!("{name}.json"))) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("{e}");
                std::process::exit(1);
            }
        };
        let go = |method: Method, rtol: f64| {
            let config = Config {
                method,
                rtol,
                ..Config::default()
            };
            run_with(&scn, config, Grid::Multiply(1e-3), None)
        };
        let Ok(reference) = run(&scn, 1e-11, Grid::Multiply(1e-3), None) else {
            eprintln!("{name}: reference run failed");
            std::process::exit(1);
        };
        let dev = |r: &protection_valve::simulation::Run, var: &str, shift: f64| {
            deviation(r, &reference, var, shift).unwrap_or(f64::NAN)
        };
        for (method, rtol) in [Method::Rodas4, Method::Rodas5P]
            .into_iter()
            .flat_map(|m| [1e-4, 1e-5, 1e-6, 1e-8].map(|r| (m, r)))
        {
            let mut walls = Vec::new();
            let mut last = None;
            for _ in 0..repeats {
                match go(method, rtol) {
                    Ok(r) => {
                        walls.push(r.wall_seconds);
                        last = Some(r);
                    }
                    Err(e) => {
                        println!("{name:<18} {rtol:>6.0e} failed: {e}");
                        break;
                    }
                }
            }
            let Some(r) = last else { continue };
            walls.sort_by(f64::total_cmp);
            let median = walls[walls.len() / 2];
            let s = r.stats;
            println!(
                "{:<18} {:<8} {:>6.0e} {:>10.2} {:>7} {:>6} {:>8} {:>7} {:>6} {:>10.2e} {:>10.2e} {:>10.2e}",
                name,
                method.tableau().name,
                rtol,
                median * 1e3,
                s.steps,
                s.rejected,
                s.rhs,
                s.jacobians,
                s.events,
                dev(&r, "p1", 0.0),
                dev(&r, "p2", 0.0),
                dev(&r, "p2", 1e-6),
            );
        }
        located.push((name, reference));
    }
    println!("\nLocating the flow-direction kinks (p1 = p2, p1 = p3) as events as well:");
    println!(
        "{:<18} {:>6} {:>10} {:>7} {:>6} {:>6} {:>10}",
        "scenario", "rtol", "wall ms", "steps", "rej", "events", "dev p2"
    );
    for (name, reference) in &located {
        let Ok(scn) = Scenario::load(&dir.join(format!("{name}.json"))) else {
            continue;
        };
        let p2_ref = reference.column("p2").unwrap_or_default();
        let hi = p2_ref.iter().cloned().fold(f64::MIN, f64::max);
        let lo = p2_ref.iter().cloned().fold(f64::MAX, f64::min);
        for rtol in [1e-4, 1e-6] {
            let mut walls = Vec::new();
            let mut last = None;
            for _ in 0..repeats {
                if let Some(r) = run_locating_flows(&scn, rtol) {
                    walls.push(r.0);
                    last = Some(r);
                }
            }
            let Some((_, steps, rej, events, p2)) = last else {
                println!("{name:<18} {rtol:>6.0e} failed");
                continue;
            };
            walls.sort_by(f64::total_cmp);
            let dev = p2
                .iter()
                .zip(p2_ref.iter())
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
                / (hi - lo);
            println!(
                "{:<18} {:>6.0e} {:>10.2} {:>7} {:>6} {:>6} {:>10.2e}",
                name,
                rtol,
                walls[walls.len() / 2] * 1e3,
                steps,
                rej,
                events,
                dev
            );
        }
    }
    step_control(&dir, repeats);
}

//! Solver figures per paper scenario and tolerance (`cargo bench --bench solver`): wall time
//! (median of repeats, 1 ms communication grid, one core), work counters, events, and the
//! largest deviation of p1 and p2 from an rtol 1e-11 run, relative to the reference's range
//! (pointwise, and for p2 also forgiving a 1 us shift of the valve's snap opening).

use protection_valve::simulation::scenario::Scenario;
use protection_valve::simulation::{deviation, run, Grid};

fn main() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let repeats: usize = std::env::var("BENCH_REPEATS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(7);
    println!(
        "{:<18} {:>6} {:>10} {:>7} {:>6} {:>8} {:>7} {:>6} {:>10} {:>10} {:>10}",
        "scenario",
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
    for name in ["fill-up", "circuit-defect", "pressure-limiting"] {
        let scn = match Scenario::load(&dir.join(format!("{name}.json"))) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("{e}");
                std::process::exit(1);
            }
        };
        let go = |rtol: f64| run(&scn, rtol, Grid::Multiply(1e-3), None);
        let Ok(reference) = go(1e-11) else {
            eprintln!("{name}: reference run failed");
            std::process::exit(1);
        };
        let dev = |r: &protection_valve::simulation::Run, var: &str, shift: f64| {
            deviation(r, &reference, var, shift).unwrap_or(f64::NAN)
        };
        for rtol in [1e-4, 1e-5, 1e-6, 1e-8] {
            let mut walls = Vec::new();
            let mut last = None;
            for _ in 0..repeats {
                match go(rtol) {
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
                "{:<18} {:>6.0e} {:>10.2} {:>7} {:>6} {:>8} {:>7} {:>6} {:>10.2e} {:>10.2e} {:>10.2e}",
                name,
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
    }
}

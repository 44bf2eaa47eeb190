//! Work-precision per paper case (`cargo bench --bench precision`): the FMU through its C API
//! at the 1 ms communication step with the scenario's inputs, for rtol 1e-3 to 1e-9, against
//! a run at rtol 1e-11. Prints the cost (wall time, median of repeats; solver steps and
//! right-hand sides) and the error (largest difference of p2 relative to its range, of xPV
//! relative to xPVmax) with the located events against the tight run's, and writes
//! `results/work-precision.csv` for `python/plot_precision.py`.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

#[path = "../tests/common/mod.rs"]
mod common;

use common::coupled::{median_run, run, scenario, Drive};
use std::fmt::Write as _;

fn main() {
    let repeats: usize = std::env::var("BENCH_REPEATS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    let mut csv = String::from(
        "scenario,rtol,wall_ms,steps,rejected,rhs,events,events_tight,dev_p2,dev_xpv\n",
    );
    println!(
        "{:<18} {:>6} {:>9} {:>7} {:>6} {:>8} {:>11} {:>9} {:>9}",
        "scenario", "rtol", "wall ms", "steps", "rej", "rhs", "events", "dev p2", "dev xPV"
    );
    for name in ["fill-up", "circuit-defect", "pressure-limiting"] {
        let scn = scenario(name);
        let xpv_max = scn.params().map(|p| p.xPVmax).unwrap_or(f64::NAN);
        let Ok(tight) = run(&scn, Drive::Held, 1e-3, 1e-11) else {
            println!("{name}: the rtol 1e-11 run failed");
            continue;
        };
        for rtol in [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9] {
            let t = match median_run(&scn, Drive::Held, 1e-3, rtol, repeats) {
                Ok(t) => t,
                Err(e) => {
                    println!("{name:<18} {rtol:>6.0e} failed: {e}");
                    continue;
                }
            };
            let wall = t.seconds * 1e3;
            let [steps, rej, events, rhs, _] = t.counters;
            let dev_p2 = t.deviation(&tight, 1, None);
            let dev_x = t.deviation(&tight, 9, Some(xpv_max));
            println!(
                "{name:<18} {rtol:>6.0e} {wall:>9.2} {steps:>7} {rej:>6} {rhs:>8} {:>5} / {:>3} {dev_p2:>9.1e} {dev_x:>9.1e}",
                events, tight.counters[2]
            );
            let _ = writeln!(
                csv,
                "{name},{rtol:e},{wall:.3},{steps},{rej},{rhs},{events},{},{dev_p2:e},{dev_x:e}",
                tight.counters[2]
            );
        }
    }
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("results/work-precision.csv");
    match std::fs::write(&out, csv) {
        Ok(()) => println!("wrote {}", out.display()),
        Err(e) => eprintln!("{}: {e}", out.display()),
    }
}

//! The FMU as an importer runs it (`cargo bench --bench fmu`): each paper scenario through the
//! C API at a 1 ms communication step (`fmi2SetReal` of all seven inputs, `fmi2DoStep`,
//! `fmi2GetReal` of eleven outputs at every point), with the scenario's inputs held between
//! their switches and with inputs that change at every point. Prints the wall time (median of
//! repeats, one core), the solver counters, and the largest deviation of p2 from the same run
//! at rtol 1e-10, relative to its range.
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

fn main() {
    let repeats: usize = std::env::var("BENCH_REPEATS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(5);
    let drives = [
        Drive::Held,
        Drive::Ramp,
        Drive::RoundOff,
        Drive::NoisyU,
        Drive::Circuit,
    ];
    println!(
        "{:<18} {:<9} {:>6} {:>9} {:>7} {:>6} {:>8} {:>6} {:>6} {:>9}",
        "scenario", "inputs", "rtol", "wall ms", "steps", "rej", "rhs", "jac", "events", "dev p2"
    );
    for name in ["fill-up", "circuit-defect", "pressure-limiting"] {
        let scn = scenario(name);
        for drive in drives {
            let Ok(reference) = run(&scn, drive, 1e-3, 1e-10) else {
                println!("{name:<18} {drive:?}: the rtol 1e-10 reference failed");
                continue;
            };
            for rtol in [1e-4, 1e-6] {
                let t = match median_run(&scn, drive, 1e-3, rtol, repeats) {
                    Ok(t) => t,
                    Err(e) => {
                        println!("{name:<18} {drive:?} {rtol:e} failed: {e}");
                        continue;
                    }
                };
                let median = t.seconds;
                let [steps, rej, events, rhs, jac] = t.counters;
                println!(
                    "{:<18} {:<9} {:>6.0e} {:>9.1} {:>7} {:>6} {:>8} {:>6} {:>6} {:>9.1e}",
                    name,
                    format!("{drive:?}"),
                    rtol,
                    median * 1e3,
                    steps,
                    rej,
                    rhs,
                    jac,
                    events,
                    t.deviation(&reference, 1, None)
                );
            }
        }
    }
}

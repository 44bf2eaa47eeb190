//! The fill-up in model exchange under a fixed-step explicit Euler importer, as the FMU
//! Compliance Checker integrates (`cargo bench --bench euler`; the importer is
//! `tests/common/euler.rs`). For each `h` of a ladder, with and without the contact damping (`zetaPVlim`, `zetaMVlim`), prints whether the first 0.2 s complete and
//! whether the piston stays on its seat (it should: `p1` stays below the opening pressure),
//! with the largest stroke reached and the rise of `p2`.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

#[path = "../tests/common/mod.rs"]
mod common;

use common::euler::run;

const STOP: f64 = 0.2;

fn main() {
    let ladder = [5e-8, 1e-7, 2e-7, 5e-7, 1e-6, 2e-6, 5e-6, 1e-5, 2e-5, 5e-5];
    let zetas: Vec<f64> = std::env::var("EULER_ZETAS")
        .ok()
        .map(|s| s.split(',').filter_map(|v| v.parse().ok()).collect())
        .unwrap_or_else(|| vec![0.0, 0.3, 1.0]);
    println!("fill-up, first {STOP} s, model exchange under explicit Euler (fixed step h):");
    println!(
        "{:>6} {:>8} {:>10} {:>14} {:>12}  outcome",
        "zeta", "h s", "reached s", "max xPV m", "p2 rise Pa"
    );
    for &zeta in &zetas {
        let mut largest = None;
        for &h in &ladder {
            let o = run(h, zeta, STOP);
            let seated = o.seated();
            if seated {
                largest = Some(h);
            }
            println!(
                "{:>6} {:>8.0e} {:>10.6} {:>14.3e} {:>12.1}  {}",
                zeta,
                h,
                o.reached,
                o.max_stroke,
                o.p2_rise,
                match (&o.failed, seated) {
                    (Some(why), _) => why.clone(),
                    (None, true) => "completes, piston on its seat".into(),
                    (None, false) => "completes, piston off its seat".into(),
                }
            );
        }
        match largest {
            Some(h) => println!("zeta {zeta}: the largest step of the ladder that keeps the piston on its seat is {h:e} s"),
            None => println!("zeta {zeta}: no step of the ladder keeps the piston on its seat"),
        }
    }
}

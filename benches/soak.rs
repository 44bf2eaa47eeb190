//! The soak (issue: hardening): one simulated hour of closed-loop pressure limiting through
//! the C API in 10 ms steps, `U` switched at every point while the reservoir is above target
//! (`PV_SOAK_SECONDS` sets the duration). Prints the figures; `tests/soak.rs` asserts them on
//! two minutes.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

#[path = "../tests/common/mod.rs"]
mod common;

fn main() {
    let seconds = std::env::var("PV_SOAK_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3600.0);
    match common::soak::run(seconds) {
        Ok(r) => {
            println!(
                "soak: {} s simulated in 10 ms steps through the C API",
                r.simulated
            );
            println!(
                "  wall time                 {:.1} s ({} points, {} solver steps)",
                r.wall, r.points, r.solver_steps
            );
            println!("  U switched                {} times", r.switches);
            println!(
                "  resident memory           {} KiB after the warm-up, at most {} KiB after it",
                r.rss_warm_kib, r.rss_max_kib
            );
            println!(
                "  mass balance of the valve {:.1e} relative (worst point)",
                r.imbalance
            );
            println!(
                "  reservoir once at target  {:.3} .. {:.3} bar",
                r.reservoir.0, r.reservoir.1
            );
            println!(
                "  p1, p2 after the warm-up  {:.3} .. {:.3} bar, {:.3} .. {:.3} bar",
                r.p1.0, r.p1.1, r.p2.0, r.p2.1
            );
            println!(
                "  supplied, drawn, exhausted {:.4} kg, {:.4} kg, {:.6} kg",
                r.through[0], r.through[1], r.through[2]
            );
        }
        Err(e) => {
            eprintln!("soak failed: {e}");
            std::process::exit(1);
        }
    }
}

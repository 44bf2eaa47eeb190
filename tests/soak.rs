//! The soak, short: two simulated minutes of closed-loop pressure limiting through the C API
//! in 10 ms steps (`cargo bench --bench soak` runs the hour). Every output finite and physical,
//! the pressures within the bands the governor and the limiter hold, the valve's mass balance
//! to 5e-11, resident memory flat after the warm-up.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

mod common;

#[test]
fn two_minutes_of_closed_loop_pressure_limiting_hold_up() {
    let r = common::soak::run(120.0).unwrap_or_else(|e| panic!("{e}"));
    println!("{r:#?}");
    assert!(r.imbalance < 5e-11, "mass imbalance {:e}", r.imbalance);
    // The governor cuts out at 12.5 bar (one 10 ms step of 10 g/s overshoots by under 10
    // mbar); p2 stays below p1; the limiter holds the reservoir above its 8.5 bar target less
    // a 10 ms step's draw, and a brake application's refill stays within 150 mbar above it.
    assert!(
        r.p1.1 <= 12.51 && r.p2.1 <= r.p1.1,
        "p1 {:?}, p2 {:?}",
        r.p1,
        r.p2
    );
    assert!(
        r.p1.0 >= 7.0 && r.p2.0 >= 7.0,
        "p1 {:?}, p2 {:?}",
        r.p1,
        r.p2
    );
    assert!(
        r.reservoir.0 >= 8.48 && r.reservoir.1 <= 8.65,
        "reservoir {:?} bar",
        r.reservoir
    );
    assert!(r.switches > 1000, "U switched only {} times", r.switches);
    assert!(r.through[0] > 0.0 && r.through[1] > 0.0, "{:?}", r.through);
    // Resident memory flat: a leak of a few bytes per call would add megabytes here.
    // On Linux the reading must be there: without /proc the check below would hold for 0.
    assert!(
        r.rss_warm_kib > 0 || !cfg!(target_os = "linux"),
        "no resident-memory reading (/proc/self/statm)"
    );
    assert!(
        r.rss_max_kib <= r.rss_warm_kib + 1024,
        "resident memory grew from {} KiB to {} KiB",
        r.rss_warm_kib,
        r.rss_max_kib
    );
}

//! The soak, short: two simulated minutes of closed-loop pressure limiting through the C API
//! in 10 ms steps (`cargo bench --bench soak` runs the hour). Every output finite and physical,
//! the valve's mass balance to 1e-8, resident memory flat after the warm-up.

mod common;

#[test]
fn two_minutes_of_closed_loop_pressure_limiting_hold_up() {
    let r = common::soak::run(120.0).unwrap_or_else(|e| panic!("{e}"));
    println!("{r:#?}");
    assert!(r.imbalance < 1e-8, "mass imbalance {:e}", r.imbalance);
    assert!(r.switches > 1000, "U switched only {} times", r.switches);
    assert!(r.through[0] > 0.0 && r.through[1] > 0.0, "{:?}", r.through);
    // Resident memory flat: a leak of a few bytes per call would add megabytes here.
    assert!(
        r.rss_max_kib <= r.rss_warm_kib + 1024,
        "resident memory grew from {} KiB to {} KiB",
        r.rss_warm_kib,
        r.rss_max_kib
    );
}

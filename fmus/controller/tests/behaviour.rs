//! The controller's decisions through the shell, as an importer drives it: held open while
//! the circuit fills, pulses sized by the model's table near the target, each applied one
//! period after the sample that decided it whatever the communication step, and the dead
//! time learnt from what a pulse brought.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use fmi_shell::{Instance, Status};
use pressure_controller::Controller;

const P_MEASURED: u32 = 0;
const P_SUPPLY: u32 = 1;
const U: u32 = 2;
const SHIFT: u32 = 3;

fn instance() -> Instance<Controller> {
    Instance::started(|_| Ok(Status::Ok)).unwrap()
}

/// `U` and the learnt shift at every point of a run of `seconds` stepped every `h`, the
/// pressures from `p(t, u)` (the circuit may answer the voltage applied).
fn run(h: f64, seconds: f64, mut p: impl FnMut(f64, f64) -> (f64, f64)) -> Vec<(f64, f64, f64)> {
    let mut i = instance();
    let (mut out, mut u) = (Vec::new(), [0.0, 0.0]);
    for k in 0..(seconds / h).round() as u32 {
        let t = f64::from(k) * h;
        let (pm, ps) = p(t, u[0]);
        assert!(i.set_real(&[P_MEASURED, P_SUPPLY], &[pm, ps]).is_ok());
        assert!(i.do_step(t, h).is_ok());
        assert!(i.get_real(&[U, SHIFT], &mut u).is_ok());
        out.push((f64::from(k + 1) * h, u[0], u[1]));
    }
    out
}

/// The times `U` switched.
fn switches(run: &[(f64, f64, f64)]) -> Vec<(f64, f64)> {
    let mut last = 0.0;
    let mut out = Vec::new();
    for &(t, u, _) in run {
        if u != last {
            out.push((t, u));
            last = u;
        }
    }
    out
}

#[test]
fn the_valve_is_held_open_while_the_supply_cannot_overshoot_the_target() {
    // 7 bar with a supply of 7.5 bar: held open (U = 0); once the supply is above the
    // target's ceiling (8.8 bar), shut (and, after the settling, pulses).
    let r = run(1e-3, 0.2, |t, _| {
        if t < 0.1 {
            (7.0e5, 7.5e5)
        } else {
            (7.6e5, 9.0e5)
        }
    });
    let s = switches(&r);
    assert!(r.iter().take(100).all(|&(_, u, _)| u == 0.0), "{s:?}");
    // the 0.1 s sample reads a supply of 9 bar, the next instant applies UOn
    assert!((s[0].0 - 0.11).abs() < 1e-9 && s[0].1 == 24.0, "{s:?}");
}

#[test]
fn near_the_target_it_pulses_for_the_longest_release_that_lands_below_the_ceiling() {
    // 8.3 bar, supply 11.5 bar: the table's 40 ms release admits about 0.2 bar (below the
    // ceiling, 8.8 bar), the 50 ms one 2 bar: one 40 ms pulse, then the settling.
    let r = run(1e-3, 0.3, |_, _| (8.3e5, 11.5e5));
    let s = switches(&r);
    // Held open at the start (the first instant's decision applies at 10 ms: the fill state
    // sees 8.3 bar within the margin and shuts), then the pulse.
    let released: Vec<_> = s
        .windows(2)
        .filter(|w| w[0].1 == 0.0)
        .map(|w| w[1].0 - w[0].0)
        .collect();
    assert!(
        released.iter().any(|d| (d - 0.04).abs() < 1e-9),
        "a 40 ms release expected: {s:?}"
    );
    assert!(released.iter().all(|d| *d <= 0.04 + 1e-9), "{s:?}");
}

#[test]
fn each_decision_applies_one_period_later_whatever_the_step() {
    let p = |t: f64, _| {
        if t < 0.05 {
            (7.0e5, 7.2e5)
        } else {
            (8.3e5, 11.5e5)
        }
    };
    let fine = switches(&run(1e-3, 0.4, p));
    assert!(fine.len() >= 3, "{fine:?}");
    for h in [2e-3, 5e-3, 1e-2] {
        let coarse = switches(&run(h, 0.4, p));
        assert_eq!(
            coarse.len(),
            fine.len(),
            "h = {h}: {coarse:?} against {fine:?}"
        );
        for (a, b) in fine.iter().zip(&coarse) {
            assert!(
                (a.0 - b.0).abs() < 1e-9 && a.1 == b.1,
                "h = {h}: {fine:?} against {coarse:?}"
            );
        }
    }
}

#[test]
fn a_pulse_that_brings_more_than_the_table_teaches_a_shorter_dead_time() {
    // A circuit that rises by 0.5 bar for each 40 ms release (the model says about 0.2 bar at
    // 8.3 bar and 11.5 bar supply): this valve's dead time is shorter than the model's, and
    // the learnt shift goes negative; one that brings nothing teaches a longer one.
    for (rise, sign) in [(0.5e5, -1.0), (0.0, 1.0)] {
        let mut p = 8.3e5;
        let (mut released, mut risen_at) = (0u32, f64::NAN);
        let r = run(1e-3, 1.0, |t, u| {
            if u == 0.0 && t > 0.05 {
                released += 1;
            } else if released > 0 {
                p += rise * f64::from(released) / 40.0;
                (released, risen_at) = (0, t);
            }
            // a consumer takes it back below the trigger once the pulse has been read
            if t - risen_at > 0.2 {
                (p, risen_at) = (8.3e5, f64::NAN);
            }
            (p, 11.5e5)
        });
        let shift = r.last().unwrap().2;
        assert!(shift * sign > 1e-4, "rise {rise}: shift {shift}");
    }
}

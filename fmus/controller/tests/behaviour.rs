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

/// A run at 8.3 bar on an 11.5 bar supply in which each release of `k` ms changes the
/// circuit by `answer(k)` once it ends, and a consumer takes it back to 8.3 bar 0.2 s later.
fn answered(answer: impl Fn(f64) -> f64) -> Vec<(f64, f64, f64)> {
    let mut p = 8.3e5;
    let (mut released, mut answered_at) = (0u32, f64::NAN);
    run(1e-3, 1.0, |t, u| {
        if u == 0.0 && t > 0.05 {
            released += 1;
        } else if released > 0 {
            p += answer(f64::from(released));
            (released, answered_at) = (0, t);
        }
        if t - answered_at > 0.2 {
            (p, answered_at) = (8.3e5, f64::NAN);
        }
        (p, 11.5e5)
    })
}

#[test]
fn a_pulse_that_brings_more_than_the_table_teaches_a_shorter_dead_time() {
    // A circuit that rises by 0.5 bar for each 40 ms release (the model says about 0.2 bar at
    // 8.3 bar and 11.5 bar supply): this valve's dead time is shorter than the model's, and
    // the learnt shift goes negative; one that brings nothing teaches a longer one.
    for (rise, sign) in [(0.5e5, -1.0), (0.0, 1.0)] {
        let r = answered(|ms| rise * ms / 40.0);
        let shift = r.last().unwrap().2;
        assert!(shift * sign > 1e-4, "rise {rise}: shift {shift}");
    }
}

#[test]
fn a_pulse_over_which_the_circuit_falls_teaches_nothing() {
    // A draw that begins with the pulse takes the circuit down by 0.1 bar over it: what the
    // pulse brought is hidden, and the learnt shift must stay where it was (an earlier rule
    // read it as a pulse that brought nothing and learnt a longer dead time).
    let r = answered(|_| -0.1e5);
    let pulses = switches(&r).iter().filter(|&&(_, u)| u == 0.0).count();
    assert!(pulses >= 2, "{pulses} pulses");
    assert!(r.iter().all(|&(_, _, shift)| shift == 0.0));
}

const ISOLATE: u32 = 16;
const CONSUMPTION: u32 = 19;
const ISOLATED: u32 = 20;
const LEAK_TESTS: u32 = 21;
const LONGEST_TEST: u32 = 22;

/// A circuit at the target with the valve shut and an ample supply, whose pressure from
/// `fall(t)` falls after 1 s; stepped at 10 ms with the leak watch on (`isolate`) and
/// `consumption` signalled while `signalled(t)`. (U, isolated) at every point, and the
/// watch's counters.
fn watched(
    isolate: bool,
    fall: impl Fn(f64) -> f64,
    signalled: impl Fn(f64) -> bool,
    seconds: f64,
) -> (Vec<(f64, f64, bool)>, i32, f64) {
    let mut i = Instance::<Controller>::started(|i| i.set_boolean(&[ISOLATE], &[isolate])).unwrap();
    let h = 0.01;
    let mut out = Vec::new();
    for k in 0..(seconds / h).round() as u32 {
        let t = f64::from(k) * h;
        assert!(i
            .set_real(&[P_MEASURED, P_SUPPLY], &[8.45e5 - fall(t), 12e5])
            .is_ok());
        assert!(i.set_boolean(&[CONSUMPTION], &[signalled(t)]).is_ok());
        assert!(i.do_step(t, h).is_ok());
        let (mut u, mut iso) = ([0.0], [false]);
        assert!(i.get_real(&[U], &mut u).is_ok());
        assert!(i.get_boolean(&[ISOLATED], &mut iso).is_ok());
        out.push((t + h, u[0], iso[0]));
    }
    let (mut tests, mut longest) = ([0], [0.0]);
    assert!(i.get_integer(&[LEAK_TESTS], &mut tests).is_ok());
    assert!(i.get_real(&[LONGEST_TEST], &mut longest).is_ok());
    (out, tests[0], longest[0])
}

/// The pressure the circuit has lost at `t` to a fall of `rate` Pa/s from 1 s for `lasting` s
/// (the first sample at the target, 8.5 bar, so that the watch starts: it watches a circuit
/// that has reached its target).
fn fall_of(rate: f64, lasting: f64) -> impl Fn(f64) -> f64 {
    move |t| {
        if t < 0.005 {
            -0.05e5
        } else {
            rate * (t - 1.0).clamp(0.0, lasting)
        }
    }
}

/// A broken line's fall: 2 bar/s from 1 s on.
fn broken_line(t: f64) -> f64 {
    fall_of(2e5, 10.0)(t)
}

#[test]
fn a_fall_that_goes_on_with_the_valve_shut_declares_the_circuit_broken_and_holds_it_shut() {
    // a broken line
    let (run, tests, _) = watched(true, broken_line, |_| false, 4.0);
    let declared = run
        .iter()
        .find(|r| r.2)
        .map(|r| r.0)
        .expect("never declared broken");
    // the fall is seen within two samples, then the test lasts leakTest = 1 s
    assert!((2.0..2.1).contains(&declared), "declared at {declared} s");
    assert_eq!(tests, 1);
    // from the test's start on, the valve is held shut, through the verdict and after it
    assert!(run.iter().filter(|r| r.0 > 1.05).all(|r| r.1 == 24.0));
    assert!(run.iter().filter(|r| r.0 >= declared).all(|r| r.2));
}

#[test]
fn a_fall_that_stops_within_the_test_is_a_consumer_and_the_refill_follows() {
    // a brake application's fall: 2 bar/s for 0.3 s (0.6 bar), then nothing
    let (run, tests, longest) = watched(true, fall_of(2e5, 0.3), |_| false, 4.0);
    assert!(run.iter().all(|r| !r.2), "declared broken");
    assert_eq!(tests, 1);
    // the test lasted the fall and the samples to see it stop, well inside leakTest
    assert!((0.3..0.45).contains(&longest), "longest test {longest} s");
    // and then the controller refills: the magnet valve is released
    assert!(run.iter().any(|r| r.0 > 1.3 && r.1 == 0.0));
}

#[test]
fn a_signalled_consumption_suspends_the_watch() {
    // the same fall as a broken line's, but signalled as a consumption throughout: no test,
    // no verdict, and the controller refills at once
    let (run, tests, _) = watched(true, broken_line, |t| t > 0.5, 4.0);
    assert!(run.iter().all(|r| !r.2));
    assert_eq!(tests, 0);
    assert!(run.iter().any(|r| r.0 > 1.0 && r.0 < 1.3 && r.1 == 0.0));
}

#[test]
fn with_the_watch_off_nothing_is_declared_broken() {
    let (run, tests, _) = watched(false, broken_line, |_| false, 4.0);
    assert!(run.iter().all(|r| !r.2));
    assert_eq!(tests, 0);
}

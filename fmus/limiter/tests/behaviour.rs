//! The limiter decides at its sample instants only, whatever the communication step, with its
//! hysteresis band.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use fmi_shell::{Instance, Status};
use pressure_limiter::Limiter;

fn instance() -> Instance<Limiter> {
    Instance::started(|_| Ok(Status::Ok)).unwrap()
}

/// The times `U` switched when the pressure follows `p(t)`, sampled by the master every `h`.
fn switches(h: f64, p: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
    let mut i = instance();
    let (mut out, mut u) = (Vec::new(), [0.0]);
    for k in 0..(0.2 / h).round() as u32 {
        // The point's time as an importer computes it, free of summed rounding.
        let t = f64::from(k) * h;
        assert!(i.set_real(&[0], &[p(t)]).is_ok());
        assert!(i.do_step(t, h).is_ok());
        let t = f64::from(k + 1) * h;
        let before = u[0];
        assert!(i.get_real(&[1], &mut u).is_ok());
        if u[0] != before {
            out.push((t, u[0]));
        }
    }
    out
}

#[test]
fn u_applies_each_decision_one_period_later_whatever_the_step() {
    // Rising through the band at 0.05 s, falling through it after 0.12 s.
    let p = |t: f64| {
        if t < 0.05 {
            8.0e5
        } else if t < 0.12 {
            8.7e5
        } else {
            8.55e5 - (t - 0.12) * 4.6875e5
        }
    };
    let fine = switches(1e-3, p);
    // Above target + band from 0.05 s: read at the 0.05 s instant, U on at the next (0.06 s);
    // it stays on inside the band. Below target - band (8.4 bar) from 0.152 s: read at
    // 0.16 s, U off at 0.17 s.
    assert_eq!(fine.len(), 2, "{fine:?}");
    assert!(
        (fine[0].0 - 0.06).abs() < 1e-9 && fine[0].1 == 24.0,
        "{fine:?}"
    );
    assert!(
        (fine[1].0 - 0.17).abs() < 1e-9 && fine[1].1 == 0.0,
        "{fine:?}"
    );
    // Masters stepping 2, 5 and 10 ms (each instant a point) see the same switches.
    for h in [2e-3, 5e-3, 1e-2] {
        let coarse = switches(h, p);
        assert_eq!(coarse.len(), 2, "h = {h}: {coarse:?}");
        for (a, b) in fine.iter().zip(coarse.iter()) {
            assert!(
                (a.0 - b.0).abs() < 1e-9 && a.1 == b.1,
                "h = {h}: {fine:?} against {coarse:?}"
            );
        }
    }
}

#[test]
fn a_pressure_between_sample_instants_is_not_read() {
    // Above the band from 0.051 s to 0.059 s only: no instant reads it.
    let p = |t: f64| {
        if (0.051..0.059).contains(&t) {
            9e5
        } else {
            8.5e5
        }
    };
    assert!(switches(1e-3, p).is_empty());
    // From 0.05 s to 0.055 s: read at 0.05 s, applied at 0.06 s, and kept in the band.
    let p = |t: f64| {
        if (0.05..0.055).contains(&t) {
            9e5
        } else {
            8.5e5
        }
    };
    let s = switches(1e-3, p);
    assert!(
        s.len() == 1 && (s[0].0 - 0.06).abs() < 1e-9 && s[0].1 == 24.0,
        "{s:?}"
    );
}

#[test]
fn a_step_over_several_periods_applies_the_decision_on_its_pressure() {
    // 25 ms steps over 10 ms periods: the pressure set at 0 s is read at 0, 10 and 20 ms;
    // the decision shows at 25 ms (applied at 10 and 20 ms).
    let s = switches(25e-3, |_| 9e5);
    assert!(
        s.len() == 1 && (s[0].0 - 0.025).abs() < 1e-9 && s[0].1 == 24.0,
        "{s:?}"
    );
}

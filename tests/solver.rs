//! Acceptance tests of the stiff hybrid integrator: the paper's scenarios against MODEL.md's
//! check points, convergence, independence from the communication grid, save and restore,
//! the method's order, and event handling on synthetic problems.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]
#![allow(clippy::needless_range_loop)]

use nalgebra::{SMatrix, SVector};
use protection_valve::simulation::scenario::Scenario;
use protection_valve::simulation::{deviation, run, Grid, Run, ValveSystem};
use protection_valve::solver::{
    rodas, CoSimulation, Config, Integrator, Observed, SolverError, System,
};

fn scenario(name: &str) -> Scenario {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("scenarios")
        .join(format!("{name}.json"));
    match Scenario::load(&path) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    }
}

fn run_ok(scn: &Scenario, rtol: f64, grid: Grid) -> Run {
    match run(scn, rtol, grid, scn.probe()) {
        Ok(r) => r,
        Err(e) => panic!("{} at rtol {rtol}: {e}", scn.name),
    }
}

const SCENARIOS: [&str; 3] = ["fill-up", "circuit-defect", "pressure-limiting"];

#[test]
fn check_points_at_tight_tolerance_to_the_last_digit() {
    for name in SCENARIOS {
        let scn = scenario(name);
        let r = run_ok(&scn, 1e-10, Grid::Multiply(1e-3));
        assert!(!scn.checks.is_empty());
        for c in &scn.checks {
            let o = c.outcome(&r).unwrap_or_else(|e| panic!("{name}: {e}"));
            println!(
                "{name}: {} = {} (expected {}, {:.2} units off)",
                o.label, o.actual, o.expected, o.units_off
            );
            assert!(
                o.units_off <= 1.0,
                "{name}: {} = {} but MODEL.md prints {} (+- {})",
                o.label,
                o.actual,
                o.expected,
                o.last_digit
            );
        }
    }
}

/// At the default tolerance the bands are the ones a user can rely on: pressures within
/// 0.1 % (a tenth of the 500 mbar the pressure limiter must hold at 5 bar), event times within
/// 1 ms (a tenth of the 100 Hz controller's period). Temperatures are judged like pressures.
#[test]
fn check_points_at_default_tolerance_within_stated_bands() {
    for name in SCENARIOS {
        let scn = scenario(name);
        let r = run_ok(&scn, 1e-6, Grid::Multiply(1e-3));
        for c in &scn.checks {
            let o = c.outcome(&r).unwrap_or_else(|e| panic!("{name}: {e}"));
            let band = if o.is_time {
                1e-3
            } else {
                1e-3 * o.expected.abs()
            };
            assert!(
                (o.actual - o.expected).abs() <= band.max(o.last_digit),
                "{name} at rtol 1e-6: {} = {} vs {} (band {band})",
                o.label,
                o.actual,
                o.expected
            );
        }
    }
}

/// Largest deviation of p1 and p2 from a reference run, relative to the reference's range,
/// forgiving a shift of a microsecond (see `simulation::deviation`): the fill-up opening is
/// ill-conditioned, p2 rising at up to 1.3e7 Pa/s as the valve snaps open.
fn dev(r: &Run, reference: &Run) -> f64 {
    ["p1", "p2"]
        .iter()
        .map(|v| deviation(r, reference, v, 1e-6).unwrap_or(f64::INFINITY))
        .fold(0.0, f64::max)
}

#[test]
fn accuracy_converges_with_the_tolerance() {
    for name in SCENARIOS {
        let scn = scenario(name);
        let reference = run_ok(&scn, 1e-11, Grid::Multiply(1e-3));
        let errs: Vec<f64> = [1e-4, 1e-6, 1e-8]
            .iter()
            .map(|&rtol| dev(&run_ok(&scn, rtol, Grid::Multiply(1e-3)), &reference))
            .collect();
        println!("{name}: deviation at rtol 1e-4, 1e-6, 1e-8 = {errs:?}");
        assert!(
            errs[0] > errs[1] && errs[1] > errs[2],
            "{name}: {errs:?} does not fall"
        );
        assert!(
            errs[0] < 1e-2,
            "{name}: {:.3e} of the range at rtol 1e-4",
            errs[0]
        );
    }
}

#[test]
fn communication_grid_does_not_change_the_answer() {
    let rtol = 1e-8;
    for name in SCENARIOS {
        let scn = scenario(name);
        let fine = run_ok(&scn, rtol, Grid::Multiply(1e-3));
        let coarse = run_ok(&scn, rtol, Grid::Multiply(1e-2));
        let switches = run_ok(&scn, rtol, Grid::SwitchesOnly);
        let added = run_ok(&scn, rtol, Grid::Accumulate(1e-3));
        for other in [&coarse, &switches] {
            for row in &other.rows {
                let t = row[0];
                for (k, var) in ["p1", "p2", "p3"].iter().enumerate() {
                    let col = 2 + 2 * k;
                    let a = row[col];
                    let b = fine.value_at(var, t).unwrap_or(f64::NAN);
                    assert!(
                        (a - b).abs() <= 20.0 * rtol * b.abs(),
                        "{name}: {var}({t}) = {a} on one grid, {b} on the 1 ms grid"
                    );
                }
            }
        }
        assert_eq!(added.rows.len(), fine.rows.len());
        for (a, b) in added.rows.iter().zip(fine.rows.iter()) {
            assert!((a[0] - b[0]).abs() < 1e-9);
            for col in [2, 4, 6] {
                assert!(
                    (a[col] - b[col]).abs() <= 20.0 * rtol * b[col].abs(),
                    "{name}: t += h grid differs at t = {}: {} vs {}",
                    b[0],
                    a[col],
                    b[col]
                );
            }
        }
    }
}

#[test]
fn save_and_restore_replays_bit_for_bit() {
    let scn = scenario("pressure-limiting");
    let p = scn.params().unwrap_or_default();
    let x0 = scn.start_state(&p);
    let sys = ValveSystem::new(p, scn.inputs_at(0.0));
    let mode = sys.mode_of(&x0);
    let mut cosim = CoSimulation::new(sys, Config::default(), 0.0, x0, mode);
    let step = |cosim: &mut CoSimulation<ValveSystem, 11, 6, 4>, from: f64, to: f64| {
        let mut out = Vec::new();
        let mut t = from;
        while t < to - 1e-12 {
            let next = t + 1e-3;
            // every step must succeed: a failed one would give NaN in both runs, and NaN's
            // bits compare equal
            let x = cosim
                .step(&scn.inputs_at(t), t, next, 1.0, |_| ())
                .unwrap_or_else(|e| panic!("step {t} -> {next} s failed: {e}"))
                .0;
            out.push(x);
            t = next;
        }
        out
    };
    let _ = step(&mut cosim, 0.0, 0.1);
    let saved = cosim.clone();
    let first = step(&mut cosim, 0.1, 0.3);
    let mut again = saved;
    let second = step(&mut again, 0.1, 0.3);
    assert_eq!(first.len(), second.len());
    // and the replayed stretch is one in which the valve moves
    let (start, end) = (first.first().unwrap(), first.last().unwrap());
    assert!(
        start.iter().zip(end).any(|(a, b)| a != b),
        "the state did not move"
    );
    for (a, b) in first.iter().zip(second.iter()) {
        for (x, y) in a.iter().zip(b.iter()) {
            assert_eq!(x.to_bits(), y.to_bits());
        }
    }
    assert_eq!(cosim, again);
}

/// A master that moves the solver back before an event its look-ahead located, again and again
/// (the fill-up: from 0.11 s the first step reaches the seat crossing near 0.86 s): the events
/// rolled back count neither towards chattering nor in `events`.
#[test]
fn events_rolled_back_by_restarts_do_not_count() {
    let scn = scenario("fill-up");
    let p = scn.params().unwrap_or_default();
    let x0 = scn.start_state(&p);
    let mut sys = ValveSystem::new(p, scn.inputs_at(0.0));
    let mode = sys.mode_of(&x0);
    let mut integ = Integrator::new(Config::default(), 0.0, x0, mode);
    assert!(integ.advance(&sys, 0.11, 20.0, |_| ()).is_ok());
    let standing = integ.state.stats.events;
    let mut seen = 0;
    for k in 0..300 {
        let t = 0.11 + k as f64 * 1e-3;
        integ.restart_at(t);
        sys.inputs.d[0] *= 1.0 + 1e-9;
        let r = integ.advance(&sys, t + 1e-3, 20.0, |o| {
            if let Observed::Event(e) = o {
                assert!(e.t > t + 1e-3, "an event at {} s before the target", e.t);
                seen += 1;
            }
        });
        assert!(r.is_ok(), "restart {k} at t = {t} s: {r:?}");
    }
    assert!(seen > 150, "the look-ahead located only {seen} events");
    // The last event, past 0.41 s, still stands until a restart takes it back.
    assert!(integ.state.stats.events <= standing + 1);
    integ.restart_at(0.41);
    assert_eq!(integ.state.stats.events, standing);
}

/// y' = -y^2, y(0) = 1: y = 1/(1+t). Fixed steps give each tableau's order, and the dense
/// output its own (one less).
#[test]
fn rosenbrock_tableaus_have_their_orders() {
    for (tab, lo, hi, dense_min) in [
        (&rodas::RODAS4, 3.7, 4.6, 2.7),
        (&rodas::RODAS5P, 4.6, 5.7, 3.6),
    ] {
        // y' = -y^2 (y = 1/(1+t)) with the quadrature z' = y (z = ln(1+t)).
        let f = |y: &SVector<f64, 1>| (SVector::<f64, 1>::new(-y[0] * y[0]), *y);
        let ok = |_: &SVector<f64, 1>| true;
        let solve = |h: f64| {
            let mut y = SVector::<f64, 1>::new(1.0);
            let mut z = 0.0;
            let mut t = 0.0;
            let mut mid_err: f64 = 0.0;
            while t < 2.0 - 1e-12 {
                let jac = SMatrix::<f64, 1, 1>::new(-2.0 * y[0]);
                let grad = SMatrix::<f64, 1, 1>::new(1.0);
                let quad = rodas::Quadratures {
                    g0: &y,
                    grad: &grad,
                };
                let r = match rodas::step(tab, f, ok, &y, &f(&y).0, &jac, quad, h) {
                    Ok(r) => r,
                    Err(e) => panic!("{e:?}"),
                };
                for s in [0.3, 0.5, 0.8] {
                    let mid = rodas::dense(&y, &r.y1, &r.dense, s);
                    mid_err = mid_err.max((mid[0] - 1.0 / (1.0 + t + s * h)).abs());
                }
                y = r.y1;
                z += r.dz[0];
                t += h;
            }
            ((y[0] - 1.0 / 3.0).abs(), mid_err, (z - 3f64.ln()).abs())
        };
        let (e1, d1, q1) = solve(0.1);
        let (e2, d2, q2) = solve(0.05);
        let (e3, d3, q3) = solve(0.025);
        let order = |a: f64, b: f64| (a / b).log2();
        println!(
            "{}: global errors {e1:e} {e2:e} {e3:e}; dense {d1:e} {d2:e} {d3:e}; quadrature {q1:e} {q2:e} {q3:e}",
            tab.name
        );
        for o in [order(e1, e2), order(e2, e3)] {
            assert!((lo..hi).contains(&o), "{}: observed order {o}", tab.name);
        }
        // The quadrature is a component of the augmented system: the method's order.
        for o in [order(q1, q2), order(q2, q3)] {
            assert!((lo..hi).contains(&o), "{}: quadrature order {o}", tab.name);
        }
        for o in [order(d1, d2), order(d2, d3)] {
            assert!(o > dense_min, "{}: dense output order {o}", tab.name);
        }
    }
}

/// A test system: x0 is time (x0' = 1), x1' = `rate` per mode; surfaces at given levels of x0
/// or, for the chattering case, x1 = 0 with a velocity that always points back across it.
struct Clock {
    levels: Vec<f64>,
    chatter: bool,
    graze: bool,
}

impl System<2, 2> for Clock {
    type Mode = (bool, bool);
    fn rhs(&self, x: &[f64; 2], mode: (bool, bool)) -> [f64; 2] {
        if self.chatter {
            [1.0, if mode.0 { -1.0 } else { 1.0 }]
        } else if self.graze {
            [1.0, 2.0 * (x[0] - 0.5)]
        } else {
            [1.0, 0.0]
        }
    }
    fn rhs_and_jacobian(&self, x: &[f64; 2], mode: (bool, bool)) -> ([f64; 2], [[f64; 2]; 2]) {
        let j = if self.graze {
            [[0.0, 0.0], [2.0, 0.0]]
        } else {
            [[0.0; 2]; 2]
        };
        (self.rhs(x, mode), j)
    }
    fn indicators(&self, x: &[f64; 2]) -> [f64; 2] {
        if self.chatter || self.graze {
            [x[1], -1.0]
        } else {
            [x[0] - self.levels[0], x[0] - self.levels[1]]
        }
    }
    fn mode_side(&self, mode: (bool, bool), k: usize) -> bool {
        if k == 0 {
            mode.0
        } else {
            mode.1
        }
    }
    fn mode_after(&self, mode: (bool, bool), k: usize, upward: bool) -> (bool, bool) {
        if k == 0 {
            (upward, mode.1)
        } else {
            (mode.0, upward)
        }
    }
    fn check(&self, _: &[f64; 2]) -> Result<(), String> {
        Ok(())
    }
    fn atol(&self, rtol: f64) -> [f64; 2] {
        [rtol, rtol]
    }
}

fn events_of(
    sys: &Clock,
    x0: [f64; 2],
    mode: (bool, bool),
    t_end: f64,
    limit: f64,
) -> (Result<(), SolverError>, Vec<(f64, usize)>, u64) {
    let mut integ = Integrator::new(Config::default(), 0.0, x0, mode);
    let mut ev = Vec::new();
    let res = integ
        .advance(sys, t_end, limit, |o| {
            if let Observed::Event(e) = o {
                ev.push((e.t, e.surface));
            }
        })
        .map(|_| ());
    (
        res,
        ev,
        integ.state.stats.steps + integ.state.stats.rejected,
    )
}

#[test]
fn two_crossings_in_one_step_are_located_earliest_first() {
    let sys = Clock {
        levels: vec![0.31, 0.3],
        chatter: false,
        graze: false,
    };
    let (res, ev, attempts) = events_of(&sys, [0.0, 0.0], (false, false), 1.0, 1.0);
    assert!(res.is_ok());
    assert_eq!(ev.len(), 2, "{ev:?}");
    assert_eq!(ev[0].1, 1);
    assert!((ev[0].0 - 0.3).abs() < 1e-12 * 0.3, "{ev:?}");
    assert_eq!(ev[1].1, 0);
    assert!((ev[1].0 - 0.31).abs() < 1e-12 * 0.31, "{ev:?}");
    assert!(attempts < 20, "{attempts} step attempts");
}

#[test]
fn crossing_exactly_at_a_step_end_is_found_once() {
    let sys = Clock {
        levels: vec![0.25, 2.0],
        chatter: false,
        graze: false,
    };
    // The limit forces a step to end exactly on the surface.
    let mut integ = Integrator::new(Config::default(), 0.0, [0.0, 0.0], (false, false));
    let mut ev = Vec::new();
    let mut rec = |o: Observed<'_, 2, (bool, bool)>| {
        if let Observed::Event(e) = o {
            ev.push(e.t);
        }
    };
    assert!(integ.advance(&sys, 0.25, 0.25, &mut rec).is_ok());
    assert!(integ.advance(&sys, 1.0, 1.0, &mut rec).is_ok());
    assert_eq!(ev.len(), 1, "{ev:?}");
    assert!((ev[0] - 0.25).abs() < 1e-12 * 0.25, "{ev:?}");
    assert!(integ.state.mode.0);
}

#[test]
fn grazing_touch_costs_at_most_a_pair_of_events() {
    // x1 = (t - 0.5)^2 touches 0 at t = 0.5 without crossing.
    let sys = Clock {
        levels: vec![],
        chatter: false,
        graze: true,
    };
    let (res, ev, attempts) = events_of(&sys, [0.0, 0.25], (true, false), 1.0, 1.0);
    assert!(res.is_ok(), "{res:?}");
    assert!(ev.len() <= 2 && ev.len() % 2 == 0, "{ev:?}");
    assert!(attempts < 200, "{attempts}");
}

#[test]
fn chattering_ends_in_a_clear_error_with_bounded_cost() {
    let sys = Clock {
        levels: vec![],
        chatter: true,
        graze: false,
    };
    let (res, ev, attempts) = events_of(&sys, [0.0, 0.1], (true, false), 1.0, 1.0);
    match res {
        Err(SolverError::Chattering { t, events, .. }) => {
            assert!((t - 0.1).abs() < 1e-6, "chattering found at {t}");
            assert!(events >= 100);
        }
        other => panic!(
            "expected chattering, got {other:?} after {} events",
            ev.len()
        ),
    }
    assert!(ev.len() <= 101, "{} events", ev.len());
    assert!(attempts < 2000, "{attempts} step attempts");
}

/// What MODEL.md's scenario table says must show, beyond the check points: the opening and
/// closing pressures, p2 following p1, the valve holding p1 after a defect, and the valve
/// shutting on every excitation of the magnet valve.
#[test]
fn scenarios_show_what_the_paper_describes() {
    let at = |r: &Run, var: &str, t: f64| r.value_at(var, t).unwrap_or(f64::NAN);
    let bar = 1e5;

    let fill = run_ok(&scenario("fill-up"), 1e-8, Grid::Multiply(1e-3));
    let open = fill.crossings.first().map_or(f64::NAN, |c| c.t);
    let p1_open = at(&fill, "p1", open) / bar;
    assert!(
        (p1_open - 7.20).abs() < 0.01,
        "fill-up opens at p1 = {p1_open} bar"
    );
    for t in [2.0, 5.0, 10.0, 20.0] {
        let gap = (at(&fill, "p1", t) - at(&fill, "p2", t)) / bar;
        assert!(
            (0.0..0.01).contains(&gap),
            "p2 does not follow p1 at {t} s: {gap} bar"
        );
    }
    let (t_peak, _) = fill
        .rows
        .iter()
        .map(|r| (r[0], at(&fill, "T2", r[0])))
        .fold((0.0, f64::MIN), |a, b| if b.1 > a.1 { b } else { a });
    assert!((1.0..1.1).contains(&t_peak), "T2 peaks at {t_peak} s");

    let defect = run_ok(&scenario("circuit-defect"), 1e-8, Grid::Multiply(1e-3));
    let shut = defect.crossings.last().map_or(f64::NAN, |c| c.t);
    let p1_shut = at(&defect, "p1", shut) / bar;
    assert!(
        (p1_shut - 6.2).abs() < 0.05,
        "defect closes at p1 = {p1_shut} bar"
    );
    let held = (at(&defect, "p1", 5.0) - at(&defect, "p1", 1.5)).abs() / bar;
    assert!(held < 0.02, "p1 drifts by {held} bar after closing");
    assert!(
        at(&defect, "p2", 5.0) / bar < 1.01,
        "p2 does not fall to penv"
    );

    let scn = scenario("pressure-limiting");
    let lim = run_ok(&scn, 1e-8, Grid::Multiply(1e-3));
    let xpv = lim.column("xPV").unwrap_or_default();
    let time = lim.column("time").unwrap_or_default();
    for k in 0..6 {
        let (on, off) = (0.045 + 0.083 * k as f64, 0.083 * (k + 1) as f64);
        let open_before = time
            .iter()
            .zip(&xpv)
            .any(|(t, x)| *t > on - 0.045 && *t < on && *x > 1e-3);
        let shut_in = time
            .iter()
            .zip(&xpv)
            .any(|(t, x)| *t > on && *t < off && *x < 1e-5);
        assert!(
            open_before && shut_in,
            "excitation {k} at {on} s: open {open_before}, shut {shut_in}"
        );
    }
    let steps = [0.0, 0.083, 0.166].map(|t| at(&lim, "p2", t) / bar);
    assert!(
        (steps[0] - 7.0).abs() < 0.05
            && (steps[1] - 9.6).abs() < 0.1
            && (steps[2] - 12.6).abs() < 0.1,
        "{steps:?}"
    );
}

/// The user guide's tolerance policy at the default tolerance: the pressures within 5e-6 of their
/// range of a tight run, and every event the tight run locates (each contact, opening,
/// closing and port breakpoint) located on the same surface, in the same direction, close by.
const POLICY_PRESSURE_BOUND: f64 = 5e-6;

/// The events of `tight` that `run` does not locate: the same surface and direction within
/// `dt` of the tight time, matched in order.
fn events_missed(run: &[(f64, usize, bool)], tight: &[(f64, usize, bool)], dt: f64) -> usize {
    let mut from = 0;
    let mut missed = 0;
    for &(t, surface, up) in tight {
        let found = run
            .iter()
            .enumerate()
            .skip(from)
            .take_while(|(_, e)| e.0 <= t + dt)
            .find(|(_, e)| e.1 == surface && e.2 == up && (e.0 - t).abs() <= dt);
        match found {
            Some((k, _)) => from = k + 1,
            None => missed += 1,
        }
    }
    missed
}

#[test]
fn default_tolerance_keeps_every_event_and_the_pressures_within_5e_6() {
    for name in SCENARIOS {
        let scn = scenario(name);
        let tight = run_ok(&scn, 1e-10, Grid::Multiply(1e-3));
        let default = run_ok(&scn, 1e-6, Grid::Multiply(1e-3));
        assert!(!tight.events.is_empty(), "{name}: no events");
        // Within 10 us: a bounce lasts about 50 us (the limiters ring at 11 and 19 kHz).
        let missed = events_missed(&default.events, &tight.events, 1e-5);
        println!(
            "{name}: {} events at rtol 1e-10, {} at 1e-6, {missed} missed",
            tight.events.len(),
            default.events.len()
        );
        assert_eq!(missed, 0, "{name}: events of the tight run not located");
        for k in ["p1", "p2", "p3"] {
            let dev = deviation(&default, &tight, k, 0.0).unwrap_or(f64::NAN);
            let col = tight.column(k).unwrap_or_default();
            let range = col.iter().copied().fold(f64::MIN, f64::max)
                - col.iter().copied().fold(f64::MAX, f64::min);
            // A pressure that stays put (p3 of the fill-up) has no range to speak of: its
            // error is judged against the tolerance policy's scale of a pressure, 1 bar.
            let (dev, of) = if range < 1.0 {
                (dev * range / 1e5, "1 bar")
            } else {
                (dev, "its range")
            };
            println!("{name}: {k} within {dev:.2e} of {of}");
            assert!(
                dev <= POLICY_PRESSURE_BOUND,
                "{name}: {k} deviates by {dev:.2e} of {of}"
            );
        }
    }
    // The event check fails where an event is lost: a run at rtol 1e-4 smooths over bounces.
    let scn = scenario("pressure-limiting");
    let (tight, loose) = (
        run_ok(&scn, 1e-10, Grid::Multiply(1e-3)),
        run_ok(&scn, 1e-4, Grid::Multiply(1e-3)),
    );
    assert!(events_missed(&loose.events, &tight.events, 1e-5) > 0);
}

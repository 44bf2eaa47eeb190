//! The real-time setting (`realTime`, docs/real-time.md): bounded work in every communication
//! step, and the accuracy that costs. Against the paper's model at its default settings (the
//! error-controlled solver at 1e-6 on the same grid, which the shipped reference results
//! are), at 1 ms and 0.5 ms steps: `p1` and `p2` within 1 % of each signal's range at every
//! communication point, and the piston's openings and closings (`xPV` through 1e-5 m,
//! located on the solver's dense output; bounces within 1 ms merged) as many as the
//! reference's, each within 0.2 ms of it. Through the C API, as a rig calls it: no call
//! makes more than the budget's solver attempts, and no call allocates.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

mod common;

use common::coupled::{input_vrs, scenario, start_values};
use common::master::{vr_of, Master};
use protection_valve::fmi::exports::{fmi2ExitInitializationMode, fmi2SetBoolean};
use protection_valve::fmi::types::fmi2Status;
use protection_valve::fmi::variables::VarType;
use protection_valve::model::state::{q, NI};
use protection_valve::simulation::{run_with, Grid, Run};
use protection_valve::solver::integrator::real_time_budget;
use protection_valve::solver::Config;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

const CASES: [&str; 3] = ["fill-up", "pressure-limiting", "circuit-defect"];
const STEPS: [f64; 2] = [1e-3, 5e-4];

/// The crossings of a run's probe, bounces within 1 ms of the one before merged into the
/// first of them: `(time, upward)`.
fn openings_and_closings(run: &Run) -> Vec<(f64, bool)> {
    let mut out: Vec<(f64, bool)> = Vec::new();
    let mut last = f64::NEG_INFINITY;
    for c in &run.crossings {
        if c.t - last > 1e-3 {
            out.push((c.t, c.upward));
        }
        last = c.t;
    }
    out
}

/// The largest pointwise difference of `var`, relative to the reference's range.
fn worst_relative(run: &Run, reference: &Run, var: &str) -> (f64, f64) {
    let (a, b, t) = (
        run.column(var).unwrap(),
        reference.column(var).unwrap(),
        reference.column("time").unwrap(),
    );
    assert_eq!(a.len(), b.len());
    let hi = b.iter().copied().fold(f64::MIN, f64::max);
    let lo = b.iter().copied().fold(f64::MAX, f64::min);
    a.iter()
        .zip(&b)
        .zip(&t)
        .map(|((x, y), t)| ((x - y).abs() / (hi - lo), *t))
        .fold((0.0, 0.0), |w, d| if d.0 > w.0 { d } else { w })
}

#[test]
fn real_time_stepping_keeps_the_paper_cases_within_1_percent_and_their_openings_within_0_2_ms() {
    let probe = Some((q::XPV, 1e-5));
    for name in CASES {
        let scn = scenario(name);
        for h in STEPS {
            let reference = run_with(&scn, Config::default(), Grid::Multiply(h), probe).unwrap();
            let rt = Config {
                real_time: true,
                ..Config::default()
            };
            let run = run_with(&scn, rt, Grid::Multiply(h), probe).unwrap();
            let (p1, t1) = worst_relative(&run, &reference, "p1");
            let (p2, t2) = worst_relative(&run, &reference, "p2");
            let (ours, theirs) = (
                openings_and_closings(&run),
                openings_and_closings(&reference),
            );
            let shift = ours
                .iter()
                .zip(&theirs)
                .map(|(a, b)| {
                    assert_eq!(a.1, b.1, "{name} at {h} s: {a:?} against {b:?}");
                    (a.0 - b.0).abs()
                })
                .fold(0.0, f64::max);
            println!(
                "{name}, {} ms: p1 within {:.3} % of its range (worst at {t1:.4} s), p2 within {:.3} % ({t2:.4} s); {} openings and closings as the reference's {}, the farthest {:.3} ms off",
                h * 1e3,
                p1 * 100.0,
                p2 * 100.0,
                ours.len(),
                theirs.len(),
                shift * 1e3
            );
            assert!(
                p1 <= 0.01 && p2 <= 0.01,
                "{name} at {h} s: p1 {p1}, p2 {p2}"
            );
            assert_eq!(
                ours.len(),
                theirs.len(),
                "{name} at {h} s: {ours:?} against {theirs:?}"
            );
            assert!(!theirs.is_empty(), "{name}: the piston never moved");
            assert!(shift <= 2e-4, "{name} at {h} s: an opening {shift} s off");
        }
    }
}

struct Counting;

thread_local! {
    // Only the test's own thread counts: the harness's main thread may allocate while it
    // waits for the result, which is none of the FMU's doing.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    if COUNTING.try_with(Cell::get).unwrap_or(false) {
        let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
    }
}

// SAFETY: forwards to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new: usize) -> *mut u8 {
        count();
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.realloc(ptr, layout, new) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// An instance of the scenario with `realTime` on, initialised, logging off.
fn real_time_instance(name: &str) -> Master {
    let scn = scenario(name);
    let (m, setup) = Master::initialising(name, 1e-6);
    assert_eq!(setup, fmi2Status::OK, "{}", m.log());
    let rt = [vr_of("realTime", VarType::Boolean)];
    // SAFETY: arrays of the announced length; the instance is live.
    let s = unsafe { fmi2SetBoolean(m.component(), rt.as_ptr(), 1, [1].as_ptr()) };
    assert_eq!(s, fmi2Status::OK, "{}", m.log());
    assert_eq!(
        m.set_start_values(&start_values(&scn)),
        fmi2Status::OK,
        "{}",
        m.log()
    );
    // SAFETY: the instance is live.
    let s = unsafe { fmi2ExitInitializationMode(m.component()) };
    assert_eq!(s, fmi2Status::OK, "{}", m.log());
    m
}

#[test]
fn with_real_time_on_no_call_exceeds_its_attempts_or_allocates() {
    for name in CASES {
        let scn = scenario(name);
        for h in STEPS {
            let mut m = real_time_instance(name);
            let vrs = input_vrs();
            let n = (scn.stop_time / h).round() as usize;
            let mut attempts = Vec::with_capacity(n);
            let mut statuses = Vec::with_capacity(2 * n);
            let counters = [
                vr_of("solverSteps", VarType::Integer),
                vr_of("solverRejected", VarType::Integer),
            ];
            let mut before = [0; 2];
            let mut after = [0; 2];
            let c = m.component();
            let inputs: Vec<[f64; NI]> = (0..n)
                .map(|k| {
                    let u = scn.inputs_at(k as f64 * h);
                    let mut a = [0.0; NI];
                    for (slot, v) in a.iter_mut().zip(u.values()) {
                        *slot = v;
                    }
                    a
                })
                .collect();
            ALLOCATIONS.with(|a| a.set(0));
            COUNTING.with(|c| c.set(true));
            for (k, values) in inputs.iter().enumerate() {
                let t = k as f64 * h;
                use protection_valve::fmi::exports::{fmi2DoStep, fmi2GetInteger, fmi2SetReal};
                // SAFETY: arrays of the announced lengths; c is live.
                unsafe {
                    fmi2GetInteger(c, counters.as_ptr(), 2, before.as_mut_ptr());
                    statuses.push(fmi2SetReal(c, vrs.as_ptr(), vrs.len(), values.as_ptr()));
                    statuses.push(fmi2DoStep(c, t, h, 1));
                    fmi2GetInteger(c, counters.as_ptr(), 2, after.as_mut_ptr());
                }
                attempts.push((after[0] + after[1] - before[0] - before[1]) as u64);
            }
            COUNTING.with(|c| c.set(false));
            m.t = scn.stop_time;
            let allocations = ALLOCATIONS.with(Cell::get);
            assert!(statuses.iter().all(|s| *s == fmi2Status::OK), "{}", m.log());
            let worst = attempts.iter().copied().max().unwrap_or(0);
            let total: u64 = attempts.iter().sum();
            println!(
                "{name}, {} ms, realTime on: at most {worst} solver attempts in one fmi2DoStep (budget {}), {total} in {n} calls; {allocations} allocations",
                h * 1e3,
                real_time_budget(h)
            );
            assert!(
                worst <= real_time_budget(h) && worst <= 12,
                "{name} at {h} s: {worst}"
            );
            assert!(total >= n as u64, "{name}: fewer attempts than calls");
            assert_eq!(allocations, 0, "{name} at {h} s: {allocations} allocations");
        }
    }
}

//! A communication point allocates nothing: `fmi2SetReal`, `fmi2DoStep` and `fmi2GetReal` on
//! the fill-up's 1 ms grid, with logging off, counted by a global allocator that counts on the test's thread. The
//! solver steps those points take (one every 16 points or so) must not allocate either.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

mod common;

use common::master::{vr, Master};
use protection_valve::fmi::exports::{fmi2DoStep, fmi2GetReal, fmi2SetReal};
use protection_valve::fmi::types::fmi2Status;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

thread_local! {
    // Only the test's own thread counts: the harness's main thread may allocate while it
    // waits for the result (its channel context), which is none of the FMU's doing.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

fn counting() -> bool {
    COUNTING.try_with(Cell::get).unwrap_or(false)
}

// SAFETY: forwards to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if counting() {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new: usize) -> *mut u8 {
        if counting() {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.realloc(ptr, layout, new) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn a_communication_point_allocates_nothing() {
    let m = Master::start("alloc", 1e-6, 20.0, &[]);
    let c = m.component();
    let set = [vr("sigmaC")];
    let get = [vr("p1"), vr("p2")];
    let mut out = [0.0; 2];
    let mut statuses = Vec::with_capacity(3 * 3000);
    let steps_before = m.counters()[0];
    COUNTING.with(|c| c.set(true));
    for k in 0..3000u32 {
        let t = f64::from(k) * 1e-3;
        // SAFETY: arrays of the announced lengths; c is live.
        unsafe {
            statuses.push(fmi2SetReal(c, set.as_ptr(), 1, [0.01].as_ptr()));
            statuses.push(fmi2DoStep(c, t, 1e-3, 1));
            statuses.push(fmi2GetReal(c, get.as_ptr(), 2, out.as_mut_ptr()));
        }
    }
    COUNTING.with(|c| c.set(false));
    let allocations = ALLOCATIONS.load(Ordering::SeqCst);
    assert!(statuses.iter().all(|s| *s == fmi2Status::OK), "{}", m.log());
    // The run crossed the valve's opening (events) and took solver steps on the way.
    let steps = m.counters()[0] - steps_before;
    assert!(steps > 100, "only {steps} solver steps");
    assert!(out[1] > 6e5, "p2 = {}", out[1]);
    assert_eq!(allocations, 0, "{allocations} allocations in 3000 points");
}

//! Model exchange through the C API, as an importer's integrator calls it: the state machine,
//! the continuous states and their derivatives, the event indicators, the hybrid mode at
//! events, and refusals with the reason. The whole run against co-simulation is in
//! `tests/python/test_exchange.py` (fmpy's CVode).
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

mod common;

use common::master::{vr, Master};
use protection_valve::fmi::exports::*;
use protection_valve::fmi::types::*;
use protection_valve::fmi::variables::table;
use protection_valve::model::state::q;
use protection_valve::model::surfaces::N_LOCATED;

const NX: usize = 15;

fn states(m: &Master) -> (fmi2Status, Vec<f64>) {
    let mut x = vec![f64::NAN; NX];
    // SAFETY: an array of NX values, a live instance.
    let s = unsafe { fmi2GetContinuousStates(m.component(), x.as_mut_ptr(), NX) };
    (s, x)
}

fn derivatives(m: &Master) -> (fmi2Status, Vec<f64>) {
    let mut dx = vec![f64::NAN; NX];
    // SAFETY: an array of NX values, a live instance.
    let s = unsafe { fmi2GetDerivatives(m.component(), dx.as_mut_ptr(), NX) };
    (s, dx)
}

fn indicators(m: &Master) -> Vec<f64> {
    let mut z = vec![f64::NAN; N_LOCATED];
    // SAFETY: an array of N_LOCATED values, a live instance.
    let s = unsafe { fmi2GetEventIndicators(m.component(), z.as_mut_ptr(), N_LOCATED) };
    assert_eq!(s, fmi2Status::OK, "{}", m.log());
    z
}

fn event_update(m: &Master) -> fmi2EventInfo {
    let mut info = fmi2EventInfo::default();
    // SAFETY: a live instance, one struct.
    let s = unsafe { fmi2NewDiscreteStates(m.component(), &mut info) };
    assert_eq!(s, fmi2Status::OK, "{}", m.log());
    info
}

/// The derivative variables in `ModelStructure/Derivatives` order: the state vector's.
fn derivative_refs() -> Vec<u32> {
    table()
        .iter()
        .filter(|v| v.derivative_of.is_some())
        .map(|v| v.vr)
        .collect()
}

fn state_refs() -> Vec<u32> {
    table()
        .iter()
        .filter_map(|v| v.derivative_of)
        .map(vr)
        .collect()
}

#[test]
fn the_states_derivatives_and_indicators_are_the_models() {
    // The fill-up start: the piston seated, the magnet valve released.
    let m = Master::exchange("me", &[]);
    let (s, x) = states(&m);
    assert_eq!(s, fmi2Status::OK);
    // The paper's order (37), then the masses through the ports (0 at the start).
    assert_eq!(x, m.get(&state_refs()));
    assert_eq!(&x[11..], &[0.0; 4]);
    let info = event_update(&m);
    assert_eq!(info.newDiscreteStatesNeeded, FMI2_FALSE);
    assert_eq!(info.terminateSimulation, FMI2_FALSE);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi2EnterContinuousTimeMode(m.component()), fmi2Status::OK);
    }
    let (s, dx) = derivatives(&m);
    assert_eq!(s, fmi2Status::OK);
    assert_eq!(dx, m.get(&derivative_refs()));
    // 10 g/s into the input chamber: the supply's mass grows at exactly that.
    assert_eq!(dx[11], 0.01);
    assert!(dx[q::M1] > 0.0 && dx[q::P1] > 0.0);
    // The indicators are the strokes' distances from the six located surfaces.
    let z = indicators(&m);
    assert_eq!(z[0], x[q::XPV]);
    assert!((z[5] - (x[q::XMV] - 7e-4)).abs() < 1e-15, "{z:?}");
    // Nominals: every one positive.
    let mut nominal = vec![0.0; NX];
    // SAFETY: an array of NX values.
    let s = unsafe { fmi2GetNominalsOfContinuousStates(m.component(), nominal.as_mut_ptr(), NX) };
    assert_eq!(s, fmi2Status::OK);
    assert!(nominal.iter().all(|v| *v > 0.0), "{nominal:?}");
}

#[test]
fn an_event_switches_the_hybrid_mode_where_the_state_has_crossed() {
    let m = Master::exchange("me", &[]);
    let _ = event_update(&m);
    // SAFETY: a live instance; arrays of the announced lengths.
    unsafe {
        assert_eq!(fmi2EnterContinuousTimeMode(m.component()), fmi2Status::OK);
        let (_, mut x) = states(&m);
        // The piston lifted off its seat (as an integrator's state just past xPV = 0), opening.
        x[q::XPV] = 1e-7;
        x[q::VPV] = 0.01;
        assert_eq!(fmi2SetTime(m.component(), 0.5), fmi2Status::OK);
        assert_eq!(
            fmi2SetContinuousStates(m.component(), x.as_ptr(), NX),
            fmi2Status::OK
        );
        // Still seated in the held mode: the importer must be told to stop here.
        let (mut enter, mut stop) = (FMI2_FALSE, FMI2_FALSE);
        let s = fmi2CompletedIntegratorStep(m.component(), 1, &mut enter, &mut stop);
        assert_eq!((s, enter, stop), (fmi2Status::OK, FMI2_TRUE, FMI2_FALSE));
        let seated = m.get_integers(&[common::master::vr_of(
            "hybrid.pvSection",
            protection_valve::fmi::variables::VarType::Integer,
        )]);
        assert_eq!(fmi2EnterEventMode(m.component()), fmi2Status::OK);
        let _ = event_update(&m);
        assert_eq!(fmi2EnterContinuousTimeMode(m.component()), fmi2Status::OK);
        let (mut enter, mut stop) = (FMI2_TRUE, FMI2_FALSE);
        let s = fmi2CompletedIntegratorStep(m.component(), 1, &mut enter, &mut stop);
        assert_eq!((s, enter), (fmi2Status::OK, FMI2_FALSE));
        // The open piston's formula now: the flow area is the curtain's, not zero.
        let a_pv = m.get(&[vr("A_PV")]);
        assert!(a_pv[0] > 0.0, "{a_pv:?} (section before: {seated:?})");
    }
}

#[test]
fn calls_out_of_place_or_of_the_wrong_size_are_refused_with_the_reason() {
    type Call = fn(fmi2Component, &mut [f64; NX]) -> fmi2Status;
    let mut x = [0.0; NX];
    let cases: [(&str, Call); 6] = [
        // in event mode: continuous-time calls
        ("fmi2SetContinuousStates", |c, x| {
            // SAFETY: an array of NX values.
            unsafe { fmi2SetContinuousStates(c, x.as_ptr(), NX) }
        }),
        ("fmi2CompletedIntegratorStep", |c, _| {
            let (mut a, mut b) = (0, 0);
            // SAFETY: two booleans.
            unsafe { fmi2CompletedIntegratorStep(c, 1, &mut a, &mut b) }
        }),
        ("fmi2DoStep", |c, _| {
            // SAFETY: a live instance.
            unsafe { fmi2DoStep(c, 0.0, 1e-3, 1) }
        }),
        ("expected 15", |c, x| {
            // SAFETY: an array of at least 3 values.
            unsafe { fmi2GetContinuousStates(c, x.as_mut_ptr(), 3) }
        }),
        ("expected 6", |c, x| {
            // SAFETY: an array of at least 15 values.
            unsafe { fmi2GetEventIndicators(c, x.as_mut_ptr(), NX) }
        }),
        ("not finite", |c, _| {
            // SAFETY: a live instance.
            unsafe { fmi2SetTime(c, f64::NAN) }
        }),
    ];
    for (needle, call) in cases {
        let m = Master::exchange("me", &[]);
        assert_eq!(call(m.component(), &mut x), fmi2Status::Error, "{needle}");
        assert!(m.logged(needle), "{needle}: {}", m.log());
    }
    // A co-simulation instance has no model-exchange calls.
    let m = Master::start("cs", 1e-6, 1.0, &[]);
    // SAFETY: a live instance.
    let s = unsafe { fmi2EnterEventMode(m.component()) };
    assert_eq!(s, fmi2Status::Error);
    assert!(m.logged("fmi2EnterEventMode"), "{}", m.log());
}

#[test]
fn an_impossible_state_is_a_discard_that_says_why() {
    let m = Master::exchange("me", &[]);
    let _ = event_update(&m);
    // SAFETY: a live instance; arrays of the announced lengths.
    unsafe {
        assert_eq!(fmi2EnterContinuousTimeMode(m.component()), fmi2Status::OK);
        let (_, mut x) = states(&m);
        x[q::M2] = -1e-6;
        assert_eq!(
            fmi2SetContinuousStates(m.component(), x.as_ptr(), NX),
            fmi2Status::OK
        );
    }
    let (s, _) = derivatives(&m);
    assert_eq!(s, fmi2Status::Discard);
    assert!(m.logged("m2"), "{}", m.log());
}

#[test]
fn an_fmu_state_of_one_interface_is_refused_by_the_other() {
    let cs = Master::start("cs", 1e-6, 1.0, &[]);
    let me = Master::exchange("me", &[]);
    let mut saved: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: live instances; the state is freed by its own instance's end.
    unsafe {
        assert_eq!(fmi2GetFMUstate(cs.component(), &mut saved), fmi2Status::OK);
        let mut size = 0;
        assert_eq!(
            fmi2SerializedFMUstateSize(cs.component(), saved, &mut size),
            fmi2Status::OK
        );
        let mut bytes = vec![0 as fmi2Byte; size];
        assert_eq!(
            fmi2SerializeFMUstate(cs.component(), saved, bytes.as_mut_ptr(), size),
            fmi2Status::OK
        );
        let mut copy: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(me.component(), bytes.as_ptr(), size, &mut copy),
            fmi2Status::OK
        );
        assert_eq!(fmi2SetFMUstate(me.component(), copy), fmi2Status::Error);
    }
    assert!(me.logged("stepComplete"), "{}", me.log());
}

/// An explicit fixed-step importer (the FMU Compliance Checker's Euler) at 2 us: without
/// contact damping the piston's undamped seat (19 kHz, damping ratio 0.011) is unstable at
/// that step and the piston chatters off its seat in the fill-up, where it must stay shut;
/// with the option (`zetaPVlim`, `zetaMVlim` = 1) it stays on its seat and p2 does not move.
#[test]
fn contact_damping_keeps_an_explicit_importer_on_the_seat() {
    let stop = 0.05;
    let paper = common::euler::run(2e-6, 0.0, stop);
    assert!(paper.failed.is_none(), "{:?}", paper.failed);
    assert!(
        paper.max_stroke > 1e-7 && paper.p2_rise > 10.0,
        "without damping: stroke {:e} m, p2 rise {} Pa",
        paper.max_stroke,
        paper.p2_rise
    );
    let damped = common::euler::run(2e-6, 1.0, stop);
    assert!(
        damped.seated(),
        "{:?}, stroke {:e} m",
        damped.failed,
        damped.max_stroke
    );
    assert!(damped.p2_rise.abs() < 1e-6, "p2 rise {} Pa", damped.p2_rise);
    assert!((damped.reached - stop).abs() < 1e-9);
}

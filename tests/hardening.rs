//! Inputs, states and sequences that once hung, aborted or fooled the FMU: each gets a clear
//! answer within a second, never fmi2OK with a wrong or non-finite value.

mod common;

use common::master::{vr, Master};
use protection_valve::fmi::exports::*;
use protection_valve::fmi::fmustate::{deserialize, serialize};
use protection_valve::fmi::instance::Core;
use protection_valve::fmi::types::*;
use protection_valve::model::state::q;
use std::time::{Duration, Instant};

/// A running instance's core, as `fmi2GetFMUstate` copies it.
fn running_core() -> (Core, String) {
    let (inst, guid) = protection_valve::fmi::stepped_instance(0.1, 1.0);
    (inst.core.clone(), guid)
}

#[test]
fn forged_states_with_a_valid_checksum_are_refused_with_the_reason() {
    let (core, guid) = running_core();
    assert!(deserialize(&serialize(&core, &guid), &guid).is_ok());
    type Forge = fn(&mut Core);
    let forgeries: [(&str, Forge, &str); 7] = [
        (
            "step budget",
            |c| {
                if let Some(r) = c.model.running.as_mut() {
                    r.integrator.config.max_steps_per_call = u64::MAX;
                }
            },
            "solver settings",
        ),
        (
            "minimum step",
            |c| {
                if let Some(r) = c.model.running.as_mut() {
                    r.integrator.config.h_min_rel = 0.0;
                }
            },
            "solver settings",
        ),
        (
            "tolerance",
            |c| c.experiment.tolerance = 1e-300,
            "tolerance",
        ),
        ("gas constant", |c| c.model.params.R = -287.0, "parameter R"),
        (
            "negative mass",
            |c| {
                c.model.x[q::M2] = -1e-3;
            },
            "m2",
        ),
        ("clock", |c| c.time = 1.7e308, "inconsistent"),
        ("input", |c| c.model.inputs.d[0] = -1.0, "sigmaC"),
    ];
    for (what, forge, needle) in forgeries {
        let mut forged = core.clone();
        forge(&mut forged);
        let r = deserialize(&serialize(&forged, &guid), &guid);
        match r {
            Ok(_) => panic!("a forged {what} was accepted"),
            Err(e) => assert!(e.to_string().contains(needle), "{what}: {e}"),
        }
    }
}

fn fresh(name: &str, values: &[(u32, f64)]) -> Master {
    Master::start(name, 1e-6, 20.0, values)
}

/// CPU time of the calling thread: what a call costs, whatever else the machine runs (the
/// tests run side by side, and CI's machine may be busy).
fn thread_cpu() -> Duration {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: a valid timespec to write into; the clock id is a constant of the platform.
    let ok = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) } == 0;
    if ok {
        Duration::new(ts.tv_sec as u64, ts.tv_nsec as u32)
    } else {
        Duration::ZERO
    }
}

/// `f` answers within a second of work (times `PV_TIME_SCALE`, for instrumented builds such
/// as AddressSanitizer's, which run several times slower): the CPU time of this thread, so
/// that a loaded machine does not make a bounded call look slow; the wall time is printed.
fn quick<T>(what: &str, f: impl FnOnce() -> T) -> T {
    let scale: f64 = std::env::var("PV_TIME_SCALE")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1.0);
    let (t0, c0) = (Instant::now(), thread_cpu());
    let r = f();
    let (wall, cpu) = (t0.elapsed(), thread_cpu().saturating_sub(c0));
    println!("{what}: {cpu:?} of CPU time, {wall:?} of wall time");
    assert!(
        cpu < Duration::from_secs_f64(scale),
        "{what} took {cpu:?} of CPU time"
    );
    r
}

#[test]
fn volumes_no_real_valve_has_are_refused_at_initialisation() {
    let c = unsafe_instance();
    // SAFETY: c is live; arrays of the announced length.
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status::OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::OK);
        let vrs = [vr("V1"), vr("V2"), vr("V3")];
        let vals = [1e-12; 3];
        assert_eq!(
            fmi2SetReal(c, vrs.as_ptr(), 3, vals.as_ptr()),
            fmi2Status::OK
        );
        let s = quick("exit", || fmi2ExitInitializationMode(c));
        assert_eq!(s, fmi2Status::Error);
        fmi2FreeInstance(c);
    }
}

/// An instance with no logger, for the calls made here directly.
fn unsafe_instance() -> fmi2Component {
    let guid = std::ffi::CString::new(protection_valve::fmi::variables::guid(
        &protection_valve::fmi::variables::table(),
    ))
    .unwrap_or_default();
    let cb = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    // SAFETY: valid strings and callbacks during the call.
    let c = unsafe {
        fmi2Instantiate(
            c"hard".as_ptr(),
            FMI2_COSIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    c
}

/// The README's bound on one call's work: step attempts, accepted and rejected, the
/// look-ahead's retry included.
const MAX_ATTEMPTS_PER_CALL: i64 = 50_000;

#[test]
fn a_huge_step_without_a_stop_time_answers_within_a_second_and_the_work_bound() {
    // From the fill-up's start (the defaults), no stop time: nothing limits the look-ahead.
    let mut m = Master::start("huge", 1e-6, f64::INFINITY, &[]);
    let before = m.counters();
    let s = quick("doStep(0, 1e300)", || m.step(1e300));
    let after = m.counters();
    let attempts = (after[0] - before[0]) + (after[1] - before[1]);
    println!(
        "fmi2DoStep(0, 1e300): {attempts} step attempts; {}",
        m.log()
    );
    assert_eq!(s, fmi2Status::Discard, "{}", m.log());
    assert!(
        attempts <= MAX_ATTEMPTS_PER_CALL,
        "{attempts} step attempts in one call, at most {MAX_ATTEMPTS_PER_CALL} allowed"
    );
    // The whole budget is spent, to the attempt (so the bound, not something else, ended it).
    assert_eq!(attempts, MAX_ATTEMPTS_PER_CALL);
    let log = m.log();
    let line = log
        .lines()
        .find(|l| l.contains("not completed"))
        .unwrap_or_else(|| panic!("no Discard message: {log}"));
    assert!(line.contains("step 0 -> 1e300 s"), "{line}");
    assert!(
        line.contains(&format!("after {MAX_ATTEMPTS_PER_CALL} step attempts")),
        "{line}"
    );
    assert!(line.len() < 300, "an unreadable message: {line}");
    // Where the budget ran out, not the start of a retry with nothing left.
    assert!(!line.contains("gave up at t = 0 s"), "{line}");
    // The FMU stays at the start of the step, with finite values.
    assert_eq!(m.t, 0.0);
    let values = m.get(&[vr("p1"), vr("p2"), vr("T2")]);
    assert!(values.iter().all(|v| v.is_finite()), "{values:?}");
}

/// The solver counters after `h` of the fill-up at `tolerance`, the status of
/// `fmi2SetupExperiment` and its Warning messages.
fn run_at_tolerance(tolerance: f64, h: f64) -> ([i64; 5], fmi2Status, Vec<String>) {
    let (mut m, setup) = Master::initialising("tolerance", tolerance);
    assert_eq!(m.exit_initialization(), fmi2Status::OK, "{}", m.log());
    let s = quick("a step at the clamped tolerance", || m.step(h));
    assert_eq!(s, fmi2Status::OK, "{}", m.log());
    (m.counters(), setup, m.logged_with(fmi2Status::Warning))
}

#[test]
fn an_absurd_tolerance_is_clamped_with_a_warning() {
    // (tolerance, the bound it is clamped to, the bound's neighbour, the step)
    for (absurd, bound, other, h) in [(1e-300, 1e-12, 1e-11, 1e-2), (0.5, 1e-2, 1e-3, 1.0)] {
        let (clamped, status, warnings) = run_at_tolerance(absurd, h);
        assert_eq!(status, fmi2Status::Warning, "tolerance {absurd}");
        assert!(
            warnings
                .iter()
                .any(|w| w.contains("tolerance") && w.contains(&format!("taken as {bound:e}"))),
            "tolerance {absurd}: {warnings:?}"
        );
        // Clamped means run at the bound: the same work to the last step...
        let (at_bound, status, warnings) = run_at_tolerance(bound, h);
        assert_eq!(status, fmi2Status::OK, "{warnings:?}");
        assert_eq!(clamped, at_bound, "tolerance {absurd} against {bound}");
        // ...which a different tolerance does not give: the comparison sees a difference.
        let (near, _, _) = run_at_tolerance(other, h);
        assert_ne!(clamped, near, "tolerance {absurd} against {other}");
    }
}

/// The answer the README promises for a value that is not finite: fmi2Error, a message with
/// the error status naming the variable, and never the value with fmi2OK.
fn answers_not_finite(status: fmi2Status, errors: &[String], name: &str) -> Result<(), String> {
    if status != fmi2Status::Error {
        return Err(format!("{status:?} instead of Error"));
    }
    if !errors.iter().any(|e| e.contains(name)) {
        return Err(format!("no error message names {name}: {errors:?}"));
    }
    Ok(())
}

#[test]
fn a_value_that_is_not_finite_is_an_error_naming_it() {
    let (m, setup) = Master::initialising("not-finite", 1e-6);
    assert_eq!(setup, fmi2Status::OK);
    // No output chamber: T2 = p2*V2/(m2*R) is 0/0 before initialisation.
    assert_eq!(m.set(&[(vr("V2"), 0.0)]), fmi2Status::OK, "{}", m.log());
    let (s, out) = m.try_get(&[vr("T2")]);
    let errors = m.logged_with(fmi2Status::Error);
    assert_eq!(answers_not_finite(s, &errors, "T2"), Ok(()), "{}", out[0]);
    // The check fails on the answers it exists to catch.
    let nan_with_ok = answers_not_finite(fmi2Status::OK, &[], "T2");
    let unnamed = answers_not_finite(fmi2Status::Error, &["internal error".into()], "T2");
    assert!(nan_with_ok.is_err() && unnamed.is_err());
    // An environment pressure that would give an infinite exhaust flow is refused.
    let m = fresh("penv", &[]);
    assert_eq!(m.set(&[(vr("penv"), 1e160)]), fmi2Status::Discard);
    assert!(m.get(&[vr("sigmaMVexh")])[0].is_finite());
}

#[test]
fn an_absurd_element_count_is_an_error_not_an_abort() {
    let m = fresh("nvr", &[]);
    let c = m.component();
    let vrs = [vr("p1")];
    let mut out = [0.0];
    // SAFETY: the count is refused before either array is read.
    unsafe {
        let n = 1usize << 40;
        assert_eq!(
            fmi2GetReal(c, vrs.as_ptr(), n, out.as_mut_ptr()),
            fmi2Status::Error
        );
    }
    assert!(m.logged("at most"), "{}", m.log());
}

#[test]
fn a_step_that_does_not_move_the_clock_is_an_error() {
    for (start, h) in [(1.7e308, 1.7e308), (1e17, 1.0)] {
        let c = unsafe_instance();
        // SAFETY: c is live.
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(c, 0, 0.0, start, 0, 0.0),
                fmi2Status::OK
            );
            assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::OK);
            assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::OK);
            assert_eq!(
                fmi2DoStep(c, start, h, 1),
                fmi2Status::Error,
                "t = {start}, h = {h}"
            );
            let mut t = 0.0;
            fmi2FreeInstance(c);
            let _ = &mut t;
        }
    }
}

#[test]
fn an_unknown_log_category_is_a_warning_and_the_rest_are_set() {
    let mut m = fresh("categories", &[]);
    let c = m.component();
    let names = [c"logEvents".as_ptr(), c"logNoSuchThing".as_ptr()];
    // SAFETY: two valid C strings.
    let s = unsafe { fmi2SetDebugLogging(c, 1, 2, names.as_ptr()) };
    assert_eq!(s, fmi2Status::Warning);
    assert!(m.logged("logNoSuchThing"), "{}", m.log());
    // Not in the error state, and logEvents is on: the opening is logged.
    assert_eq!(m.step(1.0), fmi2Status::OK, "{}", m.log());
    assert!(m.logged("xPV = 0"), "{}", m.log());
}

#[test]
fn reset_restores_the_logging_of_instantiation() {
    let mut m = fresh("reset-logging", &[]);
    m.log_all();
    let c = m.component();
    // SAFETY: c is live.
    unsafe {
        assert_eq!(fmi2Reset(c), fmi2Status::OK);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status::OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::OK);
    }
    let before = m.log().len();
    m.t = 0.0;
    assert_eq!(m.step(1.0), fmi2Status::OK);
    assert_eq!(
        m.log().len(),
        before,
        "debug lines after fmi2Reset: {}",
        m.log()
    );
}

/// What the re-entrant logger saw: the status and value of its own fmi2GetReal.
static REENTRANT: std::sync::Mutex<Vec<(fmi2Status, f64)>> = std::sync::Mutex::new(Vec::new());

/// A logger that calls back into the instance that logs, as an importer that reads values
/// when a message arrives does. Its environment is a cell holding the instance, filled in
/// after fmi2Instantiate. The FMU sends messages only after it has let go of the instance, so
/// this is no aliasing.
unsafe extern "C" fn reentrant_logger(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    _status: std::ffi::c_int,
    _category: fmi2String,
    _message: fmi2String,
    _text: *const std::ffi::c_char,
) {
    // SAFETY: env is the cell made in the test, alive while the instance is.
    let c = unsafe { (*env.cast::<std::cell::Cell<fmi2Component>>()).get() };
    if c.is_null() {
        return;
    }
    let vrs = [vr("p1")];
    let mut out = [0.0];
    // SAFETY: c is the live instance.
    let s = unsafe { fmi2GetReal(c, vrs.as_ptr(), 1, out.as_mut_ptr()) };
    if let Ok(mut r) = REENTRANT.lock() {
        r.push((s, out[0]));
    }
}

#[test]
fn a_logger_may_call_back_into_the_instance() {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        std::ffi::c_int,
        fmi2String,
        fmi2String,
        *const std::ffi::c_char,
    );
    type Variadic = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        std::ffi::c_int,
        fmi2String,
        fmi2String,
        ...
    );
    let guid = std::ffi::CString::new(protection_valve::fmi::variables::guid(
        &protection_valve::fmi::variables::table(),
    ))
    .unwrap_or_default();
    let cell = Box::new(std::cell::Cell::new(
        std::ptr::null_mut::<std::ffi::c_void>(),
    ));
    // SAFETY: see the logger in tests/common/master.rs for the variadic/fixed ABI.
    let logger = Some(unsafe { std::mem::transmute::<Fixed, Variadic>(reentrant_logger) });
    let cb = fmi2CallbackFunctions {
        logger,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: (&*cell as *const std::cell::Cell<fmi2Component>)
            .cast_mut()
            .cast(),
    };
    // SAFETY: valid strings and callbacks during the calls; c is live until freed.
    unsafe {
        let c = fmi2Instantiate(
            c"re".as_ptr(),
            FMI2_COSIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        cell.set(c);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status::OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::OK);
        // A call that logs (an unknown category: a Warning), and one with debug logging on.
        let names = [c"logNothing".as_ptr()];
        assert_eq!(
            fmi2SetDebugLogging(c, 1, 1, names.as_ptr()),
            fmi2Status::Warning
        );
        assert_eq!(
            fmi2SetDebugLogging(c, 1, 0, std::ptr::null()),
            fmi2Status::OK
        );
        assert_eq!(fmi2DoStep(c, 0.0, 1.0, 1), fmi2Status::OK);
        fmi2FreeInstance(c);
    }
    let seen = REENTRANT.lock().map(|r| r.clone()).unwrap_or_default();
    assert!(seen.len() >= 2, "{seen:?}");
    assert!(
        seen.iter().all(|(s, p1)| *s == fmi2Status::OK && *p1 > 7e5),
        "{seen:?}"
    );
}

#[test]
fn a_circuit_port_other_than_by_flow_or_by_pressure_is_refused_at_initialisation() {
    let (m, _) = Master::initialising("port-kind", 1e-6);
    assert_eq!(m.set(&[(vr("circuitPort"), 1.5)]), fmi2Status::OK);
    assert_eq!(m.exit_initialization(), fmi2Status::Error);
    let errors = m.logged_with(fmi2Status::Error);
    assert!(
        errors
            .iter()
            .any(|e| e.contains("circuitPort = 1.5") && e.contains("by pressure")),
        "{errors:?}"
    );
}

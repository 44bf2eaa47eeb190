//! Inputs, states and sequences that once hung, aborted or fooled the FMU: each gets a clear
//! answer within a second, never OK with a wrong or non-finite value. The cases through the
//! C API run in both standards, over the faces of the shell's conformance tests.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

#[path = "common/valve_faces.rs"]
mod fmu;

// What the conformance tests' faces need of their shared helpers is used here in part.
#[macro_use]
#[allow(dead_code)]
#[path = "../shell/conformance/support.rs"]
mod support;
#[allow(dead_code)]
#[path = "../shell/conformance/api.rs"]
mod api;
#[path = "../shell/conformance/fmi2.rs"]
mod fmi2;
#[path = "../shell/conformance/fmi3.rs"]
mod fmi3;

use api::{Api, Instance, Kind, LOG};
use fmi2::Fmi2;
use fmi3::Fmi3;
use fmi_shell::Status;
use protection_valve::fmi::fmustate::{deserialize, serialize};
use protection_valve::fmi::instance::Core;
use protection_valve::fmi::variables::{self, Counter, VarType};
use protection_valve::model::state::q;
use std::marker::PhantomData;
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
                c.model.settle();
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

/// The value reference of a variable by name and type.
fn vr_of(name: &str, ty: VarType) -> u32 {
    variables::table()
        .iter()
        .find(|v| v.name == name && v.ty == ty)
        .map(|v| v.vr)
        .unwrap_or_else(|| panic!("no {ty:?} variable {name}"))
}

fn vr(name: &str) -> u32 {
    vr_of(name, VarType::Real)
}

/// One co-simulation instance of the standard `A`, driven through the C API as an importer
/// does; its messages are the log's under its name.
struct Run<A: Api> {
    c: Instance,
    name: String,
    /// the importer's clock: the last communication point reached
    t: f64,
    face: PhantomData<A>,
}

impl<A: Api> Run<A> {
    /// Instantiated with debug logging off, as most importers start.
    fn instantiated(name: &str) -> Self {
        let c = support::instantiate_logging::<A>(name, Kind::CoSimulation, 0);
        assert!(!c.is_null(), "{name}: no instance");
        Run {
            c,
            name: support::named::<A>(name),
            t: 0.0,
            face: PhantomData,
        }
    }

    /// In Initialization Mode with `tolerance`, from 0, no stop time; the status of entering.
    fn initialising(name: &str, tolerance: f64) -> (Self, Status) {
        Self::initialising_from(name, tolerance, 0.0)
    }

    fn initialising_from(name: &str, tolerance: f64, start: f64) -> (Self, Status) {
        let mut r = Self::instantiated(name);
        // SAFETY: a live instance.
        let s = unsafe { A::enter_initialization(r.c, Some(tolerance), start, None) };
        r.t = start;
        (r, s)
    }

    /// Initialised with `values` set in Initialization Mode.
    fn start(name: &str, tolerance: f64, values: &[(u32, f64)]) -> Self {
        let (r, s) = Self::initialising(name, tolerance);
        assert_eq!(s, Status::Ok, "{}", r.log());
        assert_eq!(r.set(values), Status::Ok, "{}", r.log());
        assert_eq!(r.exit_initialization(), Status::Ok, "{}", r.log());
        r
    }

    fn exit_initialization(&self) -> Status {
        // SAFETY: a live instance.
        unsafe { A::exit_initialization(self.c) }
    }

    fn set(&self, values: &[(u32, f64)]) -> Status {
        let vrs: Vec<u32> = values.iter().map(|v| v.0).collect();
        let vals: Vec<f64> = values.iter().map(|v| v.1).collect();
        // SAFETY: arrays of the announced length.
        unsafe { A::set_real(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }

    fn try_get(&self, vrs: &[u32]) -> (Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of the announced length.
        let s = unsafe { A::get_real(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }

    fn get(&self, vrs: &[u32]) -> Vec<f64> {
        let (s, out) = self.try_get(vrs);
        assert_eq!(s, Status::Ok, "{}", self.log());
        out
    }

    /// A step of `h` from the importer's clock, which moves on when it succeeds.
    fn step(&mut self, h: f64) -> Status {
        // SAFETY: a live instance.
        let s = unsafe { A::do_step(self.c, self.t, h, 1) };
        if s == Status::Ok {
            self.t += h;
        }
        s
    }

    /// The solver counters (Integer variables).
    fn counters(&self) -> [i64; 5] {
        let vrs = Counter::ALL.map(|c| vr_of(c.name(), VarType::Integer));
        let mut v = [0i32; 5];
        // SAFETY: arrays of five.
        let s = unsafe { A::get_integer(self.c, vrs.as_ptr(), 5, v.as_mut_ptr()) };
        assert_eq!(s, Status::Ok, "{}", self.log());
        v.map(i64::from)
    }

    /// Debug logging on, every category.
    fn log_all(&self) {
        // SAFETY: a live instance; no category list.
        let s = unsafe { A::set_debug_logging(self.c, 1, 0, std::ptr::null()) };
        assert_eq!(s, Status::Ok);
    }

    /// The texts this instance logged with `status`, or every text.
    fn messages(&self, status: Option<Status>) -> Vec<String> {
        LOG.lock()
            .map(|l| {
                l.iter()
                    .filter(|m| m.0 == self.name)
                    .filter(|m| status.is_none_or(|s| api::status(m.1) == s))
                    .map(|m| m.3.clone())
                    .collect()
            })
            .unwrap_or_default()
    }

    fn logged_with(&self, status: Status) -> Vec<String> {
        self.messages(Some(status))
    }

    fn log(&self) -> String {
        self.messages(None).join("\n")
    }

    fn logged(&self, needle: &str) -> bool {
        self.messages(None).iter().any(|m| m.contains(needle))
    }
}

impl<A: Api> Drop for Run<A> {
    fn drop(&mut self) {
        // SAFETY: the instance is live until here.
        unsafe { A::free(self.c) }
    }
}

both! {
fn volumes_no_real_valve_has_are_refused_at_initialisation<A: Api>() {
    let (r, s) = Run::<A>::initialising("volumes", 1e-6);
    assert_eq!(s, Status::Ok);
    let tiny = [(vr("V1"), 1e-12), (vr("V2"), 1e-12), (vr("V3"), 1e-12)];
    assert_eq!(r.set(&tiny), Status::Ok);
    let s = quick("exit", || r.exit_initialization());
    assert_eq!(s, Status::Error);
    assert!(r.logged("V1"), "{}", r.log());
}
}

/// The user guide's bound on one call's work: step attempts, accepted and rejected, the
/// look-ahead's retry included.
const MAX_ATTEMPTS_PER_CALL: i64 = 50_000;

both! {
fn a_huge_step_without_a_stop_time_answers_within_a_second_and_the_work_bound<A: Api>() {
    // From the fill-up's start (the defaults), no stop time: nothing limits the look-ahead.
    let mut m = Run::<A>::start("huge", 1e-6, &[]);
    let before = m.counters();
    let s = quick("doStep(0, 1e300)", || m.step(1e300));
    let after = m.counters();
    let attempts = (after[0] - before[0]) + (after[1] - before[1]);
    println!("{}DoStep(0, 1e300): {attempts} step attempts; {}", A::PREFIX, m.log());
    assert_eq!(s, Status::Discard, "{}", m.log());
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
    // SAFETY: a live instance.
    assert_eq!(unsafe { A::time(m.c) }, Some(0.0));
    let values = m.get(&[vr("p1"), vr("p2"), vr("T2")]);
    assert!(values.iter().all(|v| v.is_finite()), "{values:?}");
}
}

/// The solver counters after `h` of the fill-up at `tolerance`, the status of entering
/// Initialization Mode with it and its Warning messages.
fn run_at_tolerance<A: Api>(tolerance: f64, h: f64) -> ([i64; 5], Status, Vec<String>) {
    let (mut m, setup) = Run::<A>::initialising(&format!("tolerance-{tolerance:e}"), tolerance);
    assert_eq!(m.exit_initialization(), Status::Ok, "{}", m.log());
    let s = quick("a step at the clamped tolerance", || m.step(h));
    assert_eq!(s, Status::Ok, "{}", m.log());
    (m.counters(), setup, m.logged_with(Status::Warning))
}

both! {
fn an_absurd_tolerance_is_clamped_with_a_warning<A: Api>() {
    // (tolerance, the bound it is clamped to, the bound's neighbour, the step)
    for (absurd, bound, other, h) in [(1e-300, 1e-12, 1e-11, 1e-2), (0.5, 1e-2, 1e-3, 1.0)] {
        let (clamped, status, warnings) = run_at_tolerance::<A>(absurd, h);
        assert_eq!(status, Status::Warning, "tolerance {absurd}");
        assert!(
            warnings
                .iter()
                .any(|w| w.contains("tolerance") && w.contains(&format!("taken as {bound:e}"))),
            "tolerance {absurd}: {warnings:?}"
        );
        // Clamped means run at the bound: the same work to the last step...
        let (at_bound, status, warnings) = run_at_tolerance::<A>(bound, h);
        assert_eq!(status, Status::Ok, "{warnings:?}");
        assert_eq!(clamped, at_bound, "tolerance {absurd} against {bound}");
        // ...which a different tolerance does not give: the comparison sees a difference.
        let (near, _, _) = run_at_tolerance::<A>(other, h);
        assert_ne!(clamped, near, "tolerance {absurd} against {other}");
    }
}
}

/// The answer the user guide promises for a value that is not finite: an error, a message with
/// the error status naming the variable, and never the value with OK.
fn answers_not_finite(status: Status, errors: &[String], name: &str) -> Result<(), String> {
    if status != Status::Error {
        return Err(format!("{status:?} instead of Error"));
    }
    if !errors.iter().any(|e| e.contains(name)) {
        return Err(format!("no error message names {name}: {errors:?}"));
    }
    Ok(())
}

both! {
fn a_value_that_is_not_finite_is_an_error_naming_it<A: Api>() {
    let (m, setup) = Run::<A>::initialising("not-finite", 1e-6);
    assert_eq!(setup, Status::Ok);
    // No output chamber: T2 = p2*V2/(m2*R) is 0/0 before initialisation.
    assert_eq!(m.set(&[(vr("V2"), 0.0)]), Status::Ok, "{}", m.log());
    let (s, out) = m.try_get(&[vr("T2")]);
    let errors = m.logged_with(Status::Error);
    assert_eq!(answers_not_finite(s, &errors, "T2"), Ok(()), "{}", out[0]);
    // The check fails on the answers it exists to catch.
    let nan_with_ok = answers_not_finite(Status::Ok, &[], "T2");
    let unnamed = answers_not_finite(Status::Error, &["internal error".into()], "T2");
    assert!(nan_with_ok.is_err() && unnamed.is_err());
    // An environment pressure that would give an infinite exhaust flow is refused.
    let m = Run::<A>::start("penv", 1e-6, &[]);
    assert_eq!(m.set(&[(vr("penv"), 1e160)]), Status::Discard);
    assert!(m.get(&[vr("sigmaMVexh")])[0].is_finite());
}
}

both! {
fn an_absurd_element_count_is_an_error_not_an_abort<A: Api>() {
    let m = Run::<A>::start("nvr", 1e-6, &[]);
    let vrs = [vr("p1")];
    let mut out = [0.0];
    // SAFETY: the count is refused before either array is read.
    let s = unsafe { A::get_real(m.c, vrs.as_ptr(), 1usize << 40, out.as_mut_ptr()) };
    assert_eq!(s, Status::Error);
    assert!(m.logged("at most"), "{}", m.log());
}
}

both! {
fn a_step_that_does_not_move_the_clock_is_an_error<A: Api>() {
    for (start, h) in [(1.7e308, 1.7e308), (1e17, 1.0)] {
        let (mut m, s) = Run::<A>::initialising_from(&format!("clock-{start:e}"), 1e-6, start);
        assert_eq!(s, Status::Ok);
        assert_eq!(m.exit_initialization(), Status::Ok);
        assert_eq!(m.step(h), Status::Error, "t = {start}, h = {h}");
    }
}
}

both! {
fn an_unknown_log_category_is_a_warning_and_the_rest_are_set<A: Api>() {
    let mut m = Run::<A>::start("categories", 1e-6, &[]);
    let names = [c"logEvents".as_ptr(), c"logNoSuchThing".as_ptr()];
    // SAFETY: two valid C strings.
    let s = unsafe { A::set_debug_logging(m.c, 1, 2, names.as_ptr()) };
    assert_eq!(s, Status::Warning);
    assert!(m.logged("logNoSuchThing"), "{}", m.log());
    // Not in the error state, and logEvents is on: the opening is logged.
    assert_eq!(m.step(1.0), Status::Ok, "{}", m.log());
    assert!(m.logged("xPV = 0"), "{}", m.log());
}
}

both! {
fn reset_restores_the_logging_of_instantiation<A: Api>() {
    let mut m = Run::<A>::start("reset-logging", 1e-6, &[]);
    m.log_all();
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(A::reset(m.c), Status::Ok);
        assert_eq!(A::enter_initialization(m.c, None, 0.0, None), Status::Ok);
    }
    assert_eq!(m.exit_initialization(), Status::Ok);
    let before = m.log().len();
    m.t = 0.0;
    assert_eq!(m.step(1.0), Status::Ok);
    assert_eq!(m.log().len(), before, "debug lines after the reset: {}", m.log());
}
}

/// What the re-entrant logger saw: the status and value of its own read of `p1`.
static REENTRANT: std::sync::Mutex<Vec<(&str, Status, f64)>> = std::sync::Mutex::new(Vec::new());

/// The importer's answer to a message: it reads `p1` from the instance that logs. The FMU
/// sends messages only after it has let go of the instance, so this is no aliasing.
fn reenter<A: Api>(c: Instance) {
    let vrs = [vr("p1")];
    let mut out = [0.0];
    // SAFETY: c is the live instance that logs.
    let s = unsafe { A::get_real(c, vrs.as_ptr(), 1, out.as_mut_ptr()) };
    if let Ok(mut r) = REENTRANT.lock() {
        r.push((A::PREFIX, s, out[0]));
    }
}

both! {
fn a_logger_may_call_back_into_the_instance<A: Api>() {
    let mut m = Run::<A>::instantiated("re");
    api::on_message(m.name.clone(), m.c, reenter::<A>);
    // SAFETY: a live instance; one valid C string.
    unsafe {
        assert_eq!(A::enter_initialization(m.c, None, 0.0, None), Status::Ok);
        assert_eq!(m.exit_initialization(), Status::Ok);
        // A call that logs (an unknown category: a Warning), and one with debug logging on.
        let names = [c"logNothing".as_ptr()];
        assert_eq!(A::set_debug_logging(m.c, 1, 1, names.as_ptr()), Status::Warning);
        assert_eq!(A::set_debug_logging(m.c, 1, 0, std::ptr::null()), Status::Ok);
    }
    assert_eq!(m.step(1.0), Status::Ok);
    let seen: Vec<_> = REENTRANT
        .lock()
        .map(|r| r.iter().filter(|e| e.0 == A::PREFIX).cloned().collect())
        .unwrap_or_default();
    assert!(seen.len() >= 2, "{seen:?}");
    assert!(
        seen.iter().all(|(_, s, p1)| *s == Status::Ok && *p1 > 7e5),
        "{seen:?}"
    );
}
}

both! {
/// `circuitPort` is an Integer (INTERFACE.md): a value other than 1 or 2 is refused when it
/// is set, alone and with Discard, and the port keeps its kind; it is no Real.
fn a_circuit_port_other_than_by_flow_or_by_pressure_is_refused_when_set<A: Api>() {
    let (m, _) = Run::<A>::initialising("port-kind", 1e-6);
    let port = vr_of("circuitPort", VarType::Integer);
    // SAFETY: a live instance; arrays of the announced length.
    unsafe {
        assert_eq!(A::set_integer(m.c, [port].as_ptr(), 1, [3].as_ptr()), Status::Discard);
        let mut kind = 0;
        assert_eq!(A::get_integer(m.c, [port].as_ptr(), 1, &mut kind), Status::Ok);
        assert_eq!(kind, 1);
        assert_eq!(A::set_integer(m.c, [port].as_ptr(), 1, [2].as_ptr()), Status::Ok);
        assert_eq!(A::get_integer(m.c, [port].as_ptr(), 1, &mut kind), Status::Ok);
        assert_eq!(kind, 2);
    }
    let discarded = m.logged_with(Status::Discard);
    assert!(
        discarded.iter().any(|e| e.contains("circuitPort = 3 must be <= 2")),
        "{discarded:?}"
    );
    assert_eq!(m.exit_initialization(), Status::Ok);
    assert_eq!(m.set(&[(port, 1.0)]), Status::Error);
}
}

both! {
/// An FMU state saved by the binaries before `circuitPort` became an Integer (commit
/// 65dfbe3, an instance stepped to 0.1 s) belongs to another GUID and an older format: it is
/// refused with the first reason found, the format version.
fn a_state_saved_before_the_integer_port_is_refused<A: Api>() {
    let bytes = include_bytes!("fixtures/valve-state-65dfbe3.bin");
    let m = Run::<A>::start("old-state", 1e-6, &[]);
    let mut state: api::State = std::ptr::null_mut();
    // SAFETY: a live instance; the buffer holds the bytes announced.
    let s = unsafe { A::deserialize(m.c, bytes.as_ptr(), bytes.len(), &mut state) };
    assert_eq!(s, Status::Error);
    assert!(state.is_null());
    let errors = m.logged_with(Status::Error);
    assert!(
        errors.iter().any(|e| e.contains("serialised state has format version 7, this FMU reads version 8")),
        "{errors:?}"
    );
}
}

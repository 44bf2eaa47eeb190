// The FMI C API as the conformance tests call it, one trait over both standards: each
// standard's face maps these calls to its own functions, so a test is written once.

use fmi_shell::Status;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::Mutex;

pub type Instance = *mut c_void;
pub type State = *mut c_void;

/// The interface an instance is made for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    CoSimulation,
    ModelExchange,
}

/// One message the FMU logged: the instance's name, the status code, the category, the text.
pub type Message = (String, c_int, String, String);

pub static LOG: Mutex<Vec<Message>> = Mutex::new(Vec::new());

/// What an importer does when an instance logs: a function called back with the instance,
/// by instance name (the test of a logger that calls into the FMU).
pub type Hook = fn(Instance);

pub static HOOKS: Mutex<Vec<(String, usize, Hook)>> = Mutex::new(Vec::new());

/// Call `hook` with `c` whenever the instance `name` logs (for an FMU's own tests: the
/// conformance tests do not).
#[allow(dead_code)]
pub fn on_message(name: String, c: Instance, hook: Hook) {
    if let Ok(mut h) = HOOKS.lock() {
        h.push((name, c as usize, hook));
    }
}

pub fn record(name: String, status: c_int, category: String, text: String) {
    let hook = HOOKS.lock().ok().and_then(|h| {
        h.iter()
            .find(|(n, _, _)| *n == name)
            .map(|(_, c, f)| (*c, *f))
    });
    if let Ok(mut l) = LOG.lock() {
        l.push((name, status, category, text));
    }
    // Outside both locks: the hook calls into the instance, which may log again.
    if let Some((c, f)) = hook {
        f(c as Instance);
    }
}

/// A C string the FMU passed, as Rust text.
///
/// # Safety
/// `p` is NULL or NUL-terminated and valid for the call.
pub unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        return String::new();
    }
    // SAFETY: the caller's contract.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

/// Whether the instance `name` logged a message containing `needle`.
pub fn logged_by(name: &str, needle: &str) -> bool {
    LOG.lock()
        .map(|l| l.iter().any(|m| m.0 == name && m.3.contains(needle)))
        .unwrap_or(false)
}

/// A status code of either standard's C enum (both give the five the same codes).
pub fn status(code: c_int) -> Status {
    match code {
        0 => Status::Ok,
        1 => Status::Warning,
        2 => Status::Discard,
        3 => Status::Error,
        _ => Status::Fatal,
    }
}

/// One standard's C API over the FMU under test. Pointers are raw so that tests can pass
/// NULL and lengths that disagree with the arrays; value counts are the value references'.
///
/// # Safety
/// Every function has the pointer contract of the standard's function it calls.
#[allow(clippy::missing_safety_doc, clippy::too_many_arguments)]
pub trait Api {
    /// The prefix of the standard's function names, which the FMU's messages use.
    const PREFIX: &'static str;
    /// What `fmiXGetVersion` returns.
    const VERSION: &'static str;
    /// The model-exchange functions by name, in the order of [`model_exchange_call`].
    ///
    /// [`model_exchange_call`]: super::tests::model_exchange_call
    const MODEL_EXCHANGE_CALLS: [&'static str; 10];
    /// What the refusal of a model-exchange instance of a co-simulation-only FMU says.
    const NO_MODEL_EXCHANGE: &'static str;
    /// How many calls of its own, which the other standard lacks, [`Api::own_call`] makes.
    const OWN_CALLS: u64;

    /// Instantiate with the test logger, a name and callbacks that the importer frees right
    /// after the call (as the FMU Compliance Checker does), and `loggingOn` as given (any
    /// byte: an importer's true need not be 1).
    unsafe fn instantiate(name: &str, kind: Kind, token: &CStr, logging_on: u8) -> Instance;
    unsafe fn free(c: Instance);
    fn version() -> String;
    unsafe fn set_debug_logging(
        c: Instance,
        on: u8,
        n: usize,
        categories: *const *const c_char,
    ) -> Status;
    /// Into Initialization Mode with the experiment (FMI 2.0: fmi2SetupExperiment first).
    unsafe fn enter_initialization(
        c: Instance,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status;
    unsafe fn exit_initialization(c: Instance) -> Status;
    /// A step; `no_prior` is the standard's boolean as the importer passes it (any byte).
    unsafe fn do_step(c: Instance, t: f64, h: f64, no_prior: u8) -> Status;
    /// The instance's time where the standard can tell it (FMI 2.0: the last successful time
    /// of the status query; FMI 3.0: the independent variable).
    unsafe fn time(c: Instance) -> Option<f64>;
    unsafe fn terminate(c: Instance) -> Status;
    unsafe fn reset(c: Instance) -> Status;
    unsafe fn get_real(c: Instance, vr: *const u32, n: usize, v: *mut f64) -> Status;
    unsafe fn set_real(c: Instance, vr: *const u32, n: usize, v: *const f64) -> Status;
    unsafe fn get_integer(c: Instance, vr: *const u32, n: usize, v: *mut i32) -> Status;
    /// fmi2SetInteger, fmi3SetInt32.
    unsafe fn set_integer(c: Instance, vr: *const u32, n: usize, v: *const i32) -> Status;
    /// Enumerations: fmi2GetInteger (widened), fmi3GetInt64.
    unsafe fn get_enumeration(c: Instance, vr: *const u32, n: usize, v: *mut i64) -> Status;
    /// Enumerations: fmi2SetInteger (a value outside 32 bits as i32::MAX), fmi3SetInt64.
    unsafe fn set_enumeration(c: Instance, vr: *const u32, n: usize, v: *const i64) -> Status;
    /// Booleans, each as the standard's own type holds it: 0 false, anything else true
    /// (`fmi2Boolean` a C int, `fmi3Boolean` a byte).
    unsafe fn get_boolean(c: Instance, vr: *const u32, n: usize, v: *mut i32) -> Status;
    unsafe fn set_boolean(c: Instance, vr: *const u32, n: usize, v: *const i32) -> Status;
    unsafe fn get_state(c: Instance, s: *mut State) -> Status;
    unsafe fn set_state(c: Instance, s: State) -> Status;
    unsafe fn free_state(c: Instance, s: *mut State) -> Status;
    unsafe fn serialized_size(c: Instance, s: State, size: *mut usize) -> Status;
    unsafe fn serialize(c: Instance, s: State, bytes: *mut u8, size: usize) -> Status;
    unsafe fn deserialize(c: Instance, bytes: *const u8, size: usize, s: *mut State) -> Status;
    /// Directional derivatives; the seed has one value a known, the result one an unknown.
    unsafe fn directional(
        c: Instance,
        unknowns: *const u32,
        n_unknowns: usize,
        knowns: *const u32,
        n_knowns: usize,
        seed: *const f64,
        sensitivity: *mut f64,
    ) -> Status;
    unsafe fn output_derivatives(
        c: Instance,
        vr: *const u32,
        n: usize,
        orders: *const i32,
        v: *mut f64,
    ) -> Status;

    unsafe fn enter_event_mode(c: Instance) -> Status;
    /// fmi2NewDiscreteStates or fmi3UpdateDiscreteStates.
    unsafe fn update_discrete_states(c: Instance) -> Status;
    unsafe fn enter_continuous_time_mode(c: Instance) -> Status;
    unsafe fn set_time(c: Instance, t: f64) -> Status;
    unsafe fn get_continuous_states(c: Instance, x: *mut f64, n: usize) -> Status;
    unsafe fn set_continuous_states(c: Instance, x: *const f64, n: usize) -> Status;
    unsafe fn get_derivatives(c: Instance, dx: *mut f64, n: usize) -> Status;
    unsafe fn get_event_indicators(c: Instance, z: *mut f64, n: usize) -> Status;
    unsafe fn get_nominals(c: Instance, x: *mut f64, n: usize) -> Status;
    unsafe fn completed_integrator_step(c: Instance) -> Status;

    /// The standard's own call `k` (below [`Api::OWN_CALLS`]), with arguments drawn from
    /// `word`, for the random sequences.
    unsafe fn own_call(c: Instance, k: u64, word: u64) -> Status;
    /// The checks of the calls only this standard has, on NULL pointers and bad arguments.
    fn own_checks();
}

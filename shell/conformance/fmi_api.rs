// The C boundary of an FMU of the shell, called from Rust: included by each FMU's
// `tests/fmi_api.rs`, which defines `mod fmu` (its exports, its `Model`, a Real output
// `OUTPUT` that a step moves, and the inputs `DRIVE` that make it move). NULL pointers,
// zero-length arrays, odd booleans, callbacks and names freed by the importer right after
// fmi2Instantiate, FMU states, random call sequences and (with the `panic-injection`
// feature) a panic inside a call.

use fmi_shell::fmi2::types::*;
use fmi_shell::Model;
use fmu::exports::*;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;

static LOG: Mutex<Vec<(String, c_int, String, String)>> = Mutex::new(Vec::new());

/// The logger as the FMU calls it: `logger(env, name, status, category, "%s", text)`. Rust
/// cannot define a variadic function; on x86-64 a fixed-argument callee with these pointer
/// arguments is ABI-compatible with the variadic call, which is how C importers see it too.
unsafe extern "C" fn logger_fixed(
    _env: fmi2ComponentEnvironment,
    name: fmi2String,
    status: c_int,
    category: fmi2String,
    message: fmi2String,
    text: *const c_char,
) {
    let s = |p: *const c_char| {
        // SAFETY: the FMU passes NUL-terminated strings valid during the callback.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    };
    assert_eq!(s(message), "%s");
    if let Ok(mut l) = LOG.lock() {
        l.push((s(name), status, s(category), s(text)));
    }
}

type Fixed = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    c_int,
    fmi2String,
    fmi2String,
    *const c_char,
);

fn logger() -> fmi2CallbackLogger {
    // SAFETY: see logger_fixed.
    Some(unsafe { std::mem::transmute::<Fixed, LoggerFn>(logger_fixed) })
}

type LoggerFn =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, c_int, fmi2String, fmi2String, ...);

fn logged(needle: &str) -> bool {
    LOG.lock()
        .map(|l| l.iter().any(|m| m.3.contains(needle)))
        .unwrap_or(false)
}

/// Whether the instance `name` logged a message containing `needle`.
fn logged_by(name: &str, needle: &str) -> bool {
    LOG.lock()
        .map(|l| l.iter().any(|m| m.0 == name && m.3.contains(needle)))
        .unwrap_or(false)
}

fn guid() -> CString {
    CString::new(fmi_shell::variable::guid(&fmu::Model::variables())).unwrap_or_default()
}

/// Initialise `c` with the FMU's defaults and the inputs `fmu::DRIVE` sets.
unsafe fn initialise(c: fmi2Component) {
    // SAFETY: c is a live instance; the arrays hold one element each.
    unsafe {
        fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(c);
        for (vr, v) in fmu::DRIVE {
            fmi2SetReal(c, [*vr].as_ptr(), 1, [*v].as_ptr());
        }
        fmi2ExitInitializationMode(c);
    }
}

/// The output `fmu::OUTPUT` of `c`.
unsafe fn output(c: fmi2Component) -> f64 {
    let mut v = f64::NAN;
    // SAFETY: c is a live instance; one value reference, one value.
    unsafe { fmi2GetReal(c, [fmu::OUTPUT].as_ptr(), 1, &mut v) };
    v
}

/// The test logger and no memory callbacks.
fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: logger(),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

/// Instantiate with a name and callback struct that are freed right after the call, as the
/// FMU Compliance Checker does.
fn instantiate(name: &str) -> fmi2Component {
    let cname = CString::new(name).unwrap_or_default();
    let cb = Box::new(callbacks());
    let g = guid();
    // SAFETY: every pointer is live for the call; the FMU copies what it keeps.
    let c = unsafe {
        fmi2Instantiate(
            cname.as_ptr(),
            FMI2_COSIMULATION,
            g.as_ptr(),
            std::ptr::null(),
            &*cb,
            0,
            7,
        )
    };
    drop(cb);
    drop(cname);
    c
}

/// An instance in stepComplete.
unsafe fn ready(name: &str) -> fmi2Component {
    let c = instantiate(name);
    assert!(!c.is_null());
    // SAFETY: c is a live instance.
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 2, 1e-6, 0.0, 0, 0.0), fmi2Status::OK); // 2 = true
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::OK);
    }
    c
}

/// `call` on a fresh initialised instance returns `expected`; the instance is freed after.
fn on_fresh(expected: fmi2Status, call: impl FnOnce(fmi2Component) -> fmi2Status) {
    // SAFETY: the test passes arrays of the announced lengths and live instances; some calls pass NULL or bad arguments on purpose, which the FMU must refuse.
    unsafe {
        let c = ready("nulls");
        assert_eq!(call(c), expected);
        if expected == fmi2Status::Error {
            // The standard's error state: no step, values still readable, Reset leads out.
            assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), fmi2Status::Error);
            let vr = [fmu::OUTPUT];
            let mut v = 0.0;
            assert_eq!(fmi2GetReal(c, vr.as_ptr(), 1, &mut v), fmi2Status::OK);
            assert_eq!(fmi2Reset(c), fmi2Status::OK);
        }
        fmi2FreeInstance(c);
    }
}

#[test]
fn null_pointers_and_zero_lengths_are_handled() {
    use fmi2Status::{Discard, Error, OK};
    let null = std::ptr::null_mut::<f64>();
    let vr = [2u32];
    let order = [1];
    // SAFETY: the test passes arrays of the announced lengths and live instances; some calls pass NULL or bad arguments on purpose, which the FMU must refuse.
    unsafe {
        assert_eq!(fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, 0), Error);
        assert_eq!(
            fmi2GetReal(std::ptr::null_mut(), std::ptr::null(), 0, null),
            Error
        );
        fmi2FreeInstance(std::ptr::null_mut());
        // nvr = 0 with NULL arrays is fine.
        on_fresh(OK, |c| fmi2GetReal(c, std::ptr::null(), 0, null));
        on_fresh(OK, |c| {
            fmi2SetReal(c, std::ptr::null(), 0, std::ptr::null())
        });
        on_fresh(OK, |c| {
            let mut nothing: fmi2FMUstate = std::ptr::null_mut();
            fmi2FreeFMUstate(c, &mut nothing)
        });
        // nvr > 0 with NULL is an error, not a crash.
        on_fresh(Error, |c| fmi2GetReal(c, std::ptr::null(), 2, null));
        assert!(logged("vr is NULL but 2 elements were announced"));
        on_fresh(Error, |c| fmi2GetReal(c, vr.as_ptr(), 1, null));
        on_fresh(Error, |c| fmi2GetFMUstate(c, std::ptr::null_mut()));
        on_fresh(Error, |c| fmi2SetFMUstate(c, std::ptr::null_mut()));
        on_fresh(Error, |c| {
            fmi2SerializedFMUstateSize(c, std::ptr::null_mut(), std::ptr::null_mut())
        });
        on_fresh(Error, |c| {
            let mut nothing: fmi2FMUstate = std::ptr::null_mut();
            fmi2DeSerializeFMUstate(c, std::ptr::null(), 10, &mut nothing)
        });
        on_fresh(Error, |c| {
            fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, null)
        });
        on_fresh(Error, |c| fmi2SetDebugLogging(c, 1, 3, std::ptr::null()));
        on_fresh(Error, |c| fmi2CancelStep(c));
        // Directional derivatives: along a known the FMU has, or refused with the reason.
        let directional = <fmu::Model as fmi_shell::Model>::DIRECTIONAL_DERIVATIVES;
        on_fresh(if directional { fmi2Status::OK } else { Error }, |c| {
            // The output moves with itself: the valve's is a state, a known of its own.
            let mut v = 0.0;
            fmi2GetDirectionalDerivative(c, vr.as_ptr(), 1, vr.as_ptr(), 1, &1.0, &mut v)
        });
        assert!(directional || logged("providesDirectionalDerivative"));
        on_fresh(Error, |c| {
            let none = std::ptr::null();
            fmi2GetDirectionalDerivative(c, none, 1, none, 1, std::ptr::null(), null)
        });
        on_fresh(Error, |c| {
            fmi2SetRealInputDerivatives(c, vr.as_ptr(), 1, order.as_ptr(), &1.0)
        });
        // Output derivatives of the output, where the model offers them (order 1).
        let derivatives = <fmu::Model as fmi_shell::Model>::OUTPUT_DERIVATIVES;
        on_fresh(if derivatives { fmi2Status::OK } else { Error }, |c| {
            let mut v = 0.0;
            fmi2GetRealOutputDerivatives(c, vr.as_ptr(), 1, order.as_ptr(), &mut v)
        });
        assert!(derivatives || logged("maxOutputDerivativeOrder"));
        on_fresh(Error, |c| {
            fmi2GetRealOutputDerivatives(c, std::ptr::null(), 1, std::ptr::null(), null)
        });
        // Status queries the FMU cannot answer are a Discard, and leave it usable.
        let c = ready("status");
        let mut v = -1.0;
        assert_eq!(fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut v), OK);
        assert_eq!(v, 0.0);
        assert_eq!(fmi2GetRealStatus(c, FMI2_DO_STEP_STATUS, &mut v), Discard);
        let mut st = OK;
        assert_eq!(fmi2GetStatus(c, FMI2_DO_STEP_STATUS, &mut st), Discard);
        // Any non-zero fmi2Boolean is true.
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 42), OK);
        let mut term = 5;
        assert_eq!(fmi2GetBooleanStatus(c, FMI2_TERMINATED, &mut term), OK);
        assert_eq!(term, FMI2_FALSE);
        assert_eq!(
            CStr::from_ptr(fmi2GetVersion()).to_str().unwrap_or(""),
            "2.0"
        );
        assert_eq!(
            CStr::from_ptr(fmi2GetTypesPlatform())
                .to_str()
                .unwrap_or(""),
            "default"
        );
        fmi2FreeInstance(c);
    }
    // The instances used their own copy of the name after the importer freed it.
    let l = LOG.lock().map(|l| l.clone()).unwrap_or_default();
    assert!(l
        .iter()
        .filter(|m| m.3.contains("NULL"))
        .all(|m| m.0 == "nulls"));
}

#[test]
fn percent_signs_in_messages_are_not_formats() {
    // SAFETY: the test passes arrays of the announced lengths and live instances; some calls pass NULL or bad arguments on purpose, which the FMU must refuse.
    unsafe {
        let c = instantiate("pct");
        let cat = CString::new("no%sSuch%n").unwrap_or_default();
        let cats = [cat.as_ptr()];
        // An unknown category is ignored with a Warning (what importers expect).
        assert_eq!(
            fmi2SetDebugLogging(c, 1, 1, cats.as_ptr()),
            fmi2Status::Warning
        );
        assert!(logged("unknown log categories [\"no%sSuch%n\"] ignored"));
        fmi2FreeInstance(c);
    }
}

#[test]
fn fmu_states_survive_free_order_and_reuse() {
    // SAFETY: the test passes arrays of the announced lengths and live instances; some calls pass NULL or bad arguments on purpose, which the FMU must refuse.
    unsafe {
        let c = instantiate("states");
        initialise(c);
        let at_start = output(c);
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), fmi2Status::OK);
        assert!(!s.is_null());
        let first = s;
        fmi2DoStep(c, 0.0, 0.1, 0);
        let stepped = output(c);
        assert!(stepped != at_start, "the step moved nothing: {stepped}");
        // Reusing the same state object overwrites it in place.
        assert_eq!(fmi2GetFMUstate(c, &mut s), fmi2Status::OK);
        assert_eq!(s, first);
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), fmi2Status::OK);
        let mut buf = vec![0 as fmi2Byte; size];
        assert_eq!(
            fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), size - 1),
            fmi2Status::Error
        );
        assert_eq!(
            fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), size),
            fmi2Status::OK
        );
        let mut t: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(c, buf.as_ptr(), size, &mut t),
            fmi2Status::OK
        );
        assert_eq!(fmi2SetFMUstate(c, t), fmi2Status::OK);
        fmi2DoStep(c, 0.1, 0.1, 0);
        assert_eq!(fmi2SetFMUstate(c, t), fmi2Status::OK);
        assert_eq!(output(c), stepped);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), fmi2Status::OK);
        assert!(s.is_null());
        assert_eq!(fmi2FreeFMUstate(c, &mut t), fmi2Status::OK);
        // A state handed over from a foreign pointer is refused, not dereferenced blindly.
        let mut junk = [0u64; 64];
        assert_eq!(
            fmi2SetFMUstate(c, junk.as_mut_ptr().cast::<c_void>()),
            fmi2Status::Error
        );
        fmi2FreeInstance(c);
    }
}

#[cfg(feature = "panic-injection")]
#[test]
fn a_panic_becomes_error_and_poisons_only_its_instance() {
    // SAFETY: the test passes arrays of the announced lengths and live instances; some calls pass NULL or bad arguments on purpose, which the FMU must refuse.
    unsafe {
        let a = instantiate("victim");
        let b = instantiate("bystander");
        for c in [a, b] {
            initialise(c);
        }
        let mut saved: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(a, &mut saved), fmi2Status::OK);
        let vr = [fmi_shell::ffi::PANIC_VR];
        let v = [1.0];
        assert_eq!(
            fmi2SetReal(a, vr.as_ptr(), 1, v.as_ptr()),
            fmi2Status::Error
        );
        assert!(logged("panic injected"));
        // The poisoned instance still frees the importer's saved state (no leak).
        assert_eq!(fmi2FreeFMUstate(a, &mut saved), fmi2Status::OK);
        assert!(saved.is_null());
        assert_eq!(fmi2DoStep(a, 0.0, 1e-3, 1), fmi2Status::Error);
        assert!(logged("only fmi2Reset and fmi2FreeInstance"));
        assert_eq!(fmi2DoStep(b, 0.0, 1e-3, 1), fmi2Status::OK);
        assert_eq!(fmi2Reset(a), fmi2Status::OK);
        initialise(a);
        assert_eq!(fmi2DoStep(a, 0.0, 1e-3, 1), fmi2Status::OK);
        fmi2FreeInstance(a);
        fmi2FreeInstance(b);
    }
}

/// SplitMix64 for the random call sequences.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn real(&mut self) -> f64 {
        match self.below(8) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => -1.0,
            3 => 0.0,
            _ => (self.next() >> 11) as f64 / (1u64 << 53) as f64 * 1e6,
        }
    }
}

/// Twenty thousand random calls in random order with random arguments: every one returns a
/// status, none panics inside the FMU (a caught panic would poison the instance and log
/// "internal error"), and the instance always finds its way back through fmi2Reset.
#[test]
fn random_call_sequences_never_panic() {
    let vars = fmu::Model::variables();
    let real_vrs: Vec<u32> = vars.iter().map(|v| v.vr).chain([0, 9999]).collect();
    let mut rng = Rng(4242);
    // SAFETY: the test passes arrays of the announced lengths and live instances; some calls pass NULL or bad arguments on purpose, which the FMU must refuse.
    unsafe {
        let c = instantiate("random");
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        let mut time = 0.0;
        let mut steps_done = 0;
        for _ in 0..20000 {
            let vr = [real_vrs[rng.below(real_vrs.len() as u64) as usize]];
            let status = match rng.below(16) {
                0 => fmi2SetupExperiment(
                    c,
                    rng.below(2) as i32,
                    1e-6,
                    0.0,
                    rng.below(2) as i32,
                    rng.real(),
                ),
                1 => fmi2EnterInitializationMode(c),
                2 => {
                    // Back to a running instance, as an importer recovering from an error does.
                    time = 0.0;
                    fmi2Reset(c);
                    fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
                    fmi2EnterInitializationMode(c);
                    fmi2ExitInitializationMode(c)
                }
                3..=5 => {
                    let h = if rng.below(4) == 0 { rng.real() } else { 1e-3 };
                    let t = if rng.below(8) == 0 { rng.real() } else { time };
                    let s = fmi2DoStep(c, t, h, 1);
                    if s == fmi2Status::OK {
                        time += h;
                        steps_done += 1;
                    }
                    s
                }
                6 | 7 => {
                    let v = [rng.real()];
                    fmi2SetReal(c, vr.as_ptr(), 1, v.as_ptr())
                }
                8 => {
                    let mut v = [0.0];
                    fmi2GetReal(c, vr.as_ptr(), 1, v.as_mut_ptr())
                }
                9 => {
                    let mut v = [0];
                    fmi2GetInteger(c, vr.as_ptr(), 1, v.as_mut_ptr())
                }
                10 => fmi2GetFMUstate(c, &mut state),
                11 => {
                    if state.is_null() {
                        fmi2Status::OK
                    } else {
                        let s = fmi2SetFMUstate(c, state);
                        if s == fmi2Status::OK {
                            let mut t = 0.0;
                            if fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut t)
                                == fmi2Status::OK
                            {
                                time = t;
                            }
                        }
                        s
                    }
                }
                12 => {
                    // Random bytes, sometimes a real buffer with a flipped byte.
                    let mut buf: Vec<fmi2Byte> = (0..rng.below(300))
                        .map(|_| rng.next() as fmi2Byte)
                        .collect();
                    if !state.is_null() && rng.below(2) == 0 {
                        let mut size = 0usize;
                        if fmi2SerializedFMUstateSize(c, state, &mut size) == fmi2Status::OK {
                            buf = vec![0; size];
                            fmi2SerializeFMUstate(c, state, buf.as_mut_ptr(), size);
                            let i = rng.below(size as u64) as usize;
                            if let Some(b) = buf.get_mut(i) {
                                *b ^= 1;
                            }
                        }
                    }
                    let mut out: fmi2FMUstate = std::ptr::null_mut();
                    let s = fmi2DeSerializeFMUstate(c, buf.as_ptr(), buf.len(), &mut out);
                    fmi2FreeFMUstate(c, &mut out);
                    s
                }
                13 => fmi2Terminate(c),
                14 => {
                    time = 0.0;
                    fmi2Reset(c)
                }
                _ => {
                    let mut b = 0;
                    fmi2GetBooleanStatus(c, FMI2_TERMINATED, &mut b)
                }
            };
            assert!(status <= fmi2Status::Error, "{status:?}");
        }
        fmi2FreeFMUstate(c, &mut state);
        fmi2FreeInstance(c);
        println!("{steps_done} successful steps");
        assert!(
            steps_done > 200,
            "only {steps_done} steps: the sequence hardly ran"
        );
    }
    let caught = LOG
        .lock()
        .map(|l| {
            l.iter()
                .any(|m| m.0 == "random" && m.3.contains("internal error"))
        })
        .unwrap_or(true);
    assert!(!caught, "a panic was caught inside the FMU");
}

/// A state belongs to the instance that handed it out: another instance refuses to free it,
/// and the states an importer forgets go with their instance (valgrind and AddressSanitizer
/// runs of this test see no leak).
#[test]
fn fmu_states_belong_to_their_instance_and_go_with_it() {
    // SAFETY: live instances and state pointers they handed out; one foreign free on purpose.
    unsafe {
        let a = instantiate("owner");
        let b = instantiate("other");
        initialise(a);
        initialise(b);
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(a, &mut s), fmi2Status::OK);
        assert_eq!(fmi2FreeFMUstate(b, &mut s), fmi2Status::Error);
        assert!(logged("handed out by another instance"));
        assert!(!s.is_null());
        // Another instance of the same FMU may still restore it.
        assert_eq!(fmi2Reset(b), fmi2Status::OK);
        assert_eq!(fmi2SetFMUstate(b, s), fmi2Status::OK);
        assert_eq!(fmi2FreeFMUstate(a, &mut s), fmi2Status::OK);
        assert!(s.is_null());
        // Forgotten ones: freed with the instance.
        let mut kept = [std::ptr::null_mut::<c_void>(); 3];
        for k in kept.iter_mut() {
            assert_eq!(fmi2GetFMUstate(a, k), fmi2Status::OK);
        }
        fmi2FreeInstance(a);
        fmi2FreeInstance(b);
    }
}

#[test]
fn model_exchange_is_offered_exactly_when_the_model_has_it() {
    let exchange = <fmu::Model as fmi_shell::Model>::MODEL_EXCHANGE.is_some();
    let (cname, g, cb) = (c"me".to_owned(), guid(), callbacks());
    // SAFETY: every pointer is live for the call.
    let c = unsafe { fmi2Instantiate(cname.as_ptr(), 0, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert_eq!(!c.is_null(), exchange);
    if c.is_null() {
        assert!(logged("supports only fmi2CoSimulation"));
        // The model-exchange functions refuse a co-simulation instance, with the reason.
        // SAFETY: the arrays hold what the calls are told.
        unsafe {
            let c = ready("cs");
            let mut x = [0.0; 4];
            assert_eq!(fmi2GetContinuousStates(c, x.as_mut_ptr(), 4), fmi2Status::Error);
            fmi2FreeInstance(c);
        }
        assert!(logged("fmi2GetContinuousStates"));
        return;
    }
    // SAFETY: c is a live model-exchange instance.
    unsafe {
        initialise(c);
        // Model exchange's state machine: event mode after initialisation, no fmi2DoStep.
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), fmi2Status::Error);
        fmi2Reset(c);
        initialise(c);
        let mut info = fmi2EventInfo::default();
        assert_eq!(fmi2NewDiscreteStates(c, &mut info), fmi2Status::OK);
        assert_eq!(fmi2EnterContinuousTimeMode(c), fmi2Status::OK);
        assert_eq!(fmi2SetTime(c, 1e-3), fmi2Status::OK);
        assert_eq!(fmi2EnterEventMode(c), fmi2Status::OK);
        assert_eq!(fmi2Terminate(c), fmi2Status::OK);
        fmi2FreeInstance(c);
    }
}

/// The model-exchange functions by name.
const MODEL_EXCHANGE_CALLS: [&str; 10] = [
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2SetTime",
    "fmi2GetContinuousStates",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetNominalsOfContinuousStates",
    "fmi2CompletedIntegratorStep",
];

/// The model-exchange function `k` of [`MODEL_EXCHANGE_CALLS`], called on `c` with arrays of
/// `n` states and `ni` event indicators.
unsafe fn model_exchange_call(c: fmi2Component, k: usize, n: usize, ni: usize) -> fmi2Status {
    let (mut x, mut z) = (vec![0.0; n], vec![0.0; ni]);
    let mut info = fmi2EventInfo::default();
    let (mut a, mut b) = (0, 0);
    // SAFETY: c is live; every array holds what the call is told.
    unsafe {
        match k {
            0 => fmi2EnterEventMode(c),
            1 => fmi2NewDiscreteStates(c, &mut info),
            2 => fmi2EnterContinuousTimeMode(c),
            3 => fmi2SetTime(c, 1e-4),
            4 => fmi2GetContinuousStates(c, x.as_mut_ptr(), n),
            5 => fmi2SetContinuousStates(c, x.as_ptr(), n),
            6 => fmi2GetDerivatives(c, x.as_mut_ptr(), n),
            7 => fmi2GetEventIndicators(c, z.as_mut_ptr(), ni),
            8 => fmi2GetNominalsOfContinuousStates(c, x.as_mut_ptr(), n),
            _ => fmi2CompletedIntegratorStep(c, 1, &mut a, &mut b),
        }
    }
}

/// Every model-exchange function called on `c` in turn: the status of each, by name.
unsafe fn every_model_exchange_call(
    c: fmi2Component,
    n: usize,
    ni: usize,
) -> Vec<(&'static str, fmi2Status)> {
    (0..MODEL_EXCHANGE_CALLS.len())
        // SAFETY: as model_exchange_call.
        .map(|k| (MODEL_EXCHANGE_CALLS[k], unsafe { model_exchange_call(c, k, n, ni) }))
        .collect()
}

/// The model-exchange calls of `statuses` that were not refused with fmi2Error.
fn accepted(statuses: &[(&'static str, fmi2Status)]) -> Vec<&'static str> {
    statuses
        .iter()
        .filter(|(_, s)| *s != fmi2Status::Error)
        .map(|(f, _)| *f)
        .collect()
}

#[test]
fn a_co_simulation_instance_refuses_every_model_exchange_call() {
    let sizes = <fmu::Model as fmi_shell::Model>::MODEL_EXCHANGE;
    let (n, ni) = sizes.map_or((4, 2), |s| (s.states, s.indicators.max(1)));
    // SAFETY: live instances; arrays of the announced lengths.
    unsafe {
        // Instantiated, in initialisation mode, initialised, after a step, terminated, and in
        // the error state (phases both interfaces share): each model-exchange call an
        // fmi2Error with the function named in the log.
        for phase in 0..6 {
            for (k, f) in MODEL_EXCHANGE_CALLS.iter().enumerate() {
                let name = format!("cs-refuses-me-{phase}-{k}");
                let c = instantiate(&name);
                assert!(!c.is_null());
                if phase >= 1 {
                    fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
                    fmi2EnterInitializationMode(c);
                }
                if phase >= 2 {
                    fmi2ExitInitializationMode(c);
                }
                if phase >= 3 {
                    assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), fmi2Status::OK);
                }
                if phase == 4 {
                    assert_eq!(fmi2Terminate(c), fmi2Status::OK);
                }
                if phase == 5 {
                    assert_eq!(fmi2DoStep(c, 0.0, f64::NAN, 1), fmi2Status::Error);
                }
                let s = model_exchange_call(c, k, n, ni);
                assert_eq!(s, fmi2Status::Error, "{f} in phase {phase}");
                assert!(logged_by(&name, f), "{f} refused without naming it");
                fmi2FreeInstance(c);
            }
        }
        // The check can fail: a model-exchange instance, where the model has one, accepts
        // these calls, and `accepted` sees it.
        if sizes.is_some() {
            let (cname, g, cb) = (c"me-accepts".to_owned(), guid(), callbacks());
            let c = fmi2Instantiate(cname.as_ptr(), 0, g.as_ptr(), std::ptr::null(), &cb, 0, 0);
            assert!(!c.is_null());
            initialise(c);
            let seen = accepted(&every_model_exchange_call(c, n, ni));
            assert!(seen.len() >= 5, "a model-exchange instance accepted only {seen:?}");
            fmi2FreeInstance(c);
        } else {
            // Without one, a call the co-simulation instance does take is seen as taken.
            let c = ready("cs-accepts");
            let s = fmi2DoStep(c, 0.0, 1e-3, 1);
            assert_eq!(accepted(&[("fmi2DoStep", s)]), ["fmi2DoStep"]);
            fmi2FreeInstance(c);
        }
    }
}

#[test]
fn random_model_exchange_sequences_never_panic() {
    // A co-simulation-only model gets the same random calls on a co-simulation instance, and
    // must refuse every model-exchange call among them.
    let sizes = <fmu::Model as fmi_shell::Model>::MODEL_EXCHANGE;
    let refuse = sizes.is_none();
    let (cname, g, cb) = (c"random-me".to_owned(), guid(), callbacks());
    let vars = fmu::Model::variables();
    let vrs: Vec<u32> = vars.iter().map(|v| v.vr).chain([9999]).collect();
    let mut rng = Rng(777);
    let (n, ni) = sizes.map_or((4, 2), |s| (s.states, s.indicators));
    let fmu_type = if refuse { FMI2_COSIMULATION } else { 0 };
    let mut refused = 0;
    // SAFETY: arrays of the announced lengths (or of the wrong length on purpose, but never
    // shorter than the length given) and a live instance.
    unsafe {
        let c = fmi2Instantiate(cname.as_ptr(), fmu_type, g.as_ptr(), std::ptr::null(), &cb, 0, 0);
        assert!(!c.is_null());
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        let mut x = vec![0.0; n + 4];
        let (mut derivatives_ok, mut time) = (0, 0.0);
        for _ in 0..20000 {
            let len = if rng.below(10) == 0 { rng.below(n as u64 + 4) as usize } else { n };
            let choice = rng.below(14);
            let status = match choice {
                0 => {
                    time = 0.0;
                    fmi2Reset(c);
                    initialise(c);
                    fmi2Status::OK
                }
                1 => fmi2EnterEventMode(c),
                2 => {
                    let mut info = fmi2EventInfo::default();
                    fmi2NewDiscreteStates(c, &mut info)
                }
                3 => fmi2EnterContinuousTimeMode(c),
                4 => {
                    time += if rng.below(6) == 0 { rng.real() } else { 1e-4 };
                    fmi2SetTime(c, time)
                }
                5 => fmi2GetContinuousStates(c, x.as_mut_ptr(), len),
                6 => {
                    // The states read back, nudged, sometimes garbage.
                    let k = rng.below(n as u64) as usize;
                    if let Some(v) = x.get_mut(k) {
                        *v = if rng.below(4) == 0 { rng.real() } else { *v * 1.0001 };
                    }
                    fmi2SetContinuousStates(c, x.as_ptr(), len)
                }
                7 | 8 => {
                    let mut dx = vec![0.0; n + 4];
                    let s = fmi2GetDerivatives(c, dx.as_mut_ptr(), len);
                    if s == fmi2Status::OK {
                        derivatives_ok += 1;
                    }
                    s
                }
                9 => {
                    let mut z = vec![0.0; ni + 4];
                    fmi2GetEventIndicators(c, z.as_mut_ptr(), if len == n { ni } else { len })
                }
                10 => {
                    let (mut a, mut b) = (0, 0);
                    fmi2CompletedIntegratorStep(c, 1, &mut a, &mut b)
                }
                11 => {
                    let vr = [vrs[rng.below(vrs.len() as u64) as usize]];
                    fmi2SetReal(c, vr.as_ptr(), 1, [rng.real()].as_ptr())
                }
                12 => fmi2GetFMUstate(c, &mut state),
                _ => {
                    if state.is_null() {
                        fmi2Status::OK
                    } else {
                        fmi2SetFMUstate(c, state)
                    }
                }
            };
            assert!(status <= fmi2Status::Error, "{status:?}");
            if refuse && (1..=10).contains(&choice) {
                assert_eq!(status, fmi2Status::Error, "model-exchange call {choice} taken");
                refused += 1;
            }
        }
        fmi2FreeFMUstate(c, &mut state);
        fmi2FreeInstance(c);
        if refuse {
            assert!(refused > 10_000, "only {refused} model-exchange calls made");
        } else {
            assert!(derivatives_ok > 100, "only {derivatives_ok} derivative evaluations");
        }
    }
    let caught = LOG
        .lock()
        .map(|l| l.iter().any(|m| m.0 == "random-me" && m.3.contains("internal error")))
        .unwrap_or(true);
    assert!(!caught, "a panic was caught inside the FMU");
}

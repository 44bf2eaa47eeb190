// The FMI 2.0 face of the conformance tests: `Api` over the fmi2 functions of the FMU's
// crate, and the checks of what only FMI 2.0 has (fmi2SetupExperiment, the status queries,
// fmi2CancelStep, input derivatives, the types platform).

use super::api::{record, status, text, Api, Instance, Kind, State};
use super::support::{on_fresh, ready};
use crate::fmu::fmi2::*;
use fmi_shell::fmi2::types::*;
use fmi_shell::logger::fixed_logger;
use fmi_shell::Status;
use std::ffi::{c_char, c_int, CStr, CString};

pub struct Fmi2;

/// The logger as the FMU calls it: `logger(env, name, status, category, "%s", text)`. Rust
/// cannot define a variadic function: `fmi_shell::logger::fixed_logger` says why this
/// fixed-argument callee receives the variadic call.
unsafe extern "C" fn logger_fixed(
    _env: fmi2ComponentEnvironment,
    name: fmi2String,
    code: c_int,
    category: fmi2String,
    message: fmi2String,
    words: *const c_char,
) {
    // SAFETY: the FMU passes NUL-terminated strings valid during the callback.
    let (name, category, message, words) =
        unsafe { (text(name), text(category), text(message), text(words)) };
    assert_eq!(message, "%s");
    record(name, code, category, words);
}

fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(fixed_logger(logger_fixed)),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

fn st(s: fmi2Status) -> Status {
    status(s as c_int)
}

fn boolean(b: u8) -> fmi2Boolean {
    fmi2Boolean::from(b)
}

#[allow(clippy::missing_safety_doc)]
impl Api for Fmi2 {
    const PREFIX: &'static str = "fmi2";
    const VERSION: &'static str = "2.0";
    const MODEL_EXCHANGE_CALLS: [&'static str; 10] = [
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
    const NO_MODEL_EXCHANGE: &'static str = "supports only fmi2CoSimulation";
    const OWN_CALLS: u64 = 5;

    unsafe fn instantiate(name: &str, kind: Kind, token: &CStr, logging_on: u8) -> Instance {
        let cname = CString::new(name).unwrap_or_default();
        let cb = Box::new(callbacks());
        let fmu_type = match kind {
            Kind::CoSimulation => FMI2_COSIMULATION,
            Kind::ModelExchange => FMI2_MODEL_EXCHANGE,
        };
        // SAFETY: every pointer is live for the call; the FMU copies what it keeps.
        let c = unsafe {
            fmi2Instantiate(
                cname.as_ptr(),
                fmu_type,
                token.as_ptr(),
                std::ptr::null(),
                &*cb,
                0,
                boolean(logging_on),
            )
        };
        drop(cb);
        drop(cname);
        c
    }
    unsafe fn free(c: Instance) {
        // SAFETY: the trait's contract.
        unsafe { fmi2FreeInstance(c) }
    }
    fn version() -> String {
        // SAFETY: the FMU returns a static NUL-terminated string.
        unsafe { text(fmi2GetVersion()) }
    }
    unsafe fn set_debug_logging(
        c: Instance,
        on: u8,
        n: usize,
        categories: *const *const c_char,
    ) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2SetDebugLogging(c, boolean(on), n, categories) })
    }
    unsafe fn enter_initialization(
        c: Instance,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        let (tol, end) = (tolerance.unwrap_or(0.0), stop.unwrap_or(0.0));
        let (has_tol, has_end) = (tolerance.is_some(), stop.is_some());
        // SAFETY: the trait's contract; 2 is a true of an importer that passes any non-zero.
        let setup = st(unsafe {
            fmi2SetupExperiment(c, 2 * has_tol as c_int, tol, start, has_end as c_int, end)
        });
        // SAFETY: as above.
        setup.max(st(unsafe { fmi2EnterInitializationMode(c) }))
    }
    unsafe fn exit_initialization(c: Instance) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2ExitInitializationMode(c) })
    }
    unsafe fn do_step(c: Instance, t: f64, h: f64, no_prior: u8) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2DoStep(c, t, h, boolean(no_prior)) })
    }
    unsafe fn time(c: Instance) -> Option<f64> {
        let mut t = f64::NAN;
        // SAFETY: the trait's contract; one value to write.
        let s = unsafe { fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) };
        (s == fmi2Status::OK).then_some(t)
    }
    unsafe fn terminate(c: Instance) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2Terminate(c) })
    }
    unsafe fn reset(c: Instance) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2Reset(c) })
    }
    unsafe fn get_real(c: Instance, vr: *const u32, n: usize, v: *mut f64) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2GetReal(c, vr, n, v) })
    }
    unsafe fn set_real(c: Instance, vr: *const u32, n: usize, v: *const f64) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2SetReal(c, vr, n, v) })
    }
    unsafe fn get_integer(c: Instance, vr: *const u32, n: usize, v: *mut i32) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2GetInteger(c, vr, n, v) })
    }
    unsafe fn set_integer(c: Instance, vr: *const u32, n: usize, v: *const i32) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2SetInteger(c, vr, n, v) })
    }
    unsafe fn get_enumeration(c: Instance, vr: *const u32, n: usize, v: *mut i64) -> Status {
        let mut got = vec![0i32; n];
        let out = if v.is_null() {
            v.cast()
        } else {
            got.as_mut_ptr()
        };
        // SAFETY: the trait's contract; `out` holds n values or is the caller's NULL.
        let status = st(unsafe { fmi2GetInteger(c, vr, n, out) });
        for (k, g) in got.iter().enumerate().filter(|_| !v.is_null()) {
            // SAFETY: v holds n values.
            unsafe { *v.add(k) = i64::from(*g) };
        }
        status
    }
    unsafe fn set_enumeration(c: Instance, vr: *const u32, n: usize, v: *const i64) -> Status {
        let vals: Vec<i32> = (0..n)
            .filter(|_| !v.is_null())
            // SAFETY: v holds n values.
            .map(|k| i32::try_from(unsafe { *v.add(k) }).unwrap_or(i32::MAX))
            .collect();
        let p = if v.is_null() { v.cast() } else { vals.as_ptr() };
        // SAFETY: the trait's contract; `p` holds n values or is the caller's NULL.
        st(unsafe { fmi2SetInteger(c, vr, n, p) })
    }
    unsafe fn get_boolean(c: Instance, vr: *const u32, n: usize, v: *mut i32) -> Status {
        // SAFETY: the trait's contract (fmi2Boolean is a C int).
        st(unsafe { fmi2GetBoolean(c, vr, n, v) })
    }
    unsafe fn set_boolean(c: Instance, vr: *const u32, n: usize, v: *const i32) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2SetBoolean(c, vr, n, v) })
    }
    unsafe fn get_state(c: Instance, s: *mut State) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2GetFMUstate(c, s) })
    }
    unsafe fn set_state(c: Instance, s: State) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2SetFMUstate(c, s) })
    }
    unsafe fn free_state(c: Instance, s: *mut State) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2FreeFMUstate(c, s) })
    }
    unsafe fn serialized_size(c: Instance, s: State, size: *mut usize) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2SerializedFMUstateSize(c, s, size) })
    }
    unsafe fn serialize(c: Instance, s: State, bytes: *mut u8, size: usize) -> Status {
        // SAFETY: the trait's contract; fmi2Byte is a C char, of a byte's size.
        st(unsafe { fmi2SerializeFMUstate(c, s, bytes.cast::<fmi2Byte>(), size) })
    }
    unsafe fn deserialize(c: Instance, bytes: *const u8, size: usize, s: *mut State) -> Status {
        // SAFETY: as serialize.
        st(unsafe { fmi2DeSerializeFMUstate(c, bytes.cast::<fmi2Byte>(), size, s) })
    }
    unsafe fn directional(
        c: Instance,
        unknowns: *const u32,
        n_unknowns: usize,
        knowns: *const u32,
        n_knowns: usize,
        seed: *const f64,
        sensitivity: *mut f64,
    ) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe {
            fmi2GetDirectionalDerivative(
                c,
                unknowns,
                n_unknowns,
                knowns,
                n_knowns,
                seed,
                sensitivity,
            )
        })
    }
    unsafe fn output_derivatives(
        c: Instance,
        vr: *const u32,
        n: usize,
        orders: *const i32,
        v: *mut f64,
    ) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2GetRealOutputDerivatives(c, vr, n, orders, v) })
    }
    unsafe fn enter_event_mode(c: Instance) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2EnterEventMode(c) })
    }
    unsafe fn update_discrete_states(c: Instance) -> Status {
        let mut info = fmi2EventInfo::default();
        // SAFETY: the trait's contract; the event info is live.
        st(unsafe { fmi2NewDiscreteStates(c, &mut info) })
    }
    unsafe fn enter_continuous_time_mode(c: Instance) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2EnterContinuousTimeMode(c) })
    }
    unsafe fn set_time(c: Instance, t: f64) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2SetTime(c, t) })
    }
    unsafe fn get_continuous_states(c: Instance, x: *mut f64, n: usize) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2GetContinuousStates(c, x, n) })
    }
    unsafe fn set_continuous_states(c: Instance, x: *const f64, n: usize) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2SetContinuousStates(c, x, n) })
    }
    unsafe fn get_derivatives(c: Instance, dx: *mut f64, n: usize) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2GetDerivatives(c, dx, n) })
    }
    unsafe fn get_event_indicators(c: Instance, z: *mut f64, n: usize) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2GetEventIndicators(c, z, n) })
    }
    unsafe fn get_nominals(c: Instance, x: *mut f64, n: usize) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi2GetNominalsOfContinuousStates(c, x, n) })
    }
    unsafe fn completed_integrator_step(c: Instance) -> Status {
        let (mut event, mut terminate) = (0, 0);
        // SAFETY: the trait's contract; both flags are live.
        st(unsafe { fmi2CompletedIntegratorStep(c, 1, &mut event, &mut terminate) })
    }

    unsafe fn own_call(c: Instance, k: u64, word: u64) -> Status {
        let real = f64::from_bits(word);
        // SAFETY: the trait's contract; every out-pointer is live.
        st(unsafe {
            match k {
                0 => fmi2SetupExperiment(
                    c,
                    (word & 1) as c_int,
                    1e-6,
                    0.0,
                    (word >> 1 & 1) as c_int,
                    real,
                ),
                1 => {
                    let mut v = 0.0;
                    fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut v)
                }
                2 => {
                    let mut b = 0;
                    fmi2GetBooleanStatus(c, FMI2_TERMINATED, &mut b)
                }
                3 => {
                    let mut s = fmi2Status::OK;
                    fmi2GetStatus(c, FMI2_DO_STEP_STATUS, &mut s)
                }
                _ => fmi2CancelStep(c),
            }
        })
    }

    fn own_checks() {
        use fmi2Status::{Discard, OK};
        let null = std::ptr::null_mut::<f64>();
        let (vr, order) = ([2u32], [1]);
        on_fresh::<Fmi2>(Status::Error, |c| {
            // SAFETY: NULL on purpose, which the FMU must refuse.
            st(unsafe { fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, null) })
        });
        // SAFETY: a live instance.
        on_fresh::<Fmi2>(Status::Error, |c| st(unsafe { fmi2CancelStep(c) }));
        on_fresh::<Fmi2>(Status::Error, |c| {
            // SAFETY: arrays of one element each.
            st(unsafe { fmi2SetRealInputDerivatives(c, vr.as_ptr(), 1, order.as_ptr(), &1.0) })
        });
        // SAFETY: a live instance; every out-pointer is live.
        unsafe {
            // Status queries the FMU cannot answer are a Discard, and leave it usable.
            let c = ready::<Fmi2>("status");
            let mut v = -1.0;
            assert_eq!(fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut v), OK);
            assert_eq!(v, 0.0);
            assert_eq!(fmi2GetRealStatus(c, FMI2_DO_STEP_STATUS, &mut v), Discard);
            let mut s = OK;
            assert_eq!(fmi2GetStatus(c, FMI2_DO_STEP_STATUS, &mut s), Discard);
            assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 42), OK);
            let mut term = 5;
            assert_eq!(fmi2GetBooleanStatus(c, FMI2_TERMINATED, &mut term), OK);
            assert_eq!(term, FMI2_FALSE);
            assert_eq!(text(fmi2GetTypesPlatform()), "default");
            fmi2FreeInstance(c);
        }
    }
}

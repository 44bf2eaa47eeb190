// The FMI 3.0 face of the conformance tests: `Api` over the fmi3 functions of the FMU's
// FMI 3.0 crate, and the checks of what only FMI 3.0 has (fmi3DoStep's out-flags, adjoint
// derivatives, the number of values beside the number of value references, the value types
// the FMU has none of, Step Mode, scheduled execution).

use super::api::{record, status, text, Api, Instance, Kind, State};
use super::support::{logged_by, named, on_fresh, ready, said, token};
use crate::fmu::fmi3::*;
use fmi_shell::fmi3::types::*;
use fmi_shell::Status;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;

pub struct Fmi3;

/// The instance names, kept for the test's life: FMI 3.0's logger is told the instance
/// environment, not the name, so each instance's environment points at its name here.
static NAMES: Mutex<Vec<CString>> = Mutex::new(Vec::new());

fn environment(name: &str) -> *mut c_void {
    let name = CString::new(name).unwrap_or_default();
    // The CString's bytes stay where they are when the Vec grows.
    let env = name.as_ptr().cast_mut().cast::<c_void>();
    if let Ok(mut n) = NAMES.lock() {
        n.push(name);
        env
    } else {
        std::ptr::null_mut()
    }
}

unsafe extern "C" fn log_message(
    env: *mut c_void,
    code: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is NULL or a name of NAMES, never freed; the FMU's strings are
    // NUL-terminated and valid during the callback.
    let (name, category, message) =
        unsafe { (text(env.cast::<c_char>()), text(category), text(message)) };
    record(name, code, category, message);
}

fn st(s: fmi3Status) -> Status {
    status(s as c_int)
}

#[allow(clippy::missing_safety_doc)]
impl Api for Fmi3 {
    const PREFIX: &'static str = "fmi3";
    const VERSION: &'static str = "3.0";
    const MODEL_EXCHANGE_CALLS: [&'static str; 10] = [
        "fmi3EnterEventMode",
        "fmi3UpdateDiscreteStates",
        "fmi3EnterContinuousTimeMode",
        "fmi3SetTime",
        "fmi3GetContinuousStates",
        "fmi3SetContinuousStates",
        "fmi3GetContinuousStateDerivatives",
        "fmi3GetEventIndicators",
        "fmi3GetNominalsOfContinuousStates",
        "fmi3CompletedIntegratorStep",
    ];
    const NO_MODEL_EXCHANGE: &'static str = "this FMU has no <ModelExchange>";
    const OWN_CALLS: u64 = 7;

    unsafe fn instantiate(name: &str, kind: Kind, token: &CStr, logging_on: u8) -> Instance {
        let cname = CString::new(name).unwrap_or_default();
        let env = environment(name);
        let (null, none) = (std::ptr::null(), std::ptr::null());
        // SAFETY: every pointer is live for the call; the FMU copies what it keeps, and env
        // lives as long as the test.
        let c = unsafe {
            match kind {
                Kind::CoSimulation => fmi3InstantiateCoSimulation(
                    cname.as_ptr(),
                    token.as_ptr(),
                    null,
                    0,
                    logging_on,
                    0,
                    0,
                    none,
                    0,
                    env,
                    Some(log_message),
                    None,
                ),
                Kind::ModelExchange => fmi3InstantiateModelExchange(
                    cname.as_ptr(),
                    token.as_ptr(),
                    null,
                    0,
                    logging_on,
                    env,
                    Some(log_message),
                ),
            }
        };
        drop(cname);
        c
    }
    unsafe fn free(c: Instance) {
        // SAFETY: the trait's contract.
        unsafe { fmi3FreeInstance(c) }
    }
    fn version() -> String {
        // SAFETY: the FMU returns a static NUL-terminated string.
        unsafe { text(fmi3GetVersion()) }
    }
    unsafe fn set_debug_logging(
        c: Instance,
        on: u8,
        n: usize,
        categories: *const *const c_char,
    ) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3SetDebugLogging(c, on, n, categories) })
    }
    unsafe fn enter_initialization(
        c: Instance,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        let (tol, end) = (tolerance.unwrap_or(0.0), stop.unwrap_or(0.0));
        // SAFETY: the trait's contract; 2 is a true of an importer that passes any non-zero.
        st(unsafe {
            fmi3EnterInitializationMode(
                c,
                2 * u8::from(tolerance.is_some()),
                tol,
                start,
                u8::from(stop.is_some()),
                end,
            )
        })
    }
    unsafe fn exit_initialization(c: Instance) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3ExitInitializationMode(c) })
    }
    unsafe fn do_step(c: Instance, t: f64, h: f64, no_prior: u8) -> Status {
        let (mut event, mut stop, mut early, mut last) = (9, 9, 9, f64::NAN);
        // SAFETY: the trait's contract; the four out-values are live.
        let s = st(unsafe {
            fmi3DoStep(
                c, t, h, no_prior, &mut event, &mut stop, &mut early, &mut last,
            )
        });
        if s <= Status::Discard {
            // What a step that was taken tells the importer: no early return without Event
            // Mode, and the time it reached.
            assert_eq!((event, early), (0, 0), "an early return without Event Mode");
            assert!(stop <= 1, "terminateSimulation = {stop}");
            assert!(last.is_finite(), "lastSuccessfulTime = {last}");
            if s == Status::Ok {
                assert_eq!(last, t + h, "lastSuccessfulTime after a whole step");
            }
        }
        s
    }
    unsafe fn time(c: Instance) -> Option<f64> {
        let mut t = f64::NAN;
        // SAFETY: the trait's contract; one value reference, one value.
        let s = unsafe { fmi3GetFloat64(c, &fmi_shell::variable::TIME_VR, 1, &mut t, 1) };
        (s == fmi3Status::OK).then_some(t)
    }
    unsafe fn terminate(c: Instance) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3Terminate(c) })
    }
    unsafe fn reset(c: Instance) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3Reset(c) })
    }
    unsafe fn get_real(c: Instance, vr: *const u32, n: usize, v: *mut f64) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3GetFloat64(c, vr, n, v, n) })
    }
    unsafe fn set_real(c: Instance, vr: *const u32, n: usize, v: *const f64) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3SetFloat64(c, vr, n, v, n) })
    }
    unsafe fn get_integer(c: Instance, vr: *const u32, n: usize, v: *mut i32) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3GetInt32(c, vr, n, v, n) })
    }
    unsafe fn set_integer(c: Instance, vr: *const u32, n: usize, v: *const i32) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3SetInt32(c, vr, n, v, n) })
    }
    unsafe fn get_enumeration(c: Instance, vr: *const u32, n: usize, v: *mut i64) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3GetInt64(c, vr, n, v, n) })
    }
    unsafe fn set_enumeration(c: Instance, vr: *const u32, n: usize, v: *const i64) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3SetInt64(c, vr, n, v, n) })
    }
    unsafe fn get_boolean(c: Instance, vr: *const u32, n: usize, v: *mut i32) -> Status {
        let mut got = vec![0u8; n];
        let out = if v.is_null() {
            v.cast()
        } else {
            got.as_mut_ptr()
        };
        // SAFETY: the trait's contract; `out` holds n values or is the caller's NULL.
        let status = st(unsafe { fmi3GetBoolean(c, vr, n, out, n) });
        for (k, g) in got.iter().enumerate().filter(|_| !v.is_null()) {
            // SAFETY: v holds n values.
            unsafe { *v.add(k) = i32::from(*g) };
        }
        status
    }
    unsafe fn set_boolean(c: Instance, vr: *const u32, n: usize, v: *const i32) -> Status {
        // Any byte but 0 is true: 7 stands for an importer's odd true.
        let vals: Vec<u8> = (0..n)
            .filter(|_| !v.is_null())
            // SAFETY: v holds n values.
            .map(|k| if unsafe { *v.add(k) } == 0 { 0 } else { 7 })
            .collect();
        let p = if v.is_null() { v.cast() } else { vals.as_ptr() };
        // SAFETY: the trait's contract; `p` holds n values or is the caller's NULL.
        st(unsafe { fmi3SetBoolean(c, vr, n, p, n) })
    }
    unsafe fn get_state(c: Instance, s: *mut State) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3GetFMUState(c, s) })
    }
    unsafe fn set_state(c: Instance, s: State) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3SetFMUState(c, s) })
    }
    unsafe fn free_state(c: Instance, s: *mut State) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3FreeFMUState(c, s) })
    }
    unsafe fn serialized_size(c: Instance, s: State, size: *mut usize) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3SerializedFMUStateSize(c, s, size) })
    }
    unsafe fn serialize(c: Instance, s: State, bytes: *mut u8, size: usize) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3SerializeFMUState(c, s, bytes, size) })
    }
    unsafe fn deserialize(c: Instance, bytes: *const u8, size: usize, s: *mut State) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3DeserializeFMUState(c, bytes, size, s) })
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
        // SAFETY: the trait's contract: a seed per known, a sensitivity per unknown.
        st(unsafe {
            fmi3GetDirectionalDerivative(
                c,
                unknowns,
                n_unknowns,
                knowns,
                n_knowns,
                seed,
                n_knowns,
                sensitivity,
                n_unknowns,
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
        st(unsafe { fmi3GetOutputDerivatives(c, vr, n, orders, v, n) })
    }
    unsafe fn enter_event_mode(c: Instance) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3EnterEventMode(c) })
    }
    unsafe fn update_discrete_states(c: Instance) -> Status {
        let (mut a, mut b, mut d, mut e, mut f, mut t) = (0, 0, 0, 0, 0, 0.0);
        // SAFETY: the trait's contract; the six out-values are live.
        st(unsafe { fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut d, &mut e, &mut f, &mut t) })
    }
    unsafe fn enter_continuous_time_mode(c: Instance) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3EnterContinuousTimeMode(c) })
    }
    unsafe fn set_time(c: Instance, t: f64) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3SetTime(c, t) })
    }
    unsafe fn get_continuous_states(c: Instance, x: *mut f64, n: usize) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3GetContinuousStates(c, x, n) })
    }
    unsafe fn set_continuous_states(c: Instance, x: *const f64, n: usize) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3SetContinuousStates(c, x, n) })
    }
    unsafe fn get_derivatives(c: Instance, dx: *mut f64, n: usize) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3GetContinuousStateDerivatives(c, dx, n) })
    }
    unsafe fn get_event_indicators(c: Instance, z: *mut f64, n: usize) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3GetEventIndicators(c, z, n) })
    }
    unsafe fn get_nominals(c: Instance, x: *mut f64, n: usize) -> Status {
        // SAFETY: the trait's contract.
        st(unsafe { fmi3GetNominalsOfContinuousStates(c, x, n) })
    }
    unsafe fn completed_integrator_step(c: Instance) -> Status {
        let (mut event, mut stop) = (0, 0);
        // SAFETY: the trait's contract; both flags are live.
        st(unsafe { fmi3CompletedIntegratorStep(c, 1, &mut event, &mut stop) })
    }

    unsafe fn own_call(c: Instance, k: u64, word: u64) -> Status {
        let vr = [(word % 64) as u32];
        // SAFETY: the trait's contract; arrays of the announced lengths, live out-values.
        st(unsafe {
            match k {
                0 => {
                    let mut v = [0.0];
                    let seed = [1.0];
                    let (u, n) = (vr.as_ptr(), 1);
                    fmi3GetAdjointDerivative(c, u, n, u, n, seed.as_ptr(), 1, v.as_mut_ptr(), 1)
                }
                1 => fmi3EnterStepMode(c),
                2 => fmi3EnterEventMode(c),
                3 => {
                    let mut n = 0;
                    fmi3GetNumberOfContinuousStates(c, &mut n)
                }
                4 => {
                    let mut v = [0.0f32];
                    fmi3GetFloat32(c, vr.as_ptr(), 1, v.as_mut_ptr(), 1)
                }
                5 => {
                    let (mut a, mut b, mut d, mut e, mut f, mut t) = (0, 0, 0, 0, 0, 0.0);
                    fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut d, &mut e, &mut f, &mut t)
                }
                _ => {
                    let mut v = [0u8];
                    fmi3GetBoolean(c, vr.as_ptr(), 1, v.as_mut_ptr(), 1)
                }
            }
        })
    }

    fn own_checks() {
        let null = std::ptr::null_mut();
        let vr = [crate::fmu::OUTPUT];
        // fmi3DoStep's out-flags are the importer's to provide.
        on_fresh::<Fmi3>(Status::Error, |c| {
            // SAFETY: NULL on purpose, which the FMU must refuse.
            st(unsafe { fmi3DoStep(c, 0.0, 1e-3, 0, null, null, null, std::ptr::null_mut()) })
        });
        assert!(said::<Fmi3>("eventHandlingNeeded is NULL"));
        // One value per value reference: the FMU's variables are scalars.
        on_fresh::<Fmi3>(Status::Error, |c| {
            let mut v = [0.0; 2];
            // SAFETY: two values for one value reference: the array is long enough.
            st(unsafe { fmi3GetFloat64(c, vr.as_ptr(), 1, v.as_mut_ptr(), 2) })
        });
        assert!(said::<Fmi3>("nValues = 2, expected 1"));
        // A value type the FMU has no variable of, named in the refusal.
        on_fresh::<Fmi3>(Status::Error, |c| {
            let mut v = [0.0f32];
            // SAFETY: one value reference, one value.
            st(unsafe { fmi3GetFloat32(c, vr.as_ptr(), 1, v.as_mut_ptr(), 1) })
        });
        assert!(said::<Fmi3>("fmi3GetFloat32"));
        // Adjoint derivatives from the same Jacobian as the directional ones, or refused.
        let directional = <crate::fmu::Model as fmi_shell::Model>::DIRECTIONAL_DERIVATIVES;
        let expected = if directional {
            Status::Ok
        } else {
            Status::Error
        };
        on_fresh::<Fmi3>(expected, |c| {
            let mut v = 0.0;
            let u = vr.as_ptr();
            // SAFETY: one unknown, one known, one seed, one sensitivity.
            st(unsafe { fmi3GetAdjointDerivative(c, u, 1, u, 1, &1.0, 1, &mut v, 1) })
        });
        on_fresh::<Fmi3>(Status::Error, |c| {
            let none = std::ptr::null();
            // SAFETY: NULL arrays on purpose, which the FMU must refuse.
            st(unsafe {
                fmi3GetAdjointDerivative(
                    c,
                    none,
                    1,
                    none,
                    1,
                    std::ptr::null(),
                    1,
                    std::ptr::null_mut(),
                    1,
                )
            })
        });
        // The sizes of model exchange: NULL refused, and refused in co-simulation anyway.
        on_fresh::<Fmi3>(Status::Error, |c| {
            // SAFETY: NULL on purpose.
            st(unsafe { fmi3GetNumberOfContinuousStates(c, std::ptr::null_mut()) })
        });
        // Scheduled execution, and Event Mode where the model has none: no instance, and why.
        let (name, g) = (c"scheduled", token());
        // SAFETY: live strings; no callbacks are called back.
        let c = unsafe {
            fmi3InstantiateScheduledExecution(
                name.as_ptr(),
                g.as_ptr(),
                std::ptr::null(),
                0,
                0,
                environment(&named::<Fmi3>("scheduled")),
                Some(log_message),
                None,
                None,
                None,
            )
        };
        assert!(c.is_null());
        assert!(logged_by::<Fmi3>("scheduled", "ScheduledExecution"));
        let event_mode = <crate::fmu::Model as fmi_shell::Model>::EVENT_MODE;
        let env = environment(&named::<Fmi3>("event-mode"));
        // SAFETY: live strings and environment.
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                c"event-mode".as_ptr(),
                g.as_ptr(),
                std::ptr::null(),
                0,
                1,
                1,
                1,
                std::ptr::null(),
                0,
                env,
                Some(log_message),
                None,
            )
        };
        assert_eq!(!c.is_null(), event_mode);
        // SAFETY: c is NULL or live.
        unsafe { fmi3FreeInstance(c) };
        assert!(event_mode || logged_by::<Fmi3>("event-mode", "hasEventMode=\"false\""));
        // A step's flags: no early return, the time reached (checked by do_step).
        // SAFETY: a live instance.
        unsafe {
            let c = ready::<Fmi3>("flags");
            assert_eq!(Fmi3::do_step(c, 0.0, 1e-3, 42), Status::Ok);
            assert_eq!(Fmi3::time(c), Some(1e-3));
            Fmi3::free(c);
        }
    }
}

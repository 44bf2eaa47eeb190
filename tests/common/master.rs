//! A co-simulation master over the FMU's C API, as an importer drives it: instantiate with a
//! logger, set parameters and start values, initialise, then set inputs, `fmi2DoStep` and get
//! outputs at every communication point. Shared by the coupling tests and the FMU bench.
// Each user takes what it needs of this helper.
#![allow(dead_code)]

use protection_valve::fmi::exports::*;
use protection_valve::fmi::logger::fixed_logger;
use protection_valve::fmi::types::*;
use protection_valve::fmi::variables::{self, VarType};
use std::ffi::{c_char, c_int, CStr, CString};

/// The messages one instance logged: `(status, category, text)`.
type Messages = std::sync::Mutex<Vec<(c_int, String, String)>>;

/// The logger as the FMU calls it: `logger(env, name, status, category, "%s", text)`. Rust
/// cannot define a variadic function: `fmi_shell::logger::fixed_logger` says why this
/// fixed-argument callee receives the variadic call.
unsafe extern "C" fn logger_fixed(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: c_int,
    category: fmi2String,
    _message: fmi2String,
    text: *const c_char,
) {
    let s = |p: *const c_char| {
        // SAFETY: the FMU passes NUL-terminated strings valid during the callback.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    };
    // SAFETY: env is the `Messages` box of the master that instantiated this instance.
    let messages = unsafe { &*(env as *const Messages) };
    if let Ok(mut m) = messages.lock() {
        m.push((status, s(category), s(text)));
    }
}

/// The value reference of a Real or Integer variable by name.
/// The table once per process (an importer reads its description once).
fn table() -> &'static [variables::Variable] {
    static TABLE: std::sync::OnceLock<Vec<variables::Variable>> = std::sync::OnceLock::new();
    TABLE.get_or_init(variables::table)
}

pub fn vr(name: &str) -> u32 {
    table()
        .iter()
        .find(|v| v.name == name)
        .map(|v| v.vr)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

pub fn vr_of(name: &str, ty: VarType) -> u32 {
    table()
        .iter()
        .find(|v| v.name == name && v.ty == ty)
        .map(|v| v.vr)
        .unwrap_or_else(|| panic!("no {ty:?} variable {name}"))
}

/// `fmi2SetReal`, `fmi2DoStep` and `fmi2GetReal` as an importer holds them: pointers the
/// compiler cannot see through (an importer's come from `dlsym`), so that the release build's
/// LTO inlines none of them into a master here, and a bench counts the functions as shipped.
#[derive(Clone, Copy)]
pub struct PointCalls {
    pub set_real: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Real,
    ) -> fmi2Status,
    pub do_step: unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status,
    pub get_real: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *mut fmi2Real,
    ) -> fmi2Status,
}

impl PointCalls {
    pub fn new() -> Self {
        std::hint::black_box(PointCalls {
            set_real: fmi2SetReal,
            do_step: fmi2DoStep,
            get_real: fmi2GetReal,
        })
    }
}

/// One FMU instance driven through the C API.
pub struct Master {
    c: fmi2Component,
    calls: PointCalls,
    messages: Box<Messages>,
    /// the master's clock: the last communication point reached
    pub t: f64,
}

impl Master {
    /// Instantiate, set up (`tolerance`, start 0, `stop`), set `values` in initialisation
    /// mode, and initialise.
    pub fn start(name: &str, tolerance: f64, stop: f64, values: &[(u32, f64)]) -> Master {
        Self::start_as(FMI2_COSIMULATION, name, tolerance, stop, values)
    }

    /// As [`Master::start`], for model exchange: the instance ends in event mode.
    pub fn exchange(name: &str, values: &[(u32, f64)]) -> Master {
        Self::start_as(0, name, 1e-6, f64::INFINITY, values)
    }

    fn start_as(
        fmu_type: i32,
        name: &str,
        tolerance: f64,
        stop: f64,
        values: &[(u32, f64)],
    ) -> Master {
        let (m, setup) = Self::initialising_as(fmu_type, name, tolerance, stop);
        assert_eq!(setup, fmi2Status::OK, "{}", m.log());
        assert_eq!(m.set_start_values(values), fmi2Status::OK, "{}", m.log());
        // SAFETY: c is a live instance.
        let s = unsafe { fmi2ExitInitializationMode(m.c) };
        assert_eq!(s, fmi2Status::OK, "{}", m.log());
        m
    }

    /// A co-simulation instance with the logger, set up (`tolerance`, start 0, no stop time)
    /// and left in initialisation mode; with the status of `fmi2SetupExperiment`.
    pub fn initialising(name: &str, tolerance: f64) -> (Master, fmi2Status) {
        Self::initialising_as(FMI2_COSIMULATION, name, tolerance, f64::INFINITY)
    }

    fn initialising_as(
        fmu_type: i32,
        name: &str,
        tolerance: f64,
        stop: f64,
    ) -> (Master, fmi2Status) {
        let m = Self::instantiated(fmu_type, name);
        let c = m.c;
        // SAFETY: c is a live instance.
        unsafe {
            let s = fmi2SetupExperiment(c, 1, tolerance, 0.0, i32::from(stop.is_finite()), stop);
            assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::OK);
            (m, s)
        }
    }

    /// An instance with the logger, just instantiated.
    pub fn instantiated(fmu_type: i32, name: &str) -> Master {
        let messages: Box<Messages> = Box::default();
        let env = (&*messages as *const Messages).cast_mut().cast();
        let logger = Some(fixed_logger(logger_fixed));
        let cb = fmi2CallbackFunctions {
            logger,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: env,
        };
        let cname = CString::new(name).unwrap_or_default();
        // as an importer has it, from the model description
        let guid = CString::new(variables::GUID).unwrap_or_default();
        // SAFETY: valid strings and callbacks for the duration of the call.
        let c = unsafe {
            fmi2Instantiate(
                cname.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate failed");
        Master {
            c,
            calls: PointCalls::new(),
            messages,
            t: 0.0,
        }
    }

    /// The instance, for calls made directly (the instruction-count bench).
    pub fn component(&self) -> fmi2Component {
        self.c
    }

    /// Switch the FMI logging categories on (all of them).
    pub fn log_all(&self) {
        // SAFETY: c is a live instance; no category list.
        let s = unsafe { fmi2SetDebugLogging(self.c, 1, 0, std::ptr::null()) };
        assert_eq!(s, fmi2Status::OK);
    }

    /// Start values and parameters as an importer sets them by name: each through the
    /// function of its variable's type (the Integers, such as `circuitPort`, by
    /// `fmi2SetInteger`), the Reals in one call.
    pub fn set_start_values(&self, values: &[(u32, f64)]) -> fmi2Status {
        let integer = |vr: u32| {
            table()
                .iter()
                .any(|v| v.vr == vr && v.ty == VarType::Integer)
        };
        let (ints, reals): (Vec<_>, Vec<_>) = values.iter().partition(|(vr, _)| integer(*vr));
        for (vr, x) in ints {
            // SAFETY: one value reference and one value.
            let s = unsafe { fmi2SetInteger(self.c, [vr].as_ptr(), 1, [x as i32].as_ptr()) };
            if s != fmi2Status::OK {
                return s;
            }
        }
        self.set(&reals)
    }

    pub fn set(&self, values: &[(u32, f64)]) -> fmi2Status {
        let vrs: Vec<u32> = values.iter().map(|v| v.0).collect();
        let vals: Vec<f64> = values.iter().map(|v| v.1).collect();
        // SAFETY: arrays of the announced length.
        unsafe { (self.calls.set_real)(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }

    pub fn get(&self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of the announced length.
        let s = unsafe { (self.calls.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        assert_eq!(s, fmi2Status::OK, "{}", self.log());
        out
    }

    /// `fmi2ExitInitializationMode`, for an instance made by [`Master::initialising`].
    pub fn exit_initialization(&self) -> fmi2Status {
        // SAFETY: c is a live instance.
        unsafe { fmi2ExitInitializationMode(self.c) }
    }

    /// `fmi2GetDirectionalDerivative` of `unknowns` along `seed` of `knowns`, as it answers.
    pub fn directional(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; unknowns.len()];
        // SAFETY: arrays of the announced lengths, a live instance.
        let s = unsafe {
            fmi2GetDirectionalDerivative(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        (s, out)
    }

    /// `fmi2GetRealOutputDerivatives` of `vrs` at `orders`, as it answers.
    pub fn output_derivatives(&self, vrs: &[u32], orders: &[i32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of the announced lengths, a live instance.
        let s = unsafe {
            fmi2GetRealOutputDerivatives(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        (s, out)
    }

    /// `fmi2GetReal` as it answers, whatever the status.
    pub fn try_get(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of the announced length.
        let s = unsafe { (self.calls.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }

    /// The messages logged with `status` (an fmi2Status code).
    pub fn logged_with(&self, status: fmi2Status) -> Vec<String> {
        self.messages
            .lock()
            .map(|m| {
                m.iter()
                    .filter(|(s, _, _)| *s == status as c_int)
                    .map(|(_, _, t)| t.clone())
                    .collect()
            })
            .unwrap_or_default()
    }

    /// Integer variables (the solver counters, the hybrid states).
    pub fn get_integers(&self, vrs: &[u32]) -> Vec<i32> {
        let mut out = vec![0; vrs.len()];
        // SAFETY: arrays of the announced length.
        let s = unsafe { fmi2GetInteger(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        assert_eq!(s, fmi2Status::OK, "{}", self.log());
        out
    }

    /// `fmi2DoStep(t, h)`; the clock moves on when it returns OK.
    pub fn step(&mut self, h: f64) -> fmi2Status {
        // SAFETY: c is a live instance.
        let s = unsafe { (self.calls.do_step)(self.c, self.t, h, 1) };
        if s == fmi2Status::OK {
            self.t += h;
        }
        s
    }

    /// `solverSteps`, `solverRejected`, `solverEvents`, `solverRhs`, `solverJacobians`.
    pub fn counters(&self) -> [i64; 5] {
        let names = variables::Counter::ALL.map(|c| vr_of(c.name(), VarType::Integer));
        let v = self.get_integers(&names);
        let mut out = [0; 5];
        for (o, x) in out.iter_mut().zip(v) {
            *o = i64::from(x);
        }
        out
    }

    pub fn log(&self) -> String {
        self.messages
            .lock()
            .map(|m| {
                m.iter()
                    .map(|(s, c, t)| format!("[{s}] {c}: {t}"))
                    .collect::<Vec<_>>()
                    .join("\n")
            })
            .unwrap_or_default()
    }

    pub fn logged(&self, needle: &str) -> bool {
        self.messages
            .lock()
            .map(|m| m.iter().any(|(_, _, t)| t.contains(needle)))
            .unwrap_or(false)
    }
}

impl Drop for Master {
    fn drop(&mut self) {
        // SAFETY: c is a live instance, not used again.
        unsafe {
            let _ = fmi2Terminate(self.c);
            fmi2FreeInstance(self.c);
        }
    }
}

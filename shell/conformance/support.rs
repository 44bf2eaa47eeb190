// What the conformance tests and an FMU's own hardening tests share over `Api`: instances
// named by their standard, their log, a fresh initialised instance.

use super::api::{Api, Instance, Kind, LOG};
use crate::fmu;
use fmi_shell::{Model as _, Status};
use std::ffi::CString;

/// `both! { fn name<A: Api>() { .. } }` makes the tests `name::fmi2` and `name::fmi3` of the
/// generic `name`, in a module where `Fmi2` and `Fmi3` (the faces) are in scope.
macro_rules! both {
    ($(#[$m:meta])* fn $name:ident<A: Api>() $body:block) => {
        $(#[$m])*
        fn $name<A: Api>() $body

        $(#[$m])*
        mod $name {
            use super::*;
            #[test]
            fn fmi2() {
                super::$name::<Fmi2>()
            }
            #[test]
            fn fmi3() {
                super::$name::<Fmi3>()
            }
        }
    };
}

/// An instance name of the standard `A`: messages are told apart by it, so that a test of
/// one standard is never passed by the other's log.
pub fn named<A: Api>(name: &str) -> String {
    format!("{}:{name}", A::PREFIX)
}

/// Whether the instance `name` (of [`named`]) logged a message containing `needle`.
pub fn logged_by<A: Api>(name: &str, needle: &str) -> bool {
    super::api::logged_by(&named::<A>(name), needle)
}

/// Whether an instance of the standard `A` logged a message containing `needle`.
pub fn said<A: Api>(needle: &str) -> bool {
    let prefix = named::<A>("");
    LOG.lock()
        .map(|l| {
            l.iter()
                .any(|m| m.0.starts_with(&prefix) && m.3.contains(needle))
        })
        .unwrap_or(false)
}

/// The FMI 2.0 GUID, which is the FMI 3.0 instantiation token too.
pub fn token() -> CString {
    CString::new(fmi_shell::variable::guid(&fmu::Model::variables())).unwrap_or_default()
}

/// An instance with debug logging on (by an odd true, 7).
pub fn instantiate<A: Api>(name: &str, kind: Kind) -> Instance {
    instantiate_logging::<A>(name, kind, 7)
}

pub fn instantiate_logging<A: Api>(name: &str, kind: Kind, logging_on: u8) -> Instance {
    // SAFETY: live strings; the face frees its copies right after the call.
    unsafe { A::instantiate(&named::<A>(name), kind, &token(), logging_on) }
}

/// Initialise `c` with the FMU's defaults and the inputs `fmu::DRIVE` sets.
pub unsafe fn initialise<A: Api>(c: Instance) {
    // SAFETY: c is a live instance; the arrays hold one element each.
    unsafe {
        A::enter_initialization(c, None, 0.0, None);
        for (vr, v) in fmu::DRIVE {
            A::set_real(c, [*vr].as_ptr(), 1, [*v].as_ptr());
        }
        A::exit_initialization(c);
    }
}

/// Take the fresh co-simulation instance `c` into one of the phases both interfaces share,
/// by number: 0 instantiated, 1 in initialisation mode, 2 initialised, 3 after a step, 4
/// terminated, 5 in the error state (a step of NaN refused).
pub unsafe fn into_phase<A: Api>(c: Instance, phase: u32) {
    // SAFETY: c is a live instance.
    unsafe {
        if phase >= 1 {
            A::enter_initialization(c, None, 0.0, None);
        }
        if phase >= 2 {
            A::exit_initialization(c);
        }
        if phase >= 3 {
            assert_eq!(A::do_step(c, 0.0, 1e-3, 1), Status::Ok);
        }
        if phase == 4 {
            assert_eq!(A::terminate(c), Status::Ok);
        }
        if phase == 5 {
            assert_eq!(A::do_step(c, 1e-3, f64::NAN, 1), Status::Error);
        }
    }
}

/// The output `fmu::OUTPUT` of `c`.
pub unsafe fn output<A: Api>(c: Instance) -> f64 {
    let mut v = f64::NAN;
    // SAFETY: c is a live instance; one value reference, one value.
    unsafe { A::get_real(c, [fmu::OUTPUT].as_ptr(), 1, &mut v) };
    v
}

/// A co-simulation instance, initialised with a tolerance and no stop time.
pub unsafe fn ready<A: Api>(name: &str) -> Instance {
    let c = instantiate::<A>(name, Kind::CoSimulation);
    assert!(!c.is_null());
    // SAFETY: c is a live instance.
    unsafe {
        assert_eq!(
            A::enter_initialization(c, Some(1e-6), 0.0, None),
            Status::Ok
        );
        assert_eq!(A::exit_initialization(c), Status::Ok);
    }
    c
}

/// `call` on a fresh initialised instance returns `expected`; the instance is freed after.
pub fn on_fresh<A: Api>(expected: Status, call: impl FnOnce(Instance) -> Status) {
    // SAFETY: live instances; the calls pass what each test says.
    unsafe {
        let c = ready::<A>("nulls");
        assert_eq!(call(c), expected);
        if expected == Status::Error {
            // The standard's error state: no step, values still readable, Reset leads out.
            assert_eq!(A::do_step(c, 0.0, 1e-3, 1), Status::Error);
            let vr = [fmu::OUTPUT];
            let mut v = 0.0;
            assert_eq!(A::get_real(c, vr.as_ptr(), 1, &mut v), Status::Ok);
            assert_eq!(A::reset(c), Status::Ok);
        }
        A::free(c);
    }
}

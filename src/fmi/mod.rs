//! The valve served by the FMI shell (`fmi-shell`): its variable table (INTERFACE.md) in
//! [`variables`], the model's side in [`valve`] and [`valve_state`], the C functions from the
//! shell's [`export_fmi2!`](fmi_shell::export_fmi2) (and, in `fmi3/valve`, `export_fmi3!`).

pub mod built;
mod circuit_port;
mod idle;
pub mod valve;
pub mod valve_state;
pub mod variables;

pub use fmi_shell::fmi2::exports::EXPORTS;
pub use fmi_shell::fmi2::types;
pub use fmi_shell::logger;

/// The 44 C functions of the valve's FMI 2.0 binary (its FMI 3.0 binary is `fmi3/valve`).
#[cfg(feature = "fmi2")]
pub mod exports {
    fmi_shell::export_fmi2!(super::valve::Valve);
    #[cfg(feature = "panic-injection")]
    pub use fmi_shell::ffi::PANIC_VR;
}

/// An instance of the valve FMU and what its FMU states hold.
pub mod instance {
    pub use super::valve::{Running, DEFAULT_TOLERANCE, TOLERANCE_RANGE};
    pub type Instance = fmi_shell::Instance<super::valve::Valve>;
    pub type Core = fmi_shell::Core<super::valve::Valve>;
    pub use fmi_shell::Phase;

    /// A logger of the valve's categories, for instances made outside `fmi2Instantiate`.
    pub fn logger(
        callback: super::types::fmi2CallbackLogger,
        name: std::ffi::CString,
    ) -> fmi_shell::logger::Logger {
        let target = callback.map_or(fmi_shell::logger::Callback::None, |cb| {
            fmi_shell::logger::Callback::Fmi2(cb, std::ptr::null_mut())
        });
        fmi_shell::logger::Logger::new(target, name, &super::valve::LOG_CATEGORIES)
    }
}

/// An instance stepped from 0 to `t` with the defaults, stop time `stop`, and its GUID: the
/// base of the FMU-state tests and the state fuzzer.
#[doc(hidden)]
pub fn stepped_instance(t: f64, stop: f64) -> (instance::Instance, String) {
    let mut inst = instance::Instance::new(instance::logger(None, c"t".to_owned()));
    let ok = inst
        .setup_experiment(None, 0.0, Some(stop))
        .and_then(|_| inst.enter_initialization_mode())
        .and_then(|_| inst.exit_initialization_mode())
        .and_then(|_| inst.do_step(0.0, t));
    debug_assert!(ok.is_ok(), "{ok:?}");
    let guid = inst.guid().to_string();
    (inst, guid)
}

/// Serialised FMU states of the valve.
pub mod fmustate {
    use super::instance::Core;
    pub use fmi_shell::state::reseal;

    pub fn serialize(core: &Core, guid: &str) -> Vec<u8> {
        fmi_shell::state::serialize(core, guid)
    }

    pub use fmi_shell::state::StateError;

    pub fn deserialize(buf: &[u8], guid: &str) -> Result<Core, StateError> {
        fmi_shell::state::deserialize(buf, guid)
    }
}

//! The valve served by the FMI shell (`fmi2-shell`): the model's side in [`valve`] and
//! [`valve_state`], the C functions from the shell's [`export_fmi2!`](fmi2_shell::export_fmi2).

pub mod valve;
pub mod valve_state;

pub use fmi2_shell::exports::EXPORTS;
pub use fmi2_shell::{logger, types};

/// The 34 C functions of the valve's binary.
pub mod exports {
    fmi2_shell::export_fmi2!(super::valve::Valve);
    #[cfg(feature = "panic-injection")]
    pub use fmi2_shell::exports::PANIC_VR;
}

/// An instance of the valve FMU and what its FMU states hold.
pub mod instance {
    pub use super::valve::{Running, DEFAULT_TOLERANCE, TOLERANCE_RANGE};
    pub type Instance = fmi2_shell::Instance<super::valve::Valve>;
    pub type Core = fmi2_shell::Core<super::valve::Valve>;
    pub use fmi2_shell::Phase;

    /// A logger of the valve's categories, for instances made outside `fmi2Instantiate`.
    pub fn logger(
        callback: super::types::fmi2CallbackLogger,
        name: std::ffi::CString,
    ) -> fmi2_shell::logger::Logger {
        fmi2_shell::logger::Logger::new(
            callback,
            std::ptr::null_mut(),
            name,
            &super::valve::LOG_CATEGORIES,
        )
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
    pub use fmi2_shell::state::reseal;

    pub fn serialize(core: &Core, guid: &str) -> Vec<u8> {
        fmi2_shell::state::serialize(core, guid)
    }

    pub use fmi2_shell::state::StateError;

    pub fn deserialize(buf: &[u8], guid: &str) -> Result<Core, StateError> {
        fmi2_shell::state::deserialize(buf, guid)
    }
}

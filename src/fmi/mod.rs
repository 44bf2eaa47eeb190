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

/// Serialised FMU states of the valve.
pub mod fmustate {
    use super::instance::Core;
    pub use fmi2_shell::state::reseal;

    pub fn serialize(core: &Core, guid: &str) -> Vec<u8> {
        fmi2_shell::state::serialize(core, guid)
    }

    pub fn deserialize(buf: &[u8], guid: &str) -> Result<Core, String> {
        fmi2_shell::state::deserialize(buf, guid)
    }
}

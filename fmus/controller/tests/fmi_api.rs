//! The PressureController FMU's C boundary: the shell's conformance tests
//! (`shell/conformance/`), which every FMU of the workspace runs in both standards, for the
//! controller.

mod fmu {
    pub use pressure_controller::exports as fmi2;
    pub use pressure_controller::Controller as Model;
    pub use pressure_controller_fmi3::exports as fmi3;

    /// `U`, which the controller holds at 0 (the valve open) while the circuit fills, and
    /// switches to `UOn` once the circuit is within its fill margin of the target.
    pub const OUTPUT: u32 = 2;
    pub const DRIVE: &[(u32, f64)] = &[(0, 9e5), (1, 12e5)];
    /// Whether three steps with every log category on log a debug line (the logging test
    /// then requires them): no: its steps log nothing at debug level (only a switch of U).
    pub const STEP_LOGS: bool = false;
}

#[path = "../../../shell/conformance/mod.rs"]
mod conformance;

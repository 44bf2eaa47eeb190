//! The PressureLimiter FMU's C boundary: the shell's conformance tests
//! (`shell/conformance/`), which every FMU of the workspace runs in both standards, for the limiter.

mod fmu {
    pub use pressure_limiter::exports as fmi2;
    pub use pressure_limiter::Limiter as Model;
    pub use pressure_limiter_fmi3::exports as fmi3;

    /// `U`, which a measured pressure above the band switches on one sample period on.
    pub const OUTPUT: u32 = 1;
    pub const DRIVE: &[(u32, f64)] = &[(0, 9e5)];
    /// Whether three steps with every log category on log a debug line (the logging test
    /// then requires them): no: its steps log nothing at debug level (the limiter only at a switch).
    pub const STEP_LOGS: bool = false;
}

#[path = "../../../shell/conformance/mod.rs"]
mod conformance;

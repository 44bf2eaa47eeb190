//! The FirstOrderLag FMU's C boundary: the shell's conformance tests
//! (`shell/conformance/`), which every FMU of the workspace runs in both standards, for the lag.

mod fmu {
    pub use first_order_lag::exports as fmi2;
    pub use first_order_lag::Lag as Model;
    pub use first_order_lag_fmi3::exports as fmi3;

    /// `y`, which `u = 1` drives.
    pub const OUTPUT: u32 = 1;
    pub const DRIVE: &[(u32, f64)] = &[(0, 1.0)];
    /// Whether three steps with every log category on log a debug line (the logging test
    /// then requires them): yes.
    pub const STEP_LOGS: bool = true;
}

#[path = "../../../shell/conformance/mod.rs"]
mod conformance;

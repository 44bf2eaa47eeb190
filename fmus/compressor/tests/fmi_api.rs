//! The Compressor FMU's C boundary: the shell's conformance tests
//! (`shell/conformance/`), which every FMU of the workspace runs in both standards, for the compressor.

mod fmu {
    pub use air_compressor::exports as fmi2;
    pub use air_compressor::Compressor as Model;
    pub use air_compressor_fmi3::exports as fmi3;

    /// `mDelivered`, which a step at the default speed raises.
    pub const OUTPUT: u32 = 5;
    pub const DRIVE: &[(u32, f64)] = &[];
    /// Whether three steps with every log category on log a debug line (the logging test
    /// then requires them): no: its steps log nothing at debug level (the limiter only at a switch).
    pub const STEP_LOGS: bool = false;
}

#[path = "../../../shell/conformance/mod.rs"]
mod conformance;

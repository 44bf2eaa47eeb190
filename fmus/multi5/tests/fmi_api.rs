//! The MultiCircuitValve5 FMU's C boundary: the shell's conformance tests
//! (`shell/conformance/`), which every FMU of the workspace runs in both standards, for the
//! five-element multi-circuit valve.

mod fmu {
    pub use multi_circuit_valve5::exports as fmi2;
    pub use multi_circuit_valve5::MultiCircuitValve5 as Model;
    pub use multi_circuit_valve5_fmi3::exports as fmi3;

    /// `mSupply`, which the default supply flow raises.
    pub const OUTPUT: u32 = 90;
    pub const DRIVE: &[(u32, f64)] = &[];
    /// Whether three steps with every log category on log a debug line (the logging test
    /// then requires them): no: its steps log nothing at debug level.
    pub const STEP_LOGS: bool = false;
}

#[path = "../../../shell/conformance/mod.rs"]
mod conformance;

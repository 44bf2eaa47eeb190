//! The BrakeCircuit FMU's C boundary: the shell's conformance tests
//! (`shell/conformance/`), which every FMU of the workspace runs in both standards, for the circuit.

mod fmu {
    pub use brake_circuit::exports as fmi2;
    pub use brake_circuit::Circuit as Model;
    pub use brake_circuit_fmi3::exports as fmi3;

    /// `pReservoir`, which a valve at 9 bar raises.
    pub const OUTPUT: u32 = 5;
    pub const DRIVE: &[(u32, f64)] = &[(0, 9e5)];
    /// Whether three steps with every log category on log a debug line (the logging test
    /// then requires them): no: its steps log nothing at debug level (the limiter only at a switch).
    pub const STEP_LOGS: bool = false;
}

#[path = "../../../shell/conformance/mod.rs"]
mod conformance;

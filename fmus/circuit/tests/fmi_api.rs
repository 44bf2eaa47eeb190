//! The BrakeCircuit FMU's C boundary: the shell's conformance tests
//! (`shell/conformance/fmi_api.rs`), which every FMU of the workspace runs, for the circuit.
#![allow(clippy::missing_safety_doc)]

mod fmu {
    pub use brake_circuit::exports;
    pub use brake_circuit::Circuit as Model;

    /// `pReservoir`, which a valve at 9 bar raises.
    pub const OUTPUT: u32 = 5;
    pub const DRIVE: &[(u32, f64)] = &[(0, 9e5)];
}

include!("../../../shell/conformance/fmi_api.rs");

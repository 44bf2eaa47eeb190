//! The Compressor FMU's C boundary: the shell's conformance tests
//! (`shell/conformance/fmi_api.rs`), which every FMU of the workspace runs, for the compressor.
#![allow(clippy::missing_safety_doc)]

mod fmu {
    pub use air_compressor::exports;
    pub use air_compressor::Compressor as Model;

    /// `mDelivered`, which a step at the default speed raises.
    pub const OUTPUT: u32 = 5;
    pub const DRIVE: &[(u32, f64)] = &[];
}

include!("../../../shell/conformance/fmi_api.rs");

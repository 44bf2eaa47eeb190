//! The PressureLimiter FMU's C boundary: the shell's conformance tests
//! (`shell/conformance/fmi_api.rs`), which every FMU of the workspace runs, for the limiter.
#![allow(clippy::missing_safety_doc)]

mod fmu {
    pub use pressure_limiter::exports;
    pub use pressure_limiter::Limiter as Model;

    /// `U`, which a measured pressure above the band switches on one sample period on.
    pub const OUTPUT: u32 = 1;
    pub const DRIVE: &[(u32, f64)] = &[(0, 9e5)];
}

include!("../../../shell/conformance/fmi_api.rs");

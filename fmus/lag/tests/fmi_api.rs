//! The FirstOrderLag FMU's C boundary: the shell's conformance tests
//! (`shell/conformance/fmi_api.rs`), which every FMU of the workspace runs, for the lag.
#![allow(clippy::missing_safety_doc)]

mod fmu {
    pub use first_order_lag::exports;
    pub use first_order_lag::Lag as Model;

    /// `y`, which `u = 1` drives.
    pub const OUTPUT: u32 = 1;
    pub const DRIVE: &[(u32, f64)] = &[(0, 1.0)];
}

include!("../../../shell/conformance/fmi_api.rs");

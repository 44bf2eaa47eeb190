//! The valve FMU's C boundary: the shell's conformance tests (`shell/conformance/fmi_api.rs`),
//! which every FMU of the workspace runs, for the valve.
#![allow(clippy::missing_safety_doc)]

mod fmu {
    pub use protection_valve::fmi::exports;
    pub use protection_valve::fmi::valve::Valve as Model;
    use protection_valve::fmi::variables::VR_STATE;
    use protection_valve::model::state::q;

    /// `p1`, which the fill-up (the default) raises.
    pub const OUTPUT: u32 = VR_STATE + q::P1 as u32;
    pub const DRIVE: &[(u32, f64)] = &[];
}

include!("../shell/conformance/fmi_api.rs");

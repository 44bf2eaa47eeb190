//! The valve FMU's C boundary in both standards: the shell's conformance tests
//! (`shell/conformance/`), which every FMU of the workspace runs, for the valve.

mod fmu {
    pub use protection_valve::fmi::exports as fmi2;
    pub use protection_valve::fmi::valve::Valve as Model;
    use protection_valve::fmi::variables::VR_STATE;
    use protection_valve::model::state::q;
    pub use protection_valve_fmi3::exports as fmi3;

    /// `p1`, which the fill-up (the default) raises.
    pub const OUTPUT: u32 = VR_STATE + q::P1 as u32;
    pub const DRIVE: &[(u32, f64)] = &[];
}

#[path = "../shell/conformance/mod.rs"]
mod conformance;

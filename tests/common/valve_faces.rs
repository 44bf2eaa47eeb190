//! The valve as the shell's conformance faces see it (`shell/conformance/`): its model, its
//! FMI 2.0 and FMI 3.0 exports, an output a step moves and the inputs that move it. The module
//! `fmu` of `tests/fmi_api.rs` and `tests/hardening.rs`.

pub use protection_valve::fmi::exports as fmi2;
pub use protection_valve::fmi::valve::Valve as Model;
use protection_valve::fmi::variables::VR_STATE;
use protection_valve::model::state::q;
pub use protection_valve_fmi3::exports as fmi3;

/// `p1`, which the fill-up (the default) raises.
pub const OUTPUT: u32 = VR_STATE + q::P1 as u32;
pub const DRIVE: &[(u32, f64)] = &[];
/// Whether three steps with every log category on log a debug line (the logging test
/// then requires them): yes. Read by the conformance tests of `tests/fmi_api.rs`, not by
/// `tests/hardening.rs`, which shares this module.
#[allow(dead_code)]
pub const STEP_LOGS: bool = true;

//! The valve FMU's C boundary in both standards: the shell's conformance tests
//! (`shell/conformance/`), which every FMU of the workspace runs, for the valve.

#[path = "common/valve_faces.rs"]
mod fmu;

#[path = "../shell/conformance/mod.rs"]
mod conformance;

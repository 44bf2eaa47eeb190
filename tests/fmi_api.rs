//! The valve FMU's C boundary in both standards: the shell's conformance tests
//! (`shell/conformance/`), which every FMU of the workspace runs, for the valve.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

#[path = "common/valve_faces.rs"]
mod fmu;

#[path = "../shell/conformance/mod.rs"]
mod conformance;

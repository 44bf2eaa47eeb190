// The C boundary of an FMU of the shell, called from Rust in both standards: the module of
// each FMU's `tests/fmi_api.rs`, which defines `mod fmu` (its `Model`, its FMI 2.0 exports as
// `fmi2` and its FMI 3.0 exports as `fmi3`, a Real output `OUTPUT` that a step moves, and the
// inputs `DRIVE` that make it move).
//
// The tests (`tests.rs`) are written once against the [`api::Api`] trait and run for each
// standard's face (`fmi2.rs`, `fmi3.rs`); what one standard has and the other lacks (FMI
// 2.0's status queries and fmi2SetupExperiment, FMI 3.0's adjoint derivatives and Step Mode)
// is each face's own calls, which the random sequences mix in. NULL pointers, zero-length
// arrays, odd booleans, callbacks and names freed by the importer right after instantiation,
// FMU states, random call sequences and (with the `panic-injection` feature) a panic inside a
// call.
// Tests fail loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::indexing_slicing,
    clippy::panic,
    clippy::unwrap_used,
    clippy::expect_used
)]

#[macro_use]
pub mod support;
pub mod api;
pub mod fmi2;
pub mod fmi3;
mod tests;

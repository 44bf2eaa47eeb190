//! `MultiCircuitValve`: the multi-circuit protection valve with four elements on one inlet
//! gallery, the binary of [`multi_circuit_part`]'s part with `K = 4` (the five-element
//! binary is `fmus/multi5`). The part lives in a crate of its own because one library exports
//! the FMI functions of one model, and a binary that depended on another FMU's crate would
//! export both.

pub use multi_circuit_part::*;

/// The C functions of the binary.
#[cfg(feature = "fmi2")]
pub mod exports {
    fmi_shell::export_fmi2!(multi_circuit_part::MultiCircuitValve);
}

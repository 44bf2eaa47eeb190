//! `MultiCircuitValve5`: the multi-circuit protection valve with five elements on one inlet
//! gallery, for the trucks whose air-processing unit protects five circuits. The part is
//! `multi_circuit_part`'s ([`multi_circuit_part::Multi`] with `K = 5`); this crate is its
//! binary, since one library can export the FMI functions of one model only.

pub use multi_circuit_part::MultiCircuitValve5;

/// The C functions of the binary.
#[cfg(feature = "fmi2")]
pub mod exports {
    fmi_shell::export_fmi2!(multi_circuit_part::MultiCircuitValve5);
}

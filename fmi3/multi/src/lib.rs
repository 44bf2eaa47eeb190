//! The FMI 3.0 binary of the multi-circuit valve: exactly the 75 functions of `fmi3Functions.h`.

/// The C functions of the binary.
pub mod exports {
    fmi_shell::export_fmi3!(multi_circuit_part::MultiCircuitValve);
}

//! The FMI 3.0 binary of the brake circuit: exactly the 75 functions of `fmi3Functions.h`.

/// The C functions of the binary.
pub mod exports {
    fmi_shell::export_fmi3!(brake_circuit::Circuit);
}

//! The FMI 3.0 binary of the pressure controller: exactly the 75 functions of `fmi3Functions.h`.

/// The C functions of the binary.
pub mod exports {
    fmi_shell::export_fmi3!(pressure_controller::Controller);
}

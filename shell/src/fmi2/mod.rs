//! The FMI 2.0 face of the shell: its C types, its 44 functions over the neutral instance, and
//! [`export_fmi2!`](crate::export_fmi2), which makes them one FMU's `extern "C"` symbols.

mod export_macro;
pub mod exports;
mod status;
pub mod types;

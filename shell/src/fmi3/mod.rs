//! The FMI 3.0 face of the shell: its C types, the functions whose signatures are its own,
//! and [`export_fmi3!`](crate::export_fmi3), which makes the 75 functions one FMU's
//! `extern "C"` symbols over the neutral instance.

mod export_macro;
pub mod exports;
mod extras;
pub mod types;

//! What the FMUs of the workspace share of gas dynamics: equations written once over the
//! [`scalar::Scalar`] trait (for `f64`, and for dual numbers that give exact Jacobians), and
//! compressible orifice flow with the laminar blend near equal pressures ([`orifice`]).
#![deny(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing,
    clippy::undocumented_unsafe_blocks
)]

pub mod orifice;
pub mod scalar;

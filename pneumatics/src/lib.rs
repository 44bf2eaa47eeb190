//! What the FMUs of the workspace share of gas dynamics: equations written once over the
//! [`scalar::Scalar`] trait (for `f64`, and for dual numbers that give exact Jacobians), and
//! compressible orifice flow with the laminar blend near equal pressures ([`orifice`]).

pub mod orifice;
pub mod scalar;

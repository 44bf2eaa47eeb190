//! The protection valve model of record (`shared/MODEL.md`), free of FFI and solver concerns:
//! it knows no FMI type (its variable table, the FMU's, is the FMI layer's: `src/fmi/variables.rs`).
//! A crate of its own so that the FMU's build script can derive what does not depend on run
//! time (the `ModelStructure` dependency pattern) from the same equations the FMU integrates.
//!
//! | MODEL.md section | module |
//! |---|---|
//! | Variables, parameters, gas constants | [`params`], [`state`] |
//! | Conservation equations, mechanics, electromagnetics | [`equations`] |
//! | Orifice flow | [`orifice`] |
//! | Hybrid items and their switching surfaces | [`mode`], [`surfaces`] |
//! | several elements on one inlet gallery (the multi-circuit valve) | [`gallery`] |
//! | the states' physical scales (the solver's tolerances) | [`scales`] |
//! | exact Jacobian | [`jacobian`] (dual numbers from [`scalar`]) |
//! | directional derivatives, `ModelStructure` dependencies | [`linear`], [`structure`] |

/// Compressible orifice flow and dual numbers: shared with the other FMUs of the workspace.
pub use pneumatics::{orifice, scalar};

pub mod equations;
pub mod gallery;
pub mod jacobian;
pub mod linear;
pub mod mode;
pub mod outputs;
pub mod params;
pub mod scales;
pub mod state;
pub mod structure;
pub mod surfaces;

pub use equations::{evaluate, rhs, Evaluation};
pub use jacobian::{input_jacobians, rhs_and_jacobian};
pub use mode::{HybridReport, Mode, MvRegion, PvRegion};
pub use params::{Params, Violation, MU0, PARAMETERS};
pub use state::{check_inputs, check_state, Inputs, State, ND, NQ};

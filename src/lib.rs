//! Electronically actuated protection valve of a truck air-brake system: the model of record,
//! its stiff hybrid integrator and (in later layers) the FMI 2.0 co-simulation shell.

pub mod fmi;
/// The model of record, a crate of its own so that the build script can use it (`build.rs`).
pub use valve_model as model;
pub mod simulation;
/// The stiff hybrid integrator, a crate of its own so that every FMU of the workspace can use it.
pub use hybrid_solver as solver;

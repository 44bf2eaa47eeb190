//! The protection valve FMU (an electronically actuated protection valve of a truck air-brake
//! system): the valve as a model of the FMI shell (`fmi`: its variable table, its step, its
//! FMU state) and as a system of the stiff hybrid integrator (`simulation`), over the model
//! of record (`model`). The shell (`fmi-shell`) makes the FMI 2.0 and 3.0 functions of it.

pub mod fmi;
/// The model of record, a crate of its own so that the build script can use it (`build.rs`).
pub use valve_model as model;
pub mod simulation;
/// The stiff hybrid integrator, a crate of its own so that every FMU of the workspace can use it.
pub use hybrid_solver as solver;

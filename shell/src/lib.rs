//! An FMI 2.0 co-simulation shell for any model: the C types, the state machine with one table
//! of allowed phases per function, typed errors turned into a status and a log line at the C
//! boundary, logging by category, FMU states, and the 44 exported functions written once.
//! A model implements [`model::Model`]; its `cdylib` crate invokes [`export_fmi2!`].
#![deny(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing,
    clippy::undocumented_unsafe_blocks
)]

pub mod call;
pub mod error;
mod export_macro;
pub mod exports;
pub mod instance;
pub mod logger;
pub mod model;
pub mod state;
pub mod types;
pub mod variable;

pub use call::{Call, Phase};
pub use error::{at_least, CallError, Fail, ModelError, Violations};
pub use instance::{Core, Instance, Outcome};
pub use model::{
    clock_slack, DefaultExperiment, EventUpdate, Exchange, Experiment, Info, Log, Model, Restore,
    StepRequest,
};
pub use variable::{Causality, Initial, VarType, Variability, Variable};

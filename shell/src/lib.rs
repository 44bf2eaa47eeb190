//! An FMI shell for any model: a standard-neutral core (the instance and its state machine
//! with one table of allowed phases per function and standard, typed errors turned into a
//! status and a log line at the C boundary, logging by category, FMU states, the variable
//! table) under one face per standard ([`fmi2`], [`fmi3`]: the C types and the functions,
//! written once). A model implements [`model::Model`]; its `cdylib` crate invokes
//! [`export_fmi2!`] or [`export_fmi3!`].

pub mod call;
pub mod error;
pub mod ffi;
pub mod fmi2;
pub mod fmi3;
pub mod instance;
pub mod logger;
pub mod model;
pub mod state;
pub mod status;
pub mod variable;

pub use call::{Call, Phase};
pub use error::{at_least, CallError, Fail, ModelError, Violations};
pub use instance::{Core, Instance, Outcome};
pub use model::{
    clock_slack, sample_instants, DefaultExperiment, EventUpdate, Exchange, Experiment, Info, Log,
    Model, Restore, StepRequest,
};
/// The declaration crate, for [`declared_values!`]'s expansion.
pub use model_fields;
pub use status::{Standard, Status};
pub use variable::{Causality, Initial, VarType, Variability, Variable};

//! The FMI 2.0 co-simulation shell: C types, logging, the instance state machine, FMU states,
//! and the exported C functions.

pub mod exports;
pub mod fmustate;
pub mod instance;
pub mod logger;
pub mod types;

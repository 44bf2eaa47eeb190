//! The multi-circuit protection valve of a truck's air-processing unit as a model,
//! of which the paper's valve is one element (issue 31). `K` elements of the model of record
//! on one inlet gallery ([`valve_model::gallery`]), integrated together by one stiff solver
//! with located events, so that the gallery, a few litres shared by every open element, is
//! never cut between FMUs (where a 10 ms coupling step rings by bars).
//!
//! | module | what it holds |
//! |---|---|
//! | [`system`] | the gallery with its elements as the solver's [`hybrid_solver::System`], driven by held inputs |
//! | [`variables`] | the variable table: the part's rows and each element's, with value references by rule |
//! | [`own_names`] | the names of the rows the part adds to each element (shared with `build.rs`, which makes every element's name) |
//! | [`part`] | the part as the FMI shell's [`fmi_shell::Model`]: values, start, step, circuit port accounting |
//! | [`part_state`] | its share of a serialised FMU state, checked when read |
//!
//! The FMU binaries are `fmus/multi` ([`MultiCircuitValve`], four elements) and `fmus/multi5`
//! ([`MultiCircuitValve5`], five).

mod built;
pub mod own_names;
pub mod part;
pub mod part_state;
pub mod system;
pub mod variables;

pub use part::{Multi, MultiCircuitValve, MultiCircuitValve5};
pub use system::{index, GallerySystem, P_GALLERY};

//! Packaging of the protection valve FMU: `modelDescription.xml` and the documentation are
//! generated from the variable table; the archive is reproducible byte for byte.

pub mod archive;
pub mod binaries;
pub mod docs;
pub mod model_description;
pub mod units;
pub mod validation;

//! Packaging of the FMUs of the workspace: `modelDescription.xml` and the documentation are
//! generated from each model's variable table; the archive is reproducible byte for byte.

pub mod archive;
pub mod binaries;
pub mod docs;
pub mod macho;
pub mod model_description;
pub mod package;
pub mod units;
pub mod validation;

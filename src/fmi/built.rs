//! What the build script (`build.rs`) derived: the `ModelStructure` dependency lists of the
//! model of record and the GUID, as constants.
include!(concat!(env!("OUT_DIR"), "/built.rs"));

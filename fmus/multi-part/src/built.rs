//! What the build script made (`build.rs`): every element's names, the outputs' dependencies.
include!(concat!(env!("OUT_DIR"), "/built.rs"));

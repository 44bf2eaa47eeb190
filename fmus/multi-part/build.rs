//! Makes at build time what does not depend on run time, so that no instantiation pays for it
//! and nothing outlives the library: every element's name of each variable
//! (`element[i].<name>`, a string constant, for the model of record's inputs, states,
//! outputs and parameters and the part's own rows) and the outputs' direct dependencies on
//! the knowns, derived from the model of record itself (`valve-model`, a build dependency).
//! Writes `$OUT_DIR/built.rs`, which `src/built.rs` includes.
// A build script stops the build by panicking, with the reason: that is its error path.
#![allow(
    clippy::panic,
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing
)]

use std::fmt::Write as _;
use valve_model::outputs::OUTPUTS;
use valve_model::params::PARAMETERS;
use valve_model::state::{INPUTS, STATES};

#[path = "src/own_names.rs"]
mod own_names;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=src/own_names.rs");
    let mut names: Vec<&str> = INPUTS.iter().map(|f| f.name).collect();
    names.extend(STATES.iter().map(|s| s.field.name));
    names.extend(OUTPUTS.iter().map(|o| o.field.name));
    names.extend(PARAMETERS.iter().map(|f| f.name));
    names.extend(own_names::PORTS);
    names.extend([own_names::CIRCUIT_STEP, own_names::CIRCUIT_NEXT]);
    names.extend(own_names::STARTS);
    names.sort_unstable();
    names.dedup();
    let mut out = String::new();
    let _ = writeln!(
        out,
        "/// Element `i`'s (from 0) name of variable `name`.\n\
         pub fn element_name(i: usize, name: &str) -> Option<&'static str> {{\n    Some(match (i, name) {{"
    );
    for i in 0..own_names::MAX_ELEMENTS {
        for n in &names {
            let _ = writeln!(out, "        ({i}, {n:?}) => \"element[{}].{n}\",", i + 1);
        }
    }
    let _ = writeln!(out, "        _ => return None,\n    }})\n}}");
    let _ = writeln!(
        out,
        "/// The gallery's name of state `name` of the model of record.\n\
         pub fn gallery_name(name: &str) -> Option<&'static str> {{\n    Some(match name {{"
    );
    for s in &STATES {
        let n = s.field.name;
        let _ = writeln!(out, "        {n:?} => \"gallery.{n}\",");
    }
    let _ = writeln!(out, "        _ => return None,\n    }})\n}}");
    let outputs = valve_model::structure::derive().outputs;
    let lists = outputs.iter().fold(String::new(), |mut s, l| {
        let _ = write!(s, "&{l:?}, ");
        s
    });
    let _ = writeln!(
        out,
        "/// `valve_model::structure::derive().outputs`: the knowns of `OUTPUTS[k]`.\n\
         pub const OUTPUTS: [&[&str]; {}] = [{lists}];",
        outputs.len()
    );
    let path = std::path::Path::new(&std::env::var("OUT_DIR").unwrap_or_default()).join("built.rs");
    std::fs::write(&path, out).unwrap_or_else(|e| panic!("cannot write {}: {e}", path.display()));
}

//! Derives at build time what does not depend on run time, so that no instantiation pays for
//! it: the `ModelStructure` dependency lists, from the model of record itself (the
//! `valve-model` crate, a build dependency: the same equations the FMU integrates), and the
//! GUID, as the packaging step wrote it into `modelDescription/modelDescription.xml` (a hash
//! of the variable table; `fmi::variables`'s tests check that it is the table's). Writes
//! `$OUT_DIR/built.rs`, which `src/fmi/built.rs` includes.
// A build script stops the build by panicking, with the reason: that is its error path.
#![allow(
    clippy::panic,
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing
)]

use std::fmt::Write as _;
use valve_model::structure;

const DESCRIPTION: &str = "modelDescription/modelDescription.xml";

/// `&["a", "b"], ` for each list.
fn lists(of: &[Vec<&str>]) -> String {
    of.iter().fold(String::new(), |mut s, l| {
        let _ = write!(s, "&{l:?}, ");
        s
    })
}

fn guid(xml: &str) -> Option<&str> {
    let start = xml.find(" guid=\"")? + " guid=\"".len();
    let len = xml.get(start..)?.find('"')?;
    xml.get(start..start + len)
}

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed={DESCRIPTION}");
    let xml = std::fs::read_to_string(DESCRIPTION)
        .unwrap_or_else(|e| panic!("cannot read {DESCRIPTION}: {e}"));
    let guid = guid(&xml).unwrap_or_else(|| panic!("{DESCRIPTION} has no guid attribute"));
    let s = structure::derive();
    let mut out = String::new();
    let parts = [
        (
            "DERIVATIVES",
            "derivatives",
            "the knowns of `der(q[k])`",
            &s.derivatives,
        ),
        (
            "OUTPUTS",
            "outputs",
            "the knowns of `OUTPUTS[k]`",
            &s.outputs,
        ),
        (
            "PORT_FLOWS",
            "port_flows",
            "the knowns of `PORT_FLOWS[k]`",
            &s.port_flows,
        ),
    ];
    for (name, field, what, of) in parts {
        let _ = writeln!(
            out,
            "/// `valve_model::structure::derive().{field}`: {what}.\n\
             pub const {name}: [&[&str]; {}] = [{}];",
            of.len(),
            lists(of)
        );
    }
    let _ = writeln!(
        out,
        "/// The GUID of `{DESCRIPTION}`.\npub const GUID: &str = {guid:?};"
    );
    let path = std::path::Path::new(&std::env::var("OUT_DIR").unwrap_or_default()).join("built.rs");
    std::fs::write(&path, out).unwrap_or_else(|e| panic!("cannot write {}: {e}", path.display()));
}

//! The committed model descriptions (FMI 2.0 and 3.0) are what the variable table generates,
//! and the archive is reproducible.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use fmi_shell::Model;
use packaging::{archive, model_description};
use protection_valve::fmi::valve::Valve;
use protection_valve::fmi::variables;
use std::path::Path;

#[test]
fn committed_model_descriptions_match_the_table() {
    let vars = variables::table();
    let guid = variables::guid(&vars);
    let offers = model_description::Offers::of::<Valve>();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription");
    for (generated, path) in [
        (
            model_description::generate(&Valve::INFO, &vars, &guid, offers),
            root.join("modelDescription.xml"),
        ),
        (
            model_description::generate3(&Valve::INFO, &vars, &guid, offers),
            root.join("fmi3/modelDescription.xml"),
        ),
    ] {
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(generated.is_ok(), "{generated:?}");
        let generated = generated.unwrap_or_default();
        assert!(
            committed == generated,
            "{} differs from what the variable table generates: run `cargo run --release -p packaging -- --write-model-description` and review the diff",
            path.display()
        );
    }
    // The GUID changes exactly when the table does.
    let mut changed = vars.clone();
    changed[0].description.push('!');
    assert_ne!(variables::guid(&changed), variables::guid(&vars));
    assert_eq!(variables::guid(&variables::table()), variables::guid(&vars));
}

#[test]
fn archive_is_reproducible_and_refuses_bad_paths() {
    let entries = vec![
        ("modelDescription.xml".to_string(), b"<x/>".to_vec()),
        (
            "binaries/linux64/ProtectionValve.so".to_string(),
            vec![1, 2, 3],
        ),
    ];
    let a = archive::build(&entries);
    let b = archive::build(&entries);
    assert!(a.is_ok());
    assert_eq!(a, b);
    for bad in ["/abs", "./rel", "back\\slash"] {
        assert!(
            archive::build(&[(bad.to_string(), vec![])]).is_err(),
            "{bad}"
        );
    }
}

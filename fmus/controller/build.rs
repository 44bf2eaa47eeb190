//! The table of what one release admits (`release-table.csv`, made from the valve model by
//! `python/release_study.py --table`) as a Rust constant, so that the controller reads it
//! without parsing or allocating. The grid it is on is checked against the header.
// A build script stops the build by panicking, with the reason: that is its error path.
#![allow(
    clippy::panic,
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing
)]

use std::fmt::Write as _;

fn main() {
    println!("cargo:rerun-if-changed=release-table.csv");
    let text = std::fs::read_to_string("release-table.csv").expect("release-table.csv");
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let lengths: Vec<f64> = header[2..]
        .iter()
        .map(|h| {
            h.trim_end_matches("ms")
                .parse::<f64>()
                .expect("a length in ms")
                * 1e-3
        })
        .collect();
    let mut circuits: Vec<f64> = Vec::new();
    let mut leads: Vec<f64> = Vec::new();
    let mut rows: Vec<Vec<f64>> = Vec::new();
    for line in lines {
        let cols: Vec<f64> = line
            .split(',')
            .map(|c| c.parse().expect("a number"))
            .collect();
        assert_eq!(cols.len(), lengths.len() + 2, "{line}");
        if !circuits.contains(&cols[0]) {
            circuits.push(cols[0]);
        }
        if !leads.contains(&cols[1]) {
            leads.push(cols[1]);
        }
        rows.push(cols[2..].to_vec());
    }
    assert_eq!(rows.len(), circuits.len() * leads.len(), "a full grid");
    let even = |v: &[f64]| {
        v.windows(2)
            .all(|w| ((w[1] - w[0]) - (v[1] - v[0])).abs() < 1e-9 * v[1].abs().max(1.0))
    };
    assert!(
        even(&circuits) && even(&leads) && even(&lengths),
        "an evenly spaced grid"
    );
    let mut out = String::new();
    let grid = |name: &str, v: &[f64]| {
        format!(
            "/// {name}: first, spacing, count.\npub const {}: (f64, f64, usize) = ({:?}, {:?}, {});\n",
            name.to_uppercase().replace(' ', "_"),
            v[0],
            v[1] - v[0],
            v.len()
        )
    };
    out.push_str(&grid("circuit grid", &circuits));
    out.push_str(&grid("lead grid", &leads));
    out.push_str(&grid("length grid", &lengths));
    let _ = writeln!(
        out,
        "/// The pressure (Pa) one release admits into {} L, as `TABLE[circuit][lead][length]`.\npub static TABLE: [[[f64; {}]; {}]; {}] = [",
        1.5,
        lengths.len(),
        leads.len(),
        circuits.len()
    );
    for i in 0..circuits.len() {
        out.push_str("  [\n");
        for j in 0..leads.len() {
            let row = &rows[i * leads.len() + j];
            let _ = writeln!(
                out,
                "    [{}],",
                row.iter()
                    .map(|x| format!("{x:?}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
        }
        out.push_str("  ],\n");
    }
    out.push_str("];\n");
    let path = std::path::Path::new(&std::env::var("OUT_DIR").unwrap()).join("table.rs");
    std::fs::write(&path, out).unwrap_or_else(|e| panic!("cannot write {}: {e}", path.display()));
}

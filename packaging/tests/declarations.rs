//! Every companion FMU's variable rows come from its one declaration (`model_fields::declare!`
//! with `fmi_shell::declared_values!`): no row built by hand, no value reference written as a
//! number outside a group's `at`. The valve's rows are each made from a declared field too
//! (`fmi_shell::variable::declared_row`), in the order its table gives them.
// A test fails loudly: the workspace's deny list is for what ships.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::{Path, PathBuf};

/// What builds a row, or a value reference, outside the declaration.
const FORBIDDEN: [(&str, &str); 8] = [
    ("Variable::new", "a row built by hand"),
    ("Variable::real", "a row built by hand"),
    ("Variable::output", "a row built by hand"),
    ("Variable {", "a row built by hand"),
    ("fn variables(", "a variable table written by hand"),
    (
        "declared_rows(",
        "rows made of another list than the model's declaration",
    ),
    (".vr =", "a value reference set by hand"),
    ("vr: ", "a value reference written outside a group's `at`"),
];

/// The problems of one source text, each with its line.
fn problems(file: &str, text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let code = line.split("//").next().unwrap_or("");
        for (pattern, why) in FORBIDDEN {
            // a function returning a row is no row built
            if code.contains(pattern) && !code.contains(&format!("-> {pattern}")) {
                out.push(format!("{file}:{}: {why}: {}", n + 1, line.trim()));
            }
        }
    }
    out
}

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

const COMPANIONS: [&str; 5] = ["lag", "limiter", "compressor", "circuit", "controller"];

#[test]
fn no_companion_builds_a_row_outside_its_declaration() {
    let mut found = Vec::new();
    for name in COMPANIONS {
        for top in ["fmus", "fmi3"] {
            let mut files = Vec::new();
            sources(&root().join(top).join(name).join("src"), &mut files);
            assert!(!files.is_empty(), "{top}/{name}/src has no sources");
            for f in files {
                let text = std::fs::read_to_string(&f).unwrap();
                found.extend(problems(&f.display().to_string(), &text));
            }
        }
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
}

#[test]
fn every_companion_is_declared_and_served_from_its_declaration() {
    for name in COMPANIONS {
        let lib = root().join("fmus").join(name).join("src/lib.rs");
        let text = std::fs::read_to_string(&lib).unwrap();
        assert_eq!(
            text.matches("model_fields::declare! {").count(),
            1,
            "{}: one declaration",
            lib.display()
        );
        assert!(
            text.contains("fmi_shell::declared_values!("),
            "{}: its accessors are the declaration's",
            lib.display()
        );
    }
}

/// The valve's crate builds no row by hand either: its table (`fmi::variables::table`, what
/// its `fn variables` returns) makes each row of a declared field.
#[test]
fn the_valve_builds_no_row_by_hand() {
    let mut files = Vec::new();
    sources(&root().join("src"), &mut files);
    sources(&root().join("fmi3/valve/src"), &mut files);
    let mut found = Vec::new();
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        let name = f.display().to_string();
        found.extend(problems(&name, &text).into_iter().filter(|p| {
            !(name.ends_with("src/fmi/valve.rs") && p.contains("fn variables() -> Vec<Variable> {"))
        }));
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
    let valve = std::fs::read_to_string(root().join("src/fmi/valve.rs")).unwrap();
    assert!(valve.contains("fn variables() -> Vec<Variable> {\n        variables::table()"));
}

/// The scan finds each kind of hand-made row and value reference, and passes a declaration.
#[test]
fn the_scan_catches_what_it_forbids() {
    let hand = "    let mut u = Variable::new(\"U\", 1, VarType::Real);\n    row.vr = 3;\n";
    assert_eq!(
        problems("x.rs", hand).len(),
        2,
        "{:?}",
        problems("x.rs", hand)
    );
    let literal = "rows.push(Row { field, vr: 26, binding });";
    assert_eq!(problems("x.rs", literal).len(), 1);
    let table = "    fn variables() -> Vec<Variable<Binding>> {";
    assert_eq!(problems("x.rs", table).len(), 1);
    let literal = "    let row = Variable { name, vr: 3, ..row };";
    assert_eq!(problems("x.rs", literal).len(), 2);
    let returned = "fn derivative_row(field: &Field) -> Variable {";
    assert!(problems("x.rs", returned).is_empty());
    let declared =
        "        pub struct Inputs at 0 in (inputs) {\n    // Variable::new would be refused\n";
    assert!(problems("x.rs", declared).is_empty());
}

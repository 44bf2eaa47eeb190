//! Instruction counts: the running program runs itself again under valgrind's callgrind with
//! one environment variable set, and reads the total it reports (stable on a noisy machine).
// Each user takes what it needs of this helper.
#![allow(dead_code)]

use std::process::Command;

/// Instructions of this program run with `key=value` set, or `None` without valgrind.
pub fn instructions(key: &str, value: &str) -> Option<u64> {
    instructions_in(key, value, None)
}

/// As [`instructions`], counting only inside `function` (and what it calls) if given.
pub fn instructions_in(key: &str, value: &str, function: Option<&str>) -> Option<u64> {
    instructions_toggled(key, value, function.as_slice())
}

/// As [`instructions`], counting only inside the `functions` (callgrind's
/// `--toggle-collect`, which flips collection at each entry and exit: a function named here
/// that runs inside another named one is left out of the count).
pub fn instructions_toggled(key: &str, value: &str, functions: &[&str]) -> Option<u64> {
    let exe = std::env::current_exe().ok()?;
    let toggle = functions.iter().map(|f| format!("--toggle-collect={f}"));
    let out = Command::new("valgrind")
        .args(["--tool=callgrind", "--callgrind-out-file=/dev/null"])
        .args(toggle)
        .arg(exe)
        .env(key, value)
        .output()
        .ok()?;
    let text = String::from_utf8_lossy(&out.stderr);
    let line = text.lines().find(|l| l.contains("Collected :"))?;
    line.rsplit(':')
        .next()?
        .trim()
        .replace(',', "")
        .parse()
        .ok()
}

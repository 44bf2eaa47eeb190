//! Instruction counts: the running program runs itself again under valgrind's callgrind with
//! one environment variable set, and reads the total it reports (stable on a noisy machine).
// Each user takes what it needs of this helper.
#![allow(dead_code)]

use std::process::Command;

/// Instructions of this program run with `key=value` set, or `None` without valgrind.
pub fn instructions(key: &str, value: &str) -> Option<u64> {
    let exe = std::env::current_exe().ok()?;
    let out = Command::new("valgrind")
        .args(["--tool=callgrind", "--callgrind-out-file=/dev/null"])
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

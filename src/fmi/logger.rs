//! Logging through the importer's callback, with the FMU's log categories.

use super::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use std::ffi::CString;

/// The log categories of INTERFACE.md, in modelDescription order.
pub const CATEGORIES: [(&str, &str); 7] = [
    (
        "logEvents",
        "each hybrid-state change by name, with its time",
    ),
    ("logSolver", "solver statistics per fmi2DoStep"),
    ("logStatusWarning", "calls that returned fmi2Warning"),
    ("logStatusDiscard", "calls that returned fmi2Discard"),
    ("logStatusError", "calls that returned fmi2Error"),
    ("logStatusFatal", "calls that returned fmi2Fatal"),
    ("logAll", "everything"),
];

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Events = 0,
    Solver = 1,
    Warning = 2,
    Discard = 3,
    Error = 4,
    Fatal = 5,
}

/// The importer's logger, its environment pointer (kept by value, as passed) and the
/// instance name (copied).
pub struct Logger {
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name: CString,
    /// debug logging on, per category (`CATEGORIES` order, without logAll)
    enabled: [bool; 6],
    /// the setting of fmi2Instantiate, which fmi2Reset restores
    initial: [bool; 6],
}

impl Logger {
    pub fn new(callback: fmi2CallbackLogger, env: fmi2ComponentEnvironment, name: CString) -> Self {
        Logger {
            callback,
            env,
            name,
            enabled: [false; 6],
            initial: [false; 6],
        }
    }

    /// Make the current setting the one fmi2Reset restores (at the end of fmi2Instantiate).
    pub fn fix_initial(&mut self) {
        self.initial = self.enabled;
    }

    pub fn restore_initial(&mut self) {
        self.enabled = self.initial;
    }

    pub fn name(&self) -> &str {
        self.name.to_str().unwrap_or("?")
    }

    /// `fmi2SetDebugLogging`: `None` for all categories, else the named ones. Unknown names
    /// are ignored and returned, so that the call can answer fmi2Warning naming them.
    pub fn set_debug(&mut self, on: bool, categories: Option<&[String]>) -> Vec<String> {
        let mut unknown = Vec::new();
        match categories {
            None => self.enabled = [on; 6],
            Some(names) => {
                for n in names {
                    match CATEGORIES.iter().position(|(c, _)| c == n) {
                        Some(6) => self.enabled = [on; 6],
                        Some(i) => {
                            if let Some(e) = self.enabled.get_mut(i) {
                                *e = on;
                            }
                        }
                        None => unknown.push(n.clone()),
                    }
                }
            }
        }
        unknown
    }

    pub fn enabled(&self, c: Category) -> bool {
        self.enabled.get(c as usize).copied().unwrap_or(false)
    }

    /// Log a debug message if its category is on.
    pub fn debug(&self, c: Category, msg: &str) {
        if self.enabled(c) {
            self.emit(fmi2Status::OK, c, msg);
        }
    }

    /// Log the reason for a non-OK status: always, since the importer needs to know why.
    pub fn status(&self, status: fmi2Status, msg: &str) {
        let c = match status {
            fmi2Status::Warning => Category::Warning,
            fmi2Status::Discard => Category::Discard,
            fmi2Status::Fatal => Category::Fatal,
            _ => Category::Error,
        };
        self.emit(status, c, msg);
    }

    fn emit(&self, status: fmi2Status, c: Category, msg: &str) {
        let Some(cb) = self.callback else { return };
        let category = CATEGORIES.get(c as usize).map_or("logAll", |x| x.0);
        let (Ok(cat), Ok(text)) = (CString::new(category), CString::new(msg.replace('\0', " ")))
        else {
            return;
        };
        // SAFETY: the callback was given by the importer for exactly this call; all strings
        // are NUL-terminated and outlive the call; "%s" keeps a '%' in the message literal.
        unsafe {
            cb(
                self.env,
                self.name.as_ptr(),
                status as std::ffi::c_int,
                cat.as_ptr(),
                c"%s".as_ptr(),
                text.as_ptr(),
            );
        }
    }
}

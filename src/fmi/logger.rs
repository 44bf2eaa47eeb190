//! Logging through the importer's callback, with the FMU's log categories.

use super::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use std::cell::{Cell, RefCell};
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
    /// while a call holds the instance, messages wait here and are sent after it lets go:
    /// an importer may call back into the instance from its logger
    deferring: Cell<bool>,
    queued: RefCell<Vec<Message>>,
}

/// A message waiting for the importer's logger.
pub struct Message {
    status: fmi2Status,
    category: &'static std::ffi::CStr,
    text: CString,
}

/// Where messages go: copied out of the instance, so that sending needs no borrow of it.
#[derive(Clone)]
pub struct Target {
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name: CString,
}

impl Target {
    pub fn send(&self, messages: Vec<Message>) {
        for m in messages {
            send(self, &m);
        }
    }
}

fn send(t: &Target, m: &Message) {
    let Some(cb) = t.callback else { return };
    // SAFETY: the callback was given by the importer for exactly this call; all strings
    // are NUL-terminated and outlive the call; "%s" keeps a '%' in the message literal.
    unsafe {
        cb(
            t.env,
            t.name.as_ptr(),
            m.status as std::ffi::c_int,
            m.category.as_ptr(),
            c"%s".as_ptr(),
            m.text.as_ptr(),
        );
    }
}

impl Logger {
    pub fn new(callback: fmi2CallbackLogger, env: fmi2ComponentEnvironment, name: CString) -> Self {
        Logger {
            callback,
            env,
            name,
            enabled: [false; 6],
            initial: [false; 6],
            deferring: Cell::new(false),
            queued: RefCell::new(Vec::new()),
        }
    }

    /// Hold messages back until [`Logger::release`]: the caller holds the instance.
    pub fn defer(&self) {
        self.deferring.set(true);
    }

    /// Stop holding back; the messages held and where to send them, once the instance is let
    /// go.
    pub fn release(&self) -> Option<(Target, Vec<Message>)> {
        self.deferring.set(false);
        if self.queued.borrow().is_empty() {
            return None;
        }
        Some((
            Target {
                callback: self.callback,
                env: self.env,
                name: self.name.clone(),
            },
            self.queued.take(),
        ))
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
        if self.callback.is_none() {
            return;
        }
        let category = match CATEGORY_NAMES.get(c as usize) {
            Some(name) => *name,
            None => c"logAll",
        };
        let Ok(text) = CString::new(msg.replace('\0', " ")) else {
            return;
        };
        let m = Message {
            status,
            category,
            text,
        };
        if self.deferring.get() {
            self.queued.borrow_mut().push(m);
        } else {
            let t = Target {
                callback: self.callback,
                env: self.env,
                name: self.name.clone(),
            };
            send(&t, &m);
        }
    }
}

/// `CATEGORIES`' names as C strings.
const CATEGORY_NAMES: [&std::ffi::CStr; 7] = [
    c"logEvents",
    c"logSolver",
    c"logStatusWarning",
    c"logStatusDiscard",
    c"logStatusError",
    c"logStatusFatal",
    c"logAll",
];

//! Logging through the importer's callback, by category: the model's own debug categories,
//! then the standard's status categories and `logAll`.

use crate::status::Status;
use std::cell::{Cell, RefCell};
use std::ffi::{c_char, c_int, c_void, CStr, CString};

/// FMI 2.0's logger: variadic in C; always called as `logger(env, name, status, category,
/// "%s", message)`, so that a `%` in a message is never read as a format.
pub type Fmi2Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

/// [`Fmi2Logger`] as an importer written in Rust defines it: Rust cannot define a variadic
/// function, and the FMU always passes exactly one string after its `"%s"`. On the platforms
/// the FMUs are built for (x86-64 Linux and Windows, aarch64 Linux) a callee with that string
/// as a fixed sixth argument receives the variadic call alike.
pub type Fmi2FixedLogger = unsafe extern "C" fn(
    *mut c_void,
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const c_char,
);

/// The [`Fmi2Logger`] of a [`Fmi2FixedLogger`], for the importers of the tests, the benches
/// and the fuzz targets.
pub fn fixed_logger(f: Fmi2FixedLogger) -> Fmi2Logger {
    // SAFETY: both are function pointers of the same size; calling the result is the
    // variadic call the FMU makes, which `Fmi2FixedLogger` receives on these platforms.
    unsafe { std::mem::transmute::<Fmi2FixedLogger, Fmi2Logger>(f) }
}

/// FMI 3.0's `fmi3LogMessageCallback`: the message as it is, no instance name (the
/// environment tells the importer which instance).
pub type Fmi3Logger = unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char);

/// The importer's logging function, of the standard the instance was made through, with
/// its environment pointer (kept by value, as passed).
#[derive(Clone, Copy, Debug)]
pub enum Callback {
    None,
    Fmi2(Fmi2Logger, *mut c_void),
    Fmi3(Fmi3Logger, *mut c_void),
}

/// A log category as `modelDescription.xml` lists it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LogCategory {
    pub name: &'static CStr,
    pub description: &'static str,
}

/// One of a model's own debug categories, by its position in the model's list.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Category(pub usize);

/// The categories every FMU of the shell has after its own, in this order.
pub const STATUS_CATEGORIES: [LogCategory; 5] = [
    LogCategory {
        name: c"logStatusWarning",
        description: "calls that returned Warning",
    },
    LogCategory {
        name: c"logStatusDiscard",
        description: "calls that returned Discard",
    },
    LogCategory {
        name: c"logStatusError",
        description: "calls that returned Error",
    },
    LogCategory {
        name: c"logStatusFatal",
        description: "calls that returned Fatal",
    },
    LogCategory {
        name: c"logAll",
        description: "everything",
    },
];

/// All categories of a model, in modelDescription order.
pub fn all_categories(own: &'static [LogCategory]) -> impl Iterator<Item = &'static LogCategory> {
    own.iter().chain(STATUS_CATEGORIES.iter())
}

/// The importer's logger and the instance name (copied).
pub struct Logger {
    callback: Callback,
    name: CString,
    own: &'static [LogCategory],
    /// debug logging on, per category (the model's, then the four status ones; not logAll)
    enabled: Vec<bool>,
    /// the model's first 64 categories of `enabled` as bits: asked at every step, where two
    /// bounds-checked reads cost more than the step itself
    own_bits: u64,
    /// the setting of fmi2Instantiate, which fmi2Reset restores
    initial: Vec<bool>,
    /// while a call holds the instance, messages wait here and are sent after it lets go:
    /// an importer may call back into the instance from its logger
    deferring: Cell<bool>,
    queued: RefCell<Vec<Message>>,
    /// `queued` holds a message: checked at the end of every call, where a borrow costs more
    any_queued: Cell<bool>,
}

/// A message waiting for the importer's logger.
pub struct Message {
    status: Status,
    category: &'static CStr,
    text: CString,
}

/// Where messages go: copied out of the instance, so that sending needs no borrow of it.
#[derive(Clone)]
pub struct Target {
    callback: Callback,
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
    match t.callback {
        Callback::None => {}
        // SAFETY: the callback was given by the importer for exactly this use; all strings
        // are NUL-terminated and outlive the call; "%s" keeps a '%' in the message literal.
        Callback::Fmi2(cb, env) => unsafe {
            cb(
                env,
                t.name.as_ptr(),
                m.status as c_int,
                m.category.as_ptr(),
                c"%s".as_ptr(),
                m.text.as_ptr(),
            );
        },
        // SAFETY: as above; FMI 3.0 passes the message as it is.
        Callback::Fmi3(cb, env) => unsafe {
            cb(env, m.status as c_int, m.category.as_ptr(), m.text.as_ptr());
        },
    }
}

impl Logger {
    pub fn new(callback: Callback, name: CString, own: &'static [LogCategory]) -> Self {
        let n = own.len() + STATUS_CATEGORIES.len() - 1;
        Logger {
            callback,
            name,
            own,
            enabled: vec![false; n],
            own_bits: 0,
            initial: vec![false; n],
            deferring: Cell::new(false),
            queued: RefCell::new(Vec::new()),
            any_queued: Cell::new(false),
        }
    }

    /// Hold messages back until [`Logger::release`]: the caller holds the instance.
    #[inline]
    pub fn defer(&self) {
        self.deferring.set(true);
    }

    /// Stop holding back; the messages held and where to send them, once the instance is let
    /// go.
    #[inline(always)]
    pub fn release(&self) -> Option<(Target, Vec<Message>)> {
        self.deferring.set(false);
        if !self.any_queued.replace(false) {
            return None;
        }
        self.take_queued()
    }

    /// The held messages: out of line, since nearly every call has none.
    #[cold]
    #[inline(never)]
    fn take_queued(&self) -> Option<(Target, Vec<Message>)> {
        Some((
            Target {
                callback: self.callback,
                name: self.name.clone(),
            },
            self.queued.take(),
        ))
    }

    /// Make the current setting the one fmi2Reset restores (at the end of fmi2Instantiate).
    pub fn fix_initial(&mut self) {
        self.initial.clone_from(&self.enabled);
    }

    pub fn restore_initial(&mut self) {
        self.enabled.clone_from(&self.initial);
        self.own_bits = self.bits();
    }

    fn bits(&self) -> u64 {
        self.enabled
            .iter()
            .take(self.own.len().min(64))
            .enumerate()
            .fold(0, |b, (i, on)| if *on { b | 1 << i } else { b })
    }

    /// `fmi2SetDebugLogging`: `None` for all categories, else the named ones. Unknown names
    /// are ignored and returned, so that the call can answer fmi2Warning naming them.
    pub fn set_debug(&mut self, on: bool, categories: Option<&[String]>) -> Vec<String> {
        let unknown = self.set_enabled(on, categories);
        self.own_bits = self.bits();
        unknown
    }

    fn set_enabled(&mut self, on: bool, categories: Option<&[String]>) -> Vec<String> {
        let mut unknown = Vec::new();
        let Some(names) = categories else {
            self.enabled.fill(on);
            return unknown;
        };
        let all = self.enabled.len();
        for n in names {
            match all_categories(self.own).position(|c| c.name.to_bytes() == n.as_bytes()) {
                Some(i) if i == all => self.enabled.fill(on),
                Some(i) => {
                    if let Some(e) = self.enabled.get_mut(i) {
                        *e = on;
                    }
                }
                None => unknown.push(n.clone()),
            }
        }
        unknown
    }

    /// The names of all categories, for messages.
    pub fn category_names(&self) -> Vec<&'static str> {
        all_categories(self.own)
            .map(|c| c.name.to_str().unwrap_or("?"))
            .collect()
    }

    #[inline]
    pub fn enabled(&self, c: Category) -> bool {
        if c.0 < 64 {
            self.own_bits >> c.0 & 1 != 0
        } else {
            c.0 < self.own.len() && self.enabled.get(c.0).copied().unwrap_or(false)
        }
    }

    /// None of the model's debug categories is on.
    #[inline]
    pub fn quiet(&self) -> bool {
        self.own_bits == 0 && self.own.len() <= 64
    }

    /// Log a debug message if its category is on.
    #[inline]
    pub fn debug(&self, c: Category, msg: &str) {
        if self.enabled(c) {
            if let Some(cat) = self.own.get(c.0) {
                self.emit(Status::Ok, cat.name, msg);
            }
        }
    }

    /// Log the reason for a non-OK status: always, since the importer needs to know why.
    pub fn status(&self, status: Status, msg: &str) {
        let k = match status {
            Status::Warning => 0,
            Status::Discard => 1,
            Status::Fatal => 3,
            _ => 2,
        };
        let name = STATUS_CATEGORIES.get(k).map_or(c"logAll", |c| c.name);
        self.emit(status, name, msg);
    }

    fn emit(&self, status: Status, category: &'static CStr, msg: &str) {
        if matches!(self.callback, Callback::None) {
            return;
        }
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
            self.any_queued.set(true);
        } else {
            let t = Target {
                callback: self.callback,
                name: self.name.clone(),
            };
            send(&t, &m);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const OWN: [LogCategory; 2] = [
        LogCategory {
            name: c"logFirst",
            description: "the model's first",
        },
        LogCategory {
            name: c"logSecond",
            description: "the model's second",
        },
    ];

    fn names(n: &[&str]) -> Vec<String> {
        n.iter().map(|s| s.to_string()).collect()
    }

    /// The bits the step asks (`enabled`, `quiet`) follow every way the categories change.
    #[test]
    fn the_category_bits_follow_the_setting() {
        let mut l = Logger::new(Callback::None, c"i".into(), &OWN);
        let on = |l: &Logger| [l.enabled(Category(0)), l.enabled(Category(1)), l.quiet()];
        assert_eq!(on(&l), [false, false, true]);
        l.set_debug(true, Some(&names(&["logSecond"])));
        assert_eq!(on(&l), [false, true, false]);
        // a status category is not the model's: the model stays quiet
        l.set_debug(false, Some(&names(&["logSecond"])));
        l.set_debug(true, Some(&names(&["logStatusError"])));
        assert_eq!(on(&l), [false, false, true]);
        l.set_debug(true, Some(&names(&["logAll"])));
        assert_eq!(on(&l), [true, true, false]);
        l.set_debug(false, None);
        assert_eq!(on(&l), [false, false, true]);
        l.set_debug(true, Some(&names(&["logFirst"])));
        l.fix_initial();
        l.set_debug(true, None);
        l.restore_initial();
        assert_eq!(on(&l), [true, false, false]);
        // a category past the model's is never on
        assert!(!l.enabled(Category(2)) && !l.enabled(Category(70)));
    }
}

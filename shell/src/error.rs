//! Why a call did not return OK: typed all the way to the C boundary, where the export
//! layer turns it into a status and one log line.

use crate::call::Phase;
use crate::status::{Standard, Status};
use crate::variable::{Causality, VarType};
use std::fmt;

/// An error of the model: its own type, with the status it calls for.
pub trait ModelError: fmt::Display + fmt::Debug {
    /// Error, or Discard for what a smaller step or another input may mend
    fn status(&self) -> Status;
    /// after a failed step: the simulation cannot go on whatever the importer does (reported
    /// as `fmi2Terminated` by `fmi2GetBooleanStatus`, as `terminateSimulation` by `fmi3DoStep`)
    fn terminal(&self) -> bool {
        false
    }
}

/// Why a call was not carried out as asked.
#[derive(Debug)]
pub enum CallError<E> {
    /// a panic was caught in an earlier call (of an instance of this standard)
    Poisoned(Standard),
    WrongState {
        phase: Phase,
        allowed: &'static [Phase],
        standard: Standard,
    },
    /// an array pointer is NULL although elements were announced
    NullArray {
        what: &'static str,
        n: usize,
    },
    /// a pointer argument is NULL
    Null(&'static str),
    /// more elements announced than any importer needs
    TooMany {
        what: &'static str,
        n: usize,
        max: usize,
    },
    UnknownReference {
        ty: VarType,
        vr: u32,
    },
    /// a value reference that no variable of this call's type has
    NoSuchVariables {
        vr: u32,
    },
    Calculated {
        name: &'static str,
    },
    NotSettable {
        name: &'static str,
        causality: Causality,
        phase: Phase,
        standard: Standard,
    },
    NotFinite {
        name: &'static str,
        value: f64,
    },
    /// an argument outside what the standard or the FMU allows, with the reason
    Argument(String),
    /// a function whose capability flag is false
    Unsupported(&'static str),
    /// a call done in part or not at all, with the status it calls for
    Refused {
        status: Status,
        reason: String,
    },
    BufferTooSmall {
        size: usize,
        needed: usize,
    },
    /// a serialised state that is not one this FMU could have made
    StateRefused(crate::state::StateError),
    /// a step that did not reach the communication point
    StepFailed {
        from: f64,
        to: f64,
        error: E,
    },
    Model(E),
}

impl<E: ModelError> CallError<E> {
    pub fn status(&self) -> Status {
        match self {
            CallError::Refused { status, .. } => *status,
            CallError::StepFailed { .. } => Status::Discard,
            CallError::Model(e) => e.status(),
            _ => Status::Error,
        }
    }
}

/// A failed call's reason, boxed: the `Ok` path of every call then carries a pointer-sized
/// error slot with no drop glue to run (the reasons are large and rare).
pub type Fail<E> = Box<CallError<E>>;

impl<E: ModelError> From<E> for Box<CallError<E>> {
    fn from(e: E) -> Self {
        Box::new(CallError::Model(e))
    }
}

impl<E> From<E> for CallError<E>
where
    E: ModelError,
{
    fn from(e: E) -> Self {
        CallError::Model(e)
    }
}

impl<E: fmt::Display> fmt::Display for CallError<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CallError::Poisoned(std) => {
                let p = std.prefix();
                write!(
                    f,
                    "a panic was caught in an earlier call; only {p}Reset and {p}FreeInstance are accepted"
                )
            }
            CallError::WrongState {
                phase,
                allowed,
                standard,
            } => {
                let names: Vec<&str> = allowed.iter().map(|p| p.name(*standard)).collect();
                write!(
                    f,
                    "not allowed in state {}; expected one of: {}",
                    phase.name(*standard),
                    names.join(", ")
                )
            }
            CallError::NullArray { what, n } => {
                write!(f, "{what} is NULL but {n} elements were announced")
            }
            CallError::Null(what) => write!(f, "{what} is NULL"),
            CallError::TooMany { what, n, max } => write!(
                f,
                "{n} elements announced for {what}; at most {max} are accepted"
            ),
            CallError::UnknownReference { ty, vr } => {
                write!(f, "unknown {ty:?} value reference {vr}")
            }
            CallError::NoSuchVariables { vr } => write!(
                f,
                "unknown value reference {vr}: the FMU has no such variables"
            ),
            CallError::Calculated { name } => {
                write!(f, "{name} is calculated by the FMU and cannot be set")
            }
            CallError::NotSettable {
                name,
                causality,
                phase,
                standard,
            } => write!(
                f,
                "{name} ({causality:?}) cannot be set in state {}",
                phase.name(*standard)
            ),
            CallError::NotFinite { name, value } => write!(f, "{name} = {value} is not finite"),
            CallError::Argument(why) | CallError::Refused { reason: why, .. } => f.write_str(why),
            CallError::Unsupported(why) => write!(f, "not supported: {why}"),
            CallError::BufferTooSmall { size, needed } => {
                write!(f, "buffer of {size} bytes is too small, expected {needed}")
            }
            CallError::StateRefused(why) => write!(f, "refused: {why}"),
            CallError::StepFailed { from, to, error } => write!(
                f,
                "step {} -> {} s not completed: {error}; the FMU stays at t = {} s",
                Seconds(*from),
                Seconds(*to),
                Seconds(*from)
            ),
            CallError::Model(e) => e.fmt(f),
        }
    }
}

/// A time for a message: the shortest decimal that reads back to the same `f64` where that is
/// short, scientific notation where Rust's plain `{}` would spell out hundreds of digits
/// (`1e300` as a 1 and 300 zeros).
#[derive(Clone, Copy, Debug)]
pub struct Seconds(pub f64);

impl fmt::Display for Seconds {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || !a.is_finite() || (1e-4..1e15).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

/// Parameters or start values that break the model's rules, every one named: the error of
/// `fmi2ExitInitializationMode` for models with no errors of their own beyond these.
#[derive(Debug, Clone, PartialEq)]
pub struct Violations(pub Vec<String>);

impl Violations {
    /// `Ok` when no rule is broken.
    pub fn check(broken: Vec<String>) -> Result<(), Violations> {
        if broken.is_empty() {
            Ok(())
        } else {
            Err(Violations(broken))
        }
    }
}

impl fmt::Display for Violations {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} parameter violation(s): {}",
            self.0.len(),
            self.0.join("; ")
        )
    }
}

impl ModelError for Violations {
    fn status(&self) -> Status {
        Status::Error
    }
}

/// The rule `value >= min` for parameter `name`, as a violation message when broken.
pub fn at_least(name: &str, value: f64, min: f64, unit: &str) -> Option<String> {
    // NaN breaks the rule too.
    if value >= min {
        None
    } else {
        Some(format!(
            "parameter {name} = {value} {unit} must be >= {min} {unit}"
        ))
    }
}

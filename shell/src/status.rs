//! The outcome of a call in either standard. `fmi2Status` and `fmi3Status` give these five the
//! same codes; FMI 2.0's `fmi2Pending` is never returned (no asynchronous steps), so the core
//! needs no sixth.

/// What a call achieved, ordered from best to worst.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    /// done in part or not at all; another input or a smaller step may mend it
    Discard = 2,
    /// the call failed; the instance can still be read, reset or set to a saved state
    Error = 3,
    /// the instance is unusable
    Fatal = 4,
}

impl Status {
    /// The standard's name of the status, for messages (`fmi2Warning`, `fmi3Error`, ...).
    pub fn name(self, standard: Standard) -> &'static str {
        match (standard, self) {
            (Standard::Fmi2, Status::Ok) => "fmi2OK",
            (Standard::Fmi2, Status::Warning) => "fmi2Warning",
            (Standard::Fmi2, Status::Discard) => "fmi2Discard",
            (Standard::Fmi2, Status::Error) => "fmi2Error",
            (Standard::Fmi2, Status::Fatal) => "fmi2Fatal",
            (Standard::Fmi3, Status::Ok) => "fmi3OK",
            (Standard::Fmi3, Status::Warning) => "fmi3Warning",
            (Standard::Fmi3, Status::Discard) => "fmi3Discard",
            (Standard::Fmi3, Status::Error) => "fmi3Error",
            (Standard::Fmi3, Status::Fatal) => "fmi3Fatal",
        }
    }
}

impl Standard {
    /// The prefix of the standard's function names.
    pub fn prefix(self) -> &'static str {
        match self {
            Standard::Fmi2 => "fmi2",
            Standard::Fmi3 => "fmi3",
        }
    }
}

/// The standard an instance was made through: it decides the functions' names in messages
/// and the phases each function is allowed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Standard {
    #[default]
    Fmi2,
    Fmi3,
}

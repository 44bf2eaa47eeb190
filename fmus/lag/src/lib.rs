//! `FirstOrderLag`: `T dy/dt = K u - y`, stepped exactly over each held input. The shell's
//! second model: what any FMU of the workspace must provide, and no more.
#![deny(
    clippy::unwrap_used,
    clippy::panic,
    clippy::indexing_slicing,
    clippy::undocumented_unsafe_blocks
)]

use fmi_shell::logger::{Category, LogCategory};
use fmi_shell::model::{DefaultExperiment, Info, Log, Restore, StepRequest};
use fmi_shell::state::{Reader, StateError, Writer};
use fmi_shell::variable::{Kind::*, Variable};
use fmi_shell::Status;
use fmi_shell::{Experiment, Fail, Model, ModelError};

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Binding {
    U,
    Y,
    K,
    T,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Lag {
    pub u: f64,
    pub y: f64,
    pub k: f64,
    pub t: f64,
}

#[derive(Debug)]
pub struct BadTimeConstant(pub f64);

impl std::fmt::Display for BadTimeConstant {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "1 parameter violation(s): parameter T = {} s must be >= {T_MIN} s",
            self.0
        )
    }
}

impl ModelError for BadTimeConstant {
    fn status(&self) -> Status {
        Status::Error
    }
}

/// The shortest time constant taken: shorter ones are a zero we would divide by.
const T_MIN: f64 = 1e-6;
const STEP: Category = Category(0);
const CATEGORIES: [LogCategory; 1] = [LogCategory {
    name: c"logStep",
    description: "each step's input and output",
}];

impl Model for Lag {
    type Binding = Binding;
    type Cache = ();
    type Memo = ();
    type Error = BadTimeConstant;

    const INFO: Info = Info {
        identifier: "FirstOrderLag",
        description: "First-order lag T dy/dt = K u - y, exact over each communication step",
        author: env!("CARGO_PKG_AUTHORS"),
        version: env!("CARGO_PKG_VERSION"),
        license: env!("CARGO_PKG_LICENSE"),
        log_categories: &CATEGORIES,
        default_experiment: DefaultExperiment {
            start: 0.0,
            stop: 1.0,
            tolerance: 1e-6,
            step: 1e-2,
        },
        tolerance_range: (1e-12, 1e-2),
        state_magic: *b"LAGFMUs\0",
        state_version: 1,
    };

    fn variables() -> Vec<Variable<Binding>> {
        vec![
            Variable::real(Input, "u", 0, 0.0, "", "input", Binding::U),
            Variable::real(State, "y", 1, 0.0, "", "output (state)", Binding::Y).with_nominal(1.0),
            Variable::real(Parameter, "K", 2, 1.0, "", "gain", Binding::K),
            Variable::real(Parameter, "T", 3, 0.1, "s", "time constant", Binding::T)
                .with_min(T_MIN),
        ]
    }

    fn new() -> Self {
        Lag {
            u: 0.0,
            y: 0.0,
            k: 1.0,
            t: 0.1,
        }
    }

    fn initialize(
        &mut self,
        _: &Experiment,
        _: &mut (),
        _: &mut Log<'_>,
    ) -> Result<(), BadTimeConstant> {
        if self.t >= T_MIN {
            Ok(())
        } else {
            Err(BadTimeConstant(self.t))
        }
    }

    fn real(&self, b: Binding, _: &mut ()) -> f64 {
        match b {
            Binding::U => self.u,
            Binding::Y => self.y,
            Binding::K => self.k,
            Binding::T => self.t,
        }
    }

    fn set_real(&mut self, b: Binding, value: f64) {
        match b {
            Binding::U => self.u = value,
            Binding::Y => self.y = value,
            Binding::K => self.k = value,
            Binding::T => self.t = value,
        }
    }

    fn step(
        &mut self,
        r: &StepRequest,
        _: &mut (),
        log: &mut Log<'_>,
    ) -> Result<(), Fail<BadTimeConstant>> {
        let target = self.k * self.u;
        self.y = target + (self.y - target) * (-(r.to - r.from) / self.t).exp();
        log.debug(
            STEP,
            &format!("t = {} s: u = {}, y = {}", r.to, self.u, self.y),
        );
        Ok(())
    }

    fn write_state(&self, w: &mut Writer) {
        w.fs(&[self.u, self.y, self.k, self.t]);
    }

    fn read_state(r: &mut Reader<'_>, at: &Restore) -> Result<Self, StateError> {
        let [u, y, k, t] = r.fs::<4>("value")?;
        if at.running() && t < T_MIN {
            return Err(StateError::Contents(BadTimeConstant(t).to_string()));
        }
        Ok(Lag { u, y, k, t })
    }
}

/// The C functions of the binary.
#[cfg(feature = "fmi2")]
pub mod exports {
    fmi_shell::export_fmi2!(super::Lag);
}

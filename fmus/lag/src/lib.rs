//! `FirstOrderLag`: `T dy/dt = K u - y`, stepped exactly over each held input. The shell's
//! second model: what any FMU of the workspace must provide, and no more.
#![deny(clippy::unwrap_used, clippy::panic, clippy::indexing_slicing)]

use fmi2_shell::logger::{Category, LogCategory};
use fmi2_shell::model::{DefaultExperiment, Info, Log, Restore, StepRequest};
use fmi2_shell::state::{Reader, Writer};
use fmi2_shell::types::fmi2Status;
use fmi2_shell::{CallError, Experiment, Model, ModelError, Phase};
use fmi2_shell::{Causality as C, Initial as I, VarType, Variability as V, Variable};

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
        write!(f, "1 parameter violation(s): T = {} s must be > 0", self.0)
    }
}

impl ModelError for BadTimeConstant {
    fn status(&self) -> fmi2Status {
        fmi2Status::Error
    }
}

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
        let real = |name, vr, c, v, i, start, unit, text, b| {
            Variable::new(name, vr, VarType::Real, c, v, i, start, unit, text, b)
        };
        let mut t = real(
            "T",
            3,
            C::Parameter,
            V::Fixed,
            I::Exact,
            Some(0.1),
            "s",
            "time constant",
            Binding::T,
        );
        t.min = Some(f64::MIN_POSITIVE);
        let mut y = real(
            "y",
            1,
            C::Output,
            V::Continuous,
            I::Exact,
            Some(0.0),
            "",
            "output (state)",
            Binding::Y,
        );
        y.nominal = Some(1.0);
        vec![
            real(
                "u",
                0,
                C::Input,
                V::Continuous,
                I::Unset,
                Some(0.0),
                "",
                "input",
                Binding::U,
            ),
            y,
            real(
                "K",
                2,
                C::Parameter,
                V::Fixed,
                I::Exact,
                Some(1.0),
                "",
                "gain",
                Binding::K,
            ),
            t,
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
        if self.t > 0.0 {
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

    fn integer(&self, b: Binding, _: &mut ()) -> i32 {
        debug_assert!(false, "{b:?} is not an Integer");
        0
    }

    fn admit(&self, _: Binding, value: f64) -> Result<f64, String> {
        Ok(value)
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
    ) -> Result<(), CallError<BadTimeConstant>> {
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

    fn read_state(r: &mut Reader<'_>, at: &Restore) -> Result<Self, String> {
        let [u, y, k, t] = r.fs::<4>("value")?;
        let initialised = !matches!(at.phase, Phase::Instantiated | Phase::InitializationMode);
        if initialised && at.phase != Phase::Error && t <= 0.0 {
            return Err(BadTimeConstant(t).to_string());
        }
        Ok(Lag { u, y, k, t })
    }
}

/// The C functions of the binary.
pub mod exports {
    fmi2_shell::export_fmi2!(super::Lag);
}

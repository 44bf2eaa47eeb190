//! `FirstOrderLag`: `T dy/dt = K u - y`, stepped exactly over each held input. The shell's
//! second model: what any FMU of the workspace must provide, and no more, with one variable of
//! each discrete type the shell serves (the Boolean input `hold`, the Enumeration parameter
//! `initialization`) so that its tests reach them.

use fmi_shell::logger::{Category, LogCategory};
use fmi_shell::model::{Info, Log, Restore, StepRequest};
use fmi_shell::state::{Reader, StateError, Writer};
use fmi_shell::variable::{EnumItem, EnumType};
use fmi_shell::Status;
use fmi_shell::{Experiment, Fail, Model, ModelError};

model_fields::declare! {
    /// Where each of the lag's variables lives.
    Lag, pub enum Binding {
        /// The lag's values: its input, its state and its parameters, in value-reference
        /// order.
        pub struct Values at 0 in (v) {
            u: Input "u" "" = 0.0 => "input";
            y: State "y" "" = 0.0, nominal 1.0 => "output (state)";
            k: Parameter "K" "" = 1.0 => "gain";
            t: Parameter "T" "s" = 0.1, min T_MIN => "time constant";
            hold: Input Boolean "hold" "" = 0.0
                => "true: the output holds its value over the steps, whatever the input";
            start_from: Parameter Enumeration(&START) "initialization" "" = 1.0
                => "where the output starts";
        }
    }
}

/// The lag: its declared values.
#[derive(Clone, Debug, PartialEq)]
pub struct Lag {
    pub v: Values,
}

/// The shell's Enumeration, declared where the model is.
const START: EnumType = EnumType {
    name: "LagInitialization",
    description: "where the lag's output starts",
    items: &[
        EnumItem {
            name: "startValue",
            value: 1,
            description: "from the start value of y",
        },
        EnumItem {
            name: "steadyState",
            value: 2,
            description: "at rest with the input at the start: y = K u",
        },
    ],
};
const STEADY_STATE: f64 = 2.0;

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
    type Error = BadTimeConstant;

    const INFO: Info = fmi_shell::info!(
        "FirstOrderLag",
        "First-order lag T dy/dt = K u - y, exact over each communication step",
        *b"LAGFMUs\0"
    )
    .log_categories(&CATEGORIES)
    // 2: with hold and initialization
    .state_version(2);

    fmi_shell::declared_values!();

    fn new() -> Self {
        Lag { v: Values::start() }
    }

    fn initialize(
        &mut self,
        _: &Experiment,
        _: &mut (),
        _: &mut Log<'_>,
    ) -> Result<(), BadTimeConstant> {
        if self.v.t < T_MIN {
            return Err(BadTimeConstant(self.v.t));
        }
        if self.v.start_from == STEADY_STATE {
            self.v.y = self.v.k * self.v.u;
        }
        Ok(())
    }

    fn step(
        &mut self,
        r: &StepRequest,
        _: &mut (),
        log: &mut Log<'_>,
    ) -> Result<(), Fail<BadTimeConstant>> {
        if self.v.hold == 0.0 {
            let target = self.v.k * self.v.u;
            self.v.y = target + (self.v.y - target) * (-(r.to - r.from) / self.v.t).exp();
        }
        log.debug(
            STEP,
            &format!("t = {} s: u = {}, y = {}", r.to, self.v.u, self.v.y),
        );
        Ok(())
    }

    fn write_state(&self, w: &mut Writer) {
        w.fs(&self.stored());
    }

    fn read_state(r: &mut Reader<'_>, at: &Restore) -> Result<Self, StateError> {
        let mut lag = Lag::new();
        lag.restore(r.fs("value")?);
        if at.running() && lag.v.t < T_MIN {
            return Err(StateError::Contents(BadTimeConstant(lag.v.t).to_string()));
        }
        // the discrete values as their sets admit them, whatever the phase
        let discrete = Values::FIELDS.iter().zip(lag.v.to_array());
        for (f, x) in discrete.filter(|(f, _)| f.ty != model_fields::Type::Real) {
            if let Some(why) = f.violation(x) {
                return Err(StateError::Contents(why));
            }
        }
        Ok(lag)
    }
}

/// The C functions of the binary.
#[cfg(feature = "fmi2")]
pub mod exports {
    fmi_shell::export_fmi2!(super::Lag);
}

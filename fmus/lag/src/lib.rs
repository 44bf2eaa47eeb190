//! `FirstOrderLag`: `T dy/dt = K u - y`, stepped exactly over each held input. The shell's
//! second model: what any FMU of the workspace must provide, and no more, with one variable of
//! each discrete type the shell serves (the Boolean input `hold`, the Enumeration parameter
//! `initialization`) so that its tests reach them.

use fmi_shell::logger::{Category, LogCategory};
use fmi_shell::model::{DefaultExperiment, Info, Log, Restore, StepRequest};
use fmi_shell::state::{Reader, StateError, Writer};
use fmi_shell::variable::{field_rows, EnumItem, EnumType, Variable};
use fmi_shell::Status;
use fmi_shell::{Experiment, Fail, Model, ModelError};

model_fields::fields! {
    /// The lag's values: its input, its state and its parameters, in value-reference order
    /// (a variable's binding is its position here).
    pub struct Lag {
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
    type Binding = usize;
    type Cache<'a> = ();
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
        // 2: with hold and initialization
        state_version: 2,
    };

    fn variables() -> Vec<Variable<usize>> {
        field_rows(&Lag::FIELDS, |k| k as u32, |k| k)
    }

    fn new() -> Self {
        Lag::start()
    }

    fn initialize(
        &mut self,
        _: &Experiment,
        _: &mut (),
        _: &mut Log<'_>,
    ) -> Result<(), BadTimeConstant> {
        if self.t < T_MIN {
            return Err(BadTimeConstant(self.t));
        }
        if self.start_from == STEADY_STATE {
            self.y = self.k * self.u;
        }
        Ok(())
    }

    fn integer(&self, b: usize, _: &mut ()) -> i32 {
        self.get(b).map_or(-1, |x| x as i32)
    }

    fn set_integer(&mut self, b: usize, value: i32) {
        self.set(b, f64::from(value));
    }

    fn boolean(&self, b: usize, _: &mut ()) -> bool {
        self.get(b).is_some_and(|x| x != 0.0)
    }

    fn set_boolean(&mut self, b: usize, value: bool) {
        self.set(b, f64::from(u8::from(value)));
    }

    fn real(&self, b: usize, _: &mut ()) -> f64 {
        self.get(b).unwrap_or(f64::NAN)
    }

    fn admit(&self, b: usize, value: f64) -> Result<f64, String> {
        model_fields::admit_input(&Lag::FIELDS, b, value)
    }

    fn set_real(&mut self, b: usize, value: f64) {
        self.set(b, value);
    }

    fn step(
        &mut self,
        r: &StepRequest,
        _: &mut (),
        log: &mut Log<'_>,
    ) -> Result<(), Fail<BadTimeConstant>> {
        if self.hold == 0.0 {
            let target = self.k * self.u;
            self.y = target + (self.y - target) * (-(r.to - r.from) / self.t).exp();
        }
        log.debug(
            STEP,
            &format!("t = {} s: u = {}, y = {}", r.to, self.u, self.y),
        );
        Ok(())
    }

    fn write_state(&self, w: &mut Writer) {
        w.fs(&self.to_array());
    }

    fn read_state(r: &mut Reader<'_>, at: &Restore) -> Result<Self, StateError> {
        let lag = Lag::from_array(r.fs("value")?);
        if at.running() && lag.t < T_MIN {
            return Err(StateError::Contents(BadTimeConstant(lag.t).to_string()));
        }
        // hold and initialization as their sets admit them, whatever the phase
        let [.., hold, start_from] = Lag::FIELDS;
        for (f, x) in [(hold, lag.hold), (start_from, lag.start_from)] {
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

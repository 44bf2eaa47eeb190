//! One FMU instance: the co-simulation state machine around a model. No FFI here: the export
//! layer turns C arguments into these calls and the typed errors into a status and a log line.

use crate::call::{Call, Phase};
use crate::error::{CallError, Fail};
use crate::logger::Logger;
use crate::model::{Experiment, Log, Model, Pending};
use crate::status::{Standard, Status};
use crate::variable::{Initial, VarType, Variable, VrIndex};

/// Everything an FMU state holds: the instance less its name, callbacks and log memory.
#[derive(Clone, Debug, PartialEq)]
pub struct Core<M> {
    pub phase: Phase,
    pub experiment: Experiment,
    /// the FMU's own clock: the last communication point reached
    pub time: f64,
    pub last_successful_time: f64,
    pub terminated: bool,
    pub model: M,
}

impl<M: Model> Core<M> {
    fn new() -> Self {
        let d = M::INFO.default_experiment;
        Core {
            phase: Phase::Instantiated,
            experiment: Experiment::new(d.tolerance, 0.0, None),
            time: 0.0,
            last_successful_time: 0.0,
            terminated: false,
            model: M::new(),
        }
    }
}

/// The outcome of a call: a status (OK or a Warning already logged), or why not.
pub type Outcome<M> = Result<Status, Fail<<M as Model>::Error>>;

/// An FMU instance.
pub struct Instance<M: Model> {
    pub logger: Logger,
    pub core: Core<M>,
    /// set when a panic was caught in a call: only Reset and FreeInstance are accepted
    pub poisoned: bool,
    pub(crate) pending: Pending,
    pub(crate) memo: M::Memo,
    /// the FMU states this instance handed out and the importer has not freed, by address:
    /// `fmi2FreeInstance` frees them ("frees all the allocated memory")
    pub(crate) owned_states: Vec<usize>,
    pub(crate) vars: Vec<Variable<M::Binding>>,
    pub(crate) index: VrIndex<M::Binding>,
    pub(crate) guid: String,
    /// instantiated for model exchange, not co-simulation
    pub exchange: bool,
    /// the standard the instance was made through: the names in its messages and the
    /// phases its functions are allowed in
    pub standard: Standard,
    /// FMI 3.0 co-simulation: the importer uses Event Mode (`eventModeUsed`), and allows a
    /// step to end early at an event (`earlyReturnAllowed`)
    pub event_mode: bool,
    pub early_return: bool,
    /// the last step ended early, at an event the importer is to handle in Event Mode
    pub returned_early: bool,
    /// what the quick paths would check of the instance before anything else, found once
    /// after each call the whole way ([`Instance::refresh_quick`]): nothing else changes it
    pub(crate) quick: Quick,
}

/// Which quick paths the instance's state lets through ([`Instance::holds_all`],
/// [`Instance::step_quietly`], [`Instance::read_all`]): each still checks its arguments and
/// the model's own conditions.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Quick {
    /// the phase's bit ([`Phase::bit`], which a variable's `settable_in` holds) where a
    /// set is allowed, else 0
    pub(crate) set: u32,
    pub(crate) step: bool,
    pub(crate) get: bool,
}

mod derivatives;
mod exchange;
mod quick;
mod step;
mod values;

impl<M: Model> Instance<M> {
    /// An instance that logs nowhere: a Rust program's (a test's, a bench's), which reads
    /// what the calls return instead.
    pub fn silent() -> Self {
        let callback = crate::logger::Callback::None;
        Self::new(Logger::new(
            callback,
            c"silent".to_owned(),
            M::INFO.log_categories,
        ))
    }

    /// A silent instance set up at time 0 with the model's default tolerance, `set` in
    /// Initialization Mode (the values to start from), and initialised; or the first call's
    /// failure.
    pub fn started(set: impl FnOnce(&mut Self) -> Outcome<M>) -> Result<Self, Fail<M::Error>> {
        let mut i = Self::silent();
        i.setup_experiment(None, 0.0, None)?;
        i.enter_initialization_mode()?;
        set(&mut i)?;
        i.exit_initialization_mode()?;
        Ok(i)
    }

    pub fn new(logger: Logger) -> Self {
        let vars = M::variables();
        let guid = M::guid(&vars);
        Instance {
            logger,
            core: Core::new(),
            poisoned: false,
            pending: Pending::default(),
            memo: M::Memo::default(),
            owned_states: Vec::new(),
            index: VrIndex::new(&vars),
            vars,
            guid,
            exchange: false,
            standard: Standard::Fmi2,
            event_mode: false,
            early_return: false,
            returned_early: false,
            quick: Quick::default(),
        }
    }

    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// Reject a call in a phase the state machine does not allow it in.
    #[inline(always)]
    pub fn require(&self, call: Call) -> Result<(), Fail<M::Error>> {
        if !self.poisoned
            && call.allows(self.core.phase, self.standard)
            && call.of_interface(self.exchange, self.standard)
        {
            Ok(())
        } else {
            Err(self.refusal(call))
        }
    }

    #[cold]
    pub(crate) fn refusal(&self, call: Call) -> Fail<M::Error> {
        if self.poisoned {
            CallError::Poisoned(self.standard).into()
        } else if !call.of_interface(self.exchange, self.standard) {
            let (of, this) = if self.exchange {
                ("co-simulation", "model exchange")
            } else {
                ("model-exchange", "co-simulation")
            };
            CallError::Argument(format!(
                "a {of} function, and this instance was instantiated for {this}"
            ))
            .into()
        } else {
            CallError::WrongState {
                phase: self.core.phase,
                allowed: call.allowed(self.standard),
                standard: self.standard,
            }
            .into()
        }
    }

    /// Log the reason of a failed call. After `fmi2Error` the standard's rule holds: "the
    /// simulation cannot be continued with this FMU instance": the instance moves to the error
    /// state, where values can still be read, and only fmi2SetFMUstate, fmi2Reset and
    /// fmi2FreeInstance lead on.
    #[inline]
    pub fn finish(&mut self, call: Call, r: Outcome<M>) -> Status {
        match r {
            Ok(s) => s,
            Err(e) => self.failed(call, *e),
        }
    }

    #[cold]
    pub(crate) fn failed(&mut self, call: Call, e: CallError<M::Error>) -> Status {
        let status = e.status();
        let name = call.name(self.standard);
        self.logger.status(status, &format!("{name}: {e}"));
        if status == Status::Error {
            self.core.phase = Phase::Error;
        }
        status
    }

    pub(crate) fn log(&mut self) -> (&mut M, &mut M::Memo, Log<'_>) {
        (
            &mut self.core.model,
            &mut self.memo,
            Log {
                logger: &self.logger,
                pending: &mut self.pending,
            },
        )
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Outcome<M> {
        self.require(Call::SetupExperiment)?;
        if !start.is_finite() {
            return Err(CallError::Argument(format!("startTime = {start} is not finite")).into());
        }
        let mut status = Status::Ok;
        let (lo, hi) = M::INFO.tolerance_range;
        let call = Call::SetupExperiment.name(self.standard);
        let tolerance = match tolerance {
            Some(tol) if !(tol.is_finite() && tol > 0.0 && tol < 1.0) => {
                return Err(
                    CallError::Argument(format!("tolerance = {tol} must lie in (0, 1)")).into(),
                );
            }
            Some(tol) if !(lo..=hi).contains(&tol) => {
                let taken = tol.clamp(lo, hi);
                self.logger.status(
                    Status::Warning,
                    &format!(
                        "{call}: tolerance = {tol:e} is outside [{lo:e}, {hi:e}], the range the solver works in; taken as {taken:e}"
                    ),
                );
                status = Status::Warning;
                Some(taken)
            }
            other => other,
        };
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(CallError::Argument(format!(
                    "stopTime = {stop} must be finite and >= startTime = {start}"
                ))
                .into());
            }
        }
        self.core.experiment = Experiment::new(
            tolerance.unwrap_or(M::INFO.default_experiment.tolerance),
            start,
            stop,
        );
        self.core.time = start;
        Ok(status)
    }

    pub fn enter_initialization_mode(&mut self) -> Outcome<M> {
        self.require(Call::EnterInitializationMode)?;
        self.core.phase = Phase::InitializationMode;
        Ok(Status::Ok)
    }

    pub fn exit_initialization_mode(&mut self) -> Outcome<M> {
        self.require(Call::ExitInitializationMode)?;
        let exp = self.core.experiment;
        let exchange = self.exchange;
        let (model, memo, mut log) = self.log();
        if exchange {
            model.initialize_exchange(&exp, memo, &mut log)?;
        } else {
            model.initialize(&exp, memo, &mut log)?;
        }
        self.core.time = exp.start_time;
        self.core.last_successful_time = exp.start_time;
        self.core.phase = if exchange || self.event_mode {
            Phase::EventMode
        } else {
            Phase::StepComplete
        };
        Ok(Status::Ok)
    }

    // -----------------------------------------------------------------------------------------
    // Model exchange

    pub fn terminate(&mut self) -> Outcome<M> {
        self.require(Call::Terminate)?;
        self.core.phase = Phase::Terminated;
        Ok(Status::Ok)
    }

    /// `fmi2SetFMUstate`: the saved core, with no log lines pending from the abandoned run. A
    /// state of the other interface (a co-simulation step for a model-exchange instance, or
    /// the reverse) is refused.
    pub fn set_core(&mut self, core: Core<M>) -> Result<(), Fail<M::Error>> {
        let event_mode_state = core.phase == Phase::EventMode && !self.exchange;
        if !core.phase.of_interface(self.exchange, self.standard)
            || (event_mode_state && !self.event_mode)
        {
            return Err(CallError::Argument(format!(
                "the FMU state is in phase {}, which a {} instance does not have",
                core.phase.name(self.standard),
                if self.exchange {
                    "model-exchange"
                } else {
                    "co-simulation"
                }
            ))
            .into());
        }
        self.core = core;
        self.pending.clear();
        self.memo = M::Memo::default();
        Ok(())
    }

    pub fn reset(&mut self) -> Outcome<M> {
        self.core = Core::new();
        self.returned_early = false;
        // As after fmi2Instantiate: the logging set there, not what was set since.
        self.logger.restore_initial();
        self.poisoned = false;
        self.pending.clear();
        self.memo = M::Memo::default();
        Ok(Status::Ok)
    }

    pub(crate) fn lookup(
        &self,
        vr: u32,
        ty: VarType,
    ) -> Result<&Variable<M::Binding>, Fail<M::Error>> {
        self.index
            .get(vr, ty)
            .and_then(|i| self.vars.get(i))
            .ok_or_else(|| CallError::UnknownReference { ty, vr }.into())
    }

    #[cold]
    #[inline(never)]
    pub(crate) fn unknown(&self, vr: u32, ty: VarType) -> Fail<M::Error> {
        CallError::UnknownReference { ty, vr }.into()
    }

    /// Whether `v` may be set now (FMI 2.0.5 table of section 4.2.4; inputs also before
    /// initialisation, as FMPy and the Compliance Checker do).
    pub(crate) fn settable(&self, v: &Variable<M::Binding>) -> Result<(), Fail<M::Error>> {
        let phase = self.core.phase;
        let ok = u32::from(crate::call::settable_phases(v.causality, v.initial)) & phase.bit() != 0;
        if ok {
            Ok(())
        } else if v.initial == Initial::Calculated {
            Err(CallError::Calculated { name: v.name }.into())
        } else {
            Err(CallError::NotSettable {
                name: v.name,
                causality: v.causality,
                phase,
                standard: self.standard,
            }
            .into())
        }
    }
}

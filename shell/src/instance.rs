//! One FMU instance: the co-simulation state machine around a model. No FFI here: the export
//! layer turns C arguments into these calls and the typed errors into a status and a log line.

use crate::call::{Call, Phase};
use crate::error::{CallError, Fail, ModelError};
use crate::logger::Logger;
use crate::model::{EventUpdate, Experiment, Log, Model, Pending, StepRequest};
use crate::status::{Standard, Status};
use crate::variable::{self, Causality, Initial, VarType, Variable, VrIndex};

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

/// A value FMI 3.0 reads beyond the variable table.
#[derive(Clone, Copy)]
enum Extra {
    Time,
    Indicator(usize),
}

/// The outcome of a call: a status (OK or a Warning already logged), or why not.
pub type Outcome<M> = Result<Status, Fail<<M as Model>::Error>>;

/// An FMU instance.
pub struct Instance<M: Model> {
    pub logger: Logger,
    pub core: Core<M>,
    /// set when a panic was caught in a call: only Reset and FreeInstance are accepted
    pub poisoned: bool,
    pending: Pending,
    memo: M::Memo,
    /// the FMU states this instance handed out and the importer has not freed, by address:
    /// `fmi2FreeInstance` frees them ("frees all the allocated memory")
    pub(crate) owned_states: Vec<usize>,
    vars: Vec<Variable<M::Binding>>,
    index: VrIndex<M::Binding>,
    guid: String,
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
    quick: Quick,
}

/// Which quick paths the instance's state lets through ([`Instance::holds_all`],
/// [`Instance::step_quietly`], [`Instance::read_all`]): each still checks its arguments and
/// the model's own conditions.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Quick {
    /// the phase's bit ([`Phase::bit`], which a variable's `settable_in` holds) where a
    /// set is allowed, else 0
    set: u32,
    step: bool,
    get: bool,
}

impl<M: Model> Instance<M> {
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
    fn refusal(&self, call: Call) -> Fail<M::Error> {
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
    fn failed(&mut self, call: Call, e: CallError<M::Error>) -> Status {
        let status = e.status();
        let name = call.name(self.standard);
        self.logger.status(status, &format!("{name}: {e}"));
        if status == Status::Error {
            self.core.phase = Phase::Error;
        }
        status
    }

    fn log(&mut self) -> (&mut M, &mut M::Memo, Log<'_>) {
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

    /// The sizes, after checking the call's phase and that `n` is the size `what` has.
    fn exchange_call(&self, call: Call, n: usize, indicators: bool) -> Result<(), Fail<M::Error>> {
        self.require(call)?;
        let sizes = M::MODEL_EXCHANGE.ok_or(CallError::Unsupported(
            "this FMU has no <ModelExchange>: instantiate it for co-simulation",
        ))?;
        let (expected, what) = if indicators {
            (sizes.indicators, "event indicators")
        } else {
            (sizes.states, "continuous states")
        };
        if n != expected {
            return Err(CallError::Argument(format!(
                "the array has {n} elements, expected {expected} ({what} of the model description)"
            ))
            .into());
        }
        Ok(())
    }

    pub fn set_time(&mut self, t: f64) -> Outcome<M> {
        self.require(Call::SetTime)?;
        if !t.is_finite() {
            return Err(CallError::Argument(format!("time = {t} is not finite")).into());
        }
        self.core.time = t;
        self.core.model.exchange_set_time(t);
        Ok(Status::Ok)
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Outcome<M> {
        self.exchange_call(Call::SetContinuousStates, x.len(), false)?;
        if let Some((k, v)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(CallError::Argument(format!(
                "x[{k}] = {v} is not finite: the states are left as they were"
            ))
            .into());
        }
        self.core.model.exchange_set_states(x);
        Ok(Status::Ok)
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> Outcome<M> {
        self.exchange_call(Call::GetContinuousStates, out.len(), false)?;
        self.core.model.exchange_states(out);
        Ok(Status::Ok)
    }

    pub fn get_nominals(&mut self, out: &mut [f64]) -> Outcome<M> {
        self.exchange_call(Call::GetNominalsOfContinuousStates, out.len(), false)?;
        self.core.model.exchange_nominals(out);
        Ok(Status::Ok)
    }

    /// `fmi2GetDerivatives` and `fmi2GetEventIndicators`: a point the model cannot evaluate is
    /// refused with `fmi2Discard` and the reason, as a step the integrator should retake.
    pub fn get_derivatives(&mut self, out: &mut [f64], indicators: bool) -> Outcome<M> {
        let call = if indicators {
            Call::GetEventIndicators
        } else {
            Call::GetDerivatives
        };
        self.exchange_call(call, out.len(), indicators)?;
        let m = &self.core.model;
        let r = if indicators {
            m.exchange_indicators(out)
        } else {
            m.exchange_derivatives(out)
        };
        match r {
            Ok(()) if out.iter().all(|v| v.is_finite()) => Ok(Status::Ok),
            Ok(()) => Err(CallError::Refused {
                status: Status::Discard,
                reason: format!("not finite at t = {} s here: {out:?}", self.core.time),
            }
            .into()),
            Err(reason) => Err(CallError::Refused {
                status: Status::Discard,
                reason: format!("at t = {} s: {reason}", self.core.time),
            }
            .into()),
        }
    }

    pub fn enter_event_mode(&mut self) -> Outcome<M> {
        if !self.exchange {
            // FMI 3.0's co-simulation with Event Mode, where the importer asked for it
            self.require(Call::EnterEventMode)?;
            if !self.event_mode {
                return Err(CallError::Argument(
                    "Event Mode was not asked for at instantiation (eventModeUsed = false): the step handles its events"
                        .into(),
                )
                .into());
            }
            self.core.phase = Phase::EventMode;
            return Ok(Status::Ok);
        }
        self.exchange_call(
            Call::EnterEventMode,
            M::MODEL_EXCHANGE.map_or(0, |e| e.states),
            false,
        )?;
        self.core.phase = Phase::EventMode;
        Ok(Status::Ok)
    }

    /// FMI 3.0: from Event Mode of co-simulation back to stepping.
    pub fn enter_step_mode(&mut self) -> Outcome<M> {
        self.require(Call::EnterStepMode)?;
        self.core.phase = Phase::StepComplete;
        Ok(Status::Ok)
    }

    pub fn enter_continuous_time_mode(&mut self) -> Outcome<M> {
        let n = M::MODEL_EXCHANGE.map_or(0, |e| e.states);
        self.exchange_call(Call::EnterContinuousTimeMode, n, false)?;
        self.core.phase = Phase::ContinuousTimeMode;
        Ok(Status::Ok)
    }

    pub fn new_discrete_states(&mut self) -> Result<EventUpdate, Fail<M::Error>> {
        if !self.exchange {
            // co-simulation with Event Mode: the step has already settled the event
            self.require(Call::NewDiscreteStates)?;
            return Ok(EventUpdate::default());
        }
        let n = M::MODEL_EXCHANGE.map_or(0, |e| e.states);
        self.exchange_call(Call::NewDiscreteStates, n, false)?;
        let t = self.core.time;
        let (model, memo, mut log) = self.log();
        let u = model.exchange_event(t, memo, &mut log);
        if u.terminate {
            self.core.terminated = true;
        }
        Ok(u)
    }

    pub fn completed_integrator_step(&mut self) -> Result<bool, Fail<M::Error>> {
        let n = M::MODEL_EXCHANGE.map_or(0, |e| e.states);
        self.exchange_call(Call::CompletedIntegratorStep, n, false)?;
        let t = self.core.time;
        let (model, memo, mut log) = self.log();
        let event = model.exchange_completed_step(t, memo, &mut log);
        self.core.last_successful_time = t;
        Ok(event)
    }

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

    fn lookup(&self, vr: u32, ty: VarType) -> Result<&Variable<M::Binding>, Fail<M::Error>> {
        self.index
            .get(vr, ty)
            .and_then(|i| self.vars.get(i))
            .ok_or_else(|| CallError::UnknownReference { ty, vr }.into())
    }

    /// FMI 3.0's variables beyond the table: `time`, and the event indicators of a
    /// model-exchange FMU (by their position).
    fn fmi3_extra(&self, vr: u32) -> Option<Extra> {
        if vr == variable::TIME_VR {
            return Some(Extra::Time);
        }
        let n = M::MODEL_EXCHANGE.map_or(0, |e| e.indicators);
        let k = vr.checked_sub(variable::INDICATOR_VR0)? as usize;
        (k < n).then_some(Extra::Indicator(k))
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Outcome<M> {
        self.require(Call::GetReal)?;
        // FMI 2.0's calls look up the table only: the extra variables are FMI 3.0's.
        if self.standard == Standard::Fmi3 {
            return self.get_real_fmi3(vrs, out);
        }
        // An unknown reference ends the call with Error where it stands, as a value that is
        // not finite does (the values before it are written, as the Reference FMUs do): a
        // second pass over the references would cost a tenth of an importer's point.
        let mut cache = self.core.model.cache(vrs.len());
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            *slot = self.read_real(*vr, &mut cache)?;
        }
        Ok(Status::Ok)
    }

    /// The table's Real at `vr`, finite: never a NaN or infinity with OK.
    #[inline(always)]
    fn read_real(&self, vr: u32, cache: &mut M::Cache<'_>) -> Result<f64, Fail<M::Error>> {
        let Some(s) = self.index.real(vr) else {
            return Err(self.unknown(vr, VarType::Real));
        };
        let v = self.core.model.real(s.binding, cache);
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.not_finite(usize::from(s.row), v))
        }
    }

    #[cold]
    #[inline(never)]
    fn unknown(&self, vr: u32, ty: VarType) -> Fail<M::Error> {
        CallError::UnknownReference { ty, vr }.into()
    }

    /// Never a NaN or infinity with fmi2OK: the state or the parameters set so far (before
    /// initialisation checks them) do not give this value.
    #[cold]
    #[inline(never)]
    fn not_finite(&self, row: usize, value: f64) -> Fail<M::Error> {
        let name = self.vars.get(row).map_or("?", |v| v.name);
        CallError::Argument(format!(
            "{name} is {value} here (the parameters or start values set so far do not give a finite value; {} names what is wrong)",
            Call::ExitInitializationMode.name(self.standard)
        ))
        .into()
    }

    /// `fmi3GetFloat64`: the table's variables, `time` and the event indicators.
    fn get_real_fmi3(&mut self, vrs: &[u32], out: &mut [f64]) -> Outcome<M> {
        let extra = |vr: u32| self.fmi3_extra(vr);
        // Every reference is checked before any value is written.
        let mut indicators = false;
        for vr in vrs {
            match extra(*vr) {
                Some(Extra::Time) => {}
                Some(Extra::Indicator(k)) => {
                    // of the state at the FMU's clock: once there is one
                    let readable = if self.exchange {
                        Call::GetEventIndicators.allows(self.core.phase, self.standard)
                    } else {
                        !matches!(
                            self.core.phase,
                            Phase::Instantiated | Phase::InitializationMode
                        )
                    };
                    if !readable {
                        return Err(CallError::Argument(format!(
                            "{} is a function of the state, which is there once initialisation is done (state {})",
                            variable::indicator_name(k),
                            self.core.phase.name(self.standard)
                        ))
                        .into());
                    }
                    indicators = true;
                }
                None => {
                    self.lookup(*vr, VarType::Real)?;
                }
            }
        }
        let z = if indicators {
            let mut z = vec![0.0; M::MODEL_EXCHANGE.map_or(0, |e| e.indicators)];
            if let Err(why) = self.core.model.exchange_indicators(&mut z) {
                return Err(CallError::Refused {
                    status: Status::Discard,
                    reason: format!("the event indicators at t = {} s: {why}", self.core.time),
                }
                .into());
            }
            z
        } else {
            Vec::new()
        };
        let mut cache = self.core.model.cache(vrs.len());
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            match extra(*vr) {
                Some(Extra::Time) => {
                    *slot = self.core.time;
                    continue;
                }
                Some(Extra::Indicator(k)) => {
                    *slot = z.get(k).copied().unwrap_or(f64::NAN);
                    continue;
                }
                None => {}
            }
            *slot = self.read_real(*vr, &mut cache)?;
        }
        Ok(Status::Ok)
    }

    /// `fmi2GetRealOutputDerivatives`: Real outputs, order 1; everything is checked before
    /// anything is written.
    pub fn get_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Outcome<M> {
        for (vr, order) in vrs.iter().zip(orders) {
            let v = self.lookup(*vr, VarType::Real)?;
            if v.causality != Causality::Output {
                return Err(CallError::Argument(format!(
                    "{} is not an output: only outputs have output derivatives",
                    v.name
                ))
                .into());
            }
            if *order != 1 {
                return Err(CallError::Argument(format!(
                    "order {order} of {}: expected 1 (maxOutputDerivativeOrder=\"1\")",
                    v.name
                ))
                .into());
            }
        }
        let mut cache = self.core.model.cache(vrs.len());
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let v = self.lookup(*vr, VarType::Real)?;
            let d = self.core.model.output_derivative(v.binding, &mut cache);
            *slot = match d {
                Some(d) if d.is_finite() => d,
                _ => {
                    return Err(CallError::Argument(format!(
                        "the derivative of {} is not finite here",
                        v.name
                    ))
                    .into())
                }
            };
        }
        Ok(Status::Ok)
    }

    /// The bindings of a partial-derivative call: unknowns must be outputs or state
    /// derivatives, knowns inputs or continuous states (the states the derivatives name), as
    /// `ModelStructure` lists them, and the seed finite.
    #[allow(clippy::type_complexity)]
    fn partials(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> Result<(Vec<M::Binding>, Vec<M::Binding>), Fail<M::Error>> {
        let is_state = |name: &str| self.vars.iter().any(|v| v.derivative_of == Some(name));
        let mut u = Vec::with_capacity(unknowns.len());
        for vr in unknowns {
            let v = self.lookup(*vr, VarType::Real)?;
            if v.causality != Causality::Output && v.derivative_of.is_none() {
                return Err(CallError::Argument(format!(
                    "unknown {vr} ({}) is neither an output nor a state derivative: expected one of ModelStructure's outputs or derivatives",
                    v.name
                ))
                .into());
            }
            u.push(v.binding);
        }
        let mut k = Vec::with_capacity(knowns.len());
        for vr in knowns {
            let v = self.lookup(*vr, VarType::Real)?;
            if v.causality != Causality::Input && !is_state(v.name) {
                return Err(CallError::Argument(format!(
                    "known {vr} ({}) is neither an input nor a continuous state: expected a known of ModelStructure",
                    v.name
                ))
                .into());
            }
            k.push(v.binding);
        }
        if let Some((i, s)) = seed.iter().enumerate().find(|(_, s)| !s.is_finite()) {
            return Err(
                CallError::Argument(format!("seed[{i}] = {s}: expected a finite seed")).into(),
            );
        }
        Ok((u, k))
    }

    /// Refuse derivatives that are not finite at this point, naming the first.
    fn finite_partials(&self, refs: &[u32], out: &[f64]) -> Outcome<M> {
        if let Some((vr, x)) = refs.iter().zip(out.iter()).find(|(_, x)| !x.is_finite()) {
            return Err(CallError::Argument(format!(
                "the derivative of value reference {vr} is {x} here (the parameters or start values set so far do not give a finite value)"
            ))
            .into());
        }
        Ok(Status::Ok)
    }

    /// Directional derivatives `out = J seed` (`adjoint` false), or FMI 3.0's adjoint ones
    /// `out = J^T seed` (seed over the unknowns, out over the knowns), J the exact Jacobian of
    /// the unknowns by the knowns; everything is checked before anything is written. The
    /// adjoint takes J column by column, one directional derivative per known.
    pub fn get_partial_derivatives(
        &mut self,
        adjoint: bool,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Outcome<M> {
        let (call, flag) = if adjoint {
            (
                Call::GetAdjointDerivative,
                "providesAdjointDerivatives=\"false\"",
            )
        } else {
            (
                Call::GetDirectionalDerivative,
                "providesDirectionalDerivative=\"false\"",
            )
        };
        self.require(call)?;
        if !M::DIRECTIONAL_DERIVATIVES {
            return Err(CallError::Unsupported(flag).into());
        }
        let (u, k) = self.partials(unknowns, knowns, seed)?;
        if !adjoint {
            self.core.model.directional_derivative(&u, &k, seed, out);
            return self.finite_partials(unknowns, out);
        }
        let mut column = vec![0.0; u.len()];
        for (j, kj) in k.iter().enumerate() {
            let one = std::slice::from_ref(kj);
            self.core
                .model
                .directional_derivative(&u, one, &[1.0], &mut column);
            self.finite_partials(unknowns, &column)?;
            if let Some(o) = out.get_mut(j) {
                *o = column.iter().zip(seed).map(|(d, s)| d * s).sum();
            }
        }
        Ok(Status::Ok)
    }

    /// `fmi2GetInteger` (Integers and Enumerations), `fmi3GetInt32` (Integers): every
    /// reference is checked before any value is written.
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Outcome<M> {
        self.require(Call::GetInteger)?;
        self.get_discrete(VarType::Integer, vrs, out, |m, b, c| m.integer(b, c))
    }

    /// `fmi3GetInt64`: the Enumerations (FMI 3.0 gives them as 64-bit integers).
    pub fn get_enumeration(&mut self, vrs: &[u32], out: &mut [i64]) -> Outcome<M> {
        self.require(Call::GetInt64)?;
        let get = |m: &M, b, c: &mut M::Cache<'_>| i64::from(m.integer(b, c));
        self.get_discrete(VarType::Enumeration, vrs, out, get)
    }

    /// `fmi2GetBoolean`, `fmi3GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Outcome<M> {
        self.require(Call::GetBoolean)?;
        self.get_discrete(VarType::Boolean, vrs, out, |m, b, c| m.boolean(b, c))
    }

    fn get_discrete<T>(
        &self,
        ty: VarType,
        vrs: &[u32],
        out: &mut [T],
        get: impl Fn(&M, M::Binding, &mut M::Cache<'_>) -> T,
    ) -> Outcome<M> {
        for vr in vrs {
            self.discrete(*vr, ty)?;
        }
        let mut cache = self.core.model.cache(vrs.len());
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let v = self.discrete(*vr, ty)?;
            *slot = get(&self.core.model, v.binding, &mut cache);
        }
        Ok(Status::Ok)
    }

    /// The row of the variable at `vr` that the functions of `ty` read and set: FMI 2.0's
    /// Integer functions serve Integers and Enumerations, FMI 3.0's `Int32` functions
    /// Integers and its `Int64` ones Enumerations.
    fn discrete(&self, vr: u32, ty: VarType) -> Result<&Variable<M::Binding>, Fail<M::Error>> {
        let v = self.lookup(vr, ty)?;
        let fits = match (self.standard, ty) {
            (Standard::Fmi2, VarType::Integer) => v.ty.integer_like(),
            _ => v.ty == ty,
        };
        if fits {
            return Ok(v);
        }
        let functions = match v.ty {
            VarType::Enumeration => "fmi3GetInt64/fmi3SetInt64",
            _ => "fmi3GetInt32/fmi3SetInt32",
        };
        Err(CallError::Argument(format!(
            "{} (value reference {vr}) is {:?} {}: expected {:?}; it is read and set with {functions}",
            v.name,
            v.ty,
            v.declared.map_or("", |t| t.name),
            ty
        ))
        .into())
    }

    /// `fmi2SetInteger` (Integers and Enumerations), `fmi3SetInt32` (Integers).
    pub fn set_integer(&mut self, vrs: &[u32], vals: &[i32]) -> Outcome<M> {
        self.require(Call::SetInteger)?;
        let vals: Vec<i64> = vals.iter().map(|v| i64::from(*v)).collect();
        self.set_discrete(VarType::Integer, vrs, &vals)
    }

    /// `fmi3SetInt64`: the Enumerations.
    pub fn set_enumeration(&mut self, vrs: &[u32], vals: &[i64]) -> Outcome<M> {
        self.require(Call::SetInt64)?;
        self.set_discrete(VarType::Enumeration, vrs, vals)
    }

    /// `fmi2SetBoolean`, `fmi3SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], vals: &[bool]) -> Outcome<M> {
        self.require(Call::SetBoolean)?;
        let vals: Vec<i64> = vals.iter().map(|v| i64::from(*v)).collect();
        self.set_discrete(VarType::Boolean, vrs, &vals)
    }

    /// References, phases and types are checked before any value is written: a call with an
    /// error writes none. A value outside its variable's declared domain (`min`/`max`, an
    /// enumeration's items) is refused alone with Discard and the variable keeps its value,
    /// as a Real input's is.
    fn set_discrete(&mut self, ty: VarType, vrs: &[u32], vals: &[i64]) -> Outcome<M> {
        for vr in vrs {
            let v = self.discrete(*vr, ty)?;
            self.settable(v)?;
        }
        let mut refused = Vec::new();
        for (vr, val) in vrs.iter().zip(vals) {
            let v = self.discrete(*vr, ty)?;
            let b = v.binding;
            if let Some(why) = v.discrete_violation(*val) {
                refused.push(why);
                continue;
            }
            match (v.ty, i32::try_from(*val)) {
                (VarType::Boolean, _) => self.core.model.set_boolean(b, *val != 0),
                (_, Ok(x)) => self.core.model.set_integer(b, x),
                (_, Err(_)) => refused.push(format!(
                    "{} = {val} is outside the 32-bit range the FMU holds",
                    v.name
                )),
            }
        }
        if refused.is_empty() {
            Ok(Status::Ok)
        } else {
            Err(CallError::Refused {
                status: Status::Discard,
                reason: refused.join("; "),
            }
            .into())
        }
    }

    /// Whether `v` may be set now (FMI 2.0.5 table of section 4.2.4; inputs also before
    /// initialisation, as FMPy and the Compliance Checker do).
    fn settable(&self, v: &Variable<M::Binding>) -> Result<(), Fail<M::Error>> {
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

    /// Find again which quick paths the instance lets through: after the instantiation and
    /// after every call the whole way ([`crate::ffi::call`]), the only places where what
    /// they check changes (the phase, the interface, the poisoning, the logging, what is
    /// pending). A quick path changes none of it.
    pub fn refresh_quick(&mut self) {
        let clear = !self.poisoned;
        let allowed = |c: Call| {
            clear
                && c.allows(self.core.phase, self.standard)
                && c.of_interface(self.exchange, self.standard)
        };
        self.quick = Quick {
            set: if allowed(Call::SetReal) {
                self.core.phase.bit()
            } else {
                0
            },
            step: allowed(Call::DoStep)
                && !(M::EVENT_MODE && self.event_mode && self.early_return)
                && self.logger.quiet()
                && self.pending.is_empty(),
            // FMI 3.0's `time` and event indicators are not in the table (the packaging
            // refuses a table that uses their references): the quick get finds no row for
            // them and leaves them to the whole way
            get: allowed(Call::GetReal),
        };
    }

    /// Every value may be set now ([`Instance::set_real`]'s checks pass) and its variable holds
    /// it already ([`Model::holds`]): such a set changes nothing. A set of one value, a lean
    /// master's, is checked without the loop.
    #[inline(always)]
    pub fn holds_all(&self, vrs: &[u32], vals: &[f64]) -> bool {
        match (vrs, vals) {
            ([vr], [val]) => self.holds(*vr, *val),
            _ => self.holds_each(vrs, vals),
        }
    }

    #[inline(never)]
    fn holds_each(&self, vrs: &[u32], vals: &[f64]) -> bool {
        vrs.iter().zip(vals).all(|(vr, val)| self.holds(*vr, *val))
    }

    #[inline(always)]
    fn holds(&self, vr: u32, val: f64) -> bool {
        self.index.real(vr).is_some_and(|s| {
            // a value held is one admitted when it was set, finite: no check of its own
            u32::from(s.settable_in) & self.quick.set != 0 && self.core.model.holds(s.binding, val)
        })
    }

    /// Values are checked before any is written: a call with an error writes none. A value the
    /// model does not admit (an input outside its domain) is refused alone with `fmi2Discard`
    /// and keeps its value.
    pub fn set_real(&mut self, vrs: &[u32], vals: &[f64]) -> Outcome<M> {
        self.require(Call::SetReal)?;
        let phase = self.core.phase.bit();
        // Every value is checked before any is written; the first that changes its variable
        // is where the writing starts (a master that sets held inputs writes nothing).
        let mut changes = None;
        for (i, (vr, val)) in vrs.iter().zip(vals.iter()).enumerate() {
            let Some(s) = self.index.real(*vr) else {
                return Err(self.unknown(*vr, VarType::Real));
            };
            if u32::from(s.settable_in) & phase == 0 || !val.is_finite() {
                return Err(self.not_settable(usize::from(s.row), *val));
            }
            if changes.is_none() && !self.core.model.holds(s.binding, *val) {
                changes = Some(i);
            }
        }
        let Some(from) = changes else {
            return Ok(Status::Ok);
        };
        let mut refused: Option<Vec<String>> = None;
        for (vr, val) in vrs.iter().zip(vals.iter()).skip(from) {
            let Some(s) = self.index.real(*vr) else {
                return Err(self.unknown(*vr, VarType::Real));
            };
            if let Err(why) = self.core.model.assign(s.binding, *val) {
                refused.get_or_insert_with(Vec::new).push(why);
            }
        }
        match refused {
            None => Ok(Status::Ok),
            Some(why) => Err(CallError::Refused {
                status: Status::Discard,
                reason: why.join("; "),
            }
            .into()),
        }
    }

    /// Why the row may not take `value` now: not settable in this phase, or not finite.
    #[cold]
    #[inline(never)]
    fn not_settable(&self, row: usize, value: f64) -> Fail<M::Error> {
        let Some(v) = self.vars.get(row) else {
            return CallError::Argument(format!("variable row {row} is not in the table")).into();
        };
        if let Err(e) = self.settable(v) {
            return e;
        }
        CallError::NotFinite {
            name: v.name,
            value,
        }
        .into()
    }

    /// `fmi2SetString` and FMI 3.0's setters of types the shell has no variables of: the
    /// FMU has no variable these may set.
    pub fn set_other(&mut self, call: Call, vrs: &[u32]) -> Outcome<M> {
        self.require(call)?;
        match vrs.first() {
            None => Ok(Status::Ok),
            Some(vr) => Err(CallError::NoSuchVariables { vr: *vr }.into()),
        }
    }

    /// `fmi2GetString` and FMI 3.0's getters of types the shell has no variables of.
    pub fn get_other(&mut self, call: Call, vrs: &[u32]) -> Outcome<M> {
        self.require(call)?;
        match vrs.first() {
            None => Ok(Status::Ok),
            Some(vr) => Err(CallError::NoSuchVariables { vr: *vr }.into()),
        }
    }

    /// The communication point `tc + h` after checking it against the FMU's clock: the
    /// checks of [`Instance::target_refusal`], each written so that a NaN fails it.
    #[inline(always)]
    fn target(&self, tc: f64, h: f64) -> Result<StepRequest, Fail<M::Error>> {
        let c = &self.core;
        let t = c.time;
        let to = t + h;
        let slack = crate::model::clock_slack(t) + 1e-6 * h;
        let stop_time = c.experiment.stop_time;
        // With the clock finite, `to` past it and finite is `h` finite and > 0.
        let ok = to > t
            && to < f64::INFINITY
            && (tc - t).abs() <= slack
            && to <= c.experiment.stop_reach() + 1e-6 * h;
        if !ok {
            return Err(self.target_refusal(tc, h));
        }
        Ok(StepRequest {
            from: t,
            to,
            // a stop time is finite: no NaN to order
            stop: match stop_time {
                Some(s) if s > to => s,
                Some(_) => to,
                None => f64::INFINITY,
            },
        })
    }

    /// Why [`Instance::target`] refused the step.
    #[cold]
    #[inline(never)]
    fn target_refusal(&self, tc: f64, h: f64) -> Fail<M::Error> {
        match self.target_checked(tc, h) {
            Err(e) => e,
            Ok(req) => CallError::Argument(format!(
                "the step from t = {} s to {} s is refused",
                req.from, req.to
            ))
            .into(),
        }
    }

    /// The step's checks one by one, each with its message.
    fn target_checked(&self, tc: f64, h: f64) -> Result<StepRequest, Fail<M::Error>> {
        let c = &self.core;
        if !(h.is_finite() && h > 0.0) {
            return Err(CallError::Argument(format!(
                "communicationStepSize = {h} must be finite and > 0"
            ))
            .into());
        }
        // The importer's time may differ from the FMU's clock by the round-off its own grid
        // accumulates (a t = n*h master against the FMU's sum of steps drifts by up to about
        // n*eps*t): 1e-9 relative covers ten million steps.
        let slack = crate::model::clock_slack(c.time) + 1e-6 * h;
        if !tc.is_finite() || (tc - c.time).abs() > slack {
            return Err(CallError::Argument(format!(
                "currentCommunicationPoint = {tc} s, but the FMU is at t = {} s (expected within {slack:e} s)",
                c.time
            )).into());
        }
        let to = c.time + h;
        if !(to.is_finite() && to > c.time) {
            return Err(CallError::Argument(format!(
                "the step from t = {} s by {h:e} s does not move the clock (t + h = {to}): the step is below the clock's resolution or leaves the range of numbers",
                c.time
            )).into());
        }
        let stop_time = c.experiment.stop_time;
        if let Some(stop) = stop_time {
            if to > c.experiment.stop_reach() + 1e-6 * h {
                return Err(CallError::Argument(format!(
                    "the step to t = {to} s passes stopTime = {stop} s"
                ))
                .into());
            }
        }
        Ok(StepRequest {
            from: c.time,
            to,
            stop: stop_time.map_or(f64::INFINITY, |s| s.max(to)),
        })
    }

    /// [`Instance::do_step`] for a step [`Model::idle_step`] takes, with no log category on
    /// and no line held: nothing to log or refuse. `false`, having changed nothing, sends the
    /// call the whole way.
    #[inline(always)]
    pub fn step_quietly(&mut self, tc: f64, h: f64) -> bool {
        if !self.quick.step {
            return false;
        }
        let Ok(req) = self.target(tc, h) else {
            return false;
        };
        if !self.core.model.idle_step(&req) {
            return false;
        }
        self.returned_early = false;
        self.clock_to(req.to);
        true
    }

    /// [`Instance::get_real`] of values all in the variable table and finite (FMI 3.0's
    /// `time` and event indicators are not): `false` sends the call the whole way, which
    /// reads them again from the start and says what is wrong. Reading logs nothing.
    #[inline(always)]
    pub fn read_all(&self, vrs: &[u32], out: &mut [f64]) -> bool {
        if !self.quick.get {
            return false;
        }
        // FMI 3.0's get finds every reference before it writes a value (FMI 2.0's writes each
        // as it reads it): so does its quick path, so that a call the whole way refuses finds
        // `out` as the importer left it
        if self.standard == Standard::Fmi3 && !vrs.iter().all(|vr| self.index.real(*vr).is_some()) {
            return false;
        }
        let bindings = vrs
            .iter()
            .map(|vr| self.index.real(*vr).map(|s| &s.binding));
        self.core.model.read_reals(bindings, out)
    }

    #[inline(always)]
    pub fn do_step(&mut self, tc: f64, h: f64) -> Outcome<M> {
        self.require(Call::DoStep)?;
        let req = self.target(tc, h)?;
        self.returned_early = false;
        if M::EVENT_MODE && self.event_mode && self.early_return {
            return self.step_until_event(&req);
        }
        let (model, memo, mut log) = self.log();
        match model.step(&req, memo, &mut log) {
            Ok(()) => self.stepped(req.to),
            Err(e) => Err(self.step_failed(e)),
        }
    }

    /// FMI 3.0's step that may end early at an event (`earlyReturnAllowed`).
    #[inline(never)]
    fn step_until_event(&mut self, req: &StepRequest) -> Outcome<M> {
        let (model, memo, mut log) = self.log();
        match model.step_until_event(req, memo, &mut log) {
            Ok(at) => {
                self.returned_early = at.is_some();
                self.stepped(at.unwrap_or(req.to))
            }
            Err(e) => Err(self.step_failed(e)),
        }
    }

    /// The step to `end` stands: the log lines held for it go out, and the clock moves there.
    #[inline(always)]
    fn stepped(&mut self, end: f64) -> Outcome<M> {
        self.log().2.send_due(end);
        self.clock_to(end);
        Ok(Status::Ok)
    }

    /// The clock at the end of a step that stands (the quick one included).
    #[inline(always)]
    fn clock_to(&mut self, end: f64) {
        self.core.time = end;
        self.core.last_successful_time = end;
    }

    /// A step that failed: the instance keeps its clock, and ends if the model says so.
    #[cold]
    #[inline(never)]
    fn step_failed(&mut self, e: Fail<M::Error>) -> Fail<M::Error> {
        let c = &mut self.core;
        c.phase = Phase::StepFailed;
        c.last_successful_time = c.time;
        c.terminated = match &*e {
            CallError::StepFailed { error, .. } | CallError::Model(error) => error.terminal(),
            _ => false,
        };
        e
    }

    /// A status the FMU answers (FMI 2.0's `fmi2GetXStatus`): `value` for the one `kind` it
    /// knows, Discard for the rest.
    pub fn status_kind<T>(
        &self,
        call: Call,
        kind: i32,
        known: (i32, &str),
        value: T,
    ) -> Result<T, Fail<M::Error>> {
        self.require(call)?;
        if kind == known.0 {
            Ok(value)
        } else {
            Err(CallError::Refused {
                status: Status::Discard,
                reason: format!(
                    "status kind {kind} is not available; only {} ({})",
                    known.1, known.0
                ),
            }
            .into())
        }
    }

    pub fn status_other(&self, call: Call, kind: i32) -> Outcome<M> {
        self.require(call)?;
        Err(CallError::Refused {
            status: Status::Discard,
            reason: format!("status kind {kind} is not available (the FMU runs synchronously)"),
        }
        .into())
    }
}

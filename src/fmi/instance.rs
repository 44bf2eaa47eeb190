//! One FMU instance: the FMI 2.0 co-simulation state machine around the valve model and its
//! solver. No FFI here: the export layer turns C arguments into these calls.

use super::logger::{Category, Logger};
use super::types::fmi2Status;
use crate::model::mode::Mode;
use crate::model::mode::{HybridReport, HYBRID_ITEMS, LOCATED_ITEMS};
use crate::model::params::Params;
use crate::model::state::{check_inputs, check_state, q, Inputs, State, INPUTS, NQ};
use crate::model::surfaces::{N_LOCATED, SURFACES};
use crate::model::variables::{self, Binding, Causality, Initial, VarType, Variable};
use crate::model::{evaluate, outputs};
use crate::simulation::ValveSystem;
use crate::solver::{CoSimulation, Config, Event, Observed, SolverError};

/// The states of the co-simulation state machine (FMI 2.0.5, section 4.2.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    Instantiated = 0,
    InitializationMode = 1,
    StepComplete = 2,
    StepFailed = 3,
    Terminated = 4,
    Error = 5,
}

impl Phase {
    pub fn from_code(c: u8) -> Option<Self> {
        [
            Phase::Instantiated,
            Phase::InitializationMode,
            Phase::StepComplete,
            Phase::StepFailed,
            Phase::Terminated,
            Phase::Error,
        ]
        .get(c as usize)
        .copied()
    }
    fn name(self) -> &'static str {
        match self {
            Phase::Instantiated => "instantiated",
            Phase::InitializationMode => "initializationMode",
            Phase::StepComplete => "stepComplete",
            Phase::StepFailed => "stepFailed",
            Phase::Terminated => "terminated",
            Phase::Error => "error",
        }
    }
}

/// Sets of phases in which a call is legal.
pub mod allowed {
    use super::Phase::{self, *};
    pub const SETUP: &[Phase] = &[Instantiated];
    pub const EXIT_INIT: &[Phase] = &[InitializationMode];
    pub const SET: &[Phase] = &[Instantiated, InitializationMode, StepComplete];
    pub const GET: &[Phase] = &[
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ];
    pub const DO_STEP: &[Phase] = &[StepComplete];
    pub const TERMINATE: &[Phase] = &[StepComplete, StepFailed];
    pub const FMU_STATE: &[Phase] = &[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ];
    pub const STATUS: &[Phase] = &[StepComplete, StepFailed, Terminated];
    pub const INPUT_DERIVATIVES: &[Phase] = &[Instantiated, InitializationMode, StepComplete];
    pub const OUTPUT_DERIVATIVES: &[Phase] = &[StepComplete, StepFailed, Terminated, Error];
}

/// The running simulation: the valve with held inputs and its integrator.
pub type Running = CoSimulation<ValveSystem, NQ, N_LOCATED>;

/// Everything an FMU state holds: the instance less its name and callbacks.
#[derive(Clone, Debug, PartialEq)]
pub struct Core {
    pub phase: Phase,
    pub params: Params,
    /// start values of the states (masses are recomputed from pressure and temperature)
    pub start: State,
    pub inputs: Inputs,
    pub tolerance: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// the FMU's own clock: the last communication point reached
    pub time: f64,
    /// state and mode at `time`
    pub x: State,
    pub mode: Mode,
    pub running: Option<Running>,
    pub last_successful_time: f64,
    pub terminated: bool,
}

/// Default relative tolerance (DefaultExperiment).
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

/// The tolerances the solver works in: tighter than 1e-12 is below what double precision
/// resolves in the pressures (a step would take minutes), looser than 1e-2 leaves the
/// pressures a tenth of their range off.
pub const TOLERANCE_RANGE: (f64, f64) = (1e-12, 1e-2);

impl Core {
    fn new() -> Self {
        let params = Params::default();
        let start = variables::start_defaults(&params);
        let inputs = Inputs::default();
        Core {
            phase: Phase::Instantiated,
            mode: Mode::of_state(&start, &inputs, &params),
            params,
            x: start,
            start,
            inputs,
            tolerance: DEFAULT_TOLERANCE,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            running: None,
            last_successful_time: 0.0,
            terminated: false,
        }
    }

    /// The state values are served from: the start state (masses from temperatures) before
    /// initialisation is done, the state at the communication point afterwards.
    fn current(&self) -> (State, Mode) {
        if self.running.is_some() {
            (self.x, self.mode)
        } else {
            let x = self.start_state();
            (x, Mode::of_state(&x, &self.inputs, &self.params))
        }
    }

    fn start_state(&self) -> State {
        let s = &self.start;
        crate::model::state::start_state(
            &self.params,
            [s[q::P1], s[q::P2], s[q::P3]],
            [s[q::XPV], s[q::VPV], s[q::XMV], s[q::VMV], s[q::I]],
        )
    }
}

/// The `logEvents` line of a located event.
fn event_line(e: &Event<Mode>) -> String {
    let name = SURFACES.get(e.surface).map_or("?", |s| s.name);
    format!(
        "t = {:.9} s: {} crossed {}; {} -> {}",
        e.t,
        name,
        if e.upward { "upwards" } else { "downwards" },
        e.before.describe(),
        e.after.describe()
    )
}

/// The outcome of a call: a status, with its reason when not OK.
pub type Outcome = Result<fmi2Status, (fmi2Status, String)>;

fn error<T>(msg: impl Into<String>) -> Result<T, (fmi2Status, String)> {
    Err((fmi2Status::Error, msg.into()))
}

/// Positions in the variable table by value reference, one dense table per type.
struct VrIndex {
    real: Vec<Option<u16>>,
    integer: Vec<Option<u16>>,
}

impl VrIndex {
    fn new(vars: &[Variable]) -> Self {
        let mut ix = VrIndex {
            real: Vec::new(),
            integer: Vec::new(),
        };
        for (i, v) in vars.iter().enumerate() {
            let table = match v.ty {
                VarType::Real => &mut ix.real,
                VarType::Integer => &mut ix.integer,
            };
            let at = v.vr as usize;
            if table.len() <= at {
                table.resize(at + 1, None);
            }
            if let Some(slot) = table.get_mut(at) {
                *slot = u16::try_from(i).ok();
            }
        }
        ix
    }

    fn get(&self, vr: u32, ty: VarType) -> Option<usize> {
        let table = match ty {
            VarType::Real => &self.real,
            VarType::Integer => &self.integer,
        };
        table
            .get(usize::try_from(vr).ok()?)
            .copied()
            .flatten()
            .map(usize::from)
    }
}

/// An FMU instance.
pub struct Instance {
    pub logger: Logger,
    pub core: Core,
    /// set when a panic was caught in a call: only Reset and FreeInstance are accepted
    pub poisoned: bool,
    /// `logEvents` lines of events the solver located beyond the communication point: they
    /// are logged when the FMU's clock reaches them, and dropped if an input change moves the
    /// solver back before them (then they never happened)
    pending_events: Vec<(f64, String)>,
    /// hybrid states at the last communication point, for logging the tracked changes
    last_report: Option<HybridReport>,
    vars: Vec<Variable>,
    /// position in `vars` by type and value reference: every get and set looks up through it
    /// (the references are small and dense, so a table beats hashing)
    index: VrIndex,
    guid: String,
}

impl Instance {
    pub fn new(logger: Logger) -> Self {
        let vars = variables::table();
        let guid = variables::guid(&vars);
        Instance {
            logger,
            core: Core::new(),
            poisoned: false,
            pending_events: Vec::new(),
            last_report: None,
            index: VrIndex::new(&vars),
            vars,
            guid,
        }
    }

    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// Reject a call in a phase the standard does not allow it in.
    pub fn require(&self, call: &str, phases: &[Phase]) -> Result<(), (fmi2Status, String)> {
        if self.poisoned {
            return error(format!(
                "{call}: a panic was caught in an earlier call; only fmi2Reset and fmi2FreeInstance are accepted"
            ));
        }
        if phases.contains(&self.core.phase) {
            Ok(())
        } else {
            let names: Vec<&str> = phases.iter().map(|p| p.name()).collect();
            error(format!(
                "{call} is not allowed in state {}; expected one of: {}",
                self.core.phase.name(),
                names.join(", ")
            ))
        }
    }

    /// Log the reason of a failed call. After `fmi2Error` the standard's rule holds: "the
    /// simulation cannot be continued with this FMU instance": the instance moves to the error
    /// state, where values can still be read, and only fmi2SetFMUstate, fmi2Reset and
    /// fmi2FreeInstance lead on.
    pub fn finish(&mut self, call: &str, r: Outcome) -> fmi2Status {
        match r {
            Ok(s) => s,
            Err((status, msg)) => {
                self.logger.status(status, &format!("{call}: {msg}"));
                if status == fmi2Status::Error {
                    self.core.phase = Phase::Error;
                }
                status
            }
        }
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Outcome {
        self.require("fmi2SetupExperiment", allowed::SETUP)?;
        if !start.is_finite() {
            return error(format!("startTime = {start} is not finite"));
        }
        let mut status = fmi2Status::OK;
        let tolerance = match tolerance {
            Some(tol) if !(tol.is_finite() && tol > 0.0 && tol < 1.0) => {
                return error(format!("tolerance = {tol} must lie in (0, 1)"));
            }
            Some(tol) if !(TOLERANCE_RANGE.0..=TOLERANCE_RANGE.1).contains(&tol) => {
                let taken = tol.clamp(TOLERANCE_RANGE.0, TOLERANCE_RANGE.1);
                self.logger.status(
                    fmi2Status::Warning,
                    &format!(
                        "fmi2SetupExperiment: tolerance = {tol:e} is outside [{:e}, {:e}], the range the solver works in; taken as {taken:e}",
                        TOLERANCE_RANGE.0, TOLERANCE_RANGE.1
                    ),
                );
                status = fmi2Status::Warning;
                Some(taken)
            }
            other => other,
        };
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return error(format!(
                    "stopTime = {stop} must be finite and >= startTime = {start}"
                ));
            }
        }
        self.core.tolerance = tolerance.unwrap_or(DEFAULT_TOLERANCE);
        self.core.start_time = start;
        self.core.stop_time = stop;
        self.core.time = start;
        Ok(status)
    }

    pub fn enter_initialization_mode(&mut self) -> Outcome {
        self.require("fmi2EnterInitializationMode", allowed::SETUP)?;
        self.core.phase = Phase::InitializationMode;
        Ok(fmi2Status::OK)
    }

    pub fn exit_initialization_mode(&mut self) -> Outcome {
        self.require("fmi2ExitInitializationMode", allowed::EXIT_INIT)?;
        let violations = self.core.params.validate();
        if !violations.is_empty() {
            let msgs: Vec<String> = violations.iter().map(|v| v.message.clone()).collect();
            self.core.phase = Phase::Error;
            return error(format!(
                "{} parameter violation(s): {}",
                msgs.len(),
                msgs.join("; ")
            ));
        }
        let x0 = self.core.start_state();
        let checked =
            check_state(&x0, &self.core.params).and_then(|_| check_inputs(&self.core.inputs));
        if let Err(e) = checked {
            self.core.phase = Phase::Error;
            return error(format!("invalid start: {e}"));
        }
        let system = ValveSystem::new(self.core.params.clone(), self.core.inputs);
        let mode = system.mode_of(&x0);
        let config = Config {
            rtol: self.core.tolerance,
            ..Config::default()
        };
        self.core.x = x0;
        self.core.mode = mode;
        self.core.time = self.core.start_time;
        self.core.last_successful_time = self.core.start_time;
        self.core.running = Some(Running::new(system, config, self.core.start_time, x0, mode));
        self.core.phase = Phase::StepComplete;
        self.last_report = Some(HybridReport::of(&x0, &self.core.inputs, &self.core.params));
        self.logger.debug(
            Category::Events,
            &format!(
                "t = {} s: start in {}; hybrid states: {}",
                self.core.time,
                mode.describe(),
                crate::model::HybridReport::of(&x0, &self.core.inputs, &self.core.params)
                    .names()
                    .join("; ")
            ),
        );
        Ok(fmi2Status::OK)
    }

    pub fn terminate(&mut self) -> Outcome {
        self.require("fmi2Terminate", allowed::TERMINATE)?;
        self.core.phase = Phase::Terminated;
        Ok(fmi2Status::OK)
    }

    /// Log the hybrid states that changed without a located event (flow direction, choking)
    /// since the last communication point `from`: their time is known to that interval.
    fn log_tracked_changes(&mut self, from: f64) {
        let c = &self.core;
        let now = HybridReport::of(&c.x, &c.inputs, &c.params);
        if let Some(before) = self.last_report {
            for (k, ((item, names), (a, b))) in HYBRID_ITEMS
                .iter()
                .zip(before.0.iter().zip(now.0.iter()))
                .enumerate()
            {
                if a != b && !LOCATED_ITEMS.contains(&k) {
                    let name = |i: &usize| names.get(*i).copied().unwrap_or("?");
                    self.logger.debug(
                        Category::Events,
                        &format!(
                            "between t = {from:.6} s and {:.6} s: {item}: {} -> {}",
                            c.time,
                            name(a),
                            name(b)
                        ),
                    );
                }
            }
        }
        self.last_report = Some(now);
    }

    /// `fmi2SetFMUstate`: the saved core, with no log lines pending from the abandoned run.
    pub fn set_core(&mut self, core: Core) {
        self.core = core;
        self.pending_events.clear();
        self.last_report = None;
    }

    pub fn reset(&mut self) -> Outcome {
        self.core = Core::new();
        // As after fmi2Instantiate: the logging set there, not what was set since.
        self.logger.restore_initial();
        self.poisoned = false;
        self.pending_events.clear();
        self.last_report = None;
        Ok(fmi2Status::OK)
    }

    fn lookup(&self, vr: u32, ty: VarType) -> Result<&Variable, (fmi2Status, String)> {
        self.index
            .get(vr, ty)
            .and_then(|i| self.vars.get(i))
            .map_or_else(|| error(format!("unknown {ty:?} value reference {vr}")), Ok)
    }

    /// The value of `v` at state `x`; algebraic outputs come from `eval`, which the caller
    /// computes at most once per call however many outputs it asks for.
    fn value(
        &self,
        v: &Variable,
        x: &State,
        eval: &mut dyn FnMut() -> crate::model::Evaluation<f64>,
    ) -> f64 {
        let c = &self.core;
        match v.binding {
            Binding::Param(k) => c.params.to_array().get(k).copied().unwrap_or(f64::NAN),
            Binding::Input(k) => c.inputs.get(k).unwrap_or(f64::NAN),
            Binding::State(k) => x.get(k).copied().unwrap_or(f64::NAN),
            Binding::Output(k) => outputs::OUTPUTS
                .get(k)
                .map_or(f64::NAN, |o| (o.get)(&eval())),
            Binding::Local(k) => outputs::LOCALS
                .get(k)
                .map_or(f64::NAN, |o| (o.get)(&eval())),
            Binding::Counter(k) => self.counter(k) as f64,
            Binding::Hybrid(_) => f64::NAN,
        }
    }

    fn counter(&self, k: usize) -> i64 {
        let s = self
            .core
            .running
            .as_ref()
            .map(|r| r.integrator.state.stats)
            .unwrap_or_default();
        [s.steps, s.rejected, s.events, s.rhs, s.jacobians]
            .get(k)
            .map_or(0, |v| *v as i64)
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Outcome {
        self.require("fmi2GetReal", allowed::GET)?;
        // Every reference is checked before any value is written.
        for vr in vrs {
            self.lookup(*vr, VarType::Real)?;
        }
        let (x, mode) = self.core.current();
        let c = &self.core;
        let mut cached = None;
        let mut eval = || {
            *cached.get_or_insert_with(|| evaluate(&c.params, &x, &c.inputs.d, c.inputs.u, mode))
        };
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let v = self.lookup(*vr, VarType::Real)?;
            *slot = self.value(v, &x, &mut eval);
            if !slot.is_finite() {
                // Never a NaN or infinity with fmi2OK: the state or the parameters set so far
                // (before initialisation checks them) do not give this value.
                return error(format!(
                    "{} is {} here (the parameters or start values set so far do not give a finite value; fmi2ExitInitializationMode names what is wrong)",
                    v.name, slot
                ));
            }
        }
        Ok(fmi2Status::OK)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Outcome {
        self.require("fmi2GetInteger", allowed::GET)?;
        for vr in vrs {
            let v = self.lookup(*vr, VarType::Integer)?;
            if !matches!(v.binding, Binding::Counter(_) | Binding::Hybrid(_)) {
                return error(format!("value reference {vr} is not an Integer"));
            }
        }
        let (x, _) = self.core.current();
        let c = &self.core;
        let mut report = None;
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let v = self.lookup(*vr, VarType::Integer)?;
            *slot = match v.binding {
                Binding::Counter(k) => self.counter(k).clamp(0, i32::MAX as i64) as i32,
                Binding::Hybrid(k) => {
                    let r =
                        report.get_or_insert_with(|| HybridReport::of(&x, &c.inputs, &c.params));
                    r.0.get(k).map_or(-1, |s| *s as i32)
                }
                _ => return error(format!("value reference {vr} is not an Integer")),
            };
        }
        Ok(fmi2Status::OK)
    }

    /// Whether `v` may be set now (FMI 2.0.5 table of section 4.2.4; inputs also before
    /// initialisation, as FMPy and the Compliance Checker do).
    fn settable(&self, v: &Variable) -> Result<(), String> {
        let phase = self.core.phase;
        let ok = match v.causality {
            Causality::Input => true,
            Causality::Parameter | Causality::Output => {
                v.initial == Initial::Exact
                    && matches!(phase, Phase::Instantiated | Phase::InitializationMode)
            }
            Causality::Local => false,
        };
        if ok {
            Ok(())
        } else if v.initial == Initial::Calculated {
            Err(format!(
                "{} is calculated by the FMU and cannot be set",
                v.name
            ))
        } else {
            Err(format!(
                "{} ({:?}) cannot be set in state {}",
                v.name,
                v.causality,
                phase.name()
            ))
        }
    }

    /// Values are checked before any is written: a call with an error writes none. An input
    /// outside its domain (`state::INPUTS`) by more than round-off is refused alone with
    /// `fmi2Discard` and keeps its value; within round-off it is taken as the bound.
    pub fn set_real(&mut self, vrs: &[u32], vals: &[f64]) -> Outcome {
        self.require("fmi2SetReal", allowed::SET)?;
        for (vr, val) in vrs.iter().zip(vals.iter()) {
            let v = self.lookup(*vr, VarType::Real)?;
            self.settable(v).or_else(error)?;
            if !val.is_finite() {
                return error(format!("{} = {val} is not finite", v.name));
            }
        }
        let mut refused = Vec::new();
        for (vr, val) in vrs.iter().zip(vals.iter()) {
            let binding = self.lookup(*vr, VarType::Real)?.binding;
            let c = &mut self.core;
            match binding {
                Binding::Input(k) => match INPUTS.get(k).map(|spec| (spec, spec.admit(*val))) {
                    Some((_, Ok(x))) => c.inputs.set(k, x),
                    Some((spec, Err(why))) => refused.push(format!(
                        "{}; {} keeps {:e} {}",
                        why.0,
                        spec.name,
                        c.inputs.get(k).unwrap_or(f64::NAN),
                        spec.unit
                    )),
                    None => {}
                },
                Binding::Param(k) => {
                    if let Some(slot) = c.params.slots_mut().into_iter().nth(k) {
                        *slot = *val;
                    }
                }
                Binding::State(k) => {
                    if let Some(s) = c.start.get_mut(k) {
                        *s = *val;
                    }
                }
                _ => {}
            }
        }
        if refused.is_empty() {
            Ok(fmi2Status::OK)
        } else {
            Err((fmi2Status::Discard, refused.join("; ")))
        }
    }

    pub fn set_other(&mut self, call: &str, vrs: &[u32]) -> Outcome {
        self.require(call, allowed::SET)?;
        match vrs.first() {
            None => Ok(fmi2Status::OK),
            Some(vr) => {
                let what = match self.vars.iter().find(|v| v.vr == *vr) {
                    Some(v) if v.ty == VarType::Integer => {
                        format!("{} is calculated by the FMU and cannot be set", v.name)
                    }
                    _ => format!("unknown value reference {vr} for {call}"),
                };
                error(what)
            }
        }
    }

    pub fn get_other(&mut self, call: &str, vrs: &[u32]) -> Outcome {
        self.require(call, allowed::GET)?;
        match vrs.first() {
            None => Ok(fmi2Status::OK),
            Some(vr) => error(format!(
                "unknown value reference {vr} for {call}: the FMU has no such variables"
            )),
        }
    }

    pub fn do_step(&mut self, tc: f64, h: f64) -> Outcome {
        self.require("fmi2DoStep", allowed::DO_STEP)?;
        let c = &mut self.core;
        if !(h.is_finite() && h > 0.0) {
            return error(format!(
                "communicationStepSize = {h} must be finite and > 0"
            ));
        }
        // The importer's time may differ from the FMU's clock by the round-off its own grid
        // accumulates (a t = n*h master against the FMU's sum of steps drifts by up to about
        // n*eps*t): 1e-9 relative covers ten million steps.
        let slack = 1e-9 * c.time.abs().max(1.0) + 1e-6 * h;
        if !tc.is_finite() || (tc - c.time).abs() > slack {
            return error(format!(
                "currentCommunicationPoint = {tc} s, but the FMU is at t = {} s (expected within {slack:e} s)",
                c.time
            ));
        }
        let target = c.time + h;
        if !(target.is_finite() && target > c.time) {
            return error(format!(
                "the step from t = {} s by {h:e} s does not move the clock (t + h = {target}): the step is below the clock's resolution or leaves the range of numbers",
                c.time
            ));
        }
        if let Some(stop) = c.stop_time {
            if target > stop + 1e-10 * stop.abs().max(1.0) + 1e-6 * h {
                return error(format!(
                    "the step to t = {target} s passes stopTime = {stop} s"
                ));
            }
        }
        let stop = c.stop_time.map_or(f64::INFINITY, |s| s.max(target));
        let Some(run) = c.running.as_mut() else {
            return error("the FMU is not initialised");
        };
        let before = run.integrator.state.stats;
        let log_events = self.logger.enabled(Category::Events);
        let pending = &mut self.pending_events;
        let res = run.step(&c.inputs, c.time, target, stop, |o| match o {
            Observed::Event(e) if log_events => pending.push((e.t, event_line(&e))),
            Observed::RolledBack(t) => pending.retain(|(te, _)| *te <= t),
            _ => {}
        });
        if res.is_ok() && !self.pending_events.is_empty() {
            let (due, later): (Vec<_>, Vec<_>) = std::mem::take(&mut self.pending_events)
                .into_iter()
                .partition(|(t, _)| *t <= target);
            self.pending_events = later;
            for (_, line) in due {
                self.logger.debug(Category::Events, &line);
            }
        }
        if self.logger.enabled(Category::Solver) {
            let after = run.integrator.state.stats;
            let how = match &res {
                Ok((_, _, r)) if r.retried => "; the look-ahead failed, retaken up to the target",
                Ok((_, _, r)) if r.restarted => "; inputs changed: restarted",
                _ => "",
            };
            self.logger.debug(
                Category::Solver,
                &format!(
                    "doStep {} -> {} s: {} steps, {} rejected, {} events, {} rhs, {} Jacobians{how} (totals {} / {} / {})",
                    c.time,
                    target,
                    after.steps - before.steps,
                    after.rejected - before.rejected,
                    after.events as i64 - before.events as i64,
                    after.rhs - before.rhs,
                    after.jacobians - before.jacobians,
                    after.steps,
                    after.rejected,
                    after.events
                ),
            );
        }
        match res {
            Ok((x, mode, _)) => {
                let from = c.time;
                c.x = x;
                c.mode = mode;
                c.time = target;
                c.last_successful_time = target;
                if log_events {
                    self.log_tracked_changes(from);
                }
                Ok(fmi2Status::OK)
            }
            Err(e) => {
                c.phase = Phase::StepFailed;
                c.last_successful_time = c.time;
                // A physically impossible state cannot be cured by a smaller step.
                c.terminated = matches!(e, SolverError::InvalidState { .. })
                    || matches!(
                        e,
                        SolverError::StepTooSmall {
                            invalid_state: true,
                            ..
                        }
                    );
                Err((
                    fmi2Status::Discard,
                    format!(
                        "step {} -> {target} s not completed: {e}; the FMU stays at t = {} s",
                        c.time, c.time
                    ),
                ))
            }
        }
    }

    /// A status the FMU answers: `value` for the one `kind` it knows, Discard for the rest.
    fn status<T>(
        &self,
        call: &str,
        kind: i32,
        known: (i32, &str),
        value: T,
    ) -> Result<T, (fmi2Status, String)> {
        self.require(call, allowed::STATUS)?;
        if kind == known.0 {
            Ok(value)
        } else {
            Err((
                fmi2Status::Discard,
                format!(
                    "{call}: status kind {kind} is not available; only {} ({})",
                    known.1, known.0
                ),
            ))
        }
    }

    pub fn status_real(&self, kind: i32) -> Result<f64, (fmi2Status, String)> {
        let known = (
            super::types::FMI2_LAST_SUCCESSFUL_TIME,
            "fmi2LastSuccessfulTime",
        );
        self.status(
            "fmi2GetRealStatus",
            kind,
            known,
            self.core.last_successful_time,
        )
    }

    pub fn status_boolean(&self, kind: i32) -> Result<bool, (fmi2Status, String)> {
        let known = (super::types::FMI2_TERMINATED, "fmi2Terminated");
        self.status("fmi2GetBooleanStatus", kind, known, self.core.terminated)
    }

    pub fn status_other(&self, call: &str, kind: i32) -> Outcome {
        self.require(call, allowed::STATUS)?;
        Err((
            fmi2Status::Discard,
            format!("{call}: status kind {kind} is not available (the FMU runs synchronously)"),
        ))
    }
}

//! The valve as a model of the FMI shell: what its variables are bound to, how it starts and
//! steps, and what it logs. The state machine, argument checks and C functions are the shell's.

pub use super::idle::{Cache, IdleWindow};
use crate::fmi::variables::{self, Binding, Variable};
use crate::model::equations::chamber_temperature;
use crate::model::mode::{HybridReport, Mode, HYBRID_ITEMS, LOCATED_ITEMS};
use crate::model::params::{Params, Violation};
use crate::model::state::{
    check_inputs, check_state, q, Inputs, InvalidState, State, INPUTS, ND, NI, NQ,
};
use crate::model::surfaces::{located_indicators, mode_at_event, N_LOCATED, SURFACES};
use crate::model::{evaluate, linear, outputs, Evaluation};
use crate::simulation::valve::{port_flows, Port, NZ};
use crate::simulation::ValveSystem;
use crate::solver::{CoSimulation, Config, Event, Observed, SolverError};
use fmi_shell::error::Seconds;
use fmi_shell::logger::{Category, LogCategory};
use fmi_shell::model::{Info, Log, Restore, StepRequest};
use fmi_shell::state::{Reader, StateError, Writer};
use fmi_shell::Status;
use fmi_shell::{CallError, EventUpdate, Exchange, Experiment, Fail, Model, ModelError};
use std::fmt;

/// The running simulation: the valve with held inputs and its integrator.
pub type Running = CoSimulation<ValveSystem, NQ, N_LOCATED, NZ>;

/// The valve's debug categories (INTERFACE.md); the shell adds the status ones.
pub const LOG_CATEGORIES: [LogCategory; 2] = [
    LogCategory {
        name: c"logEvents",
        description: "each hybrid-state change by name, with its time",
    },
    LogCategory {
        name: c"logSolver",
        description: "solver statistics per fmi2DoStep",
    },
];
pub const EVENTS: Category = Category(0);
pub const SOLVER: Category = Category(1);

/// Default relative tolerance (DefaultExperiment).
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

/// The tolerances the solver works in: tighter than 1e-12 is below what double precision
/// resolves in the pressures (a step would take minutes), looser than 1e-2 leaves the
/// pressures a tenth of their range off.
pub const TOLERANCE_RANGE: (f64, f64) = (1e-12, 1e-2);

/// The valve between calls: parameters, start values and inputs as set, and once
/// initialised the state at the FMU's clock with the running integrator.
#[derive(Clone, Debug)]
pub struct Valve {
    pub params: Params,
    /// start values of the states (masses are recomputed from pressure and temperature)
    pub start: State,
    pub inputs: Inputs,
    /// state and mode at the FMU's clock
    pub x: State,
    /// mass through each [`Port`] from the start to the FMU's clock
    pub ports: [f64; NZ],
    /// `Some(t)`: `x` and `ports` are not written, they are the running solver's at `t` (the
    /// FMU's clock), interpolated from its last step when a value is read. A communication
    /// point inside the solver's last step so costs no interpolation of what nobody reads.
    pub lazy: Option<f64>,
    /// with `lazy`: the mass through the circuit port at that time, which the step that set
    /// it interpolated already (the next step starts from it)
    pub lazy_circuit: f64,
    /// with `lazy` (`None` whenever `lazy` is): where that time lies in the solver's last step
    /// ([`hybrid_solver::integrator::Integrator::quadrature_and_place_at`]), which the
    /// step that set it found already: a get finds the state's components without looking
    pub lazy_at: Option<f64>,
    /// the mean flow through the circuit port over the last communication step
    pub circuit_step: f64,
    /// `sigmaCircuitNext`, fixed at the end of the last step (so that setting the inputs
    /// for the next step does not change what the master has read), and the circuit's air
    /// as it has handed it so far (its value at each point times the step that followed)
    pub circuit_next: f64,
    pub circuit_handed: f64,
    pub mode: Mode,
    pub running: Option<Running>,
    /// initialised for model exchange: the importer integrates `x` and `ports`
    pub exchange: bool,
    /// Where a step may end without the solver, found when the solver last stepped: inside
    /// its last step (from its start up to the end it reached) while `inputs` are what it
    /// holds. Emptied by any value set that differs from the one there (or a parameter or
    /// start value set, or a failed step), so a point inside the last step need compare no
    /// input; an empty window (the solver's own path) is always safe.
    pub idle: IdleWindow,
    /// `realTime`: the solver's bounded stepping ([`hybrid_solver::Config::real_time`])
    pub real_time: bool,
}

/// Why the valve refused or could not do what was asked.
#[derive(Debug)]
pub enum ValveError {
    Parameters(Vec<Violation>),
    InvalidStart(InvalidState),
    NotInitialised,
    Solver(SolverError),
}

impl fmt::Display for ValveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ValveError::Parameters(v) => {
                let msgs: Vec<&str> = v.iter().map(|v| v.message.as_str()).collect();
                write!(
                    f,
                    "{} parameter violation(s): {}",
                    msgs.len(),
                    msgs.join("; ")
                )
            }
            ValveError::InvalidStart(e) => write!(f, "invalid start: {}", e.0),
            ValveError::NotInitialised => f.write_str("the FMU is not initialised"),
            ValveError::Solver(e) => e.fmt(f),
        }
    }
}

impl ModelError for ValveError {
    fn status(&self) -> Status {
        match self {
            ValveError::Solver(_) => Status::Discard,
            _ => Status::Error,
        }
    }

    /// A physically impossible state cannot be cured by a smaller step.
    fn terminal(&self) -> bool {
        matches!(
            self,
            ValveError::Solver(
                SolverError::InvalidState { .. }
                    | SolverError::StepTooSmall {
                        invalid_state: true,
                        ..
                    }
            )
        )
    }
}

/// Equal as the API sees them: a state not yet interpolated ([`Valve::lazy`]) equals the one
/// written.
impl PartialEq for Valve {
    fn eq(&self, o: &Self) -> bool {
        self.params == o.params
            && self.start == o.start
            && self.inputs == o.inputs
            && self.x_now() == o.x_now()
            && self.ports_now() == o.ports_now()
            && self.circuit_step == o.circuit_step
            && self.circuit_next == o.circuit_next
            && self.circuit_handed == o.circuit_handed
            && self.mode == o.mode
            && self.running == o.running
            && self.exchange == o.exchange
    }
}

impl Valve {
    /// The state at the FMU's clock (see [`Valve::lazy`]).
    pub fn x_now(&self) -> State {
        match (self.lazy, &self.running) {
            (Some(t), Some(r)) => r.integrator.state_at(t).0,
            _ => self.x,
        }
    }

    /// Write the state and the ports at the clock into `x` and `ports` (see [`Valve::lazy`]).
    pub fn settle(&mut self) {
        (self.x, self.ports) = (self.x_now(), self.ports_now());
        (self.lazy, self.lazy_at) = (None, None);
    }

    /// The mass through each port at the FMU's clock.
    pub fn ports_now(&self) -> [f64; NZ] {
        match (self.lazy, &self.running) {
            (Some(t), Some(r)) => r.integrator.quadratures_at(t),
            _ => self.ports,
        }
    }

    /// State `k` at the FMU's clock, alone.
    #[inline(always)]
    fn state_component(&self, k: usize) -> Option<f64> {
        match (self.lazy, &self.running) {
            (Some(t), Some(r)) => r.integrator.component_at(t, k),
            _ => self.x.get(k).copied(),
        }
    }

    /// State `q[k]` as the API serves it: at the FMU's clock once initialised (or in model
    /// exchange), the start state (masses from temperatures) before.
    #[inline(always)]
    pub(super) fn state_value(&self, k: usize) -> Option<f64> {
        if self.running.is_some() || self.exchange {
            self.state_component(k)
        } else {
            self.start_component(k)
        }
    }

    /// Start state `k` (masses from temperatures): before initialisation, out of the way.
    #[inline(never)]
    fn start_component(&self, k: usize) -> Option<f64> {
        self.start_state().get(k).copied()
    }

    /// The mass through port `p` at the FMU's clock, alone.
    pub(super) fn port_component(&self, p: Port) -> Option<f64> {
        match (self.lazy, &self.running) {
            (Some(t), Some(r)) => r.integrator.quadrature_at(t, p as usize),
            _ => self.ports.get(p as usize).copied(),
        }
    }

    /// The state values are served from: the start state (masses from temperatures) before
    /// initialisation is done, the state at the communication point afterwards.
    pub(super) fn current(&self) -> (State, Mode) {
        if self.running.is_some() || self.exchange {
            (self.x_now(), self.mode)
        } else {
            let x = self.start_state();
            (x, Mode::of_state(&x, &self.inputs, &self.params))
        }
    }

    /// A step that the solver takes (or that has something to log): [`Model::step`]'s path
    /// off the idle point.
    #[inline(never)]
    fn step_through(
        &mut self,
        req: &StepRequest,
        memo: &mut Memo,
        log: &mut Log<'_>,
    ) -> Result<(), Fail<ValveError>> {
        let log_events = log.enabled(EVENTS);
        let log_solver = log.enabled(SOLVER);
        // The input the kind of circuit port does not use never moves the solver back.
        let inputs = self.inputs.used_by(&self.params);
        // the circuit port's air at the clock, before the solver moves on
        let through_before = self.circuit_at_clock(req.from);
        let Some(run) = self.running.as_mut() else {
            return Err(CallError::Model(ValveError::NotInitialised).into());
        };
        let before = run.integrator.state.stats;
        let res = run.advance_to(&inputs, req.from, req.to, req.stop, |o| match o {
            Observed::Event(e) if log_events => log.at(e.t, EVENTS, event_line(&e)),
            Observed::RolledBack(t) => log.pending.roll_back(t),
            _ => {}
        });
        if res.is_ok() {
            log.send_due(req.to);
        }
        if log_solver {
            let after = run.integrator.state.stats;
            let how = match &res {
                Ok((_, r)) if r.retried => "; the look-ahead failed, retaken up to the target",
                Ok((_, r)) if r.restarted => "; inputs changed: restarted",
                _ => "",
            };
            log.debug(
                SOLVER,
                &format!(
                    "doStep {} -> {} s: {} steps, {} rejected, {} events, {} rhs, {} Jacobians{how} (totals {} / {} / {})",
                    Seconds(req.from),
                    Seconds(req.to),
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
            Ok((mode, _)) => {
                self.idle = IdleWindow::of(self.running.as_ref());
                let (through, at) = self.port_in_solver(req.to);
                self.account(req, mode, through_before, (through, at));
                if log_events {
                    self.log_tracked_changes(memo, req.from, req.to, log);
                }
                Ok(())
            }
            Err(e) => {
                self.idle = IdleWindow::EMPTY;
                // The solver is back where it was or restarted at the clock: the clock's
                // place is looked up again.
                self.lazy_at = self.lazy.and_then(|t| self.port_in_solver(t).1);
                Err(CallError::StepFailed {
                    from: req.from,
                    to: req.to,
                    error: ValveError::Solver(e),
                }
                .into())
            }
        }
    }

    /// [`Model::real`] of the values a point reads less often.
    #[inline(never)]
    fn real_other(&self, b: Binding, cache: &mut Cache<'_>) -> f64 {
        let found = match b {
            Binding::Param(k) => self.params.to_array().get(k).copied(),
            Binding::Input(k) => self.inputs.get(k),
            Binding::State(k) => self.state_read(k, cache),
            Binding::Start(k) => self.start.get(k).copied(),
            Binding::Port(p) => self.port_component(p),
            Binding::CircuitStep if self.exchange => Some(self.evaluated(cache).sigma_s),
            Binding::CircuitStep => Some(self.circuit_step),
            Binding::CircuitNext if self.exchange => Some(self.evaluated(cache).sigma_s),
            Binding::CircuitNext => Some(self.circuit_next),
            Binding::Output(k) => outputs::OUTPUTS.get(k).and_then(|o| match o.chamber {
                Some(c) => self.chamber_read(c, cache),
                None => Some((o.get)(self.evaluated(cache))),
            }),
            Binding::Local(k) => outputs::LOCALS
                .get(k)
                .map(|o| (o.get)(self.evaluated(cache))),
            Binding::Derivative(k) => {
                let e = self.evaluated(cache);
                e.dq.get(k)
                    .copied()
                    .or_else(|| port_flows(e, &self.inputs).get(k - NQ).copied())
            }
            Binding::Counter(_) | Binding::Hybrid(_) | Binding::RealTime => None,
        };
        debug_assert!(found.is_some(), "no Real value for {b:?}");
        // The shell refuses a NaN with an error: a binding that is not in the table fails loudly.
        found.unwrap_or(f64::NAN)
    }

    /// Chamber `c`'s temperature from its mass and pressure (q is m1, p1, m2, p2, m3, p3,
    /// ...): no evaluation of the model.
    #[inline(always)]
    fn chamber_read(&self, c: usize, cache: &mut Cache<'_>) -> Option<f64> {
        let m = self.state_read(2 * c, cache)?;
        let pr = self.state_read(2 * c + 1, cache)?;
        Some(chamber_temperature(&self.params, c, m, pr))
    }

    /// Input `k` holds `value`, to the bit.
    #[inline(always)]
    fn input_holds(&self, k: usize, value: f64) -> bool {
        self.inputs.get(k).map(f64::to_bits) == Some(value.to_bits())
    }

    /// Parameter `k` set: out of the inputs' path, since its table of slots is long.
    #[inline(never)]
    fn set_param(&mut self, k: usize, value: f64) {
        let known = self.params.set(k, value);
        debug_assert!(known, "parameter {k} is not in the table");
        if known {
            self.idle = IdleWindow::EMPTY;
        }
    }

    fn evaluated<'c>(&self, cache: &'c mut Cache<'_>) -> &'c Evaluation<f64> {
        let read = cache.x.filter(|_| self.running.is_some() || self.exchange);
        cache.evaluation.get_or_insert_with(|| {
            let (x, mode) = match read {
                Some(x) => (x, self.mode),
                None => self.current(),
            };
            evaluate(&self.params, &x, &self.inputs.d, self.inputs.u, mode)
        })
    }

    pub fn start_state(&self) -> State {
        let s = &self.start;
        crate::model::state::start_state(
            &self.params,
            [s[q::P1], s[q::P2], s[q::P3]],
            [s[q::XPV], s[q::VPV], s[q::XMV], s[q::VMV], s[q::I]],
        )
    }

    fn counter(&self, c: variables::Counter) -> u64 {
        let s = self
            .running
            .as_ref()
            .map(|r| r.integrator.state.stats)
            .unwrap_or_default();
        c.of(&s)
    }

    /// Log the hybrid states that changed without a located event (flow direction, choking)
    /// since the last communication point `from`: their time is known to that interval.
    fn log_tracked_changes(&self, memo: &mut Memo, from: f64, to: f64, log: &Log<'_>) {
        let now = HybridReport::of(&self.x_now(), &self.inputs, &self.params);
        if let Some(before) = memo.last_report {
            let items = HYBRID_ITEMS.iter().zip(before.0.iter().zip(now.0.iter()));
            for (k, ((item, names), (a, b))) in items.enumerate() {
                if a != b && !LOCATED_ITEMS.contains(&k) {
                    let name = |i: &usize| names.get(*i).copied().unwrap_or("?");
                    log.debug(
                        EVENTS,
                        &format!(
                            "between t = {from:.6} s and {to:.6} s: {item}: {} -> {}",
                            name(a),
                            name(b)
                        ),
                    );
                }
            }
        }
        memo.last_report = Some(now);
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

/// Hybrid states at the last communication point, for logging the tracked changes.
#[derive(Default)]
pub struct Memo {
    last_report: Option<HybridReport>,
    /// model exchange: the time of the last completed integrator step
    last_step: Option<f64>,
}

/// What the solver was asked to do with this experiment: the tolerance and `realTime` are
/// the user's.
pub fn solver_config(exp: &Experiment, real_time: bool) -> Config {
    Config {
        rtol: exp.tolerance,
        real_time,
        ..Config::default()
    }
}

impl Model for Valve {
    type Binding = Binding;
    type Cache<'a> = Cache<'a>;
    type Memo = Memo;
    type Error = ValveError;

    const INFO: Info = fmi_shell::info!(
        "ProtectionValve",
        "Electronically actuated single protection valve of a truck air-brake system: lumped hybrid model with its magnet valve (34 hybrid states), integrated by an internal stiff Rosenbrock solver with located events",
        *b"PVFMUst\0"
    )
    .experiment(0.0, 20.0, 1e-3)
    .tolerance(DEFAULT_TOLERANCE, TOLERANCE_RANGE)
    .log_categories(&LOG_CATEGORIES)
    // 6: the solver's state is its own snapshot (hybrid_solver::snapshot); 7: the
    // contact damping parameters (zetaPVlim, zetaMVlim); 8: realTime, and the solver's
    // snapshot format 2 (its real-time flag)
    .state_version(8);

    fn variables() -> Vec<Variable> {
        variables::table()
    }

    /// The build script's: hashing the table at each instantiation cost more than the rest
    /// of `fmi2Instantiate` (a test checks it is the table's hash).
    fn guid(_: &[Variable]) -> String {
        variables::GUID.to_string()
    }

    fn new() -> Self {
        let params = Params::default();
        let start = variables::start_defaults(&params);
        let inputs = Inputs::default();
        Valve {
            mode: Mode::of_state(&start, &inputs, &params),
            params,
            x: start,
            ports: [0.0; NZ],
            lazy: None,
            lazy_circuit: 0.0,
            lazy_at: None,
            circuit_step: 0.0,
            circuit_next: 0.0,
            circuit_handed: 0.0,
            start,
            inputs,
            running: None,
            exchange: false,
            idle: IdleWindow::EMPTY,
            real_time: false,
        }
    }

    fn initialize(
        &mut self,
        exp: &Experiment,
        memo: &mut Memo,
        log: &mut Log<'_>,
    ) -> Result<(), ValveError> {
        let violations = self.params.validate();
        if !violations.is_empty() {
            return Err(ValveError::Parameters(violations));
        }
        let x0 = self.start_state();
        check_state(&x0, &self.params)
            .and_then(|_| check_inputs(&self.inputs))
            .map_err(ValveError::InvalidStart)?;
        let system = ValveSystem::new(self.params.clone(), self.inputs.used_by(&self.params));
        let mode = system.mode_of(&x0);
        self.x = x0;
        self.ports = [0.0; NZ];
        (self.lazy, self.lazy_at) = (None, None);
        (self.circuit_step, self.circuit_handed) = (0.0, 0.0);
        self.circuit_next = self.port_flow_now();
        self.mode = mode;
        self.exchange = false;
        self.running = Some(Running::new(
            system,
            solver_config(exp, self.real_time),
            exp.start_time,
            x0,
            mode,
        ));
        self.idle = IdleWindow::of(self.running.as_ref());
        let report = HybridReport::of(&x0, &self.inputs, &self.params);
        memo.last_report = Some(report);
        log.debug(
            EVENTS,
            &format!(
                "t = {} s: start in {}; hybrid states: {}",
                exp.start_time,
                mode.describe(),
                report.names().join("; ")
            ),
        );
        Ok(())
    }

    /// A state read from the solver's last step finds the step, and the clock's place in it
    /// as the step to the clock left it.
    #[inline(always)]
    fn cache(&self, reads: usize) -> Cache<'_> {
        Cache {
            at: self.place(),
            alone: reads <= Cache::ALONE,
            ..Cache::default()
        }
    }

    /// A state of a call of few values (a point's `p1` and `p2`) is interpolated straight
    /// from the solver's last step (`Valve::read_point`).
    #[inline(always)]
    fn read_reals<'b>(
        &self,
        bindings: impl Iterator<Item = Option<&'b Binding>>,
        out: &mut [f64],
    ) -> bool {
        self.read_point(bindings, out)
    }

    // Inlined into the shell's loop over the values of a get, for the values a point reads
    // most (a call less per value); the others are one call away.
    #[inline(always)]
    fn real(&self, b: Binding, cache: &mut Self::Cache<'_>) -> f64 {
        let found = match b {
            Binding::State(k) => self.state_read(k, cache),
            Binding::Input(k) => self.inputs.get(k),
            Binding::Output(k) => match outputs::OUTPUTS.get(k).and_then(|o| o.chamber) {
                Some(c) => self.chamber_read(c, cache),
                None => return self.real_other(b, cache),
            },
            _ => return self.real_other(b, cache),
        };
        debug_assert!(found.is_some(), "no Real value for {b:?}");
        found.unwrap_or(f64::NAN)
    }

    fn integer(&self, b: Binding, _cache: &mut Self::Cache<'_>) -> i32 {
        match b {
            Binding::Counter(c) => self.counter(c).min(i32::MAX as u64) as i32,
            Binding::Hybrid(k) => {
                let (x, _) = self.current();
                let r = HybridReport::of(&x, &self.inputs, &self.params);
                let s = r.0.get(k).map(|s| *s as i32);
                debug_assert!(s.is_some(), "hybrid item {k}");
                s.unwrap_or(-1)
            }
            // a structural selector (the circuit port): a whole number the shell checked
            Binding::Param(k) => self.params.to_array().get(k).map_or(-1, |x| *x as i32),
            _ => {
                debug_assert!(false, "no Integer value for {b:?}");
                -1
            }
        }
    }

    fn boolean(&self, b: Binding, _cache: &mut Self::Cache<'_>) -> bool {
        debug_assert!(matches!(b, Binding::RealTime), "no Boolean value for {b:?}");
        self.real_time
    }

    fn set_boolean(&mut self, b: Binding, value: bool) {
        debug_assert!(
            matches!(b, Binding::RealTime),
            "{b:?} is no Boolean parameter"
        );
        if matches!(b, Binding::RealTime) {
            self.real_time = value;
            self.idle = IdleWindow::EMPTY;
        }
    }

    fn set_integer(&mut self, b: Binding, value: i32) {
        debug_assert!(
            matches!(b, Binding::Param(_)),
            "{b:?} is no Integer parameter"
        );
        if let Binding::Param(k) = b {
            self.set_param(k, f64::from(value));
        }
    }

    #[inline]
    fn admit(&self, b: Binding, value: f64) -> Result<f64, String> {
        match b {
            // held unchanged: admitted when it was set (an input's domain is fixed)
            Binding::Input(k) if self.inputs.get(k) == Some(value) => Ok(value),
            Binding::Input(k) => match INPUTS.get(k) {
                Some(spec) => spec.admit(value).map_err(|why| {
                    format!(
                        "{}; {} keeps {:e} {}",
                        why,
                        spec.name,
                        self.inputs.get(k).unwrap_or(f64::NAN),
                        spec.unit
                    )
                }),
                None => Err(format!("input {k} is not in the table")),
            },
            _ => Ok(value),
        }
    }

    /// An input set to the value it holds, to the bit, needs neither the domain's check nor a
    /// write.
    #[inline(always)]
    fn holds(&self, b: Binding, value: f64) -> bool {
        matches!(b, Binding::Input(k) if self.input_holds(k, value))
    }

    #[inline(always)]
    fn assign(&mut self, b: Binding, value: f64) -> Result<(), String> {
        if Model::holds(self, b, value) {
            return Ok(());
        }
        let x = self.admit(b, value)?;
        self.set_real(b, x);
        Ok(())
    }

    #[inline]
    fn set_real(&mut self, b: Binding, value: f64) {
        let slot = match b {
            Binding::Input(k) => {
                if !self.input_holds(k, value) {
                    self.idle = IdleWindow::EMPTY;
                    self.inputs.set(k, value);
                }
                return;
            }
            Binding::Param(k) => {
                self.set_param(k, value);
                return;
            }
            Binding::State(k) | Binding::Start(k) => self.start.get_mut(k),
            _ => None,
        };
        debug_assert!(slot.is_some(), "{b:?} is not settable");
        if let Some(slot) = slot {
            *slot = value;
            self.idle = IdleWindow::EMPTY;
        }
    }

    /// Inside the solver's last step with the inputs held (`Valve::idle_to`).
    #[inline(always)]
    fn idle_step(&mut self, req: &StepRequest) -> bool {
        self.idle_to(req)
    }

    #[inline(always)]
    fn step(
        &mut self,
        req: &StepRequest,
        memo: &mut Memo,
        log: &mut Log<'_>,
    ) -> Result<(), Fail<ValveError>> {
        if log.quiet() && self.idle_step(req) {
            // nothing was logged: the shell sends what is due at the target
            return Ok(());
        }
        self.step_through(req, memo, log)
    }

    fn write_state(&self, w: &mut Writer) {
        super::valve_state::write(self, w);
    }

    const MODEL_EXCHANGE: Option<Exchange> = Some(Exchange {
        states: NQ + NZ,
        indicators: N_LOCATED,
    });

    fn initialize_exchange(
        &mut self,
        exp: &Experiment,
        memo: &mut Memo,
        log: &mut Log<'_>,
    ) -> Result<(), ValveError> {
        self.initialize(exp, memo, log)?;
        // The importer integrates: no solver of the FMU's own.
        (self.running, self.exchange) = (None, true);
        Ok(())
    }

    fn exchange_states(&self, out: &mut [f64]) {
        for (o, v) in out.iter_mut().zip(self.x.iter().chain(self.ports.iter())) {
            *o = *v;
        }
    }

    fn exchange_set_states(&mut self, x: &[f64]) {
        (self.lazy, self.lazy_at) = (None, None);
        let (q, z) = x.split_at(NQ.min(x.len()));
        for (slot, v) in self.x.iter_mut().zip(q) {
            *slot = *v;
        }
        for (slot, v) in self.ports.iter_mut().zip(z) {
            *slot = *v;
        }
    }

    fn exchange_derivatives(&self, out: &mut [f64]) -> Result<(), String> {
        check_state(&self.x, &self.params).map_err(|e| e.0)?;
        let e = evaluate(
            &self.params,
            &self.x,
            &self.inputs.d,
            self.inputs.u,
            self.mode,
        );
        let flows = port_flows(&e, &self.inputs);
        for (o, v) in out.iter_mut().zip(e.dq.iter().chain(flows.iter())) {
            *o = *v;
        }
        Ok(())
    }

    /// One per located switching surface (`x - x_k` of a stroke): where the right-hand side
    /// changes its formula. The tracked items (flow direction, choking) are smooth enough to
    /// be evaluated from the state and need no event.
    fn exchange_indicators(&self, out: &mut [f64]) -> Result<(), String> {
        for (o, v) in out
            .iter_mut()
            .zip(located_indicators(&self.x, &self.params))
        {
            *o = v;
        }
        Ok(())
    }

    /// The solver's own scales: chamber air at 1 bar, 1 bar, strokes to the limiter contacts,
    /// 1 A; 1 g for the masses through the ports.
    fn exchange_nominals(&self, out: &mut [f64]) {
        let sys = ValveSystem::new(self.params.clone(), self.inputs.used_by(&self.params));
        let ports = [1e-3; NZ];
        for (o, v) in out.iter_mut().zip(sys.scales().iter().chain(ports.iter())) {
            *o = *v;
        }
    }

    fn exchange_event(&mut self, t: f64, memo: &mut Memo, log: &mut Log<'_>) -> EventUpdate {
        let mode = mode_at_event(&self.x, self.mode, &self.params);
        if mode != self.mode {
            log.debug(
                EVENTS,
                &format!(
                    "t = {t:.9} s: event: {} -> {}",
                    self.mode.describe(),
                    mode.describe()
                ),
            );
            self.mode = mode;
        }
        self.log_tracked_changes(memo, t, t, log);
        EventUpdate::default()
    }

    /// The tracked hybrid items are logged as they change; a located surface the state has
    /// passed without the importer's root finder noticing asks for an event.
    fn exchange_completed_step(&mut self, t: f64, memo: &mut Memo, log: &mut Log<'_>) -> bool {
        if log.enabled(EVENTS) {
            let from = memo.last_step.unwrap_or(t);
            self.log_tracked_changes(memo, from, t, log);
        }
        memo.last_step = Some(t);
        mode_at_event(&self.x, self.mode, &self.params) != self.mode
    }

    const OUTPUT_DERIVATIVES: bool = true;

    /// With the inputs held, as over the next step: a state's is its right-hand side, a
    /// port mass's its flow, an algebraic output's its gradient along the right-hand side (one
    /// dual-number evaluation); the circuit port's step outputs hold over the step (0).
    fn output_derivative(&self, b: Binding, cache: &mut Self::Cache<'_>) -> Option<f64> {
        let e = self.evaluated(cache);
        match b {
            Binding::State(k) => e.dq.get(k).copied(),
            Binding::Port(p) => port_flows(e, &self.inputs).get(p as usize).copied(),
            Binding::CircuitStep | Binding::CircuitNext => Some(0.0),
            Binding::Output(k) => {
                let (x, mode) = self.current();
                let dq = e.dq;
                let held = [0.0; NI];
                let along = linear::directional(&self.params, &x, &self.inputs, mode, &dq, &held);
                outputs::OUTPUTS.get(k).map(|o| (o.get)(&along))
            }
            _ => None,
        }
    }

    const EVENT_MODE: bool = true;

    /// The step ends at its first located event. A probe (the same step on a copy of the
    /// solver) finds the events inside the step; the solver may also have located one already,
    /// in the look-ahead past the last communication point, where its last step then ends.
    /// The step is then taken to the first of them: with the same `stop`, it takes the probe's
    /// steps, so it ends on the event, and the results are those of a run without Event Mode.
    /// An event within the clock's slack of `from` is the one just handled, not a new one.
    fn step_until_event(
        &mut self,
        req: &StepRequest,
        memo: &mut Memo,
        log: &mut Log<'_>,
    ) -> Result<Option<f64>, Fail<ValveError>> {
        let inputs = self.inputs.used_by(&self.params);
        let Some(run) = self.running.as_ref() else {
            return Err(CallError::Model(ValveError::NotInitialised).into());
        };
        let after = req.from + fmi_shell::clock_slack(req.from);
        let before = req.to - fmi_shell::clock_slack(req.to);
        let inside = |t: f64| t > after && t < before;
        let ahead = run.integrator.state.last_event_t;
        let mut first = (inside(ahead) && ahead <= run.integrator.state.t).then_some(ahead);
        if first.is_none() {
            let mut probe = run.clone();
            let probed = probe.advance_to(&inputs, req.from, req.to, req.stop, |o| match o {
                Observed::Event(e) if inside(e.t) && first.is_none_or(|f| e.t < f) => {
                    first = Some(e.t);
                }
                Observed::RolledBack(t) if first.is_some_and(|f| f > t) => first = None,
                _ => {}
            });
            // A probe that failed: the step as without Event Mode reports the failure.
            if probed.is_err() {
                first = None;
            }
        }
        match first {
            Some(te) => {
                self.step(&StepRequest { to: te, ..*req }, memo, log)?;
                Ok(Some(te))
            }
            None => self.step(req, memo, log).map(|()| None),
        }
    }

    const DIRECTIONAL_DERIVATIVES: bool = true;

    /// Exact, by one dual-number evaluation along the seed at the current state, inputs and
    /// located mode (the mode the solver holds at the communication point).
    fn directional_derivative(
        &self,
        unknowns: &[Binding],
        knowns: &[Binding],
        seed: &[f64],
        out: &mut [f64],
    ) {
        let (x, mode) = self.current();
        let (mut dx, mut du, mut dz) = ([0.0; NQ], [0.0; NI], [0.0; NZ]);
        for (b, s) in knowns.iter().zip(seed) {
            let slot = match *b {
                Binding::State(k) => dx.get_mut(k),
                Binding::Input(k) => du.get_mut(k),
                Binding::Port(p) => dz.get_mut(p as usize),
                _ => None,
            };
            debug_assert!(slot.is_some(), "{b:?} is not a known");
            if let Some(slot) = slot {
                *slot += s;
            }
        }
        let e = linear::directional(&self.params, &x, &self.inputs, mode, &dx, &du);
        for (b, o) in unknowns.iter().zip(out.iter_mut()) {
            // The ports' flows along the seed: the inputs' seeds and the derivatives of the
            // vents.
            let seeded = Inputs {
                d: [du[0], du[1], du[2], du[3], du[4], du[5], du[6]],
                u: du[ND],
            };
            let value = match *b {
                Binding::State(k) => dx.get(k).copied(),
                Binding::Port(p) => dz.get(p as usize).copied(),
                // the past step's mean: no known of the present point moves it
                Binding::CircuitStep => Some(0.0),
                // fixed at the end of the last step
                Binding::CircuitNext => Some(0.0),
                Binding::Derivative(k) => {
                    e.dq.get(k)
                        .copied()
                        .or_else(|| port_flows(&e, &seeded).get(k - NQ).copied())
                }
                Binding::Output(k) => outputs::OUTPUTS.get(k).map(|o| (o.get)(&e)),
                _ => None,
            };
            debug_assert!(value.is_some(), "{b:?} is not an unknown");
            *o = value.unwrap_or(f64::NAN);
        }
    }

    fn read_state(r: &mut Reader<'_>, at: &Restore) -> Result<Self, StateError> {
        super::valve_state::read(r, at)
    }
}

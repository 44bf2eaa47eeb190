//! What a model provides to be served as an FMU by the shell.

use crate::error::{Fail, ModelError};
use crate::logger::{Category, LogCategory, Logger};
use crate::state::{Reader, StateError, Writer};
use crate::variable::Variable;
use std::fmt::Debug;

/// Facts about an FMU that are not variables.
#[derive(Clone, Copy, Debug)]
pub struct Info {
    /// `modelIdentifier`: the binary's name and the model's name
    pub identifier: &'static str,
    pub description: &'static str,
    /// the model crate's own Cargo metadata, for the model description: written as
    /// `env!("CARGO_PKG_AUTHORS")` (`_VERSION`, `_LICENSE`) in the model's crate
    pub author: &'static str,
    pub version: &'static str,
    pub license: &'static str,
    /// the model's own debug log categories; the status categories follow
    pub log_categories: &'static [LogCategory],
    pub default_experiment: DefaultExperiment,
    /// the relative tolerances the model's solver works in; others are clamped with a warning
    pub tolerance_range: (f64, f64),
    /// magic and format version of serialised FMU states
    pub state_magic: [u8; 8],
    pub state_version: u32,
}

impl Info {
    /// A model's facts with the shell's defaults: no log categories of its own, the default
    /// experiment 0 to 1 s at steps of 0.01 s and tolerance 1e-6, tolerances from 1e-12 to
    /// 1e-2, and FMU states of version 1 under `state_magic`. The crate's metadata comes from
    /// [`info!`](crate::info), which reads the calling crate's.
    pub const fn new(
        identifier: &'static str,
        description: &'static str,
        [author, version, license]: [&'static str; 3],
        state_magic: [u8; 8],
    ) -> Self {
        Info {
            identifier,
            description,
            author,
            version,
            license,
            log_categories: &[],
            default_experiment: DefaultExperiment {
                start: 0.0,
                stop: 1.0,
                tolerance: 1e-6,
                step: 1e-2,
            },
            tolerance_range: (1e-12, 1e-2),
            state_magic,
            state_version: 1,
        }
    }

    /// The default experiment: from `start` to `stop` at steps of `step`.
    pub const fn experiment(mut self, start: f64, stop: f64, step: f64) -> Self {
        self.default_experiment.start = start;
        self.default_experiment.stop = stop;
        self.default_experiment.step = step;
        self
    }

    /// The default tolerance and the range the model's solver works in.
    pub const fn tolerance(mut self, default: f64, range: (f64, f64)) -> Self {
        self.default_experiment.tolerance = default;
        self.tolerance_range = range;
        self
    }

    /// The model's own debug log categories.
    pub const fn log_categories(mut self, categories: &'static [LogCategory]) -> Self {
        self.log_categories = categories;
        self
    }

    /// The format version of its FMU states: raised whenever what they hold changes, so
    /// that a state of another version is refused by name.
    pub const fn state_version(mut self, version: u32) -> Self {
        self.state_version = version;
        self
    }
}

/// [`Info::new`] with the calling crate's author, version and license from its Cargo
/// metadata: `fmi_shell::info!("Lag", "A first-order lag", *b"LAGFMUs\0")`.
#[macro_export]
macro_rules! info {
    ($identifier:expr, $description:expr, $magic:expr) => {
        $crate::Info::new(
            $identifier,
            $description,
            [
                env!("CARGO_PKG_AUTHORS"),
                env!("CARGO_PKG_VERSION"),
                env!("CARGO_PKG_LICENSE"),
            ],
            $magic,
        )
    };
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DefaultExperiment {
    pub start: f64,
    pub stop: f64,
    pub tolerance: f64,
    pub step: f64,
}

/// What `fmi2SetupExperiment` fixed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    pub tolerance: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// the stop time with the round-off an importer's clock may carry
    /// ([`Experiment::stop_reach`]), found once rather than at every step
    stop_reach: f64,
}

impl Experiment {
    pub fn new(tolerance: f64, start_time: f64, stop_time: Option<f64>) -> Self {
        Experiment {
            tolerance,
            start_time,
            stop_time,
            stop_reach: stop_time.map_or(f64::INFINITY, |stop| stop + 1e-10 * stop.abs().max(1.0)),
        }
    }

    /// How far past the stop time a step may end besides a millionth of the step itself
    /// (infinite without a stop time): 1e-10 of it, at least 1e-10 s.
    #[inline(always)]
    pub fn stop_reach(&self) -> f64 {
        self.stop_reach
    }
}

/// The shell's part of an FMU state being read back, for the model's checks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Restore {
    pub phase: crate::call::Phase,
    pub experiment: Experiment,
    /// the FMU's clock
    pub time: f64,
}

impl Restore {
    /// Whether the state is of an initialised instance (past `fmi2ExitInitializationMode`).
    pub fn initialised(&self) -> bool {
        !matches!(
            self.phase,
            crate::call::Phase::Instantiated | crate::call::Phase::InitializationMode
        )
    }

    /// Whether the model's contents must be as a running instance's: initialised and not in
    /// the error state (whose values are for reading only).
    pub fn running(&self) -> bool {
        self.initialised() && self.phase != crate::call::Phase::Error
    }

    /// A running state's parameters checked as its initialisation checked them: a state
    /// whose parameters the model finds broken (`broken`, its list of violations) is one the
    /// API could not have made, and the first violation says why it is refused.
    pub fn parameters(&self, broken: Vec<String>) -> Result<(), StateError> {
        match broken.into_iter().next() {
            Some(why) if self.running() => Err(StateError::Contents(why)),
            _ => Ok(()),
        }
    }
}

/// How far a time may lie from an instant and still be that instant: 1e-9 of its size (at
/// least 1 s). Importers' clocks carry round-off: a `t += h` master drifts by about `n*eps*t`,
/// and libcosim, counting nanoseconds, hands over 5 s as 4.999999999999 s.
#[inline]
pub fn clock_slack(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

/// How many sample instants `t0 + k*period` (k >= 0) of a sampled controller lie before `t`
/// (`strictly`) or at or before it, within the clock's round-off ([`clock_slack`]): counted
/// from `t0`, so that the instants do not drift as steps add up.
pub fn sample_instants(t0: f64, period: f64, t: f64, strictly: bool) -> u64 {
    let slack = clock_slack(t);
    let edge = if strictly { t - slack } else { t + slack };
    let n = ((edge - t0) / period).floor() + 1.0;
    if n.is_finite() && n > 0.0 {
        n as u64
    } else {
        0
    }
}

/// [`Model::read_reals`] the plain way: each value by [`Model::real`], with one cache for
/// the values `out` holds.
#[inline(never)]
pub fn read_with_cache<'b, M: Model>(
    model: &M,
    bindings: impl Iterator<Item = Option<&'b M::Binding>>,
    out: &mut [f64],
) -> bool {
    let mut cache = model.cache(out.len());
    for (b, slot) in bindings.zip(out.iter_mut()) {
        let Some(b) = b else {
            return false;
        };
        let v = model.real(*b, &mut cache);
        if !v.is_finite() {
            return false;
        }
        *slot = v;
    }
    true
}

/// One communication step asked of the model: from `from` to `to` with the inputs held; the
/// model may integrate up to `stop` (the stop time, or `to`) to look ahead.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepRequest {
    pub from: f64,
    pub to: f64,
    pub stop: f64,
}

/// Model exchange: how many continuous states and event indicators the model has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Exchange {
    pub states: usize,
    pub indicators: usize,
}

/// What `fmi2NewDiscreteStates` reports of an event.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventUpdate {
    /// the continuous states were re-initialised: the importer reads them again
    pub states_changed: bool,
    pub nominals_changed: bool,
    pub terminate: bool,
    pub next_event_time: Option<f64>,
}

/// Log lines of events inside steps: a line is sent when the FMU's clock reaches its time,
/// and dropped if the model rolls back before it (then the event never happened).
#[derive(Debug, Default)]
pub struct Pending(Vec<(f64, Category, String)>);

impl Pending {
    /// No line is held for a later time.
    #[inline(always)]
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
    #[inline]
    pub fn roll_back(&mut self, t: f64) {
        self.0.retain(|(te, _, _)| *te <= t);
    }
    pub fn clear(&mut self) {
        self.0.clear();
    }
    /// The lines due at `t`, in order; the later ones stay.
    #[inline]
    fn take_due(&mut self, t: f64) -> Vec<(Category, String)> {
        if self.0.is_empty() {
            return Vec::new();
        }
        let (due, later): (Vec<_>, Vec<_>) = std::mem::take(&mut self.0)
            .into_iter()
            .partition(|(te, _, _)| *te <= t);
        self.0 = later;
        due.into_iter().map(|(_, c, l)| (c, l)).collect()
    }
}

/// Where a model logs during a call.
pub struct Log<'a> {
    pub logger: &'a Logger,
    pub pending: &'a mut Pending,
}

impl Log<'_> {
    #[inline]
    pub fn enabled(&self, c: Category) -> bool {
        self.logger.enabled(c)
    }
    /// None of the model's debug categories is on.
    #[inline]
    pub fn quiet(&self) -> bool {
        self.logger.quiet()
    }
    #[inline]
    pub fn debug(&self, c: Category, msg: &str) {
        self.logger.debug(c, msg);
    }
    /// A line about time `t`, held back until the FMU's clock reaches it.
    #[inline]
    pub fn at(&mut self, t: f64, c: Category, line: String) {
        if self.logger.enabled(c) {
            self.pending.0.push((t, c, line));
        }
    }
    /// Send the held lines due at `t`: the step to `t` stands.
    #[inline(always)]
    pub fn send_due(&mut self, t: f64) {
        // Nearly always nothing is held: no call, no iterator.
        if !self.pending.0.is_empty() {
            self.send_held(t);
        }
    }

    #[cold]
    #[inline(never)]
    fn send_held(&mut self, t: f64) {
        for (c, line) in self.pending.take_due(t) {
            self.logger.debug(c, &line);
        }
    }
}

/// A model the shell serves: its variables and its behaviour between the calls. The shell
/// checks states, arguments, references and settability; the model answers for its values.
pub trait Model: Clone + Debug + PartialEq + Send + Sized + 'static {
    /// where a value lives in the model: the `binding` of its variable
    type Binding: Copy + Debug + PartialEq + Send + Sync + 'static;
    /// values derived from the state, computed at most once per get call (borrowing what it
    /// reads them from)
    type Cache<'a>: Default
    where
        Self: 'a;
    /// what only logging needs between calls: not part of an FMU state
    type Memo: Default + Send;
    type Error: ModelError;

    const INFO: Info;

    fn variables() -> Vec<Variable<Self::Binding>>;

    /// The cache one get call of `reads` values starts from: what every read of the call
    /// would look up alike may be looked up here, once.
    #[inline(always)]
    fn cache(&self, reads: usize) -> Self::Cache<'_> {
        let _ = reads;
        Self::Cache::default()
    }

    /// The GUID (FMI 3.0: the instantiation token) of `vars`, the table [`Model::variables`]
    /// gave: by default its hash ([`variable::guid`](crate::variable::guid)), computed at
    /// each instantiation; a model that knows it at build time answers with that.
    fn guid(vars: &[Variable<Self::Binding>]) -> String {
        crate::variable::guid(vars)
    }

    /// The model as after `fmi2Instantiate`: default parameters and start values.
    fn new() -> Self;

    /// `fmi2ExitInitializationMode`: check everything set so far and get ready to step.
    fn initialize(
        &mut self,
        exp: &Experiment,
        memo: &mut Self::Memo,
        log: &mut Log<'_>,
    ) -> Result<(), Self::Error>;

    /// The Reals at `bindings` (as many as `out` holds) into `out`, as [`Model::real`] gives
    /// them with one cache for the call ([`read_with_cache`]): `false` (a binding `None`, a
    /// value NaN or infinite) leaves the call to the whole way, which reads them again and
    /// says what is wrong. A model may find the values a point reads most without a cache.
    #[inline(always)]
    fn read_reals<'b>(
        &self,
        bindings: impl Iterator<Item = Option<&'b Self::Binding>>,
        out: &mut [f64],
    ) -> bool {
        read_with_cache(self, bindings, out)
    }

    /// The value of a Real; `NaN` or an infinity is refused by the shell with an error.
    fn real(&self, b: Self::Binding, cache: &mut Self::Cache<'_>) -> f64;

    /// The value of an Integer or an Enumeration (a model without such variables is never
    /// asked).
    fn integer(&self, b: Self::Binding, cache: &mut Self::Cache<'_>) -> i32 {
        let _ = cache;
        debug_assert!(false, "{b:?} is not an Integer");
        0
    }

    /// Write an Integer's or an Enumeration's value: one the shell found settable now and
    /// inside the variable's declared domain (`min`/`max`, the enumeration's items). A model
    /// without settable ones is never asked.
    fn set_integer(&mut self, b: Self::Binding, value: i32) {
        let _ = value;
        debug_assert!(false, "{b:?} is no settable Integer");
    }

    /// The value of a Boolean (a model without Boolean variables is never asked).
    fn boolean(&self, b: Self::Binding, cache: &mut Self::Cache<'_>) -> bool {
        let _ = cache;
        debug_assert!(false, "{b:?} is not a Boolean");
        false
    }

    /// Write a Boolean's value, one the shell found settable now.
    fn set_boolean(&mut self, b: Self::Binding, value: bool) {
        let _ = value;
        debug_assert!(false, "{b:?} is no settable Boolean");
    }

    /// The value to take for `value` if the variable may take it (an input's domain), else the
    /// reason; called for each value of an `fmi2SetReal` whose references, phases and
    /// finiteness all passed, before that value is written. By default every finite value is
    /// taken as it is.
    fn admit(&self, b: Self::Binding, value: f64) -> Result<f64, String> {
        let _ = b;
        Ok(value)
    }

    /// Write a value `admit` let through.
    fn set_real(&mut self, b: Self::Binding, value: f64);

    /// The variable at `b` holds `value` already, to the bit: setting it would change nothing,
    /// so an `fmi2SetReal` of such values only checks them. A value held is one the model
    /// admitted, never NaN or an infinity: the quick set checks no finiteness of its own. By
    /// default nothing is taken as held.
    #[inline(always)]
    fn holds(&self, b: Self::Binding, value: f64) -> bool {
        let _ = (b, value);
        false
    }

    /// [`Model::admit`], then [`Model::set_real`] of what it let through: one value of an
    /// `fmi2SetReal` whose references, phases and finiteness are checked. A model may answer
    /// both at once (an input set to the value it holds needs neither).
    #[inline]
    fn assign(&mut self, b: Self::Binding, value: f64) -> Result<(), String> {
        let x = self.admit(b, value)?;
        self.set_real(b, x);
        Ok(())
    }

    /// The step to `req.to` if it needs no solver step and nothing is to be logged (the caller
    /// knows no log category is on): `false`, having changed nothing, sends it to
    /// [`Model::step`]. By default every step is [`Model::step`]'s.
    #[inline(always)]
    fn idle_step(&mut self, req: &StepRequest) -> bool {
        let _ = req;
        false
    }

    /// Integrate one communication step.
    fn step(
        &mut self,
        req: &StepRequest,
        memo: &mut Self::Memo,
        log: &mut Log<'_>,
    ) -> Result<(), Fail<Self::Error>>;

    /// Append the model's part of a serialised FMU state.
    fn write_state(&self, w: &mut Writer);

    /// Read what `write_state` wrote, for an instance with the shell's fields `at`. The
    /// contents must be checked as strictly as the API checks them: a state the API could not
    /// have made is refused with the reason.
    fn read_state(r: &mut Reader<'_>, at: &Restore) -> Result<Self, StateError>;

    /// Model exchange: the sizes, or `None` for a co-simulation-only model (whose model
    /// exchange functions the shell then refuses). With it, every `exchange_*` method below
    /// must be given.
    const MODEL_EXCHANGE: Option<Exchange> = None;

    /// `fmi2ExitInitializationMode` of a model-exchange instance: as [`Model::initialize`],
    /// for a state the importer integrates.
    fn initialize_exchange(
        &mut self,
        exp: &Experiment,
        memo: &mut Self::Memo,
        log: &mut Log<'_>,
    ) -> Result<(), Self::Error> {
        self.initialize(exp, memo, log)
    }

    /// The continuous states, in `ModelStructure/Derivatives` order.
    fn exchange_states(&self, out: &mut [f64]) {
        out.fill(f64::NAN);
    }

    /// Take finite continuous states from the importer's integrator.
    fn exchange_set_states(&mut self, x: &[f64]) {
        let _ = x;
    }

    /// `fmi2SetTime`.
    fn exchange_set_time(&mut self, t: f64) {
        let _ = t;
    }

    /// The state derivatives at the current point and hybrid mode, or why the model cannot
    /// give them there (a state no physical valve has: the importer's integrator should step
    /// back).
    fn exchange_derivatives(&self, out: &mut [f64]) -> Result<(), String> {
        out.fill(f64::NAN);
        Err("no model exchange".into())
    }

    /// The event indicators at the current point: their sign changes where the hybrid mode
    /// changes.
    fn exchange_indicators(&self, out: &mut [f64]) -> Result<(), String> {
        out.fill(f64::NAN);
        Err("no model exchange".into())
    }

    fn exchange_nominals(&self, out: &mut [f64]) {
        out.fill(1.0);
    }

    /// `fmi2NewDiscreteStates`: update the hybrid mode at an event at time `t`.
    fn exchange_event(&mut self, t: f64, memo: &mut Self::Memo, log: &mut Log<'_>) -> EventUpdate {
        let _ = (t, memo, log);
        EventUpdate::default()
    }

    /// `fmi2CompletedIntegratorStep` at time `t`: whether an event must be handled now.
    fn exchange_completed_step(
        &mut self,
        t: f64,
        memo: &mut Self::Memo,
        log: &mut Log<'_>,
    ) -> bool {
        let _ = (t, memo, log);
        false
    }

    /// FMI 3.0 co-simulation with Event Mode (`hasEventMode`, `mightReturnEarlyFromDoStep`):
    /// whether [`Model::step_until_event`] ends a step at its first located event.
    const EVENT_MODE: bool = false;

    /// [`Model::step`], ending at the first event located after `req.from` and before
    /// `req.to` instead: `Some` of its time, where the model then stands, or `None` when the
    /// step reached `req.to`. Called only when [`Model::EVENT_MODE`] is true and the importer
    /// uses Event Mode and allows early returns.
    fn step_until_event(
        &mut self,
        req: &StepRequest,
        memo: &mut Self::Memo,
        log: &mut Log<'_>,
    ) -> Result<Option<f64>, Fail<Self::Error>> {
        self.step(req, memo, log).map(|()| None)
    }

    /// `providesDirectionalDerivative`: whether [`Model::directional_derivative`] is given.
    const DIRECTIONAL_DERIVATIVES: bool = false;

    /// `maxOutputDerivativeOrder="1"`: whether [`Model::output_derivative`] is given.
    const OUTPUT_DERIVATIVES: bool = false;

    /// The first time derivative of the Real output `b` at the FMU's clock, with the inputs
    /// held (co-simulation: after a step, at its end). Called only when
    /// [`Model::OUTPUT_DERIVATIVES`] is true; `None` for a binding that is no output.
    fn output_derivative(&self, b: Self::Binding, cache: &mut Self::Cache<'_>) -> Option<f64> {
        let _ = (b, cache);
        None
    }

    /// `fmi2GetDirectionalDerivative` at the current point: `out[i] = sum_j d unknowns[i] /
    /// d knowns[j] * seed[j]`, exact. The shell has checked that every unknown is an output or
    /// a state derivative and every known an input or a continuous state, and that the seed
    /// is finite. Called only when [`Model::DIRECTIONAL_DERIVATIVES`] is true.
    fn directional_derivative(
        &self,
        unknowns: &[Self::Binding],
        knowns: &[Self::Binding],
        seed: &[f64],
        out: &mut [f64],
    ) {
        let _ = (unknowns, knowns, seed);
        out.fill(f64::NAN);
    }
}

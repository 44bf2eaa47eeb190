//! The integration driver: step-size control, located events, communication points.

use super::events::illinois;
use super::rodas::{self, StepFailure};
use super::System;
use nalgebra::{SMatrix, SVector};

/// The Rosenbrock tableau the integrator uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    Rodas4,
    Rodas5P,
}

impl Method {
    pub fn tableau(self) -> &'static rodas::Tableau {
        match self {
            Method::Rodas4 => &rodas::RODAS4,
            Method::Rodas5P => &rodas::RODAS5P,
        }
    }
    /// In the order of their codes.
    pub const ALL: [Method; 2] = [Method::Rodas4, Method::Rodas5P];
    pub fn code(self) -> u8 {
        self as u8
    }
}

/// How an accepted step chooses the next step size.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepControl {
    /// Gustafsson's predictive controller as in Hairer's RODAS
    Predictive,
    /// Soederlind's H211b digital filter (b = 4): it damps the step-size oscillations the
    /// predictive controller shows while a contact rings
    H211b,
}

impl StepControl {
    /// In the order of their codes.
    pub const ALL: [StepControl; 2] = [StepControl::Predictive, StepControl::H211b];
    pub fn code(self) -> u8 {
        self as u8
    }
}

/// Hybrid modes whose last step size the integrator remembers.
pub const MODE_MEMORY: usize = 16;

/// Solver settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Config {
    /// the Rosenbrock method
    pub method: Method,
    /// relative tolerance (the FMI tolerance)
    pub rtol: f64,
    /// largest step
    pub h_max: f64,
    /// step size below which a step is given up, relative to `max(1, |t|)`
    pub h_min_rel: f64,
    /// step attempts one call of [`Integrator::advance`] may take: a few tenths of a second of
    /// work, so that no call blocks its host for long (a master that needs more in one
    /// communication step gets Discard and can take shorter ones)
    pub max_steps_per_call: u64,
    /// consecutive events closer than `chatter_dt` to each other that count as chattering
    pub max_chatter_events: u32,
    /// events closer than this (relative to `max(1, |t|)`) count towards chattering
    pub chatter_dt_rel: f64,
    pub step_control: StepControl,
    /// after an event, start with the step size last accepted in the new mode (a body landing
    /// on its limiter needs the small step it needed there before, not the free-flight one)
    pub mode_memory: bool,
    /// bounded work per call, for real-time hosts: [`Integrator::advance`] takes fixed steps
    /// of at most [`REAL_TIME_STEP`] with no error test, stops on located events only while
    /// its [`real_time_budget`] allows another step, and never steps past its target
    pub real_time: bool,
}

/// The largest step of the real-time stepping: a call over `d` seconds takes
/// `ceil(d / REAL_TIME_STEP)` equal steps, one for a 1 ms or 0.5 ms frame.
pub const REAL_TIME_STEP: f64 = 1e-3;

/// Step attempts a real-time call may take beyond its fixed steps: for located events (each
/// one ends a step and starts another) and for an attempt that left the valid region (taken
/// again at half the step). A call spends at most its fixed steps plus these; an event found
/// when no spare attempt is left is taken at the end of the step it was found in.
pub const REAL_TIME_SPARE: u64 = 3;

/// The fixed steps of a real-time call over `span` seconds. A span a millionth longer than a
/// whole number of steps counts as that number: a master's `t + h` at 100 s leaves a 1 ms span
/// 1e-11 relative off.
#[inline]
pub fn real_time_steps(span: f64) -> u64 {
    let n = (span / REAL_TIME_STEP * (1.0 - 1e-6)).ceil();
    if n.is_finite() && n >= 1.0 {
        n as u64
    } else {
        1
    }
}

/// The step attempts one real-time call over `span` seconds may take at most.
#[inline]
pub fn real_time_budget(span: f64) -> u64 {
    real_time_steps(span).saturating_add(REAL_TIME_SPARE)
}

impl Default for Config {
    fn default() -> Self {
        Config {
            method: Method::Rodas5P,
            rtol: 1e-6,
            h_max: f64::INFINITY,
            h_min_rel: 1e-14,
            max_steps_per_call: 50_000,
            max_chatter_events: 100,
            chatter_dt_rel: 1e-10,
            step_control: StepControl::Predictive,
            mode_memory: true,
            real_time: false,
        }
    }
}

/// Work counters. `steps`, `rejected`, `rhs`, `jacobians` and `lu` count all work done,
/// including steps past a communication point that a later input change threw away; `events`
/// counts the located events that stand (one rolled back by [`Integrator::restart_at`] is taken
/// off again).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    pub steps: u64,
    pub rejected: u64,
    pub rhs: u64,
    pub jacobians: u64,
    pub lu: u64,
    pub events: u64,
}

/// Why the integrator stopped short of its target.
#[derive(Clone, Debug, PartialEq)]
pub enum SolverError {
    StepTooSmall {
        t: f64,
        h: f64,
        reason: String,
        /// the last attempts left the valid region (not just the error test): smaller steps
        /// cannot help
        invalid_state: bool,
    },
    TooManySteps {
        t: f64,
        steps: u64,
    },
    Chattering {
        t: f64,
        surface: String,
        events: u32,
    },
    InvalidState {
        t: f64,
        reason: String,
    },
    /// a real-time call's stages left the valid region at every step size its budget allowed
    RealTimeBudget {
        t: f64,
        attempts: u64,
    },
}

impl std::fmt::Display for SolverError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SolverError::StepTooSmall { t, h, reason, .. } => write!(
                f,
                "step size {h:e} s at t = {t} s fell below the minimum ({reason})"
            ),
            SolverError::TooManySteps { t, steps } => {
                write!(
                    f,
                    "gave up at t = {t} s after {steps} step attempts, the most one call may take"
                )
            }
            SolverError::Chattering { t, surface, events } => write!(
                f,
                "chattering at t = {t} s: {events} events on {surface} within a vanishing interval"
            ),
            SolverError::InvalidState { t, reason } => {
                write!(f, "invalid state at t = {t} s: {reason}")
            }
            SolverError::RealTimeBudget { t, attempts } => write!(
                f,
                "real-time stepping at t = {t} s left the valid region in all {attempts} step attempts its budget allows (take a shorter communication step, or switch realTime off)"
            ),
        }
    }
}

/// One accepted step's dense output, valid on `[t0, t_end]` (`t_end < t0 + h` when an event
/// cut the step short).
#[derive(Clone, Debug, PartialEq)]
pub struct Segment<const N: usize, Mo, const Q: usize = 0> {
    pub t0: f64,
    pub h: f64,
    pub t_end: f64,
    pub y0: [f64; N],
    pub y1: [f64; N],
    /// dense-output rows (see `rodas::dense`)
    pub dense: [[f64; N]; 3],
    /// the quadratures at the start and end of the step, and their dense-output rows
    pub z0: [f64; Q],
    pub z1: [f64; Q],
    pub dense_z: [[f64; Q]; 3],
    /// the mode the step was taken in
    pub mode: Mo,
}

impl<const N: usize, Mo, const Q: usize> Segment<N, Mo, Q> {
    /// The accepted step `res` of size `h` from time `t`, state and quadratures `(x, z)`, in
    /// `mode`: its end and dense output (to its whole length; an event cuts `t_end` later).
    #[inline]
    fn of_step(
        t: f64,
        h: f64,
        (x, z): ([f64; N], [f64; Q]),
        res: &rodas::StepResult<N, Q>,
        mode: Mo,
    ) -> Self {
        Segment {
            t0: t,
            h,
            t_end: t + h,
            y0: x,
            y1: r_into(&res.y1),
            dense: [
                r_into(&res.dense[0]),
                r_into(&res.dense[1]),
                r_into(&res.dense[2]),
            ],
            z0: z,
            z1: r_into(&(SVector::from(z) + res.dz)),
            dense_z: [
                r_into(&res.dense_z[0]),
                r_into(&res.dense_z[1]),
                r_into(&res.dense_z[2]),
            ],
            mode,
        }
    }

    #[inline(always)]
    fn s(&self, t: f64) -> f64 {
        ((t - self.t0) / self.h).clamp(0.0, 1.0)
    }

    /// Where `t` lies in the segment, from 0 to 1: for [`Segment::component_at_position`].
    #[inline(always)]
    pub fn position(&self, t: f64) -> f64 {
        self.s(t)
    }

    /// [`Segment::component_at`] at `t`'s [`Segment::position`] `s`: a reader of several
    /// components finds it once.
    #[inline(always)]
    pub fn component_at_position(&self, s: f64, k: usize) -> Option<f64> {
        let d = [
            *self.dense[0].get(k)?,
            *self.dense[1].get(k)?,
            *self.dense[2].get(k)?,
        ];
        Some(rodas::dense_one(*self.y0.get(k)?, *self.y1.get(k)?, d, s))
    }

    /// The state at `t` (clamped to the segment): [`rodas::dense_one`] of each component,
    /// the bits of [`rodas::dense`] without copying the segment into vectors.
    #[inline]
    pub fn at(&self, t: f64) -> [f64; N] {
        self.at_position(self.s(t))
    }

    /// [`Segment::at`] at the [`Segment::position`] `s`.
    #[inline]
    pub fn at_position(&self, s: f64) -> [f64; N] {
        let [d0, d1, d2] = &self.dense;
        let mut x = [0.0; N];
        let rows = self.y0.iter().zip(&self.y1).zip(d0.iter().zip(d1).zip(d2));
        for (xk, ((y0, y1), ((a, b), c))) in x.iter_mut().zip(rows) {
            *xk = rodas::dense_one(*y0, *y1, [*a, *b, *c], s);
        }
        x
    }

    /// State component `k` at `t`: that component of [`Segment::at`], to the bit.
    #[inline(always)]
    pub fn component_at(&self, t: f64, k: usize) -> Option<f64> {
        self.component_at_position(self.s(t), k)
    }

    /// Quadrature `k` at `t`: that component of [`Segment::z_at`], to the bit.
    #[inline]
    pub fn quadrature_at(&self, t: f64, k: usize) -> Option<f64> {
        self.quadrature_at_position(self.s(t), k)
    }

    /// [`Segment::quadrature_at`] at the [`Segment::position`] `s`.
    #[inline(always)]
    pub fn quadrature_at_position(&self, s: f64, k: usize) -> Option<f64> {
        let d = [
            *self.dense_z[0].get(k)?,
            *self.dense_z[1].get(k)?,
            *self.dense_z[2].get(k)?,
        ];
        Some(rodas::dense_one(*self.z0.get(k)?, *self.z1.get(k)?, d, s))
    }

    /// The quadratures at `t` (clamped to the segment).
    pub fn z_at(&self, t: f64) -> [f64; Q] {
        let v = |a: &[f64; Q]| SVector::<f64, Q>::from_column_slice(a);
        let d = [
            v(&self.dense_z[0]),
            v(&self.dense_z[1]),
            v(&self.dense_z[2]),
        ];
        rodas::dense(&v(&self.z0), &v(&self.z1), &d, self.s(t)).into()
    }
}

/// What [`Integrator::advance`] and [`super::CoSimulation::step`] report to their observer.
#[derive(Debug)]
pub enum Observed<'a, const N: usize, Mo, const Q: usize = 0> {
    /// an accepted step's dense output
    Segment(&'a Segment<N, Mo, Q>),
    /// a located event
    Event(Event<Mo>),
    /// the solver moved back to this time: what was observed after it never happened
    RolledBack(f64),
}

/// A located event: surface `surface` crossed at `t`, the mode changed from `before` to
/// `after`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Event<Mo> {
    pub t: f64,
    pub surface: usize,
    pub upward: bool,
    pub before: Mo,
    pub after: Mo,
}

/// Step-size controller memory (Hairer's predictive controller).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Controller {
    pub h_old: f64,
    pub err_old: f64,
    pub first: bool,
    pub rejected_last: bool,
}

impl Default for Controller {
    fn default() -> Self {
        Controller {
            h_old: 0.0,
            err_old: 1.0,
            first: true,
            rejected_last: false,
        }
    }
}

/// Everything the integrator carries between calls: plain data, so it can be saved, restored
/// and moved between processes.
#[derive(Clone, Debug, PartialEq)]
pub struct IntegratorState<const N: usize, Mo, const Q: usize = 0> {
    pub t: f64,
    pub x: [f64; N],
    /// the quadratures at `t`
    pub z: [f64; Q],
    pub mode: Mo,
    /// next step size to try
    pub h: f64,
    pub controller: Controller,
    /// the last accepted step, for answering points the solver stepped past
    pub segment: Option<Segment<N, Mo, Q>>,
    pub stats: Stats,
    /// events in a row closer together than the chattering interval
    pub chatter_count: u32,
    pub last_event_t: f64,
    /// `(chatter_count, last_event_t)` before the last event, restored when a restart rolls
    /// that event back: an event that never happened must not count towards chattering
    pub before_last_event: (u32, f64),
    /// the last accepted step size in each recently visited mode, most recent first
    pub mode_steps: [Option<(Mo, f64)>; MODE_MEMORY],
}

impl<const N: usize, Mo: Copy, const Q: usize> IntegratorState<N, Mo, Q> {
    /// At `t` in state `x` and `mode`, the quadratures at zero.
    pub fn new(t: f64, x: [f64; N], mode: Mo) -> Self {
        IntegratorState {
            t,
            x,
            z: [0.0; Q],
            mode,
            h: 0.0,
            controller: Controller::default(),
            segment: None,
            stats: Stats::default(),
            chatter_count: 0,
            last_event_t: f64::NEG_INFINITY,
            before_last_event: (0, f64::NEG_INFINITY),
            mode_steps: [None; MODE_MEMORY],
        }
    }
}

/// The integrator: settings plus state.
#[derive(Clone, Debug, PartialEq)]
pub struct Integrator<const N: usize, Mo, const Q: usize = 0> {
    pub config: Config,
    pub state: IntegratorState<N, Mo, Q>,
}

const SAFE: f64 = 0.9;
/// The filter order of H211b.
const H211B_B: f64 = 4.0;
const FAC_SHRINK: f64 = 5.0;
const FAC_GROW: f64 = 1.0 / 6.0;

impl<const N: usize, Mo: Copy + PartialEq + std::fmt::Debug, const Q: usize> Integrator<N, Mo, Q> {
    pub fn new(config: Config, t0: f64, x0: [f64; N], mode: Mo) -> Self {
        Integrator {
            config,
            state: IntegratorState::new(t0, x0, mode),
        }
    }

    /// The state at `t`, which must lie in the last accepted segment or be the current time.
    pub fn state_at(&self, t: f64) -> ([f64; N], Mo) {
        let s = &self.state;
        match &s.segment {
            Some(seg) if t < s.t && t >= seg.t0 && t < seg.t_end => (seg.at(t), seg.mode),
            _ => (s.x, s.mode),
        }
    }

    /// The segment that [`Integrator::state_at`] answers `t` from, if not the current state:
    /// the last one, for `t` in its [`Integrator::last_span`].
    #[inline(always)]
    pub fn segment_for(&self, t: f64) -> Option<&Segment<N, Mo, Q>> {
        let (lo, hi) = self.last_span()?;
        self.state.segment.as_ref().filter(|_| t >= lo && t < hi)
    }

    /// The times `lo <= t < hi` the last segment answers for: from its start up to its end
    /// or the current time, whichever is first (a restart inside it moves the time back).
    #[inline(always)]
    pub fn last_span(&self) -> Option<(f64, f64)> {
        let s = &self.state;
        s.segment.as_ref().map(|seg| (seg.t0, s.t.min(seg.t_end)))
    }

    /// The mode at `t`: that of [`Integrator::state_at`], without the state.
    #[inline]
    pub fn mode_at(&self, t: f64) -> Mo {
        self.segment_for(t).map_or(self.state.mode, |seg| seg.mode)
    }

    /// State component `k` at `t`: that component of [`Integrator::state_at`], to the bit,
    /// for a reader that needs one (`None` past the state's length).
    #[inline(always)]
    pub fn component_at(&self, t: f64, k: usize) -> Option<f64> {
        match self.segment_for(t) {
            Some(seg) => seg.component_at(t, k),
            None => self.state.x.get(k).copied(),
        }
    }

    /// Quadrature `k` at `t`: that component of [`Integrator::quadratures_at`], to the bit.
    #[inline]
    pub fn quadrature_at(&self, t: f64, k: usize) -> Option<f64> {
        match self.segment_for(t) {
            Some(seg) => seg.quadrature_at(t, k),
            None => self.state.z.get(k).copied(),
        }
    }

    /// [`Integrator::quadrature_at`] and where `t` lies, with one look for the segment: its
    /// [`Segment::position`] in [`Integrator::last_segment`], or `None` at the current state
    /// (what a reader of `t` finds without looking again).
    #[inline(always)]
    pub fn quadrature_and_place_at(&self, t: f64, k: usize) -> Option<(f64, Option<f64>)> {
        match self.segment_for(t) {
            Some(seg) => {
                let s = seg.position(t);
                Some((seg.quadrature_at_position(s, k)?, Some(s)))
            }
            None => Some((*self.state.z.get(k)?, None)),
        }
    }

    /// The last accepted step, which the places above are positions in.
    #[inline(always)]
    pub fn last_segment(&self) -> Option<&Segment<N, Mo, Q>> {
        self.state.segment.as_ref()
    }

    /// The quadratures at `t`, in the last accepted segment or at the current time.
    pub fn quadratures_at(&self, t: f64) -> [f64; Q] {
        let s = &self.state;
        match &s.segment {
            Some(seg) if t < s.t && t >= seg.t0 && t < seg.t_end => seg.z_at(t),
            _ => s.z,
        }
    }

    /// Move back to `t` inside the last step (the solver stepped past a point where an input
    /// now changes): the state there comes from the dense output and the next step is fresh.
    ///
    /// An event located beyond `t` is rolled back with it. Only the last event can lie there:
    /// [`Integrator::advance`] stops at the first event past its target.
    pub fn restart_at(&mut self, t: f64) {
        if t < self.state.t {
            let (x, mode) = self.state_at(t);
            self.state.z = self.quadratures_at(t);
            self.state.x = x;
            self.state.mode = mode;
            self.state.t = t;
        }
        let s = &mut self.state;
        if s.last_event_t > t {
            s.stats.events = s.stats.events.saturating_sub(1);
            (s.chatter_count, s.last_event_t) = s.before_last_event;
            s.before_last_event = (0, f64::NEG_INFINITY);
        }
        self.state.segment = None;
        self.state.controller = Controller::default();
    }

    /// Integrate until `target`, never stepping beyond `limit` (>= target); the state at
    /// `target` is returned, from the dense output when the solver stepped past it.
    /// `observe` sees each accepted segment. At most `max_steps_per_call` step attempts.
    pub fn advance<S, const M: usize, O>(
        &mut self,
        sys: &S,
        target: f64,
        limit: f64,
        observe: O,
    ) -> Result<[f64; N], SolverError>
    where
        S: System<N, M, Q, Mode = Mo>,
        O: FnMut(Observed<'_, N, Mo, Q>),
    {
        let mut attempts: u64 = 0;
        self.advance_within(sys, target, limit, &mut attempts, observe)
    }

    /// As [`Integrator::advance`], charging its step attempts to `attempts`, the work already
    /// done for the same caller: so that a caller that tries twice (a look-ahead, then the
    /// step to its target) still stays within one `max_steps_per_call` in all.
    pub fn advance_within<S, const M: usize, O>(
        &mut self,
        sys: &S,
        target: f64,
        limit: f64,
        attempts: &mut u64,
        mut observe: O,
    ) -> Result<[f64; N], SolverError>
    where
        S: System<N, M, Q, Mode = Mo>,
        O: FnMut(Observed<'_, N, Mo, Q>),
    {
        if self.config.real_time {
            return self.advance_fixed(sys, target, attempts, observe);
        }
        let limit = limit.max(target);
        while self.state.t < target && !self.reached(target) {
            let event = self.step(sys, limit, attempts, None)?;
            if let Some(seg) = &self.state.segment {
                observe(Observed::Segment(seg));
            }
            if let Some(ev) = event {
                observe(Observed::Event(ev));
            }
        }
        if self.reached(target) || self.state.t <= target {
            Ok(self.state.x)
        } else {
            Ok(self.state_at(target).0)
        }
    }

    /// [`Integrator::advance_within`] with [`Config::real_time`]: the span to `target` in
    /// [`real_time_steps`] equal steps of the method with no error test (an L-stable method
    /// damps what it cannot resolve instead of shrinking the step), an event located on the
    /// dense output ending its step while the budget has an attempt for the step it adds, and
    /// taken at the end of its step once it has not. At most [`real_time_budget`] attempts.
    /// Kept out of line: the error-controlled path's loop stays as it was without it.
    #[inline(never)]
    fn advance_fixed<S, const M: usize, O>(
        &mut self,
        sys: &S,
        target: f64,
        attempts: &mut u64,
        mut observe: O,
    ) -> Result<[f64; N], SolverError>
    where
        S: System<N, M, Q, Mode = Mo>,
        O: FnMut(Observed<'_, N, Mo, Q>),
    {
        let t_start = self.state.t;
        let span = target - t_start;
        if span.is_nan() || span <= 0.0 || self.reached(target) {
            return Ok(self.state.x);
        }
        let n = real_time_steps(span);
        let h_fixed = span / n as f64;
        let budget = attempts.saturating_add(real_time_budget(span));
        // the call's grid: its k-th point, the last one the target itself
        let grid = |k: u64| {
            if k >= n {
                target
            } else {
                t_start + k as f64 * h_fixed
            }
        };
        let mut k = 1;
        while self.state.t < target && !self.reached(target) {
            let slack = 1e3 * self.config.h_min_rel * self.state.t.abs().max(1.0);
            while k < n && grid(k) <= self.state.t + slack {
                k += 1;
            }
            let fixed = Fixed {
                budget,
                after: n - k,
            };
            let event = self.step(sys, grid(k), attempts, Some(fixed))?;
            if let Some(seg) = &self.state.segment {
                observe(Observed::Segment(seg));
            }
            if let Some(ev) = event {
                observe(Observed::Event(ev));
            }
        }
        Ok(self.state.x)
    }

    /// Within round-off of `target`: closer than the smallest step the solver would take.
    fn reached(&self, target: f64) -> bool {
        let slack = (4.0 * f64::EPSILON).max(self.config.h_min_rel) * target.abs().max(1.0);
        (self.state.t - target).abs() <= slack
    }

    /// The end of a step cut at the event located at `s_e` of it on surface `k`: the state
    /// there, the mode across every surface crossed at that instant, the chattering count,
    /// and a fresh start of the step-size control.
    #[inline(always)]
    fn take_event<S, const M: usize>(
        &mut self,
        sys: &S,
        seg: Segment<N, Mo, Q>,
        (s_e, k): (f64, usize),
        t_next: f64,
        h_min: f64,
    ) -> Result<Option<Event<Mo>>, SolverError>
    where
        S: System<N, M, Q, Mode = Mo>,
    {
        let (t, h_acc, mode) = (seg.t0, seg.h, seg.mode);
        let st = &mut self.state;
        let cfg = self.config;
        let t_e = t + s_e * h_acc;
        let x_e = if s_e >= 1.0 { seg.y1 } else { seg.at(t_e) };
        let z_e = if s_e >= 1.0 { seg.z1 } else { seg.z_at(t_e) };
        let mut new_mode = st.mode;
        let g = sys.indicators(&x_e);
        let upward = !sys.mode_side(mode, k);
        new_mode = sys.mode_after(new_mode, k, upward);
        // Surfaces crossed at the same instant: settle the side of every other indicator
        // that is past its surface both there and at the step's end. Not the event's own,
        // whose side is the crossing's. At the located instant an indicator that sits on
        // its surface is zero to within the dense output's round-off, of either sign: read
        // as a side, that sign undid a crossing just taken, and two equal pistons lifting
        // together on one gallery undid each other's lift at every step until the
        // chattering guard stopped the run. The step's end is computed, not interpolated.
        let g1 = sys.indicators(&seg.y1);
        let past = |j: usize, side: bool| g1.get(j).is_some_and(|&b| b != 0.0 && (b > 0.0) != side);
        for _ in 0..2 * M {
            let mut changed = false;
            for (j, gj) in g.iter().enumerate() {
                let side = sys.mode_side(new_mode, j);
                if j != k && *gj != 0.0 && (*gj > 0.0) != side && past(j, side) {
                    new_mode = sys.mode_after(new_mode, j, *gj > 0.0);
                    changed = true;
                }
            }
            if !changed {
                break;
            }
        }
        st.stats.events += 1;
        st.before_last_event = (st.chatter_count, st.last_event_t);
        let close = t_e - st.last_event_t <= cfg.chatter_dt_rel * t_e.abs().max(1.0);
        st.chatter_count = if close { st.chatter_count + 1 } else { 0 };
        st.last_event_t = t_e;
        if st.chatter_count >= cfg.max_chatter_events {
            return Err(SolverError::Chattering {
                t: t_e,
                surface: sys.surface_name(k),
                events: st.chatter_count,
            });
        }
        let mut seg = seg;
        seg.t_end = t_e;
        st.t = if s_e >= 1.0 { t_next } else { t_e };
        st.x = x_e;
        st.z = z_e;
        st.mode = new_mode;
        st.segment = Some(seg);
        // A fresh start after the event: the dynamics on the other side differ, and a
        // mode visited before (a body landing on its limiter again) needs no larger a
        // first step than it took there.
        st.h = st.h.min(h_acc.max(h_min * 10.0));
        if let Some(h_mode) = cfg
            .mode_memory
            .then(|| recalled(&st.mode_steps, new_mode))
            .flatten()
        {
            st.h = st.h.min(h_mode);
        }
        st.controller = Controller::default();
        Ok(Some(Event {
            t: t_e,
            surface: k,
            upward,
            before: mode,
            after: new_mode,
        }))
    }

    /// One accepted step (with its rejections), cut short at the first located event. With
    /// `fixed` (real-time stepping), one step to `limit` with no error test: an attempt that
    /// leaves the valid region is taken again at half the step, and the first event found ends
    /// the step where it lies while the budget has an attempt for what it adds, at the step's
    /// end otherwise. One function for both, so that the error-controlled path's callees stay
    /// inlined into it (a second caller of them costs that path 2 % of the fill-up's
    /// instructions, measured by the points bench).
    fn step<S, const M: usize>(
        &mut self,
        sys: &S,
        limit: f64,
        attempts: &mut u64,
        fixed: Option<Fixed>,
    ) -> Result<Option<Event<Mo>>, SolverError>
    where
        S: System<N, M, Q, Mode = Mo>,
    {
        let st = &mut self.state;
        let cfg = self.config;
        let t = st.t;
        sys.check(&st.x)
            .map_err(|reason| SolverError::InvalidState { t, reason })?;
        let mode = st.mode;
        let lin = Linearised::at(sys, &st.x, mode);
        st.stats.rhs += 1;
        st.stats.jacobians += 1;
        let atol = sys.atol(cfg.rtol);
        let h_min = cfg.h_min_rel * t.abs().max(1.0);
        let span = limit - t;
        let first = || initial_step(&st.x, &r_into(&lin.f0v), &atol, cfg.rtol).min(span);
        let mut h = match fixed {
            Some(_) => span,
            None if st.h > 0.0 => st.h,
            None => first(),
        };
        // Why the last attempt failed; a message is only made when the step gives up, so
        // that a step allocates nothing.
        let mut last_failure = Failure::ErrorTest(f64::NAN);
        let (res, h_acc) = loop {
            let lands;
            if let Some(f) = fixed {
                if *attempts >= f.budget || h < h_min {
                    return Err(SolverError::RealTimeBudget {
                        t,
                        attempts: *attempts,
                    });
                }
                lands = h == span;
            } else {
                if *attempts >= cfg.max_steps_per_call {
                    return Err(too_many_steps(t, *attempts));
                }
                (h, lands) = landing(h.min(cfg.h_max), span);
                if h < h_min {
                    return Err(last_failure.too_small(sys, t, h));
                }
            }
            *attempts += 1;
            let attempt = lin.attempt(sys, cfg.method.tableau(), mode, h);
            st.stats.lu += 1;
            st.stats.rhs += cfg.method.tableau().stages as u64 - 1;
            match attempt {
                Err(_) if fixed.is_some() => {
                    st.stats.rejected += 1;
                    h *= 0.5;
                }
                Err(fail) => {
                    st.stats.rejected += 1;
                    last_failure = Failure::of(fail);
                    h *= 0.25;
                    st.controller.rejected_last = true;
                }
                Ok(r) if fixed.is_some() => {
                    st.h = h;
                    break (r, if lands { span } else { h });
                }
                Ok(r) => {
                    let err = error_norm(&r.err, &self_scale(&atol, cfg.rtol, &st.x, &r.y1));
                    let c = &mut st.controller;
                    let fac = c.factor(&cfg, err, h);
                    if err <= 1.0 {
                        st.h = c.accepted(h, fac, err);
                        let h_acc = if lands { span } else { h };
                        break (r, h_acc);
                    }
                    st.stats.rejected += 1;
                    c.rejected_last = true;
                    last_failure = Failure::ErrorTest(err);
                    h /= fac;
                }
            }
        };
        st.stats.steps += 1;
        if cfg.mode_memory && fixed.is_none() {
            remember(&mut st.mode_steps, mode, h_acc);
        }
        let seg = Segment::of_step(t, h_acc, (st.x, st.z), &res, mode);
        let t_next = if h_acc == span { limit } else { t + h_acc };
        match find_event(sys, &seg) {
            None => {
                st.t = t_next;
                st.x = seg.y1;
                st.z = seg.z1;
                st.segment = Some(seg);
                Ok(None)
            }
            // no attempt left for the step an event adds: taken at the end of this one
            Some((_, k))
                if fixed.is_some_and(|f| {
                    attempts.saturating_add(1).saturating_add(f.after) > f.budget
                }) =>
            {
                self.take_event(sys, seg, (1.0, k), t_next, h_min)
            }
            Some((s_e, k)) => self.take_event(sys, seg, (s_e, k), t_next, h_min),
        }
    }
}

/// A real-time step's share of its call: the call's budget of attempts, and the fixed steps
/// still to come after this one.
#[derive(Clone, Copy, Debug)]
struct Fixed {
    budget: u64,
    after: u64,
}

/// Note `h` as the last step accepted in `mode`, most recent first.
fn remember<Mo: Copy + PartialEq>(table: &mut [Option<(Mo, f64)>; MODE_MEMORY], mode: Mo, h: f64) {
    let at = table
        .iter()
        .position(|e| e.is_none_or(|(m, _)| m == mode))
        .unwrap_or(MODE_MEMORY - 1);
    if let Some(slice) = table.get_mut(..=at) {
        slice.rotate_right(1);
    }
    if let Some(first) = table.first_mut() {
        *first = Some((mode, h));
    }
}

fn recalled<Mo: Copy + PartialEq>(
    table: &[Option<(Mo, f64)>; MODE_MEMORY],
    mode: Mo,
) -> Option<f64> {
    table
        .iter()
        .flatten()
        .find(|(m, _)| *m == mode)
        .map(|(_, h)| *h)
}

/// Why a step attempt failed.
enum Failure<const N: usize> {
    ErrorTest(f64),
    Singular,
    /// a stage left the valid region: the state it reached
    Invalid([f64; N]),
    NonFinite,
}

impl<const N: usize> Failure<N> {
    /// The error of a step that would have to be smaller than the smallest the solver takes,
    /// with why the attempt before failed.
    #[cold]
    fn too_small<S: System<N, M, Q>, const M: usize, const Q: usize>(
        self,
        sys: &S,
        t: f64,
        h: f64,
    ) -> SolverError {
        SolverError::StepTooSmall {
            t,
            h,
            invalid_state: matches!(self, Failure::Invalid(_) | Failure::NonFinite),
            reason: self.message(sys),
        }
    }

    /// Why an attempt of the Rosenbrock step failed.
    #[inline]
    fn of(fail: StepFailure<N>) -> Self {
        match fail {
            StepFailure::Singular => Failure::Singular,
            StepFailure::Invalid(y) => Failure::Invalid(y.into()),
            StepFailure::NonFiniteDerivative => Failure::NonFinite,
        }
    }

    fn message<S: System<N, M, Q>, const M: usize, const Q: usize>(self, sys: &S) -> String {
        match self {
            Failure::ErrorTest(err) => format!("error test failed with norm {err:.3e}"),
            Failure::Singular => "singular iteration matrix".into(),
            Failure::Invalid(y) => sys
                .check(&y)
                .err()
                .unwrap_or_else(|| "a stage left the valid region".into()),
            Failure::NonFinite => "non-finite derivative".into(),
        }
    }
}

/// The model at a step's start: its state, right-hand side, Jacobian and the quadratures'
/// rates with their gradients, which every attempt of the step reuses.
struct Linearised<const N: usize, const Q: usize> {
    y0: SVector<f64, N>,
    f0v: SVector<f64, N>,
    jm: SMatrix<f64, N, N>,
    g0: SVector<f64, Q>,
    grad: SMatrix<f64, Q, N>,
}

impl<const N: usize, const Q: usize> Linearised<N, Q> {
    #[inline]
    fn at<S, const M: usize>(sys: &S, x: &[f64; N], mode: S::Mode) -> Self
    where
        S: System<N, M, Q>,
    {
        let (f0, jac, g0, grad) = sys.rhs_jacobian_and_quadratures(x, mode);
        // from_fn hands out i, j < N, the array's sizes: the indexing cannot fail (and a row
        // iterator costs several times as much here, at every step).
        #[allow(clippy::indexing_slicing)]
        let jm = SMatrix::<f64, N, N>::from_fn(|i, j| jac[i][j]);
        #[allow(clippy::indexing_slicing)]
        let grad = SMatrix::<f64, Q, N>::from_fn(|i, j| grad[i][j]);
        Linearised {
            y0: SVector::<f64, N>::from_column_slice(x),
            f0v: SVector::<f64, N>::from_column_slice(&f0),
            jm,
            g0: SVector::<f64, Q>::from_column_slice(&g0),
            grad,
        }
    }

    /// One Rosenbrock attempt of step `h` from here, in `mode`.
    #[inline]
    fn attempt<S, const M: usize>(
        &self,
        sys: &S,
        tableau: &rodas::Tableau,
        mode: S::Mode,
        h: f64,
    ) -> Result<rodas::StepResult<N, Q>, StepFailure<N>>
    where
        S: System<N, M, Q>,
    {
        rodas::step(
            tableau,
            |y: &SVector<f64, N>| {
                let a: [f64; N] = (*y).into();
                let (f, g) = sys.rhs_and_quadratures(&a, mode);
                (SVector::from(f), SVector::from(g))
            },
            |y: &SVector<f64, N>| {
                let a: [f64; N] = (*y).into();
                sys.is_valid(&a)
            },
            &self.y0,
            &self.f0v,
            &self.jm,
            rodas::Quadratures {
                g0: &self.g0,
                grad: &self.grad,
            },
            h,
        )
    }
}

/// The error of a call that used up its budget of step attempts.
#[cold]
fn too_many_steps(t: f64, steps: u64) -> SolverError {
    SolverError::TooManySteps { t, steps }
}

/// A step `h` towards a limit `span` away, landing on it exactly: a step that nearly reaches
/// it stretches to it (`true`), one that overshoots by less than a step is split into two
/// halves rather than leave a sliver.
#[inline]
fn landing(h: f64, span: f64) -> (f64, bool) {
    if h >= span * (1.0 - 1e-12) || h * 1.1 >= span {
        (span, true)
    } else if 2.0 * h > span {
        (0.5 * span, false)
    } else {
        (h, false)
    }
}

/// The root-mean-square of the error estimate `err`, each component over its scale `sc`.
#[inline]
fn error_norm<const N: usize>(err: &SVector<f64, N>, sc: &[f64; N]) -> f64 {
    (err.iter()
        .zip(sc.iter())
        .map(|(e, s)| (e / s) * (e / s))
        .sum::<f64>()
        / N as f64)
        .sqrt()
}

impl Controller {
    /// The factor an attempt of step `h` with error norm `err` divides the step by: the
    /// elementary controller's, and for an accepted step after the first the predictive
    /// (Gustafsson) or H211b controller's.
    #[inline]
    fn factor(&self, cfg: &Config, err: f64, h: f64) -> f64 {
        let expo = 1.0 / cfg.method.tableau().order as f64;
        let fac = (err.powf(expo) / SAFE).clamp(FAC_GROW, FAC_SHRINK);
        if err > 1.0 || self.first {
            return fac;
        }
        match cfg.step_control {
            StepControl::Predictive => {
                let pred = (self.h_old / h * (err * err / self.err_old.max(1e-2)).powf(expo)
                    / SAFE)
                    .clamp(FAC_GROW, FAC_SHRINK);
                fac.max(pred)
            }
            StepControl::H211b => {
                let e = err.max(1e-10);
                let b = H211B_B;
                ((e * self.err_old).powf(expo / b) * (h / self.h_old).powf(1.0 / b) / SAFE)
                    .clamp(FAC_GROW, FAC_SHRINK)
            }
        }
    }

    /// The step after an accepted one of size `h`, error norm `err` and factor `fac` (no
    /// larger than `h` right after a rejection), remembered for the next prediction.
    #[inline]
    fn accepted(&mut self, h: f64, fac: f64, err: f64) -> f64 {
        let mut h_new = h / fac;
        if self.rejected_last {
            h_new = h_new.min(h);
        }
        self.first = false;
        self.h_old = h;
        self.err_old = err.max(1e-10);
        self.rejected_last = false;
        h_new
    }
}

fn r_into<const N: usize>(v: &SVector<f64, N>) -> [f64; N] {
    (*v).into()
}

fn self_scale<const N: usize>(
    atol: &[f64; N],
    rtol: f64,
    y0: &[f64; N],
    y1: &SVector<f64, N>,
) -> [f64; N] {
    let mut sc = [0.0; N];
    for (((s, a), x0), x1) in sc.iter_mut().zip(atol).zip(y0).zip(y1.iter()) {
        *s = a + rtol * x0.abs().max(x1.abs());
    }
    sc
}

/// A first step from the size of the derivative (Hairer's rule of thumb, order 4).
fn initial_step<const N: usize>(x: &[f64; N], f: &[f64; N], atol: &[f64; N], rtol: f64) -> f64 {
    let mut d0 = 0.0;
    let mut d1 = 0.0;
    for ((xi, fi), a) in x.iter().zip(f).zip(atol) {
        let sc = a + rtol * xi.abs();
        d0 += (xi / sc).powi(2);
        d1 += (fi / sc).powi(2);
    }
    let (d0, d1) = ((d0 / N as f64).sqrt(), (d1 / N as f64).sqrt());
    let h = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    h.clamp(1e-12, 1e-3)
}

/// Samples inside a step at which the located indicators are checked, so that a surface
/// crossed and re-crossed within one step is not missed.
const PROBES: [f64; 4] = [0.25, 0.5, 0.75, 1.0];

/// The earliest located crossing within the segment: `(s, surface)` with `s` in (0, 1].
fn find_event<S, const N: usize, const M: usize, const Q: usize>(
    sys: &S,
    seg: &Segment<N, S::Mode, Q>,
) -> Option<(f64, usize)>
where
    S: System<N, M, Q>,
{
    let wrong = |g: f64, k: usize| g != 0.0 && (g > 0.0) != sys.mode_side(seg.mode, k);
    let at = |s: f64| {
        if s >= 1.0 {
            seg.y1
        } else {
            seg.at(seg.t0 + s * seg.h)
        }
    };
    let mut s_prev = 0.0;
    for &s in PROBES.iter() {
        let g = sys.indicators(&at(s));
        if g.iter().enumerate().any(|(k, gk)| wrong(*gk, k)) {
            let tol = 100.0 * f64::EPSILON * (seg.t0.abs() + seg.h.abs()) / seg.h;
            let mut best: Option<(f64, usize)> = None;
            for (k, gk) in g.iter().enumerate() {
                if !wrong(*gk, k) {
                    continue;
                }
                let (root, _) = illinois(
                    // k counts the M indicators, so `get` always finds one; NaN would end
                    // the search loudly rather than locate a wrong root.
                    |s| sys.indicators(&at(s)).get(k).copied().unwrap_or(f64::NAN),
                    s_prev,
                    s,
                    tol,
                );
                if best.is_none_or(|(b, _)| root < b) {
                    best = Some((root, k));
                }
            }
            return best;
        }
        s_prev = s;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_frame_is_one_real_time_step_wherever_the_clock_stands() {
        for t in [0.0, 1.0, 115.402, 1e5] {
            let span = (t + 1e-3) - t;
            assert_eq!(real_time_steps(span), 1, "1 ms at {t} s");
            assert_eq!(real_time_steps((t + 5e-4) - t), 1, "0.5 ms at {t} s");
            assert_eq!(real_time_steps((t + 1e-2) - t), 10, "10 ms at {t} s");
        }
        assert_eq!(real_time_steps(1.5e-3), 2);
        assert_eq!(real_time_budget(1e-3), 4);
    }

    #[test]
    fn one_component_is_that_of_the_whole_state_to_the_bit() {
        let mut i = Integrator::<3, u8, 2>::new(Config::default(), 1.0, [1.0, 2.0, 3.0], 7);
        i.state.z = [0.5, -0.5];
        i.state.segment = Some(Segment {
            t0: 0.9,
            h: 0.1,
            t_end: 1.0,
            y0: [0.3, 1.7, 2.9],
            y1: [1.0, 2.0, 3.0],
            dense: [[0.11, -0.23, 0.37], [0.05, 0.71, -0.13], [-0.3, 0.2, 0.01]],
            z0: [0.4, -0.4],
            z1: [0.5, -0.5],
            dense_z: [[0.01, 0.02], [0.03, -0.04], [0.05, 0.06]],
            mode: 3,
        });
        // inside the segment, at its end (the current state) and past it
        for t in [0.9, 0.9123456789, 0.95, 0.99999, 1.0, 1.5] {
            let (x, mode) = i.state_at(t);
            let z = i.quadratures_at(t);
            assert_eq!(i.mode_at(t), mode, "t = {t}");
            for (k, v) in x.iter().enumerate() {
                let one = i.component_at(t, k).map(f64::to_bits);
                assert_eq!(one, Some(v.to_bits()), "x[{k}] at t = {t}");
            }
            for (k, v) in z.iter().enumerate() {
                let one = i.quadrature_at(t, k).map(f64::to_bits);
                assert_eq!(one, Some(v.to_bits()), "z[{k}] at t = {t}");
            }
            assert_eq!(i.component_at(t, 3), None);
        }
        assert_eq!(i.mode_at(0.95), 3);
        assert_eq!(i.mode_at(1.0), 7);
    }
}

//! The multi-circuit valve as a [`Model`] of the FMI shell: its parameters, start values and
//! inputs, the solver running the gallery with its elements, and each element's circuit port
//! accounting.

use fmi_shell::model::{Info, Log, Restore, StepRequest};
use fmi_shell::state::{Reader, StateError, Writer};
use fmi_shell::{CallError, Experiment, Fail, Model, ModelError, Status};
use hybrid_solver::{CoSimulation, Config, SolverError};
use valve_model::equations::Evaluation;
use valve_model::gallery::{ElementInputs, Gallery, GalleryInputs, GalleryParams};
use valve_model::mode::Mode;
use valve_model::outputs::OUTPUTS;
use valve_model::params::Params;
use valve_model::state::{d, q, INPUTS};

use crate::system::GallerySystem;
use crate::variables::{self, Binding, Variable, GALLERY_PARAMS};

/// The default relative tolerance and the range the solver works in (the single valve's).
pub const DEFAULT_TOLERANCE: f64 = 1e-6;
pub const TOLERANCE_RANGE: (f64, f64) = (1e-10, 1e-2);

/// The solver and what it holds over a step.
pub type Running<const K: usize, const N: usize, const M: usize, const Q: usize> =
    CoSimulation<GallerySystem<K, N>, N, M, Q>;

/// An element's circuit port accounting (the single valve's `sigmaCircuitStep`/`Next`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Account {
    /// mean flow into the circuit over the last step
    pub step: f64,
    /// the flow to hand the circuit for the next step
    pub next: f64,
    /// what `next` has handed the circuit so far, the steps it was handed for included
    pub handed: f64,
}

/// `K` valve elements on one gallery; `N = 2 + 9K` states, `M = 6K` located surfaces,
/// `Q = 1 + 3K` ports.
#[derive(Clone, Debug, PartialEq)]
pub struct Multi<const K: usize, const N: usize, const M: usize, const Q: usize> {
    pub gallery: GalleryParams,
    /// the gallery's start pressure
    pub p1_start: f64,
    pub elements: [Params; K],
    /// each element's start pressures of its output and control chambers
    pub starts: [[f64; 2]; K],
    pub inputs: GalleryInputs<K>,
    /// the state and modes at the clock (before the run: the start state)
    pub x: [f64; N],
    pub modes: [Mode; K],
    /// the masses through the ports at the clock: the supply, then each element's circuit,
    /// exhaust and leak
    pub z: [f64; Q],
    pub accounts: [Account; K],
    pub running: Option<Running<K, N, M, Q>>,
}

/// The four-element part (`MultiCircuitValve.fmu`).
pub type MultiCircuitValve = Multi<4, 38, 24, 13>;
/// The five-element part (`MultiCircuitValve5.fmu`, the crate `fmus/multi5`).
pub type MultiCircuitValve5 = Multi<5, 47, 30, 16>;

/// Each part's identity: its own model name, description and FMU state tag, so that an
/// importer never mistakes one for the other nor reads one's state into the other.
const FOUR: Info = settings(fmi_shell::info!(
    "MultiCircuitValve",
    "Multi-circuit protection valve of a truck air-brake system: four elements of the electronically actuated protection valve's lumped hybrid model on one inlet gallery, integrated together by an internal stiff Rosenbrock solver with located events",
    *b"MCPVst\0\0"
))
// 2: the solver's snapshot format 2 (its real-time flag)
.state_version(2);
const FIVE: Info = settings(fmi_shell::info!(
    "MultiCircuitValve5",
    "Multi-circuit protection valve of a truck air-brake system: five elements of the electronically actuated protection valve's lumped hybrid model on one inlet gallery, integrated together by an internal stiff Rosenbrock solver with located events",
    *b"MCP5st\0\0"
))
.state_version(1);

/// What both parts share: the default experiment and the tolerances.
const fn settings(info: Info) -> Info {
    info.experiment(0.0, 150.0, 1e-2)
        .tolerance(DEFAULT_TOLERANCE, TOLERANCE_RANGE)
}

#[derive(Clone, Debug, PartialEq)]
pub enum MultiError {
    Parameters(Vec<String>),
    InvalidStart(String),
    NotInitialised,
    Solver(SolverError),
}

impl std::fmt::Display for MultiError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MultiError::Parameters(v) => {
                write!(f, "{} parameter violation(s): {}", v.len(), v.join("; "))
            }
            MultiError::InvalidStart(why) => write!(f, "invalid start: {why}"),
            MultiError::NotInitialised => f.write_str("the part is not initialised"),
            MultiError::Solver(e) => e.fmt(f),
        }
    }
}

impl ModelError for MultiError {
    fn status(&self) -> Status {
        match self {
            MultiError::Solver(_) => Status::Discard,
            _ => Status::Error,
        }
    }
    fn terminal(&self) -> bool {
        matches!(
            self,
            MultiError::Solver(
                SolverError::InvalidState { .. }
                    | SolverError::StepTooSmall {
                        invalid_state: true,
                        ..
                    }
            )
        )
    }
}

/// One evaluation per element per get call.
pub struct Evaluations<const K: usize>([Option<Evaluation<f64>>; K]);

impl<const K: usize> Default for Evaluations<K> {
    fn default() -> Self {
        Evaluations(std::array::from_fn(|_| None))
    }
}

/// The solver's settings for an experiment.
pub fn solver_config(exp: &Experiment) -> Config {
    Config {
        rtol: exp.tolerance,
        ..Config::default()
    }
}

impl<const K: usize, const N: usize, const M: usize, const Q: usize> Multi<K, N, M, Q> {
    /// The gallery model of the parameters as they stand.
    pub fn model(&self) -> Gallery<K> {
        Gallery::new(self.gallery, self.elements.clone())
    }

    /// The start state the start values and parameters give.
    pub fn start_state(&self) -> [f64; N] {
        self.model().start(
            self.p1_start,
            self.starts.map(|s| s[0]),
            self.starts.map(|s| s[1]),
        )
    }

    /// Every parameter outside its domain, named by its row.
    pub fn violations(&self) -> Vec<String> {
        let gallery = [
            self.gallery.volume,
            self.gallery.surface,
            self.gallery.k,
            self.gallery.t0,
        ];
        let mut out: Vec<String> = GALLERY_PARAMS
            .iter()
            .zip(gallery)
            .filter_map(|(f, v)| f.violation(v))
            .collect();
        for (i, p) in self.elements.iter().enumerate() {
            out.extend(
                p.validate()
                    .into_iter()
                    .filter(|v| !variables::GALLERY_OWNED.contains(&v.parameter))
                    .map(|v| format!("element[{}]: {}", i + 1, v.message)),
            );
        }
        out
    }

    fn evaluated<'c>(
        &self,
        cache: &'c mut Evaluations<K>,
        i: usize,
    ) -> Option<&'c Evaluation<f64>> {
        let slot = cache.0.get_mut(i)?;
        if slot.is_none() {
            *slot = self.with_model(|m| m.evaluate_element(&self.x, &self.inputs, &self.modes, i));
        }
        slot.as_ref()
    }

    /// `f` of the gallery model: the running solver's (no copy of the parameters on a step's
    /// or a get's path), or one of the parameters as they stand before the run.
    fn with_model<R>(&self, f: impl FnOnce(&Gallery<K>) -> R) -> R {
        match &self.running {
            Some(run) => f(&run.system.model),
            None => f(&self.model()),
        }
    }

    fn input(&self, b: Binding) -> Option<f64> {
        let i = &self.inputs;
        match b {
            Binding::Supply(k) => match k {
                d::SIGMA_C => Some(i.sigma_c),
                d::TC => Some(i.t_c),
                d::TENV => Some(i.t_env),
                d::PENV => Some(i.p_env),
                _ => None,
            },
            Binding::Input(e, k) => {
                let e = i.elements.get(e)?;
                match k {
                    d::SIGMA_S => Some(e.sigma_s),
                    d::TS => Some(e.t_s),
                    d::P_CIRCUIT => Some(e.p_circuit),
                    _ => Some(e.u),
                }
            }
            _ => None,
        }
    }

    fn input_slot(&mut self, b: Binding) -> Option<&mut f64> {
        let i = &mut self.inputs;
        match b {
            Binding::Supply(k) => match k {
                d::SIGMA_C => Some(&mut i.sigma_c),
                d::TC => Some(&mut i.t_c),
                d::TENV => Some(&mut i.t_env),
                d::PENV => Some(&mut i.p_env),
                _ => None,
            },
            Binding::Input(e, k) => {
                let e: &mut ElementInputs = i.elements.get_mut(e)?;
                Some(match k {
                    d::SIGMA_S => &mut e.sigma_s,
                    d::TS => &mut e.t_s,
                    d::P_CIRCUIT => &mut e.p_circuit,
                    _ => &mut e.u,
                })
            }
            _ => None,
        }
    }

    fn gallery_slot(&mut self, k: usize) -> Option<&mut f64> {
        let g = &mut self.gallery;
        match k {
            0 => Some(&mut g.volume),
            1 => Some(&mut g.surface),
            2 => Some(&mut g.k),
            3 => Some(&mut g.t0),
            _ => None,
        }
    }

    fn start_slot(&mut self, i: usize, k: usize) -> Option<&mut f64> {
        match k {
            q::P1 => Some(&mut self.p1_start),
            q::P2 => self.starts.get_mut(i).map(|s| &mut s[0]),
            q::P3 => self.starts.get_mut(i).map(|s| &mut s[1]),
            _ => None,
        }
    }

    fn counter(&self, k: usize) -> u64 {
        let Some(r) = &self.running else { return 0 };
        let s = r.integrator.state.stats;
        [s.steps, s.rejected, s.events, s.rhs, s.jacobians]
            .get(k)
            .copied()
            .unwrap_or(0)
    }

    /// Element `i`'s flow into its circuit at the clock.
    fn circuit_flow_now(&self, i: usize) -> f64 {
        self.with_model(|m| m.evaluate_element(&self.x, &self.inputs, &self.modes, i))
            .map_or(0.0, |e| e.sigma_s)
    }
}

impl<const K: usize, const N: usize, const M: usize, const Q: usize> Model for Multi<K, N, M, Q> {
    type Binding = Binding;
    type Cache<'a> = Evaluations<K>;
    type Memo = ();
    type Error = MultiError;

    const INFO: Info = if K == 5 { FIVE } else { FOUR };

    fn variables() -> Vec<Variable> {
        variables::table::<K>()
    }

    fn new() -> Self {
        let params = Params::default();
        let defaults = valve_model::state::start_with(&params, |_| None);
        let mut m = Multi {
            gallery: GalleryParams {
                volume: GALLERY_PARAMS[0].start,
                surface: GALLERY_PARAMS[1].start,
                k: GALLERY_PARAMS[2].start,
                t0: GALLERY_PARAMS[3].start,
            },
            p1_start: defaults[q::P1],
            elements: std::array::from_fn(|_| params.clone()),
            starts: [[defaults[q::P2], defaults[q::P3]]; K],
            inputs: GalleryInputs::default(),
            x: [0.0; N],
            modes: [Mode::of_state(&defaults, &Default::default(), &params); K],
            z: [0.0; Q],
            accounts: [Account::default(); K],
            running: None,
        };
        m.x = m.start_state();
        m.modes = m.model().modes_of(&m.x, &m.inputs);
        m
    }

    fn initialize(
        &mut self,
        exp: &Experiment,
        _: &mut (),
        _: &mut Log<'_>,
    ) -> Result<(), MultiError> {
        let broken = self.violations();
        if !broken.is_empty() {
            return Err(MultiError::Parameters(broken));
        }
        let model = self.model();
        let x0 = self.start_state();
        model
            .check(&x0)
            .map_err(|e| MultiError::InvalidStart(e.0))?;
        let modes = model.modes_of(&x0, &self.inputs);
        let system = GallerySystem::<K, N>::new(model, self.inputs);
        (self.x, self.modes, self.z) = (x0, modes, [0.0; Q]);
        self.accounts = [Account::default(); K];
        for i in 0..K {
            let flow = self.circuit_flow_now(i);
            if let Some(a) = self.accounts.get_mut(i) {
                a.next = flow;
            }
        }
        self.running = Some(CoSimulation::new(
            system,
            solver_config(exp),
            exp.start_time,
            x0,
            modes,
        ));
        Ok(())
    }

    fn real(&self, b: Binding, cache: &mut Evaluations<K>) -> f64 {
        let found = match b {
            Binding::Supply(_) | Binding::Input(..) => self.input(b),
            Binding::GalleryParam(k) => [
                self.gallery.volume,
                self.gallery.surface,
                self.gallery.k,
                self.gallery.t0,
            ]
            .get(k)
            .copied(),
            Binding::Param(i, k) => self.elements.get(i).and_then(|p| p.get(k)),
            Binding::State(i, k) => self.x.get(Gallery::<K>::index(i, k)).copied(),
            Binding::Start(i, k) => match k {
                q::P1 => Some(self.p1_start),
                q::P2 => self.starts.get(i).map(|s| s[0]),
                q::P3 => self.starts.get(i).map(|s| s[1]),
                _ => None,
            },
            Binding::Output(i, k) => {
                let get = OUTPUTS.get(k).map(|o| o.get);
                get.zip(self.evaluated(cache, i)).map(|(g, e)| g(e))
            }
            Binding::Port(i, n) => self.z.get(1 + 3 * i + n).copied(),
            Binding::Supplied => self.z.first().copied(),
            Binding::CircuitStep(i) => self.accounts.get(i).map(|a| a.step),
            Binding::CircuitNext(i) => self.accounts.get(i).map(|a| a.next),
            Binding::Counter(_) => None,
        };
        found.unwrap_or(f64::NAN)
    }

    fn integer(&self, b: Binding, _: &mut Evaluations<K>) -> i32 {
        match b {
            Binding::Counter(k) => self.counter(k).min(i32::MAX as u64) as i32,
            // a structural selector (an element's circuit port): a whole number the shell checked
            Binding::Param(i, k) => self
                .elements
                .get(i)
                .and_then(|p| p.get(k))
                .map_or(-1, |x| x as i32),
            _ => -1,
        }
    }

    fn set_integer(&mut self, b: Binding, value: i32) {
        self.set_real(b, f64::from(value));
    }

    fn admit(&self, b: Binding, value: f64) -> Result<f64, String> {
        let field = match b {
            Binding::Supply(k) => INPUTS.get(k).copied(),
            Binding::Input(i, k) => variables::element_input(i, k),
            _ => return Ok(value),
        };
        match field {
            Some(f) => f.admit(value),
            None => Err(format!("{b:?} is not in the table")),
        }
    }

    fn set_real(&mut self, b: Binding, value: f64) {
        let slot = match b {
            Binding::Supply(_) | Binding::Input(..) => self.input_slot(b),
            Binding::GalleryParam(k) => self.gallery_slot(k),
            Binding::Param(i, k) => {
                if let Some(p) = self.elements.get_mut(i) {
                    p.set(k, value);
                }
                None
            }
            Binding::State(i, k) | Binding::Start(i, k) => self.start_slot(i, k),
            _ => None,
        };
        if let Some(slot) = slot {
            *slot = value;
        }
        // Before the run the state is the start state the values give.
        if self.running.is_none() && !matches!(b, Binding::Supply(_) | Binding::Input(..)) {
            self.x = self.start_state();
        }
        if self.running.is_none() {
            self.modes = self.model().modes_of(&self.x, &self.inputs);
        }
    }

    fn step(
        &mut self,
        req: &StepRequest,
        _: &mut (),
        _: &mut Log<'_>,
    ) -> Result<(), Fail<MultiError>> {
        let Some(run) = self.running.as_mut() else {
            return Err(CallError::Model(MultiError::NotInitialised).into());
        };
        let before: [f64; K] =
            std::array::from_fn(|i| self.z.get(1 + 3 * i).copied().unwrap_or(0.0));
        let res = run.advance_to(&self.inputs, req.from, req.to, req.stop, |_| ());
        let modes = res.map(|(m, _)| m).map_err(|e| CallError::StepFailed {
            from: req.from,
            to: req.to,
            error: MultiError::Solver(e),
        })?;
        let (x, _) = run.integrator.state_at(req.to);
        self.z = run.integrator.quadratures_at(req.to);
        (self.x, self.modes) = (x, modes);
        let h = req.to - req.from;
        for i in 0..K {
            let through = self.z.get(1 + 3 * i).copied().unwrap_or(0.0);
            let flow = self.circuit_flow_now(i);
            if let (Some(a), Some(b)) = (self.accounts.get_mut(i), before.get(i)) {
                a.step = (through - b) / h;
                a.handed += a.next * h;
                a.next = flow + (through - a.handed) / h;
            }
        }
        Ok(())
    }

    fn write_state(&self, w: &mut Writer) {
        crate::part_state::write(self, w);
    }

    fn read_state(r: &mut Reader<'_>, at: &Restore) -> Result<Self, StateError> {
        crate::part_state::read(r, at)
    }
}

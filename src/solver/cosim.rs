//! One co-simulation step, the same for every caller: `fmi2DoStep`, `simulation::run`, the
//! benches and the tests. Inputs are taken at the communication point; the solver moves back
//! there when they changed by more than round-off; it looks ahead past the target only while
//! the inputs are held; and a failure in that look-ahead is never charged to the step.

use super::integrator::{Integrator, Observed, SolverError, Stats};
use super::{Config, System};

/// A [`System`] driven by inputs that a master sets between steps.
pub trait Driven<const N: usize, const M: usize>: System<N, M> {
    type Inputs: Copy + PartialEq + std::fmt::Debug;

    /// The inputs held over the current step.
    fn inputs(&self) -> &Self::Inputs;

    fn set_inputs(&mut self, inputs: Self::Inputs);

    /// Whether `a` and `b` differ by more than round-off: only then must the solver move back
    /// to the communication point and start afresh.
    fn inputs_differ(a: &Self::Inputs, b: &Self::Inputs) -> bool;
}

/// A system with held inputs and its integrator: plain data, cloned for FMU states.
#[derive(Clone, Debug, PartialEq)]
pub struct CoSimulation<S, const N: usize, const M: usize>
where
    S: Driven<N, M>,
{
    pub system: S,
    pub integrator: Integrator<N, S::Mode>,
}

/// How a step was taken, for the solver log.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StepReport {
    /// the inputs changed: the solver started afresh at the communication point
    pub restarted: bool,
    /// the look-ahead past the target failed and the step was taken again up to the target
    pub retried: bool,
}

impl<S, const N: usize, const M: usize> CoSimulation<S, N, M>
where
    S: Driven<N, M>,
{
    pub fn new(system: S, config: Config, t0: f64, x0: [f64; N], mode: S::Mode) -> Self {
        CoSimulation {
            system,
            integrator: Integrator::new(config, t0, x0, mode),
        }
    }

    /// Advance from the communication point `from` to `target` with `inputs` held, never
    /// stepping beyond `stop`. Returns the state and mode at `target`; on failure the solver is
    /// back where it was before the call (its work counters keep the work done).
    ///
    /// `observe` sees each accepted segment and located event, and
    /// [`Observed::RolledBack`] when what it saw after a time never happened.
    pub fn step<O>(
        &mut self,
        inputs: &S::Inputs,
        from: f64,
        target: f64,
        stop: f64,
        mut observe: O,
    ) -> Result<([f64; N], S::Mode, StepReport), SolverError>
    where
        O: FnMut(Observed<'_, N, S::Mode>),
    {
        let mut report = StepReport::default();
        if S::inputs_differ(self.system.inputs(), inputs) {
            self.integrator.restart_at(from);
            observe(Observed::RolledBack(from));
            report.restarted = true;
        }
        if self.system.inputs() != inputs {
            self.system.set_inputs(*inputs);
        }
        // A master that changed the inputs here will most likely change them at the next
        // point too: a step past the target would be thrown away there.
        let limit = if report.restarted {
            target
        } else {
            stop.max(target)
        };
        if self.integrator.state.t >= target {
            return self.at_target(target).map(|(x, m)| (x, m, report));
        }
        let saved = self.integrator.state.clone();
        let first = self
            .integrator
            .advance(&self.system, target, limit, &mut observe)
            .and_then(|_| self.at_target(target));
        let outcome = match first {
            Err(_) if limit > target => {
                // The failure may lie in the look-ahead, past what the master asked for: take
                // the step again with the target as the limit.
                self.roll_back(&saved, &mut observe);
                report.retried = true;
                self.integrator
                    .advance(&self.system, target, target, &mut observe)
                    .and_then(|_| self.at_target(target))
            }
            other => other,
        };
        if outcome.is_err() {
            self.roll_back(&saved, &mut observe);
        }
        outcome.map(|(x, m)| (x, m, report))
    }

    /// The state at `target` (from the dense output when the solver stepped past it), checked.
    fn at_target(&self, target: f64) -> Result<([f64; N], S::Mode), SolverError> {
        let (x, mode) = self.integrator.state_at(target);
        self.system
            .check(&x)
            .map(|_| (x, mode))
            .map_err(|reason| SolverError::InvalidState { t: target, reason })
    }

    /// Back to `saved`, keeping the work counters of what was done since (less its events,
    /// which never happened).
    fn roll_back<O>(&mut self, saved: &super::IntegratorState<N, S::Mode>, observe: &mut O)
    where
        O: FnMut(Observed<'_, N, S::Mode>),
    {
        let work = self.integrator.state.stats;
        self.integrator.state = saved.clone();
        self.integrator.state.stats = Stats {
            events: saved.stats.events,
            ..work
        };
        observe(Observed::RolledBack(saved.t));
    }
}

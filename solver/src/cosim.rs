//! One co-simulation step, the same for every caller: `fmi2DoStep`, `simulation::run`, the
//! benches and the tests. Inputs are taken at the communication point; the solver moves back
//! there when they changed by more than round-off; it looks ahead past the target unless the
//! inputs change at every point; and a failure in that look-ahead is never charged to the
//! step.

use super::integrator::{Integrator, Observed, SolverError, Stats};
use super::{Config, System};

/// A [`System`] driven by inputs that a master sets between steps.
pub trait Driven<const N: usize, const M: usize, const Q: usize = 0>: System<N, M, Q> {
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
pub struct CoSimulation<S, const N: usize, const M: usize, const Q: usize = 0>
where
    S: Driven<N, M, Q>,
{
    pub system: S,
    pub integrator: Integrator<N, S::Mode, Q>,
    /// the inputs changed at the previous communication point too
    pub changing: bool,
}

/// How a step was taken, for the solver log.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StepReport {
    /// the inputs changed: the solver started afresh at the communication point
    pub restarted: bool,
    /// the look-ahead past the target failed and the step was taken again up to the target
    pub retried: bool,
}

impl<S, const N: usize, const M: usize, const Q: usize> CoSimulation<S, N, M, Q>
where
    S: Driven<N, M, Q>,
{
    pub fn new(system: S, config: Config, t0: f64, x0: [f64; N], mode: S::Mode) -> Self {
        CoSimulation {
            system,
            integrator: Integrator::new(config, t0, x0, mode),
            changing: false,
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
        observe: O,
    ) -> Result<([f64; N], S::Mode, StepReport), SolverError>
    where
        O: FnMut(Observed<'_, N, S::Mode, Q>),
    {
        self.advance(inputs, from, target, stop, observe, Self::at_target)
            .map(|((x, m), report)| (x, m, report))
    }

    /// [`CoSimulation::step`] without the state at `target`: only the mode there is returned,
    /// and the caller reads what it needs of the state from the integrator's dense output
    /// when it needs it (`Integrator::state_at`, `Integrator::component_at`), and checks it
    /// then. A communication point inside the last step then costs no interpolation.
    pub fn advance_to<O>(
        &mut self,
        inputs: &S::Inputs,
        from: f64,
        target: f64,
        stop: f64,
        observe: O,
    ) -> Result<(S::Mode, StepReport), SolverError>
    where
        O: FnMut(Observed<'_, N, S::Mode, Q>),
    {
        self.advance(inputs, from, target, stop, observe, |c, t| {
            Ok(c.integrator.mode_at(t))
        })
    }

    /// [`CoSimulation::advance_to`] for a target inside the last step, for a caller that
    /// knows the inputs it would hand over are those held and the target inside the last
    /// step's segment (`t0 <= target`, before both its end and where the solver stopped: the
    /// window the caller found when the solver last stepped): the mode at the target, as the
    /// general path answers it without a step, quadrature `k` there and the target's place in
    /// the segment ([`Segment::position`](super::integrator::Segment::position)), without
    /// looking again.
    #[inline(always)]
    pub fn idle_within(&mut self, target: f64, k: usize) -> Option<(S::Mode, f64, Option<f64>)> {
        let seg = self.integrator.last_segment()?;
        debug_assert!(
            self.integrator.segment_for(target).is_some(),
            "{target} s outside"
        );
        let s = seg.position(target);
        let found = (seg.mode, seg.quadrature_at_position(s, k)?, Some(s));
        self.changing = false;
        Some(found)
    }

    /// The step of [`CoSimulation::step`], ending in `finish` at the target: its failure
    /// takes the step again without the look-ahead, as a failure of the step does.
    fn advance<T, O>(
        &mut self,
        inputs: &S::Inputs,
        from: f64,
        target: f64,
        stop: f64,
        mut observe: O,
        finish: impl Fn(&Self, f64) -> Result<T, SolverError>,
    ) -> Result<(T, StepReport), SolverError>
    where
        O: FnMut(Observed<'_, N, S::Mode, Q>),
    {
        let mut report = StepReport::default();
        if self.system.inputs() != inputs {
            if S::inputs_differ(self.system.inputs(), inputs) {
                self.integrator.restart_at(from);
                observe(Observed::RolledBack(from));
                report.restarted = true;
            }
            self.system.set_inputs(*inputs);
        }
        // A master that changed the inputs at this point and the one before will most likely
        // change them at the next too: a step past the target would be thrown away there. A
        // single switch (a master holding its inputs between switches) keeps the look-ahead.
        // Real-time stepping never looks ahead: a step past the target would be work that
        // the frame pays for and the next input change may throw away.
        let limit = if self.integrator.config.real_time || (report.restarted && self.changing) {
            target
        } else {
            stop.max(target)
        };
        self.changing = report.restarted;
        if self.integrator.state.t >= target {
            return finish(self, target).map(|v| (v, report));
        }
        let saved = self.integrator.state.clone();
        // One budget for the whole call, the retry included: a call's work stays bounded by
        // `max_steps_per_call` attempts, not twice that.
        let mut attempts: u64 = 0;
        let first = self
            .integrator
            .advance_within(&self.system, target, limit, &mut attempts, &mut observe)
            .and_then(|_| finish(self, target));
        let outcome = match first {
            // A spent budget leaves nothing for a retry: the first failure says where it ran out.
            Err(e) if limit > target && !matches!(e, SolverError::TooManySteps { .. }) => {
                // The failure may lie in the look-ahead, past what the master asked for: take
                // the step again with the target as the limit.
                self.roll_back(&saved, &mut observe);
                report.retried = true;
                self.integrator
                    .advance_within(&self.system, target, target, &mut attempts, &mut observe)
                    .and_then(|_| finish(self, target))
            }
            other => other,
        };
        if outcome.is_err() {
            self.roll_back(&saved, &mut observe);
        }
        outcome.map(|v| (v, report))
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
    fn roll_back<O>(&mut self, saved: &super::IntegratorState<N, S::Mode, Q>, observe: &mut O)
    where
        O: FnMut(Observed<'_, N, S::Mode, Q>),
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::SolverError;

    /// `x' = u`, one located surface at `x = 1 + 1e-6`; with a chattering limit of 0 every
    /// event fails, so the look-ahead past `t = 1` fails where the step to 1 cannot.
    #[derive(Clone, Debug, PartialEq)]
    struct Line(f64);

    impl System<1, 1> for Line {
        type Mode = bool;
        fn rhs(&self, _: &[f64; 1], _: bool) -> [f64; 1] {
            [self.0]
        }
        fn rhs_and_jacobian(&self, x: &[f64; 1], m: bool) -> ([f64; 1], [[f64; 1]; 1]) {
            (self.rhs(x, m), [[0.0]])
        }
        fn indicators(&self, x: &[f64; 1]) -> [f64; 1] {
            [x[0] - (1.0 + 1e-6)]
        }
        fn mode_side(&self, m: bool, _: usize) -> bool {
            m
        }
        fn mode_after(&self, _: bool, _: usize, upward: bool) -> bool {
            upward
        }
        fn check(&self, _: &[f64; 1]) -> Result<(), String> {
            Ok(())
        }
        fn atol(&self, _: f64) -> [f64; 1] {
            [1e-9]
        }
    }

    impl Driven<1, 1> for Line {
        type Inputs = f64;
        fn inputs(&self) -> &f64 {
            &self.0
        }
        fn set_inputs(&mut self, u: f64) {
            self.0 = u;
        }
        fn inputs_differ(a: &f64, b: &f64) -> bool {
            a != b
        }
    }

    fn line() -> CoSimulation<Line, 1, 1> {
        let config = Config {
            max_chatter_events: 0,
            ..Config::default()
        };
        CoSimulation::new(Line(1.0), config, 0.0, [0.0], false)
    }

    #[test]
    fn a_failure_past_the_target_is_retaken_up_to_the_target() {
        let mut c = line();
        let mut rolled_back = Vec::new();
        let r = c.step(&1.0, 0.0, 1.0, 10.0, |o| {
            if let Observed::RolledBack(t) = o {
                rolled_back.push(t);
            }
        });
        assert!(r.is_ok(), "{r:?}");
        let Ok((x, mode, report)) = r else { return };
        assert!((x[0] - 1.0).abs() < 1e-12 && !mode, "{x:?} {mode}");
        assert!(report.retried && !report.restarted);
        assert_eq!(rolled_back, vec![0.0]);
        // A failure within the requested interval is the step's: Discard, solver back at 1 s.
        let r = c.step(&1.0, 1.0, 2.0, 10.0, |_| ());
        assert!(matches!(r, Err(SolverError::Chattering { .. })), "{r:?}");
        assert_eq!(c.integrator.state.t, 1.0);
        assert_eq!(c.integrator.state.stats.events, 0);
    }

    fn restarted<X>(r: &Result<X, SolverError>, report: impl Fn(&X) -> StepReport) -> bool {
        r.as_ref().is_ok_and(|x| report(x).restarted)
    }

    #[test]
    fn inputs_changing_at_every_point_restart_there_without_look_ahead() {
        let mut c = line();
        assert!(c.step(&1.0, 0.0, 0.5, 0.9, |_| ()).is_ok());
        // A single switch still looks ahead...
        let r = c.step(&0.5, 0.5, 0.6, 0.9, |_| ());
        assert!(restarted(&r, |x| x.2), "{r:?}");
        assert!(c.integrator.state.t > 0.6);
        // ...a second change in a row does not.
        let r = c.step(&0.25, 0.6, 0.7, 0.9, |_| ());
        assert!(restarted(&r, |x| x.2), "{r:?}");
        assert_eq!(c.integrator.state.t, 0.7);
        let Ok((x, _, _)) = r else { return };
        assert!((x[0] - 0.575).abs() < 1e-12, "{x:?}");
    }
}

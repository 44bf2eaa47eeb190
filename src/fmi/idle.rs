//! The quick path of a communication point: most points of a fine grid land inside the
//! solver's last step with the inputs held (the idle window), and most gets read a state or
//! two there. What makes them cheap lives here: the window, the per-call cache, and the reads
//! and steps that need no solver step.

use super::valve::{Running, Valve};
use crate::fmi::variables::Binding;
use crate::model::mode::Mode;
use crate::model::state::{State, NQ};
use crate::model::Evaluation;
use crate::simulation::valve::{Port, NZ};
use crate::solver::integrator::Segment;
use fmi_shell::model::{read_with_cache, StepRequest};

/// The targets `lo <= t < hi` of [`Valve::idle`]; empty unless the valve stepped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IdleWindow {
    lo: f64,
    hi: f64,
}

impl IdleWindow {
    pub const EMPTY: IdleWindow = IdleWindow {
        lo: f64::INFINITY,
        hi: f64::NEG_INFINITY,
    };

    /// The window of the running solver: its last step, up to where it stopped.
    pub(super) fn of(running: Option<&Running>) -> IdleWindow {
        running
            .and_then(|r| r.integrator.last_span())
            .map_or(IdleWindow::EMPTY, |(lo, hi)| IdleWindow { lo, hi })
    }

    #[inline(always)]
    pub(super) fn holds(&self, t: f64) -> bool {
        t >= self.lo && t < self.hi
    }
}

/// What one get call computes at most once: where the clock lies in the solver's last step
/// (when the state is read from there), the whole state at the clock (for a call of more
/// than `Cache::ALONE` values) and the model's evaluation there.
#[derive(Default)]
pub struct Cache<'a> {
    pub(super) at: Option<(&'a Segment<NQ, Mode, NZ>, f64)>,
    /// the call's states are interpolated component by component, not as the whole state
    pub(super) alone: bool,
    pub(super) x: Option<State>,
    pub(super) evaluation: Option<Evaluation<f64>>,
}

impl Cache<'_> {
    /// The most values a call reads with its states interpolated alone: a point that reads
    /// `p1` and `p2` costs two components, one that reads eleven values (temperatures among
    /// them, two states each) one state.
    pub(super) const ALONE: usize = 2;
}

impl Valve {
    /// The solver's last step and the clock's place in it, as the step to the clock left
    /// it (`None` when the state at the clock is not read from there).
    #[inline(always)]
    pub(super) fn place(&self) -> Option<(&Segment<NQ, Mode, NZ>, f64)> {
        let s = self.lazy_at?;
        self.running
            .as_ref()?
            .integrator
            .last_segment()
            .map(|seg| (seg, s))
    }

    /// State `q[k]` as [`Valve::state_value`] serves it, for one get call: a call of few
    /// values interpolates each component it reads alone, a call of more the whole state once.
    #[inline(always)]
    pub(super) fn state_read(&self, k: usize, cache: &mut Cache<'_>) -> Option<f64> {
        if cache.alone {
            return match cache.at {
                Some((seg, s)) => seg.component_at_position(s, k),
                None => self.state_value(k),
            };
        }
        if let Some(x) = &cache.x {
            return x.get(k).copied();
        }
        self.state_whole(k, cache)
    }

    #[inline(never)]
    pub(super) fn state_whole(&self, k: usize, cache: &mut Cache<'_>) -> Option<f64> {
        let x = match cache.at {
            Some((seg, s)) => seg.at_position(s),
            None if self.running.is_some() || self.exchange => self.x_now(),
            None => self.start_state(),
        };
        cache.x = Some(x);
        x.get(k).copied()
    }

    /// A state of a call of few values (a point's `p1` and `p2`) is interpolated straight
    /// from the solver's last step; from the first other value on, the call goes on with a
    /// cache, out of the way (the loop of states alone keeps to few registers).
    #[inline(always)]
    pub(super) fn read_point<'b>(
        &self,
        mut bindings: impl Iterator<Item = Option<&'b Binding>>,
        out: &mut [f64],
    ) -> bool {
        let place = self.place().filter(|_| out.len() <= Cache::ALONE);
        let Some((seg, s)) = place else {
            return read_with_cache(self, bindings, out);
        };
        for i in 0..out.len() {
            let v = match bindings.next() {
                Some(Some(Binding::State(k))) => seg.component_at_position(s, *k),
                Some(Some(b)) => {
                    let rest = std::iter::once(Some(b)).chain(bindings);
                    return out
                        .get_mut(i..)
                        .is_some_and(|out| read_with_cache(self, rest, out));
                }
                _ => None,
            };
            match (v, out.get_mut(i)) {
                (Some(v), Some(slot)) if v.is_finite() => *slot = v,
                _ => return false,
            }
        }
        true
    }

    /// Most points of a fine grid land inside the solver's last step with the inputs held:
    /// they cost the mode there and the port's accounting.
    #[inline(always)]
    pub(super) fn idle_to(&mut self, req: &StepRequest) -> bool {
        // Inside the window the clock is where the solver's step or the last idle one left
        // it (`lazy`), with the port's air there; a valve settled since takes the solver's path.
        if !self.idle.holds(req.to) || self.lazy.is_none() {
            return false;
        }
        debug_assert_eq!(self.lazy, Some(req.from));
        let port = Port::Circuit as usize;
        let Some((mode, through, at)) = self
            .running
            .as_mut()
            .and_then(|r| r.idle_within(req.to, port))
        else {
            return false;
        };
        let before = self.lazy_circuit;
        self.account(req, mode, before, (through, at));
        true
    }
}

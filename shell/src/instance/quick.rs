//! What the quick paths of a point may take ([`crate::ffi`] tries them first): found again after every call the whole way, and the set, step and get that need nothing else.

use super::{Instance, Quick};
use crate::call::Call;
use crate::model::Model;
use crate::status::Standard;

impl<M: Model> Instance<M> {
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
    pub(crate) fn holds_each(&self, vrs: &[u32], vals: &[f64]) -> bool {
        vrs.iter().zip(vals).all(|(vr, val)| self.holds(*vr, *val))
    }

    #[inline(always)]
    pub(crate) fn holds(&self, vr: u32, val: f64) -> bool {
        self.index.real(vr).is_some_and(|s| {
            // a value held is one admitted when it was set, finite: no check of its own
            u32::from(s.settable_in) & self.quick.set != 0 && self.core.model.holds(s.binding, val)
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
}

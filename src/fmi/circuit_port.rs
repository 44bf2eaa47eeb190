//! The circuit port's accounting between the valve and the circuit it feeds: the air through
//! the port at the clock, what each step handed over (`sigmaCircuitStep`), and what to hand
//! over next so that the circuit receives exactly the valve's air (`sigmaCircuitNext`).

use super::valve::Valve;
use crate::model::evaluate;
use crate::model::mode::Mode;
use crate::model::state::d;
use crate::simulation::valve::Port;
use fmi_shell::model::StepRequest;

impl Valve {
    /// The mass through the circuit port at the clock `from`: the step that moved the clock
    /// there interpolated it already.
    #[inline(always)]
    pub(super) fn circuit_at_clock(&self, from: f64) -> f64 {
        match self.lazy {
            Some(t) if t == from => self.lazy_circuit,
            _ => self.port_component(Port::Circuit).unwrap_or(0.0),
        }
    }

    /// After a step to `req.to` in `mode`: the state stays in the solver until a value is
    /// read (at the place `at` there), and the circuit port's accounting moves on from
    /// `before`, its air at the step's start, to `through`, at its end.
    #[inline(always)]
    pub(super) fn account(
        &mut self,
        req: &StepRequest,
        mode: Mode,
        before: f64,
        (through, at): (f64, Option<f64>),
    ) {
        let h = req.to - req.from;
        self.circuit_step = (through - before) / h;
        // What sigmaCircuitNext handed the circuit for this step, as read at its start.
        self.circuit_handed += self.circuit_next * h;
        (self.lazy, self.lazy_circuit, self.lazy_at) = (Some(req.to), through, at);
        self.mode = mode;
        // sigmaCircuitNext: the port's flow now, and the air the circuit was handed too
        // little so far, spread over the step
        self.circuit_next = self.port_flow_now() + (through - self.circuit_handed) / h;
    }

    /// The mass through the circuit port at `t` in the running solver (0 before it runs),
    /// and where `t` lies there.
    #[inline(always)]
    pub(super) fn port_in_solver(&self, t: f64) -> (f64, Option<f64>) {
        self.running
            .as_ref()
            .and_then(|r| {
                r.integrator
                    .quadrature_and_place_at(t, Port::Circuit as usize)
            })
            .unwrap_or((0.0, None))
    }

    /// The circuit port's flow at the FMU's clock with the inputs the solver holds: by flow
    /// the input itself (never the one `used_by` sets aside), with no evaluation on the
    /// step's path.
    #[inline(always)]
    pub(super) fn port_flow_now(&self) -> f64 {
        if self.params.port_by_pressure() {
            self.port_flow_by_pressure()
        } else {
            self.inputs.d[d::SIGMA_S]
        }
    }

    /// The circuit port's flow by pressure, at the clock with the inputs the solver holds.
    #[inline(never)]
    pub(super) fn port_flow_by_pressure(&self) -> f64 {
        let inputs = self.inputs.used_by(&self.params);
        let (x, mode) = self.current();
        evaluate(&self.params, &x, &inputs.d, inputs.u, mode).sigma_s
    }
}

//! The valve model as a [`System`] for the solver: inputs held, mode from located crossings.

use crate::model::equations::evaluate_with;
use crate::model::jacobian;
use crate::model::mode::Mode;
use crate::model::orifice::Gas;
use crate::model::params::Params;
use crate::model::scales;
use crate::model::state::{check_state, d, is_valid, Inputs, State, INPUTS, NQ};
use crate::model::surfaces::{self, N_LOCATED, SURFACES};
use crate::solver::{Driven, System};

/// The ports the valve accounts its mass through: the solver integrates the flow through each
/// since the start, as a quadrature.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Port {
    /// `sigmaC`, into the input chamber
    Supply,
    /// `sigmaS` (by flow) or the line's flow (by pressure), out of the output chamber into the
    /// brake circuit
    Circuit,
    /// `sigmaMVexh`, out of the control chamber through the magnet valve's exhaust
    Exhaust,
    /// `sigmaLeak`, out of the output chamber through the leak
    Leak,
}

impl Port {
    pub const ALL: [Port; 4] = [Port::Supply, Port::Circuit, Port::Exhaust, Port::Leak];
}

/// The solver's quadratures: the mass through each [`Port`], in that order.
pub const NZ: usize = Port::ALL.len();

/// The flows through the [`Port`]s: the derivatives of the masses through them (the
/// circuit's is the input `sigmaS` by flow, the line's by pressure: `e.sigma_s` either way).
#[inline(always)]
pub fn port_flows(e: &crate::model::Evaluation<f64>, inputs: &Inputs) -> [f64; NZ] {
    [
        inputs.d[d::SIGMA_C],
        e.sigma_s,
        e.sigma_mv_exh,
        e.sigma_leak,
    ]
}

/// The model with its parameters and the inputs held over the current interval.
#[derive(Clone, Debug, PartialEq)]
pub struct ValveSystem {
    pub params: Params,
    pub inputs: Inputs,
    /// the physical scale of each state ([`scales`]): its absolute tolerance is `rtol` times
    /// this
    scale: State,
    /// gas constants of `params`, computed once
    gas: Gas,
}

impl ValveSystem {
    pub fn new(params: Params, inputs: Inputs) -> Self {
        let scale = scales::scales(&params);
        ValveSystem {
            gas: Gas::new(params.kappa, params.R),
            params,
            inputs,
            scale,
        }
    }

    /// The physical scale of each state (what its absolute tolerance is `rtol` times).
    pub fn scales(&self) -> &State {
        &self.scale
    }

    /// The mode a state implies with the current inputs.
    pub fn mode_of(&self, x: &State) -> Mode {
        Mode::of_state(x, &self.inputs, &self.params)
    }
}

impl System<NQ, N_LOCATED, NZ> for ValveSystem {
    type Mode = Mode;

    fn rhs(&self, x: &State, mode: Mode) -> State {
        self.rhs_and_quadratures(x, mode).0
    }

    fn rhs_and_jacobian(&self, x: &State, mode: Mode) -> (State, [[f64; NQ]; NQ]) {
        jacobian::rhs_and_jacobian_with(
            &self.params,
            &self.gas,
            x,
            &self.inputs.d,
            self.inputs.u,
            mode,
        )
    }

    fn rhs_and_quadratures(&self, x: &State, mode: Mode) -> (State, [f64; NZ]) {
        let i = &self.inputs;
        let e = evaluate_with(&self.params, &self.gas, x, &i.d, i.u, mode);
        let flows = port_flows(&e, i);
        (e.dq, flows)
    }

    fn rhs_jacobian_and_quadratures(
        &self,
        x: &State,
        mode: Mode,
    ) -> (State, [[f64; NQ]; NQ], [f64; NZ], [[f64; NQ]; NZ]) {
        let i = &self.inputs;
        let (f, j, vents) =
            jacobian::rhs_jacobian_and_vents(&self.params, &self.gas, x, &i.d, i.u, mode);
        let [(circuit, d_circuit), (exh, d_exh), (leak, d_leak)] = vents;
        // The supply flow is an input, held: its gradient is zero (and so is the circuit
        // flow's by flow, where it is the input sigmaS).
        let flows = [i.d[d::SIGMA_C], circuit, exh, leak];
        (f, j, flows, [[0.0; NQ], d_circuit, d_exh, d_leak])
    }

    fn indicators(&self, x: &State) -> [f64; N_LOCATED] {
        surfaces::located_indicators(x, &self.params)
    }

    fn mode_side(&self, mode: Mode, k: usize) -> bool {
        surfaces::mode_side(mode, k)
    }

    fn mode_after(&self, mode: Mode, k: usize, upward: bool) -> Mode {
        surfaces::mode_after_crossing(mode, k, upward)
    }

    fn check(&self, x: &State) -> Result<(), String> {
        if is_valid(x, &self.params) {
            return Ok(());
        }
        check_state(x, &self.params).map_err(|e| e.0)
    }

    fn is_valid(&self, x: &State) -> bool {
        is_valid(x, &self.params)
    }

    fn atol(&self, rtol: f64) -> State {
        scales::atol(&self.scale, rtol)
    }

    fn surface_name(&self, k: usize) -> String {
        SURFACES
            .get(k)
            .map_or_else(|| format!("surface {k}"), |s| s.name.to_string())
    }
}

impl Driven<NQ, N_LOCATED, NZ> for ValveSystem {
    type Inputs = Inputs;

    fn inputs(&self) -> &Inputs {
        &self.inputs
    }

    fn set_inputs(&mut self, inputs: Inputs) {
        self.inputs = inputs;
    }

    /// Masters that interpolate a constant input (`w0*v + (1-w0)*v`) hand over values a few
    /// ulps apart at every step, and an input at 0 may arrive as 1e-18; moving the solver back
    /// for those would cost a restart per step and change nothing.
    fn inputs_differ(a: &Inputs, b: &Inputs) -> bool {
        let (a, b) = (a.values(), b.values());
        INPUTS
            .iter()
            .zip(a.iter().zip(b.iter()))
            .any(|(spec, (x, y))| {
                (x - y).abs()
                    > ROUND_OFF * x.abs().max(y.abs()).max(crate::model::state::nominal(spec))
            })
    }
}

/// Change of an input, relative to the larger of its values and its nominal, below which it
/// counts as round-off.
pub const ROUND_OFF: f64 = 1e-13;

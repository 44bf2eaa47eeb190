//! Directional, adjoint and output derivatives, everything checked before anything is written.

use super::{Instance, Outcome};
use crate::call::Call;
use crate::error::{CallError, Fail};
use crate::model::Model;
use crate::status::Status;
use crate::variable::{Causality, VarType};

impl<M: Model> Instance<M> {
    /// `fmi2GetRealOutputDerivatives`: Real outputs, order 1; everything is checked before
    /// anything is written.
    pub fn get_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Outcome<M> {
        for (vr, order) in vrs.iter().zip(orders) {
            let v = self.lookup(*vr, VarType::Real)?;
            if v.causality != Causality::Output {
                return Err(CallError::Argument(format!(
                    "{} is not an output: only outputs have output derivatives",
                    v.name
                ))
                .into());
            }
            if *order != 1 {
                return Err(CallError::Argument(format!(
                    "order {order} of {}: expected 1 (maxOutputDerivativeOrder=\"1\")",
                    v.name
                ))
                .into());
            }
        }
        let mut cache = self.core.model.cache(vrs.len());
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let v = self.lookup(*vr, VarType::Real)?;
            let d = self.core.model.output_derivative(v.binding, &mut cache);
            *slot = match d {
                Some(d) if d.is_finite() => d,
                _ => {
                    return Err(CallError::Argument(format!(
                        "the derivative of {} is not finite here",
                        v.name
                    ))
                    .into())
                }
            };
        }
        Ok(Status::Ok)
    }

    /// The bindings of a partial-derivative call: unknowns must be outputs or state
    /// derivatives, knowns inputs or continuous states (the states the derivatives name), as
    /// `ModelStructure` lists them, and the seed finite.
    #[allow(clippy::type_complexity)]
    pub(crate) fn partials(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> Result<(Vec<M::Binding>, Vec<M::Binding>), Fail<M::Error>> {
        let is_state = |name: &str| self.vars.iter().any(|v| v.derivative_of == Some(name));
        let mut u = Vec::with_capacity(unknowns.len());
        for vr in unknowns {
            let v = self.lookup(*vr, VarType::Real)?;
            if v.causality != Causality::Output && v.derivative_of.is_none() {
                return Err(CallError::Argument(format!(
                    "unknown {vr} ({}) is neither an output nor a state derivative: expected one of ModelStructure's outputs or derivatives",
                    v.name
                ))
                .into());
            }
            u.push(v.binding);
        }
        let mut k = Vec::with_capacity(knowns.len());
        for vr in knowns {
            let v = self.lookup(*vr, VarType::Real)?;
            if v.causality != Causality::Input && !is_state(v.name) {
                return Err(CallError::Argument(format!(
                    "known {vr} ({}) is neither an input nor a continuous state: expected a known of ModelStructure",
                    v.name
                ))
                .into());
            }
            k.push(v.binding);
        }
        if let Some((i, s)) = seed.iter().enumerate().find(|(_, s)| !s.is_finite()) {
            return Err(
                CallError::Argument(format!("seed[{i}] = {s}: expected a finite seed")).into(),
            );
        }
        Ok((u, k))
    }

    /// Refuse derivatives that are not finite at this point, naming the first.
    pub(crate) fn finite_partials(&self, refs: &[u32], out: &[f64]) -> Outcome<M> {
        if let Some((vr, x)) = refs.iter().zip(out.iter()).find(|(_, x)| !x.is_finite()) {
            return Err(CallError::Argument(format!(
                "the derivative of value reference {vr} is {x} here (the parameters or start values set so far do not give a finite value)"
            ))
            .into());
        }
        Ok(Status::Ok)
    }

    /// Directional derivatives `out = J seed` (`adjoint` false), or FMI 3.0's adjoint ones
    /// `out = J^T seed` (seed over the unknowns, out over the knowns), J the exact Jacobian of
    /// the unknowns by the knowns; everything is checked before anything is written. The
    /// adjoint takes J column by column, one directional derivative per known.
    pub fn get_partial_derivatives(
        &mut self,
        adjoint: bool,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Outcome<M> {
        let (call, flag) = if adjoint {
            (
                Call::GetAdjointDerivative,
                "providesAdjointDerivatives=\"false\"",
            )
        } else {
            (
                Call::GetDirectionalDerivative,
                "providesDirectionalDerivative=\"false\"",
            )
        };
        self.require(call)?;
        if !M::DIRECTIONAL_DERIVATIVES {
            return Err(CallError::Unsupported(flag).into());
        }
        let (u, k) = self.partials(unknowns, knowns, seed)?;
        if !adjoint {
            self.core.model.directional_derivative(&u, &k, seed, out);
            return self.finite_partials(unknowns, out);
        }
        let mut column = vec![0.0; u.len()];
        for (j, kj) in k.iter().enumerate() {
            let one = std::slice::from_ref(kj);
            self.core
                .model
                .directional_derivative(&u, one, &[1.0], &mut column);
            self.finite_partials(unknowns, &column)?;
            if let Some(o) = out.get_mut(j) {
                *o = column.iter().zip(seed).map(|(d, s)| d * s).sum();
            }
        }
        Ok(Status::Ok)
    }
}

//! The get and set calls of every type the whole way: references, phases, finiteness and domains checked.

use super::{Instance, Outcome};
use crate::call::Call;
use crate::error::{CallError, Fail};
use crate::model::Model;
use crate::status::{Standard, Status};
use crate::variable::{VarType, Variable};

impl<M: Model> Instance<M> {
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Outcome<M> {
        self.require(Call::GetReal)?;
        // FMI 2.0's calls look up the table only: the extra variables are FMI 3.0's.
        if self.standard == Standard::Fmi3 {
            return self.get_real_fmi3(vrs, out);
        }
        // An unknown reference ends the call with Error where it stands, as a value that is
        // not finite does (the values before it are written, as the Reference FMUs do): a
        // second pass over the references would cost a tenth of an importer's point.
        let mut cache = self.core.model.cache(vrs.len());
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            *slot = self.read_real(*vr, &mut cache)?;
        }
        Ok(Status::Ok)
    }

    /// The table's Real at `vr`, finite: never a NaN or infinity with OK.
    #[inline(always)]
    pub(crate) fn read_real(
        &self,
        vr: u32,
        cache: &mut M::Cache<'_>,
    ) -> Result<f64, Fail<M::Error>> {
        let Some(s) = self.index.real(vr) else {
            return Err(self.unknown(vr, VarType::Real));
        };
        let v = self.core.model.real(s.binding, cache);
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.not_finite(usize::from(s.row), v))
        }
    }

    /// Never a NaN or infinity with fmi2OK: the state or the parameters set so far (before
    /// initialisation checks them) do not give this value.
    #[cold]
    #[inline(never)]
    pub(crate) fn not_finite(&self, row: usize, value: f64) -> Fail<M::Error> {
        let name = self.vars.get(row).map_or("?", |v| v.name);
        CallError::Argument(format!(
            "{name} is {value} here (the parameters or start values set so far do not give a finite value; {} names what is wrong)",
            Call::ExitInitializationMode.name(self.standard)
        ))
        .into()
    }

    /// `fmi2GetInteger` (Integers and Enumerations), `fmi3GetInt32` (Integers): every
    /// reference is checked before any value is written.
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Outcome<M> {
        self.require(Call::GetInteger)?;
        self.get_discrete(VarType::Integer, vrs, out, |m, b, c| m.integer(b, c))
    }

    /// `fmi3GetInt64`: the Enumerations (FMI 3.0 gives them as 64-bit integers).
    pub fn get_enumeration(&mut self, vrs: &[u32], out: &mut [i64]) -> Outcome<M> {
        self.require(Call::GetInt64)?;
        let get = |m: &M, b, c: &mut M::Cache<'_>| i64::from(m.integer(b, c));
        self.get_discrete(VarType::Enumeration, vrs, out, get)
    }

    /// `fmi2GetBoolean`, `fmi3GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Outcome<M> {
        self.require(Call::GetBoolean)?;
        self.get_discrete(VarType::Boolean, vrs, out, |m, b, c| m.boolean(b, c))
    }

    pub(crate) fn get_discrete<T>(
        &self,
        ty: VarType,
        vrs: &[u32],
        out: &mut [T],
        get: impl Fn(&M, M::Binding, &mut M::Cache<'_>) -> T,
    ) -> Outcome<M> {
        for vr in vrs {
            self.discrete(*vr, ty)?;
        }
        let mut cache = self.core.model.cache(vrs.len());
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let v = self.discrete(*vr, ty)?;
            *slot = get(&self.core.model, v.binding, &mut cache);
        }
        Ok(Status::Ok)
    }

    /// The row of the variable at `vr` that the functions of `ty` read and set: FMI 2.0's
    /// Integer functions serve Integers and Enumerations, FMI 3.0's `Int32` functions
    /// Integers and its `Int64` ones Enumerations.
    pub(crate) fn discrete(
        &self,
        vr: u32,
        ty: VarType,
    ) -> Result<&Variable<M::Binding>, Fail<M::Error>> {
        let v = self.lookup(vr, ty)?;
        let fits = match (self.standard, ty) {
            (Standard::Fmi2, VarType::Integer) => v.ty.integer_like(),
            _ => v.ty == ty,
        };
        if fits {
            return Ok(v);
        }
        let functions = match v.ty {
            VarType::Enumeration => "fmi3GetInt64/fmi3SetInt64",
            _ => "fmi3GetInt32/fmi3SetInt32",
        };
        Err(CallError::Argument(format!(
            "{} (value reference {vr}) is {:?} {}: expected {:?}; it is read and set with {functions}",
            v.name,
            v.ty,
            v.declared.map_or("", |t| t.name),
            ty
        ))
        .into())
    }

    /// `fmi2SetInteger` (Integers and Enumerations), `fmi3SetInt32` (Integers).
    pub fn set_integer(&mut self, vrs: &[u32], vals: &[i32]) -> Outcome<M> {
        self.require(Call::SetInteger)?;
        let vals: Vec<i64> = vals.iter().map(|v| i64::from(*v)).collect();
        self.set_discrete(VarType::Integer, vrs, &vals)
    }

    /// `fmi3SetInt64`: the Enumerations.
    pub fn set_enumeration(&mut self, vrs: &[u32], vals: &[i64]) -> Outcome<M> {
        self.require(Call::SetInt64)?;
        self.set_discrete(VarType::Enumeration, vrs, vals)
    }

    /// `fmi2SetBoolean`, `fmi3SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], vals: &[bool]) -> Outcome<M> {
        self.require(Call::SetBoolean)?;
        let vals: Vec<i64> = vals.iter().map(|v| i64::from(*v)).collect();
        self.set_discrete(VarType::Boolean, vrs, &vals)
    }

    /// References, phases and types are checked before any value is written: a call with an
    /// error writes none. A value outside its variable's declared domain (`min`/`max`, an
    /// enumeration's items) is refused alone with Discard and the variable keeps its value,
    /// as a Real input's is.
    pub(crate) fn set_discrete(&mut self, ty: VarType, vrs: &[u32], vals: &[i64]) -> Outcome<M> {
        for vr in vrs {
            let v = self.discrete(*vr, ty)?;
            self.settable(v)?;
        }
        let mut refused = Vec::new();
        for (vr, val) in vrs.iter().zip(vals) {
            let v = self.discrete(*vr, ty)?;
            let b = v.binding;
            if let Some(why) = v.discrete_violation(*val) {
                refused.push(why);
                continue;
            }
            match (v.ty, i32::try_from(*val)) {
                (VarType::Boolean, _) => self.core.model.set_boolean(b, *val != 0),
                (_, Ok(x)) => self.core.model.set_integer(b, x),
                (_, Err(_)) => refused.push(format!(
                    "{} = {val} is outside the 32-bit range the FMU holds",
                    v.name
                )),
            }
        }
        if refused.is_empty() {
            Ok(Status::Ok)
        } else {
            Err(CallError::Refused {
                status: Status::Discard,
                reason: refused.join("; "),
            }
            .into())
        }
    }

    /// Values are checked before any is written: a call with an error writes none. A value the
    /// model does not admit (an input outside its domain) is refused alone with `fmi2Discard`
    /// and keeps its value.
    pub fn set_real(&mut self, vrs: &[u32], vals: &[f64]) -> Outcome<M> {
        self.require(Call::SetReal)?;
        let phase = self.core.phase.bit();
        // Every value is checked before any is written; the first that changes its variable
        // is where the writing starts (a master that sets held inputs writes nothing).
        let mut changes = None;
        for (i, (vr, val)) in vrs.iter().zip(vals.iter()).enumerate() {
            let Some(s) = self.index.real(*vr) else {
                return Err(self.unknown(*vr, VarType::Real));
            };
            if u32::from(s.settable_in) & phase == 0 || !val.is_finite() {
                return Err(self.not_settable(usize::from(s.row), *val));
            }
            if changes.is_none() && !self.core.model.holds(s.binding, *val) {
                changes = Some(i);
            }
        }
        let Some(from) = changes else {
            return Ok(Status::Ok);
        };
        let mut refused: Option<Vec<String>> = None;
        for (vr, val) in vrs.iter().zip(vals.iter()).skip(from) {
            let Some(s) = self.index.real(*vr) else {
                return Err(self.unknown(*vr, VarType::Real));
            };
            if let Err(why) = self.core.model.assign(s.binding, *val) {
                refused.get_or_insert_with(Vec::new).push(why);
            }
        }
        match refused {
            None => Ok(Status::Ok),
            Some(why) => Err(CallError::Refused {
                status: Status::Discard,
                reason: why.join("; "),
            }
            .into()),
        }
    }

    /// Why the row may not take `value` now: not settable in this phase, or not finite.
    #[cold]
    #[inline(never)]
    pub(crate) fn not_settable(&self, row: usize, value: f64) -> Fail<M::Error> {
        let Some(v) = self.vars.get(row) else {
            return CallError::Argument(format!("variable row {row} is not in the table")).into();
        };
        if let Err(e) = self.settable(v) {
            return e;
        }
        CallError::NotFinite {
            name: v.name,
            value,
        }
        .into()
    }

    /// `fmi2GetString`, `fmi2SetString` and FMI 3.0's getters and setters of types the shell
    /// has no variables of: every reference is unknown.
    pub fn no_such_values(&mut self, call: Call, vrs: &[u32]) -> Outcome<M> {
        self.require(call)?;
        match vrs.first() {
            None => Ok(Status::Ok),
            Some(vr) => Err(CallError::NoSuchVariables { vr: *vr }.into()),
        }
    }
}

//! The variable table every FMU of the shell declares: one row per variable with its value
//! reference, causality, variability, initial, start value, bounds, unit, description, and
//! where the model keeps its value (`binding`, the model's own key). The shell serves values
//! through it, packaging writes `modelDescription.xml` from it, and the GUID hashes it.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Local,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Discrete,
    Continuous,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    /// no `initial` attribute (inputs)
    Unset,
    Exact,
    Calculated,
}

/// A variable's base type. FMI 2.0 reads and sets an `Enumeration` with the Integer
/// functions; FMI 3.0 with `fmi3GetInt64`/`fmi3SetInt64`, and an `Integer` is its `Int32`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    Enumeration,
}

impl VarType {
    /// Read and set through the Integer functions of FMI 2.0 (`fmi2GetInteger`).
    pub fn integer_like(self) -> bool {
        matches!(self, VarType::Integer | VarType::Enumeration)
    }
}

/// An enumeration's type (`TypeDefinitions` in the model description) and its items: the
/// declaration's own, which knows nothing of FMI.
pub use model_fields::{EnumItem, EnumType};

/// One row of the table; `B` says where the model keeps the value.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable<B> {
    pub name: &'static str,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Initial,
    pub start: Option<f64>,
    /// declared bounds and nominal: the same ones the model's checks apply
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub nominal: Option<f64>,
    pub unit: &'static str,
    /// the unit tools show the value in (a `DisplayUnit` of `unit`)
    pub display_unit: Option<&'static str>,
    pub description: String,
    /// outputs and state derivatives: the knowns (inputs and continuous states) the value
    /// depends on directly (without integration), by name: `ModelStructure`'s dependencies
    pub depends_on: Vec<&'static str>,
    /// a state derivative: the name of its continuous state (`derivative=` in the XML)
    pub derivative_of: Option<&'static str>,
    /// an `Enumeration`'s type: its items are the values it may take
    pub declared: Option<&'static EnumType>,
    pub binding: B,
}

impl<B> Variable<B> {
    /// A row with no bounds, display unit or dependencies: the fields most rows leave empty.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        name: &'static str,
        vr: u32,
        ty: VarType,
        causality: Causality,
        variability: Variability,
        initial: Initial,
        start: Option<f64>,
        unit: &'static str,
        description: impl Into<String>,
        binding: B,
    ) -> Self {
        Variable {
            name,
            vr,
            ty,
            causality,
            variability,
            initial,
            start,
            min: None,
            max: None,
            nominal: None,
            unit,
            display_unit: None,
            description: description.into(),
            depends_on: Vec::new(),
            derivative_of: None,
            declared: None,
            binding,
        }
    }

    /// Why a value of an Integer, Boolean or Enumeration variable (as an `i64`; a Boolean 0
    /// or 1) lies outside the variable's declared domain (`min`/`max`, an enumeration's
    /// items), or `None`: the declaration's one rule, [`model_fields::Field::violation`].
    pub fn discrete_violation(&self, value: i64) -> Option<String> {
        self.domain().violation(value as f64)
    }

    /// The row's domain as a declared field: its role, type and bounds.
    fn domain(&self) -> model_fields::Field {
        use model_fields::{Field, Role, Type};
        let role = match self.causality {
            Causality::Parameter => Role::Parameter,
            Causality::Input => Role::Input,
            Causality::Output => Role::Output,
            Causality::Local => Role::Local,
        };
        let ty = match (self.ty, self.declared) {
            (VarType::Enumeration, Some(t)) => Type::Enumeration(t),
            (VarType::Boolean, _) => Type::Boolean,
            (VarType::Real, _) => Type::Real,
            (VarType::Integer | VarType::Enumeration, _) => Type::Integer,
        };
        let mut f = Field::new(role, self.name, self.unit, 0.0, "").of_type(ty);
        (f.min, f.max) = (self.min, self.max);
        f
    }
}

/// The kind of a Real row with a start value: its causality, variability and initial.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// a continuous input
    Input,
    /// a fixed parameter
    Parameter,
    /// a continuous output whose start value is set (a state)
    State,
}

impl<B> Variable<B> {
    /// A Real row of `kind` with its start value, and no bounds yet.
    pub fn real(
        kind: Kind,
        name: &'static str,
        vr: u32,
        start: f64,
        unit: &'static str,
        text: &str,
        b: B,
    ) -> Self {
        let (c, v, i) = match kind {
            Kind::Input => (Causality::Input, Variability::Continuous, Initial::Unset),
            Kind::Parameter => (Causality::Parameter, Variability::Fixed, Initial::Exact),
            Kind::State => (Causality::Output, Variability::Continuous, Initial::Exact),
        };
        Self::new(name, vr, VarType::Real, c, v, i, Some(start), unit, text, b)
    }

    /// A continuous Real output the model calculates.
    pub fn output(name: &'static str, vr: u32, unit: &'static str, text: &str, b: B) -> Self {
        let (c, v, i) = (
            Causality::Output,
            Variability::Continuous,
            Initial::Calculated,
        );
        Self::new(name, vr, VarType::Real, c, v, i, None, unit, text, b)
    }

    pub fn with_min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }

    pub fn with_nominal(mut self, nominal: f64) -> Self {
        self.nominal = Some(nominal);
        self
    }
}

/// The rows of a model's declaration ([`model_fields::declare!`]), in its order.
pub fn declared_rows<B: Copy>(rows: &[model_fields::Row<B>]) -> Vec<Variable<B>> {
    rows.iter()
        .map(|r| declared_row(&r.field, r.vr, r.binding))
        .collect()
}

/// The row of one declared value: field `f`, value reference `vr`, binding `binding`.
pub fn declared_row<B>(f: &model_fields::Field, vr: u32, binding: B) -> Variable<B> {
    use model_fields::Role;
    let kind = match f.role {
        Role::Input => Some(Kind::Input),
        Role::Parameter => Some(Kind::Parameter),
        Role::State => Some(Kind::State),
        Role::Output | Role::Local => None,
    };
    let (name, unit, text) = (f.name, f.unit, f.description);
    let mut row = match kind {
        Some(kind) => Variable::real(kind, name, vr, f.start, unit, text, binding),
        None => Variable::output(name, vr, unit, text, binding),
    };
    if f.role == Role::Local {
        row.causality = Causality::Local;
    }
    (row.min, row.max, row.nominal) = (f.min, f.max, f.nominal);
    row.display_unit = f.display_unit;
    row.depends_on = f.depends.iter().map(|s| s.name()).collect();
    if f.discrete && row.variability == Variability::Continuous {
        row.variability = Variability::Discrete;
    }
    (row.ty, row.declared) = match f.ty {
        model_fields::Type::Real => return row,
        model_fields::Type::Integer => (VarType::Integer, None),
        model_fields::Type::Boolean => (VarType::Boolean, None),
        model_fields::Type::Enumeration(t) => (VarType::Enumeration, Some(t)),
    };
    // A whole number, a truth or an item changes at events only, and has no unit.
    if row.variability == Variability::Continuous {
        row.variability = Variability::Discrete;
    }
    row.nominal = None;
    if row.ty != VarType::Integer {
        (row.min, row.max) = (None, None);
    }
    row
}

/// The accessors of [`Model`](crate::Model) for a model whose variables are declared with
/// [`model_fields::declare!`]: its rows, and every get and set by binding through
/// [`model_fields::Declared`] (an Integer is a whole `f64`, a Boolean 0 or 1). Invoked inside
/// `impl Model`, where it also names the binding and gives the model no per-call cache and
/// no memo; `after_set = path` names a function `fn(&mut Self, Self::Binding)` called after
/// each set.
#[macro_export]
macro_rules! declared_values {
    () => {
        $crate::declared_values!(after_set = |_: &mut Self, _: Self::Binding| {});
    };
    (after_set = $after:expr) => {
        type Binding = <Self as $crate::model_fields::Declared>::Binding;
        type Cache<'a> = ();
        type Memo = ();

        fn variables() -> Vec<$crate::Variable<Self::Binding>> {
            $crate::variable::declared_rows(&<Self as $crate::model_fields::Declared>::rows())
        }

        fn real(&self, b: Self::Binding, _: &mut Self::Cache<'_>) -> f64 {
            $crate::model_fields::Declared::value(self, b).unwrap_or(f64::NAN)
        }

        fn integer(&self, b: Self::Binding, _: &mut Self::Cache<'_>) -> i32 {
            $crate::model_fields::Declared::value(self, b).map_or(-1, |x| x as i32)
        }

        fn boolean(&self, b: Self::Binding, _: &mut Self::Cache<'_>) -> bool {
            $crate::model_fields::Declared::value(self, b).is_some_and(|x| x != 0.0)
        }

        fn admit(&self, b: Self::Binding, value: f64) -> Result<f64, String> {
            <Self as $crate::model_fields::Declared>::admit(b, value)
        }

        fn set_real(&mut self, b: Self::Binding, value: f64) {
            if $crate::model_fields::Declared::set_value(self, b, value) {
                ($after)(self, b);
            }
        }

        fn set_integer(&mut self, b: Self::Binding, value: i32) {
            self.set_real(b, f64::from(value));
        }

        fn set_boolean(&mut self, b: Self::Binding, value: bool) {
            self.set_real(b, f64::from(u8::from(value)));
        }
    };
}

/// The table as canonical text, one line per variable: what the GUID hashes.
pub fn canonical_text<B>(vars: &[Variable<B>]) -> String {
    let mut s = String::new();
    for v in vars {
        s.push_str(&format!(
            "{}|{}|{:?}|{:?}|{:?}|{:?}|{}|{}|{}|{}|{}|{}{}\n",
            v.vr,
            v.name,
            v.ty,
            v.causality,
            v.variability,
            v.initial,
            num(v.start),
            num(v.min),
            num(v.max),
            num(v.nominal),
            v.unit,
            v.description,
            // Only rows that have it: the others hash as before.
            v.derivative_of
                .map_or_else(String::new, |s| format!("|derivative of {s}"))
                + &v.declared.map_or_else(String::new, |t| format!(
                    "|{} = {{{}}}",
                    t.name,
                    t.listing()
                ))
        ));
    }
    s
}

fn num(x: Option<f64>) -> String {
    x.map_or_else(String::new, |x| format!("{x:e}"))
}

/// The GUID: SHA-256 of the canonical text, as a braced 8-4-4-4-12 hex string.
pub fn guid<B>(vars: &[Variable<B>]) -> String {
    use sha2::{Digest, Sha256};
    let h = Sha256::digest(canonical_text(vars).as_bytes());
    let hex: String = h.iter().take(16).map(|b| format!("{b:02x}")).collect();
    let part = |a: usize, b: usize| hex.get(a..b).unwrap_or_default();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        part(0, 8),
        part(8, 12),
        part(12, 16),
        part(16, 20),
        part(20, 32)
    )
}

/// FMI 3.0's independent variable `time` (exactly one is required): the FMU's clock, read
/// with `fmi3GetFloat64` at this value reference, which no variable table may use. FMI 2.0
/// descriptions do not list it.
pub const TIME_VR: u32 = 1_000_000_000;

/// FMI 3.0's event indicators are variables of the description: the `k`-th (from 0) of a
/// model-exchange FMU is `eventIndicator{k+1}` at value reference `INDICATOR_VR0 + k`, read
/// with `fmi3GetFloat64` where `fmi3GetEventIndicators` may be called.
pub const INDICATOR_VR0: u32 = 1_000_000_001;

/// The name of FMI 3.0's `k`-th event indicator (from 0).
pub fn indicator_name(k: usize) -> String {
    format!("eventIndicator{}", k + 1)
}

/// A variable as the get and set calls need it: where its value lives, its row in the
/// table (for messages), and the phases it may be set in (a bit per [`crate::call::Phase`]).
#[derive(Clone, Copy, Debug)]
pub struct Slot<B> {
    pub binding: B,
    pub row: u16,
    pub settable_in: u8,
}

/// Positions in the variable table by value reference, one dense table per namespace of the
/// functions (Real; Integer and Enumeration, which FMI 2.0 reads alike; Boolean): every get
/// and set looks up through it (the references are small and dense, so a table beats
/// hashing). An entry carries what a get or a set needs, so that the hot calls read one
/// entry and not the whole row.
pub struct VrIndex<B> {
    real: Vec<Option<Slot<B>>>,
    integer: Vec<Option<Slot<B>>>,
    boolean: Vec<Option<Slot<B>>>,
}

impl<B: Copy> VrIndex<B> {
    pub fn new(vars: &[Variable<B>]) -> Self {
        let mut ix = VrIndex {
            real: Vec::new(),
            integer: Vec::new(),
            boolean: Vec::new(),
        };
        for (i, v) in vars.iter().enumerate() {
            let at = v.vr as usize;
            let Ok(row) = u16::try_from(i) else {
                continue;
            };
            let table = match v.ty {
                VarType::Real => &mut ix.real,
                VarType::Integer | VarType::Enumeration => &mut ix.integer,
                VarType::Boolean => &mut ix.boolean,
            };
            if table.len() <= at {
                table.resize(at + 1, None);
            }
            if let Some(slot) = table.get_mut(at) {
                *slot = Some(Slot {
                    binding: v.binding,
                    row,
                    settable_in: crate::call::settable_phases(v.causality, v.initial),
                });
            }
        }
        ix
    }

    /// The row of the variable at `vr` among those read with the functions of `ty` (an
    /// Integer's and an Enumeration's alike).
    #[inline]
    pub fn get(&self, vr: u32, ty: VarType) -> Option<usize> {
        self.slot(vr, ty).map(|s| usize::from(s.row))
    }

    /// The slot at `vr` in the namespace of `ty`.
    #[inline]
    pub fn slot(&self, vr: u32, ty: VarType) -> Option<&Slot<B>> {
        let table = match ty {
            VarType::Real => &self.real,
            VarType::Integer | VarType::Enumeration => &self.integer,
            VarType::Boolean => &self.boolean,
        };
        table
            .get(usize::try_from(vr).ok()?)
            .and_then(Option::as_ref)
    }

    /// The Real at `vr`.
    #[inline(always)]
    pub fn real(&self, vr: u32) -> Option<&Slot<B>> {
        self.real.get(vr as usize).and_then(Option::as_ref)
    }
}

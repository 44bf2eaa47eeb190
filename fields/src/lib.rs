//! A model's named values declared once. [`fields!`] takes one list (field, role, name, unit,
//! start value, bounds, description) and makes the struct of named `f64` fields, its start
//! values, its metadata table [`Field`] and the positional access that tables and saved states
//! need (`get`, `set`, `to_array`, `from_array`): a model reads `self.params.p_cut_out` by
//! name, and the variable table, the start values and the state layout all follow the one
//! list, in its order. The crate knows nothing of FMI: the FMI layer makes variables of
//! [`Field`]s.

/// A value chosen from named items (an enumeration): its type's name, and each item's name,
/// value and meaning.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EnumType {
    pub name: &'static str,
    pub description: &'static str,
    pub items: &'static [EnumItem],
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EnumItem {
    pub name: &'static str,
    pub value: i32,
    pub description: &'static str,
}

impl EnumType {
    /// The item of value `value`.
    pub fn item(&self, value: i32) -> Option<&EnumItem> {
        self.items.iter().find(|i| i.value == value)
    }

    /// The items as `1 = flow, 2 = pressure`, for messages.
    pub fn listing(&self) -> String {
        let items: Vec<String> = self
            .items
            .iter()
            .map(|i| format!("{} = {}", i.value, i.name))
            .collect();
        items.join(", ")
    }
}

/// A unit as written after a number: " Pa", and nothing for a dimensionless value (made
/// only when a message is).
struct AfterNumber(&'static str);

impl std::fmt::Display for AfterNumber {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.0.is_empty() {
            Ok(())
        } else {
            write!(f, " {}", self.0)
        }
    }
}

/// What a value is to the model's user.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// set from outside at any time
    Input,
    /// set before the run, fixed during it
    Parameter,
    /// a state of the model, with a start value that may be set before the run
    State,
    /// computed by the model from its values, read from outside
    Output,
    /// computed by the model, shown for inspection
    Local,
}

/// A declared value as other declarations name it (`depends [Inputs::speed]`): a misspelt
/// symbol does not compile, where a misspelt name would be dropped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Symbol(pub &'static str);

impl Symbol {
    /// The name users see.
    pub const fn name(self) -> &'static str {
        self.0
    }
}

/// What kind of value a field holds. The struct keeps every value as an `f64` (a whole number,
/// or 0 and 1 for a Boolean, exactly): the tables, saved states and bound checks stay one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    Real,
    /// a whole number within the declared bounds
    Integer,
    /// 0 (false) or 1 (true)
    Boolean,
    /// the value of one of the type's items
    Enumeration(&'static EnumType),
}

/// One declared value: what a variable table needs of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Field {
    pub role: Role,
    pub ty: Type,
    /// the name users see (in the model description)
    pub name: &'static str,
    /// SI unit as written in the model description ("" = dimensionless)
    pub unit: &'static str,
    pub start: f64,
    /// declared bounds: the run refuses values outside them (see [`Field::violation`])
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// a lower bound the value must exceed (`min` is inclusive, as the model description's):
    /// checked, not declared
    pub above: Option<f64>,
    /// why the bounds are there, for messages
    pub why: Option<&'static str>,
    pub nominal: Option<f64>,
    /// the unit tools show the value in
    pub display_unit: Option<&'static str>,
    pub description: &'static str,
    /// an output's or a local's direct dependencies: the inputs and states it is computed from
    pub depends: &'static [Symbol],
    /// a Real value that changes at events only (a sampled output)
    pub discrete: bool,
}

impl Field {
    pub const fn new(
        role: Role,
        name: &'static str,
        unit: &'static str,
        start: f64,
        description: &'static str,
    ) -> Self {
        Field {
            role,
            ty: Type::Real,
            name,
            unit,
            start,
            min: None,
            max: None,
            above: None,
            why: None,
            nominal: None,
            display_unit: None,
            description,
            depends: &[],
            discrete: false,
        }
    }
    pub const fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    pub const fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }
    pub const fn above(mut self, bound: f64) -> Self {
        self.above = Some(bound);
        self
    }
    pub const fn why(mut self, why: &'static str) -> Self {
        self.why = Some(why);
        self
    }
    pub const fn nominal(mut self, nominal: f64) -> Self {
        self.nominal = Some(nominal);
        self
    }
    pub const fn display(mut self, unit: &'static str) -> Self {
        self.display_unit = Some(unit);
        self
    }
    pub const fn depends(mut self, on: &'static [Symbol]) -> Self {
        self.depends = on;
        self
    }
    pub const fn discrete(mut self, discrete: bool) -> Self {
        self.discrete = discrete;
        self
    }
    pub const fn of_type(mut self, ty: Type) -> Self {
        self.ty = ty;
        self
    }

    /// The value to take for the finite `value` set from outside: itself inside the declared
    /// bounds, the nearest bound within round-off of it (8 ulp of the larger of the bound
    /// and the nominal), or why not: what a set of an input answers.
    /// Nothing is allocated unless the value is refused: a set of an input in every
    /// communication point takes this path.
    #[inline]
    pub fn admit(&self, value: f64) -> Result<f64, String> {
        let round_off =
            |bound: f64| 8.0 * f64::EPSILON * self.nominal.unwrap_or(0.0).abs().max(bound.abs());
        match (self.min, self.max) {
            (Some(lo), _) if value < lo && lo - value <= round_off(lo) => Ok(lo),
            (Some(lo), _) if value < lo => Err(self.refusal(value, "below its minimum", lo)),
            (_, Some(hi)) if value > hi && value - hi <= round_off(hi) => Ok(hi),
            (_, Some(hi)) if value > hi => Err(self.refusal(value, "above its maximum", hi)),
            _ => Ok(value),
        }
    }

    #[cold]
    fn refusal(&self, value: f64, side: &str, bound: f64) -> String {
        let unit = AfterNumber(self.unit);
        let message = format!("{} = {value:e}{unit} is {side} {bound:e}{unit}", self.name);
        match self.why {
            Some(why) => format!("{message} ({why})"),
            None => message,
        }
    }

    /// Why `value` breaks the declared bounds, or `None`: NaN breaks every bound.
    pub fn violation(&self, value: f64) -> Option<String> {
        let (name, unit) = (self.name, AfterNumber(self.unit));
        let kind = match self.role {
            Role::Parameter => "parameter",
            Role::Input => "input",
            Role::State => "start value",
            Role::Output => "output",
            Role::Local => "local",
        };
        let broken = |bound: Option<f64>, holds: fn(std::cmp::Ordering) -> bool| {
            // NaN compares as neither: it breaks every bound
            bound.is_some_and(|b| value.partial_cmp(&b).is_none_or(|o| !holds(o)))
        };
        let bound = |side: &str, b: Option<f64>| {
            let b = b.unwrap_or(f64::NAN);
            format!("{kind} {name} = {value}{unit} must be {side} {b}{unit}")
        };
        let why = |message: String| match self.why {
            Some(why) => format!("{message} ({why})"),
            None => message,
        };
        if broken(self.min, |o| o.is_ge()) {
            return Some(why(bound(">=", self.min)));
        }
        if broken(self.above, |o| o.is_gt()) {
            return Some(why(bound(">", self.above)));
        }
        if broken(self.max, |o| o.is_le()) {
            return Some(why(bound("<=", self.max)));
        }
        match self.ty {
            Type::Real => (!value.is_finite())
                .then(|| why(format!("{kind} {name} = {value}{unit} must be finite"))),
            _ if value.fract() != 0.0 => Some(why(format!(
                "{kind} {name} = {value} must be a whole number"
            ))),
            Type::Integer => None,
            Type::Boolean => (value != 0.0 && value != 1.0)
                .then(|| format!("{kind} {name} = {value} must be 0 (false) or 1 (true)")),
            Type::Enumeration(t) => t.item(value as i32).is_none().then(|| {
                format!(
                    "{kind} {name} = {value} is no item of {}: expected one of {}",
                    t.name,
                    t.listing()
                )
            }),
        }
    }
}

/// Every value of `values` that breaks its field's bounds, as a message each.
pub fn violations(fields: &[Field], values: &[f64]) -> Vec<String> {
    fields
        .iter()
        .zip(values)
        .filter_map(|(f, v)| f.violation(*v))
        .collect()
}

/// Declare a struct of named `f64` values once:
///
/// ```
/// model_fields::fields! {
///     /// The governor's settings.
///     pub struct Governor {
///         cut_out: Parameter "pCutOut" "Pa" = 12.5e5, min 1e5, display "bar"
///             => "delivery pressure at which the governor unloads the compressor";
///         cut_in: Parameter "pCutIn" "Pa" = 11e5, min 1e5
///             => "delivery pressure at which it loads it again";
///         margin: Output "pMargin" "Pa" depends [Governor::cut_out]
///             => "how far below the cut-out the delivery is";
///     }
/// }
/// let g = Governor::start();
/// assert_eq!(g.cut_out, 12.5e5);
/// assert_eq!(Governor::FIELDS[1].name, "pCutIn");
/// assert_eq!(Governor::FIELDS[2].depends, [Governor::cut_out]);
/// assert_eq!(g.to_array(), [12.5e5, 11e5, 0.0]);
/// ```
///
/// Each line: the field, its [`Role`], its [`Type`] if not Real (`Integer`, `Boolean`,
/// `Enumeration(&TYPE)`), the name users see, the unit, `depends [..]` the symbols of the
/// values an output is computed from directly, `=` the start value (0 if left out), then any
/// of `min`, `max` (inclusive, declared), `above` (a lower bound to exceed: checked, not
/// declared), `why` (the bounds' reason, for messages), `nominal`, `display` (a display
/// unit), `discrete` (a Real that changes at events only), and `=>` the description. The order of the lines is the order of
/// [`Field`]s, of `to_array` and of saved states. Each field is also a [`Symbol`] of the
/// struct (`Governor::cut_out`), what other lines name it by.
#[macro_export]
macro_rules! fields {
    (
        $(#[$meta:meta])*
        $vis:vis struct $ty:ident {
            $(
                $(#[$fmeta:meta])*
                $field:ident : $role:ident $($kind:ident $(($enum:expr))?)? $name:literal
                    $unit:literal $(depends [$($dep:path),* $(,)?])? $(= $start:expr)?
                    $(, $attr:ident $val:expr)* => $text:literal;
            )+
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Debug, PartialEq)]
        $vis struct $ty {
            $( $(#[$fmeta])* pub $field: f64, )+
        }

        #[allow(dead_code, non_upper_case_globals, non_snake_case)]
        impl $ty {
            /// How many values.
            pub const LEN: usize = [$(stringify!($field)),+].len();

            $( pub const $field: $crate::Symbol = $crate::Symbol($name); )+

            /// The declared values, in declaration order.
            pub const FIELDS: [$crate::Field; Self::LEN] = [$(
                $crate::Field::new($crate::Role::$role, $name, $unit, $crate::start!($($start)?), $text)
                    $(.of_type($crate::Type::$kind $(($enum))?))?
                    $(.depends(&[$($dep),*]))?
                    $(.$attr($val))*
            ),+];

            /// The values at their start values.
            pub fn start() -> Self {
                $ty { $( $field: $crate::start!($($start)?), )+ }
            }

            /// The values in declaration order.
            pub fn to_array(&self) -> [f64; Self::LEN] {
                [$( self.$field ),+]
            }

            /// The struct of values in declaration order (a saved state's).
            pub fn from_array(values: [f64; Self::LEN]) -> Self {
                let [$( $field ),+] = values;
                $ty { $( $field ),+ }
            }

            /// Value `k` in declaration order; `None` past the end.
            pub fn get(&self, k: usize) -> Option<f64> {
                self.to_array().get(k).copied()
            }

            /// Set value `k`; false past the end.
            pub fn set(&mut self, k: usize, value: f64) -> bool {
                let mut slots = [$( &mut self.$field ),+];
                match slots.get_mut(k) {
                    Some(slot) => {
                        **slot = value;
                        true
                    }
                    None => false,
                }
            }

            /// Every value outside its declared bounds, as a message each.
            pub fn violations(&self) -> Vec<String> {
                $crate::violations(&Self::FIELDS, &self.to_array())
            }
        }

        impl Default for $ty {
            fn default() -> Self {
                Self::start()
            }
        }
    };
}

/// A declared start value, 0 where the line gives none (an output's).
#[doc(hidden)]
#[macro_export]
macro_rules! start {
    () => {
        0.0
    };
    ($start:expr) => {
        $start
    };
}

pub mod declare;
pub use declare::{Declared, Row};

#[cfg(test)]
mod tests {
    crate::fields! {
        /// Two values to test the declaration on.
        struct Pair {
            a: Input "alpha" "m" = 1.5, min 0.0, nominal 2.0 => "first";
            b: Parameter "beta" "Pa" = 3e5, min 1e5, max 9e5, display "bar" => "second";
            c: Parameter Integer "gamma" "" = 2.0, min 1.0, max 3.0 => "third";
            e: Input Boolean "eps" "" = 0.0 => "fourth";
            k: Parameter Enumeration(&KIND) "kind" "" = 1.0 => "fifth";
        }
    }

    const KIND: crate::EnumType = crate::EnumType {
        name: "Kind",
        description: "two kinds",
        items: &[
            crate::EnumItem {
                name: "one",
                value: 1,
                description: "the first",
            },
            crate::EnumItem {
                name: "five",
                value: 5,
                description: "the second",
            },
        ],
    };

    #[test]
    fn a_set_takes_values_inside_snaps_round_off_and_refuses_the_rest() {
        let a = Pair::FIELDS[0];
        assert_eq!(a.admit(1.0), Ok(1.0));
        assert_eq!(a.admit(-1e-16), Ok(0.0));
        assert_eq!(
            a.admit(-1e-3),
            Err("alpha = -1e-3 m is below its minimum 0e0 m".into())
        );
        let b = Pair::FIELDS[1];
        assert_eq!(
            b.admit(1e6),
            Err("beta = 1e6 Pa is above its maximum 9e5 Pa".into())
        );
        assert_eq!(b.admit(9e5 * (1.0 + f64::EPSILON)), Ok(9e5));
    }

    #[test]
    fn exclusive_bounds_reasons_and_finiteness_are_checked() {
        let f = crate::Field::new(crate::Role::Parameter, "V", "m3", 1.0, "a volume")
            .above(0.0)
            .max(10.0)
            .why("no real chamber is outside");
        assert_eq!(f.violation(1.0), None);
        assert_eq!(
            f.violation(0.0).as_deref(),
            Some("parameter V = 0 m3 must be > 0 m3 (no real chamber is outside)")
        );
        assert_eq!(
            f.violation(f64::NAN).as_deref(),
            Some("parameter V = NaN m3 must be > 0 m3 (no real chamber is outside)")
        );
        assert!(f
            .violation(11.0)
            .is_some_and(|m| m.contains("must be <= 10 m3")));
        let free = crate::Field::new(crate::Role::Parameter, "a", "rad", 0.0, "an angle");
        assert_eq!(free.violation(-3.0), None);
        assert_eq!(
            free.violation(f64::INFINITY).as_deref(),
            Some("parameter a = inf rad must be finite")
        );
    }

    #[test]
    fn whole_numbers_booleans_and_items_are_checked() {
        let mut p = Pair::start();
        assert_eq!(Pair::FIELDS[2].ty, crate::Type::Integer);
        assert_eq!(Pair::FIELDS[4].ty, crate::Type::Enumeration(&KIND));
        assert!(p.violations().is_empty(), "{:?}", p.violations());
        (p.c, p.e, p.k) = (2.5, 2.0, 3.0);
        assert_eq!(
            p.violations(),
            [
                "parameter gamma = 2.5 must be a whole number",
                "input eps = 2 must be 0 (false) or 1 (true)",
                "parameter kind = 3 is no item of Kind: expected one of 1 = one, 5 = five"
            ]
        );
        p.k = 5.0;
        assert_eq!(p.violations().len(), 2);
    }

    #[test]
    fn the_declaration_gives_struct_table_and_order() {
        let mut p = Pair::start();
        assert_eq!((p.a, p.b), (1.5, 3e5));
        assert_eq!(Pair::LEN, 5);
        assert_eq!(Pair::FIELDS[0].nominal, Some(2.0));
        assert_eq!(Pair::FIELDS[1].display_unit, Some("bar"));
        assert_eq!(Pair::FIELDS[1].max, Some(9e5));
        assert!(p.set(1, 4e5));
        assert!(!p.set(5, 0.0));
        assert_eq!(p.get(1), Some(4e5));
        assert_eq!(p.get(5), None);
        assert_eq!(Pair::from_array(p.to_array()), p);
        assert!(p.violations().is_empty());
        p.b = 1e6;
        p.a = f64::NAN;
        assert_eq!(
            p.violations(),
            [
                "input alpha = NaN m must be >= 0 m",
                "parameter beta = 1000000 Pa must be <= 900000 Pa"
            ]
        );
    }
}

//! A model's whole variable list declared once ([`declare!`](macro@crate::declare)): its groups of values (each a
//! [`fields!`](crate::fields) struct with the value reference of its first line), where the
//! model keeps each group or which of its methods computes it, and from that the binding of
//! every variable, its row, access by binding and the order of the values an FMU state holds.

use crate::{Field, Role};

/// One declared variable: its field, value reference and binding.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Row<B> {
    pub field: Field,
    pub vr: u32,
    pub binding: B,
}

/// What [`declare!`](macro@crate::declare) gives a model: its rows, and its values by binding.
pub trait Declared {
    type Binding: Copy;

    /// Every variable, in declaration order.
    fn rows() -> Vec<Row<Self::Binding>>;

    /// The field behind `b`.
    fn field(b: Self::Binding) -> Option<Field>;

    /// The value behind `b`, stored or computed.
    fn value(&self, b: Self::Binding) -> Option<f64>;

    /// Set a stored value; false for a computed one or a binding past its group.
    fn set_value(&mut self, b: Self::Binding, value: f64) -> bool;

    /// What a set of `b` to the finite `value` takes: an input's value inside its declared
    /// domain ([`Field::admit`]); the others are checked when the run starts.
    fn admit(b: Self::Binding, value: f64) -> Result<f64, String> {
        match Self::field(b) {
            Some(f) if f.role == Role::Input => f.admit(value),
            _ => Ok(value),
        }
    }
}

/// Declare every variable of a model once, in groups:
///
/// ```
/// model_fields::declare! {
///     /// Where each of the heater's variables lives.
///     Heater, pub enum Binding {
///         /// What drives it.
///         pub struct Inputs at 0 in (inputs) {
///             power: Input "P" "W" = 0.0, min 0.0 => "heating power";
///         }
///         /// What it gives.
///         pub struct Outputs at 1 from (outputs) {
///             rise: Output "dT" "K" depends [Inputs::power] => "temperature rise";
///         }
///         /// Its settings.
///         pub struct Params at 10 in (params) {
///             resistance: Parameter "Rth" "K/W" = 0.5, min 0.0 => "thermal resistance";
///         }
///     }
/// }
/// pub struct Heater { inputs: Inputs, params: Params }
/// impl Heater {
///     fn outputs(&self) -> Outputs {
///         Outputs { rise: self.inputs.power * self.params.resistance }
///     }
/// }
/// use model_fields::Declared;
/// let mut h = Heater { inputs: Inputs::start(), params: Params::start() };
/// assert!(h.set_value(Binding::Inputs(0), 100.0));
/// assert_eq!(h.value(Binding::Outputs(0)), Some(50.0));
/// assert!(!h.set_value(Binding::Outputs(0), 1.0));
/// let vrs: Vec<u32> = Heater::rows().iter().map(|r| r.vr).collect();
/// assert_eq!(vrs, [0, 1, 10]);
/// assert_eq!(h.stored(), [100.0, 0.5]);
/// ```
///
/// Each group: a [`fields!`](crate::fields) struct, `at` the value reference of its first
/// line (the others follow in order), and either `in (path)`, the model's field that holds it
/// (`in (system.params)`), or `from (method)`, the model's method that computes it. The
/// binding enum has a variant per group holding the line's position. The stored groups, in
/// declaration order, are the values an FMU state holds ([`stored`](#method.stored) and
/// `restore`); a model writes its other internals after them.
#[macro_export]
macro_rules! declare {
    (
        $(#[$meta:meta])*
        $model:ident, $vis:vis enum $binding:ident {
            $(
                $(#[$gmeta:meta])*
                $gvis:vis struct $group:ident at $vr:literal $how:ident $src:tt { $($body:tt)* }
            )+
        }
    ) => {
        $(
            $crate::fields! { $(#[$gmeta])* $gvis struct $group { $($body)* } }
        )+

        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        $vis enum $binding {
            $(
                #[doc = concat!("line `k` of [`", stringify!($group), "`]")]
                $group(usize),
            )+
        }

        impl $crate::Declared for $model {
            type Binding = $binding;

            fn rows() -> Vec<$crate::Row<$binding>> {
                let mut rows = Vec::new();
                $(
                    rows.extend($group::FIELDS.iter().zip(0u32..).map(|(field, k)| $crate::Row {
                        field: *field,
                        vr: $vr + k,
                        binding: $binding::$group(k as usize),
                    }));
                )+
                rows
            }

            fn field(b: $binding) -> Option<$crate::Field> {
                match b {
                    $( $binding::$group(k) => $group::FIELDS.get(k).copied(), )+
                }
            }

            fn value(&self, b: $binding) -> Option<f64> {
                match b {
                    $( $binding::$group(k) => $crate::group_get!(self, $how $src, k), )+
                }
            }

            fn set_value(&mut self, b: $binding, value: f64) -> bool {
                match b {
                    $( $binding::$group(k) => $crate::group_set!(self, $how $src, k, value), )+
                }
            }
        }

        #[allow(dead_code)]
        impl $model {
            /// How many values an FMU state holds of the declared ones.
            pub const STORED: usize = 0 $( + $crate::group_len!($how, $group) )+;

            /// The stored values, in declaration order.
            pub fn stored(&self) -> [f64; Self::STORED] {
                let mut out = [0.0; Self::STORED];
                let values = std::iter::empty()
                    $( .chain($crate::group_values!(self, $how $src)) )+;
                for (slot, x) in out.iter_mut().zip(values) {
                    *slot = x;
                }
                out
            }

            /// Put back what [`stored`](Self::stored) gave.
            pub fn restore(&mut self, values: [f64; Self::STORED]) {
                let mut values = values.into_iter();
                $( $crate::group_restore!(self, $how $src, $group, values); )+
            }
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! group_get {
    ($s:ident, in ($($p:ident).+), $k:ident) => {
        $s.$($p).+.get($k)
    };
    ($s:ident, from ($m:ident), $k:ident) => {
        $s.$m().get($k)
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! group_set {
    ($s:ident, in ($($p:ident).+), $k:ident, $v:ident) => {
        $s.$($p).+.set($k, $v)
    };
    ($s:ident, from ($m:ident), $k:ident, $v:ident) => {{
        let _ = ($k, $v);
        false
    }};
}

#[doc(hidden)]
#[macro_export]
macro_rules! group_len {
    (in, $group:ident) => {
        $group::LEN
    };
    (from, $group:ident) => {
        0
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! group_values {
    ($s:ident, in ($($p:ident).+)) => {
        $s.$($p).+.to_array()
    };
    ($s:ident, from ($m:ident)) => {
        [0.0f64; 0]
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! group_restore {
    ($s:ident, in ($($p:ident).+), $group:ident, $values:ident) => {
        for k in 0..$group::LEN {
            if let Some(x) = $values.next() {
                $s.$($p).+.set(k, x);
            }
        }
    };
    ($s:ident, from ($m:ident), $group:ident, $values:ident) => {};
}

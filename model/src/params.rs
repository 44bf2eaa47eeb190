//! The model parameters (MODEL.md "Variables", Table 1 of the paper plus the leak orifice, the
//! flow regularisation and the start temperatures) and their validation.
//!
//! The `parameters!` list below is the single place where a parameter's name, default, unit,
//! validity rule and description are written; the FMU's variable table and
//! `modelDescription.xml` are generated from it.

use serde::{Deserialize, Serialize};

/// What a parameter must satisfy on its own.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    /// finite and > 0
    Positive,
    /// finite and >= 0
    NonNegative,
    /// in (0, 1]
    Fraction,
    /// finite and > 1
    GreaterThanOne,
    /// finite
    Finite,
    /// a chamber volume a real valve can have: [1e-7, 10] m3 (0.1 cm3 to 10 L); smaller ones
    /// make the chamber's pressure dynamics so fast that a step would take minutes
    Volume,
    /// a moving body's mass a real valve can have: [1e-5, 10] kg
    BodyMass,
    /// how the circuit port is connected: 1 (by flow) or 2 (by pressure)
    PortKind,
}

impl Rule {
    pub fn holds(self, x: f64) -> bool {
        x.is_finite()
            && match self {
                Rule::Positive => x > 0.0,
                Rule::NonNegative => x >= 0.0,
                Rule::Fraction => x > 0.0 && x <= 1.0,
                Rule::GreaterThanOne => x > 1.0,
                Rule::Finite => true,
                Rule::Volume => (1e-7..=10.0).contains(&x),
                Rule::BodyMass => (1e-5..=10.0).contains(&x),
                Rule::PortKind => x == 1.0 || x == 2.0,
            }
    }

    /// The inclusive bounds the rule sets, for `modelDescription.xml` (an exclusive bound such
    /// as `> 0` is not declared: `min` is inclusive).
    pub fn bounds(self) -> (Option<f64>, Option<f64>) {
        match self {
            Rule::NonNegative => (Some(0.0), None),
            Rule::Fraction => (None, Some(1.0)),
            Rule::Volume => (Some(1e-7), Some(10.0)),
            Rule::BodyMass => (Some(1e-5), Some(10.0)),
            Rule::PortKind => (Some(1.0), Some(2.0)),
            Rule::Positive | Rule::GreaterThanOne | Rule::Finite => (None, None),
        }
    }

    pub fn text(self) -> &'static str {
        match self {
            Rule::Positive => "must be finite and > 0",
            Rule::NonNegative => "must be finite and >= 0",
            Rule::Fraction => "must lie in (0, 1]",
            Rule::GreaterThanOne => "must be finite and > 1",
            Rule::Finite => "must be finite",
            Rule::Volume => {
                "must lie in [1e-7, 10] m3 (0.1 cm3 to 10 L; no real valve chamber is outside)"
            }
            Rule::BodyMass => "must lie in [1e-5, 10] kg (no real valve body is outside)",
            Rule::PortKind => "must be 1 (the circuit port by flow: input sigmaS) or 2 (by pressure: input pCircuit through the line)",
        }
    }
}

/// One row of the parameter list.
#[derive(Clone, Copy, Debug)]
pub struct ParamSpec {
    pub name: &'static str,
    pub default: f64,
    /// unit as written in modelDescription.xml ("" = dimensionless)
    pub unit: &'static str,
    pub rule: Rule,
    pub description: &'static str,
}

macro_rules! parameters {
    ($( $field:ident = $default:expr, $unit:expr, $rule:ident, $desc:expr; )*) => {
        /// All parameters, by their MODEL.md names, in SI units.
        #[allow(non_snake_case)]
        #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
        pub struct Params { $( pub $field: f64, )* }

        /// The parameter list, in value-reference order.
        pub const PARAMETERS: &[ParamSpec] = &[ $( ParamSpec {
            name: stringify!($field), default: $default, unit: $unit, rule: Rule::$rule,
            description: $desc,
        }, )* ];

        impl Default for Params {
            fn default() -> Self { Params { $( $field: $default, )* } }
        }

        impl Params {
            /// The values in `PARAMETERS` order.
            pub fn to_array(&self) -> [f64; NP] { [ $( self.$field, )* ] }

            /// Mutable access in `PARAMETERS` order.
            pub fn slots_mut(&mut self) -> [&mut f64; NP] { [ $( &mut self.$field, )* ] }
        }
    };
}

parameters! {
    a1 = 0.0, "rad", Finite, "pressure distribution parameter 1 of the protection valve (cone angle at zero speed)";
    a2 = 0.0002, "rad.s/m", Finite, "pressure distribution parameter 2 of the protection valve (cone angle per gas speed)";
    A1 = 0.1, "m2", Positive, "heat-transfer surface of the input chamber";
    A2 = 0.01, "m2", Positive, "heat-transfer surface of the output chamber";
    A3 = 0.001, "m2", Positive, "heat-transfer surface of the control chamber";
    alphaMV = 0.7, "", Fraction, "contraction coefficient of the magnet valve ports";
    alphaPV = 0.8, "", Fraction, "contraction coefficient of the protection valve";
    cMV = 1100.0, "N/m", Positive, "stiffness of the magnet valve spring";
    cMVlim = 1e7, "N/m", Positive, "stiffness of the magnet valve stroke limiter";
    cPV = 15000.0, "N/m", Positive, "stiffness of the protection valve spring";
    cPVlim = 2.8e8, "N/m", Positive, "stiffness of the protection valve stroke limiter";
    d1 = 0.023, "m", Positive, "diameter of the protection valve piston";
    d2 = 0.012, "m", Positive, "valve seat diameter of the protection valve";
    dMB = 0.008, "m", Positive, "magnet valve body diameter";
    dMVin = 0.001, "m", Positive, "magnet valve inlet port diameter";
    dMVexh = 0.001, "m", Positive, "magnet valve exhaust port diameter";
    k1 = 100.0, "W/(m2.K)", NonNegative, "heat transfer coefficient of the input chamber";
    k2 = 100.0, "W/(m2.K)", NonNegative, "heat transfer coefficient of the output chamber";
    k3 = 100.0, "W/(m2.K)", NonNegative, "heat transfer coefficient of the control chamber";
    kMV = 10.0, "N.s/m", NonNegative, "damping coefficient of the magnet valve body";
    kPV = 50.0, "N.s/m", NonNegative, "damping coefficient of the protection valve piston";
    kappa = 1.4, "", GreaterThanOne, "adiabatic exponent of air";
    mMV = 0.002, "kg", BodyMass, "mass of the magnet valve body";
    mPV = 0.02, "kg", BodyMass, "mass of the protection valve piston";
    N = 2200.0, "", Positive, "number of solenoid turns";
    Rel = 30.0, "Ohm", Positive, "electric resistance of the solenoid (Table 1's R)";
    RMB = 1e4, "A/(V.s)", Positive, "magnetic resistance of the valve body";
    RMC1 = 1.9e7, "A/(V.s)", Positive, "magnetic resistance of air clearance 1";
    RMF = 1e4, "A/(V.s)", Positive, "magnetic resistance of the magnet valve frame";
    RMP = 1e4, "A/(V.s)", Positive, "magnetic resistance of the plug part";
    R = 287.14, "J/(kg.K)", Positive, "specific gas constant of air";
    V1 = 0.1, "m3", Volume, "input chamber volume";
    V2 = 0.001, "m3", Volume, "output chamber volume";
    V3 = 5e-6, "m3", Volume, "control chamber volume (with the magnet valve's inner volume, A8)";
    x0MV = 0.0025, "m", Positive, "spring preset stroke of the magnet valve (Table 1's x_MV0)";
    xMVmax = 0.0007, "m", Positive, "maximal magnet valve stroke (air gap when released)";
    x0PV = 0.0125, "m", Finite, "spring preset stroke of the protection valve (Table 1's x_PV0)";
    xPVmax = 0.0025, "m", Positive, "maximal piston stroke";
    alphaS = 0.8, "", Fraction, "contraction coefficient of the leak orifice (circuit defect, 4.1.2)";
    dS = 0.0, "m", NonNegative, "diameter of the leak orifice from the output chamber to the environment (0 = no leak)";
    dpLam = 100.0, "Pa", Positive, "pressure difference below which orifice flows are blended to a finite slope";
    T1_0 = 293.0, "K", Positive, "input chamber temperature at the start";
    T2_0 = 293.0, "K", Positive, "output chamber temperature at the start";
    T3_0 = 293.0, "K", Positive, "control chamber temperature at the start";
    circuitPort = 1.0, "", PortKind, "how the circuit port is connected (structural): 1 = by flow, the input sigmaS as in the paper; 2 = by pressure, the valve integrates the flow through the circuit line (dLine, alphaLine) from the output chamber to the input pCircuit itself (docs/model.md: beyond the paper)";
    dLine = 0.008, "m", Positive, "inner diameter of the circuit line's narrowest section (circuitPort = 2)";
    alphaLine = 0.8, "", Fraction, "contraction coefficient of the circuit line (circuitPort = 2)";
    zetaPVlim = 0.0, "", NonNegative, "damping ratio of the protection valve piston's contact with its stroke limiters (seat and upper stop; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaPVlim*sqrt(cPVlim*mPV)*vPV and never pulls; 0 = the paper's undamped limiter spring";
    zetaMVlim = 0.0, "", NonNegative, "damping ratio of the magnet valve body's contact with its stroke limiters (pulled in and released; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaMVlim*sqrt(cMVlim*mMV)*vMV and never pulls; 0 = the paper's undamped limiter spring";
}

/// Number of parameters.
pub const NP: usize = PARAMETERS.len();

/// Vacuum permeability, Vs/(Am) (a constant, not a parameter: MODEL.md errata).
pub const MU0: f64 = 4.0 * std::f64::consts::PI * 1e-7;

/// One broken rule: the parameter(s) it concerns and why.
#[derive(Clone, Debug, PartialEq)]
pub struct Violation {
    pub parameter: &'static str,
    pub message: String,
}

impl std::fmt::Display for Violation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl Params {
    /// The circuit port is connected by pressure (`circuitPort = 2`).
    #[inline]
    pub fn port_by_pressure(&self) -> bool {
        self.circuitPort == 2.0
    }

    /// Index of a parameter by name.
    pub fn index_of(name: &str) -> Option<usize> {
        PARAMETERS.iter().position(|p| p.name == name)
    }

    /// Set a parameter by name; false if there is no such parameter.
    pub fn set(&mut self, name: &str, value: f64) -> bool {
        match Self::index_of(name).and_then(|i| self.slots_mut().into_iter().nth(i)) {
            Some(slot) => {
                *slot = value;
                true
            }
            None => false,
        }
    }

    /// Get a parameter by name.
    pub fn get(&self, name: &str) -> Option<f64> {
        Self::index_of(name).and_then(|i| self.to_array().get(i).copied())
    }

    /// Every violated rule, each naming its parameter and the rule; empty when valid.
    pub fn validate(&self) -> Vec<Violation> {
        let mut out = Vec::new();
        for (spec, value) in PARAMETERS.iter().zip(self.to_array()) {
            if !spec.rule.holds(value) {
                out.push(Violation {
                    parameter: spec.name,
                    message: format!("parameter {} = {} {}", spec.name, value, spec.rule.text()),
                });
            }
        }
        // The relations between parameters; only meaningful on finite values.
        let mut relation = |ok: bool, parameter: &'static str, message: String| {
            if !ok {
                out.push(Violation { parameter, message });
            }
        };
        let finite = |xs: &[f64]| xs.iter().all(|x| x.is_finite());
        if finite(&[self.xMVmax, self.dMVin, self.dMVexh]) {
            relation(
                self.xMVmax > self.dMVin / 4.0 + self.dMVexh / 4.0,
                "xMVmax",
                format!(
                    "parameter xMVmax = {} must exceed dMVin/4 + dMVexh/4 = {} (assumption A7)",
                    self.xMVmax,
                    self.dMVin / 4.0 + self.dMVexh / 4.0
                ),
            );
        }
        if finite(&[self.x0MV, self.xMVmax]) {
            relation(
                self.x0MV > self.xMVmax,
                "x0MV",
                format!(
                    "parameter x0MV = {} must exceed xMVmax = {} (the spring must push the body open at full stroke)",
                    self.x0MV, self.xMVmax
                ),
            );
        }
        if finite(&[self.d1, self.d2]) {
            relation(
                self.d1 > self.d2,
                "d2",
                format!(
                    "parameter d2 = {} must be smaller than the piston diameter d1 = {}",
                    self.d2, self.d1
                ),
            );
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn np_matches_the_list() {
        assert_eq!(PARAMETERS.len(), NP);
    }

    #[test]
    fn defaults_pass() {
        assert!(Params::default().validate().is_empty());
    }
}

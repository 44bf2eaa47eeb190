//! The model parameters (MODEL.md "Variables", Table 1 of the paper plus the leak orifice, the
//! flow regularisation and the start temperatures) and their validation.
//!
//! The `fields!` list below is the single place where a parameter's name, default, unit,
//! domain and description are written; the FMU's variable rows and `modelDescription.xml`
//! are made from it.

use serde::{Deserialize, Serialize};

model_fields::fields! {
    /// All parameters, by their MODEL.md names, in SI units, in value-reference order: each
    /// line its name, unit, default, domain and description (the FMU's rows and
    /// `modelDescription.xml` are made from it). Every value must be finite; `above` is a
    /// bound to exceed (undeclared: the model description's `min` is inclusive).
    #[allow(non_snake_case)]
    #[derive(Serialize, Deserialize)]
    pub struct Params {
        a1: Parameter "a1" "rad" = 0.0
            => "pressure distribution parameter 1 of the protection valve (cone angle at zero speed)";
        a2: Parameter "a2" "rad.s/m" = 0.0002
            => "pressure distribution parameter 2 of the protection valve (cone angle per gas speed)";
        A1: Parameter "A1" "m2" = 0.1, above 0.0
            => "heat-transfer surface of the input chamber";
        A2: Parameter "A2" "m2" = 0.01, above 0.0
            => "heat-transfer surface of the output chamber";
        A3: Parameter "A3" "m2" = 0.001, above 0.0
            => "heat-transfer surface of the control chamber";
        alphaMV: Parameter "alphaMV" "" = 0.7, above 0.0, max 1.0
            => "contraction coefficient of the magnet valve ports";
        alphaPV: Parameter "alphaPV" "" = 0.8, above 0.0, max 1.0
            => "contraction coefficient of the protection valve";
        cMV: Parameter "cMV" "N/m" = 1100.0, above 0.0
            => "stiffness of the magnet valve spring";
        cMVlim: Parameter "cMVlim" "N/m" = 1e7, above 0.0
            => "stiffness of the magnet valve stroke limiter";
        cPV: Parameter "cPV" "N/m" = 15000.0, above 0.0
            => "stiffness of the protection valve spring";
        cPVlim: Parameter "cPVlim" "N/m" = 2.8e8, above 0.0
            => "stiffness of the protection valve stroke limiter";
        d1: Parameter "d1" "m" = 0.023, above 0.0
            => "diameter of the protection valve piston";
        d2: Parameter "d2" "m" = 0.012, above 0.0
            => "valve seat diameter of the protection valve";
        dMB: Parameter "dMB" "m" = 0.008, above 0.0
            => "magnet valve body diameter";
        dMVin: Parameter "dMVin" "m" = 0.001, above 0.0
            => "magnet valve inlet port diameter";
        dMVexh: Parameter "dMVexh" "m" = 0.001, above 0.0
            => "magnet valve exhaust port diameter";
        k1: Parameter "k1" "W/(m2.K)" = 100.0, min 0.0
            => "heat transfer coefficient of the input chamber";
        k2: Parameter "k2" "W/(m2.K)" = 100.0, min 0.0
            => "heat transfer coefficient of the output chamber";
        k3: Parameter "k3" "W/(m2.K)" = 100.0, min 0.0
            => "heat transfer coefficient of the control chamber";
        kMV: Parameter "kMV" "N.s/m" = 10.0, min 0.0
            => "damping coefficient of the magnet valve body";
        kPV: Parameter "kPV" "N.s/m" = 50.0, min 0.0
            => "damping coefficient of the protection valve piston";
        kappa: Parameter "kappa" "" = 1.4, above 1.0
            => "adiabatic exponent of air";
        mMV: Parameter "mMV" "kg" = 0.002, min 1e-5, max 10.0, why BODY_MASS
            => "mass of the magnet valve body";
        mPV: Parameter "mPV" "kg" = 0.02, min 1e-5, max 10.0, why BODY_MASS
            => "mass of the protection valve piston";
        N: Parameter "N" "" = 2200.0, above 0.0
            => "number of solenoid turns";
        Rel: Parameter "Rel" "Ohm" = 30.0, above 0.0
            => "electric resistance of the solenoid (Table 1's R)";
        RMB: Parameter "RMB" "A/(V.s)" = 1e4, above 0.0
            => "magnetic resistance of the valve body";
        RMC1: Parameter "RMC1" "A/(V.s)" = 1.9e7, above 0.0
            => "magnetic resistance of air clearance 1";
        RMF: Parameter "RMF" "A/(V.s)" = 1e4, above 0.0
            => "magnetic resistance of the magnet valve frame";
        RMP: Parameter "RMP" "A/(V.s)" = 1e4, above 0.0
            => "magnetic resistance of the plug part";
        R: Parameter "R" "J/(kg.K)" = 287.14, above 0.0
            => "specific gas constant of air";
        V1: Parameter "V1" "m3" = 0.1, min 1e-7, max 10.0, why VOLUME
            => "input chamber volume";
        V2: Parameter "V2" "m3" = 0.001, min 1e-7, max 10.0, why VOLUME
            => "output chamber volume";
        V3: Parameter "V3" "m3" = 5e-6, min 1e-7, max 10.0, why VOLUME
            => "control chamber volume (with the magnet valve's inner volume, A8)";
        x0MV: Parameter "x0MV" "m" = 0.0025, above 0.0
            => "spring preset stroke of the magnet valve (Table 1's x_MV0)";
        xMVmax: Parameter "xMVmax" "m" = 0.0007, above 0.0
            => "maximal magnet valve stroke (air gap when released)";
        x0PV: Parameter "x0PV" "m" = 0.0125
            => "spring preset stroke of the protection valve (Table 1's x_PV0)";
        xPVmax: Parameter "xPVmax" "m" = 0.0025, above 0.0
            => "maximal piston stroke";
        alphaS: Parameter "alphaS" "" = 0.8, above 0.0, max 1.0
            => "contraction coefficient of the leak orifice (circuit defect, 4.1.2)";
        dS: Parameter "dS" "m" = 0.0, min 0.0
            => "diameter of the leak orifice from the output chamber to the environment (0 = no leak)";
        dpLam: Parameter "dpLam" "Pa" = 100.0, above 0.0
            => "pressure difference below which orifice flows are blended to a finite slope";
        T1_0: Parameter "T1_0" "K" = 293.0, above 0.0
            => "input chamber temperature at the start";
        T2_0: Parameter "T2_0" "K" = 293.0, above 0.0
            => "output chamber temperature at the start";
        T3_0: Parameter "T3_0" "K" = 293.0, above 0.0
            => "control chamber temperature at the start";
        circuitPort: Parameter Integer "circuitPort" "" = 1.0, min 1.0, max 2.0, why PORT_KIND
            => "how the circuit port is connected (structural): 1 = by flow, the input sigmaS as in the paper; 2 = by pressure, the valve integrates the flow through the circuit line (dLine, alphaLine) from the output chamber to the input pCircuit itself (docs/model.md: beyond the paper)";
        dLine: Parameter "dLine" "m" = 0.008, above 0.0
            => "inner diameter of the circuit line's narrowest section (circuitPort = 2)";
        alphaLine: Parameter "alphaLine" "" = 0.8, above 0.0, max 1.0
            => "contraction coefficient of the circuit line (circuitPort = 2)";
        zetaPVlim: Parameter "zetaPVlim" "" = 0.0, min 0.0
            => "damping ratio of the protection valve piston's contact with its stroke limiters (seat and upper stop; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaPVlim*sqrt(cPVlim*mPV)*vPV and never pulls; 0 = the paper's undamped limiter spring";
        zetaMVlim: Parameter "zetaMVlim" "" = 0.0, min 0.0
            => "damping ratio of the magnet valve body's contact with its stroke limiters (pulled in and released; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaMVlim*sqrt(cMVlim*mMV)*vMV and never pulls; 0 = the paper's undamped limiter spring";
    }
}

/// Why the chamber volumes are bounded.
// (a smaller one makes the chamber's pressure dynamics so fast that a step takes minutes)
const VOLUME: &str = "0.1 cm3 to 10 L: no real valve chamber is outside";
/// Why the moving bodies' masses are bounded.
const BODY_MASS: &str = "no real valve body is outside";
/// What the circuit port's kinds are.
const PORT_KIND: &str =
    "1: the circuit port by flow, input sigmaS; 2: by pressure, input pCircuit through the line";

/// Number of parameters.
pub const NP: usize = Params::LEN;

/// The parameters' declared domains and texts, in value-reference order.
pub static PARAMETERS: [model_fields::Field; NP] = Params::FIELDS;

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
    pub fn set_named(&mut self, name: &str, value: f64) -> bool {
        Self::index_of(name).is_some_and(|k| self.set(k, value))
    }

    /// Get a parameter by name.
    pub fn get_named(&self, name: &str) -> Option<f64> {
        Self::index_of(name).and_then(|k| self.get(k))
    }

    /// Every broken domain and relation, each naming its parameter and why; empty when valid.
    pub fn validate(&self) -> Vec<Violation> {
        let mut out: Vec<Violation> = PARAMETERS
            .iter()
            .zip(self.to_array())
            .filter_map(|(f, value)| {
                let message = f.violation(value)?;
                Some(Violation {
                    parameter: f.name,
                    message,
                })
            })
            .collect();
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

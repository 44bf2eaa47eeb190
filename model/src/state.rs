//! State, disturbance and input vectors in the paper's order (37)-(39), and the physical
//! validity check the solver and the FMU apply to a state.

use super::params::Params;
use model_fields::{Field, Role};

/// Number of states.
pub const NQ: usize = 11;
/// Number of disturbances: the paper's six (38), then the circuit pressure of the pressure
/// port (an extension, docs/model.md).
pub const ND: usize = 7;

/// Indices into the state vector `q = [m1, p1, m2, p2, m3, p3, xPV, vPV, xMV, vMV, I]` (37).
pub mod q {
    pub const M1: usize = 0;
    pub const P1: usize = 1;
    pub const M2: usize = 2;
    pub const P2: usize = 3;
    pub const M3: usize = 4;
    pub const P3: usize = 5;
    pub const XPV: usize = 6;
    pub const VPV: usize = 7;
    pub const XMV: usize = 8;
    pub const VMV: usize = 9;
    pub const I: usize = 10;
    /// The states' names, in the order of (37): [`STATES`](super::STATES)' own.
    pub const NAMES: [&str; super::NQ] = {
        let mut names = [""; super::NQ];
        let mut k = 0;
        while k < super::NQ {
            // const evaluation: an index out of range fails the build
            #[allow(clippy::indexing_slicing)]
            {
                names[k] = super::STATES[k].field.name;
            }
            k += 1;
        }
        names
    };
}

/// A state of (37) as users see it: its declaration (name, unit, description; its start
/// value follows from the parameters, [`start_with`]) and its time derivative's.
#[derive(Clone, Copy, Debug)]
pub struct StateSpec {
    pub field: Field,
    pub derivative: Field,
}

const fn state(
    name: &'static str,
    unit: &'static str,
    derivative: &'static str,
    derivative_unit: &'static str,
    description: &'static str,
) -> StateSpec {
    StateSpec {
        field: Field::new(Role::State, name, unit, 0.0, description),
        derivative: Field::new(Role::Local, derivative, derivative_unit, 0.0, ""),
    }
}

/// The states in the order of (37).
pub const STATES: [StateSpec; NQ] = [
    state(
        "m1",
        "kg",
        "der(m1)",
        "kg/s",
        "gas mass in the input chamber; at the start p1*V1/(R*T1_0)",
    ),
    state("p1", "Pa", "der(p1)", "Pa/s", "input chamber pressure"),
    state(
        "m2",
        "kg",
        "der(m2)",
        "kg/s",
        "gas mass in the output chamber; at the start p2*V2/(R*T2_0)",
    ),
    state("p2", "Pa", "der(p2)", "Pa/s", "output chamber pressure"),
    state(
        "m3",
        "kg",
        "der(m3)",
        "kg/s",
        "gas mass in the control chamber; at the start p3*V3/(R*T3_0)",
    ),
    state("p3", "Pa", "der(p3)", "Pa/s", "control chamber pressure"),
    state(
        "xPV",
        "m",
        "der(xPV)",
        "m/s",
        "protection valve piston stroke (0 = seated, xPVmax = full opening)",
    ),
    state(
        "vPV",
        "m/s",
        "der(vPV)",
        "m/s2",
        "protection valve piston speed",
    ),
    state(
        "xMV",
        "m",
        "der(xMV)",
        "m/s",
        "magnet valve air gap (0 = pulled in: inlet open, exhaust shut; xMVmax = released)",
    ),
    state("vMV", "m/s", "der(vMV)", "m/s2", "magnet valve body speed"),
    state("I", "A", "der(I)", "A/s", "solenoid current"),
];

/// Indices into the disturbance vector `d = [sigmaC, TC, sigmaS, TS, Tenv, penv]` (38) and
/// `pCircuit`, the pressure at the far end of the circuit line (`circuitPort = 2`).
pub mod d {
    pub const SIGMA_C: usize = 0;
    pub const TC: usize = 1;
    pub const SIGMA_S: usize = 2;
    pub const TS: usize = 3;
    pub const TENV: usize = 4;
    pub const PENV: usize = 5;
    pub const P_CIRCUIT: usize = 6;
}

pub type State = [f64; NQ];
pub type Disturbance = [f64; ND];

/// The inputs held over a step: disturbances `d` and the solenoid voltage `U` (39).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Inputs {
    pub d: Disturbance,
    pub u: f64,
}

impl Default for Inputs {
    /// The paper's fill-up disturbances (59) with the magnet valve off: the start values of
    /// [`INPUTS`].
    fn default() -> Self {
        let mut i = Inputs {
            d: [0.0; ND],
            u: 0.0,
        };
        for (k, spec) in INPUTS.iter().enumerate() {
            i.set(k, spec.start);
        }
        i
    }
}

impl Inputs {
    /// Input `k` in [`INPUTS`] order (the disturbances, then `U`).
    #[inline]
    pub fn get(&self, k: usize) -> Option<f64> {
        if k == NI - 1 {
            Some(self.u)
        } else {
            self.d.get(k).copied()
        }
    }

    #[inline]
    pub fn set(&mut self, k: usize, v: f64) {
        if k == NI - 1 {
            self.u = v;
        } else if let Some(slot) = self.d.get_mut(k) {
            *slot = v;
        }
    }

    /// These inputs with the one the kind of circuit port ignores at its start value (`sigmaS`
    /// by pressure, `pCircuit` by flow): what the solver is handed, so that a master writing
    /// the unused input does not restart it.
    pub fn used_by(&self, p: &Params) -> Inputs {
        let mut i = *self;
        let unused = if p.port_by_pressure() {
            d::SIGMA_S
        } else {
            d::P_CIRCUIT
        };
        if let (Some(slot), Some(spec)) = (i.d.get_mut(unused), INPUTS.get(unused)) {
            *slot = spec.start;
        }
        i
    }

    pub fn values(&self) -> [f64; NI] {
        let mut a = [0.0; NI];
        let (d, u) = a.split_at_mut(ND);
        d.copy_from_slice(&self.d);
        if let [slot] = u {
            *slot = self.u;
        }
        a
    }
}

/// Number of inputs: the disturbances and the voltage.
pub const NI: usize = ND + 1;

/// The inputs of the FMU in the order of (38) and (39), each with its domain: the one place
/// where an input's name, unit, start value, bounds, nominal (the scale of round-off and of
/// the solver's restart rule) and the bounds' reason are written. `modelDescription.xml`
/// declares them, a set and the start check enforce them ([`Field::admit`]).
pub static INPUTS: [Field; NI] = [
    Field::new(Role::Input, "sigmaC", "kg/s", 0.01, "compressor flow into the input chamber (>= 0, assumption A6)")
        .min(0.0)
        .nominal(0.01)
        .why("the compressor only delivers (assumption A6)"),
    Field::new(Role::Input, "TC", "K", 293.0, "temperature of the compressor flow")
        .min(1.0)
        .max(1e4)
        .nominal(293.0)
        .why(GAS_TEMPERATURE),
    Field::new(Role::Input, "sigmaS", "kg/s", 0.0, "flow out of the output chamber into the brake system (< 0: back-flow)")
        .nominal(0.01),
    Field::new(Role::Input, "TS", "K", 293.0, "temperature of back-flow from the brake system")
        .min(1.0)
        .max(1e4)
        .nominal(293.0)
        .why(GAS_TEMPERATURE),
    Field::new(Role::Input, "Tenv", "K", 293.0, "environment temperature")
        .min(1.0)
        .max(1e4)
        .nominal(293.0)
        .why(GAS_TEMPERATURE),
    Field::new(Role::Input, "penv", "Pa", 1e5, "environment pressure")
        .min(1.0)
        .max(1e7)
        .nominal(1e5)
        .why(ABSOLUTE_PRESSURE),
    Field::new(Role::Input, "pCircuit", "Pa", 1e5, "pressure at the far end of the circuit line (circuitPort = 2: the circuit's reservoir; the valve integrates the line's flow itself); unused with circuitPort = 1")
        .min(1.0)
        .max(1e7)
        .nominal(1e5)
        .why(ABSOLUTE_PRESSURE),
    Field::new(Role::Input, "U", "V", 0.0, "magnet valve (solenoid) voltage")
        .nominal(24.0),
];

const GAS_TEMPERATURE: &str =
    "a gas temperature is positive; the bound above keeps every flow and energy term finite";
const ABSOLUTE_PRESSURE: &str =
    "an absolute pressure is positive; 100 bar is ten times the valve's working pressures";

/// An input's nominal (each has one).
#[inline]
pub fn nominal(spec: &Field) -> f64 {
    spec.nominal.unwrap_or(1.0)
}

pub fn with_consistent_masses(mut x: State, p: &Params, t0: [f64; 3]) -> State {
    let v = [p.V1, p.V2, p.V3];
    // The state starts with the (mass, pressure) pairs of the three chambers.
    for ((pair, vol), temp) in x.chunks_exact_mut(2).zip(v).zip(t0) {
        if let [m, pr] = pair {
            *m = *pr * vol / (p.R * temp);
        }
    }
    x
}

/// The default start value of a state that is set rather than calculated (all but the
/// masses), by name: the paper's fill-up case (58) with the magnet valve released. The one
/// place these are written: the variable table's start values, a fresh FMU instance and the
/// scenario files' defaults come from here.
pub fn default_start(name: &str, p: &Params) -> Option<f64> {
    Some(match name {
        "p1" => 7.1e5,
        "p2" | "p3" => 1e5,
        "xPV" | "vPV" | "vMV" | "I" => 0.0,
        "xMV" => p.xMVmax,
        _ => return None,
    })
}

/// The start state with the values `given` names and the defaults for the rest, masses from
/// the parameters' start temperatures.
pub fn start_with(p: &Params, given: impl Fn(&str) -> Option<f64>) -> State {
    let v = |name: &str| {
        given(name)
            .or_else(|| default_start(name, p))
            .unwrap_or(0.0)
    };
    start_state(
        p,
        [v("p1"), v("p2"), v("p3")],
        [v("xPV"), v("vPV"), v("xMV"), v("vMV"), v("I")],
    )
}

/// The state the parameters' start temperatures and the given pressures and mechanics imply.
pub fn start_state(p: &Params, pressures: [f64; 3], mech: [f64; 5]) -> State {
    let mut x = [0.0; NQ];
    x[q::P1] = pressures[0];
    x[q::P2] = pressures[1];
    x[q::P3] = pressures[2];
    x[q::XPV] = mech[0];
    x[q::VPV] = mech[1];
    x[q::XMV] = mech[2];
    x[q::VMV] = mech[3];
    x[q::I] = mech[4];
    with_consistent_masses(x, p, [p.T1_0, p.T2_0, p.T3_0])
}

/// Why a state is not physical.
#[derive(Clone, Debug, PartialEq)]
pub struct InvalidState(pub String);

impl std::fmt::Display for InvalidState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// The quick form of [`check_state`] for the solver's hot path: no message, no allocation.
#[inline]
pub fn is_valid(x: &State, p: &Params) -> bool {
    let finite = x.iter().all(|v| v.is_finite());
    let chamber = |m: f64, pr: f64, v: f64| m > 0.0 && pr > 0.0 && (pr * v / (m * p.R)).is_finite();
    finite
        && chamber(x[q::M1], x[q::P1], p.V1)
        && chamber(x[q::M2], x[q::P2], p.V2)
        && chamber(x[q::M3], x[q::P3], p.V3)
}

/// Masses, pressures and temperatures positive and finite; every component finite.
pub fn check_state(x: &State, p: &Params) -> Result<(), InvalidState> {
    for (name, v) in q::NAMES.iter().zip(x.iter()) {
        if !v.is_finite() {
            return Err(InvalidState(format!("state {name} = {v} is not finite")));
        }
    }
    // With finite positive masses and pressures the temperatures p*V/(m*R) are positive; they
    // can still overflow when a chamber is all but emptied.
    let vols = [p.V1, p.V2, p.V3];
    for (k, (pair, vol)) in x.chunks_exact(2).zip(vols.iter()).enumerate() {
        let &[m, pr] = pair else { continue };
        if m <= 0.0 {
            return Err(InvalidState(format!(
                "chamber {} mass m{} = {m} kg is not positive (the chamber was emptied)",
                k + 1,
                k + 1
            )));
        }
        if pr <= 0.0 {
            return Err(InvalidState(format!(
                "chamber {} pressure p{} = {pr} Pa is not positive",
                k + 1,
                k + 1
            )));
        }
        if !(pr * vol / (m * p.R)).is_finite() {
            return Err(InvalidState(format!(
                "chamber {} temperature T{} is not finite (m{} = {m} kg)",
                k + 1,
                k + 1,
                k + 1
            )));
        }
    }
    Ok(())
}

/// Inputs that the model cannot take: non-finite values, or values outside the domains of
/// [`INPUTS`] (exactly: round-off is forgiven only where a value is set).
pub fn check_inputs(i: &Inputs) -> Result<(), InvalidState> {
    for (spec, v) in INPUTS.iter().zip(i.values()) {
        if !v.is_finite() {
            return Err(InvalidState(format!(
                "input {} = {v} is not finite",
                spec.name
            )));
        }
        let inside = spec.min.is_none_or(|lo| v >= lo) && spec.max.is_none_or(|hi| v <= hi);
        if !inside {
            let msg = spec
                .admit(v)
                .err()
                .unwrap_or_else(|| format!("input {} = {v} is outside its domain", spec.name));
            return Err(InvalidState(format!("input {msg}")));
        }
    }
    Ok(())
}

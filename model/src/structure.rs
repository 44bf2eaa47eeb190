//! The knowns (`state::q::NAMES`, then `state::INPUTS`) each quantity depends on directly, by
//! name: the dependency lists of the FMU's `ModelStructure`, read off [`linear::pattern`].
//! Deriving them takes a few hundred dual-number evaluations, and nothing in them depends on
//! run time, so the FMU's build script derives them and the FMU holds the result as constants
//! (its tests check the constants against this module).

use super::equations::Evaluation;
use super::linear::{self, NK};
use super::outputs::OUTPUTS;
use super::state::{q, INPUTS, NQ};

/// A quantity read off an evaluation.
pub type Getter = fn(&Evaluation<f64>) -> f64;

/// The flows out of the chambers through the ports the FMU accounts for (its supply port's
/// flow is the input `sigmaC` itself): circuit, exhaust, leak.
pub const PORT_FLOWS: [(&str, Getter); 3] = [
    ("sigmaCircuit", |e| e.sigma_s),
    ("sigmaMVexh", |e| e.sigma_mv_exh),
    ("sigmaLeak", |e| e.sigma_leak),
];

/// The names of the knowns marked in `deps`.
pub fn knowns(deps: &[bool; NK]) -> Vec<&'static str> {
    let names = q::NAMES
        .iter()
        .copied()
        .chain(INPUTS.iter().map(|i| i.name));
    deps.iter()
        .zip(names)
        .filter(|(d, _)| **d)
        .map(|(_, n)| n)
        .collect()
}

/// The knowns of the quantity `get` reads: a getter reads one field, so read off the
/// pattern's field it reads.
pub fn read_knowns(get: Getter) -> Vec<&'static str> {
    let pattern = linear::pattern();
    let mut deps = [false; NK];
    for (k, slot) in deps.iter_mut().enumerate() {
        let along = pattern.map(|p| if p.get(k) == Some(&true) { 1.0 } else { 0.0 });
        *slot = get(&along) != 0.0;
    }
    knowns(&deps)
}

/// Every dependency list of the `ModelStructure`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Structure {
    /// of `der(q[k])`, by state
    pub derivatives: Vec<Vec<&'static str>>,
    /// of `OUTPUTS[k]`
    pub outputs: Vec<Vec<&'static str>>,
    /// of [`PORT_FLOWS`]`[k]`
    pub port_flows: Vec<Vec<&'static str>>,
}

/// Derive every list (about 6 M instructions).
pub fn derive() -> Structure {
    let pattern = linear::pattern();
    Structure {
        derivatives: pattern.dq.iter().take(NQ).map(knowns).collect(),
        outputs: OUTPUTS.iter().map(|o| read_knowns(o.get)).collect(),
        port_flows: PORT_FLOWS.iter().map(|(_, g)| read_knowns(*g)).collect(),
    }
}

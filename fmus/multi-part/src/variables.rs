//! The multi-circuit valve's variable table: the part's own rows (the supply and environment
//! inputs, the gallery, the solver counters), then each element's, every row made from a
//! declared [`Field`]: the model of record's (its parameters, inputs, states and outputs,
//! named `element[i].<name>`) or the gallery's below.
//!
//! Value references follow one rule: element `i`'s rows lie at `1000*i` plus the reference the
//! same variable has in its group (inputs from 0, states from 10, start parameters from 30,
//! outputs from 40, the ports' masses from 90, the port's step outputs at 97 and 98,
//! parameters from 100 in the model of record's order); the part's own rows lie below 1000
//! in the same groups.

use crate::built;
use crate::own_names;

use fmi_shell::model_fields::{Field, Role, Type};
use fmi_shell::variable::{declared_row, Initial};
use valve_model::outputs::OUTPUTS;
use valve_model::params::{Params, PARAMETERS};
use valve_model::state::{d, q, INPUTS, STATES};

/// A row of the table.
pub type Variable = fmi_shell::Variable<Binding>;

/// Where a variable's value lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Binding {
    /// a part-wide input: `INPUTS[k]` (`sigmaC`, `TC`, `Tenv`, `penv`)
    Supply(usize),
    /// gallery parameter `k` of [`GALLERY_PARAMS`]
    GalleryParam(usize),
    /// element `i`'s input `INPUTS[k]` (`sigmaS`, `TS`, `pCircuit`, `U`)
    Input(usize, usize),
    /// element `i`'s parameter `PARAMETERS[k]`
    Param(usize, usize),
    /// element `i`'s state `q[k]` (`k` of its own: `m2` to `I`); the gallery's `m1`, `p1`
    /// as element 0's `q[0]`, `q[1]`
    State(usize, usize),
    /// the start value of element `i`'s state `q[k]` as a parameter (the gallery's `p1` as
    /// element 0's `q[1]`)
    Start(usize, usize),
    /// element `i`'s output `OUTPUTS[k]` (the gallery's temperature as element 0's `T1`)
    Output(usize, usize),
    /// the mass through element `i`'s port `k` since the start: 0 its circuit, 1 its
    /// magnet valve's exhaust, 2 its leak
    Port(usize, usize),
    /// the mass into the gallery through the supply since the start
    Supplied,
    /// element `i`'s mean flow into its circuit over the last communication step
    CircuitStep(usize),
    /// the flow to hand element `i`'s circuit for the next step
    CircuitNext(usize),
    /// solver counter `k` of [`COUNTERS`]
    Counter(usize),
}

/// The part-wide inputs, by their index in `INPUTS`.
pub const SUPPLY_INPUTS: [usize; 4] = [d::SIGMA_C, d::TC, d::TENV, d::PENV];
/// An element's inputs, by their index in `INPUTS`.
pub const ELEMENT_INPUTS: [usize; 4] = [d::SIGMA_S, d::TS, d::P_CIRCUIT, INPUTS.len() - 1];

/// The parameters of the model of record that are the gallery's, not an element's: its
/// input chamber's volume, surface, coefficient and start temperature.
pub const GALLERY_OWNED: [&str; 4] = ["V1", "A1", "k1", "T1_0"];

/// The gallery's parameters.
pub const GALLERY_PARAMS: [Field; 4] = [
    Field::new(
        Role::Parameter,
        "gallery.V1",
        "m3",
        2e-3,
        "gallery volume: the supply's piping and the input chambers of every element, one volume",
    )
    .min(1e-7)
    .max(10.0),
    Field::new(
        Role::Parameter,
        "gallery.A1",
        "m2",
        0.1,
        "heat-transfer surface of the gallery",
    )
    .above(0.0),
    Field::new(
        Role::Parameter,
        "gallery.k1",
        "W/(m2.K)",
        100.0,
        "heat-transfer coefficient of the gallery",
    )
    .min(0.0),
    Field::new(
        Role::Parameter,
        "gallery.T1_0",
        "K",
        293.0,
        "gallery temperature at the start",
    )
    .above(0.0),
];

/// The solver counters the part reports.
pub const COUNTERS: [Field; 5] = [
    counter(
        "solverSteps",
        "accepted steps of the internal solver so far (all work)",
    ),
    counter(
        "solverRejected",
        "rejected step attempts of the internal solver so far",
    ),
    counter(
        "solverEvents",
        "located hybrid events (switching-surface crossings) so far that stand",
    ),
    counter(
        "solverRhs",
        "right-hand side evaluations of the internal solver so far",
    ),
    counter(
        "solverJacobians",
        "Jacobian evaluations of the internal solver so far",
    ),
];

const fn counter(name: &'static str, text: &'static str) -> Field {
    Field::new(Role::Local, name, "", 0.0, text).of_type(Type::Integer)
}

/// The masses through an element's ports since the start.
const PORTS: [Field; 3] = [
    Field::new(
        Role::Output,
        "mCircuit",
        "kg",
        0.0,
        "mass out of the output chamber into the element's circuit since the start",
    ),
    Field::new(
        Role::Output,
        "mExhaust",
        "kg",
        0.0,
        "mass out of the control chamber through the magnet valve's exhaust since the start",
    ),
    Field::new(
        Role::Output,
        "mLeak",
        "kg",
        0.0,
        "mass out of the output chamber through the leak (dS) since the start",
    ),
];

const SUPPLIED: Field = Field::new(
    Role::Output,
    "mSupply",
    "kg",
    0.0,
    "mass into the gallery through the supply (sigmaC) since the start: the part's air changes by mSupply less every element's mCircuit, mExhaust and mLeak",
);

const CIRCUIT_STEP: Field = Field::new(Role::Output, own_names::CIRCUIT_STEP, "kg/s", 0.0, "mean flow into the element's circuit over the last communication step (the change of mCircuit over it, divided by it; 0 before the first step): hand it to a circuit connected by pressure, and it receives exactly the element's air");
const CIRCUIT_NEXT: Field = Field::new(Role::Output, own_names::CIRCUIT_NEXT, "kg/s", 0.0, "flow to hand the element's circuit for the next communication step: the port's flow at the end of the last one plus the air the circuit has been handed too little so far through this output");

/// Value-reference offsets of the groups, within a part or an element.
pub mod vr {
    pub const INPUT: u32 = 0;
    pub const STATE: u32 = 10;
    pub const START: u32 = 30;
    pub const OUTPUT: u32 = 40;
    pub const PORT: u32 = 90;
    pub const CIRCUIT_STEP: u32 = 97;
    pub const CIRCUIT_NEXT: u32 = 98;
    pub const PARAM: u32 = 100;
    pub const COUNTER: u32 = 200;
    /// element `i`'s rows (from 0) lie at `ELEMENT * (i + 1)` plus their group's offset
    pub const ELEMENT: u32 = 1000;
}

/// Element `i`'s value-reference base (from 0).
pub const fn element_base(i: usize) -> u32 {
    vr::ELEMENT * (i as u32 + 1)
}

/// The states the gallery owns: `m1`, `p1`.
const GALLERY_STATES: [usize; 2] = [q::M1, q::P1];

/// The element's name of a variable of the model of record (the build script's constant; a
/// name it does not know, which the table's test would find, stays the model of record's).
fn element_name(i: usize, name: &'static str) -> &'static str {
    built::element_name(i, name).unwrap_or(name)
}

/// The declared field of element `i`'s input `INPUTS[k]`, under the element's name: its
/// domain, checked at every set.
pub fn element_input(i: usize, k: usize) -> Option<Field> {
    INPUTS.get(k).map(|f| Field {
        name: element_name(i, f.name),
        ..*f
    })
}

/// The direct dependencies of an element's output on the knowns, named as the table names
/// them: only inputs (a co-simulation part exposes no continuous states), an element's own
/// by its name, the part's by theirs.
fn dependencies(i: usize, knowns: &[&'static str]) -> Vec<&'static str> {
    knowns
        .iter()
        .filter_map(|n| {
            let k = INPUTS.iter().position(|f| f.name == *n)?;
            if ELEMENT_INPUTS.contains(&k) {
                Some(element_name(i, n))
            } else {
                Some(*n)
            }
        })
        .collect()
}

/// Whether element outputs `OUTPUTS[k]` is the element's (the gallery's temperature `T1` is
/// the part's, from element 0).
fn element_output(k: usize) -> bool {
    OUTPUTS.get(k).is_some_and(|o| o.field.name != "T1")
}

/// The table of `K` elements, made for each instance from the declared fields and the build
/// script's names and dependency lists (so that nothing of it outlives the instance, nor the
/// library when an importer unloads it).
pub fn table<const K: usize>() -> Vec<Variable> {
    build(K)
}

fn build(k_elements: usize) -> Vec<Variable> {
    let defaults = Params::default();
    let start = valve_model::state::start_with(&defaults, |_| None);
    let mut v = Vec::new();
    // The part's own rows.
    for k in SUPPLY_INPUTS {
        if let Some(f) = INPUTS.get(k) {
            v.push(declared_row(f, vr::INPUT + k as u32, Binding::Supply(k)));
        }
    }
    for (n, k) in GALLERY_STATES.into_iter().enumerate() {
        let Some(spec) = STATES.get(k) else { continue };
        let f = Field {
            name: built::gallery_name(spec.field.name).unwrap_or(spec.field.name),
            ..spec.field
        };
        let mut row = declared_row(&f, vr::STATE + n as u32, Binding::State(0, k));
        row.description = format!("gallery {} (state)", spec.field.description);
        row.start = start.get(k).copied();
        if k == q::M1 {
            (row.initial, row.start) = (Initial::Calculated, None);
        }
        row.depends_on = Vec::new();
        v.push(row);
    }
    let p1_start = Field::new(Role::Parameter, "gallery.p1Start", "Pa", 0.0, "start value of gallery.p1, as a parameter: the same value as gallery.p1's own start (set either), for importers that set start values of parameters and inputs only").min(0.0).display("bar");
    let mut row = declared_row(&p1_start, vr::START, Binding::Start(0, q::P1));
    row.start = start.get(q::P1).copied();
    v.push(row);
    if let Some(t1) = OUTPUTS.iter().position(|o| o.field.name == "T1") {
        if let Some(o) = OUTPUTS.get(t1) {
            let f = Field {
                name: "gallery.T1",
                description: "gallery temperature",
                ..o.field
            };
            v.push(declared_row(&f, vr::OUTPUT, Binding::Output(0, t1)));
        }
    }
    v.push(declared_row(&SUPPLIED, vr::PORT, Binding::Supplied));
    for (n, f) in GALLERY_PARAMS.iter().enumerate() {
        v.push(declared_row(
            f,
            vr::PARAM + n as u32,
            Binding::GalleryParam(n),
        ));
    }
    for (n, f) in COUNTERS.iter().enumerate() {
        v.push(declared_row(f, vr::COUNTER + n as u32, Binding::Counter(n)));
    }
    for i in 0..k_elements {
        element_rows(&mut v, i, &start);
    }
    for row in v.iter_mut() {
        if row.unit == "Pa" {
            row.display_unit = Some("bar");
        }
    }
    v
}

/// Element `i`'s rows.
fn element_rows(v: &mut Vec<Variable>, i: usize, start: &valve_model::state::State) {
    let base = element_base(i);
    let named = |f: &Field| Field {
        name: element_name(i, f.name),
        ..*f
    };
    for (n, k) in ELEMENT_INPUTS.into_iter().enumerate() {
        if let Some(f) = INPUTS.get(k) {
            v.push(declared_row(
                &named(f),
                base + vr::INPUT + n as u32,
                Binding::Input(i, k),
            ));
        }
    }
    for (n, (k, spec)) in STATES.iter().enumerate().skip(2).enumerate() {
        let mut row = declared_row(
            &named(&spec.field),
            base + vr::STATE + n as u32,
            Binding::State(i, k),
        );
        row.description = format!("{} (state)", spec.field.description);
        row.start = start.get(k).copied();
        if matches!(k, q::M2 | q::M3) {
            (row.initial, row.start) = (Initial::Calculated, None);
        }
        row.depends_on = Vec::new();
        v.push(row);
    }
    for (n, (k, start_name)) in [q::P2, q::P3]
        .into_iter()
        .zip(own_names::STARTS)
        .enumerate()
    {
        let name = element_name(i, start_name);
        let f = Field::new(Role::Parameter, name, "Pa", 0.0, "start value of the chamber pressure, as a parameter: the same value as the state's own start (set either), for importers that set start values of parameters and inputs only").min(0.0);
        let mut row = declared_row(&f, base + vr::START + n as u32, Binding::Start(i, k));
        row.start = start.get(k).copied();
        v.push(row);
    }
    let outputs = OUTPUTS.iter().zip(built::OUTPUTS).enumerate();
    for (n, (k, (o, knowns))) in outputs.filter(|(k, _)| element_output(*k)).enumerate() {
        let mut row = declared_row(
            &named(&o.field),
            base + vr::OUTPUT + n as u32,
            Binding::Output(i, k),
        );
        row.depends_on = dependencies(i, knowns);
        v.push(row);
    }
    for (n, f) in PORTS.iter().enumerate() {
        v.push(declared_row(
            &named(f),
            base + vr::PORT + n as u32,
            Binding::Port(i, n),
        ));
    }
    let step = declared_row(
        &named(&CIRCUIT_STEP),
        base + vr::CIRCUIT_STEP,
        Binding::CircuitStep(i),
    );
    v.push(step);
    let next = declared_row(
        &named(&CIRCUIT_NEXT),
        base + vr::CIRCUIT_NEXT,
        Binding::CircuitNext(i),
    );
    v.push(next);
    let params = PARAMETERS.iter().enumerate();
    for (k, f) in params.filter(|(_, f)| !GALLERY_OWNED.contains(&f.name)) {
        v.push(declared_row(
            &named(f),
            base + vr::PARAM + k as u32,
            Binding::Param(i, k),
        ));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_references_are_unique_and_every_element_has_its_rows() {
        let t = table::<4>();
        for (n, a) in t.iter().enumerate() {
            for b in t.iter().skip(n + 1) {
                assert_ne!(a.name, b.name);
                assert_ne!(a.vr, b.vr, "{} and {}", a.name, b.name);
            }
        }
        for i in 1..=4 {
            let p2 = t.iter().find(|r| r.name == format!("element[{i}].p2"));
            assert_eq!(p2.map(|r| r.vr), Some(1000 * i + 11));
        }
        assert!(t
            .iter()
            .all(|r| !r.name.contains("V1") || r.name == "gallery.V1"));
        // every element row has its element's name (the build script knew every name)
        for r in t.iter().filter(|r| r.vr >= 1000) {
            let i = r.vr / 1000;
            assert!(
                r.name.starts_with(&format!("element[{i}].")),
                "{} at {}",
                r.name,
                r.vr
            );
        }
        for r in t.iter().filter(|r| r.vr < 1000) {
            assert!(!r.name.starts_with("element["), "{}", r.name);
        }
    }
}

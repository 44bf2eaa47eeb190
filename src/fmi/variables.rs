//! The variable table of `shared/INTERFACE.md`: every variable the FMU exposes, with its value
//! reference, causality, variability, initial, start value, unit and description. The FMI
//! shell serves values from it and `modelDescription.xml` is generated from it; the GUID is a
//! hash of its text.

use super::built;
use crate::model::outputs::{LOCALS, OUTPUTS};
use crate::model::params::{Params, PARAMETERS};
use crate::model::state::{d, q, INPUTS};
use crate::model::structure::PORT_FLOWS;
use crate::simulation::valve::Port;

use fmi_shell::variable::declared_row;
pub use fmi_shell::variable::{Causality, Initial, VarType, Variability};

/// A row of the valve's table.
pub type Variable = fmi_shell::Variable<Binding>;

/// Where a variable's value lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Binding {
    /// `Params` field by index into `PARAMETERS`
    Param(usize),
    /// input `k` of `state::INPUTS` (the disturbances `d`, then `U`)
    Input(usize),
    /// state `q[k]` (its start value is settable before initialisation unless a mass)
    State(usize),
    /// `OUTPUTS[k]`
    Output(usize),
    /// `LOCALS[k]`
    Local(usize),
    /// a solver counter
    Counter(Counter),
    /// the mass through a port since the start
    Port(crate::simulation::valve::Port),
    /// the start value of state `q[k]`, as a parameter (the same value as the state's own
    /// start, for importers that set start values of parameters only)
    Start(usize),
    /// active state of hybrid item k (`mode::HYBRID_ITEMS`)
    Hybrid(usize),
    /// `dq[k]/dt`, the derivative of state `q[k]`
    Derivative(usize),
    /// the mass through the circuit port over the last communication step, divided by the
    /// step: what a circuit fed by this valve must take to receive exactly its air
    CircuitStep,
    /// the flow to hand the circuit for the next step: the port's flow now and what the
    /// circuit was handed too little so far
    CircuitNext,
}

/// The solver counters the FMU reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Counter {
    Steps,
    Rejected,
    Events,
    Rhs,
    Jacobians,
}

impl Counter {
    /// In value-reference order.
    pub const ALL: [Counter; 5] = [
        Counter::Steps,
        Counter::Rejected,
        Counter::Events,
        Counter::Rhs,
        Counter::Jacobians,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Counter::Steps => "solverSteps",
            Counter::Rejected => "solverRejected",
            Counter::Events => "solverEvents",
            Counter::Rhs => "solverRhs",
            Counter::Jacobians => "solverJacobians",
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            Counter::Steps => "accepted steps of the internal solver so far (all work, including steps past a communication point that a later input change discarded)",
            Counter::Rejected => "rejected step attempts of the internal solver so far (all work)",
            Counter::Events => "located hybrid events (switching-surface crossings) so far that stand: an event past a communication point that an input change there undid is not counted",
            Counter::Rhs => "right-hand side evaluations of the internal solver so far (all work)",
            Counter::Jacobians => "Jacobian evaluations of the internal solver so far (all work)",
        }
    }

    /// The counter's value in the solver's statistics.
    pub fn of(self, s: &crate::solver::Stats) -> u64 {
        match self {
            Counter::Steps => s.steps,
            Counter::Rejected => s.rejected,
            Counter::Events => s.events,
            Counter::Rhs => s.rhs,
            Counter::Jacobians => s.jacobians,
        }
    }
}

/// Value-reference bases of the groups (Real and Integer references do not overlap either).
pub const VR_STATE: u32 = 1;
pub const VR_INPUT: u32 = 20;
/// `pCircuit`, the input added after the paper's (value references 20..26 keep theirs).
pub const VR_P_CIRCUIT: u32 = 19;
pub const VR_DERIVATIVE: u32 = 27;
pub const VR_OUTPUT: u32 = 40;
pub const VR_LOCAL: u32 = 60;
pub const VR_PORT_DERIVATIVE: u32 = 86;
pub const VR_PORT: u32 = 90;
pub const VR_START: u32 = 94;
pub const VR_CIRCUIT_STEP: u32 = 97;
pub const VR_CIRCUIT_NEXT: u32 = 98;
pub const VR_PARAM: u32 = 100;
pub const VR_COUNTER: u32 = 200;
pub const VR_HYBRID: u32 = 220;

const STATE_UNITS: [&str; 11] = [
    "kg", "Pa", "kg", "Pa", "kg", "Pa", "m", "m/s", "m", "m/s", "A",
];
const DERIVATIVE_UNITS: [&str; 11] = [
    "kg/s", "Pa/s", "kg/s", "Pa/s", "kg/s", "Pa/s", "m/s", "m/s2", "m/s", "m/s2", "A/s",
];
const DERIVATIVE_NAMES: [&str; 11] = [
    "der(m1)", "der(p1)", "der(m2)", "der(p2)", "der(m3)", "der(p3)", "der(xPV)", "der(vPV)",
    "der(xMV)", "der(vMV)", "der(I)",
];
const STATE_TEXT: [&str; 11] = [
    "gas mass in the input chamber; at the start p1*V1/(R*T1_0)",
    "input chamber pressure",
    "gas mass in the output chamber; at the start p2*V2/(R*T2_0)",
    "output chamber pressure",
    "gas mass in the control chamber; at the start p3*V3/(R*T3_0)",
    "control chamber pressure",
    "protection valve piston stroke (0 = seated, xPVmax = full opening)",
    "protection valve piston speed",
    "magnet valve air gap (0 = pulled in: inlet open, exhaust shut; xMVmax = released)",
    "magnet valve body speed",
    "solenoid current",
];
/// The row of `der(state)`: a calculated continuous local, `Binding::Derivative(k)`, with the
/// knowns it depends on.
fn derivative_row(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    text: String,
    state: &'static str,
    k: usize,
    depends_on: Vec<&'static str>,
) -> Variable {
    let (c, var, init) = (
        Causality::Local,
        Variability::Continuous,
        Initial::Calculated,
    );
    let b = Binding::Derivative(k);
    let mut row = Variable::new(name, vr, VarType::Real, c, var, init, None, unit, text, b);
    (row.derivative_of, row.depends_on) = (Some(state), depends_on);
    row
}

/// The whole table, in `ModelVariables` order.
pub fn table() -> Vec<Variable> {
    use fmi_shell::variable::Kind;
    let defaults = Params::default();
    let start_values = start_defaults(&defaults);
    let mut v = Vec::new();
    // The inputs' rows are their declaration's, with the value references of the groups.
    v.extend(INPUTS.iter().enumerate().map(|(k, field)| {
        let vr = match k {
            d::P_CIRCUIT => VR_P_CIRCUIT,
            k if k > d::P_CIRCUIT => VR_INPUT + k as u32 - 1,
            k => VR_INPUT + k as u32,
        };
        declared_row(field, vr, Binding::Input(k))
    }));
    let states = q::NAMES
        .iter()
        .zip(start_values)
        .zip(STATE_UNITS.iter().zip(STATE_TEXT.iter()));
    for (k, ((name, start), (unit, text))) in states.enumerate() {
        let text = format!("{text} (state)");
        let mut row = Variable::real(
            Kind::State,
            name,
            VR_STATE + k as u32,
            start,
            unit,
            &text,
            Binding::State(k),
        );
        // Masses follow from pressure and temperature: calculated, never set.
        if matches!(k, q::M1 | q::M2 | q::M3) {
            (row.initial, row.start) = (Initial::Calculated, None);
        }
        // An output that is a state depends on itself.
        row.depends_on = vec![name];
        v.push(row);
    }
    for (k, (name, unit)) in DERIVATIVE_NAMES.iter().zip(DERIVATIVE_UNITS).enumerate() {
        let state = q::NAMES.get(k).copied().unwrap_or("?");
        let text = format!("time derivative of {state} (the model's right-hand side at the current point and hybrid mode)");
        let deps = built::DERIVATIVES
            .get(k)
            .copied()
            .unwrap_or_default()
            .to_vec();
        v.push(derivative_row(
            name,
            VR_DERIVATIVE + k as u32,
            unit,
            text,
            state,
            k,
            deps,
        ));
    }
    let algebraic = |o: &crate::model::outputs::OutputSpec, vr: u32, causality, binding| {
        let (ty, var, init) = (VarType::Real, Variability::Continuous, Initial::Calculated);
        Variable::new(
            o.name,
            vr,
            ty,
            causality,
            var,
            init,
            None,
            o.unit,
            o.description,
            binding,
        )
    };
    for (k, o) in OUTPUTS.iter().enumerate() {
        let mut row = algebraic(
            o,
            VR_OUTPUT + k as u32,
            Causality::Output,
            Binding::Output(k),
        );
        row.depends_on = built::OUTPUTS.get(k).copied().unwrap_or_default().to_vec();
        v.push(row);
    }
    for (k, o) in LOCALS.iter().enumerate() {
        v.push(algebraic(
            o,
            VR_LOCAL + k as u32,
            Causality::Local,
            Binding::Local(k),
        ));
    }
    for (k, port) in Port::ALL.into_iter().enumerate() {
        let (name, text) = match port {
            Port::Supply => ("mSupply", "mass into the input chamber through the supply port (sigmaC) since the start"),
            Port::Circuit => ("mCircuit", "mass out of the output chamber into the brake circuit since the start (sigmaS by flow, the line's flow sigmaCircuit by pressure)"),
            Port::Exhaust => ("mExhaust", "mass out of the control chamber through the magnet valve's exhaust (sigmaMVexh) since the start"),
            Port::Leak => ("mLeak", "mass out of the output chamber through the leak (sigmaLeak) since the start"),
        };
        let text =
            format!("{text}: the chamber masses change by mSupply - mCircuit - mExhaust - mLeak");
        let (ty, var, init) = (VarType::Real, Variability::Continuous, Initial::Calculated);
        let (vr, b) = (VR_PORT + k as u32, Binding::Port(port));
        let mut row = Variable::new(
            name,
            vr,
            ty,
            Causality::Output,
            var,
            init,
            None,
            "kg",
            text,
            b,
        );
        // A state of its own (model exchange integrates it), starting at 0.
        row.depends_on = vec![name];
        v.push(row);
    }
    // The circuit port's step outputs: what the last step handed over, fixed when it ended,
    // so no known of the present point moves them (no direct dependency).
    let step_outputs = [
        ("sigmaCircuitStep", VR_CIRCUIT_STEP, Binding::CircuitStep, "mean flow into the brake circuit over the last communication step (the change of mCircuit over the step, divided by it; 0 before the first step; the current sigmaCircuit in model exchange): hand it to a circuit model by flow, and it receives exactly the air that left the valve, a step late with a Jacobi-type master"),
        ("sigmaCircuitNext", VR_CIRCUIT_NEXT, Binding::CircuitNext, "flow to hand the brake circuit for the next communication step, fixed at the end of the last one: the port's flow then plus the air the circuit has been handed too little so far through this output (mCircuit less the integral of this output over the steps taken, spread over a step as long as the last), so that a circuit fed by it receives exactly the valve's air, less one step's forecast error in transit, without lagging a step behind as sigmaCircuitStep does (model exchange: sigmaCircuit)"),
    ];
    for (name, vr, binding, text) in step_outputs {
        let (c, var, init) = (
            Causality::Output,
            Variability::Continuous,
            Initial::Calculated,
        );
        v.push(Variable::new(
            name,
            vr,
            VarType::Real,
            c,
            var,
            init,
            None,
            "kg/s",
            text,
            binding,
        ));
    }
    // The supply flow is the input sigmaC itself; the other ports' flows are the model's.
    let port_flows = [("sigmaC", &["sigmaC"][..])].into_iter().chain(
        PORT_FLOWS
            .iter()
            .zip(built::PORT_FLOWS)
            .map(|((flow, _), deps)| (*flow, deps)),
    );
    for (k, (port, (flow, deps))) in Port::ALL.into_iter().zip(port_flows).enumerate() {
        let (name, state) = match port {
            Port::Supply => ("der(mSupply)", "mSupply"),
            Port::Circuit => ("der(mCircuit)", "mCircuit"),
            Port::Exhaust => ("der(mExhaust)", "mExhaust"),
            Port::Leak => ("der(mLeak)", "mLeak"),
        };
        let deps = deps.to_vec();
        let (vr, text) = (
            VR_PORT_DERIVATIVE + k as u32,
            format!("time derivative of {state}: the flow {flow}"),
        );
        v.push(derivative_row(
            name,
            vr,
            "kg/s",
            text,
            state,
            crate::model::state::NQ + k,
            deps,
        ));
    }
    let starts = [(q::P1, "p1Start"), (q::P2, "p2Start"), (q::P3, "p3Start")];
    for (n, (k, name)) in starts.into_iter().enumerate() {
        let state = q::NAMES.get(k).copied().unwrap_or("?");
        let text = format!("start value of {state}, as a parameter: the same value as {state}'s own start (set either); for importers that set start values of parameters and inputs only, such as libcosim from an SSP");
        let start = start_values.get(k).copied().unwrap_or(f64::NAN);
        let mut row = Variable::real(
            Kind::Parameter,
            name,
            VR_START + n as u32,
            start,
            "Pa",
            &text,
            Binding::Start(k),
        );
        (row.min, row.display_unit) = (Some(0.0), Some("bar"));
        v.push(row);
    }
    // The parameters' rows are their declaration's (a selector such as circuitPort an Integer).
    let params = PARAMETERS.iter().zip(0u32..);
    v.extend(params.map(|(f, k)| declared_row(f, VR_PARAM + k, Binding::Param(k as usize))));
    // Integers the FMU computes: solver counters and hybrid-state indices.
    let integer = |name, vr, description: String, binding| {
        let (c, var, init) = (Causality::Local, Variability::Discrete, Initial::Calculated);
        Variable::new(
            name,
            vr,
            VarType::Integer,
            c,
            var,
            init,
            None,
            "",
            description,
            binding,
        )
    };
    for (k, c) in Counter::ALL.into_iter().enumerate() {
        v.push(integer(
            c.name(),
            VR_COUNTER + k as u32,
            c.description().into(),
            Binding::Counter(c),
        ));
    }
    let items = crate::model::mode::HYBRID_ITEMS.iter();
    for (k, (name, (item, states))) in crate::model::mode::HYBRID_VARIABLES
        .iter()
        .zip(items)
        .enumerate()
    {
        let listed: Vec<String> = states
            .iter()
            .enumerate()
            .map(|(i, s)| format!("{i} = {s}"))
            .collect();
        let text = format!("active hybrid state of {item}: {}", listed.join("; "));
        v.push(integer(
            name,
            VR_HYBRID + k as u32,
            text,
            Binding::Hybrid(k),
        ));
    }
    for row in v.iter_mut() {
        if row.unit == "Pa" {
            row.display_unit = Some("bar");
        }
    }
    v
}

/// Default start state of the FMU: the paper's fill-up case (58), masses from temperature.
pub fn start_defaults(p: &Params) -> [f64; 11] {
    crate::model::state::start_with(p, |_| None)
}

/// The GUID: a hash of the table's text (the shell's rule).
pub fn guid(vars: &[Variable]) -> String {
    fmi_shell::variable::guid(vars)
}

/// The GUID of the table as built: the build script's constant.
pub const GUID: &str = built::GUID;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_references_are_unique() {
        let t = table();
        for (i, a) in t.iter().enumerate() {
            for b in t.iter().skip(i + 1) {
                assert_ne!(a.name, b.name);
                assert!(
                    a.vr != b.vr || a.ty != b.ty,
                    "{} and {} share vr",
                    a.name,
                    b.name
                );
            }
        }
        assert_eq!(guid(&t).len(), 38);
    }

    /// The build script's dependency lists are the model's.
    #[test]
    fn built_structure_is_the_models() {
        let s = crate::model::structure::derive();
        fn listed(c: &[&[&'static str]]) -> Vec<Vec<&'static str>> {
            c.iter().map(|l| l.to_vec()).collect()
        }
        assert_eq!(listed(&built::DERIVATIVES), s.derivatives);
        assert_eq!(listed(&built::OUTPUTS), s.outputs);
        assert_eq!(listed(&built::PORT_FLOWS), s.port_flows);
        assert_eq!(s.port_flows.len(), PORT_FLOWS.len());
        assert_eq!(s.outputs.len(), OUTPUTS.len());
    }

    /// The GUID the FMU answers with is the hash of its table: the model description the
    /// build script read it from is the table's.
    #[test]
    fn built_guid_is_the_tables() {
        assert_eq!(
            GUID,
            guid(&table()),
            "modelDescription/modelDescription.xml is not the table's: run `./target/release/package-fmu --write-model-description` and review the diff"
        );
    }
}

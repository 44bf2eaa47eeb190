//! The variable table of `shared/INTERFACE.md`: every variable the FMU exposes, with its value
//! reference, causality, variability, initial, start value, unit and description. The FMI
//! shell serves values from it and `modelDescription.xml` is generated from it; the GUID is a
//! hash of its text.

use super::built;
use crate::model::mode::{HYBRID_ITEMS, HYBRID_VARIABLES};
use crate::model::outputs::{LOCALS, OUTPUTS};
use crate::model::params::{Params, PARAMETERS};
use crate::model::state::{d, q, INPUTS, NQ, STATES};
use crate::model::structure::PORT_FLOWS;
use crate::simulation::valve::Port;

use fmi_shell::model_fields::{Field, Role, Type};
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
    /// `realTime`: the solver's bounded stepping for real-time hosts
    RealTime,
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

    /// The counter's declaration (its row).
    pub fn field(self) -> Field {
        let counter = |name, description| {
            Field::new(Role::Local, name, "", 0.0, description).of_type(Type::Integer)
        };
        match self {
            Counter::Steps => counter("solverSteps", "accepted steps of the internal solver so far (all work, including steps past a communication point that a later input change discarded)"),
            Counter::Rejected => counter("solverRejected", "rejected step attempts of the internal solver so far (all work)"),
            Counter::Events => counter("solverEvents", "located hybrid events (switching-surface crossings) so far that stand: an event past a communication point that an input change there undid is not counted"),
            Counter::Rhs => counter("solverRhs", "right-hand side evaluations of the internal solver so far (all work)"),
            Counter::Jacobians => counter("solverJacobians", "Jacobian evaluations of the internal solver so far (all work)"),
        }
    }

    pub fn name(self) -> &'static str {
        self.field().name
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
/// `realTime`, the solver setting added after the hybrid items (a Boolean of its own
/// reference, unique across types as FMI 3.0 wants).
pub const VR_REAL_TIME: u32 = 260;

/// The solver setting for real-time hosts (docs/real-time.md).
pub const REAL_TIME: Field = Field::new(
    Role::Parameter,
    "realTime",
    "",
    0.0,
    "bounded work per communication step, for hardware-in-the-loop rigs (docs/real-time.md): each doStep takes ceil(step/1 ms) fixed steps of the Rosenbrock method (Rodas5P, L-stable) with no error test, located events ending a step while at most 3 further step attempts are spent, no look-ahead past the communication point; false = the error-controlled solver at the experiment's tolerance",
)
.of_type(Type::Boolean);

/// The mass through a port since the start (`Binding::Port`, an output that model exchange
/// integrates as a state of its own, starting at 0) and its time derivative, the port's flow.
macro_rules! port {
    ($name:literal, $derivative:literal, $text:literal) => {
        (
            Field::new(
                Role::Output,
                $name,
                "kg",
                0.0,
                concat!(
                    $text,
                    ": the chamber masses change by mSupply - mCircuit - mExhaust - mLeak"
                ),
            ),
            Field::new(Role::Local, $derivative, "kg/s", 0.0, ""),
        )
    };
}

/// The ports in `Port::ALL` order.
const PORTS: [(Field, Field); 4] = [
    port!("mSupply", "der(mSupply)", "mass into the input chamber through the supply port (sigmaC) since the start"),
    port!("mCircuit", "der(mCircuit)", "mass out of the output chamber into the brake circuit since the start (sigmaS by flow, the line's flow sigmaCircuit by pressure)"),
    port!("mExhaust", "der(mExhaust)", "mass out of the control chamber through the magnet valve's exhaust (sigmaMVexh) since the start"),
    port!("mLeak", "der(mLeak)", "mass out of the output chamber through the leak (sigmaLeak) since the start"),
];

/// The circuit port's step outputs: what the last step handed over, fixed when it ended, so
/// no known of the present point moves them (no direct dependency).
const CIRCUIT_STEP: Field = Field::new(Role::Output, "sigmaCircuitStep", "kg/s", 0.0, "mean flow into the brake circuit over the last communication step (the change of mCircuit over the step, divided by it; 0 before the first step; the current sigmaCircuit in model exchange): hand it to a circuit model by flow, and it receives exactly the air that left the valve, a step late with a Jacobi-type master");
const CIRCUIT_NEXT: Field = Field::new(Role::Output, "sigmaCircuitNext", "kg/s", 0.0, "flow to hand the brake circuit for the next communication step, fixed at the end of the last one: the port's flow then plus the air the circuit has been handed too little so far through this output (mCircuit less the integral of this output over the steps taken, spread over a step as long as the last), so that a circuit fed by it receives exactly the valve's air, less one step's forecast error in transit, without lagging a step behind as sigmaCircuitStep does (model exchange: sigmaCircuit)");

/// A chamber pressure's start value as a parameter (`Binding::Start`), for importers that
/// set start values of parameters only.
macro_rules! start_parameter {
    ($state:literal) => {
        Field::new(
            Role::Parameter,
            concat!($state, "Start"),
            "Pa",
            0.0,
            concat!(
                "start value of ", $state, ", as a parameter: the same value as ", $state,
                "'s own start (set either); for importers that set start values of parameters and inputs only, such as libcosim from an SSP"
            ),
        )
        .min(0.0)
        .display("bar")
    };
}

const STARTS: [(usize, Field); 3] = [
    (q::P1, start_parameter!("p1")),
    (q::P2, start_parameter!("p2")),
    (q::P3, start_parameter!("p3")),
];

/// The row of a time derivative (`der(state)`): the declared local with its state and the
/// knowns it depends on.
fn derivative_row(
    field: &Field,
    reference: u32,
    k: usize,
    state: &'static str,
    text: String,
    depends_on: &[&'static str],
) -> Variable {
    let mut row = declared_row(field, reference, Binding::Derivative(k));
    (row.description, row.derivative_of) = (text, Some(state));
    row.depends_on = depends_on.to_vec();
    row
}

/// The whole table, in `ModelVariables` order: every row made from a declared [`Field`] (of
/// the model of record: inputs, states, outputs, parameters; of the FMU: ports, step
/// outputs, start parameters, counters, hybrid items), with the value references of the
/// groups and what the model's structure analysis gives (`built`: direct dependencies).
pub fn table() -> Vec<Variable> {
    // Room for every row at once: the table is built at each instantiation, and a row is
    // large enough that growing the list row by row would copy it several times over.
    let rows = INPUTS.len()
        + 2 * NQ
        + OUTPUTS.len()
        + LOCALS.len()
        + 2 * PORTS.len()
        + 2
        + STARTS.len()
        + PARAMETERS.len()
        + Counter::ALL.len()
        + HYBRID_VARIABLES.len()
        + 1;
    let mut v = Vec::with_capacity(rows);
    // The inputs' value references: 20.. in order, pCircuit (added later) 19.
    v.extend(INPUTS.iter().enumerate().map(|(k, field)| {
        let vr = match k {
            d::P_CIRCUIT => VR_P_CIRCUIT,
            k if k > d::P_CIRCUIT => VR_INPUT + k as u32 - 1,
            k => VR_INPUT + k as u32,
        };
        declared_row(field, vr, Binding::Input(k))
    }));
    let start_values = start_defaults(&Params::default());
    state_rows(&mut v, start_values);
    let outputs = OUTPUTS.iter().zip(built::OUTPUTS).zip(0u32..);
    v.extend(outputs.map(|((o, depends_on), k)| {
        let mut row = declared_row(&o.field, VR_OUTPUT + k, Binding::Output(k as usize));
        row.depends_on = depends_on.to_vec();
        row
    }));
    let locals = LOCALS.iter().zip(0u32..);
    v.extend(locals.map(|(o, k)| declared_row(&o.field, VR_LOCAL + k, Binding::Local(k as usize))));
    port_rows(&mut v);
    v.push(declared_row(
        &CIRCUIT_STEP,
        VR_CIRCUIT_STEP,
        Binding::CircuitStep,
    ));
    v.push(declared_row(
        &CIRCUIT_NEXT,
        VR_CIRCUIT_NEXT,
        Binding::CircuitNext,
    ));
    port_derivative_rows(&mut v);
    for ((k, field), n) in STARTS.iter().zip(0u32..) {
        let mut row = declared_row(field, VR_START + n, Binding::Start(*k));
        row.start = start_values.get(*k).copied();
        v.push(row);
    }
    // The parameters' rows are their declaration's (a selector such as circuitPort an Integer).
    let params = PARAMETERS.iter().zip(0u32..);
    v.extend(params.map(|(f, k)| declared_row(f, VR_PARAM + k, Binding::Param(k as usize))));
    let counters = Counter::ALL.into_iter().zip(0u32..);
    v.extend(counters.map(|(c, k)| declared_row(&c.field(), VR_COUNTER + k, Binding::Counter(c))));
    hybrid_rows(&mut v);
    v.push(declared_row(&REAL_TIME, VR_REAL_TIME, Binding::RealTime));
    for row in v.iter_mut() {
        if row.unit == "Pa" {
            row.display_unit = Some("bar");
        }
    }
    v
}

/// The states with their start values `start_values`, then their time derivatives.
fn state_rows(v: &mut Vec<Variable>, start_values: [f64; NQ]) {
    for ((spec, start), k) in STATES.iter().zip(start_values).zip(0u32..) {
        let mut row = declared_row(&spec.field, VR_STATE + k, Binding::State(k as usize));
        row.description = format!("{} (state)", spec.field.description);
        row.start = Some(start);
        // Masses follow from pressure and temperature: calculated, never set.
        if matches!(k as usize, q::M1 | q::M2 | q::M3) {
            (row.initial, row.start) = (Initial::Calculated, None);
        }
        // An output that is a state depends on itself.
        row.depends_on = vec![spec.field.name];
        v.push(row);
    }
    for ((spec, depends_on), k) in STATES.iter().zip(built::DERIVATIVES).zip(0u32..) {
        let state = spec.field.name;
        let text = format!("time derivative of {state} (the model's right-hand side at the current point and hybrid mode)");
        let vr = VR_DERIVATIVE + k;
        v.push(derivative_row(
            &spec.derivative,
            vr,
            k as usize,
            state,
            text,
            depends_on,
        ));
    }
}

/// The masses through the ports.
fn port_rows(v: &mut Vec<Variable>) {
    let ports = Port::ALL.into_iter().zip(PORTS).zip(0u32..);
    v.extend(ports.map(|((port, (field, _)), k)| {
        let mut row = declared_row(&field, VR_PORT + k, Binding::Port(port));
        row.depends_on = vec![field.name];
        row
    }));
}

/// The ports' flows, the masses' derivatives: the supply's is the input sigmaC itself, the
/// other ports' flows the model's.
fn port_derivative_rows(v: &mut Vec<Variable>) {
    let flows = [("sigmaC", &["sigmaC"][..])].into_iter().chain(
        PORT_FLOWS
            .iter()
            .zip(built::PORT_FLOWS)
            .map(|((flow, _), deps)| (*flow, deps)),
    );
    let ports = PORTS.iter().zip(flows).zip(0u32..);
    v.extend(ports.map(|(((mass, derivative), (flow, deps)), k)| {
        let state = mass.name;
        let text = format!("time derivative of {state}: the flow {flow}");
        let vr = VR_PORT_DERIVATIVE + k;
        derivative_row(derivative, vr, NQ + k as usize, state, text, deps)
    }));
}

/// The active state of each hybrid item, an Integer with its states listed.
fn hybrid_rows(v: &mut Vec<Variable>) {
    let items = HYBRID_VARIABLES.iter().zip(HYBRID_ITEMS.iter()).zip(0u32..);
    v.extend(items.map(|((name, (item, states)), k)| {
        let field = Field::new(Role::Local, name, "", 0.0, "").of_type(Type::Integer);
        let mut row = declared_row(&field, VR_HYBRID + k, Binding::Hybrid(k as usize));
        let listed: Vec<String> = states
            .iter()
            .enumerate()
            .map(|(i, s)| format!("{i} = {s}"))
            .collect();
        row.description = format!("active hybrid state of {item}: {}", listed.join("; "));
        row
    }));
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

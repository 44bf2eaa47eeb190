//! `BrakeCircuit`: what lies behind the protection valve's output chamber. A circuit reservoir
//! (20 L) joined to the valve's output port by a pipe orifice; a brake chamber (1 L) filled
//! from the reservoir through the brake valve as far as `brakeDemand` opens it, and vented to
//! the environment as far as it closes; an adjustable leak from the reservoir. Every flow is
//! driven by pressures (compressible orifice flow with a laminar blend near equal pressures),
//! so no volume can be emptied by a prescribed flow. The volumes are held at the circuit
//! temperature (their walls' heat exchange is fast against a brake application). It is stiff
//! (the brake chamber fills in milliseconds, the reservoir in tens of seconds) and integrates
//! with the workspace's Rosenbrock solver and exact Jacobians; the masses taken from the valve
//! and vented are its quadratures, so that its mass balance holds to round-off.
//!
//! Two ways to connect it to the valve (`valvePort`): by pressure (2), the way to cut a
//! system at its large, slow volume, the circuit takes the valve's mean flow over the step
//! (`sigmaValve`, the valve's `sigmaCircuitStep`) into the reservoir and gives `pReservoir`
//! to the valve, whose own solver integrates the line (its `circuitPort = 2`); by flow (1,
//! the default), the circuit holds the pipe itself, takes `p2` and gives the flow: how it
//! couples to the valve's output chamber without ringing at a 10 ms step: [`Circuit::step`].

use fmi_shell::model::{Info, Log, Restore, StepRequest};
use fmi_shell::state::{Reader, StateError, Writer};
use fmi_shell::{CallError, Experiment, Fail, Model, ModelError};
use hybrid_solver::{Config, Integrator, SolverError, System};
use pneumatics::orifice::{orifice, Gas, Side};
use pneumatics::scalar::{Dual, Scalar};

model_fields::declare! {
    /// Where each of the circuit's variables lives.
    Circuit, pub enum Binding {
        /// What the circuit is driven by, held over each communication step.
        pub struct Inputs at 0 in (system.inputs) {
            p2: Input "p2" "Pa" = 6e5, min 0.0, nominal 1e5, display "bar"
                => "pressure at the valve's output port (its p2)";
            t2: Input "T2" "K" = 293.0, min 1.0, max 1e4, nominal 293.0
                => "temperature of the air the valve delivers (its T2)";
            demand: Input "brakeDemand" "" = 0.0, min 0.0, max 1.0, nominal 1.0
                => "brake valve position: 1 applies (reservoir to brake chamber), 0 releases (brake chamber to environment)";
        }
        /// The flow from the valve ([`Circuit::flow`]): apart from the other outputs, which
        /// a read then finds without evaluating the orifices.
        pub struct Flow at 3 from (flow) {
            sigma_s: Output "sigmaS" "kg/s" depends [Inputs::p2, Inputs::t2]
                => "flow from the valve's output chamber into the circuit (< 0: back-flow)";
        }
        /// What else it gives ([`Circuit::outputs`]).
        pub struct Outputs at 4 from (outputs) {
            t_s: Output "TS" "K" => "temperature of back-flow from the circuit into the valve";
            p_reservoir: Output "pReservoir" "Pa", display "bar"
                => "reservoir pressure, where the limiter's sensor sits";
            p_brake: Output "pBrake" "Pa", display "bar" => "brake chamber pressure";
            taken: Output "mTaken" "kg"
                => "mass taken from the valve since the start (the integral of sigmaS)";
            vented: Output "mVented" "kg"
                => "mass vented by the brake valve and leaked since the start: the circuit's air changes by mTaken - mVented";
            sigma_s_step: Output "sigmaSStep" "kg/s"
                => "the flow to hand the valve for the next communication step in an explicit coupling: what the circuit expects to take from the valve over it, plus the air it took and has not yet been given (with VPort = 0: the mean of sigmaS over the last step)";
        }
        /// The circuit's parameters.
        pub struct Params at 10 in (system.params) {
            v_reservoir: Parameter "VReservoir" "m3" = 0.02, min 1e-4
                => "circuit reservoir volume";
            v_brake: Parameter "VBrake" "m3" = 0.001, min 1e-5
                => "brake chamber volume";
            d_pipe: Parameter "dPipe" "m" = 0.008, min 1e-4
                => "diameter of the pipe orifice between the valve's output port and the reservoir";
            d_brake_valve: Parameter "dBrakeValve" "m" = 0.005, min 1e-4
                => "diameter of the brake valve's ports (apply and vent)";
            d_leak: Parameter "dLeak" "m" = 0.0, min 0.0
                => "diameter of a leak from the reservoir to the environment (0 = none)";
            alpha: Parameter "alpha" "" = 0.8, min 0.01
                => "contraction coefficient of every orifice";
            t_circuit: Parameter "TCircuit" "K" = 293.0, min 100.0
                => "temperature of the air in the circuit";
            p_env: Parameter "pEnv" "Pa" = 1e5, min 1e3, display "bar"
                => "environment pressure";
            dp_lam: Parameter "dpLam" "Pa" = 200.0, min 1.0, display "bar"
                => "pressure difference below which orifice flow blends to laminar";
            p_reservoir_start: Parameter "pReservoirStart" "Pa" = 6e5, min 1e4, display "bar"
                => "reservoir pressure at the start";
            p_brake_start: Parameter "pBrakeStart" "Pa" = 1e5, min 1e4, display "bar"
                => "brake chamber pressure at the start";
            brake_period: Parameter "brakePeriod" "s" = 0.0, min 0.0
                => "period of scheduled brake applications (0 = none: brakeDemand alone)";
            brake_duration: Parameter "brakeDuration" "s" = 1.0, min 0.0
                => "length of each scheduled brake application";
            brake_first: Parameter "brakeFirst" "s" = 5.0, min 0.0
                => "time of the first scheduled brake application";
            v_port: Parameter "VPort" "m3" = 0.001, min 0.0
                => "volume of the chamber that feeds the port (the valve's output chamber, its V2): over each communication step the circuit draws the pipe's flow from a chamber of this volume, as the valve's chamber gives it, and hands the valve in sigmaSStep what it will take over the next step, which keeps an explicit coupling from ringing (0: the port is a pressure source held over the step; valvePort = 1 only)";
            valve_port: Parameter Integer "valvePort" "" = 1.0, min 1.0, max 2.0
                => "how the valve is connected (structural): 1 = by flow (input p2, output sigmaSStep; the circuit holds the pipe), 2 = by pressure (input sigmaValve, the valve's mean flow over the step, output pReservoir; the valve holds the line, its circuitPort = 2)";
        }
        /// The input added after the parameters (its value reference follows theirs).
        pub struct ValveInput at 26 in (system.valve) {
            sigma_valve: Input "sigmaValve" "kg/s" = 0.0, nominal 0.01
                => "with valvePort = 2: the flow the valve gives the circuit, as its mean over the step (connect the valve's sigmaCircuitStep: the circuit then receives exactly the air that left the valve); < 0: back-flow";
        }
        /// The circuit defect of the paper (4.1.2) in the circuit: when its leak opens.
        pub struct Defect at 27 in (system.defect) {
            t_leak: Parameter "tLeak" "s" = 0.0, min 0.0
                => "time at which the leak (dLeak) opens, a broken line: from the first communication point at or after it, the leak stays open to the end (0: open from the start)";
        }
        /// The solver's work so far ([`Circuit::counters`]), for what a step costs.
        pub struct Counters at 29 from (counters) {
            steps: Local Integer "solverSteps" ""
                => "accepted steps of the internal solver so far (every integration: with VPort > 0 a communication step integrates twice, the step and the one ahead)";
            rejected: Local Integer "solverRejected" ""
                => "rejected step attempts of the internal solver so far";
        }
        /// How the solver steps, for real-time hosts (docs/real-time.md).
        pub struct Solver at 28 in (system.solver) {
            real_time: Parameter Boolean "realTime" "" = 0.0
                => "bounded work per communication step, for hardware-in-the-loop rigs (docs/real-time.md): each doStep integrates in ceil(step/1 ms) fixed steps of the Rosenbrock method (Rodas5P, L-stable) with no error test, twice with VPort > 0 (the step and the one ahead); false = the error-controlled solver at the experiment's tolerance";
        }
    }
}

const KAPPA: f64 = 1.4;
const R_AIR: f64 = 287.0;

/// The circuit as the solver sees it: masses `[reservoir, brake chamber]`, with the inputs
/// held over a step; quadratures: mass taken from the valve, mass vented and leaked.
#[derive(Clone, Debug, PartialEq)]
pub struct CircuitSystem {
    pub params: Params,
    pub inputs: Inputs,
    /// by pressure, `sigma_valve` is the valve's mean flow over the step, into the reservoir
    pub valve: ValveInput,
    pub defect: Defect,
    pub solver: Solver,
    /// the valve's own rate of change of the port pressure (from its inflow), estimated
    /// from the last step: Pa/s
    pub port_inflow: f64,
}

impl CircuitSystem {
    /// The valve is connected by pressure (`valvePort = 2`): no pipe, no port chamber here.
    fn by_pressure(&self) -> bool {
        self.params.valve_port == 2.0
    }

    fn area(d: f64) -> f64 {
        std::f64::consts::PI / 4.0 * d * d
    }

    /// Whether a scheduled brake application is on at `t` (from `brakeFirst`, every
    /// `brakePeriod`, for `brakeDuration`). A time within 1e-9 of its size before a switch
    /// counts as the switch: an importer counting time in nanoseconds (libcosim) hands over
    /// 5 s as 4.999999999999 s.
    pub fn scheduled(&self, t: f64) -> bool {
        let p = &self.params;
        let (period, duration, first) = (p.brake_period, p.brake_duration, p.brake_first);
        let since = t - first + fmi_shell::clock_slack(t);
        period > 0.0 && since >= 0.0 && since % period < duration
    }

    /// The derivatives of `[reservoir mass, brake chamber mass, port pressure]` and the
    /// quadratures' integrands `[sigmaS, vented + leaked]`, over any scalar.
    pub fn flows<S: Scalar>(&self, x: &[S; 3]) -> ([S; 3], [S; 2]) {
        let g = Gas::new(KAPPA, R_AIR);
        let (t, alpha, lam) = (self.params.t_circuit, self.params.alpha, self.params.dp_lam);
        let side = |mass: S, v: f64| {
            let rho = mass / v;
            Side {
                p: rho * (R_AIR * t),
                rho,
                t: S::cst(t),
            }
        };
        let [mr, mb, pp] = *x;
        let (res, brake) = (
            side(mr, self.params.v_reservoir),
            side(mb, self.params.v_brake),
        );
        let port = Side {
            p: pp,
            rho: pp / (R_AIR * self.inputs.t2),
            t: S::cst(self.inputs.t2),
        };
        let env = Side {
            p: S::cst(self.params.p_env),
            rho: S::cst(self.params.p_env / (R_AIR * t)),
            t: S::cst(t),
        };
        let flow = |area: f64, a: &Side<S>, b: &Side<S>| {
            let area = (area > 0.0).then_some(S::cst(area));
            orifice(&g, alpha, area, a, b, lam).flow
        };
        let demand = self.inputs.demand.clamp(0.0, 1.0);
        let sigma_s = if self.by_pressure() {
            S::cst(self.valve.sigma_valve)
        } else {
            flow(Self::area(self.params.d_pipe), &port, &res)
        };
        let apply = flow(Self::area(self.params.d_brake_valve) * demand, &res, &brake);
        let vent = flow(
            Self::area(self.params.d_brake_valve) * (1.0 - demand),
            &brake,
            &env,
        );
        let leak = flow(Self::area(self.params.d_leak), &res, &env);
        (
            [
                sigma_s - apply - leak,
                apply - vent,
                self.port_derivative(sigma_s),
            ],
            [sigma_s, vent + leak],
        )
    }

    /// Whether the leak is open at `t`: from `tLeak` on (a time within round-off of an
    /// importer's clock before it counts as `tLeak`, as a brake switch does).
    pub fn leaking(&self, t: f64) -> bool {
        t - self.defect.t_leak + fmi_shell::clock_slack(t) >= 0.0
    }

    /// `dp/dt` of the chamber behind the port while the pipe draws `sigma_s` from it: that of
    /// an adiabatic volume `VPort`, like the valve's output chamber, gaining back-flow at the
    /// circuit's temperature. Zero for `VPort = 0`, a port held at its pressure.
    fn port_rate<S: Scalar>(&self, sigma_s: S) -> S {
        let v = self.params.v_port;
        if v <= 0.0 {
            return S::cst(0.0);
        }
        let t_in = if sigma_s.v() >= 0.0 {
            self.inputs.t2
        } else {
            self.params.t_circuit
        };
        -(sigma_s * (KAPPA * R_AIR * t_in / v))
    }

    /// The port's `dp/dt`: the pipe's draw and the valve's inflow.
    fn port_derivative<S: Scalar>(&self, sigma_s: S) -> S {
        if self.params.v_port <= 0.0 || self.by_pressure() {
            return S::cst(0.0);
        }
        self.port_rate(sigma_s) + self.port_inflow
    }

    fn pressures(&self, m: &[f64; 2]) -> [f64; 2] {
        let [mr, mb] = *m;
        [
            mr / self.params.v_reservoir * R_AIR * self.params.t_circuit,
            mb / self.params.v_brake * R_AIR * self.params.t_circuit,
        ]
    }
}

impl System<3, 0, 2> for CircuitSystem {
    type Mode = ();

    fn rhs(&self, x: &[f64; 3], _: ()) -> [f64; 3] {
        self.flows(x).0
    }

    fn rhs_and_jacobian(&self, x: &[f64; 3], _: ()) -> ([f64; 3], [[f64; 3]; 3]) {
        let (f, j, _, _) = self.rhs_jacobian_and_quadratures(x, ());
        (f, j)
    }

    fn rhs_and_quadratures(&self, x: &[f64; 3], _: ()) -> ([f64; 3], [f64; 2]) {
        self.flows(x)
    }

    fn rhs_jacobian_and_quadratures(
        &self,
        x: &[f64; 3],
        _: (),
    ) -> ([f64; 3], [[f64; 3]; 3], [f64; 2], [[f64; 3]; 2]) {
        let [a, b, c] = *x;
        let (f, q) = self.flows(&[Dual::<3>::var(a, 0), Dual::var(b, 1), Dual::var(c, 2)]);
        (
            f.map(|d| d.v),
            f.map(|d| d.d),
            q.map(|d| d.v),
            q.map(|d| d.d),
        )
    }

    fn indicators(&self, _: &[f64; 3]) -> [f64; 0] {
        []
    }

    fn mode_side(&self, _: (), _: usize) -> bool {
        true
    }

    fn mode_after(&self, _: (), _: usize, _: bool) {}

    fn check(&self, x: &[f64; 3]) -> Result<(), String> {
        let [mr, mb, pp] = *x;
        if [mr, mb].iter().all(|m| m.is_finite() && *m > 0.0) && pp.is_finite() && pp > 0.0 {
            Ok(())
        } else {
            Err(format!(
                "masses {mr:e}, {mb:e} kg, port at {pp:e} Pa: a volume emptied"
            ))
        }
    }

    fn atol(&self, rtol: f64) -> [f64; 3] {
        // Each volume's air at 1 bar: pressures to rtol bar.
        let p = &self.params;
        let [mr, mb] = [p.v_reservoir, p.v_brake].map(|v| rtol * 1e5 * v / (R_AIR * p.t_circuit));
        [mr, mb, rtol * 1e5]
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Circuit {
    pub system: CircuitSystem,
    /// masses of the reservoir and the brake chamber, and the quadratures, at the clock
    pub m: [f64; 2],
    pub z: [f64; 2],
    pub tolerance: f64,
    /// the mean of `sigmaS` over the last step (0 before the first)
    pub sigma_s_step: f64,
    /// of the last two steps, the latest first: the port pressure at the start, the length,
    /// and the `sigmaSStep` the valve was handed at the start (none before the first steps)
    pub last: [Option<[f64; 3]>; 2],
    /// the air handed to the valve through `sigmaSStep` so far, the steps it is handed for
    /// included: kg
    pub handed: f64,
    /// the solver's accepted steps and rejected attempts so far
    pub work: [u64; 2],
}

#[derive(Debug)]
pub enum CircuitError {
    Parameters(Vec<String>),
    Solver(SolverError),
}

impl std::fmt::Display for CircuitError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CircuitError::Parameters(v) => {
                write!(f, "{} parameter violation(s): {}", v.len(), v.join("; "))
            }
            CircuitError::Solver(e) => e.fmt(f),
        }
    }
}

impl ModelError for CircuitError {
    fn status(&self) -> fmi_shell::Status {
        match self {
            CircuitError::Parameters(_) => fmi_shell::Status::Error,
            CircuitError::Solver(_) => fmi_shell::Status::Discard,
        }
    }
}

impl Circuit {
    fn start_masses(&self) -> [f64; 2] {
        let p = &self.system.params;
        [
            (p.v_reservoir, p.p_reservoir_start),
            (p.v_brake, p.p_brake_start),
        ]
        .map(|(v, start)| start * v / (R_AIR * p.t_circuit))
    }

    /// The flow from the valve now.
    fn flow(&self) -> Flow {
        let s = &self.system;
        let [mr, mb] = self.m;
        Flow {
            sigma_s: s.flows(&[mr, mb, s.inputs.p2]).1[0],
        }
    }

    /// The solver's work so far.
    fn counters(&self) -> Counters {
        Counters {
            steps: self.work[0] as f64,
            rejected: self.work[1] as f64,
        }
    }

    /// Its other outputs now.
    fn outputs(&self) -> Outputs {
        let s = &self.system;
        let [p_reservoir, p_brake] = s.pressures(&self.m);
        Outputs {
            t_s: s.params.t_circuit,
            p_reservoir,
            p_brake,
            taken: self.z[0],
            vented: self.z[1],
            sigma_s_step: self.sigma_s_step,
        }
    }

    /// A parameter set moves the start masses with it (the pressures read before the run).
    fn after_set(&mut self, b: Binding) {
        if let Binding::Params(_) = b {
            self.m = self.start_masses();
        }
    }

    /// Parameters outside their declared domains (`valvePort` a whole number in 1..=2).
    fn broken(&self) -> Vec<String> {
        self.system.params.violations()
    }
}

impl Circuit {
    /// The valve's own `dp/dt` of the port over the last two steps: the change of `p2` over
    /// them less the drain of the flows the valve was handed for them. Over two steps, since
    /// where the valve's inflow answers its pressure at once (the protection valve wide
    /// open) a one-step estimate alternates with the flow it is fed back into. Zero before
    /// the first step.
    fn port_inflow(&self) -> f64 {
        let s = &self.system;
        let steps = self.last.iter().flatten();
        let Some([oldest, ..]) = steps.clone().last() else {
            return 0.0;
        };
        let dt: f64 = steps.clone().map(|[_, h, _]| h).sum();
        let drained: f64 = steps.map(|[_, h, handed]| s.port_rate(*handed) * h).sum();
        if dt > 0.0 {
            (s.inputs.p2 - oldest - drained) / dt
        } else {
            0.0
        }
    }

    /// Integrate `system` from `m`, `z` at `from` to `to`: the masses, the port pressure
    /// and the quadratures at `to`.
    fn integrate(
        &mut self,
        system: &CircuitSystem,
        [mr, mb]: [f64; 2],
        port: f64,
        z: [f64; 2],
        from: f64,
        to: f64,
    ) -> Result<([f64; 2], f64, [f64; 2]), Fail<CircuitError>> {
        let config = Config {
            rtol: self.tolerance,
            real_time: self.system.solver.real_time != 0.0,
            ..Config::default()
        };
        let mut integ = Integrator::<3, (), 2>::new(config, from, [mr, mb, port], ());
        integ.state.z = z;
        let done = integ.advance(system, to, to, |_| ());
        let s = integ.state.stats;
        self.work = [self.work[0] + s.steps, self.work[1] + s.rejected];
        let [mr, mb, port] = done.map_err(|e| CallError::StepFailed {
            from,
            to,
            error: CircuitError::Solver(e),
        })?;
        Ok(([mr, mb], port, integ.quadratures_at(to)))
    }

    /// The system as it runs from `t`: the inputs held, the brake schedule and the leak
    /// taken at `t`.
    fn held_at(&self, t: f64) -> CircuitSystem {
        let mut held = self.system.clone();
        if held.scheduled(t) {
            held.inputs.demand = 1.0;
        }
        if !held.leaking(t) {
            held.params.d_leak = 0.0;
        }
        held
    }
}

impl Model for Circuit {
    type Error = CircuitError;

    const INFO: Info = fmi_shell::info!(
        "BrakeCircuit",
        "Brake circuit behind the protection valve: a reservoir behind a pipe orifice, a brake chamber behind a brake valve, a leak; pressure-driven flows, integrated by a stiff Rosenbrock solver",
        *b"BRKCst\0\0"
    )
    .experiment(0.0, 150.0, 1e-2)
    // 4: the declared values in declaration order (inputs, parameters, sigmaValve); 5: with
    // tLeak; 6: with realTime and the solver counters
    .state_version(6);

    fmi_shell::declared_values!(after_set = Self::after_set);

    fn new() -> Self {
        let system = CircuitSystem {
            params: Params::start(),
            inputs: Inputs::start(),
            valve: ValveInput::start(),
            defect: Defect::start(),
            solver: Solver::start(),
            port_inflow: 0.0,
        };
        let mut c = Circuit {
            sigma_s_step: 0.0,
            last: [None; 2],
            handed: 0.0,
            system,
            m: [0.0; 2],
            z: [0.0; 2],
            tolerance: 1e-6,
            work: [0; 2],
        };
        c.m = c.start_masses();
        c
    }

    fn initialize(
        &mut self,
        exp: &Experiment,
        _: &mut (),
        _: &mut Log<'_>,
    ) -> Result<(), CircuitError> {
        let broken = self.broken();
        if !broken.is_empty() {
            return Err(CircuitError::Parameters(broken));
        }
        (self.m, self.z, self.tolerance) = (self.start_masses(), [0.0; 2], exp.tolerance);
        (self.sigma_s_step, self.last, self.handed) = (0.0, [None; 2], 0.0);
        self.work = [0; 2];
        Ok(())
    }

    /// A fresh integrator at every point: the circuit's state is its masses alone, so an FMU
    /// state is too, and a restored one continues exactly as the original.
    ///
    /// With `VPort > 0` the circuit resolves the pipe's stiff coupling to the valve's output
    /// chamber itself. It draws on a chamber of volume `VPort` that starts each step at the
    /// pressure the valve's chamber would have if it had already given all the air the
    /// circuit took (`p2` less the air in transit, taken by the circuit but not yet handed to
    /// the valve), and that gains the valve's own inflow as estimated from the last two
    /// steps. It then hands the valve, for the next step, what it expects to take over it
    /// (the same draw integrated a step ahead) plus the air in transit: a Jacobi-type importer
    /// (every output read before any input is set) hands the valve `sigmaSStep` for the step
    /// during which the circuit takes it, and the air in transit stays one step's error of
    /// that expectation. With `VPort = 0` the port is a pressure source held over the step
    /// and `sigmaSStep` is the mean flow over the step just taken.
    fn step(
        &mut self,
        r: &StepRequest,
        _: &mut (),
        _: &mut Log<'_>,
    ) -> Result<(), Fail<CircuitError>> {
        let h = r.to - r.from;
        let p2 = self.system.inputs.p2;
        if self.system.params.v_port <= 0.0 || self.system.by_pressure() {
            let held = self.held_at(r.from);
            let (m, _, z) = self.integrate(&held, self.m, p2, self.z, r.from, r.to)?;
            self.sigma_s_step = (z[0] - self.z[0]) / h;
            self.handed = z[0];
            (self.m, self.z, self.last) = (m, z, [None; 2]);
            return Ok(());
        }
        let inflow = self.port_inflow();
        let mut now = self.held_at(r.from);
        now.port_inflow = inflow;
        let transit = self.z[0] - self.handed;
        let port = (p2 + now.port_rate(transit)).max(0.01 * p2);
        let (m, port, z) = self.integrate(&now, self.m, port, self.z, r.from, r.to)?;
        let mut ahead = self.held_at(r.to);
        ahead.port_inflow = inflow;
        let (_, _, za) = self.integrate(&ahead, m, port.max(0.01 * p2), z, r.to, r.to + h)?;
        // The valve gives over this step what it was handed at its start.
        let handed = self.handed + self.sigma_s_step * h;
        self.last = [Some([p2, h, self.sigma_s_step]), self.last[0]];
        self.sigma_s_step = (za[0] - handed) / h;
        (self.m, self.z, self.handed) = (m, z, handed);
        Ok(())
    }

    fn write_state(&self, w: &mut Writer) {
        w.fs(&self.stored());
        w.f(self.tolerance);
        w.fs(&self.m);
        w.fs(&self.z);
        w.f(self.sigma_s_step);
        w.f(self.handed);
        w.u(self.work[0]);
        w.u(self.work[1]);
        for last in &self.last {
            w.b(u8::from(last.is_some()));
            w.fs(&last.unwrap_or([0.0; 3]));
        }
    }

    fn read_state(r: &mut Reader<'_>, at: &Restore) -> Result<Self, StateError> {
        let mut declared = Circuit::new();
        declared.restore(r.fs("declared value")?);
        let tolerance = r.finite("tolerance")?;
        let (m, z) = (r.fs::<2>("mass")?, r.fs::<2>("quadrature")?);
        let sigma_s_step = r.finite("mean flow")?;
        let handed = r.finite("air handed")?;
        let work = [r.u()?, r.u()?];
        let mut last = [None; 2];
        for slot in &mut last {
            let has = r.flag("last step")?;
            let values = r.fs::<3>("last step")?;
            *slot = has.then_some(values);
        }
        let c = Circuit {
            sigma_s_step,
            last,
            handed,
            system: declared.system,
            m,
            z,
            tolerance,
            work,
        };
        at.parameters(c.broken())?;
        if at.running() {
            let [mr, mb] = m;
            c.system
                .check(&[mr, mb, c.system.inputs.p2.max(f64::MIN_POSITIVE)])
                .map_err(StateError::Contents)?;
            if tolerance != at.experiment.tolerance {
                return Err(StateError::Contents(
                    "the solver tolerance is not the experiment's".into(),
                ));
            }
        }
        Ok(c)
    }
}

/// The C functions of the binary.
#[cfg(feature = "fmi2")]
pub mod exports {
    fmi_shell::export_fmi2!(super::Circuit);
}

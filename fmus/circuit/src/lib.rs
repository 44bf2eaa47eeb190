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
#![deny(
    clippy::unwrap_used,
    clippy::panic,
    clippy::indexing_slicing,
    clippy::undocumented_unsafe_blocks
)]

use fmi2_shell::model::{DefaultExperiment, Info, Log, Restore, StepRequest};
use fmi2_shell::state::{Reader, StateError, Writer};
use fmi2_shell::variable::{below_bounds, parameter_rows, Kind::*, ParamSpec, Variable};
use fmi2_shell::{CallError, Experiment, Fail, Model, ModelError, Phase};
use hybrid_solver::{Config, Integrator, SolverError, System};
use pneumatics::orifice::{orifice, Gas, Side};
use pneumatics::scalar::{Dual, Scalar};

/// Parameter names, units, defaults, lower bounds and meanings, in value-reference order.
const PARAMS: [ParamSpec; 14] = [
    ("VReservoir", "m3", 0.02, 1e-4, "circuit reservoir volume"),
    ("VBrake", "m3", 0.001, 1e-5, "brake chamber volume"),
    (
        "dPipe",
        "m",
        0.008,
        1e-4,
        "diameter of the pipe orifice between the valve's output port and the reservoir",
    ),
    (
        "dBrakeValve",
        "m",
        0.005,
        1e-4,
        "diameter of the brake valve's ports (apply and vent)",
    ),
    (
        "dLeak",
        "m",
        0.0,
        0.0,
        "diameter of a leak from the reservoir to the environment (0 = none)",
    ),
    (
        "alpha",
        "",
        0.8,
        0.01,
        "contraction coefficient of every orifice",
    ),
    (
        "TCircuit",
        "K",
        293.0,
        100.0,
        "temperature of the air in the circuit",
    ),
    ("pEnv", "Pa", 1e5, 1e3, "environment pressure"),
    (
        "dpLam",
        "Pa",
        200.0,
        1.0,
        "pressure difference below which orifice flow blends to laminar",
    ),
    (
        "pReservoirStart",
        "Pa",
        6e5,
        1e4,
        "reservoir pressure at the start",
    ),
    (
        "pBrakeStart",
        "Pa",
        1e5,
        1e4,
        "brake chamber pressure at the start",
    ),
    (
        "brakePeriod",
        "s",
        0.0,
        0.0,
        "period of scheduled brake applications (0 = none: brakeDemand alone)",
    ),
    (
        "brakeDuration",
        "s",
        1.0,
        0.0,
        "length of each scheduled brake application",
    ),
    (
        "brakeFirst",
        "s",
        5.0,
        0.0,
        "time of the first scheduled brake application",
    ),
];
const KAPPA: f64 = 1.4;
const R_AIR: f64 = 287.0;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Binding {
    P2,
    T2,
    Demand,
    SigmaS,
    TS,
    PReservoir,
    PBrake,
    Taken,
    Vented,
    SigmaSStep,
    Param(usize),
}

/// The circuit as the solver sees it: masses `[reservoir, brake chamber]`, with the inputs
/// held over a step; quadratures: mass taken from the valve, mass vented and leaked.
#[derive(Clone, Debug, PartialEq)]
pub struct CircuitSystem {
    pub params: [f64; 14],
    pub p2: f64,
    pub t2: f64,
    pub demand: f64,
}

impl CircuitSystem {
    fn p(&self, k: usize) -> f64 {
        self.params.get(k).copied().unwrap_or(f64::NAN)
    }

    fn area(&self, k: usize) -> f64 {
        std::f64::consts::PI / 4.0 * self.p(k) * self.p(k)
    }

    /// Whether a scheduled brake application is on at `t` (from `brakeFirst`, every
    /// `brakePeriod`, for `brakeDuration`).
    pub fn scheduled(&self, t: f64) -> bool {
        let (period, duration, first) = (self.p(11), self.p(12), self.p(13));
        period > 0.0 && t >= first && (t - first) % period < duration
    }

    /// `dm/dt` and the quadratures' integrands `[sigmaS, vented + leaked]`, over any scalar.
    pub fn flows<S: Scalar>(&self, m: &[S; 2]) -> ([S; 2], [S; 2]) {
        let g = Gas::new(KAPPA, R_AIR);
        let (t, alpha, lam) = (self.p(6), self.p(5), self.p(8));
        let side = |mass: S, v: f64| {
            let rho = mass / v;
            Side {
                p: rho * (R_AIR * t),
                rho,
                t: S::cst(t),
            }
        };
        let [mr, mb] = *m;
        let (res, brake) = (side(mr, self.p(0)), side(mb, self.p(1)));
        let cst = |p: f64, tk: f64| Side {
            p: S::cst(p),
            rho: S::cst(p / (R_AIR * tk)),
            t: S::cst(tk),
        };
        let (valve, env) = (cst(self.p2, self.t2), cst(self.p(7), t));
        let flow = |area: f64, a: &Side<S>, b: &Side<S>| {
            let area = (area > 0.0).then_some(S::cst(area));
            orifice(&g, alpha, area, a, b, lam).flow
        };
        let demand = self.demand.clamp(0.0, 1.0);
        let sigma_s = flow(self.area(2), &valve, &res);
        let apply = flow(self.area(3) * demand, &res, &brake);
        let vent = flow(self.area(3) * (1.0 - demand), &brake, &env);
        let leak = flow(self.area(4), &res, &env);
        (
            [sigma_s - apply - leak, apply - vent],
            [sigma_s, vent + leak],
        )
    }

    fn pressures(&self, m: &[f64; 2]) -> [f64; 2] {
        let [mr, mb] = *m;
        [
            mr / self.p(0) * R_AIR * self.p(6),
            mb / self.p(1) * R_AIR * self.p(6),
        ]
    }
}

impl System<2, 0, 2> for CircuitSystem {
    type Mode = ();

    fn rhs(&self, x: &[f64; 2], _: ()) -> [f64; 2] {
        self.flows(x).0
    }

    fn rhs_and_jacobian(&self, x: &[f64; 2], _: ()) -> ([f64; 2], [[f64; 2]; 2]) {
        let (f, j, _, _) = self.rhs_jacobian_and_quadratures(x, ());
        (f, j)
    }

    fn rhs_and_quadratures(&self, x: &[f64; 2], _: ()) -> ([f64; 2], [f64; 2]) {
        self.flows(x)
    }

    fn rhs_jacobian_and_quadratures(
        &self,
        x: &[f64; 2],
        _: (),
    ) -> ([f64; 2], [[f64; 2]; 2], [f64; 2], [[f64; 2]; 2]) {
        let [a, b] = *x;
        let (f, q) = self.flows(&[Dual::<2>::var(a, 0), Dual::var(b, 1)]);
        (
            f.map(|d| d.v),
            f.map(|d| d.d),
            q.map(|d| d.v),
            q.map(|d| d.d),
        )
    }

    fn indicators(&self, _: &[f64; 2]) -> [f64; 0] {
        []
    }

    fn mode_side(&self, _: (), _: usize) -> bool {
        true
    }

    fn mode_after(&self, _: (), _: usize, _: bool) {}

    fn check(&self, x: &[f64; 2]) -> Result<(), String> {
        if x.iter().all(|m| m.is_finite() && *m > 0.0) {
            Ok(())
        } else {
            Err(format!("masses {x:?} kg: a volume emptied"))
        }
    }

    fn atol(&self, rtol: f64) -> [f64; 2] {
        // Each volume's air at 1 bar: pressures to rtol bar.
        [0, 1].map(|k| rtol * 1e5 * self.p(k) / (R_AIR * self.p(6)))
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
    fn status(&self) -> fmi2_shell::types::fmi2Status {
        match self {
            CircuitError::Parameters(_) => fmi2_shell::types::fmi2Status::Error,
            CircuitError::Solver(_) => fmi2_shell::types::fmi2Status::Discard,
        }
    }
}

impl Circuit {
    fn start_masses(&self) -> [f64; 2] {
        let s = &self.system;
        [(0, 9), (1, 10)].map(|(v, p)| s.p(p) * s.p(v) / (R_AIR * s.p(6)))
    }

    fn broken(&self) -> Vec<String> {
        below_bounds(&PARAMS, &self.system.params)
    }
}

impl Model for Circuit {
    type Binding = Binding;
    type Cache = ();
    type Memo = ();
    type Error = CircuitError;

    const INFO: Info = Info {
        identifier: "BrakeCircuit",
        description: "Brake circuit behind the protection valve: a reservoir behind a pipe orifice, a brake chamber behind a brake valve, a leak; pressure-driven flows, integrated by a stiff Rosenbrock solver",
        log_categories: &[],
        default_experiment: DefaultExperiment { start: 0.0, stop: 150.0, tolerance: 1e-6, step: 1e-2 },
        tolerance_range: (1e-12, 1e-2),
        state_magic: *b"BRKCst\0\0",
        state_version: 1,
    };

    fn variables() -> Vec<Variable<Binding>> {
        let out = Variable::output;
        let bar = |mut v: Variable<Binding>| {
            v.display_unit = Some("bar");
            v
        };
        let mut p2 = bar(Variable::real(
            Input,
            "p2",
            0,
            6e5,
            "Pa",
            "pressure at the valve's output port (its p2)",
            Binding::P2,
        ));
        (p2.min, p2.nominal) = (Some(0.0), Some(1e5));
        let mut t2 = Variable::real(
            Input,
            "T2",
            1,
            293.0,
            "K",
            "temperature of the air the valve delivers (its T2)",
            Binding::T2,
        );
        (t2.min, t2.max, t2.nominal) = (Some(1.0), Some(1e4), Some(293.0));
        let mut d = Variable::real(Input, "brakeDemand", 2, 0.0, "", "brake valve position: 1 applies (reservoir to brake chamber), 0 releases (brake chamber to environment)", Binding::Demand);
        (d.min, d.max, d.nominal) = (Some(0.0), Some(1.0), Some(1.0));
        let mut sigma = out(
            "sigmaS",
            3,
            "kg/s",
            "flow from the valve's output chamber into the circuit (< 0: back-flow)",
            Binding::SigmaS,
        );
        sigma.depends_on = vec!["p2", "T2"];
        let mut v = vec![
            p2,
            t2,
            d,
            sigma,
            out("TS", 4, "K", "temperature of back-flow from the circuit into the valve", Binding::TS),
            bar(out("pReservoir", 5, "Pa", "reservoir pressure, where the limiter's sensor sits", Binding::PReservoir)),
            bar(out("pBrake", 6, "Pa", "brake chamber pressure", Binding::PBrake)),
            out("mTaken", 7, "kg", "mass taken from the valve since the start (the integral of sigmaS)", Binding::Taken),
            out("mVented", 8, "kg", "mass vented by the brake valve and leaked since the start: the circuit's air changes by mTaken - mVented", Binding::Vented),
            out("sigmaSStep", 9, "kg/s", "mean of sigmaS over the last communication step (mTaken's increment over the step): the flow to hand the valve in an explicit coupling, which then gives over the next step what the circuit took over this one, so that no air is lost between them", Binding::SigmaSStep),
        ];
        v.extend(parameter_rows(&PARAMS, 10, Binding::Param));
        v
    }

    fn new() -> Self {
        let system = CircuitSystem {
            params: PARAMS.map(|p| p.2),
            p2: 6e5,
            t2: 293.0,
            demand: 0.0,
        };
        let mut c = Circuit {
            sigma_s_step: 0.0,
            system,
            m: [0.0; 2],
            z: [0.0; 2],
            tolerance: 1e-6,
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
        self.sigma_s_step = 0.0;
        Ok(())
    }

    fn real(&self, b: Binding, _: &mut ()) -> f64 {
        let s = &self.system;
        let [pr, pb] = s.pressures(&self.m);
        match b {
            Binding::P2 => s.p2,
            Binding::T2 => s.t2,
            Binding::Demand => s.demand,
            Binding::SigmaS => s.flows(&self.m).1[0],
            Binding::TS => s.p(6),
            Binding::PReservoir => pr,
            Binding::PBrake => pb,
            Binding::Taken => self.z[0],
            Binding::SigmaSStep => self.sigma_s_step,
            Binding::Vented => self.z[1],
            Binding::Param(k) => s.p(k),
        }
    }

    fn set_real(&mut self, b: Binding, value: f64) {
        let s = &mut self.system;
        match b {
            Binding::P2 => s.p2 = value,
            Binding::T2 => s.t2 = value,
            Binding::Demand => s.demand = value,
            Binding::Param(k) => {
                if let Some(slot) = s.params.get_mut(k) {
                    *slot = value;
                }
                self.m = self.start_masses();
            }
            _ => {}
        }
    }

    /// A fresh integrator at every point: the circuit's state is its masses alone, so an FMU
    /// state is too, and a restored one continues exactly as the original.
    fn step(
        &mut self,
        r: &StepRequest,
        _: &mut (),
        _: &mut Log<'_>,
    ) -> Result<(), Fail<CircuitError>> {
        let config = Config {
            rtol: self.tolerance,
            ..Config::default()
        };
        let mut integ = Integrator::<2, (), 2>::new(config, r.from, self.m, ());
        integ.state.z = self.z;
        // The schedule, like the inputs, is taken at the communication point and held.
        let mut held = self.system.clone();
        if held.scheduled(r.from) {
            held.demand = 1.0;
        }
        let m = integ
            .advance(&held, r.to, r.to, |_| ())
            .map_err(|e| CallError::StepFailed {
                from: r.from,
                to: r.to,
                error: CircuitError::Solver(e),
            })?;
        self.m = m;
        let z = integ.quadratures_at(r.to);
        self.sigma_s_step = (z[0] - self.z[0]) / (r.to - r.from);
        self.z = z;
        Ok(())
    }

    fn write_state(&self, w: &mut Writer) {
        let s = &self.system;
        w.fs(&s.params);
        w.fs(&[s.p2, s.t2, s.demand, self.tolerance]);
        w.fs(&self.m);
        w.fs(&self.z);
        w.f(self.sigma_s_step);
    }

    fn read_state(r: &mut Reader<'_>, at: &Restore) -> Result<Self, StateError> {
        let params = r.fs::<14>("parameter")?;
        let [p2, t2, demand, tolerance] = r.fs::<4>("input")?;
        let (m, z) = (r.fs::<2>("mass")?, r.fs::<2>("quadrature")?);
        let sigma_s_step = r.finite("mean flow")?;
        let c = Circuit {
            sigma_s_step,
            system: CircuitSystem {
                params,
                p2,
                t2,
                demand,
            },
            m,
            z,
            tolerance,
        };
        let initialised = !matches!(at.phase, Phase::Instantiated | Phase::InitializationMode);
        if initialised && at.phase != Phase::Error {
            if let Some(why) = c.broken().first() {
                return Err(StateError::Contents(why.clone()));
            }
            c.system.check(&m).map_err(StateError::Contents)?;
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
pub mod exports {
    fmi2_shell::export_fmi2!(super::Circuit);
}

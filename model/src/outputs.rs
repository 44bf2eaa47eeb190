//! The algebraic outputs of the model, by name, unit and description: what the FMU exposes
//! beside the states, and what the scenario runner records.

use super::equations::Evaluation;

/// One algebraic output.
#[derive(Clone, Copy, Debug)]
pub struct OutputSpec {
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
    pub get: fn(&Evaluation<f64>) -> f64,
    /// `Some(k)`: the temperature of chamber `k` (from 0), which its mass and pressure give
    /// alone ([`chamber_temperature`](super::equations::chamber_temperature), the same bits
    /// as `get`), so that reading it needs no evaluation of the model
    pub chamber: Option<usize>,
}

/// Outputs of INTERFACE.md first, then further quantities worth watching.
pub const OUTPUTS: &[OutputSpec] = &[
    OutputSpec {
        name: "T1",
        unit: "K",
        description: "input chamber temperature",
        get: |e| e.t[0],
        chamber: Some(0),
    },
    OutputSpec {
        name: "T2",
        unit: "K",
        description: "output chamber temperature",
        get: |e| e.t[1],
        chamber: Some(1),
    },
    OutputSpec {
        name: "T3",
        unit: "K",
        description: "control chamber temperature",
        get: |e| e.t[2],
        chamber: Some(2),
    },
    OutputSpec {
        name: "sigmaPV",
        unit: "kg/s",
        description: "protection valve flow, input to output chamber",
        get: |e| e.sigma_pv,
        chamber: None,
    },
    OutputSpec {
        name: "sigmaMVin",
        unit: "kg/s",
        description: "magnet valve inlet flow, input to control chamber",
        get: |e| e.sigma_mv_in,
        chamber: None,
    },
    OutputSpec {
        name: "sigmaMVexh",
        unit: "kg/s",
        description: "magnet valve exhaust flow, control chamber to environment",
        get: |e| e.sigma_mv_exh,
        chamber: None,
    },
    OutputSpec {
        name: "sigmaLeak",
        unit: "kg/s",
        description: "leak flow, output chamber to environment",
        get: |e| e.sigma_leak,
        chamber: None,
    },
    OutputSpec {
        name: "sPV",
        unit: "m/s",
        description: "gas speed at the protection valve's vena contracta",
        get: |e| e.s_pv,
        chamber: None,
    },
    OutputSpec {
        name: "sigmaCircuit",
        unit: "kg/s",
        description: "flow out of the output chamber into the brake circuit: the input sigmaS (circuitPort = 1) or the flow through the circuit line to pCircuit (circuitPort = 2; < 0: back-flow)",
        get: |e| e.sigma_s,
        chamber: None,
    },
];

/// Further algebraic quantities (exposed as local variables).
pub const LOCALS: &[OutputSpec] = &[
    OutputSpec {
        name: "phi",
        unit: "rad",
        description: "cone pitch angle of the pressure distribution (22)",
        get: |e| e.phi,
        chamber: None,
    },
    OutputSpec {
        name: "db",
        unit: "m",
        description: "boundary diameter between the p1 and p2 surfaces of the piston",
        get: |e| e.db,
        chamber: None,
    },
    OutputSpec {
        name: "F_PV1",
        unit: "N",
        description: "force of the input pressure on the piston's ring surface (23)",
        get: |e| e.f_pv1,
        chamber: None,
    },
    OutputSpec {
        name: "F_PV2",
        unit: "N",
        description: "force of the output pressure on the piston's inner surface (24)",
        get: |e| e.f_pv2,
        chamber: None,
    },
    OutputSpec {
        name: "F_PVlim",
        unit: "N",
        description: "stroke limiter force on the piston (1)-(3)",
        get: |e| e.f_pv_lim,
        chamber: None,
    },
    OutputSpec {
        name: "F_MVlim",
        unit: "N",
        description: "stroke limiter force on the magnet valve body",
        get: |e| e.f_mv_lim,
        chamber: None,
    },
    OutputSpec {
        name: "F_mag",
        unit: "N",
        description: "magnetic force on the magnet valve body, pulling the air gap shut",
        get: |e| e.f_mag,
        chamber: None,
    },
    OutputSpec {
        name: "A_PV",
        unit: "m2",
        description: "streaming cross-section of the protection valve (25)",
        get: |e| e.a_pv,
        chamber: None,
    },
    OutputSpec {
        name: "A_MVin",
        unit: "m2",
        description: "magnet valve inlet cross-section",
        get: |e| e.a_mv_in,
        chamber: None,
    },
    OutputSpec {
        name: "A_MVexh",
        unit: "m2",
        description: "magnet valve exhaust cross-section",
        get: |e| e.a_mv_exh,
        chamber: None,
    },
    OutputSpec {
        name: "R_sum",
        unit: "A/(V.s)",
        description: "total magnetic resistance of the solenoid circuit (30)",
        get: |e| e.r_sum,
        chamber: None,
    },
    OutputSpec {
        name: "L",
        unit: "H",
        description: "solenoid inductance N^2/R_sum (20)",
        get: |e| e.inductance,
        chamber: None,
    },
];

//! The algebraic outputs of the model, by name, unit and description: what the FMU exposes
//! beside the states, and what the scenario runner records.

use super::equations::Evaluation;
use model_fields::{Field, Role};

/// One algebraic output: its declaration (name, unit, description) and how the model's
/// evaluation gives it.
#[derive(Clone, Copy, Debug)]
pub struct OutputSpec {
    pub field: Field,
    pub get: fn(&Evaluation<f64>) -> f64,
    /// `Some(k)`: the temperature of chamber `k` (from 0), which its mass and pressure give
    /// alone ([`chamber_temperature`](super::equations::chamber_temperature), the same bits
    /// as `get`), so that reading it needs no evaluation of the model
    pub chamber: Option<usize>,
}

/// Outputs of INTERFACE.md first, then further quantities worth watching.
pub const OUTPUTS: &[OutputSpec] = &[
    OutputSpec {
        field: Field::new(Role::Output, "T1", "K", 0.0, "input chamber temperature"),
        get: |e| e.t[0],
        chamber: Some(0),
    },
    OutputSpec {
        field: Field::new(Role::Output, "T2", "K", 0.0, "output chamber temperature"),
        get: |e| e.t[1],
        chamber: Some(1),
    },
    OutputSpec {
        field: Field::new(Role::Output, "T3", "K", 0.0, "control chamber temperature"),
        get: |e| e.t[2],
        chamber: Some(2),
    },
    OutputSpec {
        field: Field::new(Role::Output, "sigmaPV", "kg/s", 0.0, "protection valve flow, input to output chamber"),
        get: |e| e.sigma_pv,
        chamber: None,
    },
    OutputSpec {
        field: Field::new(Role::Output, "sigmaMVin", "kg/s", 0.0, "magnet valve inlet flow, input to control chamber"),
        get: |e| e.sigma_mv_in,
        chamber: None,
    },
    OutputSpec {
        field: Field::new(Role::Output, "sigmaMVexh", "kg/s", 0.0, "magnet valve exhaust flow, control chamber to environment"),
        get: |e| e.sigma_mv_exh,
        chamber: None,
    },
    OutputSpec {
        field: Field::new(Role::Output, "sigmaLeak", "kg/s", 0.0, "leak flow, output chamber to environment"),
        get: |e| e.sigma_leak,
        chamber: None,
    },
    OutputSpec {
        field: Field::new(Role::Output, "sPV", "m/s", 0.0, "gas speed at the protection valve's vena contracta"),
        get: |e| e.s_pv,
        chamber: None,
    },
    OutputSpec {
        field: Field::new(Role::Output, "sigmaCircuit", "kg/s", 0.0, "flow out of the output chamber into the brake circuit: the input sigmaS (circuitPort = 1) or the flow through the circuit line to pCircuit (circuitPort = 2; < 0: back-flow)"),
        get: |e| e.sigma_s,
        chamber: None,
    },
];

/// Further algebraic quantities (exposed as local variables).
pub const LOCALS: &[OutputSpec] = &[
    OutputSpec {
        field: Field::new(
            Role::Local,
            "phi",
            "rad",
            0.0,
            "cone pitch angle of the pressure distribution (22)",
        ),
        get: |e| e.phi,
        chamber: None,
    },
    OutputSpec {
        field: Field::new(
            Role::Local,
            "db",
            "m",
            0.0,
            "boundary diameter between the p1 and p2 surfaces of the piston",
        ),
        get: |e| e.db,
        chamber: None,
    },
    OutputSpec {
        field: Field::new(
            Role::Local,
            "F_PV1",
            "N",
            0.0,
            "force of the input pressure on the piston's ring surface (23)",
        ),
        get: |e| e.f_pv1,
        chamber: None,
    },
    OutputSpec {
        field: Field::new(
            Role::Local,
            "F_PV2",
            "N",
            0.0,
            "force of the output pressure on the piston's inner surface (24)",
        ),
        get: |e| e.f_pv2,
        chamber: None,
    },
    OutputSpec {
        field: Field::new(
            Role::Local,
            "F_PVlim",
            "N",
            0.0,
            "stroke limiter force on the piston (1)-(3)",
        ),
        get: |e| e.f_pv_lim,
        chamber: None,
    },
    OutputSpec {
        field: Field::new(
            Role::Local,
            "F_MVlim",
            "N",
            0.0,
            "stroke limiter force on the magnet valve body",
        ),
        get: |e| e.f_mv_lim,
        chamber: None,
    },
    OutputSpec {
        field: Field::new(
            Role::Local,
            "F_mag",
            "N",
            0.0,
            "magnetic force on the magnet valve body, pulling the air gap shut",
        ),
        get: |e| e.f_mag,
        chamber: None,
    },
    OutputSpec {
        field: Field::new(
            Role::Local,
            "A_PV",
            "m2",
            0.0,
            "streaming cross-section of the protection valve (25)",
        ),
        get: |e| e.a_pv,
        chamber: None,
    },
    OutputSpec {
        field: Field::new(
            Role::Local,
            "A_MVin",
            "m2",
            0.0,
            "magnet valve inlet cross-section",
        ),
        get: |e| e.a_mv_in,
        chamber: None,
    },
    OutputSpec {
        field: Field::new(
            Role::Local,
            "A_MVexh",
            "m2",
            0.0,
            "magnet valve exhaust cross-section",
        ),
        get: |e| e.a_mv_exh,
        chamber: None,
    },
    OutputSpec {
        field: Field::new(
            Role::Local,
            "R_sum",
            "A/(V.s)",
            0.0,
            "total magnetic resistance of the solenoid circuit (30)",
        ),
        get: |e| e.r_sum,
        chamber: None,
    },
    OutputSpec {
        field: Field::new(
            Role::Local,
            "L",
            "H",
            0.0,
            "solenoid inductance N^2/R_sum (20)",
        ),
        get: |e| e.inductance,
        chamber: None,
    },
];

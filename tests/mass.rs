//! The valve accounts for its mass: the chamber masses change by what the port outputs say
//! went through the ports (`mSupply - mCircuit - mExhaust - mLeak`), to round-off, whatever
//! the scenario, the inputs, the restarts and the events on the way. A model that lost or
//! made mass (or a quadrature integrated apart from the state) would be off by the solver's
//! tolerance, 1e-6, not by round-off.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

mod common;

use common::coupled::{input_vrs, scenario, start_values, CIRCUIT_K};
use common::master::{vr, Master};
use protection_valve::fmi::types::fmi2Status;
use protection_valve::model::state::{d, NI};
use protection_valve::simulation::Grid;

/// The user guide's bound on the mass balance, relative to the air handled.
const MASS_BOUND: f64 = 5e-11;

/// The largest imbalance over the run, relative to the mass at the start plus all supplied,
/// and the masses supplied, drawn by the circuit, exhausted and leaked at the end.
fn imbalance(name: &str, circuit: bool, noisy_u: bool) -> (f64, [f64; 4]) {
    let scn = scenario(name);
    let input_vrs = input_vrs();
    let start = start_values(&scn);
    let mut m = Master::start(name, 1e-6, scn.stop_time, &start);
    let chambers = [vr("m1"), vr("m2"), vr("m3")];
    let ports = [vr("mSupply"), vr("mCircuit"), vr("mExhaust"), vr("mLeak")];
    let total = |m: &Master| m.get(&chambers).iter().sum::<f64>();
    let m0 = total(&m);
    let p2 = vr("p2");
    let mut worst: f64 = 0.0;
    let mut through = [0.0; 4];
    let mut wobble = 1.0;
    let points = Grid::Multiply(1e-3).points(scn.stop_time, &scn.switch_times());
    for pair in points.windows(2) {
        let (t, next) = (pair[0], pair[1]);
        let mut u = scn.inputs_at(t).values();
        if circuit {
            u[d::SIGMA_S] = (CIRCUIT_K * (m.get(&[p2])[0] - 6e5)).max(0.0);
        }
        if noisy_u {
            wobble = -wobble;
            u[NI - 1] += 0.05 * wobble;
        }
        let set: Vec<(u32, f64)> = input_vrs.iter().copied().zip(u).collect();
        assert_eq!(m.set(&set), fmi2Status::OK, "{}", m.log());
        assert_eq!(m.step(next - t), fmi2Status::OK, "{}", m.log());
        let q = m.get(&ports);
        through.copy_from_slice(&q);
        let balance = (total(&m) - m0) - (q[0] - q[1] - q[2] - q[3]);
        worst = worst.max(balance.abs() / (m0 + q[0].abs()));
    }
    (worst, through)
}

#[test]
fn chamber_masses_change_by_what_went_through_the_ports() {
    for (name, circuit, noisy_u) in [
        ("fill-up", false, false),
        ("fill-up", true, false),
        ("circuit-defect", false, true),
        ("pressure-limiting", true, true),
    ] {
        let (worst, [supply, drawn, exhausted, leaked]) = imbalance(name, circuit, noisy_u);
        println!(
            "{name} (circuit {circuit}, noisy U {noisy_u}): imbalance {worst:.1e}; supplied {supply:.3e} kg, drawn {drawn:.3e}, exhausted {exhausted:.3e}, leaked {leaked:.3e}"
        );
        // Round-off of the stiff linear solves (a residual of eps times the iteration matrix
        // per stage) is what remains: a few 1e-11 over the runs here (the user guide: below 5e-11).
        assert!(worst < MASS_BOUND, "{name}: mass imbalance {worst:e}");
        if name == "fill-up" {
            assert!(supply > 0.0, "{name}: nothing supplied");
        }
        if circuit {
            assert!(drawn > 0.0, "{name}: the circuit drew nothing");
        }
        if name == "circuit-defect" {
            assert!(leaked > 0.0, "{name}: nothing leaked");
        }
        if name == "pressure-limiting" {
            assert!(
                exhausted > 0.0,
                "{name}: the magnet valve exhausted nothing"
            );
        }
    }
}

/// By pressure the circuit port's flow is the line's, a function of the state: the balance
/// holds as tightly, and what `sigmaCircuitNext` hands a circuit (its value at each point
/// times the step that follows) is `mCircuit` less at most one step's forecast error.
#[test]
fn by_pressure_the_line_is_accounted_for_and_sigma_circuit_next_hands_over_the_air() {
    let start = [
        (vr("circuitPort"), 2.0),
        (vr("p1"), 9e5),
        (vr("p2"), 6e5),
        (vr("p3"), 9e5),
        (vr("pCircuit"), 6e5),
        (vr("sigmaC"), 0.01),
    ];
    let mut m = Master::start("by-pressure", 1e-6, 20.0, &start);
    let chambers = [vr("m1"), vr("m2"), vr("m3")];
    let ports = [vr("mSupply"), vr("mCircuit"), vr("mExhaust"), vr("mLeak")];
    let (next, flow) = (vr("sigmaCircuitNext"), vr("sigmaCircuit"));
    let total = |m: &Master| m.get(&chambers).iter().sum::<f64>();
    let m0 = total(&m);
    let (h, mut handed, mut worst, mut largest_flow) = (0.01, 0.0, 0.0_f64, 0.0_f64);
    let mut backflow = false;
    for k in 0..1000 {
        let t = k as f64 * h;
        // The circuit's pressure swings around the chamber's; the magnet valve switches.
        let p_circuit = 6e5 + 3e5 * (t * 1.3).sin();
        let u = if (t * 2.0).fract() < 0.5 { 24.0 } else { 0.0 };
        assert_eq!(
            m.set(&[(vr("pCircuit"), p_circuit), (vr("U"), u)]),
            fmi2Status::OK
        );
        handed += m.get(&[next])[0] * h;
        assert_eq!(m.step(h), fmi2Status::OK, "{}", m.log());
        let q = m.get(&ports);
        let balance = (total(&m) - m0) - (q[0] - q[1] - q[2] - q[3]);
        worst = worst.max(balance.abs() / (m0 + q[0].abs()));
        let f = m.get(&[flow])[0];
        backflow |= f < 0.0;
        largest_flow = largest_flow.max(f.abs());
    }
    let through = m.get(&[vr("mCircuit")])[0];
    println!("imbalance {worst:.1e}; mCircuit {through:.4e} kg, handed {handed:.4e} kg");
    assert!(worst < MASS_BOUND, "mass imbalance {worst:e}");
    assert!(
        backflow && largest_flow > 1e-3,
        "the line carried {largest_flow} kg/s at most"
    );
    assert!(
        (through - handed).abs() <= largest_flow * h,
        "handed {handed}, through the port {through}"
    );
}

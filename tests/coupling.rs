//! The FMU inside a coupled loop, through its C API: inputs that change at every communication
//! point, as a compressor FMU, a brake circuit, a controller or a tool's signal source hands
//! them over. Every run of the matrix (the paper's three cases, 1 ms and 10 ms steps, five
//! kinds of input) completes without Discard, stays physical and agrees with the same run at
//! a ten times smaller tolerance. Also the input domains: round-off taken as the bound, a real
//! violation refused with Discard while the instance goes on.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

mod common;

use common::coupled::{run, run_lean, scenario, Drive, Trace, DRIVES};
use common::master::{vr, Master};
use protection_valve::fmi::types::fmi2Status;
use protection_valve::simulation::scenario::Scenario;

/// Masses, pressures and temperatures positive and plausible, strokes within their limiters.
fn assert_physical(scn: &Scenario, label: &str, tr: &Trace) {
    let p = scn.params().unwrap_or_default();
    for r in &tr.rows {
        let [p1, p2, p3, t1, t2, t3, m1, m2, m3, xpv, xmv] = *r;
        for (name, v) in [("p1", p1), ("p2", p2), ("p3", p3)] {
            assert!(v > 1e4 && v < 2e6, "{label}: {name} = {v} Pa");
        }
        for (name, v) in [("T1", t1), ("T2", t2), ("T3", t3)] {
            assert!(v > 100.0 && v < 600.0, "{label}: {name} = {v} K");
        }
        for (name, v) in [("m1", m1), ("m2", m2), ("m3", m3)] {
            assert!(v > 0.0, "{label}: {name} = {v} kg");
        }
        // The limiters let a body sink in by micrometres, never by a millimetre.
        assert!(xpv > -1e-5 && xpv < p.xPVmax + 1e-5, "{label}: xPV = {xpv}");
        assert!(xmv > -1e-5 && xmv < p.xMVmax + 1e-5, "{label}: xMV = {xmv}");
    }
}

fn matrix(name: &str) {
    let scn = scenario(name);
    let mut failures = Vec::new();
    for h in [1e-3, 1e-2] {
        for drive in DRIVES {
            let label = format!("{name}, {drive:?}, h = {h}");
            let (coarse, fine) = match (run(&scn, drive, h, 1e-6), run(&scn, drive, h, 1e-7)) {
                (Ok(c), Ok(f)) => (c, f),
                (Err(e), _) | (_, Err(e)) => {
                    failures.push(format!("{label}: {e}"));
                    continue;
                }
            };
            assert_physical(&scn, &label, &coarse);
            assert_physical(&scn, &label, &fine);
            assert_eq!(coarse.rows.len(), fine.rows.len());
            let mut devs = Vec::new();
            for (k, p) in ["p1", "p2", "p3"].iter().enumerate() {
                let dev = coarse.deviation(&fine, k, None);
                devs.push(format!("{p} {dev:.1e}"));
                if dev > 1e-4 {
                    failures.push(format!(
                        "{label}: {p} differs from the rtol 1e-7 run by {dev:.2e} of its range"
                    ));
                }
            }
            println!(
                "{label}: {} solver steps for {} points; deviations {}",
                coarse.counters[0],
                coarse.rows.len() - 1,
                devs.join(", ")
            );
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn fill_up_with_inputs_changing_at_every_point() {
    matrix("fill-up");
}

#[test]
fn circuit_defect_with_inputs_changing_at_every_point() {
    matrix("circuit-defect");
}

#[test]
fn pressure_limiting_with_inputs_changing_at_every_point() {
    matrix("pressure-limiting");
}

/// The lean master of the CVODE comparison (`U` set, `p1` and `p2` read, all the inputs only
/// at the scenario's switches) hands the solver what the importer's master does (every input
/// at every point): each case ends at the same `p2`, to the bit.
#[test]
fn a_lean_master_ends_where_an_importer_does() {
    for name in ["fill-up", "circuit-defect", "pressure-limiting"] {
        let scn = scenario(name);
        let importer = run(&scn, Drive::Held, 1e-3, 1e-5).unwrap_or_else(|e| panic!("{e}"));
        let lean = run_lean(&scn, 1e-3, 1e-5).unwrap_or_else(|e| panic!("{e}"));
        let end = importer.rows.last().map(|r| r[1]);
        assert_eq!(
            end.map(f64::to_bits),
            Some(lean.to_bits()),
            "{name}: {end:?} against {lean}"
        );
    }
}

/// With inputs that change at every point, the work per point is one restart: the step count
/// stays within 1.3 times the larger of the held-input steps and the communication points.
#[test]
fn a_changing_input_costs_one_restart_per_point() {
    for name in ["fill-up", "circuit-defect", "pressure-limiting"] {
        let scn = scenario(name);
        let held = run(&scn, Drive::Held, 1e-3, 1e-6).unwrap_or_else(|e| panic!("{e}"));
        let ramp = run(&scn, Drive::Ramp, 1e-3, 1e-6).unwrap_or_else(|e| panic!("{e}"));
        let points = (ramp.rows.len() - 1) as f64;
        let bound = 1.3 * points.max(held.counters[0] as f64);
        assert!(
            (ramp.counters[0] as f64) <= bound,
            "{name}: {} steps with a ramp, {} held, {points} points",
            ramp.counters[0],
            held.counters[0]
        );
    }
}

fn fill_up_master(name: &str) -> Master {
    let scn = scenario("fill-up");
    let start: Vec<(u32, f64)> = scn.start.iter().map(|(k, v)| (vr(k), *v)).collect();
    Master::start(name, 1e-6, scn.stop_time, &start)
}

#[test]
fn round_off_below_a_bound_is_taken_as_the_bound() {
    let mut m = fill_up_master("round-off");
    let sigma_c = vr("sigmaC");
    assert_eq!(m.set(&[(sigma_c, -1e-18)]), fmi2Status::OK, "{}", m.log());
    assert_eq!(m.get(&[sigma_c]), vec![0.0]);
    assert_eq!(m.step(1e-3), fmi2Status::OK, "{}", m.log());
    // A temperature a few ulps above its upper bound likewise.
    let tc = vr("TC");
    assert_eq!(
        m.set(&[(tc, 1e4 * (1.0 + 2.0 * f64::EPSILON))]),
        fmi2Status::OK
    );
    assert_eq!(m.get(&[tc]), vec![1e4]);
}

#[test]
fn a_value_outside_its_domain_is_refused_with_discard_and_the_instance_goes_on() {
    let mut m = fill_up_master("domain");
    m.log_all();
    let (sigma_c, u) = (vr("sigmaC"), vr("U"));
    assert_eq!(m.set(&[(sigma_c, 0.02)]), fmi2Status::OK);
    assert_eq!(m.step(1e-3), fmi2Status::OK);
    // One call, one value refused and one taken.
    assert_eq!(
        m.set(&[(sigma_c, -1e-3), (u, 1.5)]),
        fmi2Status::Discard,
        "{}",
        m.log()
    );
    assert!(
        m.logged("sigmaC = -1e-3 kg/s is below its minimum 0e0 kg/s"),
        "{}",
        m.log()
    );
    assert!(m.logged("sigmaC keeps 2e-2 kg/s"), "{}", m.log());
    assert_eq!(m.get(&[sigma_c, u]), vec![0.02, 1.5]);
    // The instance is not in the error state: it steps on with the value it kept...
    let p1_before = m.get(&[vr("p1")])[0];
    assert_eq!(m.step(1e-3), fmi2Status::OK, "{}", m.log());
    assert!(m.get(&[vr("p1")])[0] > p1_before);
    // ...and takes the next valid value.
    assert_eq!(m.set(&[(sigma_c, 0.0)]), fmi2Status::OK);
    assert_eq!(m.step(1e-3), fmi2Status::OK);
    assert_eq!(m.get(&[sigma_c]), vec![0.0]);
    let penv = vr("penv");
    assert_eq!(m.set(&[(penv, 0.0)]), fmi2Status::Discard);
    assert!(
        m.logged("penv = 0e0 Pa is below its minimum 1e0 Pa"),
        "{}",
        m.log()
    );
    assert_eq!(m.get(&[penv]), vec![1e5]);
    assert_eq!(m.step(1e-3), fmi2Status::OK);
}

/// The same fill-up twice: quiet (the short path where it applies) and with every log
/// category on (the general path at every point).
fn quiet_and_logged() -> [Master; 2] {
    let quiet = fill_up_master("quiet");
    let logged = fill_up_master("logged");
    logged.log_all();
    [quiet, logged]
}

/// The references of `names`.
fn vrs(names: &[&str]) -> Vec<u32> {
    names.iter().map(|n| vr(n)).collect()
}

/// The two runs' values and solver counters at a point, the same to the bit.
fn assert_same_point(at: &str, got: &[(Vec<f64>, [i64; 5])]) {
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    let [(a, ca), (b, cb)] = got else {
        panic!("{at}: two runs expected");
    };
    assert_eq!(bits(a), bits(b), "{at}: {a:?} against {b:?}");
    assert_eq!(ca, cb, "{at}: the solver's counters");
}

/// A point inside the solver's last step with the inputs held takes a short path when nothing
/// is logged; with every log category on, every point takes the general one. Both answer
/// the same to the bit, through input switches, inputs set at every point, a value repeated,
/// one moved by round-off, and the unused `pCircuit` written.
#[test]
fn the_quiet_idle_point_answers_as_the_general_path() {
    // air drawn by the circuit, so that its port's accounting has something to count
    let drawn = [(vr("sigmaS"), 2e-5)];
    let mut masters = quiet_and_logged();
    for m in &masters {
        assert_eq!(m.set(&drawn), fmi2Status::OK);
    }
    let reads = vrs(&[
        "p1",
        "p2",
        "p3",
        "T2",
        "xPV",
        "xMV",
        "mCircuit",
        "sigmaCircuitStep",
        "sigmaCircuitNext",
    ]);
    let (u, sigma_c, p_circuit) = (vr("U"), vr("sigmaC"), vr("pCircuit"));
    let sigma0 = masters[0].get(&[sigma_c])[0];
    for k in 0..3000u32 {
        let mut values = Vec::new();
        match k {
            // the magnet valve switched on, and off again
            300 => values.push((u, 24.0)),
            900 => values.push((u, 0.0)),
            // the demand changing at every point for a while, then back
            1200..=1400 => values.push((sigma_c, sigma0 * (1.0 + 0.1 * f64::from(k % 7)))),
            1401 => values.push((sigma_c, sigma0)),
            // round-off: held by the solver, written by the shell
            1800 => values.push((sigma_c, sigma0 * (1.0 + 4.0 * f64::EPSILON))),
            2200 => values.push((p_circuit, 6e5)),
            2500 => values.push((vr("sigmaS"), 1e-5)),
            // the value held, set again
            _ => values.push((sigma_c, masters[0].get(&[sigma_c])[0])),
        }
        let mut got = Vec::new();
        for m in masters.iter_mut() {
            assert_eq!(m.set(&values), fmi2Status::OK, "point {k}: {}", m.log());
            assert_eq!(m.step(1e-3), fmi2Status::OK, "point {k}: {}", m.log());
            got.push((m.get(&reads), m.counters()));
        }
        assert_same_point(&format!("point {k}"), &got);
    }
    assert!(
        masters[1].logged("doStep"),
        "the logged master took the general path"
    );
}

/// How the test's master orders the valve and its companion at a point.
#[derive(Clone, Copy, Debug)]
enum Order {
    /// both from the outputs at the point, then both step
    Jacobi,
    /// the valve steps first; the companion takes its new outputs
    GaussSeidel,
}

/// A companion written here, not fitted to the valve: a brake circuit, one isothermal
/// reservoir fed through a line from the output chamber and drawn on by the brakes, and a
/// pulsing pressure limiter on the reservoir; the line and the limiter sampled at 100 Hz
/// and held between samples, as a controller's I/O is.
struct Circuit {
    /// reservoir pressure, Pa
    pc: f64,
    /// the line's flow and the voltage, as last sampled
    sigma: f64,
    u: f64,
    ticks: u32,
    switches: u32,
}

impl Circuit {
    const LINE: f64 = 1e-9; // kg/(s Pa)
    const DRAW: f64 = 3e-9; // kg/(s Pa) above ambient
    const STIFFNESS: f64 = 287.0 * 293.0 / 0.002; // R*T/V, Pa/kg
    const LIMIT: f64 = 1.8e5;

    /// Sample at `p2`: the line's flow, and the limiter's voltage, pulsed (four samples on,
    /// four off) while the reservoir is above its limit.
    fn sample(&mut self, p2: f64) {
        self.sigma = Self::LINE * (p2 - self.pc);
        self.ticks += 1;
        let u = if self.pc > Self::LIMIT && (self.ticks / 4).is_multiple_of(2) {
            24.0
        } else {
            0.0
        };
        if u != self.u {
            self.switches += 1;
        }
        self.u = u;
    }

    /// The reservoir over `h` with the held flow in and the brakes' draw out.
    fn step(&mut self, h: f64) {
        self.pc += h * Self::STIFFNESS * (self.sigma - Self::DRAW * (self.pc - 1e5));
    }
}

/// The quiet short path and the general one answer alike to the bit also when the inputs come
/// from a companion the test wrote (sampled, so that most points hold them), under a Jacobi
/// and a Gauss-Seidel master.
#[test]
fn the_quiet_path_holds_with_a_sampled_companion_under_jacobi_and_gauss_seidel() {
    let reads = vrs(&[
        "p1",
        "p2",
        "xPV",
        "mCircuit",
        "sigmaCircuitStep",
        "sigmaCircuitNext",
    ]);
    let (sigma_s, u) = (vr("sigmaS"), vr("U"));
    for order in [Order::Jacobi, Order::GaussSeidel] {
        let [quiet, logged] = quiet_and_logged();
        let mut runs = [(quiet, None::<Circuit>), (logged, None)];
        let (mut switches, mut idle, mut steps_before) = (0, 0, 0);
        for k in 0..6000u32 {
            let mut got = Vec::new();
            for (m, circuit) in runs.iter_mut() {
                let p2 = m.get(&reads)[1];
                let c = circuit.get_or_insert(Circuit {
                    pc: 1e5,
                    sigma: 0.0,
                    u: 0.0,
                    ticks: 0,
                    switches: 0,
                });
                let sampled = k % 10 == 0;
                if sampled && matches!(order, Order::Jacobi) {
                    c.sample(p2);
                }
                let values = [(sigma_s, c.sigma), (u, c.u)];
                assert_eq!(
                    m.set(&values),
                    fmi2Status::OK,
                    "{order:?} point {k}: {}",
                    m.log()
                );
                assert_eq!(
                    m.step(1e-3),
                    fmi2Status::OK,
                    "{order:?} point {k}: {}",
                    m.log()
                );
                let mut out = m.get(&reads);
                if sampled && matches!(order, Order::GaussSeidel) {
                    c.sample(out[1]);
                }
                c.step(1e-3);
                switches = c.switches;
                // the companion's reservoir compared too
                out.push(c.pc);
                got.push((out, m.counters()));
            }
            assert_same_point(&format!("{order:?} point {k}"), &got);
            if got[0].1[0] == steps_before {
                idle += 1;
            }
            steps_before = got[0].1[0];
        }
        // the limiter acted, and many points fell inside a solver step
        assert!(
            switches >= 10,
            "{order:?}: the limiter switched {switches} times"
        );
        assert!(
            idle >= 1000,
            "{order:?}: {idle} of 6 000 points took no solver step"
        );
    }
}

/// The quick paths are taken: at the points of a fill-up with the inputs held, the set of the
/// value held, the step inside the solver's last step and the get of two states are each
/// answered by a quick path at almost every point; with every log category on, no step is.
/// (Without this, the comparison above would pass with the quick paths dead.)
#[cfg(feature = "path-counters")]
#[test]
fn the_quick_paths_answer_the_held_points_and_only_the_quiet_ones() {
    use fmi_shell::ffi::path_counters::counts;
    let reads = vrs(&["p1", "p2"]);
    let sigma_c = vr("sigmaC");
    for logged in [false, true] {
        let mut m = fill_up_master(if logged { "logged" } else { "quiet" });
        if logged {
            m.log_all();
        }
        let held = m.get(&[sigma_c])[0];
        let points = 2000u64;
        let (q0, w0) = counts();
        for k in 0..points {
            assert_eq!(m.set(&[(sigma_c, held)]), fmi2Status::OK, "point {k}");
            assert_eq!(m.step(1e-3), fmi2Status::OK, "point {k}: {}", m.log());
            assert_eq!(m.get(&reads).len(), 2);
        }
        let (quick, whole) = (counts().0 - q0, counts().1 - w0);
        println!("logged {logged}: {quick} calls answered quickly, {whole} the whole way");
        assert_eq!(
            quick + whole,
            3 * points,
            "every set, step and get is counted once"
        );
        if logged {
            // a step with a log category on goes the whole way (it may have lines to log);
            // a set of the value held and a get log nothing, and stay quick
            assert_eq!(
                whole, points,
                "a logged instance's steps take the whole way"
            );
            assert_eq!(quick, 2 * points);
        } else {
            // the solver steps about every 30 points (the fill-up held): those steps, and the
            // calls after them, go the whole way
            assert!(
                quick >= 3 * points * 9 / 10,
                "only {quick} of {} calls quick",
                3 * points
            );
        }
    }
}

//! `fmi2GetRealOutputDerivatives` (`maxOutputDerivativeOrder="1"`): the first derivative of
//! every Real output at the end of a step, with the inputs held, against differences of the
//! outputs over short steps taken from a saved FMU state (extrapolated to O(h^2)); bad
//! arguments refused with the reason.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

mod common;

use common::master::{vr, Master};
use protection_valve::fmi::exports::*;
use protection_valve::fmi::types::*;
use protection_valve::fmi::variables::{table, Causality, VarType};

/// The outputs after a step of `h` from the saved state `s`, which is restored after.
fn after(m: &mut Master, s: fmi2FMUstate, vrs: &[u32], h: f64) -> Vec<f64> {
    let t = m.t;
    assert_eq!(m.step(h), fmi2Status::OK, "{}", m.log());
    let y = m.get(vrs);
    // SAFETY: s is a state of this instance.
    let set = unsafe { fmi2SetFMUstate(m.component(), s) };
    assert_eq!(set, fmi2Status::OK);
    m.t = t;
    y
}

#[test]
fn output_derivatives_are_the_outputs_rates_at_the_end_of_a_step() {
    // (name, value reference, a rate below which two answers count alike: the differences
    // carry the solver's error at rtol 1e-11 divided by the 0.1 ms step; a body resting on its
    // limiter rings at 11 and 19 kHz by nanometres, which a 0.1 ms difference averages out)
    let floor = |unit: &str| match unit {
        "Pa" => 1.0,
        "K" => 1e-3,
        "m/s" => 1e-3,
        "m" => 1e-6,
        "A" => 1e-6,
        _ => 1e-9,
    };
    let outputs: Vec<(String, u32, f64)> = table()
        .iter()
        .filter(|v| v.ty == VarType::Real && v.causality == Causality::Output)
        .map(|v| (v.name.to_string(), v.vr, floor(v.unit)))
        .collect();
    let vrs: Vec<u32> = outputs.iter().map(|o| o.1).collect();
    let orders = vec![1; vrs.len()];
    // The fill-up before the valve opens and while both pressures rise together, and the
    // circuit port by pressure with air flowing back from the circuit.
    type Case = (&'static str, Vec<(u32, f64)>, f64);
    let cases: [Case; 3] = [
        ("fill-up, shut", vec![], 0.5),
        ("fill-up, open", vec![], 3.0),
        (
            "by pressure",
            vec![
                (vr("circuitPort"), 2.0),
                (vr("p2"), 6e5),
                (vr("pCircuit"), 6.5e5),
            ],
            0.05,
        ),
    ];
    for (case, start, t) in cases {
        let mut m = Master::start(case, 1e-11, 10.0, &start);
        assert_eq!(m.step(t), fmi2Status::OK, "{}", m.log());
        let (status, d) = m.output_derivatives(&vrs, &orders);
        assert_eq!(status, fmi2Status::OK, "{}", m.log());
        let y0 = m.get(&vrs);
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: a live instance; s receives a new state.
        let got = unsafe { fmi2GetFMUstate(m.component(), &mut s) };
        assert_eq!(got, fmi2Status::OK);
        let h = 1e-4;
        let (y1, y2) = (after(&mut m, s, &vrs, h), after(&mut m, s, &vrs, h / 2.0));
        // SAFETY: s is a state of this instance, freed once.
        let freed = unsafe { fmi2FreeFMUstate(m.component(), &mut s) };
        assert_eq!(freed, fmi2Status::OK);
        for (k, (name, _, floor)) in outputs.iter().enumerate() {
            // The step outputs hold over a step: their derivative is 0 by definition.
            if name.starts_with("sigmaCircuitS") || name.starts_with("sigmaCircuitN") {
                assert_eq!(d[k], 0.0, "{case}: {name}");
                continue;
            }
            let (coarse, fine) = ((y1[k] - y0[k]) / h, (y2[k] - y0[k]) / (h / 2.0));
            let fd = 2.0 * fine - coarse;
            let scale = d[k].abs().max(fd.abs()).max(*floor);
            let rel = (d[k] - fd).abs() / scale;
            assert!(
                rel < 2e-3,
                "{case}: d{name}/dt = {} against {fd} from differences (rel {rel:.1e})",
                d[k]
            );
        }
    }
}

#[test]
fn bad_output_derivative_requests_are_refused_with_the_reason() {
    let m = Master::start("bad-od", 1e-6, 1.0, &[]);
    for (vrs, orders, needle) in [
        (vec![vr("sigmaC")], vec![1], "not an output"),
        (vec![vr("p2")], vec![2], "order 2"),
        (vec![vr("p2")], vec![0], "order 0"),
        (vec![123_456], vec![1], "unknown"),
    ] {
        let m2 = Master::start("bad-od-each", 1e-6, 1.0, &[]);
        let (status, _) = m2.output_derivatives(&vrs, &orders);
        assert_eq!(status, fmi2Status::Error, "{needle}");
        assert!(m2.logged(needle), "{needle}: {}", m2.log());
    }
    // Before initialisation: not allowed.
    let (m3, _) = Master::initialising("od-init", 1e-6);
    let (status, _) = m3.output_derivatives(&[vr("p2")], &[1]);
    assert_eq!(status, fmi2Status::Error);
    drop(m);
}

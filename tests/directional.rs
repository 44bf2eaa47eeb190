//! `fmi2GetDirectionalDerivative` through the C API, as an importer calls it: the products of
//! the Jacobians of the state derivatives and of the outputs with respect to the states and
//! the inputs, against central differences of the FMU's own outputs and derivatives, at 1000
//! random points covering every hybrid state; and its refusals.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]
#![allow(clippy::needless_range_loop)]

mod common;

use common::master::{vr, Master};
use common::sample::{mode_of, near_tracked_surface, random_sample, Rng};
use protection_valve::fmi::types::fmi2Status;
use protection_valve::fmi::variables::{table, Causality, VarType};
use protection_valve::model::mode::{HybridReport, N_HYBRID_STATES};
use protection_valve::model::state::{q, INPUTS};
use protection_valve::model::{Inputs, Params, NQ};

/// The FMU at state `x` with `inputs`: start values and the start temperatures that give the
/// masses, a leak (the default has none), initialised.
fn at(x: &[f64; NQ], inputs: &Inputs, p: &Params) -> Master {
    let mut values = vec![(vr("dS"), p.dS)];
    let vols = [p.V1, p.V2, p.V3];
    for (k, (t0, v)) in ["T1_0", "T2_0", "T3_0"].into_iter().zip(vols).enumerate() {
        let (m, pr) = (x[2 * k], x[2 * k + 1]);
        values.push((vr(t0), pr * v / (m * p.R)));
        values.push((vr(q::NAMES[2 * k + 1]), pr));
    }
    for k in [q::XPV, q::VPV, q::XMV, q::VMV, q::I] {
        values.push((vr(q::NAMES[k]), x[k]));
    }
    for (k, spec) in INPUTS.iter().enumerate() {
        values.push((vr(spec.name), inputs.get(k).unwrap_or(f64::NAN)));
    }
    Master::start("dd", 1e-6, 1.0, &values)
}

/// The unknowns (every output and state derivative) and the knowns (states, then inputs).
/// The circuit port's step outputs are left out: they hold what the last step handed over,
/// fixed when it ended, so no known of the present point moves them (their directional
/// derivative is 0) while a run started elsewhere starts them elsewhere.
fn references() -> (Vec<u32>, Vec<u32>) {
    let t = table();
    let unknowns = t
        .iter()
        .filter(|v| {
            v.ty == VarType::Real && (v.causality == Causality::Output || v.derivative_of.is_some())
        })
        .filter(|v| !matches!(v.name, "sigmaCircuitStep" | "sigmaCircuitNext"))
        .map(|v| v.vr)
        .collect();
    let knowns = q::NAMES
        .iter()
        .map(|n| vr(n))
        .chain(INPUTS.iter().map(|i| vr(i.name)))
        .collect();
    (unknowns, knowns)
}

#[test]
fn directional_derivatives_equal_central_differences_over_every_hybrid_state() {
    let p = Params {
        dS: 2e-3,
        ..Params::default()
    };
    let (unknowns, knowns) = references();
    let mut rng = Rng(0xd1ec_7101);
    let mut seen = [false; N_HYBRID_STATES];
    let (mut checked, mut worst, mut worst_at) = (0, 0.0_f64, String::new());
    while checked < 1000 {
        let (x, inputs) = random_sample(&mut rng, &p);
        if near_tracked_surface(&x, &inputs, &p) {
            continue;
        }
        // A direction in every known at once, each scaled to its size.
        let mut scale = [1.0; NQ];
        scale[..6].copy_from_slice(&x[..6]);
        (scale[q::XPV], scale[q::XMV]) = (p.xPVmax, p.xMVmax);
        let mut seed: Vec<f64> = scale.iter().map(|s| s * rng.uniform(-1.0, 1.0)).collect();
        seed.extend(
            INPUTS
                .iter()
                .map(|i| protection_valve::model::state::nominal(i) * rng.uniform(-1.0, 1.0)),
        );
        let shifted = |step: f64| {
            let mut y = x;
            for k in 0..NQ {
                y[k] += step * seed[k];
            }
            let mut i = inputs;
            for k in 0..INPUTS.len() {
                i.set(k, inputs.get(k).unwrap_or(0.0) + step * seed[NQ + k]);
            }
            (y, i)
        };
        // Central differences at h and h/2, extrapolated (Richardson): the truncation error
        // falls to O(h^4), so h can be large enough for round-off (eps*|y|/h) to stay small.
        let h = 1e-5;
        // A difference across a located surface differentiates two formulas.
        let mode = mode_of(&x, &p);
        if [h, -h].iter().any(|s| mode_of(&shifted(*s).0, &p) != mode) {
            continue;
        }
        let central = |step: f64| -> Vec<f64> {
            let ((xp, ip), (xm, im)) = (shifted(step), shifted(-step));
            let (yp, ym) = (
                at(&xp, &ip, &p).get(&unknowns),
                at(&xm, &im, &p).get(&unknowns),
            );
            yp.iter()
                .zip(&ym)
                .map(|(a, b)| (a - b) / (2.0 * step))
                .collect()
        };
        let (coarse, fine) = (central(h), central(h / 2.0));
        let base = at(&x, &inputs, &p);
        let (status, dd) = base.directional(&unknowns, &knowns, &seed);
        assert_eq!(status, fmi2Status::OK, "{}", base.log());
        let y0 = base.get(&unknowns);
        for (j, vr) in unknowns.iter().enumerate() {
            let fd = (4.0 * fine[j] - coarse[j]) / 3.0;
            // Relative to the larger of the two, and at least to 1e-4 of the quantity's own
            // size per unit of the seed, where the differences' round-off (eps*|y|/h) lies.
            let size = dd[j].abs().max(fd.abs()).max(1e-4 * y0[j].abs());
            let err = if size > 0.0 {
                (dd[j] - fd).abs() / size
            } else {
                0.0
            };
            if err > worst {
                worst = err;
                worst_at = format!(
                    "vr {vr}: directional {} against central {fd} at {x:?}",
                    dd[j]
                );
            }
        }
        for g in HybridReport::of(&x, &inputs, &p).global_indices() {
            seen[g] = true;
        }
        checked += 1;
    }
    println!("worst relative deviation over {checked} points: {worst:.2e} ({worst_at})");
    let missed: Vec<usize> = (0..N_HYBRID_STATES).filter(|g| !seen[*g]).collect();
    assert!(missed.is_empty(), "hybrid states never visited: {missed:?}");
    assert!(worst <= 1e-6, "{worst:e}: {worst_at}");
}

#[test]
fn unknowns_must_be_outputs_or_derivatives_and_knowns_inputs_or_states() {
    let m = Master::start("dd", 1e-6, 1.0, &[]);
    let (p1, u, der_i) = (vr("p1"), vr("U"), vr("der(I)"));
    // der(I) along U: the paper's (43), R_sum/N^2, with nothing else moving.
    let (s, out) = m.directional(&[der_i, p1], &[u], &[1.0]);
    assert_eq!(s, fmi2Status::OK);
    assert!(out[0] > 0.0 && out[1] == 0.0, "{out:?}");
    // A parameter is not a known, a local not an unknown, a seed must be finite; each
    // refusal is an error that names the reason (and leaves that instance in its error state).
    for (unknowns, knowns, seed, needle) in [
        (
            vec![der_i],
            vec![vr("kappa")],
            vec![1.0],
            "neither an input nor a continuous state",
        ),
        (
            vec![vr("phi")],
            vec![u],
            vec![1.0],
            "neither an output nor a state derivative",
        ),
        (
            vec![der_i],
            vec![u],
            vec![f64::NAN],
            "expected a finite seed",
        ),
        (vec![9999], vec![u], vec![1.0], "9999"),
    ] {
        let m = Master::start("dd", 1e-6, 1.0, &[]);
        let (s, _) = m.directional(&unknowns, &knowns, &seed);
        assert_eq!(s, fmi2Status::Error, "{needle}");
        assert!(m.logged(needle), "{needle}: {}", m.log());
    }
}

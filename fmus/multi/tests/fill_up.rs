//! The fill-up sequence of four elements, and of five, on one gallery, integrated as one
//! system: each element lifts when the gallery reaches its seated force balance (MODEL.md),
//! in the order its spring preset gives, and elements of equal settings lift together.
// A test fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use hybrid_solver::{Config, Integrator, Observed};
use multi_circuit_valve::{index, GallerySystem};
use valve_model::gallery::{Gallery, GalleryInputs, GalleryParams};
use valve_model::params::Params;
use valve_model::state::q;

/// The spring preset that makes a seated element lift at `p_open` with its other chambers
/// at 1 bar.
fn preset_for(p: &Params, p_open: f64) -> f64 {
    let area = std::f64::consts::PI / 4.0 * (p.d1 * p.d1 - p.d2 * p.d2);
    (p_open - 1e5) * area / p.cPV
}

struct Lift {
    t: f64,
    p_gallery: f64,
    balance: f64,
}

/// Where each element lifts, with `opening[i]` the pressure its preset gives (`N = 2 + 9K`
/// states, `M = 6K` surfaces, `Q = 1 + 3K` ports), the gallery filled at 10 g/s.
fn fill_up<const K: usize, const N: usize, const M: usize, const Q: usize>(
    opening: [f64; K],
) -> Vec<Lift> {
    let base = Params::default();
    let elements = opening.map(|p_open| Params {
        x0PV: preset_for(&base, p_open),
        ..base.clone()
    });
    let gallery = Gallery::new(
        GalleryParams {
            volume: 2e-3,
            ..GalleryParams::default()
        },
        elements,
    );
    let mut inputs = GalleryInputs::<K>::default();
    (inputs.sigma_c, inputs.t_c) = (0.01, 293.0);
    for e in &mut inputs.elements {
        (e.sigma_s, e.u) = (0.0, 0.0);
    }
    let x0: [f64; N] = gallery.start(1e5, [1e5; K], [1e5; K]);
    let modes = gallery.modes_of(&x0, &inputs);
    let sys = GallerySystem::<K, N>::new(gallery.clone(), inputs);
    let mut solver: Integrator<N, _, Q> = Integrator::new(Config::default(), 0.0, x0, modes);
    let mut lifts: [Option<Lift>; K] = std::array::from_fn(|_| None);
    let mut t = 0.0;
    while t < 20.0 && lifts.iter().any(Option::is_none) {
        let target = t + 0.01;
        let mut segments = Vec::new();
        let _: [f64; N] = solver
            .advance::<_, M, _>(&sys, target, target, |o| {
                if let Observed::Segment(s) = o {
                    segments.push(s.clone());
                }
            })
            .expect("the fill-up integrates");
        for s in &segments {
            for (i, lift) in lifts.iter_mut().enumerate() {
                let k = index::<K>(i, q::XPV);
                if lift.is_some() || s.component_at(s.t_end, k).unwrap() <= 1e-5 {
                    continue;
                }
                // the first time in the segment past 1e-5 m, by bisection on the dense output
                let (mut lo, mut hi) = (s.t0, s.t_end);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if s.component_at(mid, k).unwrap() > 1e-5 {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                let x = s.at(hi);
                let (p2, p3) = (x[index::<K>(i, q::P2)], x[index::<K>(i, q::P3)]);
                *lift = Some(Lift {
                    t: hi,
                    p_gallery: x[q::P1],
                    balance: gallery.opening_pressure(i, p2, p3).unwrap(),
                });
            }
        }
        t = target;
    }
    lifts
        .into_iter()
        .map(|l| l.expect("every element lifts"))
        .collect()
}

/// Each lifts at its balance, the first two (of equal settings) together, the others in the
/// order of their presets.
fn check(lifts: &[Lift]) {
    for (i, l) in lifts.iter().enumerate() {
        println!(
            "element {}: lifts at {:.4} s, gallery {:.4} bar, seated balance {:.4} bar",
            i + 1,
            l.t,
            l.p_gallery / 1e5,
            l.balance / 1e5
        );
        assert!(
            (l.p_gallery - l.balance).abs() <= 0.01 * l.balance,
            "element {} lifts at {} bar, its balance {} bar",
            i + 1,
            l.p_gallery / 1e5,
            l.balance / 1e5
        );
    }
    // equal settings together, the others in the order of their presets
    assert!(
        (lifts[0].t - lifts[1].t).abs() <= 0.01,
        "{} {}",
        lifts[0].t,
        lifts[1].t
    );
    assert!(lifts.windows(2).skip(1).all(|w| w[0].t < w[1].t));
}

#[test]
fn four_elements_lift_at_their_balance_in_the_order_of_their_presets() {
    let lifts = fill_up::<4, 38, 24, 13>([6.0e5, 6.0e5, 6.6e5, 7.0e5]);
    check(&lifts);
    // and the gallery was held up by the open ones: it rose past each later opening pressure
    assert!(lifts[3].p_gallery > 6.9e5);
}

#[test]
fn five_elements_lift_at_their_balance_in_the_order_of_their_presets() {
    let lifts = fill_up::<5, 47, 30, 16>([6.0e5, 6.0e5, 6.6e5, 7.0e5, 7.4e5]);
    check(&lifts);
    assert!(lifts[4].p_gallery > 7.3e5);
}

//! The multi-circuit valve through the shell, as an importer drives it: its elements lift in
//! the order of their presets as the supply fills the gallery, its air is accounted for, and
//! an FMU state taken mid-run continues as the original.
// A test fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use fmi_shell::{Instance, Model};
use multi_circuit_valve::MultiCircuitValve;

type Part = Instance<MultiCircuitValve>;

/// A value reference by name, from the part's own table.
fn vr(name: &str) -> u32 {
    MultiCircuitValve::variables()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

fn get(i: &mut Part, names: &[&str]) -> Vec<f64> {
    let refs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let mut out = vec![0.0; refs.len()];
    assert!(i.get_real(&refs, &mut out).is_ok());
    out
}

/// Four elements, opening at 6.0, 6.0, 6.6 and 7.0 bar, on a 2 L gallery filled at 10 g/s
/// from 1 bar, their outlets closed (`sigmaS = 0` by flow).
fn filling() -> Part {
    let cpv = 15000.0;
    let area = std::f64::consts::PI / 4.0 * (0.023f64.powi(2) - 0.012f64.powi(2));
    let presets = [6.0e5, 6.0e5, 6.6e5, 7.0e5].map(|p: f64| (p - 1e5) * area / cpv);
    Instance::started(|i| {
        let mut names = vec!["gallery.p1Start".to_string(), "sigmaC".to_string()];
        let mut values = vec![1e5, 0.01];
        for (k, x0) in presets.iter().enumerate() {
            names.push(format!("element[{}].x0PV", k + 1));
            values.push(*x0);
            names.push(format!("element[{}].p2Start", k + 1));
            values.push(1e5);
            names.push(format!("element[{}].sigmaS", k + 1));
            values.push(0.0);
        }
        let refs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        i.set_real(&refs, &values)
    })
    .unwrap()
}

#[test]
fn elements_lift_in_the_order_of_their_presets_and_the_air_is_accounted_for() {
    let mut i = filling();
    let masses = |i: &mut Part| {
        let mut names = vec!["gallery.m1".to_string()];
        for k in 1..=4 {
            names.push(format!("element[{k}].m2"));
            names.push(format!("element[{k}].m3"));
        }
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        get(i, &names).iter().sum::<f64>()
    };
    let air0 = masses(&mut i);
    let (mut t, h) = (0.0, 0.01);
    let mut lifted = [None; 4];
    while t < 4.0 - 1e-9 {
        assert!(i.do_step(t, h).is_ok(), "step at {t}");
        t += h;
        let x = get(
            &mut i,
            &[
                "element[1].xPV",
                "element[2].xPV",
                "element[3].xPV",
                "element[4].xPV",
                "gallery.p1",
            ],
        );
        for (k, slot) in lifted.iter_mut().enumerate() {
            if slot.is_none() && x[k] > 1e-5 {
                *slot = Some((t, x[4]));
            }
        }
    }
    let lifted = lifted.map(|l| l.expect("every element lifts"));
    println!("lifts (t, gallery p1): {lifted:?}");
    // at the first point past the lift: the gallery within a 10 ms step's rise of the preset
    for ((t, p1), open) in lifted.iter().zip([6.0e5, 6.0e5, 6.6e5, 7.0e5]) {
        assert!(
            (p1 - open).abs() < 0.1e5,
            "lift at {t} s with the gallery at {p1} Pa, preset {open}"
        );
    }
    assert_eq!(lifted[0].0, lifted[1].0);
    assert!(lifted[1].0 < lifted[2].0 && lifted[2].0 < lifted[3].0);
    // the air: what the volumes gained is what came in less what left through the ports
    let mut names = vec!["mSupply".to_string()];
    for k in 1..=4 {
        for port in ["mCircuit", "mExhaust", "mLeak"] {
            names.push(format!("element[{k}].{port}"));
        }
    }
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let z = get(&mut i, &names);
    let net = z[0] - z[1..].iter().sum::<f64>();
    let gained = masses(&mut i) - air0;
    assert!((z[0] - 0.04).abs() < 1e-12, "mSupply = {}", z[0]);
    assert!(
        (gained - net).abs() <= 1e-6 * z[0],
        "gained {gained}, through the ports {net}"
    );
}

#[test]
fn a_state_taken_mid_run_continues_as_the_original() {
    let mut i = filling();
    let (mut t, h) = (0.0, 0.01);
    while t < 1.0 - 1e-9 {
        assert!(i.do_step(t, h).is_ok());
        t += h;
    }
    let bytes = fmi_shell::state::serialize(&i.core, i.guid());
    let watch = [
        "gallery.p1",
        "element[1].p2",
        "element[3].xPV",
        "element[4].p3",
        "mSupply",
    ];
    let run = |i: &mut Part, mut t: f64| {
        while t < 2.5 - 1e-9 {
            assert!(i.do_step(t, h).is_ok());
            t += h;
        }
        get(i, &watch)
    };
    let original = run(&mut i, t);
    let mut other = filling();
    let restored = fmi_shell::state::deserialize::<MultiCircuitValve>(&bytes, other.guid());
    assert!(other.set_core(restored.unwrap()).is_ok());
    assert_eq!(run(&mut other, t), original);
}

#[test]
fn an_input_outside_its_domain_is_refused_and_a_broken_parameter_named() {
    let mut i = filling();
    let u = vr("element[2].TS");
    let refused = i.set_real(&[u], &[-5.0]).err().map(|e| e.to_string());
    assert!(
        refused
            .as_deref()
            .is_some_and(|m| m.contains("element[2].TS")),
        "{refused:?}"
    );
    let mut j = Part::silent();
    assert!(j.setup_experiment(None, 0.0, None).is_ok());
    assert!(j.enter_initialization_mode().is_ok());
    assert!(j.set_real(&[vr("element[3].d2")], &[0.03]).is_ok());
    let why = j.exit_initialization_mode().err().map(|e| e.to_string());
    assert!(
        why.as_deref()
            .is_some_and(|m| m.contains("element[3]") && m.contains("d2")),
        "{why:?}"
    );
}

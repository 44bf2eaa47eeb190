//! The compressor's delivery, temperature and governor, against the relations of
//! docs/compressor.md worked by hand.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use air_compressor::Compressor;
use fmi_shell::{Instance, Status};

fn instance() -> Instance<Compressor> {
    Instance::started(|_| Ok(Status::Ok)).unwrap()
}

fn get(i: &mut Instance<Compressor>, vr: u32) -> f64 {
    let mut v = [0.0];
    assert!(i.get_real(&[vr], &mut v).is_ok());
    v[0]
}

#[test]
fn delivery_at_1500_rpm_and_8_bar_is_about_the_papers_10_g_per_s() {
    let mut i = instance();
    assert!(i.set_real(&[0], &[8e5]).is_ok());
    // By hand (docs/compressor.md): eta_v = 1 - 0.05*(8^(1/1.3) - 1) = 0.802455;
    // rho = 1e5/(287*293) = 1.189188 kg/m3; 0.85 * 0.802455 * 360e-6 m3 * 25 1/s * 1.189188
    // = 7.30016e-3 kg/s. Held to the six digits written here: a slip in the fourth digit
    // (0.8027, 7.302e-3) is 200 times this tolerance.
    let sigma = get(&mut i, 2);
    assert!((sigma / 7.30016e-3 - 1.0).abs() < 1e-6, "sigmaC = {sigma}");
    // T_d = 293 * 8^(0.3/1.3) = 473.4488 K; 30 % of the rise kept: 293 + 0.3*180.4488 =
    // 347.1346 K.
    let t = get(&mut i, 3);
    assert!((t - 347.1346).abs() < 1e-4, "TC = {t}");
    // The delivered mass is the held flow times the step.
    assert!(i.do_step(0.0, 2.0).is_ok());
    assert!((get(&mut i, 5) - 2.0 * sigma).abs() < 1e-15);
}

#[test]
fn the_governor_unloads_at_cut_out_and_loads_at_cut_in() {
    let mut i = instance();
    let unloaded = |i: &mut Instance<Compressor>, p: f64, t: f64| {
        assert!(i.set_real(&[0], &[p]).is_ok());
        assert!(i.do_step(t, 0.01).is_ok());
        let mut u = [0];
        assert!(i.get_integer(&[4], &mut u).is_ok());
        u[0]
    };
    let sequence = [
        (10e5, 0),
        (12.4e5, 0),
        (12.5e5, 1),
        (11.5e5, 1),
        (11.1e5, 1),
        (11.0e5, 0),
        (12.0e5, 0),
    ];
    for (k, (p, expected)) in sequence.into_iter().enumerate() {
        assert_eq!(unloaded(&mut i, p, k as f64 * 0.01), expected, "at {p} Pa");
    }
    // Unloaded, nothing is delivered.
    assert!(i.set_real(&[0], &[13e5]).is_ok());
    assert!(i.do_step(0.07, 0.01).is_ok());
    assert_eq!(get(&mut i, 2), 0.0);
}

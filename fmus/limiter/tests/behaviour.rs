//! The limiter decides at its sample instants only, whatever the communication step, with its
//! hysteresis band.

use fmi2_shell::logger::Logger;
use fmi2_shell::{Instance, Model};
use pressure_limiter::Limiter;

fn instance() -> Instance<Limiter> {
    let logger = Logger::new(
        None,
        std::ptr::null_mut(),
        c"t".to_owned(),
        Limiter::INFO.log_categories,
    );
    let mut i = Instance::<Limiter>::new(logger);
    let ok = i
        .setup_experiment(None, 0.0, None)
        .and_then(|_| i.enter_initialization_mode())
        .and_then(|_| i.exit_initialization_mode());
    assert!(ok.is_ok());
    i
}

/// The times `U` switched when the pressure follows `p(t)`, sampled by the master every `h`.
fn switches(h: f64, p: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
    let mut i = instance();
    let (mut out, mut u, mut t) = (Vec::new(), [0.0], 0.0);
    while t < 0.2 - 1e-12 {
        assert!(i.set_real(&[0], &[p(t)]).is_ok());
        assert!(i.do_step(t, h).is_ok());
        t += h;
        let before = u[0];
        assert!(i.get_real(&[1], &mut u).is_ok());
        if u[0] != before {
            out.push((t, u[0]));
        }
    }
    out
}

#[test]
fn u_switches_at_sample_instants_with_hysteresis() {
    // Rising through the band at 0.05 s, falling through it after 0.12 s.
    let p = |t: f64| {
        if t < 0.05 {
            8.0e5
        } else if t < 0.12 {
            8.7e5
        } else {
            8.55e5 - (t - 0.12) * 4.6875e5
        }
    };
    let fine = switches(1e-3, p);
    // Above target + band from 0.05 s: U on at the next sample (0.06 s); it stays on inside
    // the band, and goes off once p < target - band (8.4 bar, from 0.152 s): at 0.16 s.
    assert_eq!(fine.len(), 2, "{fine:?}");
    assert!(
        (fine[0].0 - 0.06).abs() < 1e-9 && fine[0].1 == 24.0,
        "{fine:?}"
    );
    assert!(
        (fine[1].0 - 0.16).abs() < 1e-9 && fine[1].1 == 0.0,
        "{fine:?}"
    );
    // A master stepping 5 ms sees the same sample instants (each lands on a point).
    let coarse = switches(5e-3, p);
    assert_eq!(coarse.len(), 2, "{coarse:?}");
    for (a, b) in fine.iter().zip(coarse.iter()) {
        assert!(
            (a.0 - b.0).abs() < 1e-9 && a.1 == b.1,
            "{fine:?} {coarse:?}"
        );
    }
}

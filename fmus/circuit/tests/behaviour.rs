//! The circuit fills from the valve, the brake chamber follows the brake valve, and the mass
//! balance holds to round-off.

use brake_circuit::Circuit;
use fmi2_shell::logger::Logger;
use fmi2_shell::Instance;

const P2: u32 = 0;
const DEMAND: u32 = 2;
const OUT: [u32; 5] = [5, 6, 7, 8, 3]; // pReservoir, pBrake, mTaken, mVented, sigmaS

fn instance() -> Instance<Circuit> {
    let logger = Logger::new(None, std::ptr::null_mut(), c"t".to_owned(), &[]);
    let mut i = Instance::<Circuit>::new(logger);
    let ok = i
        .setup_experiment(None, 0.0, None)
        .and_then(|_| i.enter_initialization_mode())
        .and_then(|_| i.exit_initialization_mode());
    assert!(ok.is_ok());
    i
}

fn get(i: &mut Instance<Circuit>) -> [f64; 5] {
    let mut v = [0.0; 5];
    assert!(i.get_real(&OUT, &mut v).is_ok());
    v
}

#[test]
fn the_reservoir_fills_the_brake_chamber_follows_and_the_mass_balance_holds() {
    let mut i = instance();
    // Air in the circuit at the start: 6 bar in 20 L, 1 bar in 1 L, at 293 K.
    let m0 = (6e5 * 0.02 + 1e5 * 0.001) / (287.0 * 293.0);
    let (mut t, h) = (0.0, 0.01);
    let run = |i: &mut Instance<Circuit>, p2: f64, demand: f64, secs: f64, t: &mut f64| {
        assert!(i.set_real(&[P2, DEMAND], &[p2, demand]).is_ok());
        for _ in 0..(secs / h).round() as usize {
            assert!(i.do_step(*t, h).is_ok());
            *t += h;
        }
        get(i)
    };
    // The valve at 9 bar: the reservoir fills through the 8 mm pipe up to 9 bar.
    let [pr, pb, taken, vented, sigma] = run(&mut i, 9e5, 0.0, 20.0, &mut t);
    assert!(pr > 8.9e5 && pr <= 9e5 + 1.0, "pReservoir = {pr}");
    assert!((pb - 1e5).abs() < 1.0, "pBrake = {pb}");
    assert!(
        taken > 0.02 && vented.abs() < 1e-9 && sigma >= 0.0,
        "{taken} {vented} {sigma}"
    );
    // Brakes applied: the 1 L chamber reaches the reservoir's pressure within half a second.
    let [pr2, pb2, ..] = run(&mut i, 9e5, 1.0, 0.5, &mut t);
    assert!(
        (pb2 - pr2).abs() < 0.05e5,
        "pBrake {pb2} against pReservoir {pr2}"
    );
    // Released: it vents to 1 bar.
    let [_, pb3, taken3, vented3, _] = run(&mut i, 9e5, 0.0, 1.0, &mut t);
    assert!(pb3 < 1.05e5, "pBrake = {pb3}");
    assert!(vented3 > 0.008, "vented {vented3}");
    // Mass: what is in the volumes now, against what came in and went out.
    let [pr4, pb4, ..] = get(&mut i);
    let now = (pr4 * 0.02 + pb4 * 0.001) / (287.0 * 293.0);
    let imbalance = ((now - m0) - (taken3 - vented3)).abs() / m0;
    assert!(imbalance < 1e-10, "mass imbalance {imbalance:e}");
}

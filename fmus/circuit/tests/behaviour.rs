//! The circuit fills from the valve, the brake chamber follows the brake valve, and the mass
//! balance holds to round-off.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use brake_circuit::Circuit;
use fmi_shell::{Instance, Status};

const P2: u32 = 0;
const DEMAND: u32 = 2;
const OUT: [u32; 5] = [5, 6, 7, 8, 3]; // pReservoir, pBrake, mTaken, mVented, sigmaS

fn instance() -> Instance<Circuit> {
    Instance::started(|_| Ok(Status::Ok)).unwrap()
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
        taken > 0.02 && vented.abs() < 1e-9 && sigma > -1e-9,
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

/// A stand-in for the valve's output chamber: 1 L of air at 293 K that only gives what it is
/// handed, coupled to the circuit Jacobi-style every `h` (outputs read, then inputs set,
/// then both stepped). Returns the chamber pressure and `sigmaSStep` at each point, and the
/// air the chamber gave against the circuit's `mTaken`.
fn coupled(v_port: f64, h: f64, secs: f64) -> (Vec<(f64, f64)>, f64, f64) {
    const V: f64 = 0.001;
    const C: f64 = 1.4 * 287.0 * 293.0 / V; // Pa per kg of an adiabatic 1 L chamber
    let mut i = Instance::<Circuit>::silent();
    assert!(i.setup_experiment(None, 0.0, None).is_ok());
    assert!(i.enter_initialization_mode().is_ok());
    // VPort; the valve's chamber at 9 bar against the reservoir at 6 bar.
    assert!(i.set_real(&[24, P2], &[v_port, 9e5]).is_ok());
    assert!(i.exit_initialization_mode().is_ok());
    let (mut p, mut given, mut trace) = (9e5, 0.0, Vec::new());
    for k in 0..(secs / h).round() as u32 {
        let mut sigma = [0.0];
        assert!(i.get_real(&[9], &mut sigma).is_ok());
        assert!(i.set_real(&[P2], &[p]).is_ok());
        trace.push((p, sigma[0]));
        assert!(i.do_step(f64::from(k) * h, h).is_ok());
        p -= C * sigma[0] * h;
        given += sigma[0] * h;
    }
    let mut taken = [0.0];
    assert!(i.get_real(&[7], &mut taken).is_ok());
    (trace, given, taken[0])
}

#[test]
fn at_10_ms_the_coupling_to_the_valves_chamber_settles_without_ringing() {
    let (trace, given, taken) = coupled(0.001, 0.01, 2.0);
    // The chamber empties into the reservoir: its pressure falls and never rises again, the
    // flow it is handed never turns negative, and it ends within 100 Pa of where the two
    // settle together (the chamber's fall per kg against the isothermal reservoir's rise).
    for w in trace.windows(2) {
        let ([a, b], [s, _]) = ([w[0].0, w[1].0], [w[0].1, w[1].1]);
        assert!(b <= a + 1.0 && s >= -1e-6, "{:?}", w);
    }
    let (c, r) = (1.4 * 287.0 * 293.0 / 0.001, 287.0 * 293.0 / 0.02);
    let settled = 6e5 + r * 3e5 / (c + r);
    let end = trace.last().map(|x| x.0).unwrap_or(0.0);
    assert!(
        (end - settled).abs() < 100.0,
        "chamber at {end} Pa, settled at {settled}"
    );
    // What it gave and what the circuit took differ by the last step's expectation only.
    assert!((given - taken).abs() < 1e-3 * taken, "{given} {taken}");
    // Held at the port instead (VPort = 0), the same coupling rings: the flow handed to the
    // chamber changes sign from point to point.
    let (held, ..) = coupled(0.0, 0.01, 2.0);
    let flips = held.windows(2).filter(|w| w[0].1 * w[1].1 < 0.0).count();
    assert!(flips > 50, "{flips} sign changes of sigmaSStep");
}

#[test]
fn the_brake_schedule_takes_a_time_a_rounding_short_of_a_switch_as_the_switch() {
    let mut c = <Circuit as fmi_shell::Model>::new();
    // Every 10 s from 5 s, for 1 s.
    let p = &mut c.system.params;
    (p.brake_period, p.brake_duration, p.brake_first) = (10.0, 1.0, 5.0);
    let s = &c.system;
    // 5 s and 6 s as an importer counting nanoseconds may hand them over.
    assert!(s.scheduled(5e9 * 1e-9 - 4e-15) && s.scheduled(5.0) && s.scheduled(5.99));
    assert!(!s.scheduled(6.0 - 4e-15) && !s.scheduled(6.0) && !s.scheduled(4.99));
    assert!(s.scheduled(145.0 - 2e-14) && !s.scheduled(146.0 - 2e-14));
}

#[test]
fn by_pressure_the_reservoir_takes_exactly_the_flow_it_is_handed() {
    const VALVE_PORT: u32 = 25;
    const SIGMA_VALVE: u32 = 26;
    // An instance with valvePort set, and whether it initialised.
    let with_port = |port: i32| {
        let mut i = Instance::<Circuit>::silent();
        let ok = i
            .setup_experiment(None, 0.0, None)
            .and_then(|_| i.enter_initialization_mode())
            .and_then(|_| i.set_integer(&[VALVE_PORT], &[port]))
            .and_then(|_| i.exit_initialization_mode());
        (i, ok.is_ok())
    };
    let (mut i, ok) = with_port(2);
    assert!(ok);
    // A different flow at every step, brake released: the reservoir gains exactly the air
    // handed, m = p*V/(R*T), and mTaken is the sum of the flows times the step.
    let (h, mut handed) = (0.01, 0.0);
    let m_res = |p: f64| p * 0.02 / (287.0 * 293.0);
    let [p_start, ..] = get(&mut i);
    for k in 0..200 {
        let sigma = 0.004 + 0.002 * (k as f64 * 0.3).sin();
        assert!(i.set_real(&[SIGMA_VALVE], &[sigma]).is_ok());
        assert!(i.do_step(k as f64 * h, h).is_ok());
        handed += sigma * h;
    }
    let [p_res, _, taken, vented, _] = get(&mut i);
    assert!(
        (taken - handed).abs() <= 1e-15 * handed.max(1.0),
        "{taken} {handed}"
    );
    let gained = m_res(p_res) - m_res(p_start);
    assert!(
        (gained - (handed - vented)).abs() <= 1e-9 * handed,
        "{gained} {handed} {vented}"
    );
    assert!(p_res > p_start + 3e4, "{p_res}");
    // valvePort is an Integer: a value other than 1 or 2 is refused when it is set, and the
    // parameter keeps its value (by flow).
    let mut i = Instance::<Circuit>::silent();
    let refused = i
        .set_integer(&[VALVE_PORT], &[3])
        .err()
        .map(|e| e.to_string());
    assert_eq!(
        refused.as_deref(),
        Some("parameter valvePort = 3 must be <= 2")
    );
    let mut port = [0];
    assert!(i.enter_initialization_mode().is_ok());
    assert!(i.get_integer(&[VALVE_PORT], &mut port).is_ok());
    assert_eq!(port, [1]);
    assert!(!with_port(0).1);
    // It is no Real.
    assert!(i.set_real(&[VALVE_PORT], &[2.0]).is_err());
}

/// A saved state of the circuit before valvePort became an Integer (commit 65dfbe3): its
/// GUID is another table's and its layout (format version 3: the parameters before the
/// inputs) is not the declaration's, and it is refused with the first reason found.
#[test]
fn a_state_saved_before_the_integer_selector_is_refused() {
    let bytes = include_bytes!("fixtures/circuit-state-65dfbe3.bin");
    let i = instance();
    let r = fmi_shell::state::deserialize::<Circuit>(bytes, i.guid());
    let why = r.err().map(|e| e.to_string()).unwrap_or_default();
    assert_eq!(
        why,
        "serialised state has format version 3, this FMU reads version 6"
    );
}

/// The circuit defect: the leak (`dLeak`) opens at `tLeak` and stays open, a broken line; before
/// it the circuit loses nothing.
#[test]
fn the_leak_opens_at_its_time_and_stays_open() {
    const D_LEAK: u32 = 14;
    const T_LEAK: u32 = 27;
    let mut i =
        Instance::<Circuit>::started(|i| i.set_real(&[D_LEAK, T_LEAK], &[0.008, 2.0])).unwrap();
    assert!(i.set_real(&[P2, DEMAND], &[6e5, 0.0]).is_ok());
    let (mut t, h) = (0.0, 0.01);
    let at = |i: &mut Instance<Circuit>, until: f64, t: &mut f64| {
        while *t < until - 1e-9 {
            assert!(i.do_step(*t, h).is_ok());
            *t += h;
        }
        get(i)
    };
    let [pr, _, _, vented, _] = at(&mut i, 1.99, &mut t);
    assert_eq!(vented, 0.0, "nothing leaks before tLeak");
    assert!((pr - 6e5).abs() < 1.0, "pReservoir = {pr}");
    let [pr, _, _, vented, sigma] = at(&mut i, 2.5, &mut t);
    // an 8 mm hole at 6 bar passes tens of grams a second; the pipe refills from the valve
    assert!(vented > 5e-3, "vented {vented}");
    assert!(
        pr < 5.9e5 && sigma > 1e-3,
        "pReservoir = {pr}, sigmaS = {sigma}"
    );
    let [_, _, _, later, _] = at(&mut i, 5.0, &mut t);
    assert!(
        later > vented + 0.02,
        "the leak stays open: {later} after {vented}"
    );
}

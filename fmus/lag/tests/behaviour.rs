//! The lag's discrete variables at work: `initialization = steadyState` starts it at rest,
//! `hold` stops it following its input.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use first_order_lag::Lag;
use fmi_shell::Instance;

const U: u32 = 0;
const Y: u32 = 1;
const K: u32 = 2;
const HOLD: u32 = 4;
const INITIALIZATION: u32 = 5;

fn instance(initialization: i32) -> Instance<Lag> {
    Instance::started(|i| {
        i.set_real(&[U, K], &[2.0, 3.0])?;
        i.set_integer(&[INITIALIZATION], &[initialization])
    })
    .unwrap()
}

fn y(i: &mut Instance<Lag>) -> f64 {
    let mut y = [f64::NAN];
    assert!(i.get_real(&[Y], &mut y).is_ok());
    y[0]
}

#[test]
fn steady_state_starts_at_rest_and_start_value_from_y() {
    let mut rest = instance(2);
    assert_eq!(y(&mut rest), 6.0);
    assert!(rest.do_step(0.0, 0.1).is_ok());
    assert_eq!(y(&mut rest), 6.0);
    let mut free = instance(1);
    assert_eq!(y(&mut free), 0.0);
    assert!(free.do_step(0.0, 0.1).is_ok());
    // one time constant: 6 (1 - 1/e)
    let expected = 6.0 * (1.0 - (-1.0f64).exp());
    assert!((y(&mut free) - expected).abs() < 1e-12, "{}", y(&mut free));
}

#[test]
fn hold_keeps_the_output_whatever_the_input() {
    let mut i = instance(1);
    assert!(i.do_step(0.0, 0.1).is_ok());
    let held = y(&mut i);
    assert!(i.set_boolean(&[HOLD], &[true]).is_ok());
    assert!(i.set_real(&[U], &[-5.0]).is_ok());
    for k in 1..10 {
        assert!(i.do_step(0.1 * k as f64, 0.1).is_ok());
    }
    assert_eq!(y(&mut i), held);
    let mut on = [false];
    assert!(i.get_boolean(&[HOLD], &mut on).is_ok());
    assert_eq!(on, [true]);
    assert!(i.set_boolean(&[HOLD], &[false]).is_ok());
    assert!(i.do_step(1.0, 0.1).is_ok());
    assert!(y(&mut i) < held, "{} {held}", y(&mut i));
}

#[test]
fn an_initialization_that_is_no_item_is_refused_and_the_item_kept() {
    let mut i = Instance::<Lag>::silent();
    let why = i
        .set_integer(&[INITIALIZATION], &[3])
        .err()
        .map(|e| e.to_string());
    assert_eq!(
        why.as_deref(),
        Some("parameter initialization = 3 is no item of LagInitialization: expected one of 1 = startValue, 2 = steadyState")
    );
    assert!(i.enter_initialization_mode().is_ok());
    let mut kind = [0];
    assert!(i.get_integer(&[INITIALIZATION], &mut kind).is_ok());
    assert_eq!(kind, [1]);
}

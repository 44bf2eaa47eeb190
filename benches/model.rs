//! Prints the cost of one right-hand side and of one full Jacobian (`cargo bench --bench model`).
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use protection_valve::model::state::start_state;
use protection_valve::model::{rhs, rhs_and_jacobian, Inputs, Mode, Params};
use std::hint::black_box;
use std::time::Instant;

fn time_ns<F: FnMut()>(mut f: F) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..7 {
        let n = 200_000;
        let t = Instant::now();
        for _ in 0..n {
            f();
        }
        best = best.min(t.elapsed().as_secs_f64() * 1e9 / n as f64);
    }
    best
}

fn main() {
    let p = Params::default();
    // A fill-up state with the valve open and the magnet valve released.
    let x = start_state(&p, [7.3e5, 4e5, 1e5], [1e-3, 0.01, p.xMVmax, 0.0, 0.0]);
    let inputs = Inputs::default();
    let mode = Mode::of_state(&x, &inputs, &p);
    let f = time_ns(|| {
        black_box(rhs(black_box(&p), black_box(&x), &inputs.d, inputs.u, mode));
    });
    let j = time_ns(|| {
        black_box(rhs_and_jacobian(
            black_box(&p),
            black_box(&x),
            &inputs.d,
            inputs.u,
            mode,
        ));
    });
    println!("model bench (best of 7 x 200000 calls)");
    println!("  right-hand side          {f:8.1} ns");
    println!("  right-hand side + dF/dq  {j:8.1} ns  (forward-mode dual numbers, 11 directions)");
}

//! Bracketing root finder for event location on the dense output.

/// A root of `g` in `[a, b]`, where `g(a)` and `g(b)` differ in sign (or `g(b) == 0`), by the
/// Illinois variant of regula falsi. Returns the bracket's end on `b`'s side: the first point
/// known to be past the crossing, so that the state there is consistent with the new mode.
pub fn illinois<G: Fn(f64) -> f64>(g: G, mut a: f64, mut b: f64, tol: f64) -> (f64, usize) {
    let mut ga = g(a);
    let mut gb = g(b);
    let mut evals = 2;
    if gb == 0.0 {
        return (b, evals);
    }
    // Which end was kept last; halve its value when it is kept twice (Illinois).
    let mut side = 0i8;
    for _ in 0..200 {
        if (b - a).abs() <= tol {
            break;
        }
        let mut c = b - gb * (b - a) / (gb - ga);
        if !(c > a.min(b) && c < a.max(b)) {
            c = 0.5 * (a + b);
        }
        let gc = g(c);
        evals += 1;
        if gc == 0.0 {
            return (c, evals);
        }
        if (gc > 0.0) == (gb > 0.0) {
            b = c;
            gb = gc;
            if side == -1 {
                ga *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            ga = gc;
            if side == 1 {
                gb *= 0.5;
            }
            side = 1;
        }
    }
    (b, evals)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_roots_to_tolerance() {
        let (r, n) = illinois(|x| x * x * x - 2.0, 0.0, 3.0, 1e-14);
        assert!((r - 2f64.cbrt()).abs() < 1e-13, "{r}");
        assert!(n < 60, "{n} evaluations");
        let (r, _) = illinois(|x| (x - 0.3).tanh(), 1.0, 0.0, 1e-15);
        assert!((r - 0.3).abs() < 1e-14);
    }
}

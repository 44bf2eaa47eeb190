//! Dense LU factorisation with partial pivoting for the small fixed-size iteration matrix
//! `I/(gamma*h) - J`. Written out because nalgebra's `lu()` needs dimension bounds that do not
//! hold for a generic `const N`.

// Plain index loops: every index is below N by the loop bounds, so the compiler drops the
// checks, and the column loops stay simple enough to pipeline.
#![allow(
    clippy::needless_range_loop,
    clippy::manual_memcpy,
    clippy::indexing_slicing
)]

use nalgebra::{SMatrix, SVector};

pub struct Lu<const N: usize> {
    /// columns of the packed factors: L below the diagonal (unit diagonal implied), U on and
    /// above. Column storage lets both the elimination and the substitutions run as
    /// independent updates down a column instead of one long chain of dependent sums.
    cols: [[f64; N]; N],
    perm: [usize; N],
}

impl<const N: usize> Lu<N> {
    /// Factorise; `None` when a pivot vanishes or is not finite.
    pub fn new(a: SMatrix<f64, N, N>) -> Option<Self> {
        // Indices below are all < N by the loop bounds, which the compiler sees too.
        let mut cols = [[0.0; N]; N];
        for j in 0..N {
            for i in 0..N {
                cols[j][i] = a[(i, j)];
            }
        }
        let mut perm = [0usize; N];
        for (i, p) in perm.iter_mut().enumerate() {
            *p = i;
        }
        for k in 0..N {
            let mut piv = k;
            let mut best = cols[k][k].abs();
            for i in k + 1..N {
                let v = cols[k][i].abs();
                if v > best {
                    best = v;
                    piv = i;
                }
            }
            if best == 0.0 || !best.is_finite() {
                return None;
            }
            if piv != k {
                for col in cols.iter_mut() {
                    col.swap(piv, k);
                }
                perm.swap(piv, k);
            }
            let inv = 1.0 / cols[k][k];
            let mut l = [0.0; N];
            for i in k + 1..N {
                cols[k][i] *= inv;
                l[i] = cols[k][i];
            }
            for col in cols.iter_mut().skip(k + 1) {
                let u = col[k];
                if u != 0.0 {
                    for i in k + 1..N {
                        col[i] -= l[i] * u;
                    }
                }
            }
        }
        Some(Lu { cols, perm })
    }

    pub fn solve(&self, b: &SVector<f64, N>) -> SVector<f64, N> {
        // Indices below are all < N by the loop bounds, which the compiler sees too.
        let mut x = [0.0; N];
        for i in 0..N {
            x[i] = b[self.perm[i]];
        }
        for k in 0..N {
            let xk = x[k];
            let col = &self.cols[k];
            for i in k + 1..N {
                x[i] -= col[i] * xk;
            }
        }
        for k in (0..N).rev() {
            let col = &self.cols[k];
            x[k] /= col[k];
            let xk = x[k];
            for i in 0..k {
                x[i] -= col[i] * xk;
            }
        }
        SVector::<f64, N>::from(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_pivoting_system() {
        let a = SMatrix::<f64, 3, 3>::new(0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 1.0);
        let x = SVector::<f64, 3>::new(1.0, -2.0, 0.5);
        let lu = Lu::new(a);
        assert!(lu.is_some());
        if let Some(lu) = lu {
            let y = lu.solve(&(a * x));
            assert!((y - x).norm() < 1e-14);
        }
        assert!(Lu::new(SMatrix::<f64, 2, 2>::zeros()).is_none());
    }
}

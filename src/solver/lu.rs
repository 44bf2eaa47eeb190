//! Dense LU factorisation with partial pivoting for the small fixed-size iteration matrix
//! `I/(gamma*h) - J`. Written out because nalgebra's `lu()` needs dimension bounds that do not
//! hold for a generic `const N`.

use nalgebra::{SMatrix, SVector};

pub struct Lu<const N: usize> {
    a: SMatrix<f64, N, N>,
    perm: [usize; N],
}

impl<const N: usize> Lu<N> {
    /// Factorise; `None` when a pivot vanishes or is not finite.
    pub fn new(mut a: SMatrix<f64, N, N>) -> Option<Self> {
        let mut perm = [0usize; N];
        for (i, p) in perm.iter_mut().enumerate() {
            *p = i;
        }
        for k in 0..N {
            let mut piv = k;
            let mut best = a[(k, k)].abs();
            for i in k + 1..N {
                let v = a[(i, k)].abs();
                if v > best {
                    best = v;
                    piv = i;
                }
            }
            if best == 0.0 || !best.is_finite() {
                return None;
            }
            if piv != k {
                a.swap_rows(piv, k);
                perm.swap(piv, k);
            }
            let inv = 1.0 / a[(k, k)];
            for i in k + 1..N {
                let l = a[(i, k)] * inv;
                a[(i, k)] = l;
                if l != 0.0 {
                    for j in k + 1..N {
                        a[(i, j)] -= l * a[(k, j)];
                    }
                }
            }
        }
        Some(Lu { a, perm })
    }

    pub fn solve(&self, b: &SVector<f64, N>) -> SVector<f64, N> {
        let mut x = SVector::<f64, N>::zeros();
        for (i, p) in self.perm.iter().enumerate() {
            x[i] = b[*p];
        }
        for i in 0..N {
            let mut s = x[i];
            for j in 0..i {
                s -= self.a[(i, j)] * x[j];
            }
            x[i] = s;
        }
        for i in (0..N).rev() {
            let mut s = x[i];
            for j in i + 1..N {
                s -= self.a[(i, j)] * x[j];
            }
            x[i] = s / self.a[(i, i)];
        }
        x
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

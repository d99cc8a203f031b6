//! Dense LU factorisation with partial pivoting, for the Newton corrector.

/// An LU factorisation `P A = L U` of a square matrix (row-major, `L` unit lower triangular
/// stored below the diagonal, `U` on and above it).
#[derive(Debug, Clone, PartialEq)]
pub struct LuFactors {
    n: usize,
    lu: Vec<f64>,
    perm: Vec<usize>,
}

/// Factors the `n x n` row-major matrix `a`. Returns `None` when a pivot is exactly zero or not
/// finite (the matrix is singular in floating point).
///
/// Float; backward stable in practice (partial pivoting), `O(n^3)`.
///
/// ```
/// use resultant_toolkit::ode::{lu_factor, lu_solve};
/// let lu = lu_factor(2, &[0.0, 2.0, 1.0, 1.0]).unwrap();
/// let mut b = [4.0, 3.0];
/// lu_solve(&lu, &mut b);
/// assert_eq!(b, [1.0, 2.0]);
/// ```
pub fn lu_factor(n: usize, a: &[f64]) -> Option<LuFactors> {
    assert_eq!(a.len(), n * n, "lu_factor: matrix must be n x n");
    let mut lu = a.to_vec();
    let mut perm: Vec<usize> = (0..n).collect();
    for k in 0..n {
        let (mut p, mut best) = (k, lu[k * n + k].abs());
        for i in k + 1..n {
            let v = lu[i * n + k].abs();
            if v > best {
                p = i;
                best = v;
            }
        }
        if best == 0.0 || !best.is_finite() {
            return None;
        }
        if p != k {
            for j in 0..n {
                lu.swap(k * n + j, p * n + j);
            }
            perm.swap(k, p);
        }
        let piv = lu[k * n + k];
        for i in k + 1..n {
            let l = lu[i * n + k] / piv;
            lu[i * n + k] = l;
            for j in k + 1..n {
                lu[i * n + j] -= l * lu[k * n + j];
            }
        }
    }
    Some(LuFactors { n, lu, perm })
}

/// Solves `A x = b` in place with the factors of `A`.
pub fn lu_solve(f: &LuFactors, b: &mut [f64]) {
    let n = f.n;
    let pb: Vec<f64> = f.perm.iter().map(|&p| b[p]).collect();
    b.copy_from_slice(&pb);
    for i in 0..n {
        let mut s = b[i];
        for j in 0..i {
            s -= f.lu[i * n + j] * b[j];
        }
        b[i] = s;
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for j in i + 1..n {
            s -= f.lu[i * n + j] * b[j];
        }
        b[i] = s / f.lu[i * n + i];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_3x3_system_needing_pivoting() {
        // A = [[1e-20, 1, 1], [1, 1, 0], [0, 1, 2]], x = (1, 2, 3) => b = A x
        let a = [1e-20, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 1.0, 2.0];
        let x = [1.0, 2.0, 3.0];
        let mut b = [1e-20 + 5.0, 3.0, 8.0];
        let lu = lu_factor(3, &a).unwrap();
        lu_solve(&lu, &mut b);
        for i in 0..3 {
            assert!((b[i] - x[i]).abs() < 1e-14);
        }
    }

    #[test]
    fn singular_matrix_is_reported() {
        assert!(lu_factor(2, &[1.0, 2.0, 2.0, 4.0]).is_none());
    }
}

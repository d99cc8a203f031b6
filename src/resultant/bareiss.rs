//! Fraction-free determinants (Bareiss) and the Sylvester-matrix definitions of resultant and
//! subresultants.

use crate::error::AlgebraError;
use crate::poly::{Ring, UPoly};

/// The determinant of a square matrix over an integral domain by Bareiss' fraction-free
/// elimination: after step `k` every entry is a `(k+1) x (k+1)` minor, and the division by the
/// previous pivot is exact (Sylvester's identity), so no fractions ever appear.
///
/// Cost: `O(n^3)` ring multiplications and exact divisions. Rows are swapped when a pivot
/// vanishes (each swap flips the sign). An empty matrix has determinant 1. Errors if the matrix
/// is not square.
///
/// ```
/// use resultant_toolkit::exact::Integer;
/// use resultant_toolkit::resultant::bareiss_determinant;
/// let m = vec![
///     vec![Integer::from(2), Integer::from(3)],
///     vec![Integer::from(5), Integer::from(7)],
/// ];
/// assert_eq!(bareiss_determinant(m).unwrap(), Integer::from(-1));
/// ```
pub fn bareiss_determinant<R: Ring>(mut m: Vec<Vec<R>>) -> Result<R, AlgebraError> {
    let n = m.len();
    if m.iter().any(|row| row.len() != n) {
        return Err(AlgebraError::LimitExceeded {
            what: "row length of a square matrix",
            value: 0,
            limit: n,
        });
    }
    if n == 0 {
        return Ok(R::one());
    }
    let mut negate = false;
    let mut prev = R::one();
    for k in 0..n - 1 {
        if m[k][k].is_zero() {
            match (k + 1..n).find(|&i| !m[i][k].is_zero()) {
                Some(i) => {
                    m.swap(k, i);
                    negate = !negate;
                }
                None => return Ok(R::zero()),
            }
        }
        let (top, bottom) = m.split_at_mut(k + 1);
        let pivot_row = &top[k];
        for row in bottom.iter_mut() {
            for j in k + 1..n {
                let t = row[j]
                    .try_mul(&pivot_row[k])?
                    .sub_ref(&row[k].try_mul(&pivot_row[j])?);
                row[j] = t.div_exact(&prev)?;
            }
            row[k] = R::zero();
        }
        prev = m[k][k].clone();
    }
    let d = m[n - 1][n - 1].clone();
    Ok(if negate { d.neg_ref() } else { d })
}

fn check_formal<R: Ring>(p: &UPoly<R>, formal: usize) -> Result<(), AlgebraError> {
    match p.degree() {
        Some(d) if d > formal => Err(AlgebraError::FormalDegreeTooSmall { formal, actual: d }),
        _ => Ok(()),
    }
}

/// The Sylvester matrix of `f` and `g` with formal degrees `m >= deg f`, `n >= deg g`: `n` rows of
/// shifted coefficients of `f` then `m` rows of `g`, highest power first (see the
/// [module documentation](super)).
pub fn sylvester_matrix<R: Ring>(
    f: &UPoly<R>,
    m: usize,
    g: &UPoly<R>,
    n: usize,
) -> Result<Vec<Vec<R>>, AlgebraError> {
    check_formal(f, m)?;
    check_formal(g, n)?;
    let size = m + n;
    let mut rows = Vec::with_capacity(size);
    for (p, deg, count) in [(f, m, n), (g, n, m)] {
        for k in 0..count {
            let mut row = vec![R::zero(); size];
            for i in 0..=deg {
                // coefficient of x^(deg - i) goes to column k + i
                row[k + i] = p.coeff(deg - i);
            }
            rows.push(row);
        }
    }
    Ok(rows)
}

/// `Res_{m,n}(f, g)`: the determinant of the Sylvester matrix with formal degrees `m`, `n`,
/// by Bareiss elimination. Exact over any integral domain (integers, rationals, polynomials).
///
/// Errors if a formal degree is below the actual degree. If both formal degrees are 0 the
/// resultant is 1 (empty determinant).
pub fn sylvester_resultant<R: Ring>(
    f: &UPoly<R>,
    m: usize,
    g: &UPoly<R>,
    n: usize,
) -> Result<R, AlgebraError> {
    super::degree_guard(f, n, g, m)?;
    bareiss_determinant(sylvester_matrix(f, m, g, n)?)
}

/// The `j`-th subresultant polynomial `S_j(f, g)` for formal degrees `m = deg f`, `n = deg g`
/// and `j < min(m, n)` (or `j <= n` when `n < m`), by its definition: with `M_j` the
/// `(m+n-2j) x (m+n-j)` matrix of the rows `x^{n-j-1-k} f` (`k < n-j`) and `x^{m-j-1-k} g`
/// (`k < m-j`), `S_j = sum_{i<=j} det(M_j^{(i)}) x^i`, where `M_j^{(i)}` keeps the first
/// `m+n-2j-1` columns and the column of `x^i`.
///
/// This is the slow, obviously-correct reference for [`super::SubresultantChain`].
pub fn subresultant_by_determinants<R: Ring>(
    f: &UPoly<R>,
    g: &UPoly<R>,
    j: usize,
) -> Result<UPoly<R>, AlgebraError> {
    let m = f.degree().ok_or(AlgebraError::ZeroPolynomial {
        context: "subresultant",
    })?;
    let n = g.degree().ok_or(AlgebraError::ZeroPolynomial {
        context: "subresultant",
    })?;
    if j > m.min(n) || (j == m.min(n) && m == n) {
        return Err(AlgebraError::LimitExceeded {
            what: "subresultant index",
            value: j,
            limit: m.min(n),
        });
    }
    let cols = m + n - j;
    let rows_count = m + n - 2 * j;
    let mut rows: Vec<Vec<R>> = Vec::with_capacity(rows_count);
    for (p, deg, count) in [(f, m, n - j), (g, n, m - j)] {
        for k in 0..count {
            let mut row = vec![R::zero(); cols];
            for i in 0..=deg {
                row[k + i] = p.coeff(deg - i);
            }
            rows.push(row);
        }
    }
    let lead = rows_count - 1;
    let mut coeffs = Vec::with_capacity(j + 1);
    for i in 0..=j {
        // column of x^i is cols - 1 - i
        let col = cols - 1 - i;
        let sq: Vec<Vec<R>> = rows
            .iter()
            .map(|r| {
                let mut v: Vec<R> = r[..lead].to_vec();
                v.push(r[col].clone());
                v
            })
            .collect();
        coeffs.push(bareiss_determinant(sq)?);
    }
    Ok(UPoly::new(coeffs))
}

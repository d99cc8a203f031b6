//! Resultants and subresultants of univariate polynomials over any integral domain.
//!
//! Two independent algorithms, cross-checked in the tests:
//!
//! - [`sylvester_resultant`]: the determinant of the Sylvester matrix with *formal* degrees,
//!   computed by fraction-free Bareiss elimination ([`bareiss_determinant`]);
//!   [`subresultant_by_determinants`] gives every subresultant the same way (the definition).
//! - [`SubresultantChain`]: Ducos' optimised subresultant polynomial remainder sequence,
//!   which yields the resultant and every subresultant with `O(n^2)` ring operations on
//!   polynomials whose coefficients stay of the size of minors (no fraction blow-up).
//!
//! For two quadratics [`resultant_quadratics`] evaluates the closed form
//! `(A1 C2 - A2 C1)^2 - (A1 B2 - A2 B1)(B1 C2 - B2 C1)`.
//!
//! Conventions. For `f = sum_{i<=m} f_i x^i` and `g = sum_{j<=n} g_j x^j` with formal degrees
//! `m, n`, the Sylvester matrix is the `(m+n) x (m+n)` matrix whose first `n` rows are the
//! coefficients of `x^{n-1-k} f` and last `m` rows those of `x^{m-1-k} g`, highest power first;
//! `Res_{m,n}(f, g)` is its determinant. With the true degrees this is the usual resultant,
//! `Res(f, g) = lc(f)^n prod_{g(r)=0 ...}` `= lc(f)^n prod_{f(r_i)=0} g(r_i)`. With a formal degree
//! above the true one (a zero leading coefficient), the determinant is the resultant of the
//! homogenised polynomials: e.g. `Res_{m,n}(f, g) = (-1)^m... ` vanishes if both leading
//! coefficients vanish, and otherwise equals `(+-) lc(f)^{n - deg g} Res(f, g)`; this is what
//! keeps a resultant with symbolic leading coefficients valid after specialisation.

mod bareiss;
mod subresultant;

pub use bareiss::{
    bareiss_determinant, subresultant_by_determinants, sylvester_matrix, sylvester_resultant,
};
pub use subresultant::{resultant, try_resultant, SubresultantChain};

use crate::error::AlgebraError;
use crate::poly::{Ring, UPoly};

/// Refuses, with a typed error, a resultant of `f` (rows: `n` copies) and `g` (`m` copies)
/// whose intermediate results could pass the coefficient ring's degree limit
/// ([`Ring::DEGREE_LIMIT`]): every coefficient of a subresultant is a minor of the Sylvester
/// matrix, of degree at most `n * deg(f's coefficients) + m * deg(g's coefficients)`, and the
/// algorithms multiply at most two such values before an exact division. Nothing to check
/// for rings without a limit.
pub(crate) fn degree_guard<R: Ring>(
    f: &UPoly<R>,
    n: usize,
    g: &UPoly<R>,
    m: usize,
) -> Result<(), AlgebraError> {
    let Some(limit) = R::DEGREE_LIMIT else {
        return Ok(());
    };
    let df = f.coeffs().iter().map(Ring::limit_degree).max().unwrap_or(0) as u128;
    let dg = g.coeffs().iter().map(Ring::limit_degree).max().unwrap_or(0) as u128;
    let bound = 2 * (n as u128 * df + m as u128 * dg);
    if bound > limit as u128 {
        return Err(AlgebraError::LimitExceeded {
            what: "degree the resultant's intermediate coefficients may reach",
            value: usize::try_from(bound).unwrap_or(usize::MAX),
            limit: limit as usize,
        });
    }
    Ok(())
}

/// `Res_x(f1, f2)` of two polynomials of formal degree 2, by the closed form
/// `(A1 C2 - A2 C1)^2 - (A1 B2 - A2 B1)(B1 C2 - B2 C1)` for `f_i = A_i x^2 + B_i x + C_i`
/// (exact; equal to the 4x4 Sylvester determinant with formal degrees (2, 2)).
///
/// ```
/// use resultant_toolkit::poly::ZPoly;
/// use resultant_toolkit::resultant::{resultant_quadratics, sylvester_resultant};
/// let f = ZPoly::from_i64s(&[-2, 0, 1]);
/// let g = ZPoly::from_i64s(&[3, 1, 1]);
/// assert_eq!(resultant_quadratics(&f, &g), sylvester_resultant(&f, 2, &g, 2).unwrap());
/// ```
pub fn resultant_quadratics<R: Ring>(f1: &UPoly<R>, f2: &UPoly<R>) -> R {
    let [c1, b1, a1] = [0, 1, 2].map(|i| f1.coeff(i));
    let [c2, b2, a2] = [0, 1, 2].map(|i| f2.coeff(i));
    let ac = a1.mul_ref(&c2).sub_ref(&a2.mul_ref(&c1));
    let ab = a1.mul_ref(&b2).sub_ref(&a2.mul_ref(&b1));
    let bc = b1.mul_ref(&c2).sub_ref(&b2.mul_ref(&c1));
    ac.mul_ref(&ac).sub_ref(&ab.mul_ref(&bc))
}

/// The first subresultant of two formal quadratics as the pair `(s11, s10)` with
/// `S_1 = s11 x + s10`, where `s11 = A1 B2 - A2 B1` and `s10 = A1 C2 - A2 C1`
/// (this is `S_1` up to sign; its root `x = -s10/s11` is the common root of `f1` and `f2` when
/// they share exactly one root and `s11 != 0`).
pub fn first_subresultant_quadratics<R: Ring>(f1: &UPoly<R>, f2: &UPoly<R>) -> (R, R) {
    let [c1, b1, a1] = [0, 1, 2].map(|i| f1.coeff(i));
    let [c2, b2, a2] = [0, 1, 2].map(|i| f2.coeff(i));
    (
        a1.mul_ref(&b2).sub_ref(&a2.mul_ref(&b1)),
        a1.mul_ref(&c2).sub_ref(&a2.mul_ref(&c1)),
    )
}

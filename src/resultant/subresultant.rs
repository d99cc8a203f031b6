//! Ducos' optimised subresultant PRS.
//!
//! Reference: L. Ducos, "Optimizations of the subresultant algorithm", J. Pure Appl. Algebra 145
//! (2000) 149-163. Two optimisations over the classical subresultant PRS: Lazard's trick for the
//! defective (non-regular) steps, `S_e = lc(S_{d-1})^{delta-1} S_{d-1} / s_d^{delta-1}` computed by
//! binary powering with exact divisions, and the reduction that computes `S_{e-1}` from
//! `S_d, S_{d-1}, S_e` without the large pseudo-remainder.

use crate::error::AlgebraError;
use crate::poly::{Ring, UPoly};

/// The subresultant chain of `P` and `Q` (true degrees `p >= q >= 1`).
///
/// `get(j)` is the `j`-th subresultant polynomial `S_j(P, Q)` for `0 <= j < q` (and `j = q` when
/// `p > q`, where `S_q = lc(Q)^{p-q-1} Q`), exactly as defined by the determinants of
/// [`super::subresultant_by_determinants`]; `S_0` is the resultant. Gaps of the chain
/// (`S_j = 0` strictly between a defective pair) are stored as zero polynomials.
#[derive(Debug, Clone)]
pub struct SubresultantChain<R: Ring> {
    subres: Vec<UPoly<R>>,
}

impl<R: Ring> SubresultantChain<R> {
    /// Computes the chain. Errors if a polynomial is zero or `deg P < deg Q` or `deg Q = 0`.
    ///
    /// ```
    /// use resultant_toolkit::poly::ZPoly;
    /// use resultant_toolkit::resultant::SubresultantChain;
    /// // (x - 1)(x - 2) and (x - 1)(x + 3): one common root, recovered from S_1
    /// let f = ZPoly::from_i64s(&[2, -3, 1]);
    /// let g = ZPoly::from_i64s(&[-3, 2, 1]);
    /// let chain = SubresultantChain::new(&f, &g).unwrap();
    /// assert_eq!(chain.resultant().to_string(), "0");
    /// let s1 = chain.get(1).unwrap(); // proportional to x - 1
    /// assert_eq!(s1.coeff(0), -s1.coeff(1));
    /// ```
    pub fn new(p_poly: &UPoly<R>, q_poly: &UPoly<R>) -> Result<Self, AlgebraError> {
        let p = p_poly.degree().ok_or(AlgebraError::ZeroPolynomial {
            context: "subresultant chain",
        })?;
        let q = q_poly.degree().ok_or(AlgebraError::ZeroPolynomial {
            context: "subresultant chain",
        })?;
        if q == 0 || p < q {
            return Err(AlgebraError::LimitExceeded {
                what: "degree of the second polynomial",
                value: q,
                limit: p,
            });
        }
        super::degree_guard(p_poly, q, q_poly, p)?;
        let len = if p > q { q + 1 } else { q };
        let mut subres = vec![UPoly::zero(); len];
        let lcq = q_poly.leading_coeff();
        if p > q {
            subres[q] = q_poly.scale(&lcq.try_pow((p - q - 1) as u64)?);
        }
        let mut s = lcq.try_pow((p - q) as u64)?;
        let mut a = q_poly.clone();
        let mut b = p_poly.pseudo_rem(&q_poly.neg())?;
        while let Some(e) = b.degree() {
            let d = a.degree().expect("A is nonzero");
            subres[d - 1] = b.clone();
            let delta = d - e;
            let c = if delta > 1 {
                let n = (delta - 1) as u64;
                let factor = lazard(&b.leading_coeff(), &s, n)?;
                let c = b.scale(&factor).div_exact_scalar(&s)?;
                subres[e] = c.clone();
                c
            } else {
                b.clone()
            };
            if e == 0 {
                break;
            }
            b = next_subresultant(&a, &b, &c, &s)?;
            a = c;
            s = a.leading_coeff();
        }
        Ok(SubresultantChain { subres })
    }

    /// `S_j`, or `None` if `j` is outside the chain.
    pub fn get(&self, j: usize) -> Option<&UPoly<R>> {
        self.subres.get(j)
    }

    /// The resultant `S_0` as a ring element (zero iff `P` and `Q` have a common factor of
    /// positive degree).
    pub fn resultant(&self) -> R {
        self.subres[0].coeff(0)
    }

    /// The principal subresultant coefficients `s_j = coeff(S_j, j)`, `j = 0, 1, ...`.
    pub fn principal_coefficients(&self) -> Vec<R> {
        self.subres
            .iter()
            .enumerate()
            .map(|(j, s)| s.coeff(j))
            .collect()
    }

    /// All stored subresultants, `S_0` first.
    pub fn as_slice(&self) -> &[UPoly<R>] {
        &self.subres
    }
}

/// `x^n / y^(n-1)` with exact divisions (Lazard's binary powering), `n >= 1`.
fn lazard<R: Ring>(x: &R, y: &R, n: u64) -> Result<R, AlgebraError> {
    if n == 1 {
        return Ok(x.clone());
    }
    let mut a = 1u64 << (63 - n.leading_zeros());
    let mut c = x.clone();
    let mut rest = n - a;
    while a > 1 {
        a /= 2;
        c = c.try_mul(&c)?.div_exact(y)?;
        if rest >= a {
            c = c.try_mul(x)?.div_exact(y)?;
            rest -= a;
        }
    }
    Ok(c)
}

/// Ducos' reduction: from `A ~ S_d` (degree `d`), `B = S_{d-1}` (degree `e`), `C = S_e`
/// (degree `e`) and `s = lc(A)` up to the chain's normalisation, computes `S_{e-1}`.
fn next_subresultant<R: Ring>(
    a: &UPoly<R>,
    b: &UPoly<R>,
    c: &UPoly<R>,
    s: &R,
) -> Result<UPoly<R>, AlgebraError> {
    let d = a.degree().expect("nonzero");
    let e = b.degree().expect("nonzero");
    let cd = c.leading_coeff();
    let b0 = b.leading_coeff();
    let reductum = |p: &UPoly<R>| -> UPoly<R> {
        let mut v = p.coeffs().to_vec();
        v.pop();
        UPoly::new(v)
    };
    let red_b = reductum(b);
    // H_e = -(C - lc(C) x^e)
    let mut h = reductum(c).neg();
    let mut acc = h.scale(&a.coeff(e));
    // reduce x*H modulo B so that deg < e
    let step = |h: &UPoly<R>| -> Result<UPoly<R>, AlgebraError> {
        Ok(if h.degree() == Some(e - 1) {
            let h0 = h.leading_coeff();
            let mut v = h.coeffs().to_vec();
            v.pop();
            UPoly::new(v)
                .shift_up(1)
                .sub(&red_b.scale(&h0).div_exact_scalar(&b0)?)
        } else {
            h.shift_up(1)
        })
    };
    for j in e + 1..d {
        h = step(&h)?;
        acc = acc.add(&h.scale(&a.coeff(j)));
    }
    let low_a = UPoly::new(a.coeffs()[..e].to_vec());
    acc = acc.add(&low_a.scale(&cd));
    let dterm = acc.div_exact_scalar(&a.leading_coeff())?;
    let result = if h.degree() == Some(e - 1) {
        let h0 = h.leading_coeff();
        let mut v = h.coeffs().to_vec();
        v.pop();
        UPoly::new(v)
            .shift_up(1)
            .add(&dterm)
            .scale(&b0)
            .sub(&red_b.scale(&h0))
    } else {
        h.shift_up(1).add(&dterm).scale(&b0)
    };
    let divisor = if (d - e) % 2 == 1 {
        s.clone()
    } else {
        s.neg_ref()
    };
    result.div_exact_scalar(&divisor)
}

/// `Res(f, g)` for the true degrees of `f` and `g`, by Ducos' subresultant chain
/// ([`SubresultantChain`]); `Res(c, g) = c^{deg g}` for a constant `c`, and zero if either
/// polynomial is zero. Infallible form of [`try_resultant`].
///
/// **Guarantee.** Exact: computed in the coefficient ring itself with exact divisions only
/// (no fractions, no floating point); the tests cross-check it with the Sylvester
/// determinant by Bareiss elimination ([`super::sylvester_resultant`]).
///
/// **Complexity.** `O(m n)` ring operations for degrees `m >= n` (Ducos' optimisation of the
/// subresultant PRS), on coefficients of the size of minors of the Sylvester matrix.
///
/// # Panics
///
/// Exactly when [`try_resultant`] returns an error: for coefficients with a degree limit
/// (multivariate polynomials, [`Ring::DEGREE_LIMIT`]) whose resultant could pass it. Use
/// [`try_resultant`] on user input.
///
/// # Examples
///
/// ```
/// use resultant_toolkit::poly::ZPoly;
/// use resultant_toolkit::resultant::resultant;
/// // Res(x^2 - 2, x - 1) = (1 - 2) = -1 ... = lc^1 * prod (r - 1) = (sqrt2-1)(-sqrt2-1) = -1
/// let f = ZPoly::from_i64s(&[-2, 0, 1]);
/// let g = ZPoly::from_i64s(&[-1, 1]);
/// assert_eq!(resultant(&f, &g).to_string(), "-1");
/// ```
pub fn resultant<R: Ring>(f: &UPoly<R>, g: &UPoly<R>) -> R {
    match try_resultant(f, g) {
        Ok(r) => r,
        Err(e) => panic!("resultant: {e}"),
    }
}

/// `Res(f, g)` as [`resultant`], with the degree limit of the coefficient ring checked first.
///
/// # Errors
///
/// [`AlgebraError::LimitExceeded`] when the coefficients have a degree limit
/// ([`Ring::DEGREE_LIMIT`], the total degree 65535 of [`crate::poly::MPoly`]) and twice the
/// bound `deg g * tdeg f + deg f * tdeg g` on the degree of the resultant's coefficients
/// (every intermediate product of the chain is a product of two such minors) exceeds it;
/// [`AlgebraError::InexactDivision`] if an exact division of the chain fails (a bug of the
/// ring, never silent).
///
/// # Examples
///
/// ```
/// use resultant_toolkit::poly::parse_mpoly;
/// use resultant_toolkit::resultant::try_resultant;
/// // Res_x(x^2 + y^2 - 1, x - y) = 2 y^2 - 1
/// let f = parse_mpoly("x^2 + y^2 - 1").unwrap().to_univariate("x");
/// let g = parse_mpoly("x - y").unwrap().to_univariate("x");
/// assert_eq!(try_resultant(&f, &g).unwrap().to_string(), "2*y^2 - 1");
/// // a resultant whose coefficients could pass the degree limit is refused, not a panic
/// use resultant_toolkit::exact::Rational;
/// use resultant_toolkit::poly::MPoly;
/// let y = MPoly::monomial(Rational::from(1), &[("y", 20000)]).unwrap();
/// let f = parse_mpoly("x^3").unwrap().add(&y).to_univariate("x");
/// let g = parse_mpoly("x^3 + 1").unwrap().to_univariate("x");
/// assert!(try_resultant(&f, &g).is_err());
/// ```
pub fn try_resultant<R: Ring>(f: &UPoly<R>, g: &UPoly<R>) -> Result<R, AlgebraError> {
    let (Some(m), Some(n)) = (f.degree(), g.degree()) else {
        return Ok(R::zero());
    };
    super::degree_guard(f, n, g, m)?;
    if m == 0 {
        return f.leading_coeff().try_pow(n as u64);
    }
    if n == 0 {
        return g.leading_coeff().try_pow(m as u64);
    }
    if m < n {
        let r = try_resultant(g, f)?;
        return Ok(if (m * n) % 2 == 1 { r.neg_ref() } else { r });
    }
    Ok(SubresultantChain::new(f, g)?.resultant())
}

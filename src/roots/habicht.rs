//! Signed subresultants and Sturm-Habicht sequences, computed fraction-free.
//!
//! For `P` of degree `p` and `Q` of degree `q < p`, the classical subresultant `S_j(P, Q)`
//! (`0 <= j < p`) is the determinant polynomial of the matrix whose rows are the coefficient
//! vectors of `x^(q-j-1) P, ..., P, x^(p-j-1) Q, ..., Q`. The *signed* subresultant is
//! `sResP_j = eps_(p-j) S_j` with `eps_i = (-1)^(i(i-1)/2)` (the sign of reversing the order of
//! the `p - j` rows of `Q`, which is the row order of Basu-Pollack-Roy's Sylvester-Habicht
//! matrix), with the conventions `sResP_p = P`, `sResP_(p-1) = Q`. The principal coefficient
//! `sRes_j` is the coefficient of `x^j` in `sResP_j` (zero when `sResP_j` is defective), and
//! `sRes_p = lc(P)`.
//!
//! **Theorem (Sturm-Habicht; Basu-Pollack-Roy, ch. 4 and 9).**
//! `PmV(sRes_p, ..., sRes_0) = Ind_(-inf)^(+inf)(Q / P)`. With `Q = P'` the Cauchy index is the
//! number of distinct real roots of `P`; with `Q = P' R` it is the Tarski query `TaQ(R, P)`.
//!
//! The computation is Brown's subresultant PRS (every division exact in `Z[x]`), the block bottoms
//! filled in by Lazard's formula `S_e = lc(S_(d-1))^(d-1-e) S_(d-1) / s_d^(d-1-e)` and the
//! defective indices set to zero. Coefficient size stays linear in the index (Hadamard bound), no
//! content gcd is ever taken.

use super::dyadic::int_sign;
use super::sturm::prem;
use super::RootError;
use crate::error::AlgebraError;
use crate::exact::traits::{DivExact, Pow};
use crate::exact::Integer;
use crate::poly::ZPoly;

/// The signed subresultant sequence `sResP_p(P, Q), ..., sResP_0(P, Q)` of two integer
/// polynomials with `deg Q < deg P`, with principal coefficients.
///
/// Guarantee: exact (fraction-free over `Z`). See the module documentation for the definition.
///
/// ```
/// use resultant_toolkit::poly::ZPoly;
/// use resultant_toolkit::roots::{pmv, SignedSubresultants};
/// let p = ZPoly::from_i64s(&[-2, 0, 1]); // x^2 - 2
/// let s = SignedSubresultants::new(&p, &p.derivative()).unwrap();
/// // principal coefficients sRes_2, sRes_1, sRes_0 = 1, 2, 8: two permanences
/// assert_eq!(pmv(&s.principal_coefficients()), 2);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SignedSubresultants {
    /// `polys[j] = sResP_j`, `j = 0..=p`.
    polys: Vec<ZPoly>,
}

/// `eps_i = (-1)^(i(i-1)/2)`.
fn eps(i: usize) -> bool {
    // true means negative
    (i * (i.saturating_sub(1)) / 2) % 2 == 1
}

impl SignedSubresultants {
    /// Computes all signed subresultants of `(P, Q)`. Errors if `P` is zero or constant, or if
    /// `deg Q >= deg P` (reduce `Q` modulo `P` first).
    pub fn new(p: &ZPoly, q: &ZPoly) -> Result<Self, RootError> {
        let pd = match p.degree() {
            None => {
                return Err(AlgebraError::ZeroPolynomial {
                    context: "signed subresultants",
                }
                .into())
            }
            Some(0) => {
                return Err(RootError::ConstantPolynomial {
                    poly: p.to_string(),
                    context: "signed subresultants need deg P >= 1",
                })
            }
            Some(d) => d,
        };
        if let Some(qd) = q.degree() {
            if qd >= pd {
                return Err(AlgebraError::FormalDegreeTooSmall {
                    formal: pd.saturating_sub(1),
                    actual: qd,
                }
                .into());
            }
        }
        let classical = classical_subresultants(p, q, pd);
        let mut polys = Vec::with_capacity(pd + 1);
        for (j, s) in classical.into_iter().enumerate() {
            polys.push(if eps(pd - j) { s.neg() } else { s });
        }
        polys.push(p.clone());
        Ok(SignedSubresultants { polys })
    }

    /// `sResP_j` for `j = 0..=p` (index = `j`).
    pub fn polys(&self) -> &[ZPoly] {
        &self.polys
    }

    /// `sRes_p, sRes_(p-1), ..., sRes_0` (highest index first, as `pmv` expects): the
    /// coefficient of `x^j` in `sResP_j`, and `sRes_p = lc(P)`.
    pub fn principal_coefficients(&self) -> Vec<Integer> {
        (0..self.polys.len())
            .rev()
            .map(|j| self.polys[j].coeff(j))
            .collect()
    }

    /// The resultant-like last element `sRes_0` (zero iff `P` and `Q` have a common factor).
    pub fn s0(&self) -> Integer {
        self.polys[0].coeff(0)
    }
}

/// Classical subresultants `S_0 .. S_(p-1)` (index = j), with `S_(p-1) = Q` by convention.
fn classical_subresultants(p: &ZPoly, q: &ZPoly, pd: usize) -> Vec<ZPoly> {
    let mut out = vec![ZPoly::zero(); pd];
    out[pd - 1] = q.clone();
    let Some(qd) = q.degree() else {
        return out;
    };
    // Brown's PRS: tops r_i; top r_i = S_(deg r_(i-1) - 1).
    // Block 1: top Q (index p-1), bottom S_q = lc(Q)^(p-q-1) Q.
    let mut s_prev = Integer::from(1); // principal coefficient of the previous bottom
    let mut prev_deg = pd; // deg r_(i-1)
    let mut top = q.clone(); // r_i
    let mut before = p.clone(); // r_(i-1)
    let mut psi = Integer::from(-1);
    let mut first = true;
    loop {
        let d = top.degree().unwrap();
        let delta = prev_deg - d; // gap d_(i-1)
                                  // bottom S_d = lc(top)^(delta-1) top / s_prev^(delta-1)
        let lc = top.leading_coeff();
        let bottom = if delta == 1 {
            top.clone()
        } else {
            let num = (&lc).pow((delta - 1) as u64);
            let den = (&s_prev).pow((delta - 1) as u64);
            ZPoly::new(
                top.coeffs()
                    .iter()
                    .map(|c| (c * &num).div_exact(&den))
                    .collect(),
            )
        };
        let s_d = bottom.leading_coeff();
        out[d] = bottom;
        if d == 0 {
            break;
        }
        // next top r_(i+1) = prem(r_(i-1), r_i) / beta_i
        let beta = if first {
            if (delta + 1).is_multiple_of(2) {
                Integer::from(1)
            } else {
                Integer::from(-1)
            }
        } else {
            // psi_i = (-lc(r_(i-1)))^(d_(i-2)) / psi_(i-1)^(d_(i-2)-1) was updated below;
            // beta_i = -lc(r_(i-1)) psi_i^(d_(i-1))
            -before.leading_coeff() * (&psi).pow(delta as u64)
        };
        let r = prem(before.coeffs(), top.coeffs());
        let r: Vec<Integer> = r.into_iter().map(|c| c.div_exact(&beta)).collect();
        let next = ZPoly::new(r);
        if next.is_zero() {
            break;
        }
        // psi update for the next step: psi_(i+1) = (-lc(r_i))^(d_(i-1)) / psi_i^(d_(i-1)-1)
        let mlc = -top.leading_coeff();
        psi = if first {
            // psi_2 = (-lc(r_1))^(d_0) / psi_1^(d_0 - 1), psi_1 = -1
            let num = (&mlc).pow(delta as u64);
            if (delta - 1).is_multiple_of(2) {
                num
            } else {
                -num
            }
        } else if delta == 1 {
            mlc
        } else {
            (&mlc)
                .pow(delta as u64)
                .div_exact((&psi).pow((delta - 1) as u64))
        };
        first = false;
        s_prev = s_d;
        prev_deg = d;
        out[d - 1] = next.clone();
        before = std::mem::replace(&mut top, next);
    }
    let _ = qd;
    out
}

/// Generalised permanences minus variations of `s_n, ..., s_0` (`s_n != 0` expected; leading
/// zeros are skipped, trailing zeros ignored).
///
/// For consecutive nonzero entries `s_i`, `s_j` (`i > j`, zeros between): if `i - j` is odd
/// they contribute `eps_(i-j) sign(s_i s_j)` with `eps_k = (-1)^(k(k-1)/2)`; if even, nothing.
/// For a sequence without zeros this is (permanences) - (variations).
///
/// ```
/// use resultant_toolkit::exact::Integer;
/// use resultant_toolkit::roots::pmv;
/// let s: Vec<Integer> = [1, 1, -1, 0, 0, 1].iter().map(|&x| Integer::from(x)).collect();
/// // (1,1) permanence +1, (1,-1) variation -1, (-1, 0, 0, 1): gap 3, eps_3 = -1, sign -1 -> +1
/// assert_eq!(pmv(&s), 1);
/// ```
pub fn pmv(s: &[Integer]) -> i64 {
    let mut total = 0i64;
    let mut last: Option<(usize, i32)> = None;
    for (pos, c) in s.iter().enumerate() {
        let sg = int_sign(c);
        if sg == 0 {
            continue;
        }
        if let Some((lp, ls)) = last {
            let gap = pos - lp;
            if gap % 2 == 1 {
                let e = if eps(gap) { -1 } else { 1 };
                total += i64::from(e * ls * sg);
            }
        }
        last = Some((pos, sg));
    }
    total
}

/// The Sturm-Habicht sequence of `P`: the signed subresultants of `(P, P')`. Errors for zero or
/// constant `P`.
pub fn sturm_habicht(p: &ZPoly) -> Result<SignedSubresultants, RootError> {
    SignedSubresultants::new(p, &p.derivative())
}

/// The number of distinct real roots of `P` by the Sturm-Habicht structure theorem:
/// `PmV(sRes(P, P'))`. Exact; independent of [`crate::roots::count_real_roots`] (no remainder
/// sequence, no content gcds). Constants give 0; the zero polynomial is an error.
///
/// ```
/// use resultant_toolkit::poly::ZPoly;
/// use resultant_toolkit::roots::sturm_habicht_count;
/// // (x^2 - 2)(x^2 + 1)(x - 3)^2: three distinct real roots
/// let p = ZPoly::from_i64s(&[-2, 0, 1]).mul(&ZPoly::from_i64s(&[1, 0, 1]))
///     .mul(&ZPoly::from_i64s(&[-3, 1]).pow(2));
/// assert_eq!(sturm_habicht_count(&p).unwrap(), 3);
/// ```
pub fn sturm_habicht_count(p: &ZPoly) -> Result<usize, RootError> {
    match p.degree() {
        None => Err(AlgebraError::ZeroPolynomial {
            context: "Sturm-Habicht count",
        }
        .into()),
        Some(0) => Ok(0),
        Some(_) => {
            let v = pmv(&sturm_habicht(p)?.principal_coefficients());
            Ok(v.max(0) as usize)
        }
    }
}

/// The Tarski query `TaQ(Q, P) = #{x : P(x) = 0, Q(x) > 0} - #{x : P(x) = 0, Q(x) < 0}` over the
/// whole real line (distinct roots), as `PmV(sRes(P, R))` with `R` a positive multiple of
/// `rem(P'Q, P)` (so `Ind(R/P) = Ind(P'Q/P) = TaQ(Q, P)`). Exact.
///
/// Errors for the zero polynomial `P`; a constant `P` gives 0.
pub fn tarski_query_habicht(q: &ZPoly, p: &ZPoly) -> Result<i64, RootError> {
    let Some(pd) = p.degree() else {
        return Err(AlgebraError::ZeroPolynomial {
            context: "Tarski query",
        }
        .into());
    };
    if pd == 0 || q.is_zero() {
        return Ok(0);
    }
    let mut r = p.derivative().mul(q);
    if r.degree().unwrap() >= pd {
        let d = r.degree().unwrap() - pd;
        let pr = ZPoly::new(prem(r.coeffs(), p.coeffs()));
        let lc_neg = *p.leading_coeff_ref().unwrap() < 0;
        r = if lc_neg && d.is_multiple_of(2) {
            pr.neg()
        } else {
            pr
        };
    }
    if r.is_zero() {
        return Ok(0);
    }
    Ok(pmv(
        &SignedSubresultants::new(p, &r)?.principal_coefficients()
    ))
}

//! The univariate views of an [`MPoly`]: as a polynomial in one variable with polynomial
//! coefficients, and as a rational univariate polynomial.

use super::{check_name, field, set_field, words_for, MPoly, MPolyError, MAX_EXPONENT};
use crate::exact::Rational;
use crate::poly::dense::UPoly;
use std::sync::Arc;

impl MPoly {
    /// The view of `self` as a univariate polynomial in `var` whose coefficients are
    /// polynomials in the other variables: `self = sum_k c_k var^k`. The coefficients do not
    /// have `var` in their variable lists.
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// let f: MPoly = "x^2*y + 3*x - y^2".parse().unwrap();
    /// let u = f.to_univariate("x");
    /// assert_eq!(u.degree(), Some(2));
    /// assert_eq!(u.coeffs()[0].to_string(), "-y^2");
    /// assert_eq!(u.coeffs()[1].to_string(), "3");
    /// assert_eq!(MPoly::from_univariate(&u, "x").unwrap(), f);
    /// ```
    pub fn to_univariate(&self, var: &str) -> UPoly<MPoly> {
        let Some(vi) = self.var_index(var) else {
            return UPoly::constant(self.clone());
        };
        let keep: Vec<String> = self
            .vars
            .iter()
            .enumerate()
            .filter(|&(i, _)| i != vi)
            .map(|(_, v)| v.clone())
            .collect();
        let vars: Arc<[String]> = Arc::from(keep);
        let w = words_for(vars.len());
        let deg = self.degree_in(var).unwrap_or(0) as usize;
        let mut parts: Vec<MPoly> = (0..=deg).map(|_| MPoly::empty_with(vars.clone())).collect();
        let n = self.vars.len();
        for t in 0..self.len() {
            let m = self.mono(t);
            let e = field(m, vi + 1);
            let mut mono = vec![0u64; w];
            set_field(&mut mono, 0, field(m, 0) - e);
            let mut k = 1;
            for i in 0..n {
                if i != vi {
                    set_field(&mut mono, k, field(m, i + 1));
                    k += 1;
                }
            }
            // Within one power of `var`, the graded lexicographic order of the remaining
            // monomials is the order of the full monomials (total degree and the other
            // exponents shift together), so pushing in order keeps every part sorted.
            let p = &mut parts[e as usize];
            p.exps.extend_from_slice(&mono);
            p.coeffs.push(self.coeffs[t].clone());
        }
        UPoly::new(parts)
    }

    /// The inverse of [`MPoly::to_univariate`]: `sum_k c_k var^k`. The coefficients may
    /// contain `var` themselves (the result is then the polynomial that sum denotes).
    /// Errors if `var` is not an identifier or a degree would exceed [`MAX_EXPONENT`].
    pub fn from_univariate(u: &UPoly<MPoly>, var: &str) -> Result<MPoly, MPolyError> {
        let x = MPoly::var(var)?;
        let mut acc = MPoly::zero();
        for (k, c) in u.coeffs().iter().enumerate() {
            if c.is_zero() {
                continue;
            }
            let xk = x.pow(k as u64)?;
            acc = acc.add(&c.checked_mul(&xk)?);
        }
        Ok(acc)
    }

    /// `self` as a dense univariate polynomial over `Q` in `var`;
    /// [`MPolyError::UnexpectedVariable`] if another variable occurs.
    pub fn to_qpoly(&self, var: &str) -> Result<UPoly<Rational>, MPolyError> {
        if let Some(v) = self.occurring_vars().into_iter().find(|v| *v != var) {
            return Err(MPolyError::UnexpectedVariable {
                found: v.to_string(),
                expected: var.to_string(),
            });
        }
        let deg = self.degree_in(var).unwrap_or(0) as usize;
        let mut c = vec![Rational::from(0u32); if self.is_zero() { 0 } else { deg + 1 }];
        for t in self.terms() {
            c[t.exponent(var) as usize] = t.coeff().clone();
        }
        Ok(UPoly::new(c))
    }

    /// The polynomial `sum_k c_k var^k` of a dense univariate polynomial over `Q`.
    pub fn from_qpoly(p: &UPoly<Rational>, var: &str) -> Result<MPoly, MPolyError> {
        check_name(var)?;
        if p.degree().unwrap_or(0) > MAX_EXPONENT as usize {
            return Err(MPolyError::ExponentOverflow {
                operation: "from_qpoly",
                degree: p.degree().unwrap_or(0) as u64,
                limit: MAX_EXPONENT,
            });
        }
        MPoly::from_terms(
            p.coeffs()
                .iter()
                .enumerate()
                .filter(|(_, c)| **c != 0u32)
                .map(|(k, c)| (vec![(var.to_string(), k as u32)], c.clone())),
        )
    }
}

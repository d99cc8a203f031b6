//! Dense univariate polynomials over any [`Ring`].

use super::ring::Ring;
use crate::error::AlgebraError;
use std::fmt;

/// A dense univariate polynomial `sum_i c_i x^i` over a ring `R`.
///
/// Invariant: the coefficient vector (lowest degree first) has no trailing zeros, so the zero
/// polynomial is the empty vector and `degree()` is `None` exactly for it.
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct UPoly<R> {
    coeffs: Vec<R>,
}

impl<R: Ring> UPoly<R> {
    /// The polynomial with the given coefficients, lowest degree first (trailing zeros dropped).
    ///
    /// ```
    /// use resultant_toolkit::poly::ZPoly;
    /// let p = ZPoly::from_i64s(&[1, 0, 2, 0]); // 1 + 2x^2
    /// assert_eq!(p.degree(), Some(2));
    /// ```
    pub fn new(mut coeffs: Vec<R>) -> Self {
        while coeffs.last().is_some_and(|c| c.is_zero()) {
            coeffs.pop();
        }
        UPoly { coeffs }
    }

    /// Coefficients from machine integers, lowest degree first.
    pub fn from_i64s(c: &[i64]) -> Self {
        Self::new(c.iter().map(|&x| R::from_i64(x)).collect())
    }

    /// The zero polynomial.
    pub fn zero() -> Self {
        UPoly { coeffs: Vec::new() }
    }

    /// The constant polynomial `c`.
    pub fn constant(c: R) -> Self {
        Self::new(vec![c])
    }

    /// The monomial `c x^n`.
    pub fn monomial(c: R, n: usize) -> Self {
        if c.is_zero() {
            return Self::zero();
        }
        let mut v = vec![R::zero(); n + 1];
        v[n] = c;
        UPoly { coeffs: v }
    }

    /// The polynomial `x`.
    pub fn x() -> Self {
        Self::monomial(R::one(), 1)
    }

    /// Coefficients, lowest degree first; empty for the zero polynomial.
    pub fn coeffs(&self) -> &[R] {
        &self.coeffs
    }

    /// Consumes the polynomial, returning its coefficients (lowest degree first).
    pub fn into_coeffs(self) -> Vec<R> {
        self.coeffs
    }

    /// The coefficient of `x^i` (zero beyond the degree).
    pub fn coeff(&self, i: usize) -> R {
        self.coeffs.get(i).cloned().unwrap_or_else(R::zero)
    }

    /// The degree; `None` for the zero polynomial.
    pub fn degree(&self) -> Option<usize> {
        self.coeffs.len().checked_sub(1)
    }

    /// `true` for the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.coeffs.is_empty()
    }

    /// The leading coefficient (zero for the zero polynomial).
    pub fn leading_coeff(&self) -> R {
        self.coeffs.last().cloned().unwrap_or_else(R::zero)
    }

    /// A reference to the leading coefficient; `None` for the zero polynomial.
    pub fn leading_coeff_ref(&self) -> Option<&R> {
        self.coeffs.last()
    }

    /// The number of nonzero coefficients.
    pub fn term_count(&self) -> usize {
        self.coeffs.iter().filter(|c| !c.is_zero()).count()
    }

    /// `self + other`.
    pub fn add(&self, other: &Self) -> Self {
        let (long, short) = if self.coeffs.len() >= other.coeffs.len() {
            (self, other)
        } else {
            (other, self)
        };
        let mut v = long.coeffs.clone();
        for (a, b) in v.iter_mut().zip(&short.coeffs) {
            a.add_assign_ref(b);
        }
        Self::new(v)
    }

    /// `self - other`.
    pub fn sub(&self, other: &Self) -> Self {
        let n = self.coeffs.len().max(other.coeffs.len());
        let mut v = Vec::with_capacity(n);
        for i in 0..n {
            v.push(match (self.coeffs.get(i), other.coeffs.get(i)) {
                (Some(a), Some(b)) => a.sub_ref(b),
                (Some(a), None) => a.clone(),
                (None, Some(b)) => b.neg_ref(),
                (None, None) => unreachable!(),
            });
        }
        Self::new(v)
    }

    /// `-self`.
    pub fn neg(&self) -> Self {
        UPoly {
            coeffs: self.coeffs.iter().map(|c| c.neg_ref()).collect(),
        }
    }

    /// `self * other` (schoolbook product, `O(mn)` coefficient products).
    pub fn mul(&self, other: &Self) -> Self {
        if self.is_zero() || other.is_zero() {
            return Self::zero();
        }
        let mut v = vec![R::zero(); self.coeffs.len() + other.coeffs.len() - 1];
        for (i, a) in self.coeffs.iter().enumerate() {
            if a.is_zero() {
                continue;
            }
            for (j, b) in other.coeffs.iter().enumerate() {
                if !b.is_zero() {
                    v[i + j].add_assign_ref(&a.mul_ref(b));
                }
            }
        }
        Self::new(v)
    }

    /// `c * self` for a scalar `c`.
    pub fn scale(&self, c: &R) -> Self {
        if c.is_zero() {
            return Self::zero();
        }
        Self::new(self.coeffs.iter().map(|a| a.mul_ref(c)).collect())
    }

    /// `self / c` coefficientwise, where `c` divides every coefficient (exact division).
    ///
    /// # Errors
    ///
    /// The first error of [`Ring::div_exact`] on a coefficient (division by zero, or an
    /// inexact division the ring detects).
    pub fn div_exact_scalar(&self, c: &R) -> Result<Self, AlgebraError> {
        let q: Result<Vec<R>, AlgebraError> = self.coeffs.iter().map(|a| a.div_exact(c)).collect();
        Ok(Self::new(q?))
    }

    /// `self * x^n`.
    pub fn shift_up(&self, n: usize) -> Self {
        if self.is_zero() {
            return Self::zero();
        }
        let mut v = vec![R::zero(); n];
        v.extend(self.coeffs.iter().cloned());
        UPoly { coeffs: v }
    }

    /// `self^e`.
    pub fn pow(&self, e: u32) -> Self {
        let mut acc = Self::constant(R::one());
        for _ in 0..e {
            acc = acc.mul(self);
        }
        acc
    }

    /// The formal derivative.
    pub fn derivative(&self) -> Self {
        Self::new(
            self.coeffs
                .iter()
                .enumerate()
                .skip(1)
                .map(|(i, c)| c.mul_ref(&R::from_i64(i as i64)))
                .collect(),
        )
    }

    /// Horner evaluation at a ring element.
    pub fn eval(&self, x: &R) -> R {
        let mut acc = R::zero();
        for c in self.coeffs.iter().rev() {
            acc = acc.mul_ref(x).add_ref(c);
        }
        acc
    }

    /// Composition `self(g(x))` (Horner in `g`).
    pub fn compose(&self, g: &Self) -> Self {
        let mut acc = Self::zero();
        for c in self.coeffs.iter().rev() {
            acc = acc.mul(g).add(&Self::constant(c.clone()));
        }
        acc
    }

    /// The reversal `x^n self(1/x)` for `n = deg self` (zero stays zero).
    pub fn reverse(&self) -> Self {
        let mut v = self.coeffs.clone();
        v.reverse();
        Self::new(v)
    }

    /// Taylor shift `self(x + c)`, by the `O(n^2)` synthetic-division scheme.
    pub fn taylor_shift(&self, c: &R) -> Self {
        let mut v = self.coeffs.clone();
        let n = v.len();
        if c.is_zero() || n < 2 {
            return self.clone();
        }
        for i in 0..n - 1 {
            for j in (i..n - 1).rev() {
                let t = v[j + 1].mul_ref(c);
                v[j].add_assign_ref(&t);
            }
        }
        Self::new(v)
    }

    /// Scaling `self(c x)`: the coefficient of `x^i` is multiplied by `c^i`.
    pub fn scale_variable(&self, c: &R) -> Self {
        let mut p = R::one();
        let mut v = Vec::with_capacity(self.coeffs.len());
        for a in &self.coeffs {
            v.push(a.mul_ref(&p));
            p = p.mul_ref(c);
        }
        Self::new(v)
    }

    /// Pseudo-division: `(q, r)` with `lc(d)^(m-n+1) self = q d + r`, `deg r < deg d`
    /// (`m = deg self`, `n = deg d`; if `m < n` then `q = 0`, `r = self`).
    ///
    /// Errors if `d` is zero.
    pub fn pseudo_div_rem(&self, d: &Self) -> Result<(Self, Self), AlgebraError> {
        let n = d.degree().ok_or(AlgebraError::DivisionByZero {
            context: "pseudo-division",
        })?;
        let Some(m) = self.degree() else {
            return Ok((Self::zero(), Self::zero()));
        };
        if m < n {
            return Ok((Self::zero(), self.clone()));
        }
        let lc = d.leading_coeff();
        let mut r = self.coeffs.clone();
        let mut q = vec![R::zero(); m - n + 1];
        for k in (0..=m - n).rev() {
            let t = r[n + k].clone();
            for qi in q.iter_mut() {
                *qi = qi.mul_ref(&lc);
            }
            q[k] = t.clone();
            for ri in r.iter_mut().take(n + k) {
                *ri = ri.mul_ref(&lc);
            }
            for j in 0..n {
                let s = t.mul_ref(&d.coeffs[j]);
                r[k + j].sub_assign_ref(&s);
            }
            r[n + k] = R::zero();
        }
        r.truncate(n);
        Ok((Self::new(q), Self::new(r)))
    }

    /// Pseudo-remainder `prem(self, d)`, see [`UPoly::pseudo_div_rem`].
    pub fn pseudo_rem(&self, d: &Self) -> Result<Self, AlgebraError> {
        Ok(self.pseudo_div_rem(d)?.1)
    }

    /// Exact division by a polynomial over an integral domain: `Ok(q)` with `self = q d`, or
    /// [`AlgebraError::InexactDivision`] if `d` does not divide `self`.
    pub fn div_exact(&self, d: &Self) -> Result<Self, AlgebraError> {
        let n = d.degree().ok_or(AlgebraError::DivisionByZero {
            context: "polynomial exact division",
        })?;
        let Some(m) = self.degree() else {
            return Ok(Self::zero());
        };
        if m < n {
            return Err(AlgebraError::InexactDivision {
                context: "degree of the divisor exceeds the dividend's",
            });
        }
        let lc = d.leading_coeff();
        let mut r = self.coeffs.clone();
        let mut q = vec![R::zero(); m - n + 1];
        for k in (0..=m - n).rev() {
            let t = r[n + k]
                .checked_div_exact(&lc)
                .ok_or(AlgebraError::InexactDivision {
                    context: "leading coefficient does not divide",
                })?;
            for j in 0..=n {
                let s = t.mul_ref(&d.coeffs[j]);
                r[k + j].sub_assign_ref(&s);
            }
            q[k] = t;
        }
        if r.iter().any(|c| !c.is_zero()) {
            return Err(AlgebraError::InexactDivision {
                context: "nonzero remainder",
            });
        }
        Ok(Self::new(q))
    }

    /// Maps every coefficient through `f` (the result is renormalised).
    pub fn map<S: Ring>(&self, f: impl Fn(&R) -> S) -> UPoly<S> {
        UPoly::new(self.coeffs.iter().map(f).collect())
    }
}

impl<R: Ring> Ring for UPoly<R> {
    fn zero() -> Self {
        UPoly::zero()
    }
    fn one() -> Self {
        UPoly::constant(R::one())
    }
    fn is_zero(&self) -> bool {
        self.coeffs.is_empty()
    }
    fn add_ref(&self, other: &Self) -> Self {
        self.add(other)
    }
    fn sub_ref(&self, other: &Self) -> Self {
        self.sub(other)
    }
    fn mul_ref(&self, other: &Self) -> Self {
        self.mul(other)
    }
    fn neg_ref(&self) -> Self {
        self.neg()
    }
    fn from_i64(n: i64) -> Self {
        UPoly::constant(R::from_i64(n))
    }
    fn div_exact(&self, d: &Self) -> Result<Self, AlgebraError> {
        UPoly::div_exact(self, d)
    }
    const DEGREE_LIMIT: Option<u64> = R::DEGREE_LIMIT;
    fn limit_degree(&self) -> u64 {
        self.coeffs.iter().map(R::limit_degree).max().unwrap_or(0)
    }
    fn checked_div_exact(&self, d: &Self) -> Option<Self> {
        UPoly::div_exact(self, d).ok()
    }
}

impl<R: Ring + fmt::Display> fmt::Display for UPoly<R> {
    /// Plain text in the variable `x`, highest degree first: `3*x^2 - x + 1/2`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.to_text("x"))
    }
}

impl<R: Ring + fmt::Display> UPoly<R> {
    /// Plain-text form in the variable `var`, highest degree first, e.g. `3*x^2 - x + 1/2`.
    /// Coefficients are printed with their `Display`, parenthesised when they contain a space
    /// (as multivariate coefficients do).
    pub fn to_text(&self, var: &str) -> String {
        if self.is_zero() {
            return "0".to_string();
        }
        let mut out = String::new();
        for (i, c) in self.coeffs.iter().enumerate().rev() {
            if c.is_zero() {
                continue;
            }
            let mut s = c.to_string();
            let negative = s.starts_with('-') && !s[1..].contains([' ', '+', '-']);
            if negative {
                s.remove(0);
            }
            if s.contains(' ') {
                s = format!("({s})");
            }
            if out.is_empty() {
                if negative {
                    out.push('-');
                }
            } else {
                out.push_str(if negative { " - " } else { " + " });
            }
            let mono = match i {
                0 => String::new(),
                1 => var.to_string(),
                _ => format!("{var}^{i}"),
            };
            if i == 0 {
                out.push_str(&s);
            } else if s == "1" {
                out.push_str(&mono);
            } else {
                out.push_str(&format!("{s}*{mono}"));
            }
        }
        out
    }
}

impl<R: fmt::Debug> fmt::Debug for UPoly<R> {
    /// Coefficients lowest degree first: `UPoly[1, 0, 2]` is `1 + 2x^2`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "UPoly")?;
        f.debug_list().entries(self.coeffs.iter()).finish()
    }
}

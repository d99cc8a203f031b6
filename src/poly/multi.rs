//! Sparse multivariate polynomials over `Q` with named variables.
//!
//! # Representation
//!
//! An [`MPoly`] holds
//! - a sorted list of distinct variable names (ASCII byte order, so `J21 < a1 < y`), shared
//!   between clones through an `Arc`; it may contain variables that no term uses (results of
//!   arithmetic keep the union of the operands' variables; [`MPoly::trimmed`] drops unused ones);
//! - one packed exponent vector per term: 16-bit fields, four to a `u64` word, field 0 the total
//!   degree and field `1 + i` the exponent of variable `i`; a polynomial in `n` variables uses
//!   `ceil((n + 1) / 4)` words per term (three words for the ten gyrostat parameters), all terms
//!   in one flat `Vec<u64>`;
//! - one nonzero `Rational` coefficient per term, in a parallel `Vec`.
//!
//! Terms are kept sorted in *decreasing graded lexicographic order*: higher total degree first,
//! ties broken by the exponent of the first variable in name order, then the second, and so on.
//! Because the total degree is the most significant field, comparing two monomials is comparing
//! their words as unsigned integers, and multiplying monomials is adding words.
//! This order is the printing order of every output format.
//!
//! # Limits
//!
//! Every exponent and every total degree must be at most [`MAX_EXPONENT`] (65535). The checked
//! operations ([`MPoly::checked_mul`], [`MPoly::pow`], [`MPoly::subs`], ...) return
//! [`MPolyError::ExponentOverflow`] before computing anything that would exceed it; nothing ever
//! wraps silently. The [`Ring`] implementation (used by the generic resultant algorithms) cannot
//! return an error and panics on such an overflow instead.
//!
//! # Multiplication
//!
//! Coefficients are first brought to a common denominator per operand, so the inner loop works
//! on integers: with `i64` inputs and `i128` accumulators when every scaled coefficient fits
//! (overflow of an accumulator is detected and the product redone with malachite `Integer`s),
//! else with `Integer` multiply-adds. Product monomials are collected in a hash map (a
//! folded-multiply hash of the packed words), the distinct ones sorted once at the end, and each
//! coefficient divided by the product of the two denominators once.
//!
//! # Exact division
//!
//! The heap algorithm of Monagan and Pearce, run over `Z` on the denominator-cleared dividend and
//! the primitive part of the divisor (by Gauss's lemma an exact quotient is then integral), with
//! the same `i64`/`i128` fast path. Details and the proof of the early exits are in
//! `docs/polynomials.md`.

mod kernel;

use super::dense::UPoly;
use super::ring::Ring;
use crate::error::AlgebraError;
use crate::exact::traits::{DivExact, Gcd, Lcm, Pow};
use crate::exact::{Integer, Natural, Rational};
use kernel::MonoKey;
use std::cmp::Ordering;
use std::fmt;
use std::sync::Arc;
use thiserror::Error;

/// The largest exponent of a variable, and the largest total degree of a term, that an
/// [`MPoly`] can represent (16-bit packed fields).
pub const MAX_EXPONENT: u32 = u16::MAX as u32;

const FIELD_BITS: u32 = 16;
const FIELDS_PER_WORD: usize = 4;
const FIELD_MASK: u64 = 0xFFFF;

/// An error of the multivariate polynomial arithmetic.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum MPolyError {
    /// A result would have an exponent or a total degree above [`MAX_EXPONENT`].
    #[error("exponent overflow in {operation}: a degree of {degree} exceeds the limit {limit}")]
    ExponentOverflow {
        /// The operation that was refused.
        operation: &'static str,
        /// The (total or partial) degree the result would have had.
        degree: u64,
        /// The limit, [`MAX_EXPONENT`].
        limit: u32,
    },
    /// A variable name is not an identifier `[A-Za-z_][A-Za-z0-9_]*`.
    #[error("invalid variable name {name:?}: expected an identifier [A-Za-z_][A-Za-z0-9_]*")]
    InvalidVariableName {
        /// The name as given.
        name: String,
    },
    /// The same variable appears twice in one monomial specification.
    #[error("variable {name:?} appears twice in one monomial")]
    DuplicateVariable {
        /// The repeated name.
        name: String,
    },
    /// A full evaluation was asked for, but a variable occurring in the polynomial has no value.
    #[error("variable {name:?} occurs in the polynomial but was given no value")]
    UnassignedVariable {
        /// The variable without a value.
        name: String,
    },
    /// Division by the zero polynomial or the zero number.
    #[error("division by zero: {context}")]
    DivisionByZero {
        /// What was being divided.
        context: &'static str,
    },
    /// An exact division was requested and the divisor does not divide the dividend.
    #[error("the divisor does not divide the dividend exactly")]
    NotDivisible,
    /// A conversion to a univariate polynomial met a variable other than the requested one.
    #[error("the polynomial contains the variable {found:?}; only {expected:?} is allowed here")]
    UnexpectedVariable {
        /// The variable that is not allowed.
        found: String,
        /// The one variable that is.
        expected: String,
    },
}

/// `true` if `name` matches `[A-Za-z_][A-Za-z0-9_]*`: the variable names that print and parse
/// back unchanged.
pub fn is_valid_variable_name(name: &str) -> bool {
    let mut chars = name.chars();
    match chars.next() {
        Some(c) if c.is_ascii_alphabetic() || c == '_' => {}
        _ => return false,
    }
    chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn check_name(name: &str) -> Result<(), MPolyError> {
    if is_valid_variable_name(name) {
        Ok(())
    } else {
        Err(MPolyError::InvalidVariableName {
            name: name.to_string(),
        })
    }
}

#[inline]
fn words_for(nvars: usize) -> usize {
    (nvars + 1).div_ceil(FIELDS_PER_WORD)
}

#[inline]
fn field(mono: &[u64], k: usize) -> u32 {
    let shift = (FIELDS_PER_WORD - 1 - k % FIELDS_PER_WORD) as u32 * FIELD_BITS;
    ((mono[k / FIELDS_PER_WORD] >> shift) & FIELD_MASK) as u32
}

#[inline]
fn set_field(mono: &mut [u64], k: usize, v: u32) {
    let shift = (FIELDS_PER_WORD - 1 - k % FIELDS_PER_WORD) as u32 * FIELD_BITS;
    let w = &mut mono[k / FIELDS_PER_WORD];
    *w = (*w & !(FIELD_MASK << shift)) | ((v as u64 & FIELD_MASK) << shift);
}

/// Writes `a / b` (fieldwise difference) into `out` if `b` divides `a` and every variable
/// exponent of the quotient is at most `max_q[var]`; returns `false` otherwise.
pub(crate) fn mono_div_into(a: &[u64], b: &[u64], out: &mut [u64], max_q: &[u32]) -> bool {
    let fields = max_q.len() + 1;
    for k in 0..fields {
        let (x, y) = (field(a, k), field(b, k));
        if x < y || (k > 0 && x - y > max_q[k - 1]) {
            return false;
        }
    }
    for (o, (x, y)) in out.iter_mut().zip(a.iter().zip(b)) {
        *o = x - y;
    }
    true
}

/// Dispatches on the number of words per monomial to a kernel instantiated with a fixed-size
/// key (1 to 4 words, i.e. up to 15 variables) or a boxed slice.
macro_rules! with_key {
    ($w:expr, $f:ident :: <_ $(, $rest:ty)*> ($($arg:expr),*)) => {
        match $w {
            1 => $f::<kernel::Fixed<1> $(, $rest)*>($($arg),*),
            2 => $f::<kernel::Fixed<2> $(, $rest)*>($($arg),*),
            3 => $f::<kernel::Fixed<3> $(, $rest)*>($($arg),*),
            4 => $f::<kernel::Fixed<4> $(, $rest)*>($($arg),*),
            _ => $f::<Box<[u64]> $(, $rest)*>($($arg),*),
        }
    };
}

/// A sparse multivariate polynomial with rational coefficients in named variables.
///
/// See the [module documentation](self) for the representation, the monomial order and the
/// limits. Equality is mathematical: two polynomials are equal when they have the same terms,
/// whatever unused variables their variable lists carry.
///
/// ```
/// use resultant_toolkit::poly::MPoly;
/// let x = MPoly::var("x").unwrap();
/// let y = MPoly::var("y").unwrap();
/// let f = &(&x + &y) * &(&x - &y);
/// assert_eq!(f.to_string(), "x^2 - y^2");
/// assert_eq!(f.total_degree(), Some(2));
/// assert_eq!(f.term_count(), 2);
/// ```
#[derive(Clone)]
pub struct MPoly {
    vars: Arc<[String]>,
    w: usize,
    exps: Vec<u64>,
    coeffs: Vec<Rational>,
}

/// One term of an [`MPoly`], borrowed: a coefficient and the powers of the variables.
#[derive(Clone, Copy)]
pub struct Term<'a> {
    poly: &'a MPoly,
    idx: usize,
}

impl<'a> Term<'a> {
    /// The (nonzero) coefficient.
    pub fn coeff(&self) -> &'a Rational {
        &self.poly.coeffs[self.idx]
    }

    /// The total degree of the monomial.
    pub fn total_degree(&self) -> u32 {
        field(self.poly.mono(self.idx), 0)
    }

    /// The exponent of `var` in this monomial (0 if absent).
    pub fn exponent(&self, var: &str) -> u32 {
        match self.poly.var_index(var) {
            Some(i) => field(self.poly.mono(self.idx), i + 1),
            None => 0,
        }
    }

    /// The variables with a positive exponent, in name order, with their exponents.
    pub fn powers(&self) -> impl Iterator<Item = (&'a str, u32)> + 'a {
        let poly = self.poly;
        let mono = poly.mono(self.idx);
        poly.vars.iter().enumerate().filter_map(move |(i, v)| {
            let e = field(mono, i + 1);
            (e > 0).then_some((v.as_str(), e))
        })
    }

    /// `true` for the constant monomial `1`.
    pub fn is_constant(&self) -> bool {
        self.total_degree() == 0
    }
}

impl MPoly {
    // ------------------------------------------------------------------ construction

    fn empty_with(vars: Arc<[String]>) -> MPoly {
        let w = words_for(vars.len());
        MPoly {
            vars,
            w,
            exps: Vec::new(),
            coeffs: Vec::new(),
        }
    }

    /// The zero polynomial (no variables).
    pub fn zero() -> MPoly {
        MPoly::empty_with(Arc::from(Vec::<String>::new()))
    }

    /// The constant polynomial `1`.
    pub fn one() -> MPoly {
        MPoly::constant(Rational::from(1u32))
    }

    /// The constant polynomial `c`.
    pub fn constant(c: Rational) -> MPoly {
        let mut p = MPoly::zero();
        if c != 0u32 {
            p.exps.push(0);
            p.coeffs.push(c);
        }
        p
    }

    /// The constant polynomial `n`.
    pub fn from_i64(n: i64) -> MPoly {
        MPoly::constant(Rational::from(n))
    }

    /// The polynomial `name` (a single variable). Errors if `name` is not an identifier
    /// `[A-Za-z_][A-Za-z0-9_]*`.
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// assert_eq!(MPoly::var("a_alpha").unwrap().to_string(), "a_alpha");
    /// assert!(MPoly::var("2x").is_err());
    /// ```
    pub fn var(name: &str) -> Result<MPoly, MPolyError> {
        MPoly::monomial(Rational::from(1u32), &[(name, 1)])
    }

    /// The term `c * prod v^e` for the given `(variable, exponent)` pairs (zero exponents are
    /// allowed and ignored; a variable may appear once).
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// use resultant_toolkit::exact::ratio;
    /// let t = MPoly::monomial(ratio(3, 4), &[("y", 3), ("J21", 2), ("a1", 1)]).unwrap();
    /// assert_eq!(t.to_string(), "3/4*J21^2*a1*y^3");
    /// ```
    pub fn monomial(c: Rational, powers: &[(&str, u32)]) -> Result<MPoly, MPolyError> {
        let mut names: Vec<String> = Vec::with_capacity(powers.len());
        for (v, _) in powers {
            check_name(v)?;
            if names.iter().any(|n| n == v) {
                return Err(MPolyError::DuplicateVariable {
                    name: v.to_string(),
                });
            }
            names.push(v.to_string());
        }
        names.sort();
        let mut total: u64 = 0;
        for &(_, e) in powers {
            if e > MAX_EXPONENT {
                return Err(MPolyError::ExponentOverflow {
                    operation: "monomial",
                    degree: e as u64,
                    limit: MAX_EXPONENT,
                });
            }
            total += e as u64;
        }
        if total > MAX_EXPONENT as u64 {
            return Err(MPolyError::ExponentOverflow {
                operation: "monomial",
                degree: total,
                limit: MAX_EXPONENT,
            });
        }
        let mut p = MPoly::empty_with(Arc::from(names));
        if c == 0u32 {
            return Ok(p);
        }
        let mut mono = vec![0u64; p.w];
        set_field(&mut mono, 0, total as u32);
        for &(v, e) in powers {
            let i = p.var_index(v).expect("just inserted");
            set_field(&mut mono, i + 1, e);
        }
        p.exps = mono;
        p.coeffs.push(c);
        Ok(p)
    }

    /// The sum of the given terms `(powers, coefficient)` (like terms are combined, zero terms
    /// dropped).
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// use resultant_toolkit::exact::Rational;
    /// let p = MPoly::from_terms(vec![
    ///     (vec![("x".to_string(), 2)], Rational::from(1)),
    ///     (vec![], Rational::from(-1)),
    ///     (vec![("x".to_string(), 2)], Rational::from(2)),
    /// ]).unwrap();
    /// assert_eq!(p.to_string(), "3*x^2 - 1");
    /// ```
    pub fn from_terms<I>(terms: I) -> Result<MPoly, MPolyError>
    where
        I: IntoIterator<Item = (Vec<(String, u32)>, Rational)>,
    {
        let terms: Vec<(Vec<(String, u32)>, Rational)> = terms.into_iter().collect();
        let mut names: Vec<String> = Vec::new();
        for (pw, _) in &terms {
            for (v, e) in pw {
                check_name(v)?;
                if *e > 0 {
                    names.push(v.clone());
                }
            }
        }
        names.sort();
        names.dedup();
        let vars: Arc<[String]> = Arc::from(names);
        let w = words_for(vars.len());
        let mut raw: Vec<(Vec<u64>, Rational)> = Vec::with_capacity(terms.len());
        for (pw, c) in terms {
            let mut mono = vec![0u64; w];
            let mut total: u64 = 0;
            let mut seen: Vec<&str> = Vec::new();
            for (v, e) in &pw {
                if seen.contains(&v.as_str()) {
                    return Err(MPolyError::DuplicateVariable { name: v.clone() });
                }
                seen.push(v);
                if *e == 0 {
                    continue;
                }
                if *e > MAX_EXPONENT {
                    return Err(MPolyError::ExponentOverflow {
                        operation: "from_terms",
                        degree: *e as u64,
                        limit: MAX_EXPONENT,
                    });
                }
                let i = vars.binary_search(v).expect("collected above");
                set_field(&mut mono, i + 1, *e);
                total += *e as u64;
            }
            if total > MAX_EXPONENT as u64 {
                return Err(MPolyError::ExponentOverflow {
                    operation: "from_terms",
                    degree: total,
                    limit: MAX_EXPONENT,
                });
            }
            set_field(&mut mono, 0, total as u32);
            raw.push((mono, c));
        }
        Ok(MPoly::from_raw(vars, raw))
    }

    /// Builds a polynomial from packed monomials in any order (like terms combined).
    fn from_raw(vars: Arc<[String]>, mut raw: Vec<(Vec<u64>, Rational)>) -> MPoly {
        raw.sort_by(|a, b| b.0.cmp(&a.0));
        let mut p = MPoly::empty_with(vars);
        let mut last: Option<Vec<u64>> = None;
        for (m, c) in raw {
            if last.as_ref() == Some(&m) {
                *p.coeffs.last_mut().expect("a term was pushed") += c;
            } else {
                if p.coeffs.last().is_some_and(|c| *c == 0u32) {
                    p.coeffs.pop();
                    p.exps.truncate(p.exps.len() - p.w);
                }
                p.exps.extend_from_slice(&m);
                p.coeffs.push(c);
                last = Some(m);
            }
        }
        if p.coeffs.last().is_some_and(|c| *c == 0u32) {
            p.coeffs.pop();
            p.exps.truncate(p.exps.len() - p.w);
        }
        p
    }

    // ------------------------------------------------------------------ inspection

    #[inline]
    fn mono(&self, i: usize) -> &[u64] {
        &self.exps[i * self.w..(i + 1) * self.w]
    }

    fn var_index(&self, name: &str) -> Option<usize> {
        self.vars.binary_search_by(|v| v.as_str().cmp(name)).ok()
    }

    /// The variable list (sorted by name). It contains every variable that occurs and may
    /// contain some that do not (see [`MPoly::trimmed`]).
    pub fn vars(&self) -> &[String] {
        &self.vars
    }

    /// The variables that occur with a positive exponent in some term, sorted by name.
    pub fn occurring_vars(&self) -> Vec<&str> {
        self.vars
            .iter()
            .enumerate()
            .filter(|(i, _)| (0..self.len()).any(|t| field(self.mono(t), i + 1) > 0))
            .map(|(_, v)| v.as_str())
            .collect()
    }

    /// The same polynomial with the variables that do not occur removed from its variable list.
    pub fn trimmed(&self) -> MPoly {
        let occ: Vec<String> = self
            .occurring_vars()
            .into_iter()
            .map(String::from)
            .collect();
        if occ.len() == self.vars.len() {
            return self.clone();
        }
        self.project(Arc::from(occ))
    }

    /// Re-packs the terms over `vars`, which must contain every occurring variable.
    fn project(&self, vars: Arc<[String]>) -> MPoly {
        let map: Vec<Option<usize>> = self
            .vars
            .iter()
            .map(|v| vars.binary_search(v).ok())
            .collect();
        let w = words_for(vars.len());
        let mut exps = vec![0u64; self.len() * w];
        for t in 0..self.len() {
            let src = self.mono(t);
            let dst = &mut exps[t * w..(t + 1) * w];
            set_field(dst, 0, field(src, 0));
            for (i, m) in map.iter().enumerate() {
                let e = field(src, i + 1);
                if e > 0 {
                    set_field(dst, m.expect("occurring variable kept") + 1, e);
                }
            }
        }
        // Adding or dropping unused variables keeps the graded lexicographic order.
        MPoly {
            vars,
            w,
            exps,
            coeffs: self.coeffs.clone(),
        }
    }

    /// The number of terms.
    pub fn term_count(&self) -> usize {
        self.coeffs.len()
    }

    fn len(&self) -> usize {
        self.coeffs.len()
    }

    /// `true` for the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.coeffs.is_empty()
    }

    /// `true` if the polynomial is a constant (including zero).
    pub fn is_constant(&self) -> bool {
        self.len() == 0 || (self.len() == 1 && field(self.mono(0), 0) == 0)
    }

    /// The value of a constant polynomial (`Some(0)` for zero), `None` otherwise.
    pub fn constant_value(&self) -> Option<Rational> {
        if self.is_zero() {
            Some(Rational::from(0u32))
        } else if self.is_constant() {
            Some(self.coeffs[0].clone())
        } else {
            None
        }
    }

    /// The terms in decreasing graded lexicographic order (the printing order).
    pub fn terms(&self) -> impl ExactSizeIterator<Item = Term<'_>> + '_ {
        (0..self.len()).map(move |idx| Term { poly: self, idx })
    }

    /// The leading term under the graded lexicographic order; `None` for zero.
    pub fn leading_term(&self) -> Option<Term<'_>> {
        (!self.is_zero()).then_some(Term { poly: self, idx: 0 })
    }

    /// The total degree (largest sum of exponents of a term); `None` for the zero polynomial.
    pub fn total_degree(&self) -> Option<u32> {
        // Terms are sorted by total degree first.
        (!self.is_zero()).then(|| field(self.mono(0), 0))
    }

    /// The degree in `var` (0 if `var` does not occur); `None` for the zero polynomial.
    pub fn degree_in(&self, var: &str) -> Option<u32> {
        if self.is_zero() {
            return None;
        }
        Some(match self.var_index(var) {
            Some(i) => (0..self.len())
                .map(|t| field(self.mono(t), i + 1))
                .max()
                .unwrap_or(0),
            None => 0,
        })
    }

    /// The degree in each variable of [`MPoly::vars`], in that order (all 0 for zero).
    fn partial_degrees(&self) -> Vec<u32> {
        let n = self.vars.len();
        let mut d = vec![0u32; n];
        for t in 0..self.len() {
            let m = self.mono(t);
            for (i, di) in d.iter_mut().enumerate() {
                *di = (*di).max(field(m, i + 1));
            }
        }
        d
    }

    /// The coefficient of the monomial `prod v^e` (zero if absent).
    pub fn coeff_of(&self, powers: &[(&str, u32)]) -> Rational {
        let mut mono = vec![0u64; self.w];
        let mut total = 0u64;
        for &(v, e) in powers {
            if e == 0 {
                continue;
            }
            match self.var_index(v) {
                Some(i) if e <= MAX_EXPONENT => set_field(&mut mono, i + 1, e),
                _ => return Rational::from(0u32),
            }
            total += e as u64;
        }
        if total > MAX_EXPONENT as u64 {
            return Rational::from(0u32);
        }
        set_field(&mut mono, 0, total as u32);
        match self.find(&mono) {
            Some(t) => self.coeffs[t].clone(),
            None => Rational::from(0u32),
        }
    }

    fn find(&self, mono: &[u64]) -> Option<usize> {
        let (mut lo, mut hi) = (0usize, self.len());
        while lo < hi {
            let mid = (lo + hi) / 2;
            match self.mono(mid).cmp(mono) {
                Ordering::Equal => return Some(mid),
                Ordering::Greater => lo = mid + 1,
                Ordering::Less => hi = mid,
            }
        }
        None
    }

    // ------------------------------------------------------------------ variable merging

    /// The two operands re-packed over the union of their variable lists (borrowed unchanged
    /// when the lists already agree).
    fn unify<'a>(
        a: &'a MPoly,
        b: &'a MPoly,
    ) -> (std::borrow::Cow<'a, MPoly>, std::borrow::Cow<'a, MPoly>) {
        use std::borrow::Cow;
        if Arc::ptr_eq(&a.vars, &b.vars) || a.vars == b.vars {
            return (Cow::Borrowed(a), Cow::Borrowed(b));
        }
        // A constant fits any variable list: re-pack only the other side when cheap.
        let mut union: Vec<String> = Vec::with_capacity(a.vars.len() + b.vars.len());
        let (mut i, mut j) = (0, 0);
        while i < a.vars.len() || j < b.vars.len() {
            match (a.vars.get(i), b.vars.get(j)) {
                (Some(x), Some(y)) if x == y => {
                    union.push(x.clone());
                    i += 1;
                    j += 1;
                }
                (Some(x), Some(y)) if x < y => {
                    union.push(x.clone());
                    i += 1;
                }
                (Some(_), Some(y)) => {
                    union.push(y.clone());
                    j += 1;
                }
                (Some(x), None) => {
                    union.push(x.clone());
                    i += 1;
                }
                (None, Some(y)) => {
                    union.push(y.clone());
                    j += 1;
                }
                (None, None) => unreachable!(),
            }
        }
        let ca = if union.len() == a.vars.len() {
            Cow::Borrowed(a)
        } else {
            Cow::Owned(a.project(Arc::from(union.clone())))
        };
        let vars = ca.vars.clone();
        let cb = if union.len() == b.vars.len() {
            Cow::Borrowed(b)
        } else {
            Cow::Owned(b.project(vars))
        };
        (ca, cb)
    }

    // ------------------------------------------------------------------ arithmetic

    /// `self + other` (exact; the variable lists are merged).
    pub fn add(&self, other: &MPoly) -> MPoly {
        self.add_signed(other, false)
    }

    /// `self - other` (exact; the variable lists are merged).
    pub fn sub(&self, other: &MPoly) -> MPoly {
        self.add_signed(other, true)
    }

    fn add_signed(&self, other: &MPoly, negate: bool) -> MPoly {
        let (a, b) = MPoly::unify(self, other);
        let (a, b) = (a.as_ref(), b.as_ref());
        let mut p = MPoly::empty_with(a.vars.clone());
        p.exps.reserve(a.exps.len() + b.exps.len());
        p.coeffs.reserve(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        while i < a.len() || j < b.len() {
            let ord = match (i < a.len(), j < b.len()) {
                (true, true) => a.mono(i).cmp(b.mono(j)),
                (true, false) => Ordering::Greater,
                _ => Ordering::Less,
            };
            match ord {
                Ordering::Greater => {
                    p.exps.extend_from_slice(a.mono(i));
                    p.coeffs.push(a.coeffs[i].clone());
                    i += 1;
                }
                Ordering::Less => {
                    p.exps.extend_from_slice(b.mono(j));
                    p.coeffs.push(if negate {
                        -&b.coeffs[j]
                    } else {
                        b.coeffs[j].clone()
                    });
                    j += 1;
                }
                Ordering::Equal => {
                    let c = if negate {
                        &a.coeffs[i] - &b.coeffs[j]
                    } else {
                        &a.coeffs[i] + &b.coeffs[j]
                    };
                    if c != 0u32 {
                        p.exps.extend_from_slice(a.mono(i));
                        p.coeffs.push(c);
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        p
    }

    /// The sum of many polynomials at once: all terms are gathered over the union of the
    /// variable lists, sorted once and combined, so `n` summands with `N` terms in all cost
    /// `O(N log N)` (pairwise addition would cost `O(n N)`).
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// let parts: Vec<MPoly> = ["x", "y", "-x", "1"].iter().map(|s| s.parse().unwrap()).collect();
    /// assert_eq!(MPoly::sum(&parts).to_string(), "y + 1");
    /// ```
    pub fn sum<'a, I>(polys: I) -> MPoly
    where
        I: IntoIterator<Item = &'a MPoly>,
    {
        let polys: Vec<&MPoly> = polys.into_iter().collect();
        match polys.len() {
            0 => return MPoly::zero(),
            1 => return polys[0].clone(),
            2 => return polys[0].add(polys[1]),
            _ => {}
        }
        let mut names: Vec<String> = polys.iter().flat_map(|p| p.vars.iter().cloned()).collect();
        names.sort();
        names.dedup();
        let vars: Arc<[String]> = Arc::from(names);
        let mut raw: Vec<(Vec<u64>, Rational)> =
            Vec::with_capacity(polys.iter().map(|p| p.len()).sum());
        for p in polys {
            let q;
            let p = if *p.vars == *vars {
                p
            } else {
                q = p.project(vars.clone());
                &q
            };
            for t in 0..p.len() {
                raw.push((p.mono(t).to_vec(), p.coeffs[t].clone()));
            }
        }
        MPoly::from_raw(vars, raw)
    }

    /// `-self`.
    pub fn neg(&self) -> MPoly {
        MPoly {
            vars: self.vars.clone(),
            w: self.w,
            exps: self.exps.clone(),
            coeffs: self.coeffs.iter().map(|c| -c).collect(),
        }
    }

    /// `c * self` for a rational `c`.
    pub fn scale(&self, c: &Rational) -> MPoly {
        if *c == 0u32 {
            return MPoly::empty_with(self.vars.clone());
        }
        MPoly {
            vars: self.vars.clone(),
            w: self.w,
            exps: self.exps.clone(),
            coeffs: self.coeffs.iter().map(|a| a * c).collect(),
        }
    }

    /// `self / c` for a nonzero rational `c`.
    pub fn div_scalar(&self, c: &Rational) -> Result<MPoly, MPolyError> {
        if *c == 0u32 {
            return Err(MPolyError::DivisionByZero {
                context: "MPoly::div_scalar",
            });
        }
        Ok(MPoly {
            vars: self.vars.clone(),
            w: self.w,
            exps: self.exps.clone(),
            coeffs: self.coeffs.iter().map(|a| a / c).collect(),
        })
    }

    /// `self * other`, exact; [`MPolyError::ExponentOverflow`] if a total degree of the
    /// product would exceed [`MAX_EXPONENT`].
    ///
    /// Cost: `|self| |other|` integer multiply-adds (machine words when the denominator-cleared
    /// coefficients fit in 63 bits), plus sorting the distinct product monomials.
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// let f: MPoly = "x + 1/2*y".parse().unwrap();
    /// let g: MPoly = "x - 1/2*y".parse().unwrap();
    /// assert_eq!(f.checked_mul(&g).unwrap().to_string(), "x^2 - 1/4*y^2");
    /// ```
    pub fn checked_mul(&self, other: &MPoly) -> Result<MPoly, MPolyError> {
        let (a, b) = MPoly::unify(self, other);
        let (a, b) = (a.as_ref(), b.as_ref());
        if a.is_zero() || b.is_zero() {
            return Ok(MPoly::empty_with(a.vars.clone()));
        }
        let deg = field(a.mono(0), 0) as u64 + field(b.mono(0), 0) as u64;
        if deg > MAX_EXPONENT as u64 {
            return Err(MPolyError::ExponentOverflow {
                operation: "multiplication",
                degree: deg,
                limit: MAX_EXPONENT,
            });
        }
        // Multiplying by one term keeps the order: no hashing or sorting needed.
        if a.len() == 1 || b.len() == 1 {
            let (t, p) = if a.len() == 1 { (a, b) } else { (b, a) };
            let tm = t.mono(0);
            let tc = &t.coeffs[0];
            let mut exps = Vec::with_capacity(p.exps.len());
            for i in 0..p.len() {
                exps.extend(p.mono(i).iter().zip(tm).map(|(x, y)| x + y));
            }
            let coeffs = if *tc == 1u32 {
                p.coeffs.clone()
            } else {
                p.coeffs.iter().map(|c| c * tc).collect()
            };
            return Ok(MPoly {
                vars: a.vars.clone(),
                w: a.w,
                exps,
                coeffs,
            });
        }
        let (ai, da) = integer_coeffs(&a.coeffs);
        let (bi, db) = integer_coeffs(&b.coeffs);
        let w = a.w;
        let mut result = None;
        if let (Some(as_), Some(bs)) = (to_small(&ai), to_small(&bi)) {
            let prods = [(&a.exps[..], &as_[..], &b.exps[..], &bs[..])];
            result = with_key!(w, mul_small::<_>(w, &prods));
        }
        let (exps, nums) = match result {
            Some(r) => r,
            None => {
                let prods = [(&a.exps[..], &ai[..], &b.exps[..], &bi[..])];
                with_key!(w, mul_big::<_>(w, &prods))
            }
        };
        Ok(MPoly {
            vars: a.vars.clone(),
            w,
            exps,
            coeffs: over_denominator(nums, da * db),
        })
    }

    /// `a * b - c * d` in one pass: both products are accumulated into one hash map, so the
    /// distinct monomials are sorted once and no intermediate product is built. This is the
    /// update `m_ij m_kk - m_ik m_kj` of Bareiss elimination. Exact; errors as
    /// [`MPoly::checked_mul`].
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// let p = |s: &str| s.parse::<MPoly>().unwrap();
    /// let r = MPoly::mul_sub(&p("x + y"), &p("x - y"), &p("x"), &p("x + 1/2")).unwrap();
    /// assert_eq!(r.to_string(), "-y^2 - 1/2*x");
    /// ```
    pub fn mul_sub(a: &MPoly, b: &MPoly, c: &MPoly, d: &MPoly) -> Result<MPoly, MPolyError> {
        if a.is_zero() || b.is_zero() {
            return Ok(c.checked_mul(d)?.neg());
        }
        if c.is_zero() || d.is_zero() {
            return a.checked_mul(b);
        }
        for (x, y) in [(a, b), (c, d)] {
            let deg = field(x.mono(0), 0) as u64 + field(y.mono(0), 0) as u64;
            if deg > MAX_EXPONENT as u64 {
                return Err(MPolyError::ExponentOverflow {
                    operation: "multiplication",
                    degree: deg,
                    limit: MAX_EXPONENT,
                });
            }
        }
        let mut names: Vec<String> = [a, b, c, d]
            .iter()
            .flat_map(|p| p.vars.iter().cloned())
            .collect();
        names.sort();
        names.dedup();
        let vars: Arc<[String]> = if *a.vars == names[..] {
            a.vars.clone()
        } else {
            Arc::from(names)
        };
        fn fit<'p>(p: &'p MPoly, vars: &Arc<[String]>) -> std::borrow::Cow<'p, MPoly> {
            if *p.vars == **vars {
                std::borrow::Cow::Borrowed(p)
            } else {
                std::borrow::Cow::Owned(p.project(vars.clone()))
            }
        }
        let (a, b, c, d) = (fit(a, &vars), fit(b, &vars), fit(c, &vars), fit(d, &vars));
        let (mut ai, da) = integer_coeffs(&a.coeffs);
        let (bi, db) = integer_coeffs(&b.coeffs);
        let (mut ci, dc) = integer_coeffs(&c.coeffs);
        let (di, dd) = integer_coeffs(&d.coeffs);
        // a b - c d = (s1 a_Z b_Z - s2 c_Z d_Z) / L with L = lcm(da db, dc dd).
        let (p1, p2) = (da * db, dc * dd);
        let l = (&p1).lcm(&p2);
        let s1 = Integer::from(DivExact::div_exact(&l, &p1));
        let s2 = -Integer::from(DivExact::div_exact(&l, &p2));
        if s1 != 1 {
            for x in ai.iter_mut() {
                *x *= &s1;
            }
        }
        for x in ci.iter_mut() {
            *x *= &s2;
        }
        let w = a.w;
        let mut result = None;
        if let (Some(as_), Some(bs), Some(cs), Some(ds)) =
            (to_small(&ai), to_small(&bi), to_small(&ci), to_small(&di))
        {
            let prods = [
                (&a.exps[..], &as_[..], &b.exps[..], &bs[..]),
                (&c.exps[..], &cs[..], &d.exps[..], &ds[..]),
            ];
            result = with_key!(w, mul_small::<_>(w, &prods));
        }
        let (exps, nums) = match result {
            Some(r) => r,
            None => {
                let prods = [
                    (&a.exps[..], &ai[..], &b.exps[..], &bi[..]),
                    (&c.exps[..], &ci[..], &d.exps[..], &di[..]),
                ];
                with_key!(w, mul_big::<_>(w, &prods))
            }
        };
        Ok(MPoly {
            vars,
            w,
            exps,
            coeffs: over_denominator(nums, l),
        })
    }

    /// `self^e` by repeated squaring; `self^0 = 1` (also for `self = 0`).
    /// [`MPolyError::ExponentOverflow`] if `e * total_degree` exceeds [`MAX_EXPONENT`] (checked
    /// before any multiplication).
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// let f: MPoly = "x + y".parse().unwrap();
    /// assert_eq!(f.pow(3).unwrap().to_string(), "x^3 + 3*x^2*y + 3*x*y^2 + y^3");
    /// let x = MPoly::var("x").unwrap();
    /// assert!(x.pow(70_000).is_err());
    /// ```
    pub fn pow(&self, e: u64) -> Result<MPoly, MPolyError> {
        if e == 0 {
            return Ok(MPoly::one());
        }
        if self.is_zero() {
            return Ok(self.clone());
        }
        let deg = (field(self.mono(0), 0) as u64).saturating_mul(e);
        if deg > MAX_EXPONENT as u64 {
            return Err(MPolyError::ExponentOverflow {
                operation: "power",
                degree: deg,
                limit: MAX_EXPONENT,
            });
        }
        if self.len() == 1 {
            // A single term: multiply the exponents, power the coefficient.
            let m = self.mono(0);
            let mut mono = vec![0u64; self.w];
            for k in 0..=self.vars.len() {
                set_field(&mut mono, k, field(m, k) * e as u32);
            }
            return Ok(MPoly {
                vars: self.vars.clone(),
                w: self.w,
                exps: mono,
                coeffs: vec![Pow::pow(&self.coeffs[0], e)],
            });
        }
        let mut base = self.clone();
        let mut acc: Option<MPoly> = None;
        let mut e = e;
        loop {
            if e & 1 == 1 {
                acc = Some(match acc {
                    None => base.clone(),
                    Some(a) => a.checked_mul(&base)?,
                });
            }
            e >>= 1;
            if e == 0 {
                break;
            }
            base = base.checked_mul(&base)?;
        }
        Ok(acc.expect("e > 0"))
    }

    /// Exact division: `Some(q)` with `self = q * d` if `d` divides `self` in `Q[vars]`, else
    /// `None` (also for `d = 0`).
    ///
    /// Algorithm: the heap division of Monagan and Pearce under the graded lexicographic order,
    /// stopped as soon as the leading monomial of the running remainder is not divisible by the
    /// leading monomial of `d` or a quotient term would exceed the degree bound
    /// `deg_v self - deg_v d` in some variable (both prove non-divisibility, because `Q[vars]`
    /// is an integral domain and the remainder of division by one polynomial is unique).
    /// The division runs over `Z` on the denominator-cleared dividend and the primitive part of
    /// `d`; by Gauss's lemma every coefficient of an exact quotient is then an integer, so a
    /// quotient coefficient that `lc(d)` does not divide also proves non-divisibility.
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// let f: MPoly = "x^2 - y^2".parse().unwrap();
    /// let g: MPoly = "x + y".parse().unwrap();
    /// assert_eq!(f.checked_div_exact(&g).unwrap().to_string(), "x - y");
    /// assert!(f.checked_div_exact(&"x + 2*y".parse().unwrap()).is_none());
    /// ```
    pub fn checked_div_exact(&self, d: &MPoly) -> Option<MPoly> {
        if d.is_zero() {
            return None;
        }
        if self.is_zero() {
            return Some(self.clone());
        }
        if d.is_constant() {
            if d.coeffs[0] == 1u32 {
                return Some(self.clone());
            }
            return self.div_scalar(&d.coeffs[0]).ok();
        }
        let (f, g) = MPoly::unify(self, d);
        let (f, g) = (f.as_ref(), g.as_ref());
        let df = f.partial_degrees();
        let dg = g.partial_degrees();
        let mut max_q = Vec::with_capacity(df.len());
        for (x, y) in df.iter().zip(&dg) {
            if y > x {
                return None;
            }
            max_q.push(x - y);
        }
        if field(g.mono(0), 0) > field(f.mono(0), 0) {
            return None;
        }
        // The smallest terms must divide too (cheap necessary condition).
        let mut scratch = vec![0u64; f.w];
        let no_bound = vec![MAX_EXPONENT; max_q.len()];
        if !mono_div_into(
            f.mono(f.len() - 1),
            g.mono(g.len() - 1),
            &mut scratch,
            &no_bound,
        ) {
            return None;
        }
        // Over Z with a primitive divisor (Gauss's lemma: an exact quotient is then integral):
        // f = fi / df, g = gp * cont / dg, so f / g = (fi / gp) * dg / (df * cont).
        let w = f.w;
        let (fi, df) = integer_coeffs(&f.coeffs);
        let (mut gp, dg) = integer_coeffs(&g.coeffs);
        let mut cont = Natural::from(0u32);
        for c in &gp {
            cont = cont.gcd(c.unsigned_abs_ref());
            if cont == 1u32 {
                break;
            }
        }
        if cont != 1u32 {
            let ci = Integer::from(cont.clone());
            for c in gp.iter_mut() {
                *c = DivExact::div_exact(&*c, &ci);
            }
        }
        let small = |v: &[Integer]| -> Option<Vec<i64>> {
            v.iter().map(|c| i64::try_from(c).ok()).collect()
        };
        let mut outcome = kernel::DivOutcome::Overflow;
        if let (Some(fs), Some(gs)) = (small(&fi), small(&gp)) {
            outcome = match with_key!(w, div_small::<_>(w, &f.exps, &fs, &g.exps, &gs, &max_q)) {
                kernel::DivOutcome::Quotient(e, c) => {
                    kernel::DivOutcome::Quotient(e, c.into_iter().map(Integer::from).collect())
                }
                kernel::DivOutcome::NotDivisible => kernel::DivOutcome::NotDivisible,
                kernel::DivOutcome::Overflow => kernel::DivOutcome::Overflow,
            };
        }
        if matches!(outcome, kernel::DivOutcome::Overflow) {
            outcome = with_key!(w, div_big::<_>(w, &f.exps, &fi, &g.exps, &gp, &max_q));
        }
        let (exps, qi) = match outcome {
            kernel::DivOutcome::Quotient(e, c) => (e, c),
            _ => return None,
        };
        let scale = Rational::from_naturals(dg, df * cont);
        let coeffs: Vec<Rational> = if scale == 1u32 {
            qi.into_iter().map(Rational::from).collect()
        } else {
            qi.into_iter().map(|c| Rational::from(c) * &scale).collect()
        };
        Some(MPoly {
            vars: f.vars.clone(),
            w,
            exps,
            coeffs,
        })
    }

    /// Exact division as a `Result`: [`MPolyError::DivisionByZero`] for `d = 0`,
    /// [`MPolyError::NotDivisible`] when `d` does not divide `self`.
    pub fn div_exact(&self, d: &MPoly) -> Result<MPoly, MPolyError> {
        if d.is_zero() {
            return Err(MPolyError::DivisionByZero {
                context: "MPoly::div_exact",
            });
        }
        self.checked_div_exact(d).ok_or(MPolyError::NotDivisible)
    }

    // ------------------------------------------------------------------ substitution

    /// `self` with `var` replaced by the rational `value` (exact; `var` is dropped from the
    /// variable list).
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// use resultant_toolkit::exact::ratio;
    /// let f: MPoly = "x^2*y + x".parse().unwrap();
    /// assert_eq!(f.subs_rational("x", &ratio(1, 2)).to_string(), "1/4*y + 1/2");
    /// ```
    pub fn subs_rational(&self, var: &str, value: &Rational) -> MPoly {
        self.eval_partial(&[(var, value.clone())])
    }

    /// Partial evaluation: every variable named in `values` is replaced by its rational value
    /// (names not in the polynomial are ignored; a name given twice takes its first value).
    /// The substituted variables are dropped from the variable list.
    pub fn eval_partial(&self, values: &[(&str, Rational)]) -> MPoly {
        let mut which: Vec<Option<&Rational>> = vec![None; self.vars.len()];
        for (v, val) in values {
            if let Some(i) = self.var_index(v) {
                if which[i].is_none() {
                    which[i] = Some(val);
                }
            }
        }
        if which.iter().all(|x| x.is_none()) {
            return self.clone();
        }
        let keep: Vec<String> = self
            .vars
            .iter()
            .zip(&which)
            .filter(|(_, x)| x.is_none())
            .map(|(v, _)| v.clone())
            .collect();
        let vars: Arc<[String]> = Arc::from(keep);
        let w = words_for(vars.len());
        // Powers of each substituted value, computed once per distinct exponent.
        let mut cache: Vec<std::collections::HashMap<u32, Rational>> =
            vec![std::collections::HashMap::new(); self.vars.len()];
        let mut raw: Vec<(Vec<u64>, Rational)> = Vec::with_capacity(self.len());
        for t in 0..self.len() {
            let m = self.mono(t);
            let mut c = self.coeffs[t].clone();
            let mut mono = vec![0u64; w];
            let mut total = 0u32;
            let mut k = 0usize;
            for (i, val) in which.iter().enumerate() {
                let e = field(m, i + 1);
                match val {
                    Some(x) => {
                        if e > 0 {
                            let pw = cache[i].entry(e).or_insert_with(|| Pow::pow(*x, e as u64));
                            c *= &*pw;
                        }
                    }
                    None => {
                        set_field(&mut mono, k + 1, e);
                        total += e;
                        k += 1;
                    }
                }
            }
            if c == 0u32 {
                continue;
            }
            set_field(&mut mono, 0, total);
            raw.push((mono, c));
        }
        MPoly::from_raw(vars, raw)
    }

    /// Full evaluation at rationals: the value of `self` when every occurring variable is
    /// replaced by its value in `values`. [`MPolyError::UnassignedVariable`] names the first
    /// occurring variable without a value.
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// use resultant_toolkit::exact::{ratio, Rational};
    /// let f: MPoly = "x^2 - 3*x*y".parse().unwrap();
    /// let v = f.eval(&[("x", Rational::from(2)), ("y", ratio(1, 3))]).unwrap();
    /// assert_eq!(v, Rational::from(2));
    /// assert!(f.eval(&[("x", Rational::from(2))]).is_err());
    /// ```
    pub fn eval(&self, values: &[(&str, Rational)]) -> Result<Rational, MPolyError> {
        let p = self.eval_partial(values);
        if let Some(v) = p.occurring_vars().first() {
            return Err(MPolyError::UnassignedVariable {
                name: v.to_string(),
            });
        }
        Ok(p.constant_value().expect("no variable occurs"))
    }

    /// `self` with the variable `var` replaced by the polynomial `g` (Horner's scheme in `g`
    /// over the coefficients of the univariate view in `var`). `var` may occur in `g`.
    /// [`MPolyError::ExponentOverflow`] if a degree of the result would exceed [`MAX_EXPONENT`].
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// let f: MPoly = "x^2 + y".parse().unwrap();
    /// let g: MPoly = "y - 1".parse().unwrap();
    /// assert_eq!(f.subs("x", &g).unwrap().to_string(), "y^2 - y + 1");
    /// ```
    pub fn subs(&self, var: &str, g: &MPoly) -> Result<MPoly, MPolyError> {
        if self.var_index(var).is_none() {
            return Ok(self.clone());
        }
        let u = self.to_univariate(var);
        let mut acc = MPoly::zero();
        for c in u.coeffs().iter().rev() {
            acc = acc.checked_mul(g)?.add(c);
        }
        Ok(acc)
    }

    // ------------------------------------------------------------------ univariate view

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

    /// The largest number of significant bits of a numerator or denominator of a coefficient
    /// (0 for the zero polynomial): a size measure used by the parser's limits.
    pub fn max_coeff_bits(&self) -> u64 {
        use crate::exact::traits::SignificantBits;
        self.coeffs
            .iter()
            .map(|c| {
                c.numerator_ref()
                    .significant_bits()
                    .max(c.denominator_ref().significant_bits())
            })
            .max()
            .unwrap_or(0)
    }
}

/// The coefficients times their common denominator `D` (the lcm of the denominators), and `D`.
fn integer_coeffs(c: &[Rational]) -> (Vec<Integer>, Natural) {
    let mut d = Natural::from(1u32);
    for x in c {
        if *x.denominator_ref() != 1u32 {
            d = (&d).lcm(x.denominator_ref());
        }
    }
    let v = c
        .iter()
        .map(|x| {
            let sign = *x >= 0u32;
            let num = if d == 1u32 {
                x.numerator_ref().clone()
            } else {
                x.numerator_ref() * (&d).div_exact(x.denominator_ref())
            };
            Integer::from_sign_and_abs(sign, num)
        })
        .collect();
    (v, d)
}

fn mul_small<K: MonoKey>(
    w: usize,
    products: &[kernel::TermProduct<'_, i64>],
) -> Option<(Vec<u64>, Vec<Integer>)> {
    kernel::mul_terms::<K, i128>(w, products)
}

fn mul_big<K: MonoKey>(
    w: usize,
    products: &[kernel::TermProduct<'_, Integer>],
) -> (Vec<u64>, Vec<Integer>) {
    kernel::mul_terms::<K, Integer>(w, products).expect("Integer accumulators never overflow")
}

fn to_small(v: &[Integer]) -> Option<Vec<i64>> {
    v.iter().map(|c| i64::try_from(c).ok()).collect()
}

/// `nums[i] / den` as rationals.
fn over_denominator(nums: Vec<Integer>, den: Natural) -> Vec<Rational> {
    if den == 1u32 {
        nums.into_iter().map(Rational::from).collect()
    } else {
        let den = Integer::from(den);
        nums.into_iter()
            .map(|n| Rational::from_integers_ref(&n, &den))
            .collect()
    }
}

fn div_small<K: MonoKey>(
    w: usize,
    fe: &[u64],
    fc: &[i64],
    ge: &[u64],
    gc: &[i64],
    max_q: &[u32],
) -> kernel::DivOutcome<i64> {
    kernel::div_terms::<K, i128>(w, fe, fc, ge, gc, max_q)
}

fn div_big<K: MonoKey>(
    w: usize,
    fe: &[u64],
    fc: &[Integer],
    ge: &[u64],
    gc: &[Integer],
    max_q: &[u32],
) -> kernel::DivOutcome<Integer> {
    kernel::div_terms::<K, Integer>(w, fe, fc, ge, gc, max_q)
}

impl PartialEq for MPoly {
    fn eq(&self, other: &MPoly) -> bool {
        if self.len() != other.len() {
            return false;
        }
        if Arc::ptr_eq(&self.vars, &other.vars) || self.vars == other.vars {
            return self.exps == other.exps && self.coeffs == other.coeffs;
        }
        let (a, b) = MPoly::unify(self, other);
        a.exps == b.exps && a.coeffs == b.coeffs
    }
}

impl Eq for MPoly {}

impl Default for MPoly {
    fn default() -> Self {
        MPoly::zero()
    }
}

impl fmt::Debug for MPoly {
    /// The plain-text form and the variable list: `MPoly(x^2 - y; vars [x, y])`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "MPoly({}; vars {:?})", self, &*self.vars)
    }
}

impl From<Rational> for MPoly {
    fn from(c: Rational) -> Self {
        MPoly::constant(c)
    }
}

impl From<i64> for MPoly {
    fn from(n: i64) -> Self {
        MPoly::from_i64(n)
    }
}

/// `Q[vars]` as a [`Ring`], for the generic fraction-free algorithms (Bareiss elimination,
/// subresultants).
///
/// # Panics
///
/// `mul_ref` (and hence `pow`) panics if a total degree of the product would exceed
/// [`MAX_EXPONENT`] = 65535; use [`MPoly::checked_mul`] / [`MPoly::pow`] where degrees are not
/// bounded in advance; the resultant algorithms check [`Ring::DEGREE_LIMIT`] against their
/// inputs first and return a typed error instead. `div_exact` returns
/// [`AlgebraError::InexactDivision`] when the precondition (exact divisibility) fails;
/// `checked_div_exact` returns `None`.
impl Ring for MPoly {
    fn zero() -> Self {
        MPoly::zero()
    }
    fn one() -> Self {
        MPoly::one()
    }
    fn is_zero(&self) -> bool {
        self.coeffs.is_empty()
    }
    fn is_one(&self) -> bool {
        self.len() == 1 && field(self.mono(0), 0) == 0 && self.coeffs[0] == 1u32
    }
    fn add_ref(&self, other: &Self) -> Self {
        MPoly::add(self, other)
    }
    fn sub_ref(&self, other: &Self) -> Self {
        MPoly::sub(self, other)
    }
    fn mul_ref(&self, other: &Self) -> Self {
        match self.checked_mul(other) {
            Ok(p) => p,
            Err(e) => panic!("MPoly multiplication: {e}"),
        }
    }
    fn neg_ref(&self) -> Self {
        MPoly::neg(self)
    }
    fn from_i64(n: i64) -> Self {
        MPoly::from_i64(n)
    }
    fn div_exact(&self, d: &Self) -> Result<Self, AlgebraError> {
        if d.is_zero() {
            return Err(AlgebraError::DivisionByZero {
                context: "exact division of multivariate polynomials",
            });
        }
        self.checked_div_exact(d)
            .ok_or(AlgebraError::InexactDivision {
                context: "exact division of multivariate polynomials",
            })
    }
    const DEGREE_LIMIT: Option<u64> = Some(MAX_EXPONENT as u64);
    fn limit_degree(&self) -> u64 {
        self.total_degree().unwrap_or(0) as u64
    }
    fn checked_div_exact(&self, d: &Self) -> Option<Self> {
        MPoly::checked_div_exact(self, d)
    }
    fn pow(&self, e: u64) -> Self {
        match MPoly::pow(self, e) {
            Ok(p) => p,
            Err(err) => panic!("MPoly power: {err}"),
        }
    }
}

impl std::ops::Add for &MPoly {
    type Output = MPoly;
    fn add(self, rhs: &MPoly) -> MPoly {
        MPoly::add(self, rhs)
    }
}

impl std::ops::Sub for &MPoly {
    type Output = MPoly;
    fn sub(self, rhs: &MPoly) -> MPoly {
        MPoly::sub(self, rhs)
    }
}

impl std::ops::Neg for &MPoly {
    type Output = MPoly;
    fn neg(self) -> MPoly {
        MPoly::neg(self)
    }
}

/// `&f * &g`; panics on exponent overflow like [`Ring::mul_ref`] (see [`MPoly::checked_mul`]).
impl std::ops::Mul for &MPoly {
    type Output = MPoly;
    fn mul(self, rhs: &MPoly) -> MPoly {
        Ring::mul_ref(self, rhs)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(s: &str) -> MPoly {
        s.parse().unwrap()
    }

    #[test]
    fn packing_round_trip() {
        let mut m = vec![0u64; 3];
        for k in 0..11 {
            set_field(&mut m, k, 1000 + k as u32);
        }
        for k in 0..11 {
            assert_eq!(field(&m, k), 1000 + k as u32);
        }
        set_field(&mut m, 5, 65535);
        assert_eq!(field(&m, 5), 65535);
        assert_eq!(field(&m, 4), 1004);
        assert_eq!(field(&m, 6), 1006);
    }

    #[test]
    fn mixed_variable_lists_merge() {
        let f = p("a*x + b");
        let g = p("c + x");
        assert_eq!((&f + &g).to_string(), "a*x + b + c + x");
        assert_eq!((&f * &g).to_string(), "a*c*x + a*x^2 + b*c + b*x");
        assert_eq!(&(&f + &g) - &g, f);
    }

    #[test]
    fn integer_overflow_falls_back_to_big_integers() {
        // Coefficients near 2^62: the i128 accumulators overflow on summing two products.
        let big = Rational::from(i64::MAX);
        let f = MPoly::from_terms(vec![
            (vec![("x".into(), 1)], big.clone()),
            (vec![("y".into(), 1)], big.clone()),
        ])
        .unwrap();
        let sq = f.checked_mul(&f).unwrap();
        let b2 = &big * &big;
        assert_eq!(
            sq.coeff_of(&[("x", 1), ("y", 1)]),
            Rational::from(2u32) * &b2
        );
        assert_eq!(sq.coeff_of(&[("x", 2)]), b2);
    }

    #[test]
    fn division_respects_degree_bounds() {
        let f = p("x^3 - y^3");
        assert_eq!(
            f.checked_div_exact(&p("x - y")).unwrap(),
            p("x^2 + x*y + y^2")
        );
        assert!(f.checked_div_exact(&p("x + y")).is_none());
        assert!(p("x").checked_div_exact(&p("x - y")).is_none());
        assert!(f.checked_div_exact(&MPoly::zero()).is_none());
        assert_eq!(
            f.checked_div_exact(&p("2")).unwrap(),
            p("1/2*x^3 - 1/2*y^3")
        );
    }
}

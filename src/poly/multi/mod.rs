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
//!
//! # Layout
//!
//! One file per operation: `construction.rs` (constants, variables, monomials, term lists),
//! `inspection.rs` (terms, degrees, coefficients), `variables.rs` (variable lists, trimming,
//! merging two operands' lists), `add.rs` (sums, negation, scalar multiples), `mul.rs`
//! (products, `a*b - c*d`, powers), `div.rs` (exact division), `subs.rs` (evaluation and
//! substitution), `univariate.rs` (the views in one variable), `ring.rs` (the [`Ring`] impl and
//! the operators) and `kernel.rs` (the inner loops of multiplication and division). This file
//! holds the type, its error, the exponent packing and the trait impls.
//!
//! [`Ring`]: crate::poly::Ring

use crate::exact::Rational;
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

mod add;
mod construction;
mod div;
mod inspection;
mod kernel;
mod mul;
mod ring;
mod subs;
mod univariate;
mod variables;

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

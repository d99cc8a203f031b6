//! The coefficient-ring abstraction shared by every polynomial type and by the resultant
//! algorithms.

use crate::error::AlgebraError;
use crate::exact::traits::{DivExact, DivisibleBy};
use crate::exact::{Integer, Rational};
use std::fmt::Debug;

/// A commutative ring with unity, given by reference-taking operations (so big-number
/// coefficients are never cloned needlessly), plus exact division for integral domains.
///
/// Implemented for [`Integer`], [`Rational`], dense univariate polynomials over a ring, and the
/// sparse multivariate polynomials of [`crate::poly`]; the fraction-free algorithms (Bareiss,
/// subresultants) are written once against this trait.
pub trait Ring: Clone + PartialEq + Debug {
    /// The additive identity.
    fn zero() -> Self;
    /// The multiplicative identity.
    fn one() -> Self;
    /// `self == 0`.
    fn is_zero(&self) -> bool;
    /// `self + other`.
    fn add_ref(&self, other: &Self) -> Self;
    /// `self - other`.
    fn sub_ref(&self, other: &Self) -> Self;
    /// `self * other`.
    fn mul_ref(&self, other: &Self) -> Self;
    /// `-self`.
    fn neg_ref(&self) -> Self;
    /// The image of a machine integer.
    fn from_i64(n: i64) -> Self;
    /// The exact quotient `self / d`, where `d != 0` must divide `self` (as in every division
    /// of Bareiss elimination and the subresultant PRS).
    ///
    /// # Errors
    ///
    /// [`AlgebraError::DivisionByZero`] for `d == 0`; [`AlgebraError::InexactDivision`] when
    /// the type detects that `d` does not divide `self` (the polynomial types always check,
    /// as their division computes the remainder anyway; for [`Integer`] the quotient of a
    /// non-divisible pair is unspecified, and [`Ring::checked_div_exact`] checks).
    fn div_exact(&self, d: &Self) -> Result<Self, AlgebraError>;
    /// `Some(self / d)` if `d != 0` divides `self` in this ring, else `None`.
    fn checked_div_exact(&self, d: &Self) -> Option<Self>;

    /// `self == 1`.
    fn is_one(&self) -> bool {
        *self == Self::one()
    }
    /// `self += other`.
    fn add_assign_ref(&mut self, other: &Self) {
        *self = self.add_ref(other);
    }
    /// `self -= other`.
    fn sub_assign_ref(&mut self, other: &Self) {
        *self = self.sub_ref(other);
    }
    /// The largest "degree" a value may have before [`Ring::mul_ref`] overflows, `None` when
    /// multiplication never fails (numbers, dense polynomials over them). `Some` for the
    /// sparse multivariate polynomials ([`crate::poly::MAX_EXPONENT`]): the resultant
    /// algorithms refuse, with a typed error, inputs whose intermediate results could pass
    /// it (`resultant::degree_guard`).
    const DEGREE_LIMIT: Option<u64> = None;
    /// The degree measured against [`Ring::DEGREE_LIMIT`] (the total degree of a
    /// multivariate polynomial; 0 for the types without a limit).
    fn limit_degree(&self) -> u64 {
        0
    }
    /// `self * other`, or [`AlgebraError::LimitExceeded`] when the product could pass
    /// [`Ring::DEGREE_LIMIT`] (the sum of the two [`Ring::limit_degree`]s bounds the product's:
    /// a sum of products of terms has at most that degree). The fallible form of
    /// [`Ring::mul_ref`], which panics there; the generic algorithms (Bareiss, the
    /// subresultant chain) multiply through it, so a hostile input gives a typed error.
    fn try_mul(&self, other: &Self) -> Result<Self, AlgebraError> {
        if let Some(limit) = Self::DEGREE_LIMIT {
            let d = self.limit_degree().saturating_add(other.limit_degree());
            if d > limit {
                return Err(AlgebraError::LimitExceeded {
                    what: "total degree of a product",
                    value: usize::try_from(d).unwrap_or(usize::MAX),
                    limit: usize::try_from(limit).unwrap_or(usize::MAX),
                });
            }
        }
        Ok(self.mul_ref(other))
    }
    /// `self^e`, or [`AlgebraError::LimitExceeded`] when `e` times [`Ring::limit_degree`]
    /// passes [`Ring::DEGREE_LIMIT`]: the fallible form of [`Ring::pow`].
    fn try_pow(&self, e: u64) -> Result<Self, AlgebraError> {
        if let Some(limit) = Self::DEGREE_LIMIT {
            let d = self.limit_degree().saturating_mul(e);
            if d > limit {
                return Err(AlgebraError::LimitExceeded {
                    what: "total degree of a power",
                    value: usize::try_from(d).unwrap_or(usize::MAX),
                    limit: usize::try_from(limit).unwrap_or(usize::MAX),
                });
            }
        }
        Ok(self.pow(e))
    }
    /// `self^e` by repeated squaring.
    fn pow(&self, mut e: u64) -> Self {
        let mut base = self.clone();
        let mut acc = Self::one();
        while e > 0 {
            if e & 1 == 1 {
                acc = acc.mul_ref(&base);
            }
            e >>= 1;
            if e > 0 {
                base = base.mul_ref(&base);
            }
        }
        acc
    }
}

impl Ring for Integer {
    fn zero() -> Self {
        Integer::from(0)
    }
    fn one() -> Self {
        Integer::from(1)
    }
    fn is_zero(&self) -> bool {
        *self == 0
    }
    fn add_ref(&self, other: &Self) -> Self {
        self + other
    }
    fn sub_ref(&self, other: &Self) -> Self {
        self - other
    }
    fn mul_ref(&self, other: &Self) -> Self {
        self * other
    }
    fn neg_ref(&self) -> Self {
        -self
    }
    fn from_i64(n: i64) -> Self {
        Integer::from(n)
    }
    fn add_assign_ref(&mut self, other: &Self) {
        *self += other;
    }
    fn sub_assign_ref(&mut self, other: &Self) {
        *self -= other;
    }
    fn div_exact(&self, d: &Self) -> Result<Self, AlgebraError> {
        if *d == 0 {
            return Err(AlgebraError::DivisionByZero {
                context: "exact integer division",
            });
        }
        Ok(DivExact::div_exact(self, d))
    }
    fn checked_div_exact(&self, d: &Self) -> Option<Self> {
        if *d != 0 && self.divisible_by(d) {
            Some(DivExact::div_exact(self, d))
        } else {
            None
        }
    }
}

impl Ring for Rational {
    fn zero() -> Self {
        Rational::from(0u32)
    }
    fn one() -> Self {
        Rational::from(1u32)
    }
    fn is_zero(&self) -> bool {
        *self == 0u32
    }
    fn add_ref(&self, other: &Self) -> Self {
        self + other
    }
    fn sub_ref(&self, other: &Self) -> Self {
        self - other
    }
    fn mul_ref(&self, other: &Self) -> Self {
        self * other
    }
    fn neg_ref(&self) -> Self {
        -self
    }
    fn from_i64(n: i64) -> Self {
        Rational::from(n)
    }
    fn add_assign_ref(&mut self, other: &Self) {
        *self += other;
    }
    fn sub_assign_ref(&mut self, other: &Self) {
        *self -= other;
    }
    fn div_exact(&self, d: &Self) -> Result<Self, AlgebraError> {
        if *d == 0u32 {
            return Err(AlgebraError::DivisionByZero {
                context: "rational division",
            });
        }
        Ok(self / d)
    }
    fn checked_div_exact(&self, d: &Self) -> Option<Self> {
        if *d == 0u32 {
            None
        } else {
            Some(self / d)
        }
    }
}

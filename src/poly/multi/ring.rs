//! [`MPoly`] as a [`Ring`] for the generic fraction-free algorithms, and the operator impls.

use super::{field, MPoly, MAX_EXPONENT};
use crate::error::AlgebraError;
use crate::poly::ring::Ring;

/// `Q[vars]` as a [`Ring`], for the generic fraction-free algorithms (Bareiss elimination,
/// subresultants).
///
/// # Panics
///
/// `mul_ref` (and hence `pow`) panics if a total degree of the product would exceed
/// [`MAX_EXPONENT`] = 65535; their fallible forms [`Ring::try_mul`] / [`Ring::try_pow`] (or
/// [`MPoly::checked_mul`] / [`MPoly::pow`]) return a typed error instead, and the generic
/// algorithms (Bareiss, the subresultant chain) multiply through them; the resultant
/// algorithms also check [`Ring::DEGREE_LIMIT`] against their inputs first. `div_exact` returns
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

//! Conversions between the crate's exact numbers (malachite's [`Natural`], [`Integer`],
//! [`Rational`], re-exported by [`crate::exact`]) and num's `BigUint`, `BigInt`,
//! `BigRational` (cargo feature `num`).
//!
//! Both directions go through the binary magnitude, as 32-bit words least significant first
//! (`to_power_of_2_digits_asc(32)` on the malachite side, `to_u32_digits` / `BigUint::new` on
//! num's), and the sign: exact, linear in the size, no decimal strings.
//!
//! Why traits and not `From`: Rust's orphan rule forbids `impl From<malachite::Integer> for
//! num_bigint::BigInt` in a crate that owns neither type, and the crate's `Integer` *is*
//! malachite's (a re-export, not a wrapper). [`ToNum`] and [`FromNum`] are the `From`/`Into`
//! of this pair: `x.to_num()` and `Integer::from_num(&b)`.
//!
//! ```
//! use resultant_toolkit::exact::num_interop::{FromNum, ToNum};
//! use resultant_toolkit::exact::{Integer, Rational};
//! use num_bigint::BigInt;
//! use num_rational::BigRational;
//! let q: Rational = "-123456789012345678901234567890/7".parse().unwrap();
//! let r: BigRational = q.to_num();
//! assert_eq!(r, BigRational::new(BigInt::from(-123456789012345678901234567890i128), BigInt::from(7)));
//! assert_eq!(Rational::from_num(&r), q);
//! let z = Integer::from(-5);
//! assert_eq!(Integer::from_num(&z.to_num()), z);
//! ```

use malachite::base::num::conversion::traits::PowerOf2Digits;
use malachite::{Integer, Natural, Rational};
use num_bigint::{BigInt, BigUint, Sign};
use num_rational::BigRational;

/// Conversion of an exact number to its num counterpart (exact).
pub trait ToNum {
    /// The num type: `BigUint`, `BigInt` or `BigRational`.
    type Num;
    /// The same number as a num value.
    fn to_num(&self) -> Self::Num;
}

/// Conversion from a num value to an exact number (exact).
pub trait FromNum<T>: Sized {
    /// The same number.
    ///
    /// # Panics
    /// For a `BigRational` with denominator zero (only `Ratio::new_raw` builds one).
    fn from_num(x: &T) -> Self;
}

impl ToNum for Natural {
    type Num = BigUint;
    fn to_num(&self) -> BigUint {
        BigUint::new(PowerOf2Digits::<u32>::to_power_of_2_digits_asc(self, 32))
    }
}

impl FromNum<BigUint> for Natural {
    fn from_num(x: &BigUint) -> Natural {
        Natural::from_power_of_2_digits_asc(32, x.to_u32_digits().into_iter())
            .expect("32-bit words are valid digits")
    }
}

impl ToNum for Integer {
    type Num = BigInt;
    fn to_num(&self) -> BigInt {
        let sign = if *self < 0u32 {
            Sign::Minus
        } else {
            Sign::Plus
        };
        BigInt::from_biguint(sign, self.unsigned_abs_ref().to_num())
    }
}

impl FromNum<BigInt> for Integer {
    fn from_num(x: &BigInt) -> Integer {
        let (sign, words) = x.to_u32_digits();
        let abs = Natural::from_power_of_2_digits_asc(32, words.into_iter())
            .expect("32-bit words are valid digits");
        Integer::from_sign_and_abs(sign != Sign::Minus, abs)
    }
}

impl ToNum for Rational {
    type Num = BigRational;
    fn to_num(&self) -> BigRational {
        let (n, d) = self.to_numerator_and_denominator();
        let sign = if *self < 0u32 {
            Sign::Minus
        } else {
            Sign::Plus
        };
        // already in lowest terms with a positive denominator: no gcd needed
        BigRational::new_raw(
            BigInt::from_biguint(sign, n.to_num()),
            BigInt::from_biguint(Sign::Plus, d.to_num()),
        )
    }
}

impl FromNum<BigRational> for Rational {
    fn from_num(x: &BigRational) -> Rational {
        Rational::from_integers(Integer::from_num(x.numer()), Integer::from_num(x.denom()))
    }
}

/// Converts a malachite integer to a `num_bigint::BigInt` (exact).
#[deprecated(note = "use `ToNum::to_num`")]
pub fn integer_to_bigint(x: &Integer) -> BigInt {
    x.to_num()
}

/// Converts a `num_bigint::BigInt` to a malachite integer (exact).
#[deprecated(note = "use `FromNum::from_num`")]
pub fn bigint_to_integer(x: &BigInt) -> Integer {
    Integer::from_num(x)
}

/// Converts a malachite rational to a `num_rational::BigRational` (exact).
#[deprecated(note = "use `ToNum::to_num`")]
pub fn rational_to_bigrational(q: &Rational) -> BigRational {
    q.to_num()
}

/// Converts a `num_rational::BigRational` to a malachite rational (exact).
#[deprecated(note = "use `FromNum::from_num`")]
pub fn bigrational_to_rational(q: &BigRational) -> Rational {
    Rational::from_num(q)
}

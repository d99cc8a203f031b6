//! Conversions to and from `num-bigint` / `num-rational` (cargo feature `num`).
//!
//! The conversions go through the decimal string form, which both libraries parse exactly; they
//! are meant for the edges of a user's program, not for inner loops.

use malachite::{Integer, Rational};
use num_bigint::BigInt;
use num_rational::BigRational;
use std::str::FromStr;

/// Converts a malachite integer to a `num_bigint::BigInt` (exact).
pub fn integer_to_bigint(x: &Integer) -> BigInt {
    BigInt::from_str(&x.to_string()).expect("decimal integer")
}

/// Converts a `num_bigint::BigInt` to a malachite integer (exact).
pub fn bigint_to_integer(x: &BigInt) -> Integer {
    Integer::from_str(&x.to_string()).expect("decimal integer")
}

/// Converts a malachite rational to a `num_rational::BigRational` (exact).
pub fn rational_to_bigrational(q: &Rational) -> BigRational {
    let (n, d) = q.to_numerator_and_denominator();
    let n = BigInt::from_str(&n.to_string()).expect("decimal");
    let n = if *q < 0u32 { -n } else { n };
    BigRational::new(n, BigInt::from_str(&d.to_string()).expect("decimal"))
}

/// Converts a `num_rational::BigRational` to a malachite rational (exact).
pub fn bigrational_to_rational(q: &BigRational) -> Rational {
    Rational::from_integers(bigint_to_integer(q.numer()), bigint_to_integer(q.denom()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip() {
        let q = Rational::from_str("-123456789012345678901234567890/7").unwrap();
        assert_eq!(bigrational_to_rational(&rational_to_bigrational(&q)), q);
        let z = Integer::from_str("-98765432109876543210").unwrap();
        assert_eq!(bigint_to_integer(&integer_to_bigint(&z)), z);
    }
}

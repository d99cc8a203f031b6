//! Conversions between `f64` and exact rationals, with stated rounding.

use malachite::base::num::conversion::traits::RoundingFrom;
use malachite::base::rounding_modes::RoundingMode;
use malachite::Rational;

/// The exact binary value of a finite `f64` as a rational; `None` for NaN and infinities.
///
/// Every finite double is a dyadic rational m 2^e, so this conversion is exact.
///
/// ```
/// use resultant_toolkit::exact::f64_exact;
/// assert_eq!(f64_exact(0.5).unwrap().to_string(), "1/2");
/// assert_eq!(f64_exact(0.1).unwrap().to_string(), "3602879701896397/36028797018963968");
/// assert!(f64_exact(f64::NAN).is_none());
/// ```
pub fn f64_exact(x: f64) -> Option<Rational> {
    Rational::try_from(x).ok()
}

/// The `f64` nearest to `q` (ties to even); overflows give +-infinity.
///
/// This is correctly rounded: `|result - q|` is at most half an ulp of the result.
pub fn rational_to_f64_nearest(q: &Rational) -> f64 {
    f64::rounding_from(q, RoundingMode::Nearest).0
}

/// The largest `f64` that is `<= q` (may be `-inf`).
pub fn rational_to_f64_floor(q: &Rational) -> f64 {
    f64::rounding_from(q, RoundingMode::Floor).0
}

/// The smallest `f64` that is `>= q` (may be `+inf`).
pub fn rational_to_f64_ceil(q: &Rational) -> f64 {
    f64::rounding_from(q, RoundingMode::Ceiling).0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floor_and_ceil_bracket_a_third() {
        let q = Rational::from_signeds(1i64, 3i64);
        let lo = rational_to_f64_floor(&q);
        let hi = rational_to_f64_ceil(&q);
        assert!(f64_exact(lo).unwrap() < q && q < f64_exact(hi).unwrap());
        assert_eq!(lo.next_up(), hi);
        let n = rational_to_f64_nearest(&q);
        assert!(n == lo || n == hi);
    }
}

//! Conversions between `f64` and exact rationals, with stated rounding.

use malachite::base::num::arithmetic::traits::IsPowerOf2;
use malachite::base::num::conversion::traits::RoundingFrom;
use malachite::base::num::logic::traits::SignificantBits;
use malachite::base::rounding_modes::RoundingMode;
use malachite::Rational;
use std::cmp::Ordering;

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

/// The value of `q` as an `f64` when `q` is exactly a normal double or zero: numerator of at
/// most 53 bits over a power of two, `2^-1022 <= |q|`. `None` otherwise (the caller rounds).
///
/// This is the fast path for the exact binary values of doubles (the common input): a few
/// word operations instead of a general rational rounding.
///
/// ```
/// use resultant_toolkit::exact::{dyadic_to_f64, f64_exact, ratio};
/// assert_eq!(dyadic_to_f64(&f64_exact(0.1).unwrap()), Some(0.1));
/// assert_eq!(dyadic_to_f64(&ratio(-3, 8)), Some(-0.375));
/// assert_eq!(dyadic_to_f64(&ratio(1, 3)), None);
/// ```
pub fn dyadic_to_f64(q: &Rational) -> Option<f64> {
    let (n, d) = (q.numerator_ref(), q.denominator_ref());
    if !d.is_power_of_2() {
        return None;
    }
    if n.significant_bits() > 53 {
        // an integer m 2^t with a short odd part (d = 1 here, as gcd(n, d) = 1)
        let t = n.trailing_zeros()?;
        if n.significant_bits() - t > 53 || n.significant_bits() > 1024 {
            return None;
        }
        let m = u64::try_from(&(n >> t)).ok()? as f64;
        let x = m * 2f64.powi(t as i32); // exact: a power of two times a 53-bit integer, finite
        return x.is_finite().then_some(if *q < 0u32 { -x } else { x });
    }
    let m = u64::try_from(n).ok()? as f64; // exact: at most 53 bits
    let e = d.significant_bits() - 1; // d = 2^e
    if m == 0.0 {
        return Some(0.0);
    }
    if e > 2044 {
        return None;
    }
    // 2^-e = 2^-h 2^-(e-h), both normal doubles; m 2^-h is exact (m < 2^53, h <= 1022), and
    // so is the second product unless it underflows
    let h = e / 2;
    let pow = |k: u64| f64::from_bits((1023 - k) << 52);
    let x = m * pow(h) * pow(e - h);
    if x < f64::MIN_POSITIVE {
        return None;
    }
    Some(if *q < 0u32 { -x } else { x })
}

/// `(floor(q), ceil(q))` as doubles: the tightest `f64` bracket of `q` (equal when `q` is a
/// double), with one general rounding at most.
pub fn rational_to_f64_bracket(q: &Rational) -> (f64, f64) {
    if let Some(x) = dyadic_to_f64(q) {
        return (x, x);
    }
    match f64::rounding_from(q, RoundingMode::Floor) {
        (lo, Ordering::Equal) => (lo, lo),
        (lo, _) => (lo, lo.next_up()),
    }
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
        assert_eq!(rational_to_f64_bracket(&q), (lo, hi));
        let n = rational_to_f64_nearest(&q);
        assert!(n == lo || n == hi);
    }

    #[test]
    fn dyadic_fast_path_agrees_with_the_general_rounding() {
        let mut x = 0.7391f64;
        for k in 0..4000 {
            // a spread of magnitudes, signs, and integers
            let v = if k % 7 == 0 {
                (k as f64) - 2000.0
            } else {
                x * 2f64.powi((k % 2090) - 1070)
            };
            x = (x * 3.7 + 0.123).fract();
            let q = f64_exact(v).unwrap();
            let fast = dyadic_to_f64(&q);
            if v.abs() >= f64::MIN_POSITIVE || v == 0.0 {
                assert_eq!(fast, Some(v), "{v:e}");
            } else {
                assert_eq!(fast, None, "subnormal {v:e}");
            }
            assert_eq!(rational_to_f64_bracket(&q), (v, v));
        }
        // not dyadic, too many bits, or beyond the normal range: the general rounding answers
        let big = f64_exact(1.0).unwrap() + f64_exact(2f64.powi(-60)).unwrap();
        assert_eq!(dyadic_to_f64(&big), None);
        let (lo, hi) = rational_to_f64_bracket(&big);
        assert_eq!((lo, hi), (1.0, 1.0f64.next_up()));
        let tiny = f64_exact(2f64.powi(-1000)).unwrap() * f64_exact(2f64.powi(-1000)).unwrap();
        assert_eq!(dyadic_to_f64(&tiny), None);
        assert_eq!(rational_to_f64_bracket(&tiny), (0.0, 5e-324));
    }
}

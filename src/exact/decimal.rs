//! Correctly rounded decimal output of exact rationals, and certified rounding of enclosures.

use malachite::base::num::arithmetic::traits::{Pow, RoundToMultiple};
use malachite::base::num::logic::traits::SignificantBits;
use malachite::base::rounding_modes::RoundingMode;
use malachite::{Integer, Natural, Rational};

/// `(digits, e)` with `|q|` rounded to `n` significant digits = `0.d1 d2 ... dn * 10^(e+1)`,
/// i.e. `d1.d2...dn * 10^e`; `None` for zero.
fn round_significant(q: &Rational, n: usize) -> Option<(String, i64)> {
    if *q == 0u32 {
        return None;
    }
    let a = if *q < 0u32 { -q.clone() } else { q.clone() };
    let ten = Rational::from(10u32);
    // estimate e = floor(log10 a) from bit lengths, then correct
    let (num, den) = a.to_numerator_and_denominator();
    let bits = num.significant_bits() as i64 - den.significant_bits() as i64;
    let mut e = ((bits as f64) * std::f64::consts::LOG10_2).floor() as i64;
    let pow10 = |k: i64| -> Rational {
        if k >= 0 {
            (&ten).pow(k as u64)
        } else {
            Rational::from(1u32) / (&ten).pow((-k) as u64)
        }
    };
    while pow10(e) > a {
        e -= 1;
    }
    while pow10(e + 1) <= a {
        e += 1;
    }
    loop {
        let scaled = &a * pow10(n as i64 - 1 - e);
        let (m, _) = Integer::rounding_from_rational(&scaled);
        let m = Natural::try_from(m).expect("nonnegative");
        if m == (&Natural::from(10u32)).pow(n as u64) {
            e += 1;
            continue;
        }
        return Some((m.to_string(), e));
    }
}

trait RoundingFromRational {
    fn rounding_from_rational(q: &Rational) -> (Integer, ());
}
impl RoundingFromRational for Integer {
    /// Nearest integer, ties to even.
    fn rounding_from_rational(q: &Rational) -> (Integer, ()) {
        let r = q
            .clone()
            .round_to_multiple(Rational::from(1u32), RoundingMode::Nearest)
            .0;
        (Integer::try_from(&r).expect("integral"), ())
    }
}

/// `q` rounded to `digits >= 1` significant decimal digits (round half to even), exactly.
///
/// Fixed notation when the decimal exponent `e` satisfies `-5 <= e < digits`, otherwise
/// scientific (`1.2345e-31`). Trailing zeros are kept: the string shows `digits` digits.
///
/// ```
/// use resultant_toolkit::exact::{format_significant, ratio};
/// assert_eq!(format_significant(&ratio(1, 3), 5), "0.33333");
/// assert_eq!(format_significant(&ratio(-2, 3), 3), "-0.667");
/// assert_eq!(format_significant(&ratio(1234567, 1), 3), "1.23e6");
/// assert_eq!(format_significant(&ratio(1, 7_000_000), 2), "1.4e-7");
/// assert_eq!(format_significant(&ratio(0, 1), 4), "0");
/// ```
pub fn format_significant(q: &Rational, digits: usize) -> String {
    let digits = digits.max(1);
    let Some((m, e)) = round_significant(q, digits) else {
        return "0".to_string();
    };
    layout(*q < 0u32, &m, e, digits)
}

/// The string of `format_significant` for the rounded magnitude `0.m * 10^(e+1)` (`m` the
/// `digits` significant digits, `d1.d2... * 10^e`) and its sign: fixed notation for
/// `-5 <= e < digits`, else scientific.
pub(crate) fn layout(negative: bool, m: &str, e: i64, digits: usize) -> String {
    // built by pushes into one allocation (no formatting machinery: this runs for every
    // printed number of the batch modes)
    let mut out = String::with_capacity(m.len() + 8 + if e < 0 { (-e) as usize } else { 0 });
    if negative {
        out.push('-');
    }
    if e >= -5 && e < digits as i64 {
        if e >= 0 {
            let (int, frac) = m.split_at(e as usize + 1);
            out.push_str(int);
            if !frac.is_empty() {
                out.push('.');
                out.push_str(frac);
            }
        } else {
            out.push_str("0.");
            for _ in 0..(-e - 1) {
                out.push('0');
            }
            out.push_str(m);
        }
    } else {
        let (d1, rest) = m.split_at(1);
        out.push_str(d1);
        if !rest.is_empty() {
            out.push('.');
            out.push_str(rest);
        }
        // the exponent as `Display` writes an `i64` (the residuals take this path)
        out.push('e');
        super::push_integer(&mut out, e < 0, e.unsigned_abs());
    }
    out
}

/// The common rounding of every number in `[lo, hi]` to `digits` significant digits, if both
/// ends round to the same string (then, rounding being monotone, so does every point between:
/// the string is certified for any value in the enclosure). `None` if undecided.
pub fn certified_significant(lo: &Rational, hi: &Rational, digits: usize) -> Option<String> {
    let a = format_significant(lo, digits);
    let b = format_significant(hi, digits);
    (a == b).then_some(a)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::{parse_number, ratio};

    #[test]
    fn rounding_cases() {
        assert_eq!(format_significant(&ratio(5, 2), 1), "2");
        assert_eq!(format_significant(&ratio(7, 2), 1), "4");
        assert_eq!(format_significant(&ratio(999, 1), 2), "1.0e3");
        assert_eq!(format_significant(&ratio(9995, 10000), 3), "1.00");
        assert_eq!(format_significant(&ratio(1, 1), 3), "1.00");
        assert_eq!(format_significant(&ratio(-1, 100_000), 2), "-0.000010");
        assert_eq!(format_significant(&ratio(1, 1_000_000), 2), "1.0e-6");
        // exponents of several digits, both signs (written without `Display`)
        for (text, d, want) in [
            ("-2.5e-300", 2, "-2.5e-300"),
            ("7e123", 1, "7e123"),
            ("1.25e-10", 3, "1.25e-10"),
            ("-9.96e45", 2, "-1.0e46"),
        ] {
            assert_eq!(format_significant(&parse_number(text).unwrap(), d), want);
        }
        assert_eq!(
            format_significant(&parse_number("123.456").unwrap(), 6),
            "123.456"
        );
        assert_eq!(
            format_significant(&parse_number("1e-300").unwrap(), 3),
            "1.00e-300"
        );
    }

    #[test]
    fn certified_rounding_needs_agreement() {
        assert_eq!(
            certified_significant(&ratio(3332, 10000), &ratio(3334, 10000), 3),
            Some("0.333".into())
        );
        assert_eq!(
            certified_significant(&ratio(3334, 10000), &ratio(3336, 10000), 3),
            None
        );
    }
}

//! Parsing of user-supplied numbers into exact rationals.
//!
//! Accepted forms (surrounding whitespace is ignored):
//!
//! | form | example | value |
//! |---|---|---|
//! | integer | `-12` | -12 |
//! | fraction | `3/7`, `-10/4` | 3/7, -5/2 (reduced) |
//! | decimal | `0.6`, `.5`, `2.` | 3/5, 1/2, 2 -- exactly, not via binary floating point |
//! | scientific | `1e-9`, `-2.5E3` | 1/10^9, -2500 |
//!
//! Rejected, each with its own [`NumberError`]: the empty string, `NaN`, `inf`, a zero
//! denominator, stray characters (the error gives the 1-based column), inputs longer than
//! [`MAX_NUMBER_CHARS`] characters and exponents beyond [`MAX_DECIMAL_EXPONENT`] (both guard
//! against inputs that would exhaust memory).

use malachite::base::num::arithmetic::traits::Pow;
use malachite::{Natural, Rational};
use std::str::FromStr;
use thiserror::Error;

/// Longest accepted number, in characters (about 10^5 decimal digits).
pub const MAX_NUMBER_CHARS: usize = 100_000;
/// Largest accepted decimal exponent in absolute value (`1e100000` is a 332,000-bit integer).
pub const MAX_DECIMAL_EXPONENT: u64 = 100_000;

/// Why a string is not a number.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum NumberError {
    /// The input is empty or only whitespace.
    #[error("empty number: expected an integer, a fraction like 3/7 or a decimal like 0.6")]
    Empty,
    /// `NaN`, `inf` and their spellings: only finite numbers are accepted.
    #[error("\"{input}\" is not a finite number: NaN and infinities are not accepted")]
    NotFinite {
        /// The input as given (shortened if long).
        input: String,
    },
    /// A fraction with denominator zero.
    #[error("\"{input}\" has a zero denominator")]
    ZeroDenominator {
        /// The input as given (shortened if long).
        input: String,
    },
    /// A character that does not belong to any accepted form.
    #[error("\"{input}\" is not a number: {reason} at column {column}")]
    Invalid {
        /// The input as given (shortened if long).
        input: String,
        /// 1-based column of the offending character (counted in characters).
        column: usize,
        /// What was expected there.
        reason: &'static str,
    },
    /// The input is longer than [`MAX_NUMBER_CHARS`].
    #[error("number too long: {len} characters, the limit is {limit}")]
    TooLong {
        /// Its length in characters.
        len: usize,
        /// The limit.
        limit: usize,
    },
    /// The decimal exponent exceeds [`MAX_DECIMAL_EXPONENT`] in absolute value.
    #[error("exponent too large in \"{input}\": the limit is +-{limit}")]
    ExponentTooLarge {
        /// The input as given (shortened if long).
        input: String,
        /// The limit.
        limit: u64,
    },
}

fn shorten(s: &str) -> String {
    const KEEP: usize = 40;
    if s.chars().count() <= KEEP {
        s.to_string()
    } else {
        let head: String = s.chars().take(KEEP).collect();
        format!("{head}...")
    }
}

/// Parses a user number exactly. See the [`exact`](crate::exact) module documentation for the accepted forms.
///
/// Guarantee: the result is the exact value of the decimal or fractional notation; no binary
/// floating-point rounding ever happens.
///
/// ```
/// use resultant_toolkit::exact::parse_number;
/// assert_eq!(parse_number("0.6").unwrap().to_string(), "3/5");
/// assert_eq!(parse_number("-2.5e3").unwrap().to_string(), "-2500");
/// assert_eq!(parse_number(" 3/7 ").unwrap().to_string(), "3/7");
/// assert!(parse_number("8/0").is_err());
/// assert!(parse_number("six/7").is_err());
/// ```
pub fn parse_number(input: &str) -> Result<Rational, NumberError> {
    let len = input.chars().count();
    if len > MAX_NUMBER_CHARS {
        return Err(NumberError::TooLong {
            len,
            limit: MAX_NUMBER_CHARS,
        });
    }
    let lead = input.chars().take_while(|c| c.is_whitespace()).count();
    let s = input.trim();
    if s.is_empty() {
        return Err(NumberError::Empty);
    }
    let lower = s.to_ascii_lowercase();
    let unsigned = lower.trim_start_matches(['+', '-']);
    if matches!(unsigned, "nan" | "inf" | "infinity") {
        return Err(NumberError::NotFinite { input: shorten(s) });
    }
    let chars: Vec<char> = s.chars().collect();
    let invalid = |pos: usize, reason: &'static str| NumberError::Invalid {
        input: shorten(s),
        column: lead + pos + 1,
        reason,
    };
    let mut pos = 0;
    let negative = match chars.first() {
        Some('-') => {
            pos = 1;
            true
        }
        Some('+') => {
            pos = 1;
            false
        }
        _ => false,
    };
    let digits_from = |pos: &mut usize| -> String {
        let start = *pos;
        while *pos < chars.len() && chars[*pos].is_ascii_digit() {
            *pos += 1;
        }
        chars[start..*pos].iter().collect()
    };
    let int_part = digits_from(&mut pos);
    let value = if pos < chars.len() && chars[pos] == '/' {
        if int_part.is_empty() {
            return Err(invalid(pos, "expected digits before '/'"));
        }
        pos += 1;
        let den = digits_from(&mut pos);
        if den.is_empty() {
            return Err(invalid(pos, "expected digits after '/'"));
        }
        if pos < chars.len() {
            return Err(invalid(pos, "unexpected character after the denominator"));
        }
        let n = Natural::from_str(&int_part).expect("digits");
        let d = Natural::from_str(&den).expect("digits");
        if d == 0u32 {
            return Err(NumberError::ZeroDenominator { input: shorten(s) });
        }
        Rational::from_naturals(n, d)
    } else {
        let mut frac_part = String::new();
        if pos < chars.len() && chars[pos] == '.' {
            pos += 1;
            frac_part = digits_from(&mut pos);
        }
        if int_part.is_empty() && frac_part.is_empty() {
            return Err(invalid(pos, "expected a digit"));
        }
        let mut exponent: i64 = 0;
        if pos < chars.len() && (chars[pos] == 'e' || chars[pos] == 'E') {
            pos += 1;
            let exp_negative = match chars.get(pos) {
                Some('-') => {
                    pos += 1;
                    true
                }
                Some('+') => {
                    pos += 1;
                    false
                }
                _ => false,
            };
            let exp_digits = digits_from(&mut pos);
            if exp_digits.is_empty() {
                return Err(invalid(pos, "expected digits in the exponent"));
            }
            let e: u64 = match exp_digits.trim_start_matches('0') {
                "" => 0,
                t if t.len() > 7 => u64::MAX,
                t => t.parse().expect("digits"),
            };
            if e > MAX_DECIMAL_EXPONENT {
                return Err(NumberError::ExponentTooLarge {
                    input: shorten(s),
                    limit: MAX_DECIMAL_EXPONENT,
                });
            }
            exponent = if exp_negative { -(e as i64) } else { e as i64 };
        }
        if pos < chars.len() {
            return Err(invalid(pos, "unexpected character"));
        }
        let mantissa_digits = format!("{int_part}{frac_part}");
        let mantissa = Natural::from_str(if mantissa_digits.is_empty() {
            "0"
        } else {
            &mantissa_digits
        })
        .expect("digits");
        let scale = exponent - frac_part.len() as i64;
        let ten = Natural::from(10u32);
        if scale >= 0 {
            Rational::from(mantissa * (&ten).pow(scale as u64))
        } else {
            Rational::from_naturals(mantissa, ten.pow((-scale) as u64))
        }
    };
    Ok(if negative { -value } else { value })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ok(s: &str) -> String {
        parse_number(s).unwrap().to_string()
    }

    #[test]
    fn accepted_forms() {
        assert_eq!(ok("0"), "0");
        assert_eq!(ok("-0"), "0");
        assert_eq!(ok("+17"), "17");
        assert_eq!(ok("10/4"), "5/2");
        assert_eq!(ok("-10/4"), "-5/2");
        assert_eq!(ok("0.6"), "3/5");
        assert_eq!(ok(".5"), "1/2");
        assert_eq!(ok("2."), "2");
        assert_eq!(ok("1e-9"), "1/1000000000");
        assert_eq!(ok("-2.5e3"), "-2500");
        assert_eq!(ok("1.25E+2"), "125");
        assert_eq!(ok("007"), "7");
        assert_eq!(ok("1e0000000000000000000"), "1");
    }

    #[test]
    fn rejected_forms_name_the_reason() {
        assert_eq!(parse_number(""), Err(NumberError::Empty));
        assert_eq!(parse_number("   "), Err(NumberError::Empty));
        assert!(matches!(
            parse_number("NaN"),
            Err(NumberError::NotFinite { .. })
        ));
        assert!(matches!(
            parse_number("-inf"),
            Err(NumberError::NotFinite { .. })
        ));
        assert!(matches!(
            parse_number("8/0"),
            Err(NumberError::ZeroDenominator { .. })
        ));
        assert!(matches!(
            parse_number("six/7"),
            Err(NumberError::Invalid { column: 1, .. })
        ));
        assert!(matches!(
            parse_number("3/x"),
            Err(NumberError::Invalid { column: 3, .. })
        ));
        assert!(matches!(
            parse_number("1.2.3"),
            Err(NumberError::Invalid { column: 4, .. })
        ));
        assert!(matches!(
            parse_number("1e"),
            Err(NumberError::Invalid { .. })
        ));
        assert!(matches!(
            parse_number("."),
            Err(NumberError::Invalid { .. })
        ));
        assert!(matches!(
            parse_number("-"),
            Err(NumberError::Invalid { .. })
        ));
        assert!(matches!(
            parse_number("3/-7"),
            Err(NumberError::Invalid { .. })
        ));
        assert!(matches!(
            parse_number("1/2/3"),
            Err(NumberError::Invalid { .. })
        ));
        assert!(matches!(
            parse_number("1e999999999"),
            Err(NumberError::ExponentTooLarge { .. })
        ));
        let long = "1".repeat(MAX_NUMBER_CHARS + 1);
        assert!(matches!(
            parse_number(&long),
            Err(NumberError::TooLong { .. })
        ));
    }

    #[test]
    fn column_counts_leading_whitespace() {
        assert!(matches!(
            parse_number("  1x"),
            Err(NumberError::Invalid { column: 4, .. })
        ));
    }
}

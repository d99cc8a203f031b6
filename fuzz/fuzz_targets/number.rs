//! Fuzz target: `exact::parse_number` on arbitrary UTF-8.
//!
//! Invariants (each can fail):
//! - acceptance and value agree with an independent reference parser written from the
//!   documented grammar (split-based, not the library's character scanner);
//! - an accepted number printed (`p/q`) and parsed back is the same rational;
//! - for a decimal (no `/`), Rust's own correctly rounded `f64` parser accepts it too, and gives
//!   the same double as `rational_to_f64_nearest` of the exact value (also cross-checks the
//!   rational -> f64 rounding, subnormals and overflow included);
//! - a sign and surrounding whitespace act as documented (`-s` is the negation of `s`);
//! - a rejection has a non-empty message, and its kind matches the input (too long iff over
//!   `MAX_NUMBER_CHARS`, empty iff only whitespace, an `Invalid` column inside the input).
#![no_main]

use libfuzzer_sys::fuzz_target;
use resultant_toolkit::exact::{
    parse_number, rational_to_f64_nearest, Integer, Natural, NumberError, Rational,
    MAX_DECIMAL_EXPONENT, MAX_NUMBER_CHARS,
};
use std::str::FromStr;

fn all_digits(s: &str) -> bool {
    s.bytes().all(|b| b.is_ascii_digit())
}

fn natural(s: &str) -> Natural {
    // digit by digit, not through Natural::from_str (the library's path)
    let ten = Natural::from(10u32);
    s.bytes().fold(Natural::from(0u32), |acc, d| {
        acc * &ten + Natural::from(u32::from(d - b'0'))
    })
}

fn pow10(e: u64) -> Natural {
    // binary powering, written out here
    let mut result = Natural::from(1u32);
    let mut base = Natural::from(10u32);
    let mut k = e;
    while k > 0 {
        if k & 1 == 1 {
            result *= &base;
        }
        base = &base * &base;
        k >>= 1;
    }
    result
}

/// The documented grammar, by splitting: `[+-]? ( D+ '/' D+ | (D+ ('.' D*)? | '.' D+) ([eE] [+-]? D+)? )`.
fn reference(input: &str) -> Option<Rational> {
    if input.chars().count() > MAX_NUMBER_CHARS {
        return None;
    }
    let t = input.trim();
    let (negative, body) = match t.as_bytes().first() {
        Some(b'-') => (true, &t[1..]),
        Some(b'+') => (false, &t[1..]),
        _ => (false, t),
    };
    let value = if let Some((n, d)) = body.split_once('/') {
        if n.is_empty() || d.is_empty() || !all_digits(n) || !all_digits(d) {
            return None;
        }
        let d = natural(d);
        if d == 0u32 {
            return None;
        }
        Rational::from_naturals(natural(n), d)
    } else {
        let (mantissa, exponent) = match body.find(['e', 'E']) {
            Some(i) => (&body[..i], Some(&body[i + 1..])),
            None => (body, None),
        };
        let (ip, fp) = mantissa.split_once('.').unwrap_or((mantissa, ""));
        if (ip.is_empty() && fp.is_empty()) || !all_digits(ip) || !all_digits(fp) {
            return None;
        }
        let e: i64 = match exponent {
            None => 0,
            Some(x) => {
                let (eneg, digits) = match x.as_bytes().first() {
                    Some(b'-') => (true, &x[1..]),
                    Some(b'+') => (false, &x[1..]),
                    _ => (false, x),
                };
                if digits.is_empty() || !all_digits(digits) {
                    return None;
                }
                let significant = digits.trim_start_matches('0');
                if significant.len() > 18 {
                    return None;
                }
                let m: u64 = if significant.is_empty() {
                    0
                } else {
                    significant.parse().ok()?
                };
                if m > MAX_DECIMAL_EXPONENT {
                    return None;
                }
                if eneg {
                    -(m as i64)
                } else {
                    m as i64
                }
            }
        };
        let m = Rational::from(natural(&format!("{ip}{fp}")));
        let scale = e - fp.len() as i64;
        if scale >= 0 {
            m * Rational::from(pow10(scale as u64))
        } else {
            m / Rational::from(pow10(scale.unsigned_abs()))
        }
    };
    Some(if negative { -value } else { value })
}

fn short(s: &str) -> String {
    s.chars().take(80).collect()
}

fn check(s: &str) {
    let got = parse_number(s);
    let len = s.chars().count();
    // the reference builds big powers digit by digit: only for inputs of moderate size
    if len <= 2_000 {
        let want = reference(s);
        assert_eq!(
            got.as_ref().ok(),
            want.as_ref(),
            "reference disagrees on {:?}",
            short(s)
        );
    }
    match &got {
        Ok(q) => {
            let printed = q.to_string();
            if printed.len() <= MAX_NUMBER_CHARS {
                assert_eq!(
                    parse_number(&printed).as_ref(),
                    Ok(q),
                    "round trip of {}",
                    short(&printed)
                );
            } else {
                // `1e100000` is accepted, but its 100,001 printed digits exceed the length limit
                assert!(matches!(
                    parse_number(&printed),
                    Err(NumberError::TooLong { .. })
                ));
            }
            let t = s.trim();
            if !t.contains('/') {
                // Rust's parser accepts every decimal we accept (and rounds correctly)
                let x: f64 = t
                    .parse()
                    .unwrap_or_else(|e| panic!("std rejects {:?} that we accept: {e}", short(t)));
                let ours = rational_to_f64_nearest(q);
                assert!(
                    x == ours || (x.is_nan() && ours.is_nan()),
                    "f64 of {:?}: std {x:e}, ours {ours:e}",
                    short(t)
                );
            }
            if !t.starts_with(['+', '-']) && len < MAX_NUMBER_CHARS {
                let neg = parse_number(&format!("-{t}")).expect("negation of an accepted number");
                assert_eq!(neg, -q.clone());
            }
            // a value that is an integer is accepted as one in the printed form
            if let Ok(i) = Integer::try_from(q) {
                assert_eq!(Integer::from_str(&printed).ok(), Some(i));
            }
        }
        Err(e) => {
            assert!(!e.to_string().is_empty());
            match e {
                NumberError::TooLong { len: l, limit } => {
                    assert_eq!((*l, *limit), (len, MAX_NUMBER_CHARS));
                    assert!(len > MAX_NUMBER_CHARS);
                }
                NumberError::Empty => assert!(s.trim().is_empty()),
                NumberError::Invalid { column, .. } => {
                    assert!(
                        *column >= 1 && *column <= len + 1,
                        "column {column} of {len}"
                    );
                }
                NumberError::ZeroDenominator { .. }
                | NumberError::NotFinite { .. }
                | NumberError::ExponentTooLarge { .. } => {}
            }
            if len <= MAX_NUMBER_CHARS {
                assert!(!matches!(e, NumberError::TooLong { .. }));
            }
            if !s.trim().is_empty() {
                assert!(!matches!(e, NumberError::Empty));
            }
        }
    }
}

fuzz_target!(|data: &[u8]| {
    if let Ok(s) = std::str::from_utf8(data) {
        check(s);
    }
});

//! Fuzz target: `poly::parse_mpoly` (the multivariate polynomial text parser) on arbitrary UTF-8.
//!
//! Invariants (each can fail):
//! - an accepted polynomial printed as text parses back to the same polynomial, and so does its
//!   JSON form;
//! - `(s) - (s)` is the zero polynomial and `(s)*1` is `s` (or the doubled input hits a
//!   documented limit), so parsing is context-free and exact;
//! - the result respects the documented limits (degree in each variable);
//! - a rejection has a non-empty message, and its column (if any) lies inside the input.
#![no_main]

use libfuzzer_sys::fuzz_target;
use resultant_toolkit::poly::{parse_mpoly, MPoly, PolyParseError, MAX_PARSE_DEGREE};

fn is_limit(e: &PolyParseError) -> bool {
    matches!(
        e,
        PolyParseError::TooMuchWork { .. }
            | PolyParseError::NestingTooDeep { .. }
            | PolyParseError::InputTooLong { .. }
            | PolyParseError::CoefficientTooLarge { .. }
    )
}

fuzz_target!(|data: &[u8]| {
    let Ok(s) = std::str::from_utf8(data) else {
        return;
    };
    let len = s.chars().count();
    match parse_mpoly(s) {
        Ok(p) => {
            for v in p.occurring_vars() {
                assert!(p.degree_in(v).unwrap_or(0) <= MAX_PARSE_DEGREE);
            }
            let text = p.to_string();
            let back = parse_mpoly(&text)
                .unwrap_or_else(|e| panic!("printed form {text:?} does not parse: {e}"));
            assert_eq!(back, p, "text round trip of {text:?}");
            let json = p.to_json();
            let from_json = MPoly::from_json(&json)
                .unwrap_or_else(|e| panic!("JSON form {json} does not parse: {e}"));
            assert_eq!(from_json, p, "JSON round trip");
            match parse_mpoly(&format!("({s}) - ({s})")) {
                Ok(z) => assert!(z.is_zero(), "(s) - (s) = {z}"),
                Err(e) => assert!(is_limit(&e), "(s) - (s) fails with {e}"),
            }
            match parse_mpoly(&format!("({s})*1")) {
                Ok(q) => assert_eq!(q, p),
                Err(e) => assert!(is_limit(&e), "(s)*1 fails with {e}"),
            }
        }
        Err(e) => {
            assert!(!e.to_string().is_empty());
            if let Some(c) = e.column() {
                assert!(c >= 1 && c <= len + 1, "column {c} of {len}: {e}");
            }
        }
    }
});

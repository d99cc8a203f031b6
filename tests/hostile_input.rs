//! Hostile input to the number parser and to problem validation: arbitrary strings and
//! near-miss numbers never panic, and every rejection is a typed error.

use proptest::prelude::*;
use resultant_toolkit::exact::parse_number;
use resultant_toolkit::gyrostat::{InputOptions, Number, Problem};

fn near_miss() -> impl Strategy<Value = String> {
    prop_oneof![
        "[0-9]{0,30}(/[0-9]{0,5})?",
        "[+-]?[0-9]{0,8}\\.?[0-9]{0,8}([eE][+-]?[0-9]{0,12})?",
        "(NaN|nan|inf|-inf|Infinity|six|1/0|0/0|--1|1e|\\.|/|1//2|1\\.2\\.3| )",
        "\\PC{0,40}",
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn the_number_parser_never_panics(s in near_miss()) {
        // Ok or a typed error; an accepted number re-parses to itself
        if let Ok(q) = parse_number(&s) {
            prop_assert_eq!(parse_number(&q.to_string()).unwrap(), q);
        }
    }

    #[test]
    fn validation_never_panics(parts in prop::collection::vec(near_miss(), 9), normalize in any::<bool>()) {
        let n = |i: usize| Number::Text(parts[i].clone());
        let r = Problem::from_numbers([n(0), n(1), n(2)], [n(3), n(4), n(5)], [n(6), n(7), n(8)], InputOptions { normalize });
        if let Err(e) = r {
            prop_assert!(!e.message.is_empty());
        }
    }

    #[test]
    fn floats_of_any_kind_are_handled(x in any::<f64>(), y in any::<f64>(), z in any::<f64>()) {
        let r = Problem::from_numbers(
            ["1", "2", "3"].map(Into::into),
            [Number::Float(x), Number::Float(y), Number::Float(z)],
            ["1/9", "4/9", "8/9"].map(Into::into),
            InputOptions::default(),
        );
        if !(x.is_finite() && y.is_finite() && z.is_finite()) {
            prop_assert!(r.is_err());
        }
    }
}

#[test]
fn huge_inputs_are_refused_quickly() {
    let start = std::time::Instant::now();
    assert!(parse_number(&"9".repeat(200_000)).is_err());
    assert!(parse_number("1e100000000").is_err());
    let ok = parse_number(&format!("{}/7", "3".repeat(10_000)));
    assert!(ok.is_ok(), "a 10,000-digit rational is accepted");
    assert!(start.elapsed().as_secs() < 5);
}

// ---- batch lines (resultant_toolkit::gyrostat::batch_line) ----

mod batch {
    // (500 cases each: these run the exact unit checks on every case)
    use proptest::prelude::*;
    use resultant_toolkit::exact::{parse_number, FLOAT_UNIT_TOLERANCE};
    use resultant_toolkit::gyrostat::InputOptions;
    use resultant_toolkit::gyrostat::{
        parse_batch_line, read_bounded_line, BatchField, BatchLine, MAX_BATCH_NUMBER_DIGITS,
    };
    use std::io::Cursor;

    fn lines(data: &[u8], limit: usize) -> Vec<BatchLine> {
        let mut r = std::io::BufReader::with_capacity(5, Cursor::new(data.to_vec()));
        std::iter::from_fn(|| read_bounded_line(&mut r, limit).unwrap()).collect()
    }

    /// Regression: the reader of the first CLI version counted the `\n` in the length and
    /// accepted a line of limit + 1 bytes at the end of the input (no final newline).
    #[test]
    fn the_line_limit_does_not_count_the_newline_and_holds_at_the_end() {
        let over = BatchLine::TooLong { bytes: 9, limit: 8 };
        assert_eq!(lines(b"123456789", 8), vec![over.clone()]);
        assert_eq!(lines(b"123456789\n", 8), vec![over]);
        assert_eq!(
            lines(b"12345678\n", 8),
            vec![BatchLine::Text("12345678".into())]
        );
        // the line after an overlong one is read from its first byte
        assert_eq!(
            lines(b"123456789\n{}\n", 8)[1],
            BatchLine::Text("{}".into())
        );
    }

    #[test]
    fn a_value_over_the_digit_limit_is_a_parse_error_naming_field_and_component() {
        let n = MAX_BATCH_NUMBER_DIGITS as usize;
        let line = |j3: &str| {
            format!(
                r#"{{"id": "x", "J": ["1", "2", "{j3}"], "a": ["2/7", "3/7", "6/7"], "b": ["1/9", "4/9", "8/9"]}}"#
            )
        };
        // exactly at the limit: accepted (validation only, nothing is solved here)
        let at = format!("3{}", "0".repeat(n - 1));
        assert!(parse_batch_line(&line(&at), InputOptions::default()).is_ok());
        let at_den = format!("3/1{}", "0".repeat(n - 1));
        let e = parse_batch_line(&line(&at_den), InputOptions::default()).unwrap_err();
        assert_eq!(e.kind.as_str(), "moments_not_strictly_ordered", "{e}");
        // one digit more: refused before validation, whatever else is wrong
        let over = format!("3{}", "0".repeat(n));
        let e = parse_batch_line(&line(&over), InputOptions::default()).unwrap_err();
        assert_eq!((e.kind.as_str(), e.field), ("parse", Some(BatchField::J)));
        assert_eq!(e.id, "x");
        assert!(
            e.message.starts_with(&format!(
                "component 3: the exact value has a {}-digit numerator",
                n + 1
            )),
            "{}",
            e.message
        );
        // the same through a decimal exponent: 1e-400 has a 401-digit denominator
        let e = parse_batch_line(&line("1e-400"), InputOptions::default()).unwrap_err();
        assert!(e.message.contains("digit denominator"), "{}", e.message);
    }

    #[test]
    fn ten_thousand_digit_rationals_are_refused_quickly() {
        let start = std::time::Instant::now();
        let big = format!("{}/7", "3".repeat(10_000));
        for field in ["J", "a", "b", "k_beta"] {
            let mut v = serde_json::json!({"J": ["1", "2", "3"], "a": ["2/7", "3/7", "6/7"], "b": ["1/9", "4/9", "8/9"]});
            if field == "k_beta" {
                v["k_beta"] = big.clone().into();
            } else {
                v[field][1] = big.clone().into();
            }
            let e = parse_batch_line(&v.to_string(), InputOptions::default()).unwrap_err();
            assert_eq!(e.field.map(|f| f.as_str()), Some(field));
            assert!(e.message.contains("10000-digit numerator"), "{}", e.message);
        }
        assert!(start.elapsed().as_secs() < 5);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(500))]

        /// Every double with 1e-84 <= |x| <= 1e99 is within the digit limit; a smaller or
        /// larger one is refused with a parse error naming the field, never a panic.
        #[test]
        fn doubles_and_the_size_limit(bits in any::<u64>()) {
            let x = f64::from_bits(bits);
            prop_assume!(x.is_finite());
            let line = serde_json::json!({"J": [1, 2, 3], "a": [0.0, 0.6, 0.8], "b": [0.0, 0.0, 1.0], "k_beta": x}).to_string();
            let r = parse_batch_line(&line, InputOptions::default());
            if x == 0.0 || (1e-84..=1e99).contains(&x.abs()) {
                prop_assert!(r.is_ok(), "{:e}: {:?}", x, r.err());
            } else if let Err(e) = r {
                prop_assert_eq!(e.field, Some(BatchField::KBeta));
                prop_assert!(e.message.contains("digit"), "{}", e.message);
            }
        }

        #[test]
        fn tiny_and_huge_doubles_are_refused_with_the_reason(e in 85i32..308) {
            for x in [10f64.powi(-e - 1), -(10f64.powi(e.max(101)))] {
                let line = serde_json::json!({"J": [1, 2, 3], "a": [x, 0.6, 0.8], "b": [0.0, 0.0, 1.0]}).to_string();
                let err = parse_batch_line(&line, InputOptions::default()).unwrap_err();
                prop_assert_eq!(err.field, Some(BatchField::A));
                prop_assert!(err.message.starts_with("component 1: the exact value has a"), "{}", err.message);
            }
        }

        /// Arbitrary bytes through reader and parser: no panic, every error explains itself.
        #[test]
        fn arbitrary_bytes_never_panic(data in prop::collection::vec(any::<u8>(), 0..300), limit in 1usize..80) {
            for l in lines(&data, limit) {
                if let Err(e) = l.parse(InputOptions::default()) {
                    prop_assert!(!e.message.is_empty());
                }
            }
        }

        /// Near-miss JSON lines: errors name a field unless the line is not an object.
        #[test]
        fn near_miss_lines_name_the_field(
            j in prop::collection::vec("[0-9./e-]{0,6}", 0..5),
            a in prop::collection::vec("[0-9./e-]{0,6}", 3),
            kb in prop::option::of("[0-9./e-]{0,6}"),
        ) {
            let mut v = serde_json::json!({"id": "n", "J": j, "a": a, "b": ["0", "0", "1"]});
            if let Some(k) = kb {
                v["k_beta"] = k.into();
            }
            match parse_batch_line(&v.to_string(), InputOptions::default()) {
                Ok(c) => {
                    prop_assert_eq!(c.id, "n");
                    let [j1, j2, j3] = c.problem.moments();
                    prop_assert!(*j1 > 0u32 && j1 < j2 && j2 < j3);
                }
                Err(e) => {
                    prop_assert!(e.field.is_some());
                    prop_assert_eq!(e.id, "n");
                }
            }
        }
    }

    #[test]
    fn the_float_tolerance_is_the_documented_one() {
        // |a|^2 - 1 = 2e-13 < 1e-12 with decimals: accepted as approximate
        let ok = r#"{"J": [1, 2, 3], "a": ["0.6", "0.8", "0.00000044721359549995"], "b": ["0", "0", "1"]}"#;
        assert!(parse_batch_line(ok, InputOptions::default()).is_ok());
        assert_eq!(FLOAT_UNIT_TOLERANCE, 1e-12);
        assert!(parse_number("0.00000044721359549995").is_ok());
    }
}

// ---- the committed fuzz corpora, replayed without the fuzzer (fuzz/corpus/<target>/) ----

fn corpus(target: &str) -> Vec<Vec<u8>> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/corpus")
        .join(target);
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert!(!files.is_empty(), "empty corpus {}", dir.display());
    files.iter().map(|f| std::fs::read(f).unwrap()).collect()
}

#[test]
fn the_number_corpus_replays() {
    for data in corpus("number") {
        let Ok(s) = std::str::from_utf8(&data) else {
            continue;
        };
        match parse_number(s) {
            Ok(q) => {
                let printed = q.to_string();
                if printed.len() <= resultant_toolkit::exact::MAX_NUMBER_CHARS {
                    assert_eq!(parse_number(&printed).unwrap(), q);
                }
            }
            Err(e) => assert!(!e.to_string().is_empty()),
        }
    }
}

#[test]
fn the_mpoly_corpus_replays() {
    use resultant_toolkit::poly::parse_mpoly;
    for data in corpus("mpoly") {
        let Ok(s) = std::str::from_utf8(&data) else {
            continue;
        };
        match parse_mpoly(s) {
            Ok(p) => assert_eq!(parse_mpoly(&p.to_string()).unwrap(), p),
            Err(e) => assert!(!e.to_string().is_empty()),
        }
    }
}

#[test]
fn the_batch_line_corpus_replays() {
    use resultant_toolkit::gyrostat::{read_bounded_line, MAX_LINE_BYTES};
    for data in corpus("batch_line") {
        let mut r = std::io::Cursor::new(data);
        while let Some(l) = read_bounded_line(&mut r, MAX_LINE_BYTES).unwrap() {
            if l.is_blank() {
                continue;
            }
            for normalize in [false, true] {
                if let Err(e) = l.parse(InputOptions { normalize }) {
                    assert!(!e.message.is_empty());
                    let v = e.to_json(1);
                    assert_eq!(v["ok"], false);
                }
            }
        }
    }
}

/// Regression (found by `cargo fuzz run batch_line`): `--normalize` replaced
/// `b = (1/9, 4/9, 8/5...59)` (a 72-digit denominator, within the limit) by an exact unit
/// vector with 155-digit terms, past the batch size limit, so a small input could still make
/// a slow solve. The limit now holds for the replacement too, as a `not_unit` error.
#[test]
fn normalizing_cannot_smuggle_long_numbers_past_the_size_limit() {
    use resultant_toolkit::gyrostat::{parse_batch_line, BatchField};
    let line = format!(
        r#"{{"id": "worked", "J": ["1", "2", "3"], "a": ["2/7", "3/7", "6/7"], "b": ["1/9", "4/9", "8/{}9"]}}"#,
        "5".repeat(71)
    );
    let e = parse_batch_line(&line, InputOptions { normalize: true }).unwrap_err();
    assert_eq!(e.kind.as_str(), "not_unit");
    assert_eq!(e.field, Some(BatchField::B));
    assert!(
        e.message.contains("normalizing it gives long terms"),
        "{}",
        e.message
    );
    // without normalize it is simply not unit, and a short near-unit b still normalizes
    let e = parse_batch_line(&line, InputOptions::default()).unwrap_err();
    assert!(e.message.contains("is not a unit vector"), "{}", e.message);
    let ok = r#"{"J": ["1", "2", "3"], "a": ["2/7", "3/7", "6/7"], "b": ["1/9", "4/9", "0.8889"]}"#;
    let c = parse_batch_line(ok, InputOptions { normalize: true }).unwrap();
    assert!(c.problem.is_exactly_unit());
}

/// Regression (found by `cargo fuzz run mpoly`): the size estimate of a huge power of a
/// constant saturates at `u64::MAX` bits, and converting it to digits overflowed (a panic with
/// overflow checks, as in `cargo test` and debug builds; a wrong digit count otherwise).
#[test]
fn a_huge_power_of_a_constant_is_refused_without_overflow() {
    use resultant_toolkit::poly::{parse_mpoly, PolyParseError};
    for s in [
        "7^99999999999999999999",
        "x-77777777777777377777777777777777777777777777777777777777777^7777777777777777777777y77/777777777777777777^7777777777770",
    ] {
        match parse_mpoly(s) {
            Err(PolyParseError::CoefficientTooLarge { digits, limit, .. }) => {
                assert!(digits > limit);
            }
            other => panic!("{s}: {other:?}"),
        }
    }
}

/// Regression (found by `cargo fuzz run mpoly`): a coefficient near the parser's size limit
/// (10^5 digits in the numerator and in the denominator) is written by `MPoly::to_json` as a
/// `"p/q"` string longer than the 100,000-character number limit, and `MPoly::from_json`
/// refused to read it back.
#[test]
fn the_json_form_of_a_polynomial_with_huge_coefficients_reads_back() {
    use resultant_toolkit::poly::{parse_mpoly, MPoly};
    for s in [
        "(2/3)^200000*x + 1",
        "777777777777777777777e-97777*7777777777777+7777777777777777777777777777777777777770",
    ] {
        let p = parse_mpoly(s).unwrap();
        let json = p.to_json();
        assert!(json.len() > resultant_toolkit::exact::MAX_NUMBER_CHARS);
        assert_eq!(MPoly::from_json(&json).unwrap(), p);
    }
    // a fraction that long with a zero denominator, or a sign in the denominator, is refused
    let zero = format!(r#"[{{"coeff":"1/{}","powers":{{}}}}]"#, "0".repeat(100_001));
    assert!(MPoly::from_json(&zero).is_err());
    let signed = format!(
        r#"[{{"coeff":"1/-{}","powers":{{}}}}]"#,
        "1".repeat(100_001)
    );
    assert!(MPoly::from_json(&signed).is_err());
}

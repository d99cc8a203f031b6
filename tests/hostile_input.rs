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

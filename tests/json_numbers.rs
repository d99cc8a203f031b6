//! JSON numbers in batch lines are taken at the exact binary value of the double they denote.
//! `serde_json` without its `float_roundtrip` feature reads about one 17-digit number in seven
//! one ulp off (found by the peers harness); this pins the feature on.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

#[test]
fn seventeen_digit_numbers_round_trip_exactly() {
    let known = "1.2947790695358889e0";
    let v: f64 = serde_json::from_str(known).unwrap();
    assert_eq!(v.to_bits(), 0x3ff4b76a41f33b33, "{known}");
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    for _ in 0..20_000 {
        let x: f64 = rng.random_range(-10.0..10.0) * 10f64.powi(rng.random_range(-30..30));
        for text in [format!("{x:.16e}"), format!("{x:?}")] {
            let parsed: f64 = serde_json::from_str(&text).unwrap();
            let reference: f64 = text.parse().unwrap();
            assert_eq!(parsed.to_bits(), reference.to_bits(), "{text}");
        }
    }
}

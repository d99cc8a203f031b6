//! Robust timing of the benchmark workloads (minimum over 40 repetitions, so preemption on a
//! loaded machine does not inflate the figure). Not a correctness test:
//! `cargo test --release --test roots_timing -- --ignored --nocapture`.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::Integer;
use resultant_toolkit::poly::ZPoly;
use resultant_toolkit::roots::*;

const BATCH: usize = 16;

// the same seeded inputs as benches/roots.rs
fn random_int(rng: &mut ChaCha8Rng, bits: u64) -> Integer {
    let mut x = Integer::from(1);
    let mut left = bits - 1;
    while left > 0 {
        let take = left.min(32);
        x = (x << take) + Integer::from(rng.random::<u32>() >> (32 - take));
        left -= take;
    }
    if rng.random_bool(0.5) {
        -x
    } else {
        x
    }
}

/// Degree-8 polynomial: 2 linear factors and 3 quadratics with `b`-bit coefficients; the
/// quadratics have real roots with probability ~1/2 each.
fn input(rng: &mut ChaCha8Rng, b: u64) -> ZPoly {
    let mut p = ZPoly::from_i64s(&[1]);
    for _ in 0..2 {
        p = p.mul(&ZPoly::new(vec![random_int(rng, b), random_int(rng, b)]));
    }
    for _ in 0..3 {
        let a = random_int(rng, b);
        let c = random_int(rng, b);
        let bb = random_int(rng, b);
        p = p.mul(&ZPoly::new(vec![c, bb, a]));
    }
    p
}

fn inputs(bits_target: u64, seed: u64) -> Vec<ZPoly> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    // coefficient size of the product is about 5 b + small
    let b = (bits_target / 5).max(2);
    (0..BATCH).map(|_| input(&mut rng, b)).collect()
}

fn min_per_poly(f: &mut dyn FnMut()) -> std::time::Duration {
    let mut best = std::time::Duration::MAX;
    for _ in 0..40 {
        let t = std::time::Instant::now();
        f();
        best = best.min(t.elapsed());
    }
    best / BATCH as u32
}

#[test]
#[ignore]
fn timing_min_of_40() {
    for bits in [130u64, 700, 2000] {
        let polys = inputs(bits, 2026 + bits);
        let c = min_per_poly(&mut || {
            for p in &polys {
                std::hint::black_box(count_distinct_real_roots(p).unwrap());
            }
        });
        let r = min_per_poly(&mut || {
            for p in &polys {
                let mut r = RealAlgebraic::real_roots(p).unwrap();
                for x in r.iter_mut() {
                    x.refine_relative(53);
                }
                std::hint::black_box(r);
            }
        });
        eprintln!("{bits}-bit: count {c:?}, isolate+refine53 {r:?} per polynomial");
    }
}

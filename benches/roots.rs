//! Benchmarks of the real-root layer on degree-8 integer polynomials of the three coefficient
//! sizes the gyrostat pipeline produces (~130, ~700, ~2000 bits), seeded so every run measures
//! the same inputs. Run with `cargo bench --bench roots`.
//!
//! Each input is a product of two linear factors and three quadratics with random big integer
//! coefficients (so several real roots, irrational ones included), i.e. the shape of the
//! resultant R(y) = Q_b(y) Q_b'(y). Figures are per polynomial (each benchmark iterates over a
//! batch of `BATCH` polynomials).

use criterion::{criterion_group, criterion_main, Criterion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::Integer;
use resultant_toolkit::poly::ZPoly;
use resultant_toolkit::roots::{
    count_distinct_real_roots, count_real_roots, isolate_real_roots, sturm_habicht_count, Interval,
    IsolationMethod, RealAlgebraic,
};
use std::hint::black_box;

const BATCH: usize = 16;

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

fn bench_roots(c: &mut Criterion) {
    for (label, bits) in [("130bit", 130u64), ("700bit", 700), ("2000bit", 2000)] {
        let polys = inputs(bits, 2026 + bits);
        let mut g = c.benchmark_group(format!("roots_{label}"));
        g.sample_size(20);
        g.bench_function("count_sturm", |bch| {
            bch.iter(|| {
                for p in &polys {
                    black_box(count_real_roots(p, &Interval::real_line()).unwrap());
                }
            })
        });
        g.bench_function("count_sturm_habicht", |bch| {
            bch.iter(|| {
                for p in &polys {
                    black_box(sturm_habicht_count(p).unwrap());
                }
            })
        });
        g.bench_function("count_descartes", |bch| {
            bch.iter(|| {
                for p in &polys {
                    black_box(count_distinct_real_roots(p).unwrap());
                }
            })
        });
        g.bench_function("isolate_refine53_descartes", |bch| {
            bch.iter(|| {
                for p in &polys {
                    let mut r = RealAlgebraic::real_roots(p).unwrap();
                    for x in r.iter_mut() {
                        x.refine_relative(53);
                    }
                    black_box(r);
                }
            })
        });
        g.bench_function("isolate_sturm", |bch| {
            bch.iter(|| {
                for p in &polys {
                    black_box(isolate_real_roots(p, IsolationMethod::Sturm).unwrap());
                }
            })
        });
        g.finish();
    }
}

criterion_group!(benches, bench_roots);
criterion_main!(benches);

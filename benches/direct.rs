//! Benchmarks of the direct problem (`gyrostat::direct`): the certified count and every
//! equilibrium (enclosures for 17 significant digits, `DirectOptions::for_digits(17)`) for
//! generic `(J, k)` with small rational inputs. Seeded: every run measures the same inputs.
//!
//! * `reference`: `PROBLEM.md`'s first instance `J = (1.1, 1.5, 1.9)`, `k = (0.3, -0.2, 0.25)`;
//! * `small`: a pool of 16 instances, `J` three distinct tenths in [0.5, 3], `k` eighths in [-2, 2];
//! * `reference_rational`, `small_rational`: the same with the generic branch reconstructed by
//!   the rational-interval code (`solve_rational_reconstruction`, the path before the dyadic
//!   one, same answers): the speed-up of the dyadic reconstruction as a ratio in one run.
//!
//! `cargo bench --bench direct -- --warm-up-time 1 --measurement-time 2`

use criterion::{criterion_group, criterion_main, Criterion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::Rational;
use resultant_toolkit::gyrostat::direct::{DirectOptions, DirectProblem};
use std::hint::black_box;

fn small_pool() -> Vec<DirectProblem> {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut out = Vec::new();
    while out.len() < 16 {
        let mut j: Vec<i64> = (0..3).map(|_| rng.random_range(5..=30)).collect();
        j.sort();
        if j[0] == j[1] || j[1] == j[2] {
            continue;
        }
        let k: Vec<i64> = (0..3).map(|_| rng.random_range(-16..=16)).collect();
        if k.contains(&0) {
            continue;
        }
        let jr = [0, 1, 2].map(|i| Rational::from_signeds(j[i], 10));
        let kr = [0, 1, 2].map(|i| Rational::from_signeds(k[i], 8));
        out.push(DirectProblem::from_rationals(jr, kr).unwrap());
    }
    out
}

fn bench(c: &mut Criterion) {
    let opts = DirectOptions::for_digits(17);
    let reference = DirectProblem::new(
        ["1.1", "1.5", "1.9"].map(Into::into),
        ["0.3", "-0.2", "0.25"].map(Into::into),
    )
    .unwrap();
    c.bench_function("direct/reference", |b| {
        b.iter(|| black_box(reference.solve(&opts).unwrap().count()))
    });
    let pool = small_pool();
    let mut i = 0;
    c.bench_function("direct/small", |b| {
        b.iter(|| {
            i = (i + 1) % pool.len();
            black_box(pool[i].solve(&opts).unwrap().count())
        })
    });
}

fn bench_rational(c: &mut Criterion) {
    let opts = DirectOptions::for_digits(17);
    let reference = DirectProblem::new(
        ["1.1", "1.5", "1.9"].map(Into::into),
        ["0.3", "-0.2", "0.25"].map(Into::into),
    )
    .unwrap();
    c.bench_function("direct/reference_rational", |b| {
        b.iter(|| {
            black_box(
                reference
                    .solve_rational_reconstruction(&opts)
                    .unwrap()
                    .count(),
            )
        })
    });
    let pool = small_pool();
    let mut i = 0;
    c.bench_function("direct/small_rational", |b| {
        b.iter(|| {
            i = (i + 1) % pool.len();
            black_box(
                pool[i]
                    .solve_rational_reconstruction(&opts)
                    .unwrap()
                    .count(),
            )
        })
    });
}

criterion_group!(benches, bench, bench_rational);
criterion_main!(benches);

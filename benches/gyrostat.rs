//! Benchmarks of the exact gyrostat pipeline per instance, seeded so every run measures the same
//! inputs. Run with `cargo bench --bench gyrostat` (figures in docs/performance_gyrostat.md).
//!
//! Families (each benchmark cycles through a pool of `POOL` instances):
//! * `small`: `J` = three distinct integers in 1..=12, `a` and `b` exact unit vectors from
//!   stereographic parameters `n/d` with `|n| <= 4`, `1 <= d <= 4`;
//! * `float53`: `J` = exact binary values of random doubles in [1, 10), `a` and `b` random
//!   double directions made exactly unit by `normalize_unit_vector` (stereographic parameters
//!   with ~53-bit numerators and denominators; `R` has ~2000-bit coefficients);
//! * `float53raw`: the family of issue 5: `J`, `a`, `b` exact binary values of random doubles,
//!   the directions normalised in `f64` (unit within ~1e-16, not exactly unit, so the counts
//!   come from the resultant branch; `R` has ~700-bit coefficients).
//!
//! For each family: `counts` ([`Problem::counts_exact`], the exact path: the float filter is benched in `benches/filter.rs`) and `orientations20` (every orientation with
//! enclosures fine enough for 20 significant digits, `SolveOptions::for_digits(20)`); for
//! `float53raw` also `orientations15` (the full solve of issue 5: roots to 1e-15 and the
//! back-substitution); plus the symbolic `R` build, `SymbolicSystem::new(Moments::J21J32)`.

use criterion::{criterion_group, criterion_main, Criterion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::{f64_exact, normalize_unit_vector, ratio, Rational};
use resultant_toolkit::gyrostat::{
    InputOptions, Moments, Number, Problem, SolveOptions, SymbolicSystem,
};
use std::hint::black_box;

const POOL: usize = 32;

fn stereo(p: Rational, q: Rational) -> [Rational; 3] {
    let one = Rational::from(1u32);
    let s2 = &p * &p + &q * &q;
    let d = &one + &s2;
    let two = Rational::from(2u32);
    [&two * &p / &d, &two * &q / &d, (&one - &s2) / &d]
}

fn small_family(rng: &mut ChaCha8Rng) -> Vec<Problem> {
    let mut out = Vec::new();
    while out.len() < POOL {
        let mut j: Vec<i64> = (0..3).map(|_| rng.random_range(1..=12)).collect();
        j.sort();
        if j[0] == j[1] || j[1] == j[2] {
            continue;
        }
        let mut r = || ratio(rng.random_range(-4..=4), rng.random_range(1..=4));
        let a = stereo(r(), r());
        let b = stereo(r(), r());
        let j = [ratio(j[0], 1), ratio(j[1], 1), ratio(j[2], 1)];
        if let Ok(p) = Problem::new(j, a, b) {
            out.push(p);
        }
    }
    out
}

fn float_family(rng: &mut ChaCha8Rng) -> Vec<Problem> {
    let mut out = Vec::new();
    while out.len() < POOL {
        let mut j: Vec<f64> = (0..3).map(|_| rng.random_range(1.0..10.0)).collect();
        j.sort_by(f64::total_cmp);
        let mut dir = || {
            let v: [f64; 3] = [0, 1, 2].map(|_| rng.random_range(-1.0..1.0));
            normalize_unit_vector(&v.map(|c| f64_exact(c).expect("finite")))
        };
        let (Some(a), Some(b)) = (dir(), dir()) else {
            continue;
        };
        let j: Vec<Rational> = j.iter().map(|&c| f64_exact(c).expect("finite")).collect();
        if let Ok(p) = Problem::new(
            [j[0].clone(), j[1].clone(), j[2].clone()],
            a.vector,
            b.vector,
        ) {
            out.push(p);
        }
    }
    out
}

fn float_raw_family(rng: &mut ChaCha8Rng) -> Vec<Problem> {
    let mut out = Vec::new();
    while out.len() < POOL {
        let mut j: Vec<f64> = (0..3).map(|_| rng.random_range(1.0..10.0)).collect();
        j.sort_by(f64::total_cmp);
        let mut dir = || {
            let v: [f64; 3] = [0, 1, 2].map(|_| rng.random_range(-1.0..1.0));
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            v.map(|c| Number::Float(c / n))
        };
        let (a, b) = (dir(), dir());
        if let Ok(p) = Problem::from_numbers(
            [j[0], j[1], j[2]].map(Number::Float),
            a,
            b,
            InputOptions::default(),
        ) {
            if !p.is_exactly_unit() {
                out.push(p);
            }
        }
    }
    out
}

fn bench_gyrostat(c: &mut Criterion) {
    let mut rng = ChaCha8Rng::seed_from_u64(20261213);
    let families = [
        ("small", small_family(&mut rng)),
        ("float53", float_family(&mut rng)),
        ("float53raw", float_raw_family(&mut rng)),
    ];
    let opts15 = SolveOptions::for_digits(15);
    let opts20 = SolveOptions::for_digits(20);
    let mut group = c.benchmark_group("gyrostat");
    for (name, pool) in &families {
        let mut i = 0usize;
        group.bench_function(format!("{name}/counts"), |bch| {
            bch.iter(|| {
                let p = &pool[i % POOL];
                i += 1;
                black_box(p.counts_exact())
            })
        });
        let mut i = 0usize;
        group.bench_function(format!("{name}/orientations20"), |bch| {
            bch.iter(|| {
                let p = &pool[i % POOL];
                i += 1;
                black_box(p.orientations(&opts20))
            })
        });
        if *name == "float53raw" {
            let mut i = 0usize;
            group.bench_function(format!("{name}/orientations15"), |bch| {
                bch.iter(|| {
                    let p = &pool[i % POOL];
                    i += 1;
                    black_box(p.orientations(&opts15))
                })
            });
        }
    }
    group.bench_function("symbolic_R_J21J32", |bch| {
        bch.iter(|| black_box(SymbolicSystem::new(Moments::J21J32)))
    });
    group.finish();
}

criterion_group!(benches, bench_gyrostat);
criterion_main!(benches);

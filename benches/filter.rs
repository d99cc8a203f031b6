//! The float filter against the exact path, per instance, on seeded families (issue 5).
//! Run with `cargo bench --bench filter`; figures and ratios in docs/performance.md.
//!
//! Families (each benchmark cycles through a pool of `POOL` instances):
//! * `float53`: `J` and the directions `a`, `b` are random doubles taken at their exact binary
//!   values (normalised in floating point, so unit only within the float tolerance; `R` has
//!   ~700-bit coefficients) -- the family of issue 5;
//! * `small`: small integer moments, exact unit vectors from stereographic parameters `n/d`,
//!   `|n| <= 30`, `d <= 25`;
//! * `wide`: exact unit vectors with 53-bit stereographic parameters (~2000-bit `R`).
//!
//! Benchmarks: `construct_problem` (float53 only: `Problem::from_numbers` from doubles, the
//! step before every pipeline), `filtered_counts`, `filtered_orientations` (the certified fast
//! path alone),
//! `counts` (the library default: filter, exact fallback), `counts_exact` (filter off, the
//! same-run baseline), `uncertified_f64` (plain-float coefficients of `R`, Aberth roots and
//! plain-float back-substitution: what an uncertified float pipeline costs on this machine) and
//! `uncertified_companion` (the same with the roots as companion-matrix eigenvalues, the
//! uncertified pipeline of issue 5's table).

use criterion::{criterion_group, criterion_main, Criterion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::{f64_exact, rational_to_f64_nearest, Rational};
use resultant_toolkit::gyrostat::{
    filtered_counts, filtered_orientations, InputOptions, Number, Problem,
};
use resultant_toolkit::interval::approximate_roots;
use std::hint::black_box;

const POOL: usize = 64;

fn float_unit(rng: &mut ChaCha8Rng) -> [f64; 3] {
    loop {
        let v: [f64; 3] = [0, 1, 2].map(|_| rng.random_range(-1.0..1.0));
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if n > 0.1 {
            return v.map(|c| c / n);
        }
    }
}

/// The doubles of one `float53` instance: sorted moments in `[0.1, 10)`, two float unit vectors.
type Floats = ([f64; 3], [f64; 3], [f64; 3]);

fn float53_inputs(rng: &mut ChaCha8Rng) -> Floats {
    let mut j: [f64; 3] = [0, 1, 2].map(|_| rng.random_range(0.1..10.0));
    j.sort_by(f64::total_cmp);
    (j, float_unit(rng), float_unit(rng))
}

fn problem_of((j, a, b): Floats) -> Problem {
    Problem::from_numbers(
        j.map(Number::Float),
        a.map(Number::Float),
        b.map(Number::Float),
        InputOptions::default(),
    )
    .expect("valid")
}

fn float53(rng: &mut ChaCha8Rng) -> Problem {
    problem_of(float53_inputs(rng))
}

fn stereo(p: Rational, q: Rational) -> [Rational; 3] {
    let one = Rational::from(1u32);
    let two = Rational::from(2u32);
    let s2 = &p * &p + &q * &q;
    let d = &one + &s2;
    [&two * &p / &d, &two * &q / &d, (&one - &s2) / &d]
}

fn moments(rng: &mut ChaCha8Rng) -> [Rational; 3] {
    loop {
        let mut j: Vec<i64> = (0..3).map(|_| rng.random_range(1..=40)).collect();
        j.sort();
        if j[0] < j[1] && j[1] < j[2] {
            return [0, 1, 2].map(|i| Rational::from(j[i]));
        }
    }
}

fn small(rng: &mut ChaCha8Rng) -> Problem {
    loop {
        let mut r =
            || Rational::from_signeds(rng.random_range(-30i64..=30), rng.random_range(1i64..=25));
        let (a, b) = (stereo(r(), r()), stereo(r(), r()));
        if let Ok(p) = Problem::new(moments(rng), a, b) {
            return p;
        }
    }
}

fn wide(rng: &mut ChaCha8Rng) -> Problem {
    let mut r = || f64_exact(rng.random_range(-2.0..2.0)).expect("finite");
    let (a, b) = (stereo(r(), r()), stereo(r(), r()));
    Problem::new(moments(rng), a, b).expect("valid")
}

fn pool(seed: u64, make: fn(&mut ChaCha8Rng) -> Problem) -> Vec<Problem> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..POOL).map(|_| make(&mut rng)).collect()
}

/// The uncertified float pipeline: `R` in plain doubles, Aberth roots, back-substitution.
fn uncertified(p: &Problem) -> usize {
    uncertified_with(p, approximate_roots)
}

/// The uncertified pipeline of issue 5's table: `R` in plain doubles, its roots as the
/// eigenvalues of the companion matrix (nalgebra's Hessenberg-Schur QR, the algorithm of LAPACK's
/// `dhseqr` behind `numpy.roots`), back-substitution.
fn uncertified_companion(p: &Problem) -> usize {
    uncertified_with(p, companion_roots)
}

/// The eigenvalues `(re, im)` of the companion matrix of `c` (lowest degree first,
/// `c[n] != 0`), balanced first by powers of two (Parlett-Reinsch, as LAPACK's `dgeev` does by
/// default), then nalgebra's Schur decomposition with LAPACK's iteration limit (30 per
/// eigenvalue). Empty when the QR iteration does not converge: like LAPACK's `info > 0`, an
/// uncertified pipeline simply has no answer then.
fn companion_roots(c: &[f64]) -> Vec<(f64, f64)> {
    let n = c.len() - 1;
    let mut m = nalgebra::DMatrix::from_fn(n, n, |i, k| {
        if i == 0 {
            -c[n - 1 - k] / c[n]
        } else if i == k + 1 {
            1.0
        } else {
            0.0
        }
    });
    // balancing: scale row and column i by 2^k until their off-diagonal norms are within 2x
    for _ in 0..20 {
        let mut changed = false;
        for i in 0..n {
            let (mut col, mut row) = (0.0, 0.0);
            for k in 0..n {
                if k != i {
                    col += m[(k, i)].abs();
                    row += m[(i, k)].abs();
                }
            }
            if col == 0.0 || row == 0.0 {
                continue;
            }
            let mut f = 1.0;
            let s = col + row;
            let (mut cs, mut rs) = (col, row);
            while cs < rs / 2.0 {
                cs *= 2.0;
                rs /= 2.0;
                f *= 2.0;
            }
            while cs >= rs * 2.0 {
                cs /= 2.0;
                rs *= 2.0;
                f /= 2.0;
            }
            if (cs + rs) < 0.95 * s {
                changed = true;
                for k in 0..n {
                    m[(i, k)] /= f;
                    m[(k, i)] *= f;
                }
            }
        }
        if !changed {
            break;
        }
    }
    match nalgebra::linalg::Schur::try_new(m, f64::EPSILON, 30 * n) {
        Some(schur) => schur
            .complex_eigenvalues()
            .iter()
            .map(|z| (z.re, z.im))
            .collect(),
        None => Vec::new(),
    }
}

/// [`uncertified`] with the root finder `roots`.
fn uncertified_with(p: &Problem, roots: fn(&[f64]) -> Vec<(f64, f64)>) -> usize {
    let f = |q: &Rational| rational_to_f64_nearest(q);
    let [a1, a2, a3] = p.a().each_ref().map(f);
    let [aa, ab, ag] = p.b().each_ref().map(f);
    let (j21, j32) = (f(&p.j21()), f(&p.j32()));
    let j = p.moments().each_ref().map(f);
    let (ag2, aa2) = (ag * ag, aa * aa);
    let m = |x: &[f64], y: &[f64]| {
        let mut o = vec![0.0; x.len() + y.len() - 1];
        for (i, u) in x.iter().enumerate() {
            for (k, v) in y.iter().enumerate() {
                o[i + k] += u * v;
            }
        }
        o
    };
    let s = |x: &[f64], y: &[f64]| {
        (0..x.len().max(y.len()))
            .map(|i| x.get(i).unwrap_or(&0.0) - y.get(i).unwrap_or(&0.0))
            .collect::<Vec<f64>>()
    };
    let (c1, b1, al1) = (
        [ag2 - a1 * a1, -2.0 * a1 * a2, ag2 - a2 * a2],
        [0.0, 2.0 * a3 * j21 * a1, 2.0 * a3 * j21 * a2],
        [0.0, 0.0, j21 * j21 * (ag2 - a3 * a3)],
    );
    let (c2, b2, al2) = (
        [aa2 - a3 * a3],
        [-2.0 * a3 * a2, 2.0 * a3 * a1 * j32],
        [
            aa2 - a2 * a2,
            2.0 * a1 * a2 * j32,
            (aa2 - a1 * a1) * j32 * j32,
        ],
    );
    let s11 = s(&m(&al1, &b2), &m(&al2, &b1));
    let s10 = s(&m(&al1, &c2), &m(&al2, &c1));
    let r = s(&m(&s10, &s10), &m(&s11, &s(&m(&b1, &c2), &m(&b2, &c1))));
    let ev = |c: &[f64], y: f64| c.iter().rev().fold(0.0, |acc, k| acc * y + k);
    let mut count = 0;
    for (y, im) in roots(&r) {
        if im.abs() > 1e-8 * y.abs().max(1.0) {
            continue;
        }
        let x = -ev(&s10, y) / ev(&s11, y);
        let g1 = ag / (a1 + a2 * y - a3 * j21 * x * y);
        let g = [g1, g1 * y, -j21 * g1 * x * y];
        let al3 = aa / (a3 + a2 * x - a1 * j32 * x * y);
        let al = [-j32 * al3 * x * y, al3 * x, al3];
        let be = [
            g[1] * al[2] - g[2] * al[1],
            g[2] * al[0] - g[0] * al[2],
            g[0] * al[1] - g[1] * al[0],
        ];
        let ka = -(j[0] * al[0] * be[0] + j[1] * al[1] * be[1] + j[2] * al[2] * be[2]);
        let kg = -4.0 * (j[0] * g[0] * be[0] + j[1] * g[1] * be[1] + j[2] * g[2] * be[2]);
        let k: [f64; 3] = [0, 1, 2].map(|i| ka * al[i] + kg * g[i]);
        if (a1 * be[0] + a2 * be[1] + a3 * be[2]) * ab >= 0.0 && k[0].is_finite() {
            count += 1;
        }
    }
    count
}

fn bench_family(c: &mut Criterion, name: &str, problems: &[Problem], exact: bool) {
    // the two uncertified pipelines should agree with each other (and usually with the
    // certified counts): say where they do not
    let differ = problems
        .iter()
        .filter(|p| uncertified(p) != uncertified_companion(p))
        .count();
    eprintln!(
        "filter/{name}: the Aberth and companion uncertified pipelines differ on {differ} of {}",
        problems.len()
    );
    let mut g = c.benchmark_group(format!("filter/{name}"));
    let mut i = 0usize;
    g.bench_function("filtered_counts", |b| {
        b.iter(|| {
            i = (i + 1) % problems.len();
            black_box(filtered_counts(black_box(&problems[i])).ok())
        })
    });
    g.bench_function("filtered_orientations", |b| {
        b.iter(|| {
            i = (i + 1) % problems.len();
            black_box(filtered_orientations(black_box(&problems[i]), &Rational::from(0u32)).ok())
        })
    });
    g.bench_function("uncertified_f64", |b| {
        b.iter(|| {
            i = (i + 1) % problems.len();
            black_box(uncertified(black_box(&problems[i])))
        })
    });
    g.bench_function("uncertified_companion", |b| {
        b.iter(|| {
            i = (i + 1) % problems.len();
            black_box(uncertified_companion(black_box(&problems[i])))
        })
    });
    g.bench_function("counts", |b| {
        b.iter(|| {
            i = (i + 1) % problems.len();
            black_box(problems[i].counts())
        })
    });
    if exact {
        g.sample_size(10);
        g.bench_function("counts_exact", |b| {
            b.iter(|| {
                i = (i + 1) % problems.len();
                black_box(problems[i].counts_exact())
            })
        });
    }
    g.finish();
}

/// Building a `Problem` from 53-bit floats (exact conversion, validation, unit check): the
/// step before any of the pipelines above, for callers that start from doubles.
fn bench_construction(c: &mut Criterion) {
    // the same seed and draws as the float53 pool below
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let inputs: Vec<Floats> = (0..POOL).map(|_| float53_inputs(&mut rng)).collect();
    let mut g = c.benchmark_group("filter/float53");
    let mut i = 0usize;
    g.bench_function("construct_problem", |b| {
        b.iter(|| {
            i = (i + 1) % inputs.len();
            problem_of(black_box(inputs[i]))
        })
    });
    g.finish();
}

fn benches(c: &mut Criterion) {
    bench_construction(c);
    bench_family(c, "float53", &pool(5, float53), true);
    bench_family(c, "small", &pool(6, small), true);
    bench_family(c, "wide", &pool(7, wide), false);
}

criterion_group!(filter, benches);
criterion_main!(filter);

//! Benchmarks of sparse multivariate arithmetic on the gyrostat workload.
//!
//! - `mul/F1*F2`: the product of the two gyrostat quadrics (13 and 14 terms, 9 variables);
//! - `mul/R_coeff^2`: the square of the y^4 coefficient of the symbolic resultant (108 terms);
//! - `mul/random_300x300`: two seeded random polynomials of 300 terms in 10 variables,
//!   total degree <= 10, small rational coefficients;
//! - `resultant/bareiss_4x4`: Res_x(F1, F2) by fraction-free Bareiss elimination on the 4x4
//!   Sylvester matrix (multiplications and exact divisions; the 382-term result);
//! - `div/R_by_lc_factor`: exact division of R's y^8 coefficient by one of its factors.
//!
//! Run with `cargo bench --bench multivariate`.

use criterion::{criterion_group, criterion_main, Criterion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::{ratio, Rational};
use resultant_toolkit::poly::{parse_mpoly, MPoly, UPoly};
use std::hint::black_box;

fn gyrostat() -> (MPoly, MPoly) {
    let f1 = parse_mpoly("a_gamma^2*(1 + y^2 + (J21*x*y)^2) - (a1 + a2*y - a3*J21*x*y)^2").unwrap();
    let f2 = parse_mpoly("a_alpha^2*(1 + x^2 + (J32*x*y)^2) - (a3 + a2*x - a1*J32*x*y)^2").unwrap();
    (f1, f2)
}

fn sylvester_bareiss(f: &MPoly, g: &MPoly, v: &str) -> MPoly {
    let fu = f.to_univariate(v);
    let gu = g.to_univariate(v);
    let c = |u: &UPoly<MPoly>, k: usize| u.coeff(k);
    let z = MPoly::zero();
    let mut m = [
        [c(&fu, 2), c(&fu, 1), c(&fu, 0), z.clone()],
        [z.clone(), c(&fu, 2), c(&fu, 1), c(&fu, 0)],
        [c(&gu, 2), c(&gu, 1), c(&gu, 0), z.clone()],
        [z.clone(), c(&gu, 2), c(&gu, 1), c(&gu, 0)],
    ];
    let mut prev = MPoly::one();
    for k in 0..3 {
        for i in k + 1..4 {
            for j in k + 1..4 {
                let num = &(&m[k][k] * &m[i][j]) - &(&m[i][k] * &m[k][j]);
                m[i][j] = num.checked_div_exact(&prev).expect("exact");
            }
        }
        prev = m[k][k].clone();
    }
    m[3][3].clone()
}

fn random_poly(rng: &mut ChaCha8Rng, terms: usize) -> MPoly {
    let vars = ["J1", "J2", "J3", "J21", "J32", "a1", "a2", "a3", "x", "y"];
    let mut t = Vec::with_capacity(terms);
    for _ in 0..terms {
        let mut left = 10u32;
        let mut pw = Vec::new();
        for v in vars {
            let e = rng.random_range(0..=left.min(3));
            left -= e;
            pw.push((v.to_string(), e));
        }
        let c: Rational = ratio(rng.random_range(-50..=50), rng.random_range(1..=4));
        t.push((pw, c));
    }
    MPoly::from_terms(t).unwrap()
}

fn bench(c: &mut Criterion) {
    let (f1, f2) = gyrostat();
    let r = sylvester_bareiss(&f1, &f2, "x");
    assert_eq!(r.term_count(), 382);
    let ru = r.to_univariate("y");
    let r4 = ru.coeffs()[4].clone();
    let lead = ru.coeffs()[8].clone();
    let factor = parse_mpoly("a1^2 - a_alpha^2").unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(20261213);
    let a = random_poly(&mut rng, 300);
    let b = random_poly(&mut rng, 300);

    let mut g = c.benchmark_group("mul");
    g.bench_function("F1*F2", |bch| {
        bch.iter(|| black_box(&f1).checked_mul(black_box(&f2)))
    });
    g.bench_function("R_coeff^2", |bch| {
        bch.iter(|| black_box(&r4).checked_mul(black_box(&r4)))
    });
    g.bench_function("random_300x300", |bch| {
        bch.iter(|| black_box(&a).checked_mul(black_box(&b)))
    });
    g.finish();
    let mut g = c.benchmark_group("resultant");
    g.bench_function("bareiss_4x4", |bch| {
        bch.iter(|| sylvester_bareiss(black_box(&f1), black_box(&f2), "x"))
    });
    g.finish();
    let mut g = c.benchmark_group("div");
    g.bench_function("R_lc_by_factor", |bch| {
        bch.iter(|| black_box(&lead).checked_div_exact(black_box(&factor)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

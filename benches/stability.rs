//! Stability (issue 19): the verdict for one orientation at one k.beta through the f64 filter,
//! the same on the exact path, and all k.beta ranges of one instance (every orientation) on
//! the exact path (the instance-level entry point, and the per-orientation twin).
//!
//! `cargo bench --bench stability -- --warm-up-time 1 --measurement-time 2`

use criterion::{criterion_group, criterion_main, Criterion};
use resultant_toolkit::exact::Rational;
use resultant_toolkit::gyrostat::stability::{classify_float, ExactEquilibrium};
use resultant_toolkit::gyrostat::{filtered_orientations, InputOptions, Problem, SolveOptions};
use resultant_toolkit::interval::Interval;
use std::hint::black_box;

fn worked() -> Problem {
    Problem::from_numbers(
        ["1", "2", "3"].map(Into::into),
        ["2/7", "3/7", "6/7"].map(Into::into),
        ["1/9", "4/9", "8/9"].map(Into::into),
        InputOptions::default(),
    )
    .unwrap()
}

fn bench(c: &mut Criterion) {
    let p = worked();
    let fl = filtered_orientations(&p, &Rational::from(0)).unwrap();
    let j = p.moments().clone().map(|x| Interval::from_rational(&x));
    let o = &fl[0];
    let kb = Interval::point(1.5);
    c.bench_function("stability/verdict_f64_filter_one_orientation", |b| {
        b.iter(|| {
            let k: [Interval; 3] = std::array::from_fn(|i| o.k[i] + o.beta[i] * kb);
            black_box(classify_float(&j, &o.beta, &o.gamma, &k))
        })
    });
    let list = p.orientations(&SolveOptions::default()).0;
    let exact: Vec<ExactEquilibrium> = list
        .iter()
        .map(|o| ExactEquilibrium::from_orientation(&p, o).unwrap())
        .collect();
    let kq = Rational::from_signeds(3, 2);
    c.bench_function("stability/verdict_exact_one_orientation", |b| {
        b.iter(|| black_box(exact[0].classify(&kq)))
    });
    let refs: Vec<&ExactEquilibrium> = exact.iter().collect();
    // the instance-level entry point (orientations in one number field share the norms)
    c.bench_function("stability/ranges_exact_all_orientations", |b| {
        b.iter(|| black_box(ExactEquilibrium::k_beta_ranges_all(&refs)))
    });
    // the per-orientation twin, one orientation at a time
    c.bench_function("stability/ranges_exact_each_orientation", |b| {
        b.iter(|| {
            for e in &exact {
                black_box(e.k_beta_ranges());
            }
        })
    });
    c.bench_function("stability/from_orientation_and_ranges_all", |b| {
        b.iter(|| {
            let ex: Vec<ExactEquilibrium> = list
                .iter()
                .map(|o| ExactEquilibrium::from_orientation(&p, o).unwrap())
                .collect();
            black_box(ExactEquilibrium::k_beta_ranges_all(
                &ex.iter().collect::<Vec<_>>(),
            ))
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);

//! Integrating the paper's case 1 (averaged nu) to tau = 5 at rtol 1e-10.
//!
//!     cargo bench --bench rotation

use criterion::{criterion_group, criterion_main, Criterion};
use resultant_toolkit::rotation::{evolve, EvolveOptions, Initial, Method, NuMode, Satellite};
use std::hint::black_box;

fn bench_case_1(c: &mut Criterion) {
    let sat = Satellite::paper_case_1();
    let init = Initial::paper();
    let taus = [0.0, 0.5, 1.0, 2.0, 5.0];
    let mut group = c.benchmark_group("rotation_case1_tau5_rtol1e-10");
    for method in [Method::AdamsNewton, Method::AdamsPece, Method::Dop853] {
        let opts = EvolveOptions {
            nu_mode: NuMode::Averaged,
            method,
            rtol: 1e-10,
            atol: 1e-12,
        };
        group.bench_function(format!("{method:?}"), |b| {
            b.iter(|| evolve(black_box(&sat), black_box(&init), black_box(&taus), &opts).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench_case_1);
criterion_main!(benches);

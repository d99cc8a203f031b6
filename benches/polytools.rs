//! Benchmarks of `resultant-cli roots`: the exact report [`real_roots_report`] on Chebyshev T_50
//! (50 real roots in (-1, 1)) and Mignotte x^30 - 2 (100 x - 1)^2 (two roots 10^-30 apart), and
//! the entry point [`real_roots`] (`Method::Auto`) on every polynomial of the issue-18 bench file
//! `benches/peers/roots_bench.jsonl`, 20 significant digits. Run with
//! `cargo bench --bench polytools -- --warm-up-time 1 --measurement-time 2` (PARI/GP in the same
//! run: `benches/peers/roots_run.sh`).

use criterion::{criterion_group, criterion_main, Criterion};
use resultant_toolkit::exact::Integer;
use resultant_toolkit::poly::{parse_qpoly, QPoly, ZPoly};
use resultant_toolkit::roots::{real_roots, real_roots_report, Interval, RootOptions};
use std::hint::black_box;

fn chebyshev(n: usize) -> QPoly {
    let (mut a, mut b) = (ZPoly::from_i64s(&[1]), ZPoly::from_i64s(&[0, 1]));
    for _ in 1..n {
        let c = ZPoly::from_i64s(&[0, 2]).mul(&b).sub(&a);
        a = b;
        b = c;
    }
    b.to_qpoly()
}

fn mignotte(n: usize, a: i64) -> QPoly {
    ZPoly::monomial(Integer::from(1), n)
        .sub(&ZPoly::from_i64s(&[-1, a]).pow(2).scale(&Integer::from(2)))
        .to_qpoly()
}

fn bench(c: &mut Criterion) {
    let t50 = chebyshev(50);
    let m30 = mignotte(30, 100);
    let line = Interval::real_line();
    c.bench_function("roots chebyshev T_50, 20 digits", |b| {
        b.iter(|| real_roots_report(black_box(&t50), &line, 20).unwrap())
    });
    c.bench_function("roots mignotte n=30 a=100, 20 digits", |b| {
        b.iter(|| real_roots_report(black_box(&m30), &line, 20).unwrap())
    });
    let opts = RootOptions::default();
    for l in include_str!("peers/roots_bench.jsonl").lines() {
        let v: serde_json::Value = serde_json::from_str(l).unwrap();
        let id = v["id"].as_str().unwrap().to_string();
        let p = parse_qpoly(v["poly"].as_str().unwrap(), "x").unwrap();
        c.bench_function(&format!("real_roots auto {id}, 20 digits"), |b| {
            b.iter(|| real_roots(black_box(&p), &line, &opts).unwrap())
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);

//! The batch line path of `resultant-cli solve --batch` and `count --batch` in process: parse and
//! validate one JSON line, solve (or count), serialise the output line. 64 seeded lines of the
//! `float53` family (examples/peer_instances.rs: doubles, `a` and `b` normalised in floating
//! point), one line per iteration, cycling.
//!
//!     cargo bench --bench batch -- --warm-up-time 1 --measurement-time 3
//!
//! The whole-process figures against PARI/GP are `benches/peers/cli_batch.sh`.

use criterion::{criterion_group, criterion_main, Criterion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::gyrostat::parse_batch_line;
use resultant_toolkit::gyrostat::{
    count_report, solve_report, InputOptions, ReportOptions, ResultantDetail, SolveRequest,
};
use serde_json::json;
use std::hint::black_box;

/// A direction uniform on the sphere, normalised in floating point (as the peers' float53).
fn direction(rng: &mut ChaCha8Rng) -> [f64; 3] {
    loop {
        let v: [f64; 3] = [0, 1, 2].map(|_| rng.random_range(-1.0..1.0));
        let n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        if n2 > 0.01 && n2 <= 1.0 {
            let n = n2.sqrt();
            return v.map(|c| c / n);
        }
    }
}

fn lines(n: usize) -> Vec<String> {
    let mut rng = ChaCha8Rng::seed_from_u64(20261221);
    (0..n)
        .map(|i| {
            let mut j: [f64; 3] = [0, 1, 2].map(|_| rng.random_range(1.0..10.0));
            j.sort_by(f64::total_cmp);
            let (a, b) = (direction(&mut rng), direction(&mut rng));
            json!({"id": i, "J": j, "a": a, "b": b}).to_string()
        })
        .collect()
}

fn batch_lines(c: &mut Criterion) {
    let input = lines(64);
    let mut group = c.benchmark_group("batch_line/float53");
    let mut i = 0usize;
    group.bench_function("parse", |bch| {
        bch.iter(|| {
            i = (i + 1) % input.len();
            black_box(parse_batch_line(&input[i], InputOptions::default()).ok())
        })
    });
    group.bench_function("count", |bch| {
        bch.iter(|| {
            i = (i + 1) % input.len();
            let case = parse_batch_line(&input[i], InputOptions::default()).unwrap();
            black_box(serde_json::to_string(&count_report(&case.problem, Some(case.id))).unwrap())
        })
    });
    for (digits, detail, label) in [
        (6, ResultantDetail::None, "solve_digits6_resultant_none"),
        (15, ResultantDetail::None, "solve_digits15_resultant_none"),
        (15, ResultantDetail::Exact, "solve_digits15_resultant_exact"),
    ] {
        group.bench_function(label, |bch| {
            bch.iter(|| {
                i = (i + 1) % input.len();
                let case = parse_batch_line(&input[i], InputOptions::default()).unwrap();
                let request = SolveRequest {
                    k_beta: case.k_beta.clone(),
                    ..SolveRequest::digits(digits)
                };
                let solution = case.problem.solve(&request);
                let options = ReportOptions {
                    resultant: detail,
                    id: Some(case.id.clone()),
                };
                let report = solve_report(&case.problem, &solution, &case.k_beta, &options);
                black_box(serde_json::to_string(&report).unwrap())
            })
        });
    }
    group.finish();
}

criterion_group!(benches, batch_lines);
criterion_main!(benches);

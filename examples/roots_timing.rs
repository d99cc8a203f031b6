//! In-process timing of `roots::real_roots` on a file of polynomials (the issue-18 peer bench,
//! `benches/peers/roots_run.sh`): one JSON object per line in (`{"id", "poly", "digits"}`,
//! variable `x`), one JSON line out per polynomial with the time per call of `Method::Auto` and
//! of `Method::Exact` (microseconds, best of a few blocks of repetitions), the count, the
//! decimal values, the filter's path, and whether Auto and Exact agree (same count, same
//! decimals, overlapping isolating intervals).
//!
//! `cargo run --release --example roots_timing -- benches/peers/roots_bench.jsonl [budget_ms]`

use resultant_toolkit::poly::parse_qpoly;
use resultant_toolkit::roots::{real_roots, Interval, Method, RootOptions};
use std::time::Instant;

fn time_us(budget_ms: f64, mut f: impl FnMut()) -> f64 {
    // blocks of repetitions; the best block's mean
    let t0 = Instant::now();
    f();
    let once = t0.elapsed().as_secs_f64();
    let reps = ((budget_ms * 1e-3 / 5.0) / once.max(1e-7)).clamp(1.0, 100_000.0) as usize;
    let mut best = once;
    for _ in 0..5 {
        let t = Instant::now();
        for _ in 0..reps {
            f();
        }
        best = best.min(t.elapsed().as_secs_f64() / reps as f64);
    }
    best * 1e6
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let path = args.get(1).expect("usage: roots_timing FILE [budget_ms]");
    let budget: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(200.0);
    let text = std::fs::read_to_string(path).expect("read the file");
    let line = Interval::real_line();
    let mut total_auto = 0.0;
    for l in text.lines().filter(|l| !l.trim().is_empty()) {
        let v: serde_json::Value = serde_json::from_str(l).expect("JSON");
        let id = v["id"].as_str().unwrap_or("?").to_string();
        let p = parse_qpoly(v["poly"].as_str().expect("poly"), "x").expect("polynomial");
        let digits = v["digits"].as_u64().unwrap_or(20) as usize;
        let auto = RootOptions {
            digits,
            ..RootOptions::default()
        };
        let exact = RootOptions {
            digits,
            method: Method::Exact,
            ..RootOptions::default()
        };
        let ra = real_roots(&p, &line, &auto).expect("auto");
        let re = real_roots(&p, &line, &exact).expect("exact");
        let agree = ra.count == re.count
            && ra.roots.iter().zip(&re.roots).all(|(a, b)| {
                a.decimal == b.decimal
                    && a.lo <= b.hi
                    && b.lo <= a.hi
                    && a.multiplicity == b.multiplicity
            });
        let ta = time_us(budget, || {
            std::hint::black_box(real_roots(&p, &line, &auto).unwrap());
        });
        let te = time_us(budget, || {
            std::hint::black_box(real_roots(&p, &line, &exact).unwrap());
        });
        total_auto += ta;
        let values: Vec<&str> = ra.roots.iter().map(|r| r.decimal.as_str()).collect();
        let mult: Vec<usize> = ra.roots.iter().map(|r| r.multiplicity).collect();
        println!(
            "{}",
            serde_json::json!({"id": id, "auto_us": ta, "exact_us": te, "count": ra.count,
                "agree": agree, "float_roots": ra.stats.float_roots,
                "exact_windows": ra.stats.exact_windows, "split_windows": ra.stats.split_windows,
                "exact_fallback": ra.stats.exact_fallback, "exact_race": ra.stats.exact_race,
                "substitution": ra.stats.substitution, "values": values,
                "multiplicities": mult})
        );
    }
    eprintln!("total auto: {total_auto:.1} us");
}

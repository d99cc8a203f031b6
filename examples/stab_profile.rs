//! Profile the stability analysis under callgrind (issue 19):
//! `valgrind --tool=callgrind target/release/examples/stab_profile ranges|verdict N [I]`
//! (with `I`, only the ranges of orientation `I`, 1-based); `ranges N` uses the instance-level
//! `k_beta_ranges_all`, `ranges_each N` the per-orientation `k_beta_ranges`.
use resultant_toolkit::exact::Rational;
use resultant_toolkit::gyrostat::stability::{classify_float, ExactEquilibrium};
use resultant_toolkit::gyrostat::{filtered_orientations, InputOptions, Problem, SolveOptions};
use resultant_toolkit::interval::Interval;
use std::hint::black_box;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let what = args.get(1).map(String::as_str).unwrap_or("ranges");
    let n: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let only: Option<usize> = args.get(3).and_then(|s| s.parse().ok());
    let p = Problem::from_numbers(
        ["1", "2", "3"].map(Into::into),
        ["2/7", "3/7", "6/7"].map(Into::into),
        ["1/9", "4/9", "8/9"].map(Into::into),
        InputOptions::default(),
    )
    .unwrap();
    let list = p.orientations(&SolveOptions::default()).0;
    let exact: Vec<ExactEquilibrium> = list
        .iter()
        .map(|o| ExactEquilibrium::from_orientation(&p, o).unwrap())
        .collect();
    match what {
        "ranges" if only.is_none() => {
            // the instance-level entry point (orientations in one field share the norms)
            let refs: Vec<&ExactEquilibrium> = exact.iter().collect();
            for _ in 0..n {
                black_box(ExactEquilibrium::k_beta_ranges_all(&refs));
            }
        }
        "ranges" | "ranges_each" => {
            // one orientation at a time (the per-orientation twin)
            for _ in 0..n {
                for (i, e) in exact.iter().enumerate() {
                    if only.is_some_and(|o| o != i + 1) {
                        continue;
                    }
                    black_box(e.k_beta_ranges());
                }
            }
        }
        _ => {
            let fl = filtered_orientations(&p, &Rational::from(0)).unwrap();
            let j = p.moments().clone().map(|x| Interval::from_rational(&x));
            let o = &fl[0];
            let kb = Interval::point(1.5);
            for _ in 0..n {
                let k: [Interval; 3] = std::array::from_fn(|i| o.k[i] + o.beta[i] * kb);
                black_box(classify_float(&j, &o.beta, &o.gamma, &k));
            }
        }
    }
}

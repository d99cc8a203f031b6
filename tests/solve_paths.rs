//! `Problem::solve` through the float filter against the exact path, character for character:
//! the JSON report (exact resultant, counts, every printed digit, residuals, notes) must be the
//! same string whichever path produced the enclosures, at 6, 10, 12 and 15 significant digits,
//! on three families (53-bit floats, small rationals, near-degenerate instances).
//!
//! By default 12 instances per family; `SOLVE_PATHS_CHECK=N` runs N per family. The long run of
//! docs/performance.md is `SOLVE_PATHS_CHECK=10000 cargo test --release --test solve_paths`.

mod common;

use common::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use resultant_toolkit::exact::Rational;
use resultant_toolkit::gyrostat::{
    solve_report, Problem, ReportOptions, SolvePath, SolveRequest, SolvedOrientation,
};

const DIGITS: [usize; 4] = [6, 10, 12, 15];

fn instances(default: usize) -> usize {
    std::env::var("SOLVE_PATHS_CHECK")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// The report's JSON text for one path.
fn report(p: &Problem, k_beta: &Rational, digits: usize, path: SolvePath) -> (String, bool) {
    let request = SolveRequest {
        k_beta: k_beta.clone(),
        digits,
        path,
    };
    let solution = p.solve(&request);
    let by_filter = solution
        .orientations
        .iter()
        .any(|o| matches!(o, SolvedOrientation::Float(_)));
    let text = serde_json::to_string(&solve_report(
        p,
        &solution,
        k_beta,
        &ReportOptions::default(),
    ))
    .unwrap();
    (text, by_filter)
}

/// Checks every digit count; returns how many of them the filter printed.
fn check(p: &Problem, k_beta: &Rational) -> [usize; 4] {
    let mut printed_by_filter = [0; 4];
    for (i, digits) in DIGITS.into_iter().enumerate() {
        let (auto, by_filter) = report(p, k_beta, digits, SolvePath::Auto);
        let (exact, _) = report(p, k_beta, digits, SolvePath::Exact);
        assert_eq!(auto, exact, "digits {digits}, k.beta {k_beta}, {p:?}");
        printed_by_filter[i] += usize::from(by_filter);
    }
    printed_by_filter
}

fn run_family(name: &str, seed: u64, make: fn(&mut ChaCha8Rng) -> Problem) -> [usize; 4] {
    let n = instances(12);
    let by_filter = (0..n)
        .into_par_iter()
        .map(|i| {
            let mut rng = ChaCha8Rng::seed_from_u64(seed + i as u64);
            let p = make(&mut rng);
            let k_beta = if i % 3 == 0 {
                Rational::from_signeds(-5, 3)
            } else {
                Rational::from(0u32)
            };
            check(&p, &k_beta)
        })
        .reduce(|| [0; 4], |a, b| [0, 1, 2, 3].map(|i| a[i] + b[i]));
    eprintln!("{name}: {n} instances, printed by the filter at digits {DIGITS:?}: {by_filter:?}");
    by_filter
}

#[test]
fn float_family_prints_the_same_on_both_paths() {
    let by_filter = run_family("float53", 7_000_000, random_float_problem);
    // the comparison is not vacuous: at 6 digits the filter prints most instances itself
    assert!(by_filter[0] * 2 > instances(12), "{by_filter:?}");
}

#[test]
fn small_rational_family_prints_the_same_on_both_paths() {
    let by_filter = run_family("small", 8_000_000, random_problem);
    assert!(by_filter[0] > 0, "{by_filter:?}");
}

#[test]
fn near_degenerate_family_prints_the_same_on_both_paths() {
    run_family("near-degenerate", 9_000_000, near_degenerate);
}

/// The command line gives the same bytes with `--path exact` as by default.
#[test]
fn cli_path_switch_changes_nothing_but_the_speed() {
    let exe = env!("CARGO_BIN_EXE_resultant-cli");
    let run = |extra: &[&str]| {
        let out = std::process::Command::new(exe)
            .args([
                "solve",
                "--J",
                "1,2,3",
                "--a",
                "2/7,3/7,6/7",
                "--b",
                "1/9,4/9,8/9",
                "--digits",
                "6",
                "--format",
                "json",
            ])
            .args(extra)
            .output()
            .unwrap();
        assert!(out.status.success());
        out.stdout
    };
    let (auto, exact) = (run(&[]), run(&["--path", "exact"]));
    assert!(!auto.is_empty());
    assert_eq!(auto, exact);
}

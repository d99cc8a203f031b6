//! The float filter against the exact path: identical counts, and every root or orientation of
//! one inside (meeting) the enclosures of the other, on random instances of three families
//! (small rationals, 53-bit floats, 53-bit rational unit vectors) and on near-degenerate ones.
//!
//! By default 18,000 instances in all (10,000 from the 53-bit-float family of issue 5, 5,000
//! small-rational, 3,000 wide-rational), orientations compared on every 25th. `GYROSTAT_FILTER_CHECK=N` runs N instances per family instead; the long run of
//! docs/performance.md is `GYROSTAT_FILTER_CHECK=333334 cargo test --release --test
//! gyrostat_filter` (1,000,002 instances).

mod common;

use common::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use resultant_toolkit::exact::{f64_exact, Rational};
use resultant_toolkit::gyrostat::{
    filtered_counts, filtered_orientations, InputOptions, Number, Problem, SolveOptions,
};
use resultant_toolkit::interval::Interval;

fn instances(default: usize) -> usize {
    std::env::var("GYROSTAT_FILTER_CHECK")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

fn meets(i: &Interval, r: &resultant_toolkit::exact::RationalInterval) -> bool {
    let lo = f64_exact(i.lo()).unwrap();
    let hi = f64_exact(i.hi()).unwrap();
    !(hi < r.lo || r.hi < lo)
}

/// Returns (filtered, declined). With `k_beta`, the orientations are compared too, for that
/// free component of the gyrostatic moment.
fn check(p: &Problem, k_beta: Option<Rational>) -> (bool, bool) {
    let exact = p.counts_exact();
    match filtered_counts(p) {
        Err(why) => {
            eprintln!("declined ({why}): {p:?}");
            (false, true)
        }
        Ok(fast) => {
            assert_eq!(fast, exact, "filtered and exact counts differ for {p:?}");
            if let Some(k_beta) = k_beta {
                if let Ok(list) = filtered_orientations(p, &k_beta) {
                    let options = SolveOptions {
                        k_beta,
                        ..SolveOptions::for_digits(20)
                    };
                    let (ex, _) = p.orientations(&options);
                    assert_eq!(list.len(), ex.len(), "orientation lists differ for {p:?}");
                    for f in &list {
                        let twin: Vec<_> = ex
                            .iter()
                            .filter(|e| {
                                (0..3).all(|i| {
                                    meets(&f.alpha[i], &e.alpha[i])
                                        && meets(&f.beta[i], &e.beta[i])
                                        && meets(&f.gamma[i], &e.gamma[i])
                                        && meets(&f.k[i], &e.k[i])
                                })
                            })
                            .collect();
                        assert_eq!(twin.len(), 1, "no unique exact twin for {f:?} in {p:?}");
                        let e = twin[0];
                        assert_eq!(f.realises, e.realises);
                        assert!(meets(&f.y, e.y.as_ref().unwrap()));
                        assert!(meets(&f.x, e.x.as_ref().unwrap()));
                        for i in 0..4 {
                            assert!(meets(&f.quaternion[i], &e.quaternion[i]));
                        }
                    }
                }
            }
            (true, false)
        }
    }
}

fn run_family(
    name: &str,
    default: usize,
    seed: u64,
    make: impl Fn(&mut ChaCha8Rng) -> Problem + Sync,
) {
    let n = instances(default);
    let results: Vec<(bool, bool)> = (0..n)
        .into_par_iter()
        .map(|i| {
            let mut rng = ChaCha8Rng::seed_from_u64(seed * 1_000_003 + i as u64);
            let p = make(&mut rng);
            // orientations on every 25th, alternately with k.beta = 0 and a non-dyadic one
            let k_beta = match i % 50 {
                0 => Some(Rational::from(0u32)),
                25 => Some(Rational::from_signeds(-5, 3)),
                _ => None,
            };
            check(&p, k_beta)
        })
        .collect();
    let filtered = results.iter().filter(|r| r.0).count();
    let declined = results.iter().filter(|r| r.1).count();
    eprintln!("{name}: {n} instances, filter answered {filtered}, declined {declined}");
    // the filter must answer the overwhelming majority of generic instances
    assert!(
        filtered * 100 >= n * 95,
        "{name}: the filter declined {declined} of {n}"
    );
}

#[test]
fn small_rational_family() {
    run_family("small rationals", 5000, 1, random_problem);
}

#[test]
fn float_family() {
    run_family("53-bit floats", 10000, 2, random_float_problem);
}

#[test]
fn wide_rational_family() {
    run_family("53-bit rational unit vectors", 3000, 3, |rng| {
        Problem::new(
            random_moments(rng),
            random_wide_unit(rng),
            random_wide_unit(rng),
        )
        .unwrap()
    });
}

/// Instance 20 of the peer benchmarks' `float53` file: the roots of `R` come in close pairs,
/// which `f64` pins only to ~5e-9, and `x* = -s10/s11` with `s11(y*) ~ 1e-7` magnifies that
/// until the sign of the quaternion's `w` is undecided. The second tier (the exact `R`'s roots,
/// isolated and refined exactly) narrows the roots and the filter answers; every orientation must meet its
/// exact twin, with counts equal to the exact path's.
#[test]
#[allow(clippy::excessive_precision)] // the peer file's literals, verbatim
fn close_root_pairs_are_narrowed_by_exact_signs() {
    let p = Problem::from_numbers(
        [
            4.3456711673554702e0,
            4.3890593630004568e0,
            8.1869905328362265e0,
        ]
        .map(Number::Float),
        [
            6.7440853363900777e-1,
            5.5711555735555107e-1,
            -4.8455689604761287e-1,
        ]
        .map(Number::Float),
        [
            -4.5684978975302267e-3,
            -9.9321646784420314e-1,
            1.1619026133908666e-1,
        ]
        .map(Number::Float),
        InputOptions::default(),
    )
    .unwrap();
    assert!(filtered_orientations(&p, &Rational::from(0u32)).is_ok());
    assert_eq!(check(&p, Some(Rational::from(0u32))), (true, false));
    assert_eq!(
        check(&p, Some(Rational::from_signeds(-5, 3))),
        (true, false)
    );
}

#[test]
fn worked_example_is_filtered() {
    let p = Problem::new(
        [1, 2, 3].map(Rational::from),
        [(2, 7), (3, 7), (6, 7)].map(|(n, d)| Rational::from_signeds(n, d)),
        [(1, 9), (4, 9), (8, 9)].map(|(n, d)| Rational::from_signeds(n, d)),
    )
    .unwrap();
    let (c, why) = p.counts_traced();
    assert_eq!(why, None);
    assert_eq!(c, p.counts_exact());
}

#[test]
fn near_degenerate_family_agrees_when_answered() {
    let n = instances(300);
    let answered: usize = (0..n)
        .into_par_iter()
        .map(|i| {
            let mut rng = ChaCha8Rng::seed_from_u64(4_000_000 + i as u64);
            let p = near_degenerate(&mut rng);
            let k_beta = match i % 20 {
                0 => Some(Rational::from(0u32)),
                10 => Some(Rational::from_signeds(7, 9)),
                _ => None,
            };
            usize::from(check(&p, k_beta).0)
        })
        .sum();
    eprintln!("near-degenerate: {n} instances, filter answered {answered}");
}

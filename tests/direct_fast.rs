//! The dyadic reconstruction of the direct problem's generic branch
//! (`gyrostat/direct/dyadic.rs`) against the rational-interval reconstruction it replaces:
//! every enclosure, midpoint residual, Lyapunov test and stability verdict must be the same
//! rational value (compared through the exact `Debug` form of every field), on random small
//! rational and `f64` instances and on near-degenerate ones (k near 0, k near a principal plane,
//! where the enclosures are ill-conditioned and retried at doubled precision).
//!
//! More instances: `DIRECT_FAST=500 cargo test --release --test direct_fast`.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::Rational;
use resultant_toolkit::gyrostat::direct::{DirectOptions, DirectProblem};

fn same(p: &DirectProblem, opts: &DirectOptions) -> usize {
    let fast = p.solve(opts);
    let exact = p.solve_rational_reconstruction(opts);
    match (fast, exact) {
        (Ok(f), Ok(e)) => {
            assert_eq!(f.count(), e.count(), "{p:?}");
            assert_eq!(f.projections_tried, e.projections_tried, "{p:?}");
            assert_eq!(
                format!("{:?}", f.equilibria),
                format!("{:?}", e.equilibria),
                "{p:?}"
            );
            f.count().unwrap_or(0)
        }
        (Err(f), Err(e)) => {
            assert_eq!(f, e, "{p:?}");
            0
        }
        (f, e) => panic!(
            "{p:?}: fast {:?}, exact {:?}",
            f.map(|s| s.count()),
            e.map(|s| s.count())
        ),
    }
}

fn problem(j: [Rational; 3], k: [Rational; 3]) -> DirectProblem {
    DirectProblem::from_rationals(j, k).unwrap()
}

#[test]
fn fast_equals_exact_on_random_instances() {
    let n: usize = std::env::var("DIRECT_FAST")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(24);
    let mut rng = ChaCha8Rng::seed_from_u64(71);
    let mut generic = 0;
    for i in 0..n {
        let mut j: Vec<i64> = (0..3).map(|_| rng.random_range(5..=40)).collect();
        j.sort();
        if j[0] == j[1] || j[1] == j[2] {
            continue;
        }
        let den = [3i64, 4, 7, 8, 10][i % 5];
        let jr = [0, 1, 2].map(|c| Rational::from_signeds(j[c], 10));
        let kr = [0, 1, 2].map(|_| Rational::from_signeds(rng.random_range(-20..=20), den));
        let digits = [17usize, 6, 40][i % 3];
        if same(&problem(jr, kr), &DirectOptions::for_digits(digits)) > 0 {
            generic += 1;
        }
        // f64 data taken at their exact (dyadic) values
        let mut jf: Vec<f64> = (0..3).map(|_| rng.random_range(0.5..3.0)).collect();
        jf.sort_by(f64::total_cmp);
        let kf: Vec<f64> = (0..3).map(|_| rng.random_range(-2.0..2.0)).collect();
        let p = DirectProblem::new(
            [0, 1, 2].map(|c| jf[c].into()),
            [0, 1, 2].map(|c| kf[c].into()),
        )
        .unwrap();
        same(&p, &DirectOptions::default());
    }
    assert!(generic > n / 2, "too few solved instances: {generic}");
}

#[test]
fn fast_equals_exact_near_degenerate_data() {
    let q = |s: &str| resultant_toolkit::exact::parse_number(s).unwrap();
    let j = || [q("1.1"), q("1.5"), q("1.9")];
    // k near 0 (the bifurcation point of the 24 axis equilibria), k near the principal plane
    // k3 = 0 (generic points close to eigenvector points), and a tiny k with one tiny component
    for k in [
        ["1e-6", "-2e-6", "1.5e-6"],
        ["0.3", "-0.2", "1e-12"],
        ["1e-9", "0.4", "-0.3"],
        ["3e-8", "-1e-8", "1e-20"],
    ] {
        let p = problem(j(), k.map(q));
        let n = same(&p, &DirectOptions::for_digits(17));
        assert!(n >= 8 && n.is_multiple_of(2), "{k:?}: {n}");
        same(&p, &DirectOptions::for_digits(60));
    }
}

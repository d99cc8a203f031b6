//! The resultant pipeline against the circle method on random exact instances, plus the
//! structural identities of PROBLEM.md section 1.

mod common;

use common::{meet, random_problem};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::Rational;
use resultant_toolkit::gyrostat::{Circle, Problem, Realises, SolveOptions};

/// Number of instances, overridable for the long run: `GYROSTAT_CROSS_CHECK=10000 cargo test
/// --release --test gyrostat_cross_check`.
fn instances() -> usize {
    std::env::var("GYROSTAT_CROSS_CHECK")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100)
}

#[test]
fn resultant_pipeline_agrees_with_the_circle_method() {
    let mut rng = ChaCha8Rng::seed_from_u64(20261213);
    let opts = SolveOptions {
        bits: 120,
        ..SolveOptions::default()
    };
    let tiny = resultant_toolkit::exact::parse_number("1e-25").unwrap();
    let mut histogram = [0usize; 5];
    for case in 0..instances() {
        let p = random_problem(&mut rng);
        let generic = p.generic_orientations(&opts);
        let (cb, cont_b) = p.circle_orientations(&opts);
        let (cm, cont_m) = p.mirror().circle_orientations(&opts);
        assert!(!cont_b && !cont_m, "case {case}: unexpected continuum");
        // same counts for b and for the mirror
        let gb = generic.iter().filter(|o| o.realises == Realises::B).count();
        let gm = generic
            .iter()
            .filter(|o| o.realises == Realises::Mirror)
            .count();
        assert_eq!(
            (gb, gm),
            (cb.len(), cm.len()),
            "case {case}: counts differ ({p:?})"
        );
        histogram[cb.len()] += 1;
        // every generic orientation has a circle twin with overlapping enclosures
        for g in &generic {
            let twins = if g.realises == Realises::B { &cb } else { &cm };
            let hits = twins
                .iter()
                .filter(|c| {
                    (0..3).all(|i| meet(&g.alpha[i], &c.alpha[i]) && meet(&g.gamma[i], &c.gamma[i]))
                })
                .count();
            assert_eq!(
                hits, 1,
                "case {case}: orientation without a unique circle twin"
            );
        }
        // the number of distinct real roots of R is the total
        assert_eq!(
            p.counts().real_roots,
            Some(cb.len() + cm.len()),
            "case {case}"
        );
        // Q_b Q_b' = R up to a constant
        let qb = Circle::new(&p).unwrap().quartic_in_y().to_primitive_zpoly();
        let qm = Circle::new(&p.mirror())
            .unwrap()
            .quartic_in_y()
            .to_primitive_zpoly();
        assert_eq!(
            qb.mul(&qm).primitive_part(),
            p.resultant().to_primitive_zpoly(),
            "case {case}: split"
        );
        for o in generic.iter().chain(&cb) {
            assert!(o.residual < tiny, "case {case}: residual");
        }
    }
    // at most 4 orientations for b, and the distribution is not degenerate
    assert!(
        histogram[1] == 0 && histogram[3] == 0,
        "odd counts: {histogram:?}"
    );
    assert!(histogram[2] > 0 && histogram[4] > 0, "{histogram:?}");
}

#[test]
fn sign_flips_of_a_are_symmetries() {
    // (a1, a2, a3) -> (s1 a1, s2 a2, s1 s2 a3) is a half-turn about a principal axis: the
    // orientation counts do not change.
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for _ in 0..40 {
        let p = random_problem(&mut rng);
        let c = p.counts();
        for (s1, s2) in [(-1i64, 1i64), (1, -1), (-1, -1)] {
            let a = p.a();
            let flipped = [
                &a[0] * Rational::from(s1),
                &a[1] * Rational::from(s2),
                &a[2] * Rational::from(s1 * s2),
            ];
            let q = Problem::new(p.moments().clone(), flipped, p.b().clone()).unwrap();
            let d = q.counts();
            assert_eq!(
                (c.orientations_b, c.orientations_mirror, c.real_roots),
                (d.orientations_b, d.orientations_mirror, d.real_roots)
            );
        }
    }
}

#[test]
fn leading_and_constant_coefficients_follow_the_closed_forms() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    for _ in 0..50 {
        let p = random_problem(&mut rng);
        let r = p.resultant();
        let [a1, a2, _] = p.a().clone();
        let [aa, _, ag] = p.b().clone();
        let sq = |x: Rational| &x * &x;
        let lc = sq(sq(p.j32())) * sq(&a1 * &a1 - &aa * &aa) * sq(&a2 * &a2 - &ag * &ag);
        let c0 = sq(&a1 * &a1 - &ag * &ag) * sq(&a2 * &a2 - &aa * &aa);
        assert_eq!(r.coeff(8), lc);
        assert_eq!(r.coeff(0), c0);
    }
}

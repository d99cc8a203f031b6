//! The resultant pipeline against the circle method on random exact instances, plus the
//! structural identities of PROBLEM.md section 1.

mod common;

use common::{meet, random_problem};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use resultant_toolkit::exact::Rational;
use resultant_toolkit::gyrostat::{Branch, Circle, Problem, Realises, SolveOptions};

/// Number of instances: 10,000 by default (the cross-check), overridable with
/// `GYROSTAT_CROSS_CHECK=N cargo test --release --test gyrostat_cross_check`.
fn instances() -> usize {
    std::env::var("GYROSTAT_CROSS_CHECK")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000)
}

/// `true` if every component of the frame enclosures of `o` is narrower than `w`.
fn narrow(o: &resultant_toolkit::gyrostat::Orientation, w: &Rational) -> bool {
    o.alpha.iter().chain(&o.gamma).all(|c| c.width() < *w)
}

/// One instance both ways; returns the number of orientations for `b`.
fn cross_check_one(case: usize, p: &Problem, bits: u64) -> Result<usize, ()> {
    let opts = SolveOptions {
        bits,
        ..SolveOptions::default()
    };
    // "agreeing to 1e-30": twins' enclosures meet and each is narrower than 5e-31, so any
    // two points of them are within 1e-30
    let half = resultant_toolkit::exact::parse_number("5e-31").unwrap();
    let tiny = resultant_toolkit::exact::parse_number("1e-30").unwrap();
    // the resultant side: the generic pipeline, plus the special groups 1-4 solved exactly
    // where the input allows them (random_unit permutes one stereographic vector, so
    // coincidences +-a_i = a_alpha or a_gamma do occur, about 1 in 2000 instances)
    let special_possible = (0..3).any(|i| {
        let ai2 = &p.a()[i] * &p.a()[i];
        ai2 == &p.b()[0] * &p.b()[0] || ai2 == &p.b()[2] * &p.b()[2]
    });
    let mut generic = p.generic_orientations(&opts);
    let (special, cont_s) = p.special_orientations(&opts);
    assert!(!cont_s, "case {case}");
    assert!(special.is_empty() || special_possible, "case {case}");
    if special_possible {
        // there the generic pipeline also leaves some group-5 roots to the circle method
        // (both x^2 coefficients vanish): compare the full answer
        generic = p.orientations(&opts).0;
    } else {
        generic.extend(special);
    }
    let (cb, cont_b) = p.circle_orientations(&opts);
    let (cm, cont_m) = p.mirror().circle_orientations(&opts);
    if generic
        .iter()
        .chain(&cb)
        .chain(&cm)
        .any(|o| !narrow(o, &half))
    {
        return Err(()); // ask for more bits (ill-conditioned root)
    }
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
    // labels: special ones only where the input allows them, and then the same on both sides
    if !special_possible {
        assert!(
            generic.iter().all(|o| o.branch == Branch::Generic),
            "case {case}"
        );
        assert!(
            cb.iter().chain(&cm).all(|o| o.branch == Branch::Circle),
            "case {case}"
        );
    }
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
        let twin = twins
            .iter()
            .find(|c| (0..3).all(|i| meet(&g.alpha[i], &c.alpha[i])))
            .unwrap();
        if g.branch.is_special() {
            assert_eq!(g.branch, twin.branch, "case {case}: labels agree");
        }
    }
    if special_possible {
        // R has spurious roots there (docs/theory.md, special branches): the counts of
        // orientations are compared, the root count of R is not the total
        let counts = p.counts();
        assert_eq!(
            (counts.orientations_b, counts.orientations_mirror),
            (cb.len(), cm.len()),
            "case {case}"
        );
        for o in generic.iter().chain(&cb).chain(&cm) {
            assert!(o.residual < tiny, "case {case}: residual");
        }
        return Ok(cb.len());
    }
    // the certified counts: distinct real roots of R = the total, orientation counts equal
    let counts = p.counts();
    assert_eq!(
        (
            counts.real_roots,
            counts.orientations_b,
            counts.orientations_mirror
        ),
        (Some(cb.len() + cm.len()), cb.len(), cm.len()),
        "case {case}"
    );
    // Q_b Q_b' = R up to a constant
    let qb = Circle::new(p).unwrap().quartic_in_y().to_primitive_zpoly();
    let qm = Circle::new(&p.mirror())
        .unwrap()
        .quartic_in_y()
        .to_primitive_zpoly();
    assert_eq!(
        qb.mul(&qm).primitive_part(),
        p.resultant().to_primitive_zpoly(),
        "case {case}: split"
    );
    for o in generic.iter().chain(&cb).chain(&cm) {
        assert!(o.residual < tiny, "case {case}: residual");
    }
    Ok(cb.len())
}

#[test]
fn resultant_pipeline_agrees_with_the_circle_method() {
    // instances drawn in sequence (reproducible), checked in parallel
    let mut rng = ChaCha8Rng::seed_from_u64(20261213);
    let problems: Vec<Problem> = (0..instances()).map(|_| random_problem(&mut rng)).collect();
    let start = std::time::Instant::now();
    let counts: Vec<usize> = problems
        .par_iter()
        .enumerate()
        .map(|(case, p)| {
            cross_check_one(case, p, 120)
                .or_else(|_| cross_check_one(case, p, 240))
                .or_else(|_| cross_check_one(case, p, 480))
                .unwrap_or_else(|_| panic!("case {case}: enclosures not below 5e-31 at 480 bits"))
        })
        .collect();
    let mut histogram = [0usize; 5];
    for n in counts {
        histogram[n] += 1;
    }
    eprintln!(
        "{} instances in {:.1} s; orientations for b 0..4: {histogram:?}",
        problems.len(),
        start.elapsed().as_secs_f64()
    );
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

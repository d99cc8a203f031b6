//! Counts of the real roots of `R` in `y`-intervals and in the corrected region of condition
//! (4), against independent computations: the isolating intervals of the exact root isolation,
//! additivity over a partition of the line, and (for square-free `R`) the statement that every
//! real root lies in the region.

mod common;

use common::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::Rational;
use resultant_toolkit::roots::{isolate_real_roots, Bound, Interval, IsolationMethod};

#[test]
fn interval_counts_match_the_isolating_intervals_and_add_up() {
    let mut rng = ChaCha8Rng::seed_from_u64(404);
    for case in 0..60 {
        let p = random_problem(&mut rng);
        let total = p.counts().real_roots.unwrap();
        assert_eq!(p.real_roots_in(&Interval::real_line()), Some(total));
        let rsf = p.resultant().to_primitive_zpoly().squarefree_part();
        let cells = isolate_real_roots(&rsf, IsolationMethod::Sturm).unwrap();
        assert_eq!(cells.len(), total);
        // a cut point c strictly between isolating cells: (-inf, c) and [c, inf) split the roots
        let cut = Rational::from_signeds(rng.random_range(-40i64..=40), rng.random_range(1i64..=7));
        let below = Interval::new(Bound::Unbounded, Bound::Open(cut.clone())).unwrap();
        let above = Interval::new(Bound::Closed(cut.clone()), Bound::Unbounded).unwrap();
        let (nb, na) = (
            p.real_roots_in(&below).unwrap(),
            p.real_roots_in(&above).unwrap(),
        );
        assert_eq!(nb + na, total, "case {case}: additivity");
        // independent: cells entirely below the cut are roots below it; a cell containing the
        // cut is refined until it no longer does (the cut is rational, a root there is exact)
        let mut expect_below = 0;
        let on_cut = rsf.sign_at(&cut) == 0;
        for mut cell in cells {
            let holds_cut =
                |c: &resultant_toolkit::roots::RootInterval| c.lo() <= cut && cut <= c.hi();
            let mut bits = 16;
            while !on_cut && holds_cut(&cell) && bits < 1 << 14 {
                cell.refine(&rsf, bits).unwrap();
                bits *= 2;
            }
            if on_cut && holds_cut(&cell) {
                continue; // the root is the cut itself: in [cut, inf)
            }
            assert!(
                !holds_cut(&cell) || cell.lo() == cell.hi(),
                "case {case}: refinement"
            );
            if cell.hi() <= cut {
                expect_below += 1;
            }
        }
        assert_eq!(nb, expect_below, "case {case}: roots below {cut}");
    }
}

#[test]
fn every_root_of_a_squarefree_r_satisfies_condition_4() {
    let mut rng = ChaCha8Rng::seed_from_u64(405);
    for case in 0..60 {
        let p = random_problem(&mut rng);
        let rz = p.resultant().to_primitive_zpoly();
        if rz.squarefree_part().degree() == rz.degree() {
            assert_eq!(
                p.real_roots_in_condition4(),
                p.counts().real_roots,
                "case {case}"
            );
        }
    }
}

#[test]
fn condition_4_discriminant_matches_the_closed_form_for_unit_inputs() {
    // D(y) = 4 J21^2 a_gamma^2 y^2 (c y^2 + 2 a1 a2 y + a1^2 + a3^2 - a_gamma^2)
    let mut rng = ChaCha8Rng::seed_from_u64(406);
    for _ in 0..20 {
        let p = random_problem(&mut rng);
        let [a1, a2, a3] = p.a().clone();
        let ag = p.b()[2].clone();
        let j21 = p.j21();
        let c = &a2 * &a2 + &a3 * &a3 - &ag * &ag;
        let k = Rational::from(4u32) * &j21 * &j21 * &ag * &ag;
        let q = resultant_toolkit::poly::QPoly::new(vec![
            Rational::from(0u32),
            Rational::from(0u32),
            &k * (&a1 * &a1 + &a3 * &a3 - &ag * &ag),
            &k * Rational::from(2u32) * &a1 * &a2,
            &k * c,
        ]);
        assert_eq!(p.condition4_discriminant(), q);
    }
}

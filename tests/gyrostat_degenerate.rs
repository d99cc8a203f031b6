//! Degenerate cases of the resultant pipeline, on instances built for them exactly:
//! two roots of `R` about 1e-18 apart, a real double root of `R` whose common `x*` is
//! non-real (not an orientation), and a real double root that is an orientation (twice).

mod common;

use common::{check_against_circle, circle_point, random_moments, random_unit};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::{parse_number, Rational, RationalInterval};
use resultant_toolkit::gyrostat::{Circle, Problem, ReducedSystem, RootKind, SolveOptions};
use resultant_toolkit::poly::{QPoly, UPoly};
use resultant_toolkit::resultant::sylvester_resultant;
use resultant_toolkit::roots::{
    count_distinct_real_roots, count_real_roots, isolate_real_roots, Interval, IsolationMethod,
};

fn opts() -> SolveOptions {
    SolveOptions {
        bits: 100,
        ..SolveOptions::default()
    }
}

fn r(n: i64) -> Rational {
    Rational::from(n)
}

/// `P_i(t) = N_alpha,i(t) N_gamma,i(t)`: the circle quartic is `g = sum_i J_i P_i`, linear in
/// the moments (the numerators do not depend on `J`).
fn circle_parts(a: &[Rational; 3], b: &[Rational; 3]) -> ([QPoly; 3], [[QPoly; 3]; 3]) {
    let c = Circle::new(&Problem::new([r(1), r(2), r(3)], a.clone(), b.clone()).unwrap()).unwrap();
    let n = c.numerators_ref().clone();
    ([0, 1, 2].map(|i| n[0][i].mul(&n[2][i])), n)
}

fn dist(u: &RationalInterval, v: &RationalInterval) -> Rational {
    let d = u.midpoint() - v.midpoint();
    if d < 0u32 {
        -d
    } else {
        d
    }
}

#[test]
fn two_roots_about_1e_18_apart_are_separated_exactly() {
    // family J = (1, s, 3): the circle quartic g(t; s) = P1 + s P2 + 3 P3; its discriminant in
    // t is a polynomial in s whose real roots s0 in (1, 3) are where two roots of g (and so two
    // roots y of Q_b | R) merge. At a rational s within 2^-120 of s0, on the side where the
    // merging roots are real, they are about sqrt(2^-120) ~ 1e-18 apart.
    let mut rng = ChaCha8Rng::seed_from_u64(41);
    let mut done = 0;
    for _attempt in 0..40 {
        if done == 2 {
            break;
        }
        let (a, b) = (random_unit(&mut rng), random_unit(&mut rng));
        let (p, _) = circle_parts(&a, &b);
        let g: UPoly<QPoly> = UPoly::new(
            (0..=4)
                .map(|k| QPoly::new(vec![p[0].coeff(k) + r(3) * p[2].coeff(k), p[1].coeff(k)]))
                .collect(),
        );
        let disc = sylvester_resultant(&g, 4, &g.derivative(), 3).unwrap();
        let dz = disc.to_primitive_zpoly().squarefree_part();
        if dz.degree().unwrap_or(0) == 0 {
            continue;
        }
        for mut cell in isolate_real_roots(&dz, IsolationMethod::Descartes).unwrap() {
            if done == 2 || cell.lo() <= r(1) || cell.hi() >= r(3) {
                continue;
            }
            cell.refine(&dz, 140).unwrap();
            let eps = Rational::from_signeds(1i64, 1i64)
                / Rational::from(malachite::Natural::from(1u32) << 120u64);
            let sides = [cell.lo() - &eps, cell.hi() + &eps];
            let count = |s: &Rational| {
                let q = Problem::new([r(1), s.clone(), r(3)], a.clone(), b.clone()).unwrap();
                let gq = Circle::new(&q).unwrap().quartic().to_primitive_zpoly();
                (count_distinct_real_roots(&gq.squarefree_part()).unwrap(), q)
            };
            let (n0, q0) = count(&sides[0]);
            let (n1, q1) = count(&sides[1]);
            if n0 == n1 {
                continue; // two complex pairs merging: no close real roots
            }
            let q = if n0 > n1 { q0 } else { q1 };
            check_against_circle(&q, &opts(), "close roots");
            // the two close orientations: realising b, y within 1e-14 of each other
            let (list, _) = q.orientations(&opts());
            let mut found = false;
            for (i, u) in list.iter().enumerate() {
                for v in &list[i + 1..] {
                    let (Some(yu), Some(yv)) = (&u.y, &v.y) else {
                        continue;
                    };
                    let d = dist(yu, yv);
                    if d < parse_number("1e-14").unwrap() {
                        found = true;
                        assert!(d > parse_number("1e-24").unwrap(), "split {d}");
                        // disjoint enclosures of y, and of the frames
                        assert!(yu.hi < yv.lo || yv.hi < yu.lo, "y enclosures overlap");
                        assert!(!common::same_frame(u, v), "frame enclosures overlap");
                        assert_eq!(u.realises, v.realises);
                        assert_eq!((u.multiplicity, v.multiplicity), (1, 1));
                        for o in [u, v] {
                            assert!(o.residual < parse_number("1e-25").unwrap());
                        }
                    }
                }
            }
            assert!(found, "no pair of close roots at s = {:?}", q.moments()[1]);
            // R has distinct real roots there: as many as both circles together
            let rz = q.resultant().to_primitive_zpoly();
            let (cb, _) = q.circle_orientations(&opts());
            let (cm, _) = q.mirror().circle_orientations(&opts());
            assert_eq!(
                count_distinct_real_roots(&rz.squarefree_part()).unwrap(),
                cb.len() + cm.len()
            );
            assert!(rz.is_squarefree());
            done += 1;
        }
    }
    assert_eq!(done, 2, "two instances with close roots");
}

/// The real roots of `h = A1 C2 - A2 C1` for `a3 = 0`, each with the exact sign of `A2` there.
///
/// With `a3 = 0` both `B1` and `B2` vanish: `F1 = A1 x^2 + C1`, `F2 = A2 x^2 + a_alpha^2`, so
/// `R = h^2` (every root double) and at a root `y*` of `h` the two quadratics are proportional
/// with common roots `x^2 = -a_alpha^2 / A2(y*)`: two real `x*` if `A2(y*) < 0`, a non-real
/// pair `x = +-i r` if `A2(y*) > 0`. For exactly unit `a`, `b` the latter needs `a_beta = 0`:
/// at `x = i r` the components `alpha3`, `gamma3` are purely imaginary and `alpha1, alpha2,
/// gamma1, gamma2` real, so `a.beta = det[a, gamma, alpha]` is purely imaginary, while
/// `(a.beta)^2 = 1 - a_alpha^2 - a_gamma^2 = a_beta^2 >= 0` (the bilinear identity holds for
/// complex orthonormal frames too). (A generic instance -- `a3 != 0`, `R` not a square -- with the same
/// degeneracy lies on a codimension-1 set; on rational data it needs `y*` rational on an
/// algebraic curve: the circle quartic is linear in `J`, but `g = 0 mod (y* N_gamma1 -
/// N_gamma2)` only has the isotropic solution `J = (1, 1, 1)` unless a further polynomial
/// condition on `y*` holds, so we use the exact structural family.)
fn roots_with_sign_of_a2(p: &Problem) -> Vec<(RationalInterval, i32)> {
    let sys = p.system();
    let [c1, _, a1] = ReducedSystem::coefficients(&sys.f1);
    let [c2, _, a2] = ReducedSystem::coefficients(&sys.f2);
    let h = a1.mul(&c2).sub(&a2.mul(&c1));
    let hz = h.to_primitive_zpoly();
    assert_eq!(
        hz.mul(&hz).primitive_part(),
        p.resultant().to_primitive_zpoly(),
        "R = h^2"
    );
    let a2z = a2.to_primitive_zpoly();
    let mut out = Vec::new();
    for mut cell in isolate_real_roots(&hz.squarefree_part(), IsolationMethod::Descartes).unwrap() {
        // skip a common root of h and A2 (exact: a gcd with a root on the cell); otherwise
        // refine until A2 has no root on the closed cell, then its sign there is exact
        let common = hz.squarefree_part().gcd(&a2z);
        if common.degree().unwrap_or(0) > 0
            && count_real_roots(&common, &Interval::closed(cell.lo(), cell.hi()).unwrap()).unwrap()
                > 0
        {
            continue;
        }
        let mut bits = 16;
        loop {
            let iv = Interval::closed(cell.lo(), cell.hi()).unwrap();
            if count_real_roots(&a2z, &iv).unwrap() == 0 {
                break;
            }
            bits *= 2;
            cell.refine(&hz.squarefree_part(), bits).unwrap();
        }
        // (the QPoly itself: to_primitive_zpoly normalises the sign of the leading coefficient)
        let v = a2.eval(&cell.lo());
        let sign = if v > 0u32 { 1 } else { -1 };
        out.push((RationalInterval::new(cell.lo(), cell.hi()), sign));
    }
    out
}

/// Instances `a = (c, s, 0)` with random `J` and `b` (with `a_beta = 0` when a non-real pair
/// is wanted, see above), until one has a root of `h` with `A2 > 0` (`want_positive`) or
/// `A2 < 0`.
fn a3_zero_instance(rng: &mut ChaCha8Rng, want_positive: bool) -> (Problem, RationalInterval) {
    for _ in 0..3000 {
        let (c, s) = circle_point(rng);
        // a non-real pair needs |a.u1| < |a_gamma| and |a.u2| < |a_alpha| for two unit
        // directions u1, u2 of the a-plane (see the derivation above): a small a_beta helps,
        // so the smallest component of the random b is put there
        let (bc, bs) = circle_point(rng);
        let b = if want_positive {
            [bc, r(0), bs]
        } else {
            random_unit(rng)
        };
        let p = Problem::new(random_moments(rng), [c, s, r(0)], b).unwrap();
        for (y, sign) in roots_with_sign_of_a2(&p) {
            if (sign > 0) == want_positive {
                return (p, y);
            }
        }
    }
    panic!("no instance found");
}

fn meets(u: &RationalInterval, v: &RationalInterval) -> bool {
    !(u.hi < v.lo || v.hi < u.lo)
}

/// `true` iff the closed intervals share a root of `R` (decided exactly by Sturm counting on
/// their intersection): two isolating intervals of the same root.
fn same_root(p: &Problem, u: &RationalInterval, v: &RationalInterval) -> bool {
    let lo = if u.lo > v.lo { &u.lo } else { &v.lo };
    let hi = if u.hi < v.hi { &u.hi } else { &v.hi };
    if lo > hi {
        return false;
    }
    let rsf = p.resultant().to_primitive_zpoly().squarefree_part();
    count_real_roots(&rsf, &Interval::closed(lo.clone(), hi.clone()).unwrap()).unwrap() > 0
}

#[test]
fn real_double_root_with_non_real_common_x_is_not_an_orientation() {
    let mut rng = ChaCha8Rng::seed_from_u64(42);
    for case in 0..4 {
        let (p, y) = a3_zero_instance(&mut rng, true);
        let (generic, report) = p.resultant_pipeline(&opts());
        let entry: Vec<_> = report.iter().filter(|e| same_root(&p, &e.y, &y)).collect();
        assert_eq!(entry.len(), 1, "case {case}: {report:?}");
        // R = h^2: the multiplicity is twice the one in h (found exactly by Sturm counts on
        // the square-free factors of h)
        let sys = p.system();
        let [c1, _, a1] = ReducedSystem::coefficients(&sys.f1);
        let [c2, _, a2] = ReducedSystem::coefficients(&sys.f2);
        let hz = a1.mul(&c2).sub(&a2.mul(&c1)).to_primitive_zpoly();
        let cell = Interval::closed(y.lo.clone(), y.hi.clone()).unwrap();
        let m_h = hz
            .squarefree_decomposition()
            .iter()
            .position(|f| f.degree().unwrap_or(0) > 0 && count_real_roots(f, &cell).unwrap() > 0)
            .unwrap()
            + 1;
        assert_eq!(entry[0].multiplicity, 2 * m_h, "case {case}: R = h^2");
        match &entry[0].kind {
            RootKind::Spurious(reason) => {
                assert!(reason.contains("non-real"), "case {case}: {reason}")
            }
            k => panic!("case {case}: {k:?}"),
        }
        // no orientation of the answer has this y, and the counts agree with the circle method
        let (list, _) = p.orientations(&opts());
        assert!(list
            .iter()
            .all(|o| o.y.as_ref().is_none_or(|oy| !same_root(&p, oy, &y))));
        assert!(generic.len() < 2 * report.len(), "case {case}");
        // the root lies outside the corrected region of condition (4) (disc_x F1 < 0 there):
        // the count inside the region is below the number of distinct real roots
        let inside = p.real_roots_in_condition4().unwrap();
        assert!(
            inside < p.counts().real_roots.unwrap(),
            "case {case}: condition (4) must exclude the root with non-real x*"
        );
        check_against_circle(&p, &opts(), &format!("non-real x*, case {case}"));
    }
}

#[test]
fn real_double_root_that_is_an_orientation_reports_its_multiplicity() {
    // A2(y*) < 0: the common quadratic has two real roots x = +-sqrt(-a_alpha^2/A2): two
    // orientations at the double root, one realising b and one the mirror (a.beta changes
    // sign with x). With a_beta = 0 (gyrostat_branches.rs) every root of R is double and
    // realises both.
    let mut rng = ChaCha8Rng::seed_from_u64(43);
    for case in 0..4 {
        let (p, y) = a3_zero_instance(&mut rng, false);
        let (generic, report) = p.resultant_pipeline(&opts());
        let entry: Vec<_> = report.iter().filter(|e| same_root(&p, &e.y, &y)).collect();
        assert_eq!(entry.len(), 1, "case {case}: {report:?}");
        assert_eq!(entry[0].multiplicity, 2);
        assert_eq!(entry[0].kind, RootKind::Orientations(2), "case {case}");
        let at: Vec<_> = generic
            .iter()
            .filter(|o| same_root(&p, o.y.as_ref().unwrap(), &y))
            .collect();
        assert_eq!(at.len(), 2, "case {case}");
        assert!(at.iter().all(|o| o.multiplicity == 2));
        let mut pointings: Vec<_> = at.iter().map(|o| o.realises.as_str()).collect();
        pointings.sort();
        assert_eq!(pointings, ["b", "mirror"], "case {case}");
        // the two x are opposite: x = +-sqrt(-a_alpha^2/A2(y*))
        let (x0, x1) = (at[0].x.clone().unwrap(), at[1].x.clone().unwrap());
        assert!(meets(&x0, &x1.neg()) && !meets(&x0, &x1));
        check_against_circle(&p, &opts(), &format!("real double root, case {case}"));
    }
}

//! Special branches and degenerate cases: every family is solved by the resultant pipeline and
//! by the circle method, and the two must agree.

mod common;

use common::{circle_point, random_moments, random_unit};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::{parse_number, Rational};
use resultant_toolkit::gyrostat::{Problem, Realises, RootKind, SolveOptions};

fn opts() -> SolveOptions {
    SolveOptions {
        bits: 100,
        ..SolveOptions::default()
    }
}

fn check_against_circle(p: &Problem, label: &str) {
    common::check_against_circle(p, &opts(), label);
}

#[test]
fn a3_zero_gives_two_orientations_per_root() {
    // a = (c, s, 0): the first subresultant vanishes identically
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for case in 0..15 {
        let (c, s) = circle_point(&mut rng);
        let p = Problem::new(
            random_moments(&mut rng),
            [c, s, Rational::from(0u32)],
            random_unit(&mut rng),
        )
        .unwrap();
        let (generic, report) = p.resultant_pipeline(&opts());
        let (cb, _) = p.circle_orientations(&opts());
        let (cm, _) = p.mirror().circle_orientations(&opts());
        assert_eq!(generic.len(), cb.len() + cm.len(), "case {case}");
        for r in &report {
            assert!(
                matches!(r.kind, RootKind::Orientations(2) | RootKind::Spurious(_)),
                "case {case}: {r:?}"
            );
        }
        check_against_circle(&p, &format!("a3 = 0, case {case}"));
    }
}

#[test]
fn a_beta_zero_makes_r_a_square_with_double_roots_realising_both() {
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    for case in 0..15 {
        let (c, s) = circle_point(&mut rng);
        let p = Problem::new(
            random_moments(&mut rng),
            random_unit(&mut rng),
            [c, Rational::from(0u32), s],
        )
        .unwrap();
        let rz = p.resultant().to_primitive_zpoly();
        let parts = rz.squarefree_decomposition();
        assert!(
            parts.len() >= 2 && parts[0].degree().unwrap_or(0) == 0,
            "case {case}: R is a perfect square"
        );
        let (generic, _) = p.resultant_pipeline(&opts());
        assert!(
            generic
                .iter()
                .all(|o| o.realises == Realises::Both && o.multiplicity == 2),
            "case {case}"
        );
        check_against_circle(&p, &format!("a_beta = 0, case {case}"));
    }
}

#[test]
fn special_branches_plus_minus_ai_equal_a_alpha_or_a_gamma() {
    // b built so that a_alpha = +-a_i or a_gamma = +-a_i: b = (+-a_i, rest) with the other two
    // components a rational rotation of the remaining components of a
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut spurious_seen = 0;
    for case in 0..60 {
        let a = random_unit(&mut rng);
        let i = case % 3;
        let sign = if case % 2 == 0 { 1i64 } else { -1 };
        let rest: Vec<Rational> = (0..3).filter(|&k| k != i).map(|k| a[k].clone()).collect();
        let (c, s) = circle_point(&mut rng);
        let u = &c * &rest[0] - &s * &rest[1];
        let w = &s * &rest[0] + &c * &rest[1];
        let ai = &a[i] * Rational::from(sign);
        let b = if (case / 3) % 2 == 0 {
            [ai, u, w]
        } else {
            [u, w, ai]
        };
        if b.iter().any(|x| *x == 0u32) {
            continue;
        }
        let p = Problem::new(random_moments(&mut rng), a, b).unwrap();
        let (_, report) = p.resultant_pipeline(&opts());
        spurious_seen += report
            .iter()
            .filter(|r| matches!(r.kind, RootKind::Spurious(_)))
            .count();
        check_against_circle(&p, &format!("special, case {case}"));
    }
    assert!(
        spurious_seen > 0,
        "the special families produce spurious roots of R"
    );
}

#[test]
fn principal_axis_and_antiparallel_inputs() {
    let q = |s: &str| parse_number(s).unwrap();
    let j = [q("1"), q("2"), q("3")];
    for (a, b) in [
        (["0", "0", "1"], ["0", "1", "0"]),
        (["1", "0", "0"], ["1/9", "4/9", "8/9"]),
        (["2/7", "3/7", "6/7"], ["-2/7", "-3/7", "-6/7"]),
        (["2/7", "3/7", "6/7"], ["2/7", "3/7", "6/7"]),
        (["2/7", "3/7", "6/7"], ["0", "3/5", "4/5"]),
        (["2/7", "3/7", "6/7"], ["3/5", "4/5", "0"]),
    ] {
        let p = Problem::new(j.clone(), a.map(q), b.map(q)).unwrap();
        check_against_circle(&p, &format!("{a:?} -> {b:?}"));
    }
}

#[test]
fn near_degenerate_moments_and_huge_moments() {
    let q = |s: &str| parse_number(s).unwrap();
    let a = ["2/7", "3/7", "6/7"].map(q);
    let b = ["1/9", "4/9", "8/9"].map(q);
    for j in [
        ["1", "1.000000001", "2"],
        ["1", "1.999999999", "2"],
        ["1e12", "2e12", "3e12"],
    ] {
        let p = Problem::new(j.map(q), a.clone(), b.clone()).unwrap();
        check_against_circle(&p, &format!("J = {j:?}"));
    }
    // scaling J does not change the equilibria
    let small = Problem::new(["1", "2", "3"].map(q), a.clone(), b.clone())
        .unwrap()
        .counts();
    let big = Problem::new(["1e12", "2e12", "3e12"].map(q), a, b)
        .unwrap()
        .counts();
    assert_eq!(
        (small.orientations_b, small.orientations_mirror),
        (big.orientations_b, big.orientations_mirror)
    );
}

fn axis_contained(
    v: &[resultant_toolkit::exact::RationalInterval; 3],
    i: usize,
    sign: i64,
) -> bool {
    (0..3).all(|k| v[k].contains(&Rational::from(if k == i { sign } else { 0 })))
}

#[test]
fn statement_1_holds_for_b_itself() {
    // +-a_i = a_alpha (resp. a_gamma) => an orientation realising b with the i-th principal axis
    // along alpha (resp. gamma)
    let mut rng = ChaCha8Rng::seed_from_u64(6);
    for case in 0..24 {
        let a = random_unit(&mut rng);
        let i = case % 3;
        let sign = if (case / 3) % 2 == 0 { 1i64 } else { -1 };
        let along_alpha = (case / 6) % 2 == 0;
        let rest: Vec<Rational> = (0..3).filter(|&k| k != i).map(|k| a[k].clone()).collect();
        let (c, s) = circle_point(&mut rng);
        let u = &c * &rest[0] - &s * &rest[1];
        let w = &s * &rest[0] + &c * &rest[1];
        let ai = &a[i] * Rational::from(sign);
        let b = if along_alpha { [ai, u, w] } else { [u, w, ai] };
        let p = Problem::new(random_moments(&mut rng), a, b).unwrap();
        let (list, _) = p.orientations(&opts());
        let found = list.iter().any(|o| {
            o.realises != Realises::Mirror
                && if along_alpha {
                    axis_contained(&o.alpha, i, sign)
                } else {
                    axis_contained(&o.gamma, i, sign)
                }
        });
        assert!(
            found,
            "case {case}: no orientation with axis {i} along {}",
            if along_alpha { "alpha" } else { "gamma" }
        );
    }
}

#[test]
fn statement_2_axis_aligned_orientation_realises_b_for_one_sign_of_a_beta() {
    // a_alpha = s a_i, a_gamma = s1 a_j: the orientation alpha = s e_i, gamma = s1 e_j has
    // beta = gamma x alpha = +-e_k and a.beta = +-a_k; it realises b only when a_beta has
    // that sign, and the mirror otherwise.
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    for case in 0..12 {
        let a = random_unit(&mut rng);
        let (i, j) = [(0, 1), (1, 2), (2, 0), (1, 0), (2, 1), (0, 2)][case % 6];
        let k = 3 - i - j;
        let (s, s1) = if case < 6 { (1i64, 1i64) } else { (-1, 1) };
        let mut e_i = [0i64; 3];
        e_i[i] = s;
        let mut e_j = [0i64; 3];
        e_j[j] = s1;
        // beta = gamma x alpha for gamma = s1 e_j, alpha = s e_i
        let beta_k = {
            let g = e_j;
            let al = e_i;
            let cr = [
                g[1] * al[2] - g[2] * al[1],
                g[2] * al[0] - g[0] * al[2],
                g[0] * al[1] - g[1] * al[0],
            ];
            cr[k]
        };
        let a_dot_beta = &a[k] * Rational::from(beta_k);
        for b_sign in [1i64, -1] {
            let b = [
                &a[i] * Rational::from(s),
                &a[k] * Rational::from(b_sign),
                &a[j] * Rational::from(s1),
            ];
            let p = Problem::new(random_moments(&mut rng), a.clone(), b.clone()).unwrap();
            let (list, _) = p.orientations(&opts());
            let hit: Vec<_> = list
                .iter()
                .filter(|o| axis_contained(&o.alpha, i, s) && axis_contained(&o.gamma, j, s1))
                .collect();
            assert_eq!(
                hit.len(),
                1,
                "case {case}: exactly one axis-aligned orientation"
            );
            let expect = if a_dot_beta == b[1] {
                Realises::B
            } else {
                Realises::Mirror
            };
            assert_eq!(hit[0].realises, expect, "case {case}, a_beta sign {b_sign}");
        }
    }
}

#[test]
fn symmetric_moments_swap_the_roles_of_x_and_y() {
    // With J21 = J32 (J2 = (J1 + J3)/2), the substitution x <-> y, a1 <-> a3,
    // a_alpha <-> a_gamma maps F1 to F2 and back: the x* of one problem are the y* of the other.
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let mut compared = 0;
    for case in 0..20 {
        let j1 = Rational::from(rng.random_range(1i64..=10));
        let j3 = &j1 + Rational::from(rng.random_range(1i64..=10));
        let j2 = (&j1 + &j3) / Rational::from(2u32);
        let a = random_unit(&mut rng);
        let b = random_unit(&mut rng);
        let p = Problem::new([j1.clone(), j2.clone(), j3.clone()], a.clone(), b.clone()).unwrap();
        let swapped_a = [a[2].clone(), a[1].clone(), a[0].clone()];
        let swapped_b = [b[2].clone(), b[1].clone(), b[0].clone()];
        let q = Problem::new([j1, j2, j3], swapped_a, swapped_b).unwrap();
        let mut xs: Vec<_> = p
            .generic_orientations(&opts())
            .into_iter()
            .map(|o| o.x.unwrap())
            .collect();
        let mut ys: Vec<_> = q
            .generic_orientations(&opts())
            .into_iter()
            .map(|o| o.y.unwrap())
            .collect();
        xs.sort_by(|u, v| u.lo.cmp(&v.lo));
        ys.sort_by(|u, v| u.lo.cmp(&v.lo));
        assert_eq!(xs.len(), ys.len(), "case {case}");
        for (x, y) in xs.iter().zip(&ys) {
            assert!(common::meet(x, y), "case {case}");
        }
        compared += xs.len();
    }
    assert!(compared > 20);
}

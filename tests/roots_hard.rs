//! Hard families: Wilkinson, perturbed Wilkinson, Mignotte, Chebyshev, multiple roots,
//! degree 100 with 2000-bit coefficients; planted truths and two isolation methods.

mod roots_common;
use roots_common::*;

use proptest::prelude::*;
use resultant_toolkit::exact::{Integer, Rational};
use resultant_toolkit::poly::{Ring, ZPoly};
use resultant_toolkit::roots::*;

/// Runs every counter and both isolations, checks they agree with `truth` and with each other
/// (the i-th intervals of the two methods intersect), and returns the Descartes intervals.
fn all_methods(p: &ZPoly, truth: usize, with_sturm_chain: bool) -> Vec<RootInterval> {
    let a = isolate_real_roots(p, IsolationMethod::Descartes).unwrap();
    let b = isolate_real_roots(p, IsolationMethod::Sturm).unwrap();
    assert_eq!(a.len(), truth, "Descartes/VCA");
    assert_eq!(b.len(), truth, "Sturm bisection");
    if with_sturm_chain {
        assert_eq!(
            count_real_roots(p, &Interval::real_line()).unwrap(),
            truth,
            "Sturm count"
        );
        assert_eq!(
            sturm_habicht_count(p).unwrap(),
            truth,
            "Sturm-Habicht count"
        );
    }
    for w in a.windows(2) {
        assert!(
            w[0].hi() <= w[1].lo(),
            "Descartes intervals increasing and disjoint"
        );
        assert!(!(w[0].hi() == w[1].lo() && w[0].is_exact() && w[1].is_exact()));
    }
    for w in b.windows(2) {
        assert!(
            w[0].hi() <= w[1].lo(),
            "Sturm intervals increasing and disjoint"
        );
    }
    for (x, y) in a.iter().zip(&b) {
        // closed intervals of the same root intersect
        assert!(x.lo() <= y.hi() && y.lo() <= x.hi(), "{x:?} vs {y:?}");
    }
    a
}

#[test]
fn wilkinson_20() {
    let p = wilkinson(20);
    let r = all_methods(&p, 20, true);
    for (i, x) in r.iter().enumerate() {
        let v = Rational::from(i as i64 + 1);
        assert!(x.lo() <= v && v <= x.hi());
    }
}

#[test]
fn wilkinson_perturbed_keeps_ten_real_roots() {
    // Wilkinson (1963): the x^19 coefficient -210 changed to -210 - 2^-23 leaves ten real roots,
    // 1, ..., 8 (slightly moved), 8.91725..., 20.84690...
    let w = wilkinson(20).scale(&(Integer::from(1) << 23u64));
    let p = w.sub(&ZPoly::monomial(Integer::from(1), 19));
    let mut r = all_methods(&p, 10, true);
    let s = p.squarefree_part();
    r[8].refine(&s, 40).unwrap();
    r[9].refine(&s, 40).unwrap();
    assert!(r[8].lo() > q(8917, 1000) && r[8].hi() < q(8918, 1000));
    assert!(r[9].lo() > q(208469, 10000) && r[9].hi() < q(208470, 10000));
}

#[test]
fn mignotte_roots_1e30_apart() {
    // x^28 - 2 (100 x - 1)^2: by Descartes exactly 1 negative root, and 3 positive ones
    // (signs at 0, 1/100, 2/100, +inf are -, +, -, +); two of them are 1/100 (1 +- 10^-28/sqrt 2)
    let mut p = ZPoly::monomial(Integer::from(1), 28);
    p = p.sub(&z(&[-1, 100]).pow(2).scale(&Integer::from(2)));
    let r = all_methods(&p, 4, true);
    let s = p.squarefree_part();
    let (mut x1, mut x2) = (r[1].clone(), r[2].clone());
    x1.refine(&s, 130).unwrap();
    x2.refine(&s, 130).unwrap();
    let sep_lo = x2.lo() - x1.hi();
    let sep_hi = x2.hi() - x1.lo();
    // separation sqrt 2 * 10^-30
    assert!(sep_lo > q(1, 1) / Rational::from(Integer::from(10).pow(30)));
    assert!(sep_hi < q(15, 10) / Rational::from(Integer::from(10).pow(30)));
    assert!(x1.lo() > q(99, 10000) && x2.hi() < q(101, 10000));
}

#[test]
fn chebyshev_50_all_real() {
    let t = chebyshev(50);
    assert_eq!(t.degree(), Some(50));
    let r = all_methods(&t, 50, true);
    assert_eq!(r.len(), 50);
    // all fifty in the open interval (-1, 1)
    assert_eq!(
        count_real_roots(&t, &Interval::open(q(-1, 1), q(1, 1)).unwrap()).unwrap(),
        50
    );
    let roots = RealAlgebraic::real_roots(&t).unwrap();
    for (k, x) in roots.iter().enumerate() {
        // roots cos((2j - 1) pi / 100), increasing
        let want = (((99 - 2 * k) as f64) * std::f64::consts::PI / 100.0).cos();
        assert!((x.to_f64() - want).abs() < 1e-14, "root {k}");
    }
}

#[test]
fn multiple_roots_are_counted_once() {
    let p = linear(&q(1, 3))
        .pow(5)
        .mul(&z(&[-2, 0, 1]).pow(3))
        .mul(&z(&[7, 1]).pow(2))
        .mul(&z(&[1, 0, 1]).pow(4));
    let r = all_methods(&p, 4, true);
    assert!(r[0].lo() <= q(-7, 1) && q(-7, 1) <= r[0].hi());
    assert!(r[2].lo() < q(1, 3) && q(1, 3) < r[2].hi());
}

#[test]
fn planted_dyadic_roots_are_found_exactly() {
    // (4x - 1)(8x + 3)(x - 5)(x^2 - 3): the dyadic roots are bisection points of VCA from 2^e
    let p = z(&[-1, 4])
        .mul(&z(&[3, 8]))
        .mul(&z(&[-5, 1]))
        .mul(&z(&[-3, 0, 1]));
    let r = all_methods(&p, 5, true);
    let exact: Vec<Rational> = r.iter().filter_map(|x| x.exact_value()).collect();
    for v in exact {
        assert_eq!(p.sign_at(&v), 0);
    }
    for v in [q(1, 4), q(-3, 8), q(5, 1)] {
        let inside = |x: &&RootInterval| {
            if x.is_exact() {
                x.lo() == v
            } else {
                x.lo() < v && v < x.hi()
            }
        };
        assert_eq!(r.iter().filter(inside).count(), 1);
    }
}

#[test]
fn degree_100_with_2000_bit_coefficients() {
    // 40 rational roots with 48-bit parts, 10 real quadratics, 20 complex pairs: degree 100
    let (p, truth) = planted(4242, 40, 10, 20, 48, false);
    assert_eq!(p.degree(), Some(100));
    let bits = p
        .coeffs()
        .iter()
        .map(|c| c.to_string().len() as f64 * 3.32)
        .fold(0.0, f64::max);
    assert!(bits > 1800.0, "coefficients have about {bits} bits");
    assert_eq!(truth, 60);
    let a = isolate_real_roots(&p, IsolationMethod::Descartes).unwrap();
    assert_eq!(a.len(), truth);
    for w in a.windows(2) {
        assert!(w[0].hi() <= w[1].lo());
    }
}

/// The same polynomial through the Sturm chain and Sturm bisection (slow in debug builds):
/// `cargo test --release --test roots_hard -- --ignored`.
#[test]
#[ignore]
fn degree_100_with_2000_bit_coefficients_sturm() {
    let (p, truth) = planted(4242, 40, 10, 20, 48, false);
    all_methods(&p, truth, true);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn planted_rational_and_quadratic_roots(
        rats in proptest::collection::vec((-400i64..400, 1i64..60), 0..6),
        quads in proptest::collection::vec((-30i64..30, 2i64..90), 0..3),
        cx in proptest::collection::vec((-9i64..9, 1i64..50), 0..2),
        mult in 1u32..3,
    ) {
        let mut p = z(&[1]);
        let mut distinct: Vec<Rational> = Vec::new();
        for (n, d) in &rats {
            let r = q(*n, *d);
            if !distinct.contains(&r) {
                distinct.push(r.clone());
                p = p.mul(&linear(&r).pow(mult));
            }
        }
        let mut qs: Vec<(i64, i64)> = Vec::new();
        for &(c, d) in &quads {
            let s = (d as f64).sqrt().round() as i64;
            if s * s == d || qs.contains(&(c, d)) {
                continue;
            }
            qs.push((c, d));
            p = p.mul(&z(&[c * c - d, -2 * c, 1]));
        }
        for &(s, e) in &cx {
            p = p.mul(&z(&[s * s + e, -2 * s, 1]));
        }
        prop_assume!(p.degree().unwrap_or(0) > 0);
        let truth = distinct.len() + 2 * qs.len();
        let r = all_methods(&p, truth, true);
        for v in &distinct {
            // exact points are closed, cells are open intervals
            let holders: Vec<&RootInterval> = r
                .iter()
                .filter(|x| if x.is_exact() { x.lo() == *v } else { x.lo() < *v && *v < x.hi() })
                .collect();
            prop_assert_eq!(holders.len(), 1);
            if let Some(e) = holders[0].exact_value() {
                prop_assert_eq!(&e, v);
            }
        }
    }
}

//! Resultants: the subresultant PRS against Bareiss determinants, and the algebraic identities.

use malachite::Integer;
use proptest::prelude::*;
use resultant_toolkit::poly::{Ring, UPoly, ZPoly};
use resultant_toolkit::resultant::{
    resultant, resultant_quadratics, subresultant_by_determinants, sylvester_resultant,
    SubresultantChain,
};

fn zpoly(c: &[i64]) -> ZPoly {
    ZPoly::from_i64s(c)
}

fn from_roots(lc: i64, roots: &[(i64, i64)]) -> ZPoly {
    // prod (q x - p) for roots p/q
    roots
        .iter()
        .fold(zpoly(&[lc]), |acc, &(p, q)| acc.mul(&zpoly(&[-p, q])))
}

fn arb_poly(max_deg: usize) -> impl Strategy<Value = ZPoly> {
    (1..=max_deg)
        .prop_flat_map(|d| prop::collection::vec(-20i64..=20, d + 1))
        .prop_map(|mut v| {
            if *v.last().unwrap() == 0 {
                *v.last_mut().unwrap() = 3;
            }
            ZPoly::from_i64s(&v)
        })
}

#[test]
fn hand_checked_values() {
    // Res(x^2 - 2, x^2 - 3): roots +-sqrt2 -> (2 - 3)^2 = 1
    assert_eq!(
        resultant(&zpoly(&[-2, 0, 1]), &zpoly(&[-3, 0, 1])),
        Integer::from(1)
    );
    // Res(2x - 1, 3x - 1) = det [[2, -1], [3, -1]] = 1
    assert_eq!(
        resultant(&zpoly(&[-1, 2]), &zpoly(&[-1, 3])),
        Integer::from(1)
    );
    // common root -> 0
    assert_eq!(
        resultant(&zpoly(&[-1, 0, 1]), &zpoly(&[1, 1])),
        Integer::from(0)
    );
    // constants
    assert_eq!(
        resultant(&zpoly(&[5]), &zpoly(&[1, 2, 3])),
        Integer::from(25)
    );
    assert_eq!(resultant(&ZPoly::zero(), &zpoly(&[1, 2])), Integer::from(0));
}

#[test]
fn formal_degrees_follow_the_documented_semantics() {
    let f = zpoly(&[1, 2, 3]);
    let g = zpoly(&[4, 5]);
    let true_res = resultant(&f, &g);
    // raising g's formal degree by one multiplies by +-lc(f)
    let formal = sylvester_resultant(&f, 2, &g, 2).unwrap();
    assert_eq!(
        formal.clone().abs_for_test(),
        (true_res.clone() * Integer::from(3)).abs_for_test()
    );
    // both leading coefficients zero -> zero
    assert_eq!(sylvester_resultant(&g, 2, &g, 2).unwrap(), Integer::from(0));
    assert!(sylvester_resultant(&f, 1, &g, 1).is_err());
}

trait AbsForTest {
    fn abs_for_test(self) -> Integer;
}
impl AbsForTest for Integer {
    fn abs_for_test(self) -> Integer {
        if self < 0 {
            -self
        } else {
            self
        }
    }
}

#[test]
fn defective_chains_match_determinants() {
    // gaps in degree sequence: f = x^6 + ..., g with a common factor of degree 2
    let common = zpoly(&[1, 0, 1]);
    let f = common.mul(&zpoly(&[3, -1, 0, 2, 1]));
    let g = common.mul(&zpoly(&[-5, 0, 0, 1]));
    let chain = SubresultantChain::new(&f, &g).unwrap();
    for j in 0..g.degree().unwrap() {
        assert_eq!(
            chain.get(j).unwrap(),
            &subresultant_by_determinants(&f, &g, j).unwrap(),
            "S_{j}"
        );
    }
    // the first nonzero subresultant is S_2, proportional to the gcd
    assert!(chain.get(0).unwrap().is_zero() && chain.get(1).unwrap().is_zero());
    let s2 = chain.get(2).unwrap();
    assert_eq!(s2.primitive_part(), common);
}

#[test]
fn first_subresultant_recovers_the_common_root() {
    let f = from_roots(2, &[(3, 7), (-5, 1)]);
    let g = from_roots(-3, &[(3, 7), (2, 3)]);
    let chain = SubresultantChain::new(&f, &g).unwrap();
    assert!(chain.resultant() == 0);
    assert_eq!(chain.get(1).unwrap().primitive_part(), zpoly(&[-3, 7]));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn chain_equals_definition(f in arb_poly(7), g in arb_poly(7)) {
        let (f, g) = if f.degree() >= g.degree() { (f, g) } else { (g, f) };
        prop_assume!(g.degree().unwrap() >= 1);
        let chain = SubresultantChain::new(&f, &g).unwrap();
        let q = g.degree().unwrap();
        for j in 0..q {
            prop_assert_eq!(chain.get(j).unwrap(), &subresultant_by_determinants(&f, &g, j).unwrap());
        }
        let m = f.degree().unwrap();
        prop_assert_eq!(chain.resultant(), sylvester_resultant(&f, m, &g, q).unwrap());
    }

    #[test]
    fn sparse_defective_chains_equal_definition(
        f in prop::collection::vec(prop_oneof![4 => Just(0i64), 1 => -5i64..=5], 4..10),
        g in prop::collection::vec(prop_oneof![4 => Just(0i64), 1 => -5i64..=5], 2..8),
        c in prop::collection::vec(-3i64..=3, 1..3),
    ) {
        // mostly-zero coefficients make degree gaps (delta > 1) frequent, and the optional
        // common factor makes the chain stop early
        let mut f = f; *f.last_mut().unwrap() = 1;
        let mut g = g; *g.last_mut().unwrap() = -2;
        let c = ZPoly::from_i64s(&c);
        prop_assume!(!c.is_zero());
        let (f, g) = (ZPoly::from_i64s(&f).mul(&c), ZPoly::from_i64s(&g).mul(&c));
        let (f, g) = if f.degree() >= g.degree() { (f, g) } else { (g, f) };
        prop_assume!(g.degree().unwrap() >= 1);
        let chain = SubresultantChain::new(&f, &g).unwrap();
        for j in 0..g.degree().unwrap() {
            prop_assert_eq!(chain.get(j).unwrap(), &subresultant_by_determinants(&f, &g, j).unwrap(), "S_{}", j);
        }
    }

    #[test]
    fn antisymmetry_and_multiplicativity(f in arb_poly(5), g in arb_poly(5), h in arb_poly(4)) {
        let (m, n) = (f.degree().unwrap(), g.degree().unwrap());
        let sign = if (m * n) % 2 == 1 { Integer::from(-1) } else { Integer::from(1) };
        prop_assert_eq!(resultant(&f, &g), sign * resultant(&g, &f));
        prop_assert_eq!(resultant(&f, &g.mul(&h)), resultant(&f, &g) * resultant(&f, &h));
    }

    #[test]
    fn product_formula_on_planted_roots(
        roots in prop::collection::vec((-9i64..=9, 1i64..=5), 1..5),
        lc in 1i64..4,
        g in arb_poly(4),
    ) {
        // Res(f, g) = lc(f)^deg g * prod g(r_i), r_i = p_i/q_i:
        // f = lc * prod (q_i x - p_i) has leading coefficient lc * prod q_i.
        let f = from_roots(lc, &roots);
        let n = g.degree().unwrap() as u64;
        let mut expected = malachite::Rational::from(f.leading_coeff()).pow(n);
        for &(p, q) in &roots {
            expected *= g.eval_rational(&malachite::Rational::from_signeds(p, q));
        }
        prop_assert_eq!(malachite::Rational::from(resultant(&f, &g)), expected);
    }

    #[test]
    fn vanishes_exactly_on_a_planted_common_factor(f in arb_poly(4), g in arb_poly(4), c in arb_poly(2)) {
        prop_assert_eq!(resultant(&f.mul(&c), &g.mul(&c)), Integer::from(0));
        let r = resultant(&f, &g);
        prop_assert_eq!(r == 0, f.gcd(&g).degree().unwrap() > 0);
    }

    #[test]
    fn quadratic_closed_form(a in prop::collection::vec(-50i64..=50, 3), b in prop::collection::vec(-50i64..=50, 3)) {
        let f = ZPoly::from_i64s(&a);
        let g = ZPoly::from_i64s(&b);
        prop_assert_eq!(resultant_quadratics(&f, &g), sylvester_resultant(&f, 2, &g, 2).unwrap());
    }

    #[test]
    fn works_over_polynomial_coefficients(a in prop::collection::vec(-9i64..=9, 6), b in prop::collection::vec(-9i64..=9, 6)) {
        // quadratics in x with coefficients in Z[y]: Bareiss over Z[y] vs the closed form,
        // and both specialise correctly at y = 2.
        let coef = |v: &[i64]| UPoly::<ZPoly>::new(vec![zpoly(&v[0..2]), zpoly(&v[2..4]), zpoly(&v[4..6])]);
        let (f, g) = (coef(&a), coef(&b));
        let r = resultant_quadratics(&f, &g);
        prop_assert_eq!(&r, &sylvester_resultant(&f, 2, &g, 2).unwrap());
        let at2 = |p: &UPoly<ZPoly>| p.map(|c| c.eval(&Integer::from(2)));
        prop_assert_eq!(r.eval(&Integer::from(2)), resultant_quadratics(&at2(&f), &at2(&g)));
        if f.degree() == Some(2) && g.degree() == Some(2) {
            let chain = SubresultantChain::new(&f, &g).unwrap();
            prop_assert_eq!(chain.resultant(), r);
        }
    }
}

#[test]
fn ring_pow_is_repeated_multiplication() {
    let p = zpoly(&[1, 1]);
    assert_eq!(Ring::pow(&p, 5), p.pow(5));
}

//! Tests of the sparse multivariate polynomials: ring axioms and identities on random
//! polynomials, a naive reference multiplication, exact division, substitution, the univariate
//! view, the three printing formats, the parser (round trips, error columns, limits), and the
//! symbolic gyrostat resultant checked against the facts stated in PROBLEM.md.

use proptest::prelude::*;
use resultant_toolkit::exact::{ratio, Rational};
use resultant_toolkit::poly::{
    parse_mpoly, parse_qpoly, parse_zpoly, MPoly, PolyParseError, QPoly, Ring, UPoly, ZPoly,
};
use std::collections::BTreeMap;
use std::time::{Duration, Instant};

const VARS: [&str; 6] = ["J21", "a1", "a_alpha", "gamma21", "x", "y"];

fn p(s: &str) -> MPoly {
    parse_mpoly(s).unwrap_or_else(|e| panic!("{s}: {e}"))
}

/// A random polynomial: up to `max_terms` terms over a subset of `VARS`, exponents 0..=3,
/// coefficients small fractions or (sometimes) 80-bit integers, so both the machine-word and the
/// big-integer multiplication paths are exercised.
fn arb_mpoly(max_terms: usize) -> impl Strategy<Value = MPoly> {
    let coeff = prop_oneof![
        4 => (-30i64..=30, 1i64..=7).prop_map(|(n, d)| ratio(n, d)),
        1 => (any::<i64>(), any::<u16>()).prop_map(|(a, b)| {
            Rational::from(a) * Rational::from(1u64 << 16) + Rational::from(b)
        }),
    ];
    let term = (prop::collection::vec(0u32..=3, VARS.len()), coeff);
    prop::collection::vec(term, 0..=max_terms).prop_map(|terms| {
        MPoly::from_terms(terms.into_iter().map(|(es, c)| {
            (
                VARS.iter()
                    .zip(es)
                    .map(|(v, e)| (v.to_string(), e))
                    .collect::<Vec<_>>(),
                c,
            )
        }))
        .unwrap()
    })
}

/// The reference twin of multiplication: every pair of terms, accumulated in a map keyed by
/// the sorted (variable, exponent) list.
fn naive_mul(f: &MPoly, g: &MPoly) -> MPoly {
    let mut acc: BTreeMap<Vec<(String, u32)>, Rational> = BTreeMap::new();
    for s in f.terms() {
        for t in g.terms() {
            let mut pw: BTreeMap<String, u32> = BTreeMap::new();
            for (v, e) in s.powers().chain(t.powers()) {
                *pw.entry(v.to_string()).or_insert(0) += e;
            }
            let key: Vec<(String, u32)> = pw.into_iter().collect();
            *acc.entry(key).or_insert_with(|| Rational::from(0u32)) += s.coeff() * t.coeff();
        }
    }
    MPoly::from_terms(acc).unwrap()
}

fn point() -> Vec<(&'static str, Rational)> {
    vec![
        ("J21", ratio(2, 3)),
        ("a1", ratio(-5, 7)),
        ("a_alpha", ratio(3, 1)),
        ("gamma21", ratio(1, 11)),
        ("x", ratio(-4, 5)),
        ("y", ratio(7, 2)),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn multiplication_matches_naive_twin(f in arb_mpoly(8), g in arb_mpoly(8)) {
        prop_assert_eq!(f.checked_mul(&g).unwrap(), naive_mul(&f, &g));
    }

    #[test]
    fn ring_axioms(f in arb_mpoly(5), g in arb_mpoly(5), h in arb_mpoly(5)) {
        prop_assert_eq!(&f + &g, &g + &f);
        prop_assert_eq!(&f * &g, &g * &f);
        prop_assert_eq!(&(&f + &g) + &h, &f + &(&g + &h));
        prop_assert_eq!(&(&f * &g) * &h, &f * &(&g * &h));
        prop_assert_eq!(&f * &(&g + &h), &(&f * &g) + &(&f * &h));
        prop_assert_eq!(&f * &MPoly::one(), f.clone());
        prop_assert!((&f + &MPoly::zero()) == f);
        prop_assert!((&f - &f).is_zero());
        prop_assert_eq!(&f + &(-&f), MPoly::zero());
        prop_assert_eq!(&f - &g, &f + &(-&g));
    }

    #[test]
    fn fused_mul_sub(a in arb_mpoly(5), b in arb_mpoly(5), c in arb_mpoly(5), d in arb_mpoly(5)) {
        prop_assert_eq!(MPoly::mul_sub(&a, &b, &c, &d).unwrap(), &(&a * &b) - &(&c * &d));
    }

    #[test]
    fn square_of_sum(f in arb_mpoly(6), g in arb_mpoly(6)) {
        let lhs = (&f + &g).pow(2).unwrap();
        let two = MPoly::from_i64(2);
        let rhs = MPoly::sum(&[f.pow(2).unwrap(), &two * &(&f * &g), g.pow(2).unwrap()]);
        prop_assert_eq!(lhs, rhs);
    }

    #[test]
    fn pow_is_repeated_multiplication(f in arb_mpoly(4), e in 0u64..6) {
        let mut acc = MPoly::one();
        for _ in 0..e {
            acc = &acc * &f;
        }
        prop_assert_eq!(f.pow(e).unwrap(), acc);
    }

    #[test]
    fn evaluation_is_a_homomorphism(f in arb_mpoly(6), g in arb_mpoly(6)) {
        let pt = point();
        let (vf, vg) = (f.eval(&pt).unwrap(), g.eval(&pt).unwrap());
        prop_assert_eq!((&f * &g).eval(&pt).unwrap(), &vf * &vg);
        prop_assert_eq!((&f - &g).eval(&pt).unwrap(), &vf - &vg);
    }

    #[test]
    fn substitution_and_evaluation_commute(f in arb_mpoly(6), g in arb_mpoly(4)) {
        let pt = point();
        let gx = g.eval(&pt).unwrap();
        let lhs = f.subs("x", &g).unwrap().eval(&pt).unwrap();
        let mut pt2 = pt.clone();
        for (v, val) in pt2.iter_mut() {
            if *v == "x" {
                *val = gx.clone();
            }
        }
        prop_assert_eq!(lhs, f.eval(&pt2).unwrap());
        // Substituting a rational is substituting the constant polynomial.
        prop_assert_eq!(
            f.subs_rational("y", &ratio(-3, 4)),
            f.subs("y", &MPoly::constant(ratio(-3, 4))).unwrap()
        );
    }

    #[test]
    fn partial_evaluation_then_rest(f in arb_mpoly(6)) {
        let pt = point();
        let (first, rest) = pt.split_at(3);
        prop_assert_eq!(f.eval_partial(first).eval(rest).unwrap(), f.eval(&pt).unwrap());
    }

    #[test]
    fn univariate_view_round_trip(f in arb_mpoly(8), vi in 0usize..VARS.len()) {
        let v = VARS[vi];
        let u = f.to_univariate(v);
        for c in u.coeffs() {
            prop_assert_eq!(c.degree_in(v).unwrap_or(0), 0);
        }
        prop_assert_eq!(u.degree().map(|d| d as u32), f.degree_in(v));
        prop_assert_eq!(MPoly::from_univariate(&u, v).unwrap(), f);
    }

    #[test]
    fn exact_division(f in arb_mpoly(6), g in arb_mpoly(5)) {
        prop_assume!(!g.is_zero());
        let fg = &f * &g;
        prop_assert_eq!(fg.checked_div_exact(&g), Some(f.clone()));
        prop_assert_eq!(Ring::div_exact(&fg, &g).unwrap(), f.clone());
        if !g.is_constant() {
            // g divides f g + 1 only if g divides 1, i.e. g is a constant.
            let h = &fg + &MPoly::one();
            prop_assert_eq!(h.checked_div_exact(&g), None);
        }
    }

    #[test]
    fn text_round_trip(f in arb_mpoly(10)) {
        let s = f.to_text();
        prop_assert_eq!(parse_mpoly(&s).unwrap(), f.clone());
        // Deterministic: the reparsed polynomial prints the same.
        prop_assert_eq!(parse_mpoly(&s).unwrap().to_text(), s);
    }

    #[test]
    fn json_round_trip(f in arb_mpoly(10)) {
        let s = f.to_json();
        prop_assert_eq!(MPoly::from_json(&s).unwrap(), f.clone());
        let via_serde: MPoly = serde_json::from_str(&serde_json::to_string(&f).unwrap()).unwrap();
        prop_assert_eq!(via_serde, f);
    }

    #[test]
    fn latex_is_balanced_and_star_free(f in arb_mpoly(10)) {
        let s = f.to_latex();
        prop_assert!(!s.contains('*'));
        let mut depth = 0i64;
        for c in s.chars() {
            match c {
                '{' => depth += 1,
                '}' => depth -= 1,
                _ => {}
            }
            prop_assert!(depth >= 0);
        }
        prop_assert_eq!(depth, 0);
    }

    #[test]
    fn parser_never_panics(s in "[-+*/^()0-9a-z._ ]{0,40}") {
        let _ = parse_mpoly(&s);
    }
}

#[test]
fn variables_with_different_names_merge() {
    let f = p("J21*x + a1");
    let g = p("y - x");
    assert_eq!((&f + &g).to_text(), "J21*x + a1 - x + y");
    assert_eq!((&f * &g).to_text(), "-J21*x^2 + J21*x*y - a1*x + a1*y");
    let diff = &(&f * &g) - &(&g * &f);
    assert!(diff.is_zero());
    assert_eq!(diff, MPoly::zero());
}

#[test]
fn exact_division_hand_checked() {
    // Fractions and contents on both sides (the division runs on the primitive part over Z).
    assert_eq!(
        p("x + 1/2").checked_div_exact(&p("2*x + 1")),
        Some(p("1/2"))
    );
    assert_eq!(
        p("x^2 - 1/4*y^2").checked_div_exact(&p("6*x - 3*y")),
        Some(p("1/6*x + 1/12*y"))
    );
    // lc(g) = 2 does not divide the leading remainder coefficient 1: (x + 1) / (2 x + 1).
    assert_eq!(p("x + 1").checked_div_exact(&p("2*x + 1")), None);
    // A large quotient coefficient (beyond i64) forces the big-integer path.
    let big = p("(2^70*x + 3*y)*(x - 5*y)");
    assert_eq!(
        big.checked_div_exact(&p("x - 5*y")),
        Some(p("2^70*x + 3*y"))
    );
    assert_eq!(big.checked_div_exact(&p("x - 4*y")), None);
    // Divisor with a variable the dividend lacks; dividend zero; divisor one.
    assert_eq!(p("x^2").checked_div_exact(&p("x*z")), None);
    assert_eq!(
        MPoly::zero().checked_div_exact(&p("x + 1")),
        Some(MPoly::zero())
    );
    assert_eq!(
        p("x + y").checked_div_exact(&MPoly::one()),
        Some(p("x + y"))
    );
    assert!(p("x").div_exact(&MPoly::zero()).is_err());
}

#[test]
fn degrees_and_counts() {
    let f = p("x^3*y + 2*x*y^4 - 5 + a1");
    assert_eq!(f.total_degree(), Some(5));
    assert_eq!(f.degree_in("x"), Some(3));
    assert_eq!(f.degree_in("y"), Some(4));
    assert_eq!(f.degree_in("z"), Some(0));
    assert_eq!(f.term_count(), 4);
    assert_eq!(MPoly::zero().total_degree(), None);
    assert_eq!(MPoly::zero().degree_in("x"), None);
    assert_eq!(f.coeff_of(&[("x", 1), ("y", 4)]), ratio(2, 1));
    let t = f.leading_term().unwrap();
    assert_eq!(t.total_degree(), 5);
    assert_eq!(t.exponent("y"), 4);
    // Cancelling terms leaves unused variables in the list; trimmed() drops them.
    let g = &f - &p("a1");
    assert_eq!(g.occurring_vars(), vec!["x", "y"]);
    assert_eq!(g.trimmed().vars().len(), 2);
    assert_eq!(g.trimmed(), g);
}

#[test]
fn text_format_hand_checked() {
    let f = MPoly::from_terms(vec![
        (
            vec![("y".into(), 3), ("a1".into(), 1), ("J21".into(), 2)],
            ratio(3, 4),
        ),
        (vec![("x".into(), 1)], ratio(-1, 1)),
        (vec![], ratio(1, 2)),
        (vec![("y".into(), 6)], ratio(-2, 1)),
    ])
    .unwrap();
    // Graded order: total degree 6 first; J21 < a1 < y in name order.
    assert_eq!(f.to_text(), "3/4*J21^2*a1*y^3 - 2*y^6 - x + 1/2");
    assert_eq!(MPoly::zero().to_text(), "0");
    assert_eq!(p("-1").to_text(), "-1");
    assert_eq!(p("-x").to_text(), "-x");
}

#[test]
fn latex_hand_checked() {
    let f = p("3/4*J21^2*a1*y^3 - 1/2*a_alpha*gamma21^2 + 5*x - 7/3");
    assert_eq!(
        f.to_latex(),
        "\\frac{3}{4} J_{21}^{2} a_{1} y^{3} - \\frac{1}{2} a_{\\alpha} \\gamma_{21}^{2} + 5 x - \\frac{7}{3}"
    );
    assert_eq!(p("-3/4*x").to_latex(), "-\\frac{3}{4} x");
    assert_eq!(p("a_beta*a_gamma").to_latex(), "a_{\\beta} a_{\\gamma}");
    assert_eq!(p("J1 + J32").to_latex(), "J_{1} + J_{32}");
    assert_eq!(
        p("omega^2 + Omega + theta_1").to_latex(),
        "\\omega^{2} + \\Omega + \\theta_{1}"
    );
    assert_eq!(p("foo_").to_latex(), "\\mathit{foo\\_}");
    assert_eq!(p("abc").to_latex(), "\\mathit{abc}");
    assert_eq!(MPoly::zero().to_latex(), "0");
}

#[test]
fn json_hand_checked() {
    let f = p("3/4*J21*a1^2 - 2");
    assert_eq!(
        f.to_json(),
        r#"[{"coeff":"3/4","powers":{"J21":1,"a1":2}},{"coeff":"-2","powers":{}}]"#
    );
    assert_eq!(MPoly::zero().to_json(), "[]");
    // Input may use "p/1", decimals, zero powers and repeated monomials.
    let g = MPoly::from_json(
        r#"[{"coeff":"6/1","powers":{"x":1,"y":0}},{"coeff":"0.5","powers":{"x":1}}]"#,
    )
    .unwrap();
    assert_eq!(g, p("13/2*x"));
    assert!(MPoly::from_json(r#"[{"coeff":"1/0","powers":{}}]"#).is_err());
    assert!(MPoly::from_json(r#"[{"coeff":"1","powers":{"2x":1}}]"#).is_err());
    assert!(MPoly::from_json(r#"[{"coeff":"1","powers":{},"extra":1}]"#).is_err());
    assert!(MPoly::from_json(r#"{"coeff":"1"}"#).is_err());
    assert!(MPoly::from_json(r#"[{"coeff":"1","powers":{"x":70000}}]"#).is_err());
}

#[test]
fn parser_values() {
    assert_eq!(
        p("0.25*x"),
        MPoly::monomial(ratio(1, 4), &[("x", 1)]).unwrap()
    );
    assert_eq!(p("1e-3"), MPoly::constant(ratio(1, 1000)));
    assert_eq!(p("2/3^2"), MPoly::constant(ratio(2, 9)));
    assert_eq!(p("-2^2"), MPoly::from_i64(-4));
    assert_eq!(p("--x"), p("x"));
    assert_eq!(p("x*-y"), p("-x*y"));
    assert_eq!(p("x/2/3"), p("1/6*x"));
    assert_eq!(p("(x+1)^0"), MPoly::one());
    assert_eq!(p("0^0"), MPoly::one());
    assert_eq!(
        p("x^007"),
        MPoly::monomial(ratio(1, 1), &[("x", 7)]).unwrap()
    );
    assert_eq!(p("(x - y)*(x + y)"), p("x^2 - y^2"));
    assert_eq!(p("  x\t+ 1 "), p("1+x"));
    assert_eq!(p("(1)^123456789"), MPoly::one());
    assert_eq!(p("(-1)^123456789"), MPoly::from_i64(-1));
    // Binomial theorem, hand-checked coefficients.
    assert_eq!(p("(x+1)^4").to_text(), "x^4 + 4*x^3 + 6*x^2 + 4*x + 1");
}

fn column_of(s: &str) -> usize {
    parse_mpoly(s)
        .expect_err(s)
        .column()
        .unwrap_or_else(|| panic!("{s}: no column"))
}

#[test]
fn parser_error_columns() {
    assert_eq!(column_of("2 x"), 3); // juxtaposition
    assert_eq!(column_of("2x"), 2);
    assert_eq!(column_of("x y"), 3);
    assert_eq!(column_of("(x+1)(x-1)"), 6);
    assert_eq!(column_of("x +"), 4); // end of input
    assert_eq!(column_of(""), 1);
    assert_eq!(column_of("x + * y"), 5);
    assert_eq!(column_of("(x + 1"), 7); // missing ')'
    assert_eq!(column_of("x + 1)"), 6); // unmatched ')'
    assert_eq!(column_of("x^-1"), 3);
    assert_eq!(column_of("x^1.5"), 3);
    assert_eq!(column_of("x^2^3"), 4);
    assert_eq!(column_of("x $ y"), 3);
    assert_eq!(column_of("x/0"), 2);
    assert_eq!(column_of("1/x"), 2);
    assert_eq!(column_of("x + 1.2.3"), 8);
    let e = parse_mpoly("3 + 4 x").unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("column 7"), "{msg}");
    assert!(msg.contains("juxtaposition"), "{msg}");
    assert!(matches!(e, PolyParseError::Syntax { .. }));
}

fn fast_error(s: &str) -> PolyParseError {
    let t = Instant::now();
    let e = parse_mpoly(s).expect_err(s);
    assert!(
        t.elapsed() < Duration::from_secs(2),
        "{s} took {:?}",
        t.elapsed()
    );
    e
}

#[test]
fn parser_limits() {
    assert!(matches!(
        fast_error("(x+1)^100000"),
        PolyParseError::DegreeTooLarge {
            column: 6,
            degree: 100000,
            ..
        }
    ));
    assert!(matches!(
        fast_error("x^600*x^600"),
        PolyParseError::DegreeTooLarge { column: 6, .. }
    ));
    assert!(matches!(
        fast_error("(a+b+c+d+e+f+g+1)^900"),
        PolyParseError::TooMuchWork { .. }
    ));
    assert!(matches!(
        fast_error("10^100001"),
        PolyParseError::CoefficientTooLarge { .. }
    ));
    assert!(matches!(
        fast_error("(2*x+1)^1000*(3*x)^1000"),
        PolyParseError::DegreeTooLarge { .. }
    ));
    let huge = "9".repeat(100_001);
    assert!(matches!(
        fast_error(&huge),
        PolyParseError::Number { column: 1, .. }
    ));
    let deep = format!("{}x{}", "(".repeat(300), ")".repeat(300));
    assert!(matches!(
        fast_error(&deep),
        PolyParseError::NestingTooDeep { .. }
    ));
    // At the limits: accepted.
    assert_eq!(p("x^1000").degree_in("x"), Some(1000));
    assert_eq!(p(&"9".repeat(100_000)).max_coeff_bits(), 332_193);
    let f = p("(x+1)^1000");
    assert_eq!(f.term_count(), 1001);
    assert_eq!(f.coeff_of(&[("x", 1)]), ratio(1000, 1));
    assert_eq!(f.coeff_of(&[("x", 2)]), ratio(499_500, 1));
}

#[test]
fn univariate_parsers() {
    let q = parse_qpoly("x^2 - 1/2*x + 0.75", "x").unwrap();
    assert_eq!(q, QPoly::new(vec![ratio(3, 4), ratio(-1, 2), ratio(1, 1)]));
    let z = parse_zpoly("x^8 - 3*x^5 + 1/2*x*2 - 7", "x").unwrap();
    assert_eq!(z, ZPoly::from_i64s(&[-7, 1, 0, 0, 0, -3, 0, 0, 1]));
    assert!(matches!(
        parse_zpoly("x/3", "x"),
        Err(PolyParseError::NonIntegerCoefficient { degree: 1, .. })
    ));
    assert!(matches!(
        parse_qpoly("x*t", "x"),
        Err(PolyParseError::UnexpectedVariable { .. })
    ));
    assert_eq!(
        parse_qpoly("5", "t").unwrap(),
        QPoly::new(vec![ratio(5, 1)])
    );
    assert!(parse_qpoly("0", "x").unwrap().is_zero());
    assert!(matches!(
        parse_qpoly("x", "1x"),
        Err(PolyParseError::InvalidVariable { .. })
    ));
    // MPoly <-> QPoly.
    let back = MPoly::from_qpoly(&q, "x").unwrap();
    assert_eq!(back, p("x^2 - 1/2*x + 3/4"));
    let u: UPoly<MPoly> = p("x^2*y - 1").to_univariate("y");
    assert_eq!(u.coeffs()[1], p("x^2"));
}

#[test]
fn overflow_is_a_typed_error() {
    let x = MPoly::var("x").unwrap();
    let big = x.pow(40_000).unwrap();
    assert!(big.checked_mul(&big).is_err());
    assert!(x.pow(65_535).is_ok());
    assert!(x.pow(65_536).is_err());
    assert!(MPoly::monomial(ratio(1, 1), &[("x", 40_000), ("y", 40_000)]).is_err());
    assert!(MPoly::var("not a name").is_err());
    assert!(MPoly::monomial(ratio(1, 1), &[("x", 1), ("x", 2)]).is_err());
}

/// The symbolic gyrostat resultant (PROBLEM.md): F1, F2 quadratic in x, R = Res_x(F1, F2) by
/// fraction-free Bareiss elimination on the 4x4 Sylvester matrix, which exercises multiplication
/// and exact division of polynomials in eight variables. PROBLEM.md states: 382 terms, per power
/// of y 9, 16, 52, 60, 108, 60, 52, 16, 9; leading coefficient J32^4 (a1^2 - a_alpha^2)^2
/// (a2^2 - a_gamma^2)^2; R(0) = (a1^2 - a_gamma^2)^2 (a2^2 - a_alpha^2)^2.
#[test]
fn gyrostat_resultant_structure() {
    let f1 = p("a_gamma^2*(1 + y^2 + (J21*x*y)^2) - (a1 + a2*y - a3*J21*x*y)^2");
    let f2 = p("a_alpha^2*(1 + x^2 + (J32*x*y)^2) - (a3 + a2*x - a1*J32*x*y)^2");
    let r = sylvester_bareiss(&f1, &f2, "x", false);
    assert_eq!(r.term_count(), 382);
    assert_eq!(sylvester_bareiss(&f1, &f2, "x", true), r);
    let u = r.to_univariate("y");
    let counts: Vec<usize> = u.coeffs().iter().map(|c| c.term_count()).collect();
    assert_eq!(counts, vec![9, 16, 52, 60, 108, 60, 52, 16, 9]);
    let lc = p("J32^4*(a1^2 - a_alpha^2)^2*(a2^2 - a_gamma^2)^2");
    let lead = &u.coeffs()[8];
    assert!(*lead == lc || *lead == -&lc, "{lead}");
    let r0 = p("(a1^2 - a_gamma^2)^2*(a2^2 - a_alpha^2)^2");
    assert!(u.coeffs()[0] == r0 || u.coeffs()[0] == -&r0);
    // R depends on a_alpha, a_gamma only through their squares.
    for t in r.terms() {
        assert_eq!(t.exponent("a_alpha") % 2, 0);
        assert_eq!(t.exponent("a_gamma") % 2, 0);
    }
    // Instantiation commutes with elimination (a second, numeric computation).
    let pt: Vec<(&str, Rational)> = vec![
        ("J21", ratio(1, 3)),
        ("J32", ratio(2, 3)),
        ("a1", ratio(2, 7)),
        ("a2", ratio(3, 7)),
        ("a3", ratio(6, 7)),
        ("a_alpha", ratio(1, 9)),
        ("a_gamma", ratio(8, 9)),
    ];
    let rn = sylvester_bareiss(&f1.eval_partial(&pt), &f2.eval_partial(&pt), "x", false);
    assert_eq!(r.eval_partial(&pt), rn);
}

/// det of the Sylvester matrix of two polynomials of degree 2 in `v` by Bareiss elimination
/// (the update by `*` and `-`, or by the fused [`MPoly::mul_sub`]).
fn sylvester_bareiss(f: &MPoly, g: &MPoly, v: &str, fused: bool) -> MPoly {
    let fu = f.to_univariate(v);
    let gu = g.to_univariate(v);
    let c = |u: &UPoly<MPoly>, k: usize| u.coeff(k);
    let z = MPoly::zero();
    let mut m = [
        [c(&fu, 2), c(&fu, 1), c(&fu, 0), z.clone()],
        [z.clone(), c(&fu, 2), c(&fu, 1), c(&fu, 0)],
        [c(&gu, 2), c(&gu, 1), c(&gu, 0), z.clone()],
        [z.clone(), c(&gu, 2), c(&gu, 1), c(&gu, 0)],
    ];
    let n = 4;
    let mut prev = MPoly::one();
    let mut sign = 1;
    for k in 0..n - 1 {
        if m[k][k].is_zero() {
            let Some(r) = (k + 1..n).find(|&r| !m[r][k].is_zero()) else {
                return MPoly::zero();
            };
            m.swap(k, r);
            sign = -sign;
        }
        for i in k + 1..n {
            for j in k + 1..n {
                let num = if fused {
                    MPoly::mul_sub(&m[k][k], &m[i][j], &m[i][k], &m[k][j]).unwrap()
                } else {
                    &(&m[k][k] * &m[i][j]) - &(&m[i][k] * &m[k][j])
                };
                m[i][j] = num
                    .checked_div_exact(&prev)
                    .expect("Bareiss division is exact");
            }
        }
        prev = m[k][k].clone();
    }
    if sign < 0 {
        -&m[n - 1][n - 1]
    } else {
        m[n - 1][n - 1].clone()
    }
}

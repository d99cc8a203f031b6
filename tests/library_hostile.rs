//! Hostile and random input to the PUBLIC library functions (not the CLI, which
//! `tests/hostile_input.rs` and the CLI tests cover): polynomial parsing, resultants, real
//! roots and root counts, problem validation, sweep configurations, the magnetic and rotation
//! entry points. Each property asserts that the call returns (an `Ok` or a typed error: both
//! are fine) without a panic, and, where an answer comes back, one cheap independent check of
//! it (a parsed polynomial re-parses to itself; the real roots of a product with a known
//! factor include that factor's root; a count agrees with the isolation; a sweep point's
//! vector is exactly unit). The whole file runs in a few seconds in release.

use proptest::prelude::*;
use resultant_toolkit::error::AlgebraError;
use resultant_toolkit::exact::{norm_squared, Rational};
use resultant_toolkit::gyrostat::{
    GridKind, InputOptions, Number, Problem, SweepConfig, SweepTarget,
};
use resultant_toolkit::magnetic::{classify, regime, Criterion, System};
use resultant_toolkit::poly::Ring;
use resultant_toolkit::poly::{parse_mpoly, parse_qpoly, parse_zpoly, MPoly, UPoly, ZPoly};
use resultant_toolkit::resultant::{bareiss_determinant, try_resultant};
use resultant_toolkit::roots::{
    count_distinct_real_roots, count_real_roots, descartes_variations, real_roots,
    sturm_habicht_count, Interval, RootOptions,
};
use resultant_toolkit::rotation::Satellite;

/// Polynomial-like text: near misses, huge exponents and coefficients, junk.
fn poly_text() -> impl Strategy<Value = String> {
    prop_oneof![
        "[-+]?[0-9]{0,4}\\*?x(\\^[0-9]{1,6})?([-+][0-9]{0,3}\\*?[xy](\\^[0-9]{1,3})?){0,4}",
        "\\(x[-+][0-9]{1,3}\\)\\^[0-9]{1,7}",
        "x\\^(0|1|65535|65536|99999999999|-1)",
        "[0-9]{1,400}\\*x\\^2 - [0-9]{1,400}",
        "(1/0|0/0|x/0|x\\^x|\\(\\(\\(x|x\\)\\)|\\^\\^|\\*\\*|NaN|inf|1e999999\\*x|)",
        "\\PC{0,60}",
    ]
}

/// Integer coefficient lists: zeros, huge and tiny magnitudes, long lists.
fn coeffs() -> impl Strategy<Value = Vec<i64>> {
    prop_oneof![
        prop::collection::vec(-3i64..=3, 0..12),
        prop::collection::vec(any::<i64>(), 0..8),
        prop::collection::vec(
            prop_oneof![Just(0i64), Just(i64::MAX), Just(i64::MIN)],
            0..6
        ),
    ]
}

/// Doubles of every kind, NaN and infinities included.
fn float() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<f64>(),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-0.0),
        Just(f64::MIN_POSITIVE),
        Just(f64::MAX),
        -100.0f64..100.0,
    ]
}

fn zpoly(c: &[i64]) -> ZPoly {
    ZPoly::from_i64s(c)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn polynomial_parsing_never_panics(s in poly_text()) {
        if let Ok(p) = parse_mpoly(&s) {
            // an accepted polynomial prints to text that parses to itself
            prop_assert_eq!(parse_mpoly(&p.to_string()).unwrap(), p);
        }
        let _ = parse_qpoly(&s, "x");
        let _ = parse_zpoly(&s, "x");
        let _ = parse_zpoly(&s, "");
        let _ = parse_zpoly(&s, "1x");
    }

    #[test]
    fn roots_and_counts_never_panic(c in coeffs(), lo in -5i64..5, w in 0i64..6) {
        let p = zpoly(&c);
        let _ = descartes_variations(&p);
        let total = count_distinct_real_roots(&p);
        let _ = sturm_habicht_count(&p);
        let options = RootOptions::default();
        let all = real_roots(&p, &Interval::real_line(), &options);
        if let (Ok(n), Ok(r)) = (&total, &all) {
            // the count and the isolation are independent algorithms
            prop_assert_eq!(*n, r.roots.len());
        }
        if let Ok(iv) = Interval::closed(Rational::from(lo), Rational::from(lo + w)) {
            let _ = count_real_roots(&p, &iv);
            let _ = real_roots(&p, &iv, &options);
        }
        // an empty interval is an error, not a panic
        prop_assert!(Interval::closed(Rational::from(1), Rational::from(0)).is_err());
        // a bad precision is an error
        let bad = RootOptions { digits: 0, ..RootOptions::default() };
        prop_assert!(real_roots(&p, &Interval::real_line(), &bad).is_err());
    }

    #[test]
    fn a_known_factor_is_found(c in prop::collection::vec(-4i64..=4, 1..6), r in -9i64..=9) {
        // p = (x - r) q: r is a real root of p whenever q is nonzero
        let q = zpoly(&c);
        prop_assume!(q.degree().is_some());
        let p = zpoly(&[-r, 1]).mul(&q);
        let got = real_roots(&p, &Interval::real_line(), &RootOptions::default()).unwrap();
        let x = Rational::from(r);
        prop_assert!(got.roots.iter().any(|root| root.lo <= x && x <= root.hi));
    }

    #[test]
    fn resultants_never_panic(f in poly_text(), g in poly_text()) {
        let (Ok(f), Ok(g)) = (parse_mpoly(&f), parse_mpoly(&g)) else {
            return Ok(());
        };
        let (fu, gu): (UPoly<MPoly>, UPoly<MPoly>) = (f.to_univariate("x"), g.to_univariate("x"));
        // small inputs only: the typed limits are exercised by the huge-degree test below
        prop_assume!(fu.degree().unwrap_or(0) <= 6 && gu.degree().unwrap_or(0) <= 6);
        prop_assume!(f.total_degree().unwrap_or(0) <= 8 && g.total_degree().unwrap_or(0) <= 8);
        let _ = try_resultant(&fu, &gu);
    }

    #[test]
    fn problem_validation_never_panics(
        x in prop::collection::vec(float(), 9),
        normalize in any::<bool>(),
        text in "\\PC{0,12}",
    ) {
        let n = |i: usize| Number::Float(x[i]);
        let r = Problem::from_numbers(
            [n(0), n(1), n(2)],
            [n(3), n(4), n(5)],
            [n(6), n(7), n(8)],
            InputOptions { normalize },
        );
        let _ = r;
        let t = || Number::Text(text.clone());
        let _ = Problem::from_numbers([t(), t(), t()], [t(), t(), t()], [t(), t(), t()], InputOptions { normalize });
        let e = || Number::Text(String::new());
        let empty = Problem::from_numbers([e(), e(), e()], [e(), e(), e()], [e(), e(), e()], InputOptions { normalize });
        prop_assert!(empty.is_err());
    }

    #[test]
    fn magnetic_entry_points_never_panic(i in float(), p in float(), eps in float(), s in 0usize..4) {
        let system = [System::S23, System::S24, System::S25, System::S26][s];
        let _ = regime(system, i, p, eps);
        let _ = classify(system, i, p, eps, Criterion::Exact);
    }

    #[test]
    fn rotation_parameters_never_panic(a in prop::collection::vec(float(), 3), d in prop::collection::vec(float(), 3)) {
        let r = Satellite::with_diagonal_drag([a[0], a[1], a[2]], [d[0], d[1], d[2]]);
        if r.is_ok() {
            prop_assert!(a.iter().chain(d.iter()).all(|v| v.is_finite()));
        }
    }
}

#[test]
fn huge_degrees_are_refused_or_handled() {
    // x^65535 * x overflows the exponent limit: a typed error, never a panic
    let mono = |v: &str, e: u32| MPoly::monomial(Rational::from(1), &[(v, e)]).unwrap();
    let big = mono("x", 65535);
    assert!(big.checked_mul(&parse_mpoly("x").unwrap()).is_err());
    assert!(parse_mpoly("x^65536").is_err());
    assert!(mono("y", 40000).pow(2).is_err());
    // a resultant whose coefficients would pass the degree limit: a typed error
    let f = mono("x", 3).add(&mono("y", 30000)).to_univariate("x");
    let g = mono("x", 3)
        .sub(&mono("y", 30000))
        .add(&MPoly::one())
        .to_univariate("x");
    assert!(try_resultant(&f, &g).is_err());
    // the zero polynomial
    let z = ZPoly::zero();
    assert!(count_distinct_real_roots(&z).is_err());
    assert!(real_roots(&z, &Interval::real_line(), &RootOptions::default()).is_err());
    let zero = UPoly::<MPoly>::zero();
    assert!(try_resultant(&zero, &f).unwrap().is_zero());
    // the generic algorithms multiply through the fallible Ring operations: a Bareiss
    // determinant whose products pass the limit is a typed error, not a panic
    let m = vec![
        vec![mono("y", 40000), mono("x", 1)],
        vec![mono("x", 1), mono("y", 40000)],
    ];
    assert!(matches!(
        bareiss_determinant(m),
        Err(AlgebraError::LimitExceeded { .. })
    ));
    let small = vec![
        vec![mono("y", 2), mono("x", 1)],
        vec![mono("x", 1), mono("y", 2)],
    ];
    let det = bareiss_determinant(small).unwrap();
    assert_eq!(det, mono("y", 4).sub(&mono("x", 2)));
    assert!(mono("y", 40000).try_mul(&mono("y", 40000)).is_err());
    assert!(mono("y", 40000).try_pow(2).is_err());
    assert_eq!(mono("y", 2).try_pow(3).unwrap(), mono("y", 6));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// A sweep config built from hostile floats is refused with a typed error or valid; a
    /// valid one answers `point` (every id, in range or not) without a panic, and an id in
    /// range gives an exactly unit swept vector.
    #[test]
    fn sweep_configs_never_panic(
        res in float(),
        tol in float(),
        steps in prop::option::of(0u64..4),
        id in any::<u64>(),
    ) {
        let q = |s: &str| s.parse::<Rational>().unwrap();
        let Ok(cfg) = SweepConfig::new(
            SweepTarget::B,
            GridKind::LatLon,
            res,
            [q("1"), q("2"), q("3")],
            [q("2/7"), q("3/7"), q("6/7")],
        ) else {
            return Ok(());
        };
        let _ = cfg.clone().with_j2_steps(steps);
        let Ok(cfg) = cfg.with_tolerance(tol) else {
            prop_assert!(!(0.0..=0.1).contains(&tol));
            return Ok(());
        };
        prop_assert!(cfg.tolerance().is_finite());
        let _ = cfg.point(id);
        if let Ok((_, _, exact, p)) = cfg.point(id % cfg.len()) {
            prop_assert_eq!(norm_squared(&exact.vector), Rational::from(1));
            prop_assert_eq!(p.b(), &exact.vector);
        }
    }
}

#[test]
fn nan_and_out_of_range_sweep_tolerances_are_refused() {
    let q = |s: &str| s.parse::<Rational>().unwrap();
    let cfg = SweepConfig::new(
        SweepTarget::A,
        GridKind::EqualArea,
        45.0,
        [q("1"), q("2"), q("3")],
        [q("1/9"), q("4/9"), q("8/9")],
    )
    .unwrap();
    for t in [f64::NAN, f64::INFINITY, -1e-12, 0.2] {
        assert!(cfg.clone().with_tolerance(t).is_err(), "{t}");
    }
    assert!(cfg.clone().with_j2_steps(Some(0)).is_err());
    assert!(cfg.point(cfg.len()).is_err());
}

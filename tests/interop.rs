//! Rust interop (issue 21, point 5): serde round trips of the public result types, `Display`
//! of the interval types, `FromStr` of polynomials, and, behind their features, the num
//! conversions (`--features num`) and the nalgebra conversions (`--features nalgebra`).
//!
//! Run all of it with `cargo test --release --test interop --features nalgebra,num`.

mod common;

use common::random_problem;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::{ratio, Integer, Rational, RationalInterval};
use resultant_toolkit::gyrostat::{
    Counts, InputOptions, Orientation, PrintedOrientation, Problem, SolveOptions, SolveRequest,
};
use resultant_toolkit::interval::{Dd, Interval, Tracked};
use resultant_toolkit::poly::{parse_qpoly, QPoly, ZPoly};
use resultant_toolkit::roots::{real_roots, Bound, RealAlgebraic, RootOptions};

fn worked() -> Problem {
    Problem::from_numbers(
        ["1", "2", "3"].map(Into::into),
        ["2/7", "3/7", "6/7"].map(Into::into),
        ["1/9", "4/9", "8/9"].map(Into::into),
        InputOptions::default(),
    )
    .unwrap()
}

fn round_trip<T: serde::Serialize + serde::de::DeserializeOwned>(v: &T) -> T {
    let text = serde_json::to_string(v).expect("serialises");
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{e}: {text}"))
}

/// A random rational with up to `bits`-bit numerator and denominator, either sign.
fn random_rational(rng: &mut ChaCha8Rng, bits: u32) -> Rational {
    let big = |rng: &mut ChaCha8Rng| -> Integer {
        let mut x = Integer::from(0);
        for _ in 0..bits.div_ceil(32) {
            x = (x << 32u32) + Integer::from(rng.random::<u32>());
        }
        x
    };
    let n = big(rng);
    let d = big(rng) + Integer::from(1);
    let q = Rational::from_integers(n, d);
    if rng.random::<bool>() {
        -q
    } else {
        q
    }
}

fn same_orientation(a: &Orientation, b: &Orientation) {
    assert_eq!(a.branch, b.branch);
    assert_eq!(a.realises, b.realises);
    assert_eq!(a.y, b.y);
    assert_eq!(a.x, b.x);
    assert_eq!(a.multiplicity, b.multiplicity);
    assert_eq!(
        (&a.alpha, &a.beta, &a.gamma, &a.k),
        (&b.alpha, &b.beta, &b.gamma, &b.k)
    );
    assert_eq!(a.quaternion, b.quaternion);
    assert_eq!(a.residual, b.residual);
}

#[test]
fn serde_round_trips_of_the_gyrostat_results() {
    let mut rng = ChaCha8Rng::seed_from_u64(210);
    for _ in 0..4 {
        let p = random_problem(&mut rng);
        let counts = p.counts();
        assert_eq!(round_trip(&counts), counts);
        let (list, _) = p.orientations(&SolveOptions::for_digits(12));
        for o in &list {
            same_orientation(&round_trip(o), o);
        }
        let solution = p.solve(&SolveRequest::digits(12));
        for o in &solution.printed {
            assert_eq!(&round_trip::<PrintedOrientation>(o), o);
        }
        // the whole solution serialises; its counts read back as the counts
        let v = serde_json::to_value(&solution).unwrap();
        let c: Counts = serde_json::from_value(v["counts"].clone()).unwrap();
        assert_eq!(c, solution.counts);
        assert_eq!(v["proved_by"], solution.proved_by.as_str());
        assert_eq!(
            v["orientations"].as_array().unwrap().len(),
            solution.orientations.len()
        );
    }
    let request = SolveRequest {
        k_beta: ratio(-7, 3),
        ..SolveRequest::digits(9)
    };
    assert_eq!(round_trip(&request), request);
    let v = serde_json::to_value(&worked().orientations(&SolveOptions::default()).0[0]).unwrap();
    assert_eq!(v["branch"], "generic");
    assert_eq!(v["realises"], "b");
}

#[test]
fn serde_and_display_of_intervals_and_roots() {
    let mut rng = ChaCha8Rng::seed_from_u64(211);
    for _ in 0..50 {
        let (a, b) = (
            random_rational(&mut rng, 200),
            random_rational(&mut rng, 200),
        );
        let i = RationalInterval::new(a, b);
        assert_eq!(round_trip(&i), i);
        assert_eq!(i.to_string(), format!("[{}, {}]", i.lo, i.hi));
        let (x, y) = (rng.random::<f64>() - 0.5, rng.random::<f64>() * 1e300);
        let f = Interval::new(x.min(y), x.max(y)).unwrap();
        assert_eq!(round_trip(&f), f);
    }
    assert!(serde_json::from_str::<Interval>(r#"{"lo":2.0,"hi":1.0}"#).is_err());
    assert_eq!(Interval::new(0.5, 1.0).unwrap().to_string(), "[5e-1, 1e0]");
    let d = Dd::exact(0.5);
    assert_eq!(d.to_string(), "5e-1 + 0e0 +- 0e0");
    assert_eq!(serde_json::to_value(d).unwrap()["hi"], 0.5);
    assert_eq!(Tracked::exact(2.0).to_string(), "2e0 +- 0e0");

    let r = resultant_toolkit::roots::Interval::new(Bound::Open(ratio(-1, 2)), Bound::Unbounded)
        .unwrap();
    assert_eq!(r.to_string(), "(-1/2, inf)");
    assert_eq!(round_trip(&r), r);
    let bad = r#"{"lower":{"closed":"1"},"upper":{"closed":"0"}}"#;
    assert!(serde_json::from_str::<resultant_toolkit::roots::Interval>(bad).is_err());

    // real roots: the algebraic number reads back as the same number (checked by a Sturm count)
    let p = ZPoly::from_i64s(&[-2, 0, 1]);
    let roots = real_roots(
        &p,
        &resultant_toolkit::roots::Interval::real_line(),
        &RootOptions::default(),
    )
    .unwrap();
    let back: resultant_toolkit::roots::RealRoots = round_trip(&roots);
    assert_eq!(back.count, 2);
    for (a, b) in roots.roots.iter().zip(&back.roots) {
        assert_eq!(a.value, b.value);
        assert_eq!((&a.lo, &a.hi, &a.decimal), (&b.lo, &b.hi, &b.decimal));
    }
    let sqrt2 = &RealAlgebraic::real_roots(&p).unwrap()[1];
    assert_eq!(&round_trip(sqrt2), sqrt2);
    // an interval that does not isolate a root is refused
    let wrong = r#"{"polynomial":["-2","0","1"],"lo":"-2","hi":"2"}"#;
    assert!(serde_json::from_str::<RealAlgebraic>(wrong).is_err());
}

#[test]
fn polynomials_parse_with_from_str_and_round_trip_through_serde() {
    let mut rng = ChaCha8Rng::seed_from_u64(212);
    for _ in 0..40 {
        let deg = rng.random_range(0..8usize);
        let c: Vec<Rational> = (0..=deg).map(|_| random_rational(&mut rng, 70)).collect();
        let p = QPoly::new(c);
        // written by hand here, read by FromStr, and compared with parse_qpoly
        let text: Vec<String> = p
            .coeffs()
            .iter()
            .enumerate()
            .map(|(i, c)| format!("({c})*t^{i}"))
            .collect();
        let text = if text.is_empty() {
            "0".to_string()
        } else {
            text.join(" + ")
        };
        let parsed: QPoly = text.parse().unwrap();
        assert_eq!(parsed, p);
        assert_eq!(parse_qpoly(&text, "t").unwrap(), p);
        assert_eq!(round_trip(&p), p);
        let z = p.to_primitive_zpoly();
        assert_eq!(round_trip(&z), z);
    }
    assert_eq!("7".parse::<ZPoly>().unwrap(), ZPoly::from_i64s(&[7]));
    assert!("x + y".parse::<QPoly>().is_err());
    assert!("2 x".parse::<ZPoly>().is_err());
}

#[cfg(feature = "num")]
mod num {
    use super::*;
    use num_bigint::BigInt;
    use num_rational::BigRational;
    use resultant_toolkit::exact::num_interop::{FromNum, ToNum};
    use resultant_toolkit::exact::Natural;
    use std::str::FromStr;

    #[test]
    fn conversions_are_exact_on_huge_and_negative_values() {
        let mut rng = ChaCha8Rng::seed_from_u64(213);
        for bits in [1u32, 31, 32, 33, 64, 65, 500, 5000] {
            for _ in 0..20 {
                let q = random_rational(&mut rng, bits);
                let r: BigRational = q.to_num();
                // independent path: the decimal strings of both libraries (the numerator's
                // magnitude and the sign)
                let expected = BigRational::new(
                    BigInt::from_str(
                        &(if q < 0u32 { "-" } else { "" }.to_string()
                            + &q.to_numerator().to_string()),
                    )
                    .unwrap(),
                    BigInt::from_str(&q.to_denominator().to_string()).unwrap(),
                );
                assert_eq!(r, expected);
                assert_eq!(Rational::from_num(&r), q);
                let z = Integer::from_num(r.numer());
                assert_eq!(z.to_num(), *r.numer());
                assert_eq!(z.to_string(), r.numer().to_string());
                let n: Natural = q.to_denominator();
                assert_eq!(Natural::from_num(&n.to_num()), n);
                // a ring homomorphism: products and sums agree
                let s = random_rational(&mut rng, bits);
                assert_eq!((&q * &s).to_num(), &r * s.to_num());
                assert_eq!((&q + &s).to_num(), &r + s.to_num());
            }
        }
        assert_eq!(Integer::from(0).to_num(), BigInt::from(0));
        assert_eq!(
            Rational::from(0u32).to_num(),
            BigRational::from_integer(BigInt::from(0))
        );
    }

    #[test]
    #[allow(deprecated)]
    fn the_old_free_functions_still_work() {
        use resultant_toolkit::exact::num_interop::{
            bigrational_to_rational, rational_to_bigrational,
        };
        let q = ratio(-22, 7);
        assert_eq!(bigrational_to_rational(&rational_to_bigrational(&q)), q);
    }
}

#[cfg(feature = "nalgebra")]
mod nalgebra_conversions {
    use super::*;
    use nalgebra::{Quaternion, Vector3};
    use resultant_toolkit::gyrostat::stability::matrices_enclosed;
    use resultant_toolkit::nalgebra_interop::{matrix3, unit_quaternion, Attitude};

    #[test]
    fn quaternions_rotate_the_orbital_axes_onto_the_frame() {
        let mut rng = ChaCha8Rng::seed_from_u64(214);
        for _ in 0..4 {
            let p = random_problem(&mut rng);
            let solution = p.solve(&SolveRequest::digits(15));
            for (o, printed) in solution.orientations.iter().zip(&solution.printed) {
                let q = o.unit_quaternion();
                assert!((q * Vector3::x() - o.alpha_vector()).norm() < 1e-13);
                assert!((q * Vector3::y() - o.beta_vector()).norm() < 1e-13);
                assert!((q * Vector3::z() - o.gamma_vector()).norm() < 1e-13);
                assert!((o.rotation().matrix() - o.dcm()).norm() < 1e-13);
                // the printed strings give the same values
                assert!((printed.k_vector() - o.k_vector()).norm() < 1e-12);
                // storage [i, j, k, w] against the constructor's (w, i, j, k)
                let w: f64 = printed.quaternion[0].parse().unwrap();
                assert!((q.coords[3] - w).abs() < 1e-14 && (q.w - w).abs() < 1e-14);
            }
        }
        let raw = unit_quaternion(&[1.0, 0.0, 0.0, 1.0]);
        assert_eq!(
            raw,
            nalgebra::UnitQuaternion::from_quaternion(Quaternion::new(1.0, 0.0, 0.0, 1.0))
        );
    }

    #[test]
    fn stability_matrices_convert_entry_by_entry() {
        let p = worked();
        let (list, _) = p.orientations(&SolveOptions::for_digits(20));
        let o = &list[0];
        let (c, g) = matrices_enclosed(p.moments(), &o.beta, &o.gamma, &o.k);
        let (mc, mg) = (matrix3(&c), matrix3(&g));
        for r in 0..3 {
            for s in 0..3 {
                let mid = |x: &RationalInterval| {
                    resultant_toolkit::exact::rational_to_f64_nearest(&x.midpoint())
                };
                assert_eq!(mc[(r, s)], mid(&c[r][s]));
                assert_eq!(mg[(r, s)], mid(&g[r][s]));
            }
        }
        // G is skew-symmetric, C symmetric at an equilibrium (up to the enclosures' widths)
        assert!((mg + mg.transpose()).norm() < 1e-12);
        assert!((mc - mc.transpose()).norm() < 1e-12);
    }
}

#[test]
fn direct_and_stability_results_serialise_and_the_reports_are_the_cli_contract() {
    use resultant_toolkit::gyrostat::direct::report::{
        solution_json, DirectCounts, EquilibriaReport, EquilibriumReport,
    };
    use resultant_toolkit::gyrostat::direct::{
        bifurcations, DirectOptions, DirectProblem, LyapunovTest,
    };
    use resultant_toolkit::gyrostat::stability::{stability_report, StabilityCommandReport};
    use resultant_toolkit::gyrostat::FrameOptions;
    let j = [ratio(11, 10), ratio(3, 2), ratio(19, 10)];
    let k = [ratio(3, 10), ratio(-1, 5), ratio(1, 4)];
    let p = DirectProblem::from_rationals(j.clone(), k.clone()).unwrap();
    let s = p.solve(&DirectOptions::for_digits(12)).unwrap();
    // the raw solution: every equilibrium with its exact enclosures
    let raw = serde_json::to_value(&s).unwrap();
    assert_eq!(
        raw["equilibria"].as_array().unwrap().len(),
        s.equilibria.len()
    );
    let e0 = &raw["equilibria"][0];
    let lo: Rational = e0["alpha"][0]["lo"].as_str().unwrap().parse().unwrap();
    assert_eq!(lo, s.equilibria[0].alpha[0].lo);
    assert!(["generic", "eigenvector"].contains(&e0["branch"].as_str().unwrap()));
    assert_eq!(
        serde_json::to_value(LyapunovTest::PositiveDefinite).unwrap(),
        "positive_definite"
    );
    // the report is the CLI's JSON (solution_json, the contract of issue 20)
    let report = EquilibriaReport::new(&s, 12, &FrameOptions::default());
    let v = serde_json::to_value(&report).unwrap();
    assert_eq!(v, solution_json(&s, 12));
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(
        keys,
        ["ok", "counts", "continuum", "equilibria", "conventions"]
    );
    let counts: DirectCounts = round_trip(&report.counts);
    assert_eq!(counts.equilibria, Some(s.equilibria.len()));
    assert_eq!(
        counts.lyapunov.unwrap()
            + counts.gyroscopic.unwrap()
            + counts.unstable.unwrap()
            + counts.undecided.unwrap(),
        s.equilibria.len()
    );
    let e: EquilibriumReport = round_trip(&report.equilibria[0]);
    assert_eq!(e, report.equilibria[0]);
    // a continuum: null counts, the families
    let sym = DirectProblem::from_rationals(
        [ratio(1, 1), ratio(1, 1), ratio(3, 1)],
        [ratio(0, 1), ratio(0, 1), ratio(1, 2)],
    )
    .unwrap()
    .solve(&DirectOptions::for_digits(10))
    .unwrap();
    let v =
        serde_json::to_value(EquilibriaReport::new(&sym, 10, &FrameOptions::default())).unwrap();
    assert_eq!(v["counts"]["equilibria"], serde_json::Value::Null);
    assert_eq!(v["continua"][0]["symmetry_axis"], "e3");
    assert!(serde_json::to_value(&sym.continua).unwrap().is_array());
    // bifurcations along a ray: raw values are real algebraic numbers
    let b = bifurcations(
        &j,
        &[ratio(1, 1), ratio(2, 1), ratio(0, 1)],
        &ratio(8, 1),
        &DirectOptions::for_digits(12),
    )
    .unwrap();
    let bv = serde_json::to_value(&b).unwrap();
    assert_eq!(bv["values"].as_array().unwrap().len(), b.values.len());
    assert_eq!(bv["intervals"].as_array().unwrap().len(), b.intervals.len());
    assert_eq!(bv["kappa_max"], "8");
    // stability: the raw report and the command's report
    let gp = worked();
    let (list, continuum) = gp.orientations(&SolveOptions::for_digits(20));
    let with: Vec<_> = list
        .into_iter()
        .map(|o| {
            let r = stability_report(&gp, &o, &ratio(0, 1), 8).unwrap();
            (o, r)
        })
        .collect();
    let raw = serde_json::to_value(&with[0].1).unwrap();
    assert_eq!(raw["verdict"]["kind"], with[0].1.verdict.kind.as_str());
    assert_eq!(raw["c_eigenvalues"].as_array().unwrap().len(), 3);
    assert!(raw["ranges"]["pieces"].is_array());
    let cmd = StabilityCommandReport::new(&ratio(0, 1), continuum, &with, 8);
    let back: StabilityCommandReport = round_trip(&cmd);
    assert_eq!(back, cmd);
    assert_eq!(cmd.orientations[0].stability, with[0].1.to_object(8));
}

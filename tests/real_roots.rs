//! `roots::real_roots` (issue 18): `Method::Auto` (the float filter) against the exact methods
//! (`Exact`, `Sturm`, `Descartes`) and against `real_roots_report`, on the bench polynomials and
//! on random polynomials with clusters and multiple roots; and `resultant-cli roots --batch`.
//!
//! Agreement means: the same count, the same correctly rounded decimals and multiplicities, and
//! isolating intervals of the same roots (pairwise overlapping, in the same order); every
//! interval of `Auto` is checked to hold exactly one root by an independent Sturm count.
//! `REAL_ROOTS_CASES=N` raises the number of random cases (default 48, about 10 s; the same for
//! the polynomials in `x^g`).

use proptest::prelude::*;
use resultant_toolkit::exact::{ratio, Integer, Rational};
use resultant_toolkit::poly::{parse_qpoly, QPoly, ZPoly};
use resultant_toolkit::roots::{
    count_real_roots, real_roots, real_roots_report, Bound, Interval, Method, RealRoots,
    RootOptions,
};
use std::io::Write;
use std::process::{Command, Stdio};

fn run(p: &QPoly, iv: &Interval, method: Method, digits: usize) -> RealRoots {
    real_roots(
        p,
        iv,
        &RootOptions {
            digits,
            method,
            count_only: false,
        },
    )
    .unwrap()
}

/// Auto against the exact methods; `sturm` off for large degrees (slow Sturm sequences).
fn check_all(p: &QPoly, iv: &Interval, digits: usize, sturm: bool) -> RealRoots {
    let auto = run(p, iv, Method::Auto, digits);
    let z = p.to_primitive_zpoly();
    for r in &auto.roots {
        let c =
            count_real_roots(&z, &Interval::closed(r.lo.clone(), r.hi.clone()).unwrap()).unwrap();
        assert_eq!(c, 1, "interval [{}, {}] of {p}", r.lo, r.hi);
        // the RealAlgebraic value is the same root
        let (vl, vh) = r.value.interval();
        assert!(vl <= r.hi && r.lo <= vh);
    }
    let mut methods = vec![Method::Exact, Method::Descartes];
    if sturm {
        methods.push(Method::Sturm);
    }
    for m in methods {
        let e = run(p, iv, m, digits);
        assert_eq!(auto.count, e.count, "{m:?} count for {p}");
        for (a, b) in auto.roots.iter().zip(&e.roots) {
            assert_eq!(a.decimal, b.decimal, "{m:?} for {p}");
            assert_eq!(a.multiplicity, b.multiplicity, "{m:?} for {p}");
            assert!(
                a.lo <= b.hi && b.lo <= a.hi,
                "{m:?}: disjoint intervals for {p}"
            );
        }
        let c = real_roots(
            p,
            iv,
            &RootOptions {
                digits,
                method: m,
                count_only: true,
            },
        )
        .unwrap();
        assert_eq!(c.count, auto.count);
        assert!(c.roots.is_empty());
    }
    let rep = real_roots_report(p, iv, digits).unwrap();
    assert_eq!(rep.real_roots(), auto.count);
    for (a, b) in auto.roots.iter().zip(&rep.roots) {
        assert_eq!((&a.decimal, a.multiplicity), (&b.value, b.multiplicity));
    }
    for w in auto.roots.windows(2) {
        // closed intervals in increasing order; they may touch only at a point that is not a
        // root (the isolating cells of a cluster can share an end)
        assert!(w[0].hi <= w[1].lo, "not increasing for {p}");
        if w[0].hi == w[1].lo {
            assert_ne!(z.sign_at(&w[0].hi), 0, "shared end is a root for {p}");
        }
    }
    auto
}

fn bench_polys() -> Vec<(String, String)> {
    let text = include_str!("../benches/peers/roots_bench.jsonl");
    text.lines()
        .map(|l| {
            let v: serde_json::Value = serde_json::from_str(l).unwrap();
            (
                v["id"].as_str().unwrap().to_string(),
                v["poly"].as_str().unwrap().to_string(),
            )
        })
        .collect()
}

#[test]
fn bench_polynomials_agree_with_the_exact_methods() {
    let line = Interval::real_line();
    for (id, text) in bench_polys() {
        let p = parse_qpoly(&text, "x").unwrap();
        let sturm = p.degree().unwrap() <= 60;
        let r = check_all(&p, &line, 20, sturm);
        let expected = match id.as_str() {
            "chebyshev_t50" => 50,
            "mignotte_31" => 3,
            "wilkinson_20" => 20,
            "wilkinson_20_perturbed" => 10,
            "laguerre_20" => 20,
            "sparse_500" => 4,
            "multiple_200_3" => 2,
            "cluster_3_1e-40" => 5,
            _ => r.count,
        };
        assert_eq!(r.count, expected, "{id}");
    }
}

#[test]
fn hand_checked_values_and_intervals() {
    // Chebyshev T_50: roots cos((2k - 1) pi / 100); the largest is cos(pi/100)
    let t50 = bench_polys()
        .into_iter()
        .find(|x| x.0 == "chebyshev_t50")
        .unwrap()
        .1;
    let p = parse_qpoly(&t50, "x").unwrap();
    let r = run(&p, &Interval::real_line(), Method::Auto, 20);
    assert_eq!(r.roots[49].decimal, "0.99950656036573155700");
    assert_eq!((r.stats.substitution, r.stats.exact_windows), (2, 0));
    // x^500 - 2 x^250 + (1 - 10^-30): x^250 = 1 +- 10^-15, so x = +-(1 +- 10^-15)^(1/250)
    let s = bench_polys()
        .into_iter()
        .find(|x| x.0 == "sparse_500")
        .unwrap()
        .1;
    let p = parse_qpoly(&s, "x").unwrap();
    let r = run(&p, &Interval::real_line(), Method::Auto, 20);
    assert_eq!(r.stats.substitution, 250);
    assert_eq!(r.roots[3].decimal, "1.0000000000000000040");
    assert_eq!(r.roots[2].decimal, "0.99999999999999999600");
    // the paths the filter takes on the bench (docs/roots.md): T_50 without any exact window,
    // Mignotte's pair split by its critical point, W_20 by its integer roots
    let m = parse_qpoly("x^31 - 2*(100*x - 1)^2", "x").unwrap();
    let r = run(&m, &Interval::real_line(), Method::Auto, 20);
    assert_eq!(
        (r.count, r.stats.split_windows, r.stats.exact_windows),
        (3, 1, 0)
    );
    // the two roots 0.01 +- 7e-34 have the same 20 digits but disjoint intervals
    assert_eq!(r.roots[0].decimal, r.roots[1].decimal);
    assert!(r.roots[0].hi <= r.roots[1].lo);
    let w20 = bench_polys()
        .into_iter()
        .find(|x| x.0 == "wilkinson_20")
        .unwrap()
        .1;
    let r = run(
        &parse_qpoly(&w20, "x").unwrap(),
        &Interval::real_line(),
        Method::Auto,
        20,
    );
    for (i, x) in r.roots.iter().enumerate() {
        assert_eq!((&x.lo, &x.hi), (&Rational::from(i as i64 + 1), &x.lo));
    }
    // Wilkinson: exact integer roots
    let w = parse_qpoly("(x-1)*(x-2)*(x-3)*(x-4)*(x-5)*(x-6)*(x-7)*(x-8)", "x").unwrap();
    let r = run(&w, &Interval::real_line(), Method::Auto, 5);
    for (i, x) in r.roots.iter().enumerate() {
        assert_eq!(x.lo, Rational::from(i as i64 + 1));
        assert_eq!(x.lo, x.hi);
    }
    // interval ends on roots and cutting isolating intervals
    let p = parse_qpoly("(x^2 - 2)*(3*x - 1)*(x + 5)", "x").unwrap();
    let iv = Interval::new(Bound::Closed(ratio(1, 3)), Bound::Open(ratio(141, 100))).unwrap();
    assert_eq!(check_all(&p, &iv, 8, true).count, 1);
    let iv = Interval::new(Bound::Open(ratio(1, 3)), Bound::Closed(ratio(142, 100))).unwrap();
    let r = check_all(&p, &iv, 8, true);
    assert_eq!((r.count, r.roots[0].decimal.as_str()), (1, "1.4142136"));
}

/// `(x - c)` as an integer polynomial for the rational `c = num / 2^e`.
fn lin(num: i64, e: u32) -> ZPoly {
    ZPoly::new(vec![Integer::from(-num), Integer::from(1i64 << e)])
}

/// The product of `(2^e x - n)^m` for `(n, e, m)` in `roots` (see [`lin`]), of the
/// cluster `c, c + 10^-k, c + 2 10^-k, ...` (`n` roots) and of the quadratics `x^2 + b x + c`.
fn product_of(
    roots: &[(i64, u32, usize)],
    cluster: Option<(i64, u32, usize)>,
    quads: &[(i64, i64)],
) -> ZPoly {
    let mut p = ZPoly::from_i64s(&[1]);
    for (num, e, m) in roots {
        p = p.mul(&lin(*num, *e).pow(*m as u32));
    }
    if let Some((c, k, n)) = cluster {
        let mut scale = Integer::from(1);
        for _ in 0..k {
            scale *= Integer::from(10);
        }
        for j in 0..n as i64 {
            let f = ZPoly::new(vec![
                -(Integer::from(c) * &scale + Integer::from(j)),
                scale.clone(),
            ]);
            p = p.mul(&f);
        }
    }
    for (b, c) in quads {
        p = p.mul(&ZPoly::from_i64s(&[*c, *b, 1]));
    }
    p
}

fn cases() -> u32 {
    std::env::var("REAL_ROOTS_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(48)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    /// Random products of linear factors (some repeated), clusters `c, c + 10^-k` for large `k`,
    /// and quadratics (real or complex roots), with random interval ends (some on roots).
    #[test]
    fn auto_equals_the_exact_methods(
        roots in proptest::collection::vec((-40i64..40, 0u32..4, 1usize..4), 1..5),
        cluster in proptest::option::of((-9i64..9, 10u32..60, 2usize..4)),
        quads in proptest::collection::vec((-20i64..20, -20i64..20), 0..3),
        lo in proptest::option::of(-12i64..12),
        width in 0i64..30,
        digits in 3usize..30,
    ) {
        let p = product_of(&roots, cluster, &quads);
        let q = p.to_qpoly();
        let iv = match lo {
            None => Interval::real_line(),
            Some(l) => Interval::closed(ratio(l, 2), ratio(l + width, 2)).unwrap(),
        };
        let sturm = p.degree().unwrap_or(0) <= 24;
        check_all(&q, &iv, digits, sturm);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases() / 4 + 1, ..ProptestConfig::default() })]

    /// Wilkinson-type products of many distinct integers (the integer-root path of the filter,
    /// which proves all roots by zero signs), some repeated (the square-free part is then such
    /// a product), and near misses that must go the float way: one factor replaced by
    /// `2x - 1`, `x^2 + 1` or the cluster `c, c + 10^-k`.
    #[test]
    fn integer_root_products_equal_the_exact_methods(
        ints in proptest::collection::btree_set(-30i64..30, 14..22),
        repeat in proptest::option::of(0usize..14),
        miss in 0u8..4,
        digits in 3usize..30,
    ) {
        let mut roots: Vec<(i64, u32, usize)> = ints.iter().map(|&r| (r, 0, 1)).collect();
        if let Some(i) = repeat {
            roots[i].2 = 2;
        }
        let (mut cluster, mut quads) = (None, vec![]);
        match miss {
            1 => roots[0] = (1, 1, 1),
            2 => {
                roots.remove(0);
                quads.push((0, 1));
            }
            3 => {
                roots.remove(0);
                cluster = Some((2, 30, 2));
            }
            _ => {}
        }
        let p = product_of(&roots, cluster, &quads);
        check_all(&p.to_qpoly(), &Interval::real_line(), digits, false);
    }
}

fn cli_batch(args: &[&str], input: &str) -> (i32, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
    )
}

#[test]
fn roots_batch_lines_in_order_with_errors_naming_the_field() {
    let input = [
        r#"{"id": "t50", "poly": "x^3 - 2*x + 1", "var": "x", "interval": ["0", "inf"], "digits": 20}"#,
        "",
        r#"{"id": 2, "poly": "y^2 - 2"}"#,
        r#"{"id": "bad-poly", "poly": "x^^2"}"#,
        r#"{"id": "bad-digits", "poly": "x^2 - 2", "digits": 0}"#,
        r#"{"id": "bad-interval", "poly": "x^2 - 2", "interval": ["inf", "0"]}"#,
        r#"{"id": "null-interval", "poly": "x^2 - 2", "interval": null, "digits": 5}"#,
        r#"{"id": "unknown", "poly": "x", "colour": 1}"#,
        r#"not json"#,
    ]
    .join("\n");
    let (code, out) = cli_batch(&["roots", "--batch", "-"], &input);
    assert_eq!(code, 0);
    let lines: Vec<serde_json::Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 8);
    assert_eq!(lines[0]["id"], "t50");
    // x^3 - 2x + 1 = (x - 1)(x^2 + x - 1): roots in [0, inf): 0.618..., 1
    assert_eq!(lines[0]["real_roots"], 2);
    assert_eq!(lines[0]["roots"][0]["value"], "0.61803398874989484820");
    assert_eq!(lines[0]["roots"][1]["value"], "1.0000000000000000000");
    // the same fields as `roots --format json`, plus "id" first
    let (_, single) = cli_batch(
        &[
            "roots",
            "--poly",
            "x^3 - 2*x + 1",
            "--interval",
            "0,inf",
            "--format",
            "json",
        ],
        "",
    );
    let single: serde_json::Value = serde_json::from_str(single.trim()).unwrap();
    let mut with_id = serde_json::Map::new();
    with_id.insert("id".into(), "t50".into());
    with_id.extend(single.as_object().unwrap().clone());
    assert_eq!(lines[0], serde_json::Value::Object(with_id));
    assert_eq!(lines[1]["id"], 2);
    assert_eq!(lines[1]["real_roots"], 2);
    for (i, field) in [(2, "poly"), (3, "digits"), (4, "interval"), (6, "colour")] {
        assert_eq!(lines[i]["ok"], false, "{}", lines[i]);
        assert_eq!(lines[i]["error"]["field"], field, "{}", lines[i]);
    }
    assert_eq!(lines[5]["roots"][1]["value"], "1.4142");
    assert_eq!(lines[7]["error"]["field"], serde_json::Value::Null);
    assert_eq!(lines[7]["line"], 9);
    // parallel: the same lines in the same order
    let (code, out2) = cli_batch(&["roots", "--batch", "-", "--jobs", "2"], &input);
    assert_eq!(code, 0);
    assert_eq!(out, out2);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    /// Polynomials `r(x^g)` (the substitution path, `src/roots/substitute.rs`): `r` a product of
    /// linear factors with dyadic roots (some repeated, some negative, some `g`-th powers of
    /// rationals), a cluster `c, c + 10^-k, ...`, and quadratics; `g` from 2 to 7, so that the
    /// roots of `r` map to `+-|zeta|^(1/g)` (even `g`) or `sign(zeta) |zeta|^(1/g)` (odd `g`).
    #[test]
    fn auto_equals_the_exact_methods_in_x_to_the_g(
        roots in proptest::collection::vec((-30i64..30, 0u32..3, 1usize..3), 1..4),
        cluster in proptest::option::of((1i64..9, 8u32..40, 2usize..3)),
        quads in proptest::collection::vec((-9i64..9, -9i64..9), 0..2),
        g in 2usize..8,
        lo in proptest::option::of(-6i64..6),
        width in 0i64..12,
        digits in 3usize..40,
    ) {
        let r = product_of(&roots, cluster, &quads);
        // p(x) = r(x^g)
        let mut coeffs = vec![Integer::from(0); (r.coeffs().len() - 1) * g + 1];
        for (i, c) in r.coeffs().iter().enumerate() {
            coeffs[i * g] = c.clone();
        }
        let p = ZPoly::new(coeffs);
        prop_assume!(p.degree().unwrap_or(0) <= 120);
        let q = p.to_qpoly();
        let iv = match lo {
            None => Interval::real_line(),
            Some(l) => Interval::closed(ratio(l, 4), ratio(l + width, 4)).unwrap(),
        };
        let sturm = p.degree().unwrap_or(0) <= 24;
        check_all(&q, &iv, digits, sturm);
    }
}

/// The routes of `Method::Auto` on the bench (issue 18, fifth pass): the bounded exact race
/// (budgeted VCA, then the float-guided snap with exact Newton steps) for `W_20 + 2^-23 x^19`
/// and Laguerre `L_20`, whose `f64` approximations are well separated; not for Mignotte's
/// close pair nor the `10^-40` cluster (the float tiers with critical-point splits). The
/// answers are the exact methods' in every case (`check_all`).
#[test]
fn exact_race_routes_on_the_bench() {
    let line = Interval::real_line();
    for (id, text) in bench_polys() {
        let p = parse_qpoly(&text, "x").unwrap();
        let r = check_all(&p, &line, 20, false);
        let raced = r.stats.exact_race > 0;
        match id.as_str() {
            "wilkinson_20_perturbed" | "laguerre_20" => {
                assert!(raced, "{id}: {:?}", r.stats);
                assert_eq!(r.stats.exact_race, r.count, "{id}");
            }
            "mignotte_31" | "cluster_3_1e-40" | "random30_0" | "wilkinson_20" => {
                assert!(!raced, "{id}: {:?}", r.stats)
            }
            _ => {}
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases() / 2 + 1, ..ProptestConfig::default() })]

    /// Perturbed Wilkinson-type products `prod (x - r_i) + x^(n-1) / 2^k` (ill-conditioned
    /// real roots next to complex pairs: the exact race and the exact Newton steps of the
    /// refinement) and products with a close pair or a repeated factor, at up to 40 digits.
    #[test]
    fn perturbed_integer_products_equal_the_exact_methods(
        ints in proptest::collection::btree_set(-20i64..20, 10..20),
        k in 8u32..40,
        close in proptest::option::weighted(0.2, 20u32..50),
        repeat in any::<bool>(),
        digits in 3usize..40,
    ) {
        let mut p = ZPoly::from_i64s(&[1]);
        for &r in &ints {
            p = p.mul(&lin(r, 0));
        }
        let n = p.degree().unwrap();
        let scale = Integer::from(1) << k as u64;
        let mut c: Vec<Integer> = p.coeffs().iter().map(|x| x * &scale).collect();
        c[n - 1] += Integer::from(1);
        let mut q = ZPoly::new(c);
        if let Some(e) = close {
            // a root pair 2^-e apart near 1/3
            let t = Integer::from(1) << e as u64;
            let a = ZPoly::new(vec![-(&t), Integer::from(3) * &t]);
            let b = ZPoly::new(vec![-(&t) - Integer::from(3), Integer::from(3) * &t]);
            q = q.mul(&a).mul(&b);
        }
        if repeat {
            q = q.mul(&lin(3, 1).pow(2));
        }
        check_all(&q.to_qpoly(), &Interval::real_line(), digits, false);
    }
}

/// A float-proved root at 0 (its disc centred on 0: Newton starts at the root, the
/// double-double iteration's relative correction is `0 / 0`), at few and many digits.
#[test]
fn root_at_zero_in_a_float_bracket() {
    for text in [
        "x^3 - x",
        "x^5 - 2*x",
        "x^7 - 3*x^3 + x",
        "(x^2 - 2)*x*(x - 1/3)",
    ] {
        let p = parse_qpoly(text, "x").unwrap();
        for digits in [3, 20, 45] {
            let r = check_all(&p, &Interval::real_line(), digits, true);
            assert!(r.roots.iter().any(|x| x.lo == 0 && x.hi == 0), "{text}");
        }
    }
}

/// A fixed family through the race: `W_n + 2^-k x^(n-1)` and shifted, scaled Wilkinson-type
/// products, against the exact methods at 5, 20 and 40 digits; most of them are raced (the
/// `f64` discs fail, the approximations are well separated), which the count checks so that
/// the family keeps exercising that route.
#[test]
fn exact_race_family_equals_the_exact_methods() {
    let mut raced = 0;
    let mut total = 0;
    for n in [14i64, 17, 20] {
        for k in [12u32, 23, 31] {
            for shift in [0i64, -7] {
                let mut p = ZPoly::from_i64s(&[1]);
                for r in 1..=n {
                    p = p.mul(&lin(r + shift, 0));
                }
                let m = p.degree().unwrap();
                let scale = Integer::from(1) << k as u64;
                let mut c: Vec<Integer> = p.coeffs().iter().map(|x| x * &scale).collect();
                c[m - 1] += Integer::from(1);
                let q = ZPoly::new(c).to_qpoly();
                for digits in [5, 20, 40] {
                    let r = check_all(&q, &Interval::real_line(), digits, false);
                    total += 1;
                    if r.stats.exact_race > 0 {
                        raced += 1;
                    }
                }
            }
        }
    }
    assert!(raced * 2 >= total, "only {raced} of {total} raced");
}

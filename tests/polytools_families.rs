//! Hard families through the library functions behind `resultant-cli roots` and `res`
//! ([`real_roots_report`], [`resultant`] on [`MPoly`] coefficients), against independent truths:
//! closed forms, Sturm counts (a second algorithm), and exact evaluation of the printed values.

use resultant_toolkit::exact::{parse_number, Integer, Rational};
use resultant_toolkit::poly::{parse_mpoly, MPoly, QPoly, ZPoly};
use resultant_toolkit::resultant::{resultant, sylvester_resultant};
use resultant_toolkit::roots::{count_real_roots, real_roots_report, Interval, RootsReport};

fn z(c: &[i64]) -> ZPoly {
    ZPoly::from_i64s(c)
}

fn pow10(k: i64) -> Rational {
    let t = (0..k.unsigned_abs()).fold(Rational::from(1), |acc, _| acc * Rational::from(10));
    if k >= 0 {
        t
    } else {
        Rational::from(1) / t
    }
}

/// The unit in the last place of a value printed with `format_significant`.
fn ulp(v: &str) -> Rational {
    let v = v.trim_start_matches('-');
    if let Some((m, e)) = v.split_once('e') {
        let frac = m.split_once('.').map_or(0, |(_, f)| f.len()) as i64;
        pow10(e.parse::<i64>().unwrap() - frac)
    } else {
        pow10(-(v.split_once('.').map_or(0, |(_, f)| f.len()) as i64))
    }
}

/// Checks a report against the square-free part by Sturm counts (independent of VCA): each
/// closed interval holds exactly one root, the value is that root rounded (the root is within
/// half an ulp of the printed value), the intervals increase, and the count is `truth`.
fn check(p: &ZPoly, r: &RootsReport, digits: usize, truth: usize) {
    assert_eq!(r.real_roots(), truth);
    assert_eq!(
        count_real_roots(p, &Interval::real_line()).unwrap(),
        truth,
        "Sturm count"
    );
    let s = &r.squarefree;
    for w in r.roots.windows(2) {
        assert!(w[0].hi < w[1].lo);
    }
    for x in &r.roots {
        let iv = Interval::closed(x.lo.clone(), x.hi.clone()).unwrap();
        assert_eq!(count_real_roots(s, &iv).unwrap(), 1, "isolating");
        let v = parse_number(&x.value).unwrap();
        let h = ulp(&x.value) / Rational::from(2);
        let lo = (&v - &h).max(x.lo.clone());
        let hi = (&v + &h).min(x.hi.clone());
        assert!(lo <= hi, "value {} outside [{}, {}]", x.value, x.lo, x.hi);
        let near = Interval::closed(lo, hi).unwrap();
        assert_eq!(
            count_real_roots(s, &near).unwrap(),
            1,
            "rounding of {}",
            x.value
        );
        let sig = x
            .value
            .trim_start_matches('-')
            .split('e')
            .next()
            .unwrap()
            .replace('.', "");
        assert_eq!(
            sig.trim_start_matches('0').len().max(1),
            digits.min(sig.len())
        );
    }
}

fn report(p: &ZPoly, digits: usize) -> RootsReport {
    real_roots_report(&p.to_qpoly(), &Interval::real_line(), digits).unwrap()
}

fn wilkinson(n: i64) -> ZPoly {
    (1..=n).fold(z(&[1]), |acc, k| acc.mul(&z(&[-k, 1])))
}

#[test]
fn wilkinson_20_integer_roots_exact() {
    let p = wilkinson(20);
    let r = report(&p, 20);
    check(&p, &r, 20, 20);
    for (k, x) in r.roots.iter().enumerate() {
        assert_eq!(x.lo, Rational::from(k as i64 + 1));
        assert_eq!(x.multiplicity, 1);
    }
    assert_eq!(r.roots[19].value, "20.000000000000000000");
}

#[test]
fn wilkinson_perturbed_by_2_pow_minus_23() {
    // x^19 coefficient -210 - 2^-23: ten real roots (Wilkinson 1963), 20.846908... the largest
    let p = wilkinson(20)
        .scale(&(Integer::from(1) << 23u64))
        .sub(&ZPoly::monomial(Integer::from(1), 19));
    let r = report(&p, 25);
    check(&p, &r, 25, 10);
    assert!(
        r.roots[9].value.starts_with("20.8469"),
        "{}",
        r.roots[9].value
    );
    assert!(
        r.roots[8].value.starts_with("8.9172"),
        "{}",
        r.roots[8].value
    );
}

#[test]
fn mignotte_two_roots_within_a_pow_minus_n_half() {
    // x^30 - 2 (100 x - 1)^2: two roots 1/100 (1 +- 10^-30 / sqrt 2)
    let n = 30;
    let p =
        ZPoly::monomial(Integer::from(1), n).sub(&z(&[-1, 100]).pow(2).scale(&Integer::from(2)));
    let r = report(&p, 40);
    check(&p, &r, 40, 4);
    let close: Vec<_> = r
        .roots
        .iter()
        .filter(|x| x.value.starts_with("0.0099999") || x.value.starts_with("0.0100000"))
        .collect();
    assert_eq!(close.len(), 2);
    let gap = &close[1].hi - &close[0].lo;
    assert!(gap < pow10(-30) && gap > 0u32);
}

#[test]
fn chebyshev_50_all_real() {
    // T_{k+1} = 2x T_k - T_{k-1}
    let (mut a, mut b) = (z(&[1]), z(&[0, 1]));
    for _ in 1..50 {
        let c = z(&[0, 2]).mul(&b).sub(&a);
        a = b;
        b = c;
    }
    let r = report(&b, 20);
    check(&b, &r, 20, 50);
    for (i, x) in r.roots.iter().enumerate() {
        // roots cos((2k - 1) pi / 100), k = 50 - i
        let k = 50 - i as i32;
        let c = ((2 * k - 1) as f64 * std::f64::consts::PI / 100.0).cos();
        let v: f64 = x.value.parse().unwrap();
        assert!((v - c).abs() < 1e-14, "{v} vs {c}");
    }
}

#[test]
fn multiple_roots_have_their_multiplicities() {
    // (x - 1)^3 (3x + 2)^2 (x^2 - 2) (x^2 + 1)^4
    let p = z(&[-1, 1])
        .pow(3)
        .mul(&z(&[2, 3]).pow(2))
        .mul(&z(&[-2, 0, 1]))
        .mul(&z(&[1, 0, 1]).pow(4));
    let r = report(&p, 15);
    check(&p, &r, 15, 4);
    assert_eq!(r.degree, 15);
    assert_eq!(r.squarefree_degree(), 6);
    let m: Vec<usize> = r.roots.iter().map(|x| x.multiplicity).collect();
    assert_eq!(m, vec![1, 2, 3, 1]);
    assert_eq!(r.roots[1].value, "-0.666666666666667");
    // independent multiplicity check: the order of vanishing of p at the rational roots
    for (x, root) in [(Rational::from_signeds(-2, 3), 2), (Rational::from(1), 3)] {
        let mut d = p.clone();
        let mut k = 0;
        while d.sign_at(&x) == 0 {
            d = d.derivative();
            k += 1;
        }
        assert_eq!(k, root);
    }
}

#[test]
fn no_real_roots() {
    for p in [
        z(&[1, 0, 1]),
        z(&[1, 0, 0, 0, 1]).mul(&z(&[3, 1, 1])),
        z(&[7]),
    ] {
        let r = report(&p, 10);
        check(&p, &r, 10, 0);
    }
}

#[test]
fn sparse_degree_500_near_double_roots() {
    // x^500 - 2 x^250 + 1 - 10^-30 = (x^250 - 1)^2 - 10^-30: x^250 = 1 +- 10^-15, four real roots
    let p = parse_mpoly("x^500 - 2*x^250 + 1 - 1e-30")
        .unwrap()
        .to_qpoly("x")
        .unwrap();
    let r = real_roots_report(&p, &Interval::real_line(), 20).unwrap();
    assert_eq!(r.real_roots(), 4);
    // (1 - 1e-15)^(1/250) = 1 - 4e-18 - ..., (1 + 1e-15)^(1/250) = 1 + 4e-18 - ...
    assert!(r.roots[2].value.starts_with("0.99999999999999999"));
    assert!(r.roots[3].value.starts_with("1.00000000000000000"));
    for x in &r.roots {
        // exact check of the enclosure: p changes sign across it
        let z = p.to_primitive_zpoly();
        assert_ne!(z.sign_at(&x.lo), z.sign_at(&x.hi));
    }
}

fn mpoly_res(f: &str, g: &str, var: &str) -> MPoly {
    let f = parse_mpoly(f).unwrap().to_univariate(var);
    let g = parse_mpoly(g).unwrap().to_univariate(var);
    resultant(&f, &g)
}

fn gcd(a: u32, b: u32) -> u32 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

#[test]
fn res_of_binomials_closed_form() {
    // Res(x^m - a, x^n - b) = [(-1)^(m/d) (b^(m/d) - a^(n/d))]^d, d = gcd(m, n)
    for (m, n) in [(2u32, 3u32), (3, 2), (4, 6), (5, 5), (6, 4), (1, 7)] {
        let r = mpoly_res(&format!("x^{m} - a"), &format!("x^{n} - b"), "x");
        let d = gcd(m, n);
        let base = parse_mpoly(&format!("b^{} - a^{}", m / d, n / d)).unwrap();
        let base = if (m / d) % 2 == 1 { base.neg() } else { base };
        assert_eq!(r, base.pow(d as u64).unwrap(), "m = {m}, n = {n}");
        // the Sylvester determinant (a second algorithm) agrees
        let f = parse_mpoly(&format!("x^{m} - a"))
            .unwrap()
            .to_univariate("x");
        let g = parse_mpoly(&format!("x^{n} - b"))
            .unwrap()
            .to_univariate("x");
        assert_eq!(
            sylvester_resultant(&f, m as usize, &g, n as usize).unwrap(),
            r
        );
    }
}

fn cyclotomic(n: i64) -> ZPoly {
    let mut p = ZPoly::monomial(Integer::from(1), n as usize).sub(&z(&[1]));
    for d in 1..n {
        if n % d == 0 {
            p = p.div_exact(&cyclotomic(d)).unwrap();
        }
    }
    p
}

#[test]
fn res_of_cyclotomic_polynomials() {
    // Apostol: for m > n > 1, Res(Phi_m, Phi_n) = p^phi(n) if m / n is a power of a prime p,
    // else 1
    let phi = |n: i64| (1..=n).filter(|k| gcd(*k as u32, n as u32) == 1).count() as u32;
    for (m, n, expect) in [
        (6, 3, 2i64.pow(phi(3))),
        (12, 3, 2i64.pow(phi(3))),
        (15, 3, 5i64.pow(phi(3))),
        (9, 3, 3i64.pow(phi(3))),
        (10, 6, 1),
        (15, 5, 3i64.pow(phi(5))),
        (30, 6, 5i64.pow(phi(6))),
        (35, 7, 5i64.pow(phi(7))),
        (12, 2, 1),
    ] {
        let f = MPoly::from_qpoly(&cyclotomic(m).to_qpoly(), "x").unwrap();
        let g = MPoly::from_qpoly(&cyclotomic(n).to_qpoly(), "x").unwrap();
        let r = resultant(&f.to_univariate("x"), &g.to_univariate("x"));
        assert_eq!(r, MPoly::from_i64(expect), "Res(Phi_{m}, Phi_{n})");
        let zr = resultant(&cyclotomic(m), &cyclotomic(n));
        assert_eq!(zr, Integer::from(expect));
    }
    let _ = QPoly::zero();
}

//! Real algebraic numbers: comparison, signs, correctly rounded f64 and decimal output.

mod roots_common;
use roots_common::*;

use resultant_toolkit::exact::{f64_exact, Integer, Rational};
use resultant_toolkit::poly::ZPoly;
use resultant_toolkit::roots::*;
use std::cmp::Ordering;

fn ra(r: &Rational) -> RealAlgebraic {
    RealAlgebraic::from_rational(r)
}

/// Checks `d = x.to_f64()` against the definition: `x` lies between the midpoints of `d` and its
/// neighbours (comparisons only, no rounding code involved).
fn check_f64(x: &RealAlgebraic) {
    let d = x.to_f64();
    let e = f64_exact(d).unwrap();
    let lo = (f64_exact(d.next_down()).unwrap() + &e) >> 1u64;
    let hi = (f64_exact(d.next_up()).unwrap() + &e) >> 1u64;
    assert!(ra(&lo) <= *x && *x <= ra(&hi), "{x} rounds to {d}");
}

/// Checks a decimal string against the definition: `|x - v| <= 10^e / 2` for the unit `10^e` of
/// the last significant digit.
fn check_decimal(x: &RealAlgebraic, s: &str, digits: usize) {
    let (mant, exp) = match s.split_once('e') {
        Some((m, e)) => (m.to_string(), e.parse::<i64>().unwrap()),
        None => (s.to_string(), 0),
    };
    let neg = mant.starts_with('-');
    let m = mant.trim_start_matches('-');
    let frac_len = m.split_once('.').map_or(0, |(_, f)| f.len()) as i64;
    let digits_only: String = m.chars().filter(|c| c.is_ascii_digit()).collect();
    let sig = digits_only.trim_start_matches('0').len();
    // a positional integer may carry padding zeros beyond the significant digits
    let pad = if frac_len == 0 && sig > digits {
        sig - digits
    } else {
        0
    };
    assert_eq!(sig - pad, digits, "{s}");
    assert!(digits_only[digits_only.len() - pad..]
        .chars()
        .all(|c| c == '0'));
    let pow10 = |e: i64| {
        let t = Rational::from(Integer::from(10).pow(e.unsigned_abs()));
        if e >= 0 {
            t
        } else {
            Rational::from(1) / t
        }
    };
    let scale = exp - frac_len;
    let mut v = Rational::from(digits_only.parse::<Integer>().unwrap()) * pow10(scale);
    if neg {
        v = -v;
    }
    let half = pow10(scale + pad as i64) >> 1u64;
    assert!(
        ra(&(&v - &half)) <= *x && *x <= ra(&(&v + &half)),
        "{x} vs {s}"
    );
}

use resultant_toolkit::poly::Ring;

#[test]
fn sqrt_two_and_friends() {
    let r = RealAlgebraic::real_roots(&z(&[-2, 0, 1])).unwrap();
    assert_eq!(r.len(), 2);
    assert_eq!(r[1].to_f64(), std::f64::consts::SQRT_2);
    assert_eq!(r[0].to_f64(), -std::f64::consts::SQRT_2);
    assert_eq!(r[1].to_decimal(20), "1.4142135623730950488");
    assert_eq!(r[0].to_decimal(4), "-1.414");
    let phi = RealAlgebraic::real_roots(&z(&[-1, -1, 1])).unwrap();
    assert_eq!(phi[1].to_decimal(15), "1.61803398874989");
    assert_eq!(phi[1].to_f64(), 1.618033988749895);
    let cbrt2 = RealAlgebraic::real_roots(&z(&[-2, 0, 0, 1])).unwrap();
    assert_eq!(cbrt2[0].to_decimal(10), "1.259921050");
    // large and small magnitudes
    let big = RealAlgebraic::real_roots(&z(&[-2, 0, 1]).add(&z(&[-2, 0, 0]))).unwrap();
    let _ = big;
    let p_big = ZPoly::new(vec![
        -(Integer::from(2) * Integer::from(10).pow(60)),
        Integer::from(0),
        Integer::from(1),
    ]);
    let b = RealAlgebraic::real_roots(&p_big).unwrap();
    assert_eq!(b[1].to_decimal(5), "1.4142e30");
    let p_small = ZPoly::new(vec![
        Integer::from(-2),
        Integer::from(0),
        Integer::from(10).pow(40),
    ]);
    let s = RealAlgebraic::real_roots(&p_small).unwrap();
    assert_eq!(s[1].to_decimal(5), "1.4142e-20");
    assert_eq!(s[0].to_decimal(3), "-1.41e-20");
    check_f64(&s[1]);
    check_f64(&b[1]);
}

#[test]
fn exact_rational_roots_round_half_to_even() {
    // (8x - 1)(8x - 3)(8x - 5)(x^2 + 1)
    let p = z(&[-1, 8])
        .mul(&z(&[-3, 8]))
        .mul(&z(&[-5, 8]))
        .mul(&z(&[1, 0, 1]));
    let r = RealAlgebraic::real_roots(&p).unwrap();
    assert_eq!(r.len(), 3);
    // 1/8 sits inside a VCA cell (not met at a bisection point): the interval brackets it
    let (lo, hi) = r[0].interval();
    assert!(lo <= q(1, 8) && q(1, 8) <= hi);
    assert_eq!(r[0].to_decimal(2), "0.12");
    assert_eq!(r[1].to_decimal(2), "0.38");
    assert_eq!(r[2].to_decimal(2), "0.62");
    assert_eq!(r[2].to_decimal(3), "0.625");
    assert_eq!(r[2].to_decimal(5), "0.62500");
    // a non-dyadic rational root: 1/3
    let t = RealAlgebraic::real_roots(&z(&[-1, 3]).mul(&z(&[-2, 0, 1]))).unwrap();
    assert!(t[1].to_rational().is_none_or(|v| v == q(1, 3)));
    assert_eq!(t[1].to_decimal(6), "0.333333");
    assert_eq!(t[1].to_f64(), 1.0 / 3.0);
    assert_eq!(ra(&q(0, 1)).to_decimal(5), "0");
    assert_eq!(ra(&q(-999, 1000)).to_decimal(2), "-1.0");
    assert_eq!(ra(&q(12345, 1)).to_decimal(2), "12000");
}

#[test]
fn root_on_a_rounding_boundary_is_decided_exactly() {
    // 0.125 is the boundary between 0.12 and 0.13; as a root of an irreducible-free product it is
    // met exactly by the splitting step: (1000 x - 125)(x^2 - 5)
    let p = z(&[-125, 1000]).mul(&z(&[-5, 0, 1]));
    let r = RealAlgebraic::new(&p, &q(1, 10), &q(2, 10)).unwrap();
    assert_eq!(r.to_decimal(2), "0.12");
    // a double midpoint as a root: 1 + 2^-53 lies halfway between 1 and 1 + 2^-52 (ties to 1)
    let m = Rational::from(1) + (Rational::from(1) >> 53u64);
    let p = linear(&m).mul(&z(&[-3, 0, 1]));
    let x = RealAlgebraic::new(&p, &q(1, 2), &q(3, 2)).unwrap();
    assert_eq!(x.to_f64(), 1.0);
    let m3 = Rational::from(1) + (Rational::from(3) >> 53u64);
    let x3 = RealAlgebraic::new(&linear(&m3).mul(&z(&[-3, 0, 1])), &q(1, 2), &q(3, 2)).unwrap();
    assert_eq!(x3.to_f64(), 1.0 + 4.0 * f64::EPSILON / 2.0);
}

#[test]
fn correctly_rounded_outputs_on_planted_polynomials() {
    for seed in 0..12u64 {
        let (p, _) = planted(500 + seed, 2, 2, 1, 30, false);
        for x in RealAlgebraic::real_roots(&p).unwrap() {
            check_f64(&x);
            for digits in [1usize, 7, 17, 30] {
                let s = x.to_decimal(digits);
                check_decimal(&x, &s, digits);
            }
        }
    }
}

#[test]
fn equality_through_different_defining_polynomials() {
    let a = RealAlgebraic::real_roots(&z(&[-2, 0, 1])).unwrap();
    // (x^2 - 2)(x - 3)(x^2 + 7) and x^4 - 4 = (x^2 - 2)(x^2 + 2)
    let b =
        RealAlgebraic::real_roots(&z(&[-2, 0, 1]).mul(&z(&[-3, 1])).mul(&z(&[7, 0, 1]))).unwrap();
    let c = RealAlgebraic::real_roots(&z(&[-4, 0, 0, 0, 1])).unwrap();
    assert_eq!(a[1], b[1]);
    assert_eq!(a[1], c[1]);
    assert_eq!(a[0], c[0]);
    assert_eq!(a[1].compare(&b[2]), Ordering::Less);
    // sqrt 2 against a 40-digit rational approximation above and below it
    let above =
        q(1, 1) * Rational::from_sci_string_simple("1.414213562373095048801688724209698078570");
    let below =
        q(1, 1) * Rational::from_sci_string_simple("1.414213562373095048801688724209698078569");
    assert!(a[1] < ra(&above));
    assert!(a[1] > ra(&below));
    assert!(ra(&above) > ra(&below));
    // sqrt 2 given by an interval with rational ends, and with a root at an end
    let n = RealAlgebraic::new(&z(&[-2, 0, 1]), &q(141, 100), &q(142, 100)).unwrap();
    assert_eq!(n, a[1]);
    let e = RealAlgebraic::new(&z(&[-1, 0, 1]), &q(1, 1), &q(2, 1)).unwrap();
    assert_eq!(e.to_rational(), Some(q(1, 1)));
    let mut v = [
        c[1].clone(),
        ra(&q(3, 2)),
        a[0].clone(),
        b[2].clone(),
        ra(&q(-3, 2)),
    ];
    v.sort();
    let f: Vec<f64> = v.iter().map(|x| x.to_f64()).collect();
    assert_eq!(
        f,
        vec![
            -1.5,
            -std::f64::consts::SQRT_2,
            std::f64::consts::SQRT_2,
            1.5,
            3.0
        ]
    );
}

trait SciParse {
    fn from_sci_string_simple(s: &str) -> Rational;
}
impl SciParse for Rational {
    fn from_sci_string_simple(s: &str) -> Rational {
        resultant_toolkit::exact::parse_number(s).unwrap()
    }
}

#[test]
fn close_roots_compare_correctly() {
    let mut p = ZPoly::monomial(Integer::from(1), 28);
    p = p.sub(&z(&[-1, 100]).pow(2).scale(&Integer::from(2)));
    let r = RealAlgebraic::real_roots(&p).unwrap();
    assert_eq!(r.len(), 4);
    assert_eq!(r[1].compare(&r[2]), Ordering::Less);
    assert_eq!(r[2].compare(&r[1]), Ordering::Greater);
    assert_eq!(r[1].compare(&r[1].clone()), Ordering::Equal);
    // 1/100 lies between them
    let mid = ra(&q(1, 100));
    assert!(r[1] < mid && mid < r[2]);
    assert!(r[1].to_f64() <= r[2].to_f64());
}

#[test]
fn signs_at_algebraic_numbers() {
    let r = RealAlgebraic::real_roots(&z(&[-2, 0, 1])).unwrap();
    assert_eq!(r[1].sign_of(&z(&[-4, 0, 0, 0, 1])), 0);
    assert_eq!(r[1].sign_of(&z(&[-3, 2])), -1);
    assert_eq!(r[0].sign_of(&z(&[0, 1])), -1);
    // x^3 - 2x - 1/... : sign of 1393 x - 1970 at sqrt 2 (1970/1393 = 1.41421392... > sqrt 2)
    assert_eq!(r[1].sign_of(&z(&[-1970, 1393])), -1);
    assert_eq!(r[1].sign_of(&z(&[-2785, 0, 1393])), 1); // 1393 x^2 - 2785 = 1393 * 2 - 2785 = 1
                                                        // against refinement on planted data
    for seed in 0..10u64 {
        let (p, _) = planted(900 + seed, 2, 1, 0, 10, false);
        let (qq, _) = planted(950 + seed, 1, 1, 0, 6, false);
        let qq = if seed % 3 == 0 { qq.mul(&p) } else { qq };
        for x in RealAlgebraic::real_roots(&p).unwrap() {
            let s = x.sign_of(&qq);
            // independent: refine until Q has no root in the closed interval, or gcd decides 0
            let g = x.polynomial().gcd(&qq);
            let (lo, hi) = x.interval();
            let expected = if lo == hi {
                qq.sign_at(&lo)
            } else if g.degree().unwrap_or(0) > 0 && g.sign_at(&lo) * g.sign_at(&hi) < 0 {
                0
            } else {
                let mut y = x.clone();
                let mut bits = 8;
                loop {
                    let (l, h) = y.interval();
                    if l == h {
                        break qq.sign_at(&l);
                    }
                    if count_real_roots(&qq, &Interval::closed(l.clone(), h).unwrap()).unwrap() == 0
                    {
                        break qq.sign_at(&l);
                    }
                    bits += 8;
                    y.refine(bits);
                }
            };
            assert_eq!(s, expected, "seed {seed}, {x}");
        }
    }
}

#[test]
fn refinement_gives_certified_widths() {
    let p = z(&[-5, 0, 0, 3, 0, 1]);
    for x in RealAlgebraic::real_roots(&p).unwrap() {
        let mut y = x.clone();
        y.refine(300);
        let (lo, hi) = y.interval();
        assert!(&hi - &lo <= Rational::from(1) >> 300u64);
        assert!(p.sign_at(&lo) * p.sign_at(&hi) < 0);
        assert_eq!(y, x);
        let mut w = x.clone();
        w.refine_relative(80);
        let (lo, hi) = w.interval();
        assert!(
            (&hi - &lo) * Rational::from(Integer::from(1) << 80u64)
                <= lo.clone().max(-lo.clone()).min(hi.clone().max(-hi))
        );
    }
    let _ = <Integer as Ring>::one();
}

#[test]
fn decimals_of_roots_next_to_exact_roots_terminate() {
    // (2x - 1)(10x - 3)(10x - 7): the raw VCA cells around the irrational-free roots 3/10, 7/10
    // touch the exact dyadic root 1/2; every root must still print, correctly rounded
    use resultant_toolkit::poly::ZPoly;
    use resultant_toolkit::roots::RealAlgebraic;
    let p = ZPoly::from_i64s(&[-1, 2])
        .mul(&ZPoly::from_i64s(&[-3, 10]))
        .mul(&ZPoly::from_i64s(&[-7, 10]));
    let roots = RealAlgebraic::real_roots(&p).unwrap();
    let shown: Vec<String> = roots.iter().map(|r| r.to_decimal(5)).collect();
    assert_eq!(shown, vec!["0.30000", "0.50000", "0.70000"]);
}

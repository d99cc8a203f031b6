//! Tests of the interval arithmetic against exact rational arithmetic (malachite `Rational`).
//!
//! Reference twins: the elementary functions are checked against Taylor series evaluated in exact
//! rational arithmetic with an explicit remainder bound, and pi against Machin's formula.

use super::*;
use crate::exact::{f64_exact, Integer};
use proptest::prelude::*;

fn q(x: f64) -> Rational {
    f64_exact(x).unwrap()
}

fn qi(n: i64) -> Rational {
    Rational::from(Integer::from(n))
}

fn qabs(x: &Rational) -> Rational {
    if x < &qi(0) {
        -x.clone()
    } else {
        x.clone()
    }
}

/// sin x and cos x by Taylor series in exact arithmetic, with the Lagrange remainder bound:
/// returns (sin_approx, cos_approx, bound) with |true - approx| <= bound for both.
fn sin_cos_ref(x: &Rational, terms: u32) -> (Rational, Rational, Rational) {
    let mut s = qi(0);
    let mut c = qi(0);
    let mut t = qi(1); // x^n / n!
    for n in 0..(2 * terms) {
        match n % 4 {
            0 => c += &t,
            1 => s += &t,
            2 => c -= &t,
            _ => s -= &t,
        }
        t = t * x / qi(n as i64 + 1);
    }
    (s, c, qabs(&t))
}

/// Enclosure check: [lo, hi] contains every point of [v - b, v + b].
fn encloses(iv: &Interval, v: &Rational, b: &Rational) -> bool {
    iv.contains_rational(&(v - b)) && iv.contains_rational(&(v + b))
}

/// atan(x) for rational x with |x| <= 1/2 by its alternating series, with the remainder bound.
fn atan_ref(x: &Rational, terms: u32) -> (Rational, Rational) {
    let x2 = x * x;
    let mut p = x.clone();
    let mut s = qi(0);
    for j in 0..terms {
        let t = &p / qi(2 * j as i64 + 1);
        if j % 2 == 0 {
            s += t;
        } else {
            s -= t;
        }
        p *= &x2;
    }
    let b = qabs(&p) / qi(2 * terms as i64 + 1);
    (s, b)
}

fn interval_strategy() -> impl Strategy<Value = Interval> {
    (-1.0e6f64..1.0e6, 0.0f64..10.0, any::<bool>()).prop_map(|(a, w, point)| {
        if point {
            Interval::point(a)
        } else {
            Interval::new(a, a + w).unwrap()
        }
    })
}

/// Sample points of an interval as exact rationals: both ends and the exact midpoint.
fn samples(x: &Interval) -> Vec<Rational> {
    let (a, b) = (q(x.lo), q(x.hi));
    let m = (&a + &b) / qi(2);
    vec![a, b, m]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn add_sub_mul_div_contain_exact_results(x in interval_strategy(), y in interval_strategy()) {
        let (s, d, p) = (x + y, x - y, x * y);
        let quo = x / y;
        for a in samples(&x) {
            for b in samples(&y) {
                prop_assert!(s.contains_rational(&(&a + &b)));
                prop_assert!(d.contains_rational(&(&a - &b)));
                prop_assert!(p.contains_rational(&(&a * &b)));
                if b != qi(0) {
                    prop_assert!(quo.contains_rational(&(&a / &b)));
                }
            }
        }
    }

    #[test]
    fn sqr_powi_contain_exact_powers(x in interval_strategy(), n in 0i32..7) {
        let x = Interval::new(x.lo / 1e5, x.hi / 1e5).unwrap();
        let s = x.sqr();
        prop_assert!(s.lo >= 0.0);
        let pn = x.powi(n);
        for a in samples(&x) {
            prop_assert!(s.contains_rational(&(&a * &a)));
            let mut e = qi(1);
            for _ in 0..n { e *= &a; }
            prop_assert!(pn.contains_rational(&e));
            if a != qi(0) {
                prop_assert!(x.powi(-n).contains_rational(&(qi(1) / &e)));
            }
        }
    }

    #[test]
    fn sqrt_brackets_exactly(x in 0.0f64..1e12) {
        let r = Interval::point(x).sqrt().unwrap();
        let (l, h) = (q(r.lo), q(r.hi));
        prop_assert!(&l * &l <= q(x) && q(x) <= &h * &h);
        prop_assert!(r.width() <= 4.0 * f64::EPSILON * x.sqrt().max(f64::MIN_POSITIVE));
    }

    #[test]
    fn sin_cos_points_contain_rational_taylor(x in -8.0f64..8.0) {
        let (s, c, b) = sin_cos_ref(&q(x), 40);
        let si = Interval::point(x).sin();
        let ci = Interval::point(x).cos();
        prop_assert!(encloses(&si, &s, &b), "sin {x}: {si}");
        prop_assert!(encloses(&ci, &c, &b), "cos {x}: {ci}");
        prop_assert!(si.width() < 2e-15 && ci.width() < 2e-15, "{} {}", si.width(), ci.width());
    }

    #[test]
    fn sin_cos_ranges_contain_inner_points(a in -8.0f64..8.0, w in 0.0f64..3.0, t in 0.0f64..1.0) {
        let x = Interval::new(a, a + w).unwrap();
        let p = (a + t * w).clamp(x.lo, x.hi);
        let (s, c, b) = sin_cos_ref(&q(p), 40);
        prop_assert!(encloses(&x.sin(), &s, &b));
        prop_assert!(encloses(&x.cos(), &c, &b));
    }

    #[test]
    fn tan_contains_rational_quotient(x in -1.5f64..1.5) {
        let (s, c, b) = sin_cos_ref(&q(x), 40);
        // |s/c - (s+e1)/(c+e2)| is tiny; bound it crudely: c >= cos(1.5) > 0.07.
        let t = Interval::point(x).tan();
        let v = &s / &c;
        let bound = &b * qi(1000);
        prop_assert!(encloses(&t, &v, &bound), "tan {x}: {t}");
        prop_assert!(t.width() < 1e-12 * v_abs_f64(&v).max(1.0));
    }

    #[test]
    fn atan_is_certified_by_rational_tangent(x in -50.0f64..50.0) {
        // tan is increasing on (-pi/2, pi/2): atan x in [lo, hi] iff tan lo <= x <= tan hi.
        let a = Interval::point(x).atan();
        let h = std::f64::consts::FRAC_PI_2 + 1e-9;
        prop_assert!(a.lo > -h && a.hi < h);
        let (sl, cl, bl) = sin_cos_ref(&q(a.lo), 40);
        let (sh, ch, bh) = sin_cos_ref(&q(a.hi), 40);
        // upper bound of tan(lo) and lower bound of tan(hi), with remainders (cos > 0 here)
        let tan_lo_upper = (&sl + &bl) / (&cl - &bl);
        let tan_hi_lower = (&sh - &bh) / (&ch + &bh);
        let xq = q(x);
        prop_assert!(&cl - &bl > qi(0) && &ch - &bh > qi(0));
        prop_assert!(tan_lo_upper <= xq && xq <= tan_hi_lower, "atan {x}: {a}");
        prop_assert!(a.width() <= 16.0 * f64::EPSILON * x.atan().abs().max(1e-300), "{}", a.width());
    }

    #[test]
    fn atan_small_matches_series(x in -0.5f64..0.5) {
        let (v, b) = atan_ref(&q(x), 60);
        prop_assert!(encloses(&Interval::point(x).atan(), &v, &b));
    }
}

fn v_abs_f64(v: &Rational) -> f64 {
    crate::exact::rational_to_f64_nearest(v).abs()
}

#[test]
fn pi_enclosure_is_proved_by_machin() {
    // pi = 16 atan(1/5) - 4 atan(1/239)
    let (a, ba) = atan_ref(&(qi(1) / qi(5)), 40);
    let (b, bb) = atan_ref(&(qi(1) / qi(239)), 15);
    let pi = qi(16) * a - qi(4) * b;
    let err = qi(16) * ba + qi(4) * bb;
    assert!(err < q(1e-40));
    let p = Interval::pi();
    assert!(encloses(&p, &pi, &err));
    assert_eq!(p.lo.next_up(), p.hi);
    let h = Interval::half_pi();
    assert!(encloses(&h, &(&pi / qi(2)), &err));
    // the correction term used by the argument reduction: pi/2 - FRAC_PI_2 in HALF_PI_ERR
    let e = super::elementary::HALF_PI_ERR;
    let d = &pi / qi(2) - q(std::f64::consts::FRAC_PI_2);
    assert!(encloses(&e, &d, &err));
}

#[test]
fn sign_is_decided_only_when_proved() {
    assert_eq!(Interval::new(1e-300, 1.0).unwrap().sign(), Some(1));
    assert_eq!(Interval::new(-2.0, -1e-300).unwrap().sign(), Some(-1));
    assert_eq!(Interval::point(0.0).sign(), Some(0));
    assert_eq!(Interval::new(-1e-300, 1e-300).unwrap().sign(), None);
    assert_eq!(Interval::new(0.0, 1.0).unwrap().sign(), None);
    // (1/3) * 3 - 1 is zero in the reals, but its enclosure cannot prove it
    let t = Interval::ratio(1, 3) * Interval::point(3.0) - Interval::point(1.0);
    assert!(t.contains(0.0) && t.sign().is_none());
}

#[test]
fn sin_of_pi_multiples_encloses_zero_and_extremes() {
    for k in -6i64..=6 {
        let x = Interval::pi() * Interval::point(k as f64);
        let s = x.sin();
        assert!(s.contains(0.0), "sin({k} pi) = {s}");
        assert!(s.width() <= x.width() + 1e-15, "{s} for x = {x}");
        let c = x.cos();
        let v = if k.rem_euclid(2) == 0 { 1.0 } else { -1.0 };
        assert!(c.contains(v));
    }
    // a range over a maximum of sin reaches exactly 1 (clamped)
    let r = Interval::new(1.0, 2.0).unwrap().sin();
    assert_eq!(r.hi, 1.0);
    assert!(r.lo < 0.8415 && r.lo > 0.84);
    // a wide interval gives [-1, 1]
    let w = Interval::new(0.0, 7.0).unwrap().sin();
    assert_eq!((w.lo, w.hi), (-1.0, 1.0));
}

#[test]
fn tan_near_pole_is_entire_and_atan_of_infinity_is_half_pi() {
    let t = Interval::half_pi().tan();
    assert_eq!(t, Interval::ENTIRE);
    let a = Interval::new(1.0, f64::INFINITY).unwrap().atan();
    assert!(a.contains(std::f64::consts::FRAC_PI_4) && a.contains_interval(&Interval::half_pi()));
}

#[test]
fn division_by_interval_with_zero_is_entire() {
    let x = Interval::point(1.0) / Interval::new(-1.0, 1.0).unwrap();
    assert_eq!(x, Interval::ENTIRE);
    assert!(Interval::new(-4.0, -1.0).unwrap().sqrt().is_none());
    let s = Interval::new(-1.0, 4.0).unwrap().sqrt().unwrap();
    assert!(s.lo == 0.0 && s.contains(2.0));
}

#[test]
fn libm_values_lie_within_a_few_ulps_of_the_enclosures() {
    // Not a guarantee of libm, a sanity check of tightness: the enclosure is a few ulps wide and
    // the platform value is at most one ulp outside it.
    for i in 0..2000 {
        let x = -20.0 + 0.0201 * i as f64;
        let s = Interval::point(x).sin();
        let l = x.sin();
        assert!(s.lo.next_down() <= l && l <= s.hi.next_up(), "{x}");
        let a = Interval::point(x).atan();
        assert!(a.lo.next_down() <= x.atan() && x.atan() <= a.hi.next_up());
    }
}

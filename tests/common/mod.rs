//! Shared generators of exact test instances.
#![allow(dead_code)]

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::{norm_squared, parse_number, Rational, RationalInterval};
use resultant_toolkit::gyrostat::{Branch, Orientation, Problem, Realises, SolveOptions};

/// A random rational point `(c, s)` on the unit circle (`c^2 + s^2 = 1` exactly).
pub fn circle_point(rng: &mut ChaCha8Rng) -> (Rational, Rational) {
    let t = Rational::from_signeds(rng.random_range(-30i64..=30), rng.random_range(1i64..=25));
    let one = Rational::from(1u32);
    let d = &one + &t * &t;
    ((&one - &t * &t) / &d, Rational::from(2u32) * &t / &d)
}

/// A random exact unit vector with all components nonzero.
pub fn random_unit(rng: &mut ChaCha8Rng) -> [Rational; 3] {
    loop {
        let p = Rational::from_signeds(rng.random_range(-30i64..=30), rng.random_range(1i64..=25));
        let q = Rational::from_signeds(rng.random_range(-30i64..=30), rng.random_range(1i64..=25));
        let one = Rational::from(1u32);
        let s2 = &p * &p + &q * &q;
        let d = &one + &s2;
        let two = Rational::from(2u32);
        let mut v = [&two * &p / &d, &two * &q / &d, (&one - &s2) / &d];
        let k = rng.random_range(0..3);
        v.swap(k, 2);
        if v.iter().all(|c| *c != 0u32) {
            assert_eq!(norm_squared(&v), 1u32);
            return v;
        }
    }
}

/// Three distinct sorted positive integer moments.
pub fn random_moments(rng: &mut ChaCha8Rng) -> [Rational; 3] {
    let mut j: Vec<i64> = Vec::new();
    while j.len() < 3 {
        let m = rng.random_range(1i64..=40);
        if !j.contains(&m) {
            j.push(m);
        }
    }
    j.sort();
    [0, 1, 2].map(|i| Rational::from(j[i]))
}

/// A random generic exact instance.
pub fn random_problem(rng: &mut ChaCha8Rng) -> Problem {
    Problem::new(random_moments(rng), random_unit(rng), random_unit(rng)).unwrap()
}

/// `true` if two enclosures intersect.
pub fn meet(a: &RationalInterval, b: &RationalInterval) -> bool {
    !(a.hi < b.lo || b.hi < a.lo)
}

/// `true` if the frame enclosures of two orientations intersect componentwise.
pub fn same_frame(g: &Orientation, c: &Orientation) -> bool {
    (0..3).all(|i| meet(&g.alpha[i], &c.alpha[i]) && meet(&g.gamma[i], &c.gamma[i]))
}

/// A random unit vector of doubles (normalised in floating point, so unit only to ~1e-16).
pub fn random_float_unit(rng: &mut ChaCha8Rng) -> [f64; 3] {
    loop {
        let v: [f64; 3] = [0, 1, 2].map(|_| rng.random_range(-1.0..1.0));
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if n > 0.1 {
            return v.map(|c| c / n);
        }
    }
}

/// An instance of the 53-bit-float family: moments and vectors are random doubles taken at
/// their exact binary values (the vectors are unit only within the float tolerance).
pub fn random_float_problem(rng: &mut ChaCha8Rng) -> Problem {
    use resultant_toolkit::gyrostat::{InputOptions, Number};
    let mut j: [f64; 3] = [0, 1, 2].map(|_| rng.random_range(0.1..10.0));
    j.sort_by(|a, b| a.total_cmp(b));
    let a = random_float_unit(rng);
    let b = random_float_unit(rng);
    Problem::from_numbers(
        j.map(Number::Float),
        a.map(Number::Float),
        b.map(Number::Float),
        InputOptions::default(),
    )
    .expect("a random float instance is valid")
}

/// An exact unit vector with 53-bit rational parameters: the stereographic image of a random
/// point of doubles (R then has ~2000-bit coefficients).
pub fn random_wide_unit(rng: &mut ChaCha8Rng) -> [Rational; 3] {
    use resultant_toolkit::exact::f64_exact;
    let p = f64_exact(rng.random_range(-2.0..2.0)).unwrap();
    let q = f64_exact(rng.random_range(-2.0..2.0)).unwrap();
    let one = Rational::from(1u32);
    let two = Rational::from(2u32);
    let s2 = &p * &p + &q * &q;
    let d = &one + &s2;
    [&two * &p / &d, &two * &q / &d, (&one - &s2) / &d]
}

/// Checks the full answer of `p` against the circle method: counts for `b` and for the mirror
/// equal (from `orientations` and from `counts`), every generic orientation has exactly one
/// circle twin, residuals below 1e-20.
pub fn check_against_circle(p: &Problem, opts: &SolveOptions, label: &str) {
    let (list, cont) = p.orientations(opts);
    let (cb, cont_b) = p.circle_orientations(opts);
    let (cm, cont_m) = p.mirror().circle_orientations(opts);
    assert_eq!(cont, cont_b || cont_m);
    let nb = list
        .iter()
        .filter(|o| o.realises != Realises::Mirror)
        .count();
    let nm = list.iter().filter(|o| o.realises != Realises::B).count();
    let self_mirror = p.b()[1] == 0u32;
    assert_eq!(nb, cb.len(), "{label}: b count ({p:?})");
    assert_eq!(
        nm,
        if self_mirror { cb.len() } else { cm.len() },
        "{label}: mirror count"
    );
    let c = p.counts();
    assert_eq!(
        (c.orientations_b, c.orientations_mirror),
        (nb, nm),
        "{label}: counts()"
    );
    for g in list.iter().filter(|o| o.branch == Branch::Generic) {
        let twins = if g.realises == Realises::Mirror {
            &cm
        } else {
            &cb
        };
        assert_eq!(
            twins.iter().filter(|c| same_frame(g, c)).count(),
            1,
            "{label}: twin of a generic orientation"
        );
    }
    let tiny = parse_number("1e-20").unwrap();
    for o in &list {
        assert!(o.residual < tiny, "{label}: residual");
    }
}

/// Near-degenerate instances: nearly equal moments, `b` close to a special-branch coincidence
/// (`a_alpha` or `a_gamma` within `1e-12 .. 1e-6` of `+-a_i`), `b` close to `+-a`. The filter
/// may decline any of them; whenever it answers, it must agree with the exact path.
pub fn near_degenerate(rng: &mut ChaCha8Rng) -> Problem {
    use rand::Rng;
    let eps = Rational::from_signeds(1, 10i64.pow(rng.random_range(6..=12)));
    let one = Rational::from(1u32);
    let a = random_unit(rng);
    let kind = rng.random_range(0..3);
    let j = if kind == 0 {
        // J2 within eps of J1 or of J3
        let j1 = Rational::from(rng.random_range(1i64..=5));
        let j3 = &j1 + Rational::from(rng.random_range(1i64..=5));
        let j2 = if rng.random_bool(0.5) {
            &j1 + &eps
        } else {
            &j3 - &eps
        };
        [j1, j2, j3]
    } else {
        random_moments(rng)
    };
    let b = match kind {
        1 => {
            // a_gamma (or a_alpha) = +-a_i + eps, the rest of b on the circle of that height
            let i = rng.random_range(0..3);
            let sign = if rng.random_bool(0.5) {
                one.clone()
            } else {
                -one.clone()
            };
            let h = &sign * &a[i] + &eps;
            let (c, s) = circle_point(rng);
            // the exact unit vector with stereographic parameter rho (c, s), where
            // rho = sqrt((1 - h)/(1 + h)) in f64: third component h + O(1e-16), far below eps
            let hf = resultant_toolkit::exact::rational_to_f64_nearest(&h).clamp(-0.999, 0.999);
            let rho = resultant_toolkit::exact::f64_exact(((1.0 - hf) / (1.0 + hf)).sqrt())
                .expect("finite");
            let (p, q) = (&rho * &c, &rho * &s);
            let s2 = &p * &p + &q * &q;
            let d = &one + &s2;
            let two = Rational::from(2u32);
            let v = [&two * &p / &d, &two * &q / &d, (&one - &s2) / &d];
            if rng.random_bool(0.5) {
                [v[2].clone(), v[1].clone(), v[0].clone()]
            } else {
                v
            }
        }
        _ => {
            // b within ~eps of +-a
            let sign = if rng.random_bool(0.5) {
                one.clone()
            } else {
                -one.clone()
            };
            let v = [0, 1, 2].map(|i| {
                &sign * &a[i]
                    + if i == 0 {
                        eps.clone()
                    } else {
                        Rational::from(0u32)
                    }
            });
            resultant_toolkit::exact::normalize_unit_vector(&v)
                .map(|n| n.vector)
                .unwrap_or(v)
        }
    };
    Problem::new(j, a, b).unwrap_or_else(|_| random_problem(rng))
}

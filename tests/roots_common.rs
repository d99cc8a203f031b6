//! Shared helpers for the roots integration tests (included with `mod`).
#![allow(dead_code)]

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::{Integer, Rational};
use resultant_toolkit::poly::ZPoly;

pub fn z(c: &[i64]) -> ZPoly {
    ZPoly::from_i64s(c)
}

pub fn q(n: i64, d: i64) -> Rational {
    Rational::from_signeds(n, d)
}

/// `d x - n` for the rational `n / d`.
pub fn linear(r: &Rational) -> ZPoly {
    let (n, d) = r.to_numerator_and_denominator();
    let n = if *r < 0 {
        -Integer::from(n)
    } else {
        Integer::from(n)
    };
    ZPoly::new(vec![-n, Integer::from(d)])
}

/// A random integer with exactly `bits` bits (top bit set), random sign.
pub fn random_int(rng: &mut ChaCha8Rng, bits: u64) -> Integer {
    let mut x = Integer::from(1);
    for _ in 1..bits {
        x = (x << 1u64) + Integer::from(rng.random_range(0..2u32));
    }
    if rng.random_bool(0.5) {
        -x
    } else {
        x
    }
}

pub fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// A planted polynomial: product of distinct linear factors `b x - a` (random rationals with
/// `bits`-bit parts), real-rooted quadratics `(x - c)^2 - D` with `D > 0` non-square (irrational
/// roots) and positive definite quadratics `x^2 + e`, optional multiplicities.
/// Returns the polynomial and the planted number of distinct real roots.
pub fn planted(
    seed: u64,
    n_lin: usize,
    n_quad: usize,
    n_complex: usize,
    bits: u64,
    mult: bool,
) -> (ZPoly, usize) {
    let mut r = rng(seed);
    let mut p = z(&[1]);
    let mut rats: Vec<Rational> = Vec::new();
    while rats.len() < n_lin {
        let a = random_int(&mut r, bits);
        let mut b = random_int(&mut r, bits);
        if b < 0 {
            b = -b;
        }
        let x = Rational::from_integers(a, b);
        if !rats.contains(&x) {
            rats.push(x);
        }
    }
    for x in &rats {
        let f = linear(x);
        let e = if mult { r.random_range(1..4u32) } else { 1 };
        p = p.mul(&f.pow(e));
    }
    let mut quads: Vec<(i64, i64)> = Vec::new();
    while quads.len() < n_quad {
        let c = r.random_range(-50..50i64);
        let d = r.random_range(2..200i64);
        let s = (d as f64).sqrt() as i64;
        if s * s == d || (s + 1) * (s + 1) == d || quads.contains(&(c, d)) {
            continue;
        }
        quads.push((c, d));
        // (x - c)^2 - d = x^2 - 2c x + c^2 - d
        p = p.mul(&z(&[c * c - d, -2 * c, 1]));
    }
    for _ in 0..n_complex {
        let e = r.random_range(1..1000i64);
        let s = r.random_range(-20..20i64);
        // (x - s)^2 + e
        p = p.mul(&z(&[s * s + e, -2 * s, 1]));
    }
    let scale = random_int(&mut r, 8);
    (p.scale(&scale), rats.len() + 2 * quads.len())
}

/// Chebyshev `T_n` by the three-term recurrence.
pub fn chebyshev(n: usize) -> ZPoly {
    let mut a = z(&[1]);
    let mut b = z(&[0, 1]);
    if n == 0 {
        return a;
    }
    for _ in 1..n {
        let c = b.mul(&z(&[0, 2])).sub(&a);
        a = b;
        b = c;
    }
    b
}

/// Wilkinson's `prod_{i=1}^{n} (x - i)`.
pub fn wilkinson(n: i64) -> ZPoly {
    let mut p = z(&[1]);
    for i in 1..=n {
        p = p.mul(&z(&[-i, 1]));
    }
    p
}

/// Fraction-free Bareiss determinant over `Z` (the independent twin for subresultants).
pub fn det(mut m: Vec<Vec<Integer>>) -> Integer {
    let n = m.len();
    if n == 0 {
        return Integer::from(1);
    }
    let mut sign = 1i32;
    let mut prev = Integer::from(1);
    for k in 0..n - 1 {
        if m[k][k] == 0 {
            let Some(r) = (k + 1..n).find(|&r| m[r][k] != 0) else {
                return Integer::from(0);
            };
            m.swap(k, r);
            sign = -sign;
        }
        for i in k + 1..n {
            for j in k + 1..n {
                let v = &m[i][j] * &m[k][k] - &m[i][k] * &m[k][j];
                m[i][j] = resultant_toolkit::poly::Ring::div_exact(&v, &prev).unwrap();
            }
        }
        prev = m[k][k].clone();
    }
    let d = m[n - 1][n - 1].clone();
    if sign < 0 {
        -d
    } else {
        d
    }
}

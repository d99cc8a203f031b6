//! The norms `N(det C)` and `N(D)` of the `k_beta` ranges: the coefficients of `P(mu)` and
//! the discriminant exactly over `Z[phi]`, then the norm by word-size modular arithmetic
//! (evaluation at integer `k_beta`, interpolation, Chinese remaindering) with a proved bound
//! on its coefficients (`docs/stability.md`, "The norms").
//!
//! **Integral form.** Let `m` be the monic defining polynomial (over `Q`, degree `n`) of
//! `theta*` and `a` the lcm of its denominators: `phi = a theta` is a root of the monic
//! `M(phi) = a^n m(phi / a)` over `Z`. With `s` the lcm of the denominators of `beta`,
//! `gamma`, `k0` written in powers of `phi`, and `j_d` that of `J`, put `B = s beta`,
//! `Gamma = s gamma`, `K0 = s k0` (in `Z[phi]`), `hat J = j_d J`. The matrix
//! `hat J L^2 + (s j_d G) L + s^2 j_d C` (`L = s lambda`) has entries in `Z[phi, k_beta]`
//! (the moment enters as `j_d (K0 + k_beta B)`), so the coefficients
//! `p^_i = j_d^3 s^(6 - 2i) p_i` of its determinant in `L^2` and the discriminant
//! `D^ = j_d^12 s^12 D` of the cubic `p^` lie in `Z[phi][k_beta]`: they are computed exactly
//! there (integer arithmetic modulo the monic `M`, no rational gcds), from `C` and
//! `g = (G32, G13, G21)` by the symmetric identity `det(A + [g]) = det A + g^T A g`
//! (`formulas::float_signs`), after checking exactly that `C` is symmetric and `G` skew (`G`
//! only when the discriminant is wanted; else `None`: the caller uses the exact field
//! arithmetic). Each is divided by the gcd of all its
//! integer coefficients (`F`), a positive constant.
//!
//! **Norm.** `Res_phi(M, F) = prod_j F(phi_j, k_beta)` is in `Z[k_beta]`, a nonzero constant
//! times `Res_theta(m, f)` (same square-free primitive part, which is what the ranges use).
//! Modulo a prime `p` it is the determinant of the multiplication by `F mod p` on
//! `F_p[phi]/(M mod p)` (fraction-free elimination), taken at `k_beta = 0, 1, .., n deg F`
//! and interpolated. Its coefficients are bounded by those of `(F^+)^n`,
//! `F^+_i = sum_l |F_il| R^l` with `R` Fujiwara's bound on the roots of `M` (base-2 logarithms
//! rounded up); primes in `(2^59, 2^60)` are taken until their product exceeds four times the
//! bound, so the symmetric residues (Garner's mixed radix) are the coefficients exactly.

// numeric kernels over small fixed arrays: explicit indices are clearer than iterators
#![allow(clippy::needless_range_loop)]

use super::formulas::{cubic_discriminant, gyroscopic, matmul, skew, stiffness, Arith, M3};
use crate::exact::traits::{AddMulAssign, Lcm, SignificantBits, SubMulAssign};
use crate::exact::{Integer, Natural, Rational};
use crate::poly::{QPoly, ZPoly};
use std::sync::Mutex;

/// The largest field degree handled here (the circle quartic gives at most 4).
const MAX_N: usize = 8;
/// Every prime used lies in `(2^59, 2^60)`.
const PRIME_BITS_LOWER: f64 = 59.0;
/// Rounding slack (bits) added by every operation of the majorant arithmetic.
const EPS: f64 = 1e-6;

// ---------------------------------------------------------------------------------------------
// Montgomery arithmetic modulo a prime p < 2^60 (so that sums of 16 products fit REDC's range)

#[derive(Clone, Copy, Debug)]
struct Mont {
    p: u64,
    /// `-p^-1 mod 2^64`.
    pinv: u64,
    /// `2^64 mod p` (the Montgomery form of 1).
    r1: u64,
    /// `2^128 mod p`.
    r2: u64,
}

impl Mont {
    fn new(p: u64) -> Mont {
        let mut inv: u64 = 1;
        for _ in 0..6 {
            inv = inv.wrapping_mul(2u64.wrapping_sub(p.wrapping_mul(inv)));
        }
        let r1 = ((1u128 << 64) % p as u128) as u64;
        let r2 = ((r1 as u128 * r1 as u128) % p as u128) as u64;
        Mont {
            p,
            pinv: inv.wrapping_neg(),
            r1,
            r2,
        }
    }

    /// `t 2^-64 mod p` for `t < p 2^64`.
    #[inline(always)]
    fn redc(&self, t: u128) -> u64 {
        let m = (t as u64).wrapping_mul(self.pinv);
        let u = ((t + m as u128 * self.p as u128) >> 64) as u64;
        if u >= self.p {
            u - self.p
        } else {
            u
        }
    }

    #[inline(always)]
    fn mul(&self, a: u64, b: u64) -> u64 {
        self.redc(a as u128 * b as u128)
    }

    #[inline(always)]
    fn add(&self, a: u64, b: u64) -> u64 {
        let s = a + b;
        if s >= self.p {
            s - self.p
        } else {
            s
        }
    }

    #[inline(always)]
    fn sub(&self, a: u64, b: u64) -> u64 {
        if a >= b {
            a - b
        } else {
            a + self.p - b
        }
    }

    fn enter(&self, x: u64) -> u64 {
        self.mul(x % self.p, self.r2)
    }

    fn leave(&self, x: u64) -> u64 {
        self.redc(x as u128)
    }

    #[cfg(test)]
    fn of_i64(&self, x: i64) -> u64 {
        let v = self.enter(x.unsigned_abs());
        if x < 0 {
            self.sub(0, v)
        } else {
            v
        }
    }

    fn pow(&self, a: u64, mut e: u64) -> u64 {
        let mut r = self.r1;
        let mut b = a;
        while e > 0 {
            if e & 1 == 1 {
                r = self.mul(r, b);
            }
            b = self.mul(b, b);
            e >>= 1;
        }
        r
    }

    /// The inverse (Montgomery form in, Montgomery form out) of a nonzero element.
    fn inv(&self, a: u64) -> u64 {
        self.pow(a, self.p - 2)
    }

    /// `|x| mod p` in normal form: Horner in base `2^64` from the top limb, `r <- r 2^64 +
    /// limb`, with `r 2^64 = REDC(r * (2^128 mod p))` (one Montgomery product per limb instead
    /// of a 128-bit division).
    fn natural(&self, x: &Natural) -> u64 {
        let mut r: u64 = 0;
        for limb in x.limbs().rev() {
            r = self.add(self.mul(r, self.r2), limb % self.p);
        }
        r
    }

    /// `x mod p` in Montgomery form.
    fn integer(&self, x: &Integer) -> u64 {
        let v = self.enter(self.natural(x.unsigned_abs_ref()));
        if *x < 0 {
            self.sub(0, v)
        } else {
            v
        }
    }
}

fn is_prime(n: u64) -> bool {
    if n < 2 {
        return false;
    }
    for q in [2u64, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37] {
        if n.is_multiple_of(q) {
            return n == q;
        }
    }
    // deterministic Miller-Rabin for n < 2^64 with the first twelve primes as bases
    let mt = Mont::new(n);
    let mut dd = n - 1;
    let mut r = 0;
    while dd.is_multiple_of(2) {
        dd /= 2;
        r += 1;
    }
    let one = mt.r1;
    let minus_one = mt.sub(0, one);
    'bases: for q in [2u64, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37] {
        let mut x = mt.pow(mt.enter(q), dd);
        if x == one || x == minus_one {
            continue;
        }
        for _ in 1..r {
            x = mt.mul(x, x);
            if x == minus_one {
                continue 'bases;
            }
        }
        return false;
    }
    true
}

/// The primes below `2^60`, decreasing, with the Garner tables: `inv_prefix[k]` is
/// `(p_0 ... p_(k-1))^-1 mod p_k` (Montgomery form of `p_k`), `pm[k][j]` is `p_j mod p_k`
/// (Montgomery form).
struct PrimeTable {
    primes: Vec<Mont>,
    inv_prefix: Vec<u64>,
    pm: Vec<Vec<u64>>,
}

static PRIMES: Mutex<PrimeTable> = Mutex::new(PrimeTable {
    primes: Vec::new(),
    inv_prefix: Vec::new(),
    pm: Vec::new(),
});

impl PrimeTable {
    fn ensure(&mut self, count: usize) {
        let mut next = self.primes.last().map_or((1u64 << 60) - 1, |m| m.p - 2);
        while self.primes.len() < count {
            while !is_prime(next) {
                next -= 2;
            }
            let mt = Mont::new(next);
            let row: Vec<u64> = self.primes.iter().map(|q| mt.enter(q.p)).collect();
            let mut prod = mt.r1;
            for &x in &row {
                prod = mt.mul(prod, x);
            }
            self.inv_prefix.push(mt.inv(prod));
            self.pm.push(row);
            self.primes.push(mt);
            next -= 2;
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The number field modulo p: F_p[t]/(m), elements as arrays of n coefficients (Montgomery form)

type Fe = [u64; MAX_N];

struct Fp {
    mt: Mont,
    n: usize,
    /// `t^(n+i) mod m`, `i = 0 .. n-2`.
    tpow: [Fe; MAX_N],
}

impl Fp {
    /// `m` given by its coefficients `m_0 .. m_(n-1)` (Montgomery form; monic, `m_n = 1`).
    fn new(mt: Mont, m: &[u64]) -> Fp {
        let n = m.len();
        let mut tpow = [[0u64; MAX_N]; MAX_N];
        for j in 0..n {
            tpow[0][j] = mt.sub(0, m[j]);
        }
        for i in 1..n.saturating_sub(1) {
            let prev = tpow[i - 1];
            let top = prev[n - 1];
            let mut v = [0u64; MAX_N];
            for j in (1..n).rev() {
                v[j] = prev[j - 1];
            }
            for j in 0..n {
                v[j] = mt.add(v[j], mt.mul(top, tpow[0][j]));
            }
            tpow[i] = v;
        }
        Fp { mt, n, tpow }
    }

    #[inline]
    fn scalar(&self, a: &Fe, c: u64) -> Fe {
        let mut v = [0u64; MAX_N];
        for i in 0..self.n {
            v[i] = self.mt.mul(a[i], c);
        }
        v
    }

    #[inline]
    fn add(&self, a: &Fe, b: &Fe) -> Fe {
        let mut v = [0u64; MAX_N];
        for i in 0..self.n {
            v[i] = self.mt.add(a[i], b[i]);
        }
        v
    }

    /// `Res(m, f) = det` of the multiplication by `f` (fraction-free elimination): returned as
    /// `(numerator, denominator)`, the denominator a product of nonzero pivots.
    fn resultant(&self, f: &Fe) -> (u64, u64) {
        let n = self.n;
        let mt = &self.mt;
        // columns f t^j mod m, j = 0 .. n-1: a[r][c] is the coefficient t^r of f t^c
        let mut a = [[0u64; MAX_N]; MAX_N];
        let mut col = *f;
        for c in 0..n {
            for r in 0..n {
                a[r][c] = col[r];
            }
            if c + 1 < n {
                let top = col[n - 1];
                let mut v = [0u64; MAX_N];
                for j in (1..n).rev() {
                    v[j] = col[j - 1];
                }
                for j in 0..n {
                    v[j] = mt.add(v[j], mt.mul(top, self.tpow[0][j]));
                }
                col = v;
            }
        }
        if n == 4 {
            // Laplace expansion along the first two rows: no division
            let m2 = |r0: usize, r1: usize, c0: usize, c1: usize| {
                mt.sub(mt.mul(a[r0][c0], a[r1][c1]), mt.mul(a[r0][c1], a[r1][c0]))
            };
            let plus = [
                mt.mul(m2(0, 1, 0, 1), m2(2, 3, 2, 3)),
                mt.mul(m2(0, 1, 0, 3), m2(2, 3, 1, 2)),
                mt.mul(m2(0, 1, 1, 2), m2(2, 3, 0, 3)),
                mt.mul(m2(0, 1, 2, 3), m2(2, 3, 0, 1)),
            ];
            let minus = [
                mt.mul(m2(0, 1, 0, 2), m2(2, 3, 1, 3)),
                mt.mul(m2(0, 1, 1, 3), m2(2, 3, 0, 2)),
            ];
            let p = plus.iter().fold(0, |acc, x| mt.add(acc, *x));
            let q = minus.iter().fold(0, |acc, x| mt.add(acc, *x));
            return (mt.sub(p, q), mt.r1);
        }
        let mut den = mt.r1;
        let mut num = mt.r1;
        for c in 0..n {
            let Some(piv) = (c..n).find(|&r| a[r][c] != 0) else {
                return (0, mt.r1);
            };
            if piv != c {
                a.swap(piv, c);
                num = mt.sub(0, num);
            }
            let pv = a[c][c];
            for r in (c + 1)..n {
                let f = a[r][c];
                if f == 0 {
                    continue;
                }
                for k in c..n {
                    a[r][k] = mt.sub(mt.mul(pv, a[r][k]), mt.mul(f, a[c][k]));
                }
                den = mt.mul(den, pv);
            }
            num = mt.mul(num, pv);
        }
        (num, den)
    }
}

// ---------------------------------------------------------------------------------------------
// Majorants: polynomials in k_beta with nonnegative coefficients, as base-2 logarithms (rounded
// up; an empty vector or -inf is 0)

struct Majorant;

fn lsum(x: f64, y: f64) -> f64 {
    if x == f64::NEG_INFINITY {
        return y;
    }
    if y == f64::NEG_INFINITY {
        return x;
    }
    let (hi, lo) = if x >= y { (x, y) } else { (y, x) };
    hi + (1.0 + (lo - hi).exp2()).log2() + EPS
}

/// An upper bound of `log2 x` (`-inf` for 0).
fn log2_upper(x: &Natural) -> f64 {
    let sb = x.significant_bits();
    if sb == 0 {
        return f64::NEG_INFINITY;
    }
    if sb <= 53 {
        return (u64::try_from(x).expect("< 2^53") as f64).log2() + EPS;
    }
    let top = u64::try_from(&(x >> (sb - 53))).expect("< 2^53") as f64;
    (top + 1.0).log2() + (sb - 53) as f64 + EPS
}

/// A lower bound of `log2 x`, `x >= 1`.
fn log2_lower(x: &Natural) -> f64 {
    let sb = x.significant_bits();
    if sb <= 53 {
        return (u64::try_from(x).expect("< 2^53") as f64).log2() - EPS;
    }
    let top = u64::try_from(&(x >> (sb - 53))).expect("< 2^53") as f64;
    top.log2() + (sb - 53) as f64 - EPS
}

fn log2_abs(q: &Rational) -> f64 {
    let n = log2_upper(q.numerator_ref());
    if n == f64::NEG_INFINITY {
        return n;
    }
    n - log2_lower(q.denominator_ref()) + EPS
}

impl Arith for Majorant {
    type T = Vec<f64>;
    fn rat(&self, q: &Rational) -> Vec<f64> {
        vec![log2_abs(q)]
    }
    fn add(&self, a: &Vec<f64>, b: &Vec<f64>) -> Vec<f64> {
        let n = a.len().max(b.len());
        (0..n)
            .map(|i| {
                lsum(
                    a.get(i).copied().unwrap_or(f64::NEG_INFINITY),
                    b.get(i).copied().unwrap_or(f64::NEG_INFINITY),
                )
            })
            .collect()
    }
    fn sub(&self, a: &Vec<f64>, b: &Vec<f64>) -> Vec<f64> {
        self.add(a, b)
    }
    fn mul(&self, a: &Vec<f64>, b: &Vec<f64>) -> Vec<f64> {
        if a.is_empty() || b.is_empty() {
            return Vec::new();
        }
        let mut out = vec![f64::NEG_INFINITY; a.len() + b.len() - 1];
        for (i, x) in a.iter().enumerate() {
            if *x == f64::NEG_INFINITY {
                continue;
            }
            for (j, y) in b.iter().enumerate() {
                if *y == f64::NEG_INFINITY {
                    continue;
                }
                out[i + j] = lsum(out[i + j], x + y + EPS);
            }
        }
        out
    }
    fn zero(&self) -> Vec<f64> {
        Vec::new()
    }
    fn scale_i(&self, a: &Vec<f64>, c: i64) -> Vec<f64> {
        if c == 0 {
            return Vec::new();
        }
        let l = (c.unsigned_abs() as f64).log2() + EPS;
        a.iter().map(|x| x + l + EPS).collect()
    }
}

// ---------------------------------------------------------------------------------------------
// The formulas

/// `p0 .. p3` of `P(mu)` from a symmetric `C` and `g = (G32, G13, G21)`:
/// `det(J mu + C + sqrt(mu) [g]) = det(J mu + C) + mu g^T (J mu + C) g`.
fn sym_coefficients<A: Arith>(ar: &A, j: &[A::T; 3], c: &M3<A::T>, g: &[A::T; 3]) -> [A::T; 4] {
    let m = |x: &A::T, y: &A::T| ar.mul(x, y);
    let (c11, c22, c33) = (&c[0][0], &c[1][1], &c[2][2]);
    let (c12, c13, c23) = (&c[0][1], &c[0][2], &c[1][2]);
    let m23 = ar.sub(&m(c22, c33), &m(c23, c23));
    let m13 = ar.sub(&m(c11, c33), &m(c13, c13));
    let m12 = ar.sub(&m(c11, c22), &m(c12, c12));
    let det = sym_det(ar, c, &m23);
    let (g00, g11, g22) = (m(&g[0], &g[0]), m(&g[1], &g[1]), m(&g[2], &g[2]));
    let (g01, g02, g12) = (m(&g[0], &g[1]), m(&g[0], &g[2]), m(&g[1], &g[2]));
    let cross = ar.add(&ar.add(&m(c12, &g01), &m(c13, &g02)), &m(c23, &g12));
    let gcg = ar.add(
        &ar.add(&ar.add(&m(c11, &g00), &m(c22, &g11)), &m(c33, &g22)),
        &ar.scale_i(&cross, 2),
    );
    let p1 = ar.add(
        &ar.add(&ar.add(&m(&j[0], &m23), &m(&j[1], &m13)), &m(&j[2], &m12)),
        &gcg,
    );
    let gjg = ar.add(&ar.add(&m(&j[0], &g00), &m(&j[1], &g11)), &m(&j[2], &g22));
    let p2 = ar.add(
        &ar.add(
            &ar.add(&m(&m(&j[0], &j[1]), c33), &m(&m(&j[0], &j[2]), c22)),
            &m(&m(&j[1], &j[2]), c11),
        ),
        &gjg,
    );
    let p3 = m(&m(&j[0], &j[1]), &j[2]);
    [det, p1, p2, p3]
}

/// `det C` of a symmetric `C` (expansion along the first row), given the minor
/// `m23 = C22 C33 - C23^2`.
fn sym_det<A: Arith>(ar: &A, c: &M3<A::T>, m23: &A::T) -> A::T {
    let m = |x: &A::T, y: &A::T| ar.mul(x, y);
    let (c11, c22, c33) = (&c[0][0], &c[1][1], &c[2][2]);
    let (c12, c13, c23) = (&c[0][1], &c[0][2], &c[1][2]);
    ar.add(
        &ar.sub(&m(c11, m23), &m(c12, &ar.sub(&m(c12, c33), &m(c23, c13)))),
        &m(c13, &ar.sub(&m(c12, c23), &m(c22, c13))),
    )
}

/// The rational data of an equilibrium.
pub(crate) struct NormInput<'a> {
    pub m: &'a QPoly,
    pub j: &'a [Rational; 3],
    pub beta: &'a [QPoly; 3],
    pub gamma: &'a [QPoly; 3],
    pub k: &'a [QPoly; 3],
}

fn lcm_dens<'b>(it: impl Iterator<Item = &'b Rational>) -> Natural {
    let mut l = Natural::from(1u32);
    for c in it {
        l = Lcm::lcm(l, c.denominator_ref());
    }
    l
}

/// Integer numerators `x * den` (exact) of rationals whose denominators divide `den`.
fn numerators(v: &[Rational], den: &Natural) -> Vec<Integer> {
    v.iter()
        .map(|c| {
            let (num, d) = crate::poly::split(c);
            num * (Integer::from(den.clone()) / d)
        })
        .collect()
}

/// `Z[phi]/(M)`, `M` monic over `Z` of degree `n` (coefficients `M_0 .. M_(n-1)`), elements as
/// `n` integer coefficients.
struct ZField<'a> {
    m: &'a [Integer],
    n: usize,
}

impl Arith for ZField<'_> {
    type T = Vec<Integer>;
    fn rat(&self, q: &Rational) -> Vec<Integer> {
        // only integers occur (every constant of the formulas is a small integer)
        let mut v = vec![Integer::from(0); self.n];
        v[0] = crate::poly::split(q).0;
        v
    }
    fn add(&self, a: &Vec<Integer>, b: &Vec<Integer>) -> Vec<Integer> {
        a.iter().zip(b).map(|(x, y)| x + y).collect()
    }
    fn sub(&self, a: &Vec<Integer>, b: &Vec<Integer>) -> Vec<Integer> {
        a.iter().zip(b).map(|(x, y)| x - y).collect()
    }
    fn mul(&self, a: &Vec<Integer>, b: &Vec<Integer>) -> Vec<Integer> {
        let n = self.n;
        let mut prod = vec![Integer::from(0); 2 * n - 1];
        for (i, x) in a.iter().enumerate() {
            if *x == 0 {
                continue;
            }
            for (j, y) in b.iter().enumerate() {
                if *y != 0 {
                    prod[i + j].add_mul_assign(x, y);
                }
            }
        }
        for i in (n..2 * n - 1).rev() {
            let c = std::mem::replace(&mut prod[i], Integer::from(0));
            if c == 0 {
                continue;
            }
            for (j, mj) in self.m.iter().enumerate() {
                if *mj != 0 {
                    prod[i - n + j].sub_mul_assign(&c, mj);
                }
            }
        }
        prod.truncate(n);
        prod
    }
    fn zero(&self) -> Vec<Integer> {
        vec![Integer::from(0); self.n]
    }
    fn scale_i(&self, a: &Vec<Integer>, c: i64) -> Vec<Integer> {
        let c = Integer::from(c);
        a.iter().map(|x| x * &c).collect()
    }
}

/// Polynomials in `k_beta` over an arithmetic `A` (coefficient vectors, lowest degree first).
pub(crate) struct KPoly<'a, A: Arith> {
    pub f: &'a A,
}

impl<A: Arith> Arith for KPoly<'_, A> {
    type T = Vec<A::T>;
    fn rat(&self, q: &Rational) -> Vec<A::T> {
        vec![self.f.rat(q)]
    }
    fn add(&self, a: &Vec<A::T>, b: &Vec<A::T>) -> Vec<A::T> {
        let n = a.len().max(b.len());
        (0..n)
            .map(|i| match (a.get(i), b.get(i)) {
                (Some(x), Some(y)) => self.f.add(x, y),
                (Some(x), None) => x.clone(),
                (None, Some(y)) => y.clone(),
                (None, None) => self.f.zero(),
            })
            .collect()
    }
    fn sub(&self, a: &Vec<A::T>, b: &Vec<A::T>) -> Vec<A::T> {
        let n = a.len().max(b.len());
        (0..n)
            .map(|i| match (a.get(i), b.get(i)) {
                (Some(x), Some(y)) => self.f.sub(x, y),
                (Some(x), None) => x.clone(),
                (None, Some(y)) => self.f.sub(&self.f.zero(), y),
                (None, None) => self.f.zero(),
            })
            .collect()
    }
    fn mul(&self, a: &Vec<A::T>, b: &Vec<A::T>) -> Vec<A::T> {
        if a.is_empty() || b.is_empty() {
            return Vec::new();
        }
        let mut out = vec![self.f.zero(); a.len() + b.len() - 1];
        for (i, x) in a.iter().enumerate() {
            for (j, y) in b.iter().enumerate() {
                out[i + j] = self.f.add(&out[i + j], &self.f.mul(x, y));
            }
        }
        out
    }
    fn zero(&self) -> Vec<A::T> {
        Vec::new()
    }
    fn scale_i(&self, a: &Vec<A::T>, c: i64) -> Vec<A::T> {
        a.iter().map(|x| self.f.scale_i(x, c)).collect()
    }
}

/// The product in `Z[phi]/(M)[k_beta]` with one reduction modulo `M` per coefficient in
/// `k_beta` (the same result as `KPoly { f: zf }.mul`).
fn zk_mul(zf: &ZField, a: &[Vec<Integer>], b: &[Vec<Integer>]) -> Vec<Vec<Integer>> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let n = zf.n;
    let mut raw = vec![vec![Integer::from(0); 2 * n - 1]; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            let out = &mut raw[i + j];
            for (l, u) in x.iter().enumerate() {
                if *u == 0 {
                    continue;
                }
                for (t, v) in y.iter().enumerate() {
                    if *v != 0 {
                        out[l + t].add_mul_assign(u, v);
                    }
                }
            }
        }
    }
    raw.into_iter()
        .map(|mut prod| {
            for i in (n..2 * n - 1).rev() {
                let c = std::mem::replace(&mut prod[i], Integer::from(0));
                if c == 0 {
                    continue;
                }
                for (j, mj) in zf.m.iter().enumerate() {
                    if *mj != 0 {
                        prod[i - n + j].sub_mul_assign(&c, mj);
                    }
                }
            }
            prod.truncate(n);
            prod
        })
        .collect()
}

/// The two norms `(N(det C), N(D))` over `Z`, each up to a nonzero constant factor (see the
/// module documentation), or `None` when this method does not apply (then use the exact field
/// arithmetic). With `with_disc = false` only `N(det C)` is computed (from `det C` alone, not the
/// other coefficients of `P(mu)`), and the second entry is `None`.
pub(crate) fn norms(inp: &NormInput, with_disc: bool) -> Option<(ZPoly, Option<ZPoly>)> {
    let n = inp.m.degree()?;
    if n == 0 || n > MAX_N {
        return None;
    }
    // phi = a theta is a root of the monic integer M(phi) = a^n m(phi / a)
    let mc: Vec<Rational> = (0..n).map(|i| inp.m.coeff(i)).collect();
    let a = lcm_dens(mc.iter());
    let mut apow = vec![Natural::from(1u32)];
    for l in 1..=n {
        let next = &apow[l - 1] * &a;
        apow.push(next);
    }
    let mz: Vec<Integer> = (0..n)
        .map(|l| {
            let q = &mc[l] * Rational::from(apow[n - l].clone());
            crate::poly::split(&q).0
        })
        .collect();
    // beta, gamma, k0 in the basis of phi over one common denominator s
    let in_phi = |p: &QPoly| -> Vec<Rational> {
        (0..n)
            .map(|l| p.coeff(l) / Rational::from(apow[l].clone()))
            .collect()
    };
    let vecs: Vec<Vec<Rational>> = inp
        .beta
        .iter()
        .chain(inp.gamma.iter())
        .chain(inp.k.iter())
        .map(in_phi)
        .collect();
    let s = lcm_dens(vecs.iter().flatten());
    let vz: Vec<Vec<Integer>> = vecs.iter().map(|v| numerators(v, &s)).collect();
    let jd = lcm_dens(inp.j.iter());
    let jz = numerators(inp.j, &jd);
    let jdi = Integer::from(jd);
    let zf = ZField { m: &mz, n };
    let cst = |x: &Integer| -> Vec<Integer> {
        let mut v = zf.zero();
        v[0] = x.clone();
        v
    };
    // hat J = jd J, B = s beta, Gamma = s gamma, and jd s k = jd (K0 + k_beta B): the matrix
    // hat J L^2 + (s jd G) L + s^2 jd C is integral (module documentation)
    let j: [Vec<Integer>; 3] = std::array::from_fn(|i| cst(&jz[i]));
    let b: [Vec<Integer>; 3] = std::array::from_fn(|i| vz[i].clone());
    let g: [Vec<Integer>; 3] = std::array::from_fn(|i| vz[3 + i].clone());
    let k0: [Vec<Integer>; 3] =
        std::array::from_fn(|i| vz[6 + i].iter().map(|x| x * &jdi).collect());
    let c0 = stiffness(&zf, &j, &b, &g, &k0);
    // C symmetric (for the symmetric determinant); G skew only where p1, p2 are needed
    if [(0, 1), (0, 2), (1, 2)]
        .iter()
        .any(|&(r, t)| c0[r][t] != c0[t][r])
    {
        return None;
    }
    let zero = zf.zero();
    let g0 = if with_disc {
        let g0 = gyroscopic(&zf, &j, &b, &k0);
        for (r, t) in [(0, 1), (0, 2), (1, 2)] {
            if zf.add(&g0[r][t], &g0[t][r]) != zero {
                return None;
            }
        }
        if (0..3).any(|r| g0[r][r] != zero) {
            return None;
        }
        g0
    } else {
        std::array::from_fn(|_| std::array::from_fn(|_| zero.clone()))
    };
    // C(k_beta) = C0 - k_beta jd [B]^2, g(k_beta) = g0 - k_beta jd B
    let sb = skew(&zf, &b);
    let ss = matmul(&zf, &sb, &sb);
    let g0v = [g0[2][1].clone(), g0[0][2].clone(), g0[1][0].clone()];
    let at = |kb: i64| -> [Vec<Integer>; 4] {
        let f = Integer::from(kb) * &jdi;
        let sc = |x: &Vec<Integer>| -> Vec<Integer> { x.iter().map(|y| y * &f).collect() };
        let c: M3<Vec<Integer>> =
            std::array::from_fn(|r| std::array::from_fn(|t| zf.sub(&c0[r][t], &sc(&ss[r][t]))));
        let gv: [Vec<Integer>; 3] = std::array::from_fn(|i| zf.sub(&g0v[i], &sc(&b[i])));
        sym_coefficients(&zf, &j, &c, &gv)
    };
    if !with_disc {
        // det C(k_beta) = d0 + b k_beta + c k_beta^2 from its values at 0, 1, -1
        let det_at = |kb: i64| -> Vec<Integer> {
            let f = Integer::from(kb) * &jdi;
            let sc = |x: &Vec<Integer>| -> Vec<Integer> { x.iter().map(|y| y * &f).collect() };
            let c: M3<Vec<Integer>> =
                std::array::from_fn(|r| std::array::from_fn(|t| zf.sub(&c0[r][t], &sc(&ss[r][t]))));
            let m23 = zf.sub(&zf.mul(&c[1][1], &c[2][2]), &zf.mul(&c[1][2], &c[1][2]));
            sym_det(&zf, &c, &m23)
        };
        let (d0, d1, dm) = (det_at(0), det_at(1), det_at(-1));
        let two = Integer::from(2);
        let half = |x: Vec<Integer>| -> Vec<Integer> { x.into_iter().map(|y| y / &two).collect() };
        let bb = half(zf.sub(&d1, &dm));
        let cc = zf.sub(&half(zf.add(&d1, &dm)), &d0);
        let det = modular_norm(&mz, &primitive(vec![d0, bb, cc]), false);
        return Some((det, None));
    }
    let (f0, f1, fm) = (at(0), at(1), at(-1));
    let two = Integer::from(2);
    let half = |x: Vec<Integer>| -> Vec<Integer> { x.into_iter().map(|y| y / &two).collect() };
    // p^_i(k_beta) = f0 + b k_beta + c k_beta^2 (degree <= 2: docs/stability.md)
    let p: [Vec<Vec<Integer>>; 4] = std::array::from_fn(|i| {
        let bb = half(zf.sub(&f1[i], &fm[i]));
        let cc = zf.sub(&half(zf.add(&f1[i], &fm[i])), &f0[i]);
        vec![f0[i].clone(), bb, cc]
    });
    let kp = KPoly { f: &zf };
    // the discriminant 18 abcd - 4 b^3 d + b^2 c^2 - 4 a c^3 - 27 a^2 d^2 of the cubic
    // (a, b, c, d) = (p3, p2, p1, p0), with the constant integer a = hat J1 hat J2 hat J3:
    // a (18 bcd - 4 c^3 - 27 a d^2) + b^2 (c^2 - 4 bd), eight products in Z[phi][k_beta]
    let disc = match p[3].first().map(|x| &x[0]) {
        Some(a3) if p[3].len() == 1 || p[3][1..].iter().flatten().all(|x| *x == 0) => {
            let (b2, c1, d0) = (&p[2], &p[1], &p[0]);
            let sc = |x: &Vec<Vec<Integer>>, c: &Integer| -> Vec<Vec<Integer>> {
                x.iter()
                    .map(|e| e.iter().map(|y| y * c).collect())
                    .collect()
            };
            let bb = zk_mul(&zf, b2, b2);
            let cc = zk_mul(&zf, c1, c1);
            let ccc = zk_mul(&zf, &cc, c1);
            let bcd = zk_mul(&zf, &zk_mul(&zf, b2, c1), d0);
            let dd = zk_mul(&zf, d0, d0);
            let bd = zk_mul(&zf, b2, d0);
            let inner = kp.sub(
                &kp.sub(&kp.scale_i(&bcd, 18), &kp.scale_i(&ccc, 4)),
                &sc(&kp.scale_i(&dd, 27), a3),
            );
            let tail = zk_mul(&zf, &bb, &kp.sub(&cc, &kp.scale_i(&bd, 4)));
            kp.add(&sc(&inner, a3), &tail)
        }
        _ => cubic_discriminant(&kp, &p),
    };
    let det = modular_norm(&mz, &primitive(p[0].clone()), false);
    let dn = modular_norm(&mz, &primitive(disc), true);
    Some((det, Some(dn)))
}

/// The index `[Z[phi] : I]` (`Z[phi] = Z^n` in the basis of powers of `phi`) of the ideal `I`
/// generated by the coefficients `F_i` (in `k`) of `F`, i.e. of the `Z`-module spanned by the
/// `F_i phi^l`, `l < n`: the product of the pivots of a triangular basis built by
/// unimodular row operations (extended gcds, size reduction by the pivot rows); `None` if
/// `I` has rank below `n`.
///
/// It divides every coefficient of `Res_phi(M, F) = det Mult(F)` (`M` monic): the
/// multiplication by `F` maps the free `Z[k]`-module `Z[phi][k]` into `I[k]`, free with the
/// basis `H` of `I`, so `Mult(F) = X H` with `X` over `Z[k]` and `det Mult(F) = det X det H`.
/// (By Gauss's lemma over the maximal order the content of the norm is the norm of the content
/// ideal; the index is that up to a divisor of `[O : Z[phi]]`.)
fn ideal_index(mz: &[Integer], f: &[Vec<Integer>]) -> Option<Natural> {
    use crate::exact::traits::ExtendedGcd;
    let n = mz.len();
    let mut h: Vec<Option<Vec<Integer>>> = vec![None; n];
    // v - q r, q = round-down(v[c] / r[c]) (entries of v at columns < c are zero in both)
    fn reduce(v: &mut [Integer], r: &[Integer], c: usize) {
        let q = &v[c] / &r[c];
        if q != 0 {
            for t in c..v.len() {
                let d = &q * &r[t];
                v[t] -= d;
            }
        }
    }
    let mut insert = |mut v: Vec<Integer>| {
        for c in 0..n {
            if v[c] == 0 {
                continue;
            }
            let Some(r) = h[c].take() else {
                h[c] = Some(v);
                return;
            };
            reduce(&mut v, &r, c);
            if v[c] == 0 {
                h[c] = Some(r);
                continue;
            }
            // (r, v) -> (x r + y v, (v_c / g) r - (r_c / g) v): unimodular, zero at column c
            let (g, x, y) = r[c].clone().extended_gcd(v[c].clone());
            let g = Integer::from(g);
            let (vc, rc) = (&v[c] / &g, &r[c] / &g);
            let mut nr: Vec<Integer> = (0..n).map(|t| &x * &r[t] + &y * &v[t]).collect();
            let nv: Vec<Integer> = (0..n).map(|t| &vc * &r[t] - &rc * &v[t]).collect();
            for t in c + 1..n {
                if let Some(rr) = &h[t] {
                    reduce(&mut nr, rr, t);
                }
            }
            h[c] = Some(nr);
            v = nv;
        }
    };
    for coef in f {
        let mut g = coef.clone();
        for l in 0..n {
            if l > 0 {
                // g <- phi g mod M, phi^n = -sum_j M_j phi^j
                let top = std::mem::replace(&mut g[n - 1], Integer::from(0));
                g.rotate_right(1);
                if top != 0 {
                    for j in 0..n {
                        g[j] -= &top * &mz[j];
                    }
                }
            }
            insert(g.clone());
        }
    }
    let mut idx = Natural::from(1u32);
    for (c, r) in h.iter().enumerate() {
        idx *= r.as_ref()?[c].unsigned_abs_ref();
    }
    Some(idx)
}

/// `f` divided by the gcd of all its integer coefficients (`f` unchanged if zero).
fn primitive(mut f: Vec<Vec<Integer>>) -> Vec<Vec<Integer>> {
    let mut g = Natural::from(0u32);
    for c in f.iter().flatten() {
        g = crate::exact::traits::Gcd::gcd(g, c.unsigned_abs_ref());
        if g == 1u32 {
            return f;
        }
    }
    if g == 0u32 {
        return f;
    }
    let g = Integer::from(g);
    for c in f.iter_mut().flatten() {
        *c = &*c / &g;
    }
    f
}

/// `Res_phi(M, F(phi, k))` in `Z[k]` for `M` monic over `Z` (coefficients below the leading 1)
/// and `F` given by its coefficients in `k` (each `n` integers in the basis of `phi`): by
/// evaluation at `k = 0 .. n deg_k F`, interpolation and Chinese remaindering modulo enough
/// primes for a proved bound: `|coefficients| <= ` those of `(F^+)^n`, `F^+_i = sum_l |F_il|
/// R^l`, `R` Fujiwara's bound on the roots of `M`.
///
/// With `divide_index`, the result is `Res_phi(M, F) / iota` with `iota` the index of the
/// ideal of the coefficients of `F` ([`ideal_index`], a proved divisor of every coefficient):
/// each residue is multiplied by `iota^-1 mod p` and the bound divided by `iota` (fewer
/// primes; the same primitive part). `iota` is not used (taken as 1) if a prime divides it.
fn modular_norm(mz: &[Integer], f: &[Vec<Integer>], divide_index: bool) -> ZPoly {
    let n = mz.len();
    if f.iter().flatten().all(|c| *c == 0) {
        return ZPoly::zero();
    }
    let iota = divide_index
        .then(|| ideal_index(mz, f))
        .flatten()
        .filter(|i| *i > 1u32);
    let deg = n * (f.len() - 1);
    let log_r = {
        let mut r = 0.0f64;
        for (l, c) in mz.iter().enumerate() {
            let x = log2_upper(c.unsigned_abs_ref());
            if x != f64::NEG_INFINITY {
                r = r.max(x / (n - l) as f64 + EPS);
            }
        }
        r + 1.0 + EPS
    };
    let fp: Vec<f64> = f
        .iter()
        .map(|coef| {
            let mut acc = f64::NEG_INFINITY;
            for (l, c) in coef.iter().enumerate() {
                let x = log2_upper(c.unsigned_abs_ref());
                if x != f64::NEG_INFINITY {
                    acc = lsum(acc, x + l as f64 * log_r + EPS);
                }
            }
            acc
        })
        .collect();
    let mj = Majorant;
    let mut pw = vec![0.0f64];
    for _ in 0..n {
        pw = mj.mul(&pw, &fp);
    }
    let bits = pw.into_iter().fold(f64::NEG_INFINITY, f64::max) + 2.0;
    let count_for = |bits: f64| (bits.max(1.0) / PRIME_BITS_LOWER).ceil() as usize + 1;
    let full_count = count_for(bits);
    let mut count = iota
        .as_ref()
        .map_or(full_count, |i| count_for(bits - log2_lower(i)));
    // a private copy of the first `count` primes and their Garner tables: the lock is not
    // held during the computation (parallel sweeps)
    let table = {
        let mut shared = PRIMES.lock().unwrap_or_else(|e| e.into_inner());
        shared.ensure(full_count);
        PrimeTable {
            primes: shared.primes[..full_count].to_vec(),
            inv_prefix: shared.inv_prefix[..full_count].to_vec(),
            pm: shared.pm[..full_count].to_vec(),
        }
    };
    // iota^-1 modulo each prime used (Montgomery form), or no division if a prime divides iota
    let scale: Option<Vec<u64>> = iota.as_ref().and_then(|i| {
        (0..count)
            .map(|idx| {
                let mt = &table.primes[idx];
                let r = mt.natural(i);
                (r != 0).then(|| mt.inv(mt.enter(r)))
            })
            .collect()
    });
    if scale.is_none() {
        count = full_count;
    }
    let mut res: Vec<Vec<u64>> = Vec::with_capacity(count);
    for idx in 0..count {
        let mt = table.primes[idx];
        let m: Vec<u64> = mz.iter().map(|c| mt.integer(c)).collect();
        let fld = Fp::new(mt, &m);
        let fr: Vec<Fe> = f
            .iter()
            .map(|coef| {
                let mut e = [0u64; MAX_N];
                for (l, c) in coef.iter().enumerate() {
                    e[l] = mt.integer(c);
                }
                e
            })
            .collect();
        let vals: Vec<(u64, u64)> = (0..=deg)
            .map(|x| {
                let xm = mt.enter(x as u64);
                let mut acc = fr[fr.len() - 1];
                for c in fr[..fr.len() - 1].iter().rev() {
                    acc = fld.add(&fld.scalar(&acc, xm), c);
                }
                fld.resultant(&acc)
            })
            .collect();
        let mut coeffs = interpolate(&mt, &batch_divide(&mt, vals));
        if let Some(sc) = &scale {
            for x in coeffs.iter_mut() {
                *x = mt.mul(*x, sc[idx]);
            }
        }
        res.push(coeffs.into_iter().map(|x| mt.leave(x)).collect());
    }
    let used: Vec<usize> = (0..count).collect();
    crt(&table, &used, &res, deg)
}

/// `num / den` for every pair, with one inversion (Montgomery's trick).
fn batch_divide(mt: &Mont, v: Vec<(u64, u64)>) -> Vec<u64> {
    let mut prefix = Vec::with_capacity(v.len());
    let mut acc = mt.r1;
    for (_, d) in &v {
        prefix.push(acc);
        acc = mt.mul(acc, *d);
    }
    let mut inv = mt.inv(acc);
    let mut out = vec![0u64; v.len()];
    for i in (0..v.len()).rev() {
        // inv = (d_0 .. d_i)^-1
        out[i] = mt.mul(v[i].0, mt.mul(inv, prefix[i]));
        inv = mt.mul(inv, v[i].1);
    }
    out
}

/// The coefficients of the polynomial of degree `<= len - 1` taking the values `vals` at
/// `0, 1, .., len - 1` (Newton's divided differences).
fn interpolate(mt: &Mont, vals: &[u64]) -> Vec<u64> {
    let d = vals.len() - 1;
    // inverses of 1 .. d
    let mut fact = vec![mt.r1; d + 1];
    for i in 1..=d {
        fact[i] = mt.mul(fact[i - 1], mt.enter(i as u64));
    }
    let mut inv_fact = mt.inv(fact[d]);
    let mut inv = vec![0u64; d + 1];
    for i in (1..=d).rev() {
        inv[i] = mt.mul(inv_fact, fact[i - 1]);
        inv_fact = mt.mul(inv_fact, mt.enter(i as u64));
    }
    let mut c = vals.to_vec();
    for k in 1..=d {
        for i in (k..=d).rev() {
            c[i] = mt.mul(mt.sub(c[i], c[i - 1]), inv[k]);
        }
    }
    // sum c_k prod_{j<k} (x - j), by Horner from the top
    let mut p = vec![0u64; d + 1];
    p[0] = c[d];
    for k in (0..d).rev() {
        let km = mt.enter(k as u64);
        // p = p (x - k) + c_k (p has degree d - k - 1 before)
        for i in (1..=(d - k)).rev() {
            p[i] = mt.sub(p[i - 1], mt.mul(p[i], km));
        }
        p[0] = mt.sub(0, mt.mul(p[0], km));
        p[0] = mt.add(p[0], c[k]);
    }
    p
}

/// The integer polynomial with the given residues (normal form) modulo the primes `used`
/// (symmetric range), by Garner's mixed radix.
fn crt(table: &PrimeTable, used: &[usize], res: &[Vec<u64>], deg: usize) -> ZPoly {
    if used.is_empty() {
        return ZPoly::zero();
    }
    let mut modulus = Integer::from(1);
    for &u in used {
        modulus *= Integer::from(table.primes[u].p);
    }
    let half = &modulus / Integer::from(2);
    let coeffs: Vec<Integer> = (0..=deg)
        .map(|i| {
            // mixed-radix digits v_k, x = v_0 + p_0 (v_1 + p_1 (v_2 + ...))
            let mut v: Vec<u64> = Vec::with_capacity(used.len());
            for (k, &u) in used.iter().enumerate() {
                let mt = &table.primes[u];
                // x_(k) mod p_k from the digits so far (normal form)
                let mut x: u64 = 0;
                for j in (0..k).rev() {
                    let pj = table_pm(table, used, k, j);
                    x = mt.add(mt.mul(x, pj), v[j] % mt.p);
                }
                let r = res[k][i];
                let t = mt.mul(mt.sub(r, x), table_inv_prefix(table, used, k));
                v.push(t);
            }
            let mut x = Integer::from(0);
            for k in (0..used.len()).rev() {
                x *= Integer::from(table.primes[used[k]].p);
                x += Integer::from(v[k]);
            }
            if x > half {
                x - &modulus
            } else {
                x
            }
        })
        .collect();
    ZPoly::new(coeffs)
}

/// `p_(used[j]) mod p_(used[k])` (Montgomery form).
fn table_pm(table: &PrimeTable, used: &[usize], k: usize, j: usize) -> u64 {
    table.pm[used[k]][used[j]]
}

/// `(p_(used[0]) .. p_(used[k-1]))^-1 mod p_(used[k])` (Montgomery form).
fn table_inv_prefix(table: &PrimeTable, used: &[usize], k: usize) -> u64 {
    let uk = used[k];
    if used[..k].iter().enumerate().all(|(i, &u)| u == i) && uk == k {
        return table.inv_prefix[uk];
    }
    let mt = &table.primes[uk];
    let mut prod = mt.r1;
    for j in 0..k {
        prod = mt.mul(prod, table.pm[uk][used[j]]);
    }
    mt.inv(prod)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `Res_phi(M, F)` by evaluation/interpolation/CRT against the subresultant chain over
    /// `Z[k]` (the norm of the second pass), for a quartic (the Laplace determinant) and a
    /// cubic (fraction-free elimination).
    #[test]
    fn modular_norm_matches_the_subresultant_resultant() {
        use crate::poly::UPoly;
        let z = |v: &[i64]| -> Vec<Integer> { v.iter().map(|&x| Integer::from(x)).collect() };
        let cases: [(Vec<Integer>, Vec<Vec<Integer>>); 2] = [
            (
                z(&[7, -3, 0, 5]),
                vec![
                    z(&[1, 2, -1, 3]),
                    z(&[0, -4, 2, 1]),
                    z(&[5, 0, 0, -2]),
                    z(&[123456789, -987654321, 5, 1 << 40]),
                ],
            ),
            (z(&[2, 0, -1]), vec![z(&[3, -1, 4]), z(&[-2, 7, 0])]),
        ];
        for (mz, f) in cases {
            let n = mz.len();
            let got = modular_norm(&mz, &f, false);
            let rows: Vec<ZPoly> = (0..n)
                .map(|l| ZPoly::new(f.iter().map(|c| c[l].clone()).collect()))
                .collect();
            let big_f: UPoly<ZPoly> = UPoly::new(rows);
            let mut mc = mz.clone();
            mc.push(Integer::from(1));
            let m: UPoly<ZPoly> = UPoly::new(mc.into_iter().map(ZPoly::constant).collect());
            let want = crate::resultant::resultant(&m, &big_f);
            assert_eq!(got, want);
        }
    }

    /// The norm divided by the ideal index ([`ideal_index`]) times the index is the norm
    /// (so the index divides every coefficient, and the smaller bound reconstructs the
    /// quotient exactly), on the cases above multiplied by powers of `phi` and by 6 (indices
    /// `|M(0)|^e` and more) and on the cases themselves.
    #[test]
    fn norm_divided_by_the_ideal_index() {
        let z = |v: &[i64]| -> Vec<Integer> { v.iter().map(|&x| Integer::from(x)).collect() };
        let times_phi = |mz: &[Integer], g: &[Integer]| -> Vec<Integer> {
            let n = mz.len();
            let mut w = g.to_vec();
            let top = std::mem::replace(&mut w[n - 1], Integer::from(0));
            w.rotate_right(1);
            for j in 0..n {
                w[j] -= &top * &mz[j];
            }
            w
        };
        let cases: [(Vec<Integer>, Vec<Vec<Integer>>); 2] = [
            (
                z(&[7, -3, 0, 5]),
                vec![z(&[1, 2, -1, 3]), z(&[0, -4, 2, 1]), z(&[5, 0, 0, -2])],
            ),
            (z(&[2, 0, -1]), vec![z(&[3, -1, 4]), z(&[-2, 7, 0])]),
        ];
        let mut nontrivial = 0;
        for (mz, f) in cases {
            for e in 0..3 {
                let mut g = f.clone();
                for _ in 0..e {
                    g = g.iter().map(|c| times_phi(&mz, c)).collect();
                }
                if e == 2 {
                    g = g
                        .iter()
                        .map(|c| c.iter().map(|x| x * Integer::from(6)).collect())
                        .collect();
                }
                let full = modular_norm(&mz, &g, false);
                let quot = modular_norm(&mz, &g, true);
                let iota = ideal_index(&mz, &g).unwrap();
                if iota > 1u32 {
                    nontrivial += 1;
                }
                let back: Vec<Integer> = quot
                    .coeffs()
                    .iter()
                    .map(|c| c * Integer::from(iota.clone()))
                    .collect();
                assert_eq!(ZPoly::new(back), full);
            }
        }
        assert!(nontrivial >= 4);
    }

    #[test]
    fn montgomery_and_primes() {
        assert!(is_prime((1u64 << 61) - 1));
        assert!(!is_prime((1u64 << 60) - 1));
        let mut t = PRIMES.lock().unwrap();
        t.ensure(3);
        let mt = t.primes[0];
        assert!(mt.p < 1 << 60 && mt.p > 1 << 59);
        let (x, y) = (123456789u64, 987654321u64);
        let z = mt.leave(mt.mul(mt.enter(x), mt.enter(y)));
        assert_eq!(z as u128, (x as u128 * y as u128) % mt.p as u128);
        let ix = mt.inv(mt.enter(x));
        assert_eq!(mt.leave(mt.mul(ix, mt.enter(x))), 1);
        // interpolation of 3 - 2x + 5x^2 from its values at 0, 1, 2, 3
        let vals: Vec<u64> = (0..4i64)
            .map(|x| mt.of_i64(3 - 2 * x + 5 * x * x))
            .collect();
        let c: Vec<i64> = interpolate(&mt, &vals)
            .iter()
            .map(|v| {
                let w = mt.leave(*v);
                if w > mt.p / 2 {
                    w as i64 - mt.p as i64
                } else {
                    w as i64
                }
            })
            .collect();
        assert_eq!(c, vec![3, -2, 5, 0]);
    }
}

//! The norms `N(det C)` and `N(D)` of the `k_beta` ranges by word-size modular arithmetic:
//! evaluation at integer `k_beta`, interpolation and Chinese remaindering, with a proved
//! bound on the coefficients (`docs/stability.md`, "The norms by modular arithmetic").
//!
//! **What is computed.** Let `m` be the monic defining polynomial (over `Q`, degree `n`) of
//! `theta*`, and `beta, gamma, k0` the equilibrium in `Q(theta)`. Put `a` = the lcm of the
//! denominators of `m` (then `M(phi) = a^n m(phi / a)` is monic over `Z`), `d` = the lcm of the
//! denominators of the coefficients of `beta, gamma, k0`, `s = d a^(n-1)` (then `s beta(phi/a)`,
//! `s gamma(phi/a)`, `s k0(phi/a)` lie in `Z[phi]`) and `j_d` = the lcm of the denominators of
//! `J`. The matrix `j_d J L^2 + s j_d G L + s^2 j_d C` (`L = s lambda`) has entries in
//! `Z[phi, k_beta]`, so `p^_i = j_d^3 s^(6 - 2i) p_i` and the discriminant
//! `D^ = j_d^12 s^12 D` of the cubic `p^` are integral, and
//!
//! ```text
//! N^(f)(k_beta) = Res_phi(M, f^) = c^n Res_theta(m, f) = c^n prod_j f(theta_j, k_beta)
//! ```
//!
//! is in `Z[k_beta]` (`c = j_d^3 s^6` for `det C = p0`, `c = j_d^12 s^12` for `D`). Its
//! reduction modulo a prime `p` not dividing `a d j_d` is `c^n` times the determinant of the
//! multiplication by `f mod p` on `F_p[theta]/(m mod p)`, evaluated at `k_beta = 0, 1, .., deg`
//! and interpolated. The coefficients of `N^` are bounded by those of `c^n (f^+)^n`, where the
//! majorant `f^+` (a polynomial in `k_beta` with nonnegative coefficients, held as base-2
//! logarithms rounded up) bounds `|f(theta_j, .)|` coefficientwise for every conjugate: the same
//! formulas evaluated with `|x + y| <= |x| + |y|`, `|xy| <= |x| |y|` on the bounds
//! `sum_l |beta_l| R^l` of the inputs, `R` Fujiwara's bound on the roots of `m`. Enough primes
//! are taken for their product to exceed four times the bound, so the symmetric residues are
//! the coefficients exactly. The constant `c^n` does not change the square-free primitive part,
//! which is what the ranges use.
//!
//! The coefficients of `P(mu)` are computed from `C` and `g = (G32, G13, G21)` by the
//! symmetric identity `det(A + [g]) = det A + g^T A g` (`formulas::float_signs`), valid at an
//! equilibrium (`C` symmetric, `G` skew, the precondition of [`super::ExactEquilibrium`]); it
//! is checked modulo every prime used, and [`norms`] returns `None` (the caller then uses the
//! exact field arithmetic) when it fails, when `deg m > MAX_N` or when a prime is unusable.

use super::formulas::{cubic_discriminant, gyroscopic, matmul, skew, stiffness, Arith, M3};
use crate::exact::traits::{Lcm, SignificantBits};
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

    fn to_mont(&self, x: u64) -> u64 {
        self.mul(x % self.p, self.r2)
    }

    fn from_mont(&self, x: u64) -> u64 {
        self.redc(x as u128)
    }

    fn from_i64(&self, x: i64) -> u64 {
        let v = self.to_mont(x.unsigned_abs());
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

    /// `|x| mod p` in normal form.
    fn natural(&self, x: &Natural) -> u64 {
        let mut r: u64 = 0;
        for limb in x.limbs().rev() {
            r = ((((r as u128) << 64) | limb as u128) % self.p as u128) as u64;
        }
        r
    }

    /// `x mod p` in Montgomery form.
    fn integer(&self, x: &Integer) -> u64 {
        let v = self.to_mont(self.natural(x.unsigned_abs_ref()));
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
        if n % q == 0 {
            return n == q;
        }
    }
    // deterministic Miller-Rabin for n < 2^64 with the first twelve primes as bases
    let mt = Mont::new(n);
    let mut dd = n - 1;
    let mut r = 0;
    while dd % 2 == 0 {
        dd /= 2;
        r += 1;
    }
    let one = mt.r1;
    let minus_one = mt.sub(0, one);
    'bases: for q in [2u64, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37] {
        let mut x = mt.pow(mt.to_mont(q), dd);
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
            let row: Vec<u64> = self.primes.iter().map(|q| mt.to_mont(q.p)).collect();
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

    fn constant(&self, c: u64) -> Fe {
        let mut v = [0u64; MAX_N];
        v[0] = c;
        v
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
    fn fmul(&self, a: &Fe, b: &Fe) -> Fe {
        let n = self.n;
        let mt = &self.mt;
        let mut prod = [0u64; 2 * MAX_N];
        for i in 0..(2 * n - 1) {
            let lo = i.saturating_sub(n - 1);
            let hi = i.min(n - 1);
            let mut acc: u128 = 0;
            for l in lo..=hi {
                acc += a[l] as u128 * b[i - l] as u128;
            }
            prod[i] = mt.redc(acc);
        }
        let mut out = [0u64; MAX_N];
        for j in 0..n {
            let mut acc: u128 = prod[j] as u128 * mt.r1 as u128;
            for i in n..(2 * n - 1) {
                acc += prod[i] as u128 * self.tpow[i - n][j] as u128;
            }
            out[j] = mt.redc(acc);
        }
        out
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

impl Arith for Fp {
    type T = Fe;
    fn rat(&self, q: &Rational) -> Fe {
        let num = self.mt.to_mont(self.mt.natural(q.numerator_ref()));
        let den = self.mt.to_mont(self.mt.natural(q.denominator_ref()));
        let v = self.mt.mul(num, self.mt.inv(den));
        self.constant(if *q < 0u32 { self.mt.sub(0, v) } else { v })
    }
    fn add(&self, a: &Fe, b: &Fe) -> Fe {
        let mut v = [0u64; MAX_N];
        for i in 0..self.n {
            v[i] = self.mt.add(a[i], b[i]);
        }
        v
    }
    fn sub(&self, a: &Fe, b: &Fe) -> Fe {
        let mut v = [0u64; MAX_N];
        for i in 0..self.n {
            v[i] = self.mt.sub(a[i], b[i]);
        }
        v
    }
    fn mul(&self, a: &Fe, b: &Fe) -> Fe {
        self.fmul(a, b)
    }
    fn zero(&self) -> Fe {
        [0u64; MAX_N]
    }
    fn scale_i(&self, a: &Fe, c: i64) -> Fe {
        self.scalar(a, self.mt.from_i64(c))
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
    let det = ar.add(
        &ar.sub(
            &m(c11, &m23),
            &m(c12, &ar.sub(&m(c12, c33), &m(c23, c13))),
        ),
        &m(c13, &ar.sub(&m(c12, c23), &m(c22, c13))),
    );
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

/// The rational data of an equilibrium, put over common denominators once.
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

/// The two norms `(N^(det C), N^(D))` over `Z` (see the module documentation), or `None` when
/// this method does not apply (then use the exact field arithmetic).
pub(crate) fn norms(inp: &NormInput) -> Option<(ZPoly, ZPoly)> {
    let n = inp.m.degree()?;
    if n == 0 || n > MAX_N {
        return None;
    }
    let mc: Vec<Rational> = (0..n).map(|i| inp.m.coeff(i)).collect();
    let a = lcm_dens(mc.iter());
    let vecs: Vec<Vec<Rational>> = inp
        .beta
        .iter()
        .chain(inp.gamma.iter())
        .chain(inp.k.iter())
        .map(|p| (0..n).map(|i| p.coeff(i)).collect())
        .collect();
    let d = lcm_dens(vecs.iter().flatten());
    let jd = lcm_dens(inp.j.iter());
    let m_num = numerators(&mc, &a);
    let v_num: Vec<Vec<Integer>> = vecs.iter().map(|v| numerators(v, &d)).collect();
    let j_num = numerators(inp.j, &jd);
    // s = d a^(n-1); c_det = jd^3 s^6, c_disc = jd^12 s^12
    let mut s = d.clone();
    for _ in 1..n {
        s *= &a;
    }
    let s3 = &s * &s * &s;
    let jd3 = &jd * &jd * &jd;
    let c_det = Integer::from(&jd3 * &s3 * &s3);
    let c_disc = {
        let x = &jd3 * &s3;
        Integer::from(&x * &x * &x * &x)
    };

    // ---- the bounds
    let log_r = {
        let mut r = 0.0f64;
        for (i, c) in mc.iter().enumerate() {
            let l = log2_abs(c);
            if l != f64::NEG_INFINITY {
                r = r.max(l / (n - i) as f64 + EPS);
            }
        }
        r + 1.0 + EPS
    };
    let value_bound = |v: &[Rational]| -> f64 {
        let mut acc = f64::NEG_INFINITY;
        for (l, c) in v.iter().enumerate() {
            let x = log2_abs(c);
            if x != f64::NEG_INFINITY {
                acc = lsum(acc, x + l as f64 * log_r + EPS);
            }
        }
        acc
    };
    let mj = Majorant;
    let lj: [Vec<f64>; 3] = std::array::from_fn(|i| vec![log2_abs(&inp.j[i])]);
    let lb: [Vec<f64>; 3] = std::array::from_fn(|i| vec![value_bound(&vecs[i])]);
    let lg: [Vec<f64>; 3] = std::array::from_fn(|i| vec![value_bound(&vecs[3 + i])]);
    let lk: [Vec<f64>; 3] = std::array::from_fn(|i| vec![value_bound(&vecs[6 + i]), lb[i][0]]);
    let cm = stiffness(&mj, &lj, &lb, &lg, &lk);
    let gm = gyroscopic(&mj, &lj, &lb, &lk);
    let gvec = [gm[2][1].clone(), gm[0][2].clone(), gm[1][0].clone()];
    let pm = sym_coefficients(&mj, &lj, &cm, &gvec);
    let dm = cubic_discriminant(&mj, &pm);
    let power = |f: &Vec<f64>| -> f64 {
        let mut acc = vec![0.0f64];
        for _ in 0..n {
            acc = mj.mul(&acc, f);
        }
        acc.into_iter().fold(f64::NEG_INFINITY, f64::max)
    };
    let bits = |c: &Integer, f: &Vec<f64>| -> f64 {
        let pb = power(f);
        if pb == f64::NEG_INFINITY {
            return 0.0;
        }
        n as f64 * log2_upper(c.unsigned_abs_ref()) + pb + 2.0
    };
    let bits_det = bits(&c_det, &pm[0]);
    let bits_disc = bits(&c_disc, &dm);
    if !(bits_det.is_finite() && bits_disc.is_finite()) {
        return None;
    }
    let count_det = (bits_det / PRIME_BITS_LOWER).ceil() as usize + 1;
    let count_disc = (bits_disc / PRIME_BITS_LOWER).ceil() as usize + 1;
    let count = count_det.max(count_disc);

    // ---- the residues
    let mut table = PRIMES.lock().unwrap_or_else(|e| e.into_inner());
    // a few spare primes in case some divide a denominator
    table.ensure(count + 4);
    let deg_det = 2 * n;
    let deg_disc = 8 * n;
    let mut used: Vec<usize> = Vec::new();
    let mut res_det: Vec<Vec<u64>> = Vec::new();
    let mut res_disc: Vec<Vec<u64>> = Vec::new();
    let mut idx = 0;
    while used.len() < count {
        if idx >= table.primes.len() {
            table.ensure(idx + 4);
        }
        let mt = table.primes[idx];
        let ok = [&a, &d, &jd].iter().all(|x| mt.natural(x) != 0);
        if ok {
            let want_det = used.len() < count_det;
            let want_disc = used.len() < count_disc;
            let (rd, rq) = residues(
                mt, n, &m_num, &a, &v_num, &d, &j_num, &jd, want_det, want_disc, deg_det,
                deg_disc,
            )?;
            let cd = mt.pow(mt.integer(&c_det), n as u64);
            let cq = mt.pow(mt.integer(&c_disc), n as u64);
            res_det.push(rd.iter().map(|x| mt.from_mont(mt.mul(*x, cd))).collect());
            res_disc.push(rq.iter().map(|x| mt.from_mont(mt.mul(*x, cq))).collect());
            used.push(idx);
        }
        idx += 1;
    }
    let det = crt(&table, &used[..count_det], &res_det[..count_det], deg_det);
    let disc = crt(&table, &used[..count_disc], &res_disc[..count_disc], deg_disc);
    Some((det, disc))
}

/// The residues (Montgomery form) of `Res(m, det C)(0 .. deg_det)` and `Res(m, D)(0 ..
/// deg_disc)` interpolated into coefficients, modulo one prime; `None` if `C` is not
/// symmetric or `G` not skew modulo the prime.
#[allow(clippy::too_many_arguments)]
fn residues(
    mt: Mont,
    n: usize,
    m_num: &[Integer],
    a: &Natural,
    v_num: &[Vec<Integer>],
    d: &Natural,
    j_num: &[Integer],
    jd: &Natural,
    want_det: bool,
    want_disc: bool,
    deg_det: usize,
    deg_disc: usize,
) -> Option<(Vec<u64>, Vec<u64>)> {
    let inv_of = |x: &Natural| mt.inv(mt.to_mont(mt.natural(x)));
    let (ia, id, ij) = (inv_of(a), inv_of(d), inv_of(jd));
    let m: Vec<u64> = m_num.iter().map(|c| mt.mul(mt.integer(c), ia)).collect();
    let fp = Fp::new(mt, &m);
    let elem = |v: &[Integer]| -> Fe {
        let mut e = [0u64; MAX_N];
        for (i, c) in v.iter().enumerate() {
            e[i] = mt.mul(mt.integer(c), id);
        }
        e
    };
    let beta: [Fe; 3] = std::array::from_fn(|i| elem(&v_num[i]));
    let gamma: [Fe; 3] = std::array::from_fn(|i| elem(&v_num[3 + i]));
    let k0: [Fe; 3] = std::array::from_fn(|i| elem(&v_num[6 + i]));
    let j: [Fe; 3] = std::array::from_fn(|i| fp.constant(mt.mul(mt.integer(&j_num[i]), ij)));
    let c0 = stiffness(&fp, &j, &beta, &gamma, &k0);
    let g0 = gyroscopic(&fp, &j, &beta, &k0);
    let same = |x: &Fe, y: &Fe| x[..n] == y[..n];
    let neg = |x: &Fe| fp.sub(&fp.zero(), x);
    let zero = fp.zero();
    for (r, s) in [(0, 1), (0, 2), (1, 2)] {
        if !same(&c0[r][s], &c0[s][r]) || !same(&g0[r][s], &neg(&g0[s][r])) {
            return None;
        }
    }
    if (0..3).any(|r| !same(&g0[r][r], &zero)) {
        return None;
    }
    let sb = skew(&fp, &beta);
    let ss = matmul(&fp, &sb, &sb);
    // C(kb) = C0 - kb [beta]^2 (the k_beta beta part of [k][beta]), g(kb) = g0 - kb beta
    let g0v = [g0[2][1], g0[0][2], g0[1][0]];
    let at = |kb: i64| -> [Fe; 4] {
        let kbm = mt.from_i64(kb);
        let c: M3<Fe> = std::array::from_fn(|r| {
            std::array::from_fn(|s| fp.sub(&c0[r][s], &fp.scalar(&ss[r][s], kbm)))
        });
        let g: [Fe; 3] = std::array::from_fn(|i| fp.sub(&g0v[i], &fp.scalar(&beta[i], kbm)));
        sym_coefficients(&fp, &j, &c, &g)
    };
    let (f0, f1, fm) = (at(0), at(1), at(-1));
    let half = mt.inv(mt.to_mont(2));
    // p_i(kb) = qa_i + qb_i kb + qc_i kb^2
    let qa: [Fe; 4] = f0;
    let qb: [Fe; 4] = std::array::from_fn(|i| fp.scalar(&fp.sub(&f1[i], &fm[i]), half));
    let qc: [Fe; 4] =
        std::array::from_fn(|i| fp.sub(&fp.scalar(&fp.add(&f1[i], &fm[i]), half), &f0[i]));
    let p_at = |i: usize, x: u64, x2: u64| -> Fe {
        fp.add(&fp.add(&qa[i], &fp.scalar(&qb[i], x)), &fp.scalar(&qc[i], x2))
    };
    let p3 = qa[3][0]; // J1 J2 J3, a constant
    let det_vals = |deg: usize| -> Vec<(u64, u64)> {
        (0..=deg)
            .map(|x| {
                let xm = mt.to_mont(x as u64);
                fp.resultant(&p_at(0, xm, mt.mul(xm, xm)))
            })
            .collect()
    };
    let disc_vals = |deg: usize| -> Vec<(u64, u64)> {
        (0..=deg)
            .map(|x| {
                let xm = mt.to_mont(x as u64);
                let x2 = mt.mul(xm, xm);
                let (d0, c1, b2) = (p_at(0, xm, x2), p_at(1, xm, x2), p_at(2, xm, x2));
                // 18 a b c d - 4 b^3 d + b^2 c^2 - 4 a c^3 - 27 a^2 d^2 (a = p3, b = p2, c = p1,
                // d = p0) = a (18 bcd - 4 c^3 - 27 a d^2) + b^2 (c^2 - 4 b d)
                let bb = fp.fmul(&b2, &b2);
                let cc = fp.fmul(&c1, &c1);
                let ccc = fp.fmul(&cc, &c1);
                let bc = fp.fmul(&b2, &c1);
                let bcd = fp.fmul(&bc, &d0);
                let dd = fp.fmul(&d0, &d0);
                let bd = fp.fmul(&b2, &d0);
                let inner = fp.sub(
                    &fp.sub(&fp.scalar(&bcd, mt.from_i64(18)), &fp.scalar(&ccc, mt.from_i64(4))),
                    &fp.scalar(&dd, mt.mul(p3, mt.from_i64(27))),
                );
                let tail = fp.fmul(&bb, &fp.sub(&cc, &fp.scalar(&bd, mt.from_i64(4))));
                let dv = fp.add(&fp.scalar(&inner, p3), &tail);
                fp.resultant(&dv)
            })
            .collect()
    };
    let rd = if want_det {
        interpolate(&mt, &batch_divide(&mt, det_vals(deg_det)))
    } else {
        Vec::new()
    };
    let rq = if want_disc {
        interpolate(&mt, &batch_divide(&mt, disc_vals(deg_disc)))
    } else {
        Vec::new()
    };
    Some((rd, rq))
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
        fact[i] = mt.mul(fact[i - 1], mt.to_mont(i as u64));
    }
    let mut inv_fact = mt.inv(fact[d]);
    let mut inv = vec![0u64; d + 1];
    for i in (1..=d).rev() {
        inv[i] = mt.mul(inv_fact, fact[i - 1]);
        inv_fact = mt.mul(inv_fact, mt.to_mont(i as u64));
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
    let mut len = 1;
    for k in (0..d).rev() {
        let km = mt.to_mont(k as u64);
        // p = p (x - k) + c_k
        for i in (1..=len).rev() {
            p[i] = mt.sub(p[i - 1], mt.mul(p[i], km));
        }
        p[0] = mt.sub(0, mt.mul(p[0], km));
        p[0] = mt.add(p[0], c[k]);
        len += 1;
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

    #[test]
    fn montgomery_and_primes() {
        assert!(is_prime((1u64 << 61) - 1));
        assert!(!is_prime((1u64 << 60) - 1));
        let mut t = PRIMES.lock().unwrap();
        t.ensure(3);
        let mt = t.primes[0];
        assert!(mt.p < 1 << 60 && mt.p > 1 << 59);
        let (x, y) = (123456789u64, 987654321u64);
        let z = mt.from_mont(mt.mul(mt.to_mont(x), mt.to_mont(y)));
        assert_eq!(z as u128, (x as u128 * y as u128) % mt.p as u128);
        let ix = mt.inv(mt.to_mont(x));
        assert_eq!(mt.from_mont(mt.mul(ix, mt.to_mont(x))), 1);
        // interpolation of 3 - 2x + 5x^2 from its values at 0, 1, 2, 3
        let vals: Vec<u64> = (0..4i64).map(|x| mt.from_i64(3 - 2 * x + 5 * x * x)).collect();
        let c: Vec<i64> = interpolate(&mt, &vals)
            .iter()
            .map(|v| {
                let w = mt.from_mont(*v);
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

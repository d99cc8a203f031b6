//! The linearised equations `J theta'' + G theta' + C theta = 0` (`docs/stability.md`), written
//! once over an abstract arithmetic so that exact number-field elements, rational enclosures and
//! `f64` enclosures all evaluate the very same formulas.

use crate::exact::{Rational, RationalInterval};
use crate::interval::Interval;
use crate::poly::QPoly;

/// A commutative ring in which the formulas are evaluated (with its context: the modulus of a
/// number field, for instance).
pub(crate) trait Arith {
    type T: Clone;
    fn rat(&self, q: &Rational) -> Self::T;
    fn add(&self, a: &Self::T, b: &Self::T) -> Self::T;
    fn sub(&self, a: &Self::T, b: &Self::T) -> Self::T;
    fn mul(&self, a: &Self::T, b: &Self::T) -> Self::T;
    fn zero(&self) -> Self::T {
        self.rat(&Rational::from(0u32))
    }
    fn scale_i(&self, a: &Self::T, c: i64) -> Self::T {
        self.mul(a, &self.rat(&Rational::from(c)))
    }
}

/// Rational interval arithmetic (rigorous enclosures).
pub(crate) struct RatIv;

impl Arith for RatIv {
    type T = RationalInterval;
    fn rat(&self, q: &Rational) -> RationalInterval {
        RationalInterval::point(q.clone())
    }
    fn add(&self, a: &RationalInterval, b: &RationalInterval) -> RationalInterval {
        a.add(b)
    }
    fn sub(&self, a: &RationalInterval, b: &RationalInterval) -> RationalInterval {
        a.sub(b)
    }
    fn mul(&self, a: &RationalInterval, b: &RationalInterval) -> RationalInterval {
        a.mul(b)
    }
}

/// `f64` interval arithmetic with outward rounding (the filter).
pub(crate) struct FloatIv;

impl Arith for FloatIv {
    type T = Interval;
    fn rat(&self, q: &Rational) -> Interval {
        Interval::from_rational(q)
    }
    fn add(&self, a: &Interval, b: &Interval) -> Interval {
        *a + *b
    }
    fn sub(&self, a: &Interval, b: &Interval) -> Interval {
        *a - *b
    }
    fn mul(&self, a: &Interval, b: &Interval) -> Interval {
        *a * *b
    }
    fn zero(&self) -> Interval {
        Interval::point(0.0)
    }
    fn scale_i(&self, a: &Interval, c: i64) -> Interval {
        *a * Interval::point(c as f64)
    }
}

/// The number field `Q[t]/(m)`, elements as polynomials of degree `< deg m` (`m` monic).
pub(crate) struct FieldArith {
    pub m: QPoly,
}

impl FieldArith {
    pub fn reduce(&self, a: &QPoly) -> QPoly {
        if a.degree() < self.m.degree() {
            return a.clone();
        }
        a.div_rem(&self.m).expect("m is nonzero").1
    }
}

impl Arith for FieldArith {
    type T = QPoly;
    fn rat(&self, q: &Rational) -> QPoly {
        QPoly::constant(q.clone())
    }
    fn add(&self, a: &QPoly, b: &QPoly) -> QPoly {
        a.add(b)
    }
    fn sub(&self, a: &QPoly, b: &QPoly) -> QPoly {
        a.sub(b)
    }
    fn mul(&self, a: &QPoly, b: &QPoly) -> QPoly {
        self.reduce(&a.mul(b))
    }
    fn zero(&self) -> QPoly {
        QPoly::zero()
    }
}

pub(crate) type M3<T> = [[T; 3]; 3];

/// `[v]`, the cross-product matrix: `[v] w = v x w`.
pub(crate) fn skew<A: Arith>(ar: &A, v: &[A::T; 3]) -> M3<A::T> {
    let z = ar.zero();
    let n = |x: &A::T| ar.sub(&z, x);
    [
        [z.clone(), n(&v[2]), v[1].clone()],
        [v[2].clone(), z.clone(), n(&v[0])],
        [n(&v[1]), v[0].clone(), z.clone()],
    ]
}

pub(crate) fn matmul<A: Arith>(ar: &A, a: &M3<A::T>, b: &M3<A::T>) -> M3<A::T> {
    std::array::from_fn(|r| {
        std::array::from_fn(|c| {
            let mut acc = ar.mul(&a[r][0], &b[0][c]);
            for k in 1..3 {
                acc = ar.add(&acc, &ar.mul(&a[r][k], &b[k][c]));
            }
            acc
        })
    })
}

fn matsub<A: Arith>(ar: &A, a: &M3<A::T>, b: &M3<A::T>) -> M3<A::T> {
    std::array::from_fn(|r| std::array::from_fn(|c| ar.sub(&a[r][c], &b[r][c])))
}

/// `[v] J` (J diagonal).
fn skew_j<A: Arith>(ar: &A, v: &[A::T; 3], j: &[A::T; 3]) -> M3<A::T> {
    let s = skew(ar, v);
    std::array::from_fn(|r| std::array::from_fn(|c| ar.mul(&s[r][c], &j[c])))
}

/// `J [v]` (J diagonal).
fn j_skew<A: Arith>(ar: &A, j: &[A::T; 3], v: &[A::T; 3]) -> M3<A::T> {
    let s = skew(ar, v);
    std::array::from_fn(|r| std::array::from_fn(|c| ar.mul(&j[r], &s[r][c])))
}

fn jv<A: Arith>(ar: &A, j: &[A::T; 3], v: &[A::T; 3]) -> [A::T; 3] {
    std::array::from_fn(|i| ar.mul(&j[i], &v[i]))
}

/// `C = ([beta] J - [J beta] - [k]) [beta] - 3 ([gamma] J - [J gamma]) [gamma]`.
pub(crate) fn stiffness<A: Arith>(
    ar: &A,
    j: &[A::T; 3],
    beta: &[A::T; 3],
    gamma: &[A::T; 3],
    k: &[A::T; 3],
) -> M3<A::T> {
    let left = matsub(
        ar,
        &matsub(ar, &skew_j(ar, beta, j), &skew(ar, &jv(ar, j, beta))),
        &skew(ar, k),
    );
    let t1 = matmul(ar, &left, &skew(ar, beta));
    let right = matsub(ar, &skew_j(ar, gamma, j), &skew(ar, &jv(ar, j, gamma)));
    let t2 = matmul(ar, &right, &skew(ar, gamma));
    std::array::from_fn(|r| std::array::from_fn(|c| ar.sub(&t1[r][c], &ar.scale_i(&t2[r][c], 3))))
}

/// `G = J [beta] + [beta] J - [J beta + k]`.
pub(crate) fn gyroscopic<A: Arith>(
    ar: &A,
    j: &[A::T; 3],
    beta: &[A::T; 3],
    k: &[A::T; 3],
) -> M3<A::T> {
    let jb = jv(ar, j, beta);
    let h: [A::T; 3] = std::array::from_fn(|i| ar.add(&jb[i], &k[i]));
    let s = skew(ar, &h);
    let a = j_skew(ar, j, beta);
    let b = skew_j(ar, beta, j);
    std::array::from_fn(|r| std::array::from_fn(|c| ar.sub(&ar.add(&a[r][c], &b[r][c]), &s[r][c])))
}

fn pmul<A: Arith>(ar: &A, a: &[A::T], b: &[A::T]) -> Vec<A::T> {
    let mut out = vec![ar.zero(); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] = ar.add(&out[i + j], &ar.mul(x, y));
        }
    }
    out
}

fn padd<A: Arith>(ar: &A, a: &[A::T], b: &[A::T], sub: bool) -> Vec<A::T> {
    let n = a.len().max(b.len());
    (0..n)
        .map(|i| {
            let x = a.get(i).cloned().unwrap_or_else(|| ar.zero());
            let y = b.get(i).cloned().unwrap_or_else(|| ar.zero());
            if sub {
                ar.sub(&x, &y)
            } else {
                ar.add(&x, &y)
            }
        })
        .collect()
}

/// The coefficients of `det(J lambda^2 + G lambda + C)`, `lambda^0 .. lambda^6`.
pub(crate) fn char_poly<A: Arith>(ar: &A, j: &[A::T; 3], g: &M3<A::T>, c: &M3<A::T>) -> Vec<A::T> {
    let e = |r: usize, s: usize| -> Vec<A::T> {
        vec![
            c[r][s].clone(),
            g[r][s].clone(),
            if r == s { j[r].clone() } else { ar.zero() },
        ]
    };
    let minor = |r1: usize, r2: usize, c1: usize, c2: usize| {
        padd(
            ar,
            &pmul(ar, &e(r1, c1), &e(r2, c2)),
            &pmul(ar, &e(r1, c2), &e(r2, c1)),
            true,
        )
    };
    let t0 = pmul(ar, &e(0, 0), &minor(1, 2, 1, 2));
    let t1 = pmul(ar, &e(0, 1), &minor(1, 2, 0, 2));
    let t2 = pmul(ar, &e(0, 2), &minor(1, 2, 0, 1));
    let mut p = padd(ar, &padd(ar, &t0, &t1, true), &t2, false);
    p.resize(7, ar.zero());
    p
}

/// The discriminant of `a x^3 + b x^2 + c x + d`:
/// `18abcd - 4b^3 d + b^2 c^2 - 4 a c^3 - 27 a^2 d^2`.
pub(crate) fn cubic_discriminant<A: Arith>(ar: &A, p: &[A::T; 4]) -> A::T {
    let [d, c, b, a] = p;
    let m = |x: &A::T, y: &A::T| ar.mul(x, y);
    let abcd = m(&m(a, b), &m(c, d));
    let b3d = m(&m(&m(b, b), b), d);
    let b2c2 = m(&m(b, b), &m(c, c));
    let ac3 = m(&m(a, c), &m(c, c));
    let a2d2 = m(&m(a, a), &m(d, d));
    let s = ar.sub(&ar.scale_i(&abcd, 18), &ar.scale_i(&b3d, 4));
    let s = ar.add(&s, &b2c2);
    let s = ar.sub(&s, &ar.scale_i(&ac3, 4));
    ar.sub(&s, &ar.scale_i(&a2d2, 27))
}

/// The coefficients `p0..p3` of `P(mu)` only (the even coefficients of `P(lambda)`), by the
/// same formulas as [`quantities`] without the minors and the discriminant.
pub(crate) fn characteristic_coefficients<A: Arith>(
    ar: &A,
    j: &[A::T; 3],
    beta: &[A::T; 3],
    gamma: &[A::T; 3],
    k: &[A::T; 3],
) -> [A::T; 4] {
    let c = stiffness(ar, j, beta, gamma, k);
    let g = gyroscopic(ar, j, beta, k);
    let lam = char_poly(ar, j, &g, &c);
    [
        lam[0].clone(),
        lam[2].clone(),
        lam[4].clone(),
        lam[6].clone(),
    ]
}

/// The signs the verdict needs, from `f64` enclosures, using that `C` is symmetric and `G`
/// skew-symmetric at an equilibrium: the enclosures of `C_rs` and `C_sr` both contain the same
/// true value, so their intersection does (an empty intersection proves the enclosures hold
/// no equilibrium: `None`). With `G = [g]` (`g = (G32, G13, G21)`) and `C` symmetric,
/// `det(A + [g]) = det A + g^T A g` for the symmetric `A = J mu + C` gives
///
/// ```text
/// p3 = J1 J2 J3,   p2 = J1 J2 C33 + J1 J3 C22 + J2 J3 C11 + g^T J g,
/// p1 = J1 (C22 C33 - C23^2) + J2 (C11 C33 - C13^2) + J3 (C11 C22 - C12^2) + g^T C g,
/// p0 = det C,
/// ```
///
/// far fewer interval operations than the general `det(J lambda^2 + G lambda + C)`.
/// Returns `[det C, C11, C11 C22 - C12^2, disc, p1, p2]`.
pub(crate) fn float_signs(
    j: &[Interval; 3],
    beta: &[Interval; 3],
    gamma: &[Interval; 3],
    k: &[Interval; 3],
) -> Option<[Interval; 6]> {
    let ar = FloatIv;
    let c0 = stiffness(&ar, j, beta, gamma, k);
    let g0 = gyroscopic(&ar, j, beta, k);
    let sym = |r: usize, s: usize| c0[r][s].intersect(&c0[s][r]);
    let (c11, c22, c33) = (c0[0][0], c0[1][1], c0[2][2]);
    let (c12, c13, c23) = (sym(0, 1)?, sym(0, 2)?, sym(1, 2)?);
    let g = [
        g0[2][1].intersect(&(-g0[1][2]))?,
        g0[0][2].intersect(&(-g0[2][0]))?,
        g0[1][0].intersect(&(-g0[0][1]))?,
    ];
    let m23 = c22 * c33 - c23 * c23;
    let m13 = c11 * c33 - c13 * c13;
    let m12 = c11 * c22 - c12 * c12;
    let det = c11 * m23 - c12 * (c12 * c33 - c23 * c13) + c13 * (c12 * c23 - c22 * c13);
    let gcg = c11 * g[0] * g[0]
        + c22 * g[1] * g[1]
        + c33 * g[2] * g[2]
        + Interval::point(2.0) * (c12 * g[0] * g[1] + c13 * g[0] * g[2] + c23 * g[1] * g[2]);
    let p1 = j[0] * m23 + j[1] * m13 + j[2] * m12 + gcg;
    let gjg = j[0] * g[0] * g[0] + j[1] * g[1] * g[1] + j[2] * g[2] * g[2];
    let p2 = j[0] * j[1] * c33 + j[0] * j[2] * c22 + j[1] * j[2] * c11 + gjg;
    let p3 = j[0] * j[1] * j[2];
    let disc = cubic_discriminant(&ar, &[det, p1, p2, p3]);
    Some([det, c11, m12, disc, p1, p2])
}

/// Every quantity the verdict needs, at one equilibrium and one `k`.
#[derive(Clone, Debug)]
pub(crate) struct Quantities<T> {
    /// `C` (not assumed symmetric).
    pub c: M3<T>,
    /// `G`.
    pub g: M3<T>,
    /// `P(mu)` coefficients `mu^0 .. mu^3` (the even coefficients of `P(lambda)`).
    pub p: [T; 4],
    /// The odd coefficients of `P(lambda)` (`lambda^1, lambda^3, lambda^5`): zero when `C` is
    /// symmetric.
    pub odd: [T; 3],
    /// `C11`.
    pub c11: T,
    /// `C11 C22 - C12 C21`.
    pub m2: T,
    /// The discriminant of `P(mu)`.
    pub disc: T,
}

pub(crate) fn quantities<A: Arith>(
    ar: &A,
    j: &[A::T; 3],
    beta: &[A::T; 3],
    gamma: &[A::T; 3],
    k: &[A::T; 3],
) -> Quantities<A::T> {
    let c = stiffness(ar, j, beta, gamma, k);
    let g = gyroscopic(ar, j, beta, k);
    let lam = char_poly(ar, j, &g, &c);
    let p = [
        lam[0].clone(),
        lam[2].clone(),
        lam[4].clone(),
        lam[6].clone(),
    ];
    let odd = [lam[1].clone(), lam[3].clone(), lam[5].clone()];
    let c11 = c[0][0].clone();
    let m2 = ar.sub(&ar.mul(&c[0][0], &c[1][1]), &ar.mul(&c[0][1], &c[1][0]));
    let disc = cubic_discriminant(ar, &p);
    Quantities {
        c,
        g,
        p,
        odd,
        c11,
        m2,
        disc,
    }
}

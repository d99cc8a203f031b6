//! `Q(sqrt d)`: exact arithmetic and exact signs in a real quadratic field, for the closed-form
//! solutions of the gyrostat's special groups (`gyrostat::solve::special`).

use super::{Rational, RationalInterval};

/// An element `r + t sqrt(d)` of `Q(sqrt d)` for a fixed rational `d >= 0` that is either not
/// a perfect square or (then `t = 0` throughout) irrelevant: exact arithmetic and exact signs.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct QSqrt {
    /// The rational part `r`.
    pub(crate) r: Rational,
    /// The coefficient `t` of `sqrt d`.
    pub(crate) t: Rational,
}

impl QSqrt {
    pub(crate) fn rat(r: Rational) -> QSqrt {
        QSqrt {
            r,
            t: Rational::from(0u32),
        }
    }
    pub(crate) fn zero() -> QSqrt {
        QSqrt::rat(Rational::from(0u32))
    }
    pub(crate) fn add(&self, o: &QSqrt) -> QSqrt {
        QSqrt {
            r: &self.r + &o.r,
            t: &self.t + &o.t,
        }
    }
    pub(crate) fn sub(&self, o: &QSqrt) -> QSqrt {
        QSqrt {
            r: &self.r - &o.r,
            t: &self.t - &o.t,
        }
    }
    pub(crate) fn mul(&self, o: &QSqrt, d: &Rational) -> QSqrt {
        QSqrt {
            r: &self.r * &o.r + &self.t * &o.t * d,
            t: &self.r * &o.t + &self.t * &o.r,
        }
    }
    pub(crate) fn scale(&self, c: &Rational) -> QSqrt {
        QSqrt {
            r: &self.r * c,
            t: &self.t * c,
        }
    }
    /// Exact: `sqrt d` is irrational whenever some `t != 0`, so `r + t sqrt d = 0` iff both are 0.
    pub(crate) fn is_zero(&self) -> bool {
        self.r == 0u32 && self.t == 0u32
    }
    /// The exact sign of `r + t sqrt d` (`d >= 0`).
    pub(crate) fn sign(&self, d: &Rational) -> i32 {
        let sr = sgn(&self.r);
        let st = if *d == 0u32 { 0 } else { sgn(&self.t) };
        if st == 0 {
            return sr;
        }
        if sr == 0 || sr == st {
            return st;
        }
        // opposite signs: compare r^2 with t^2 d
        let lhs = &self.r * &self.r;
        let rhs = &self.t * &self.t * d;
        match lhs.cmp(&rhs) {
            std::cmp::Ordering::Greater => sr,
            std::cmp::Ordering::Less => st,
            std::cmp::Ordering::Equal => 0,
        }
    }
    /// `self / o` (`o != 0`), through the conjugate: exact.
    pub(crate) fn div(&self, o: &QSqrt, d: &Rational) -> QSqrt {
        let norm = &o.r * &o.r - &o.t * &o.t * d;
        let conj = QSqrt {
            r: o.r.clone(),
            t: -o.t.clone(),
        };
        self.mul(&conj, d).scale(&(Rational::from(1u32) / norm))
    }
    /// An enclosure, given an enclosure `sq` of `sqrt d`.
    pub(crate) fn enclose(&self, sq: &RationalInterval) -> RationalInterval {
        if self.t == 0u32 {
            return RationalInterval::point(self.r.clone());
        }
        RationalInterval::point(self.r.clone()).add(&sq.scale(&self.t))
    }
    /// The value at an approximation `s` of `sqrt d`.
    pub(crate) fn approx(&self, s: &Rational) -> Rational {
        &self.r + &self.t * s
    }
}

/// The sign of a rational: -1, 0 or 1.
pub(crate) fn sgn(q: &Rational) -> i32 {
    match q.partial_cmp(&0u32) {
        Some(std::cmp::Ordering::Greater) => 1,
        Some(std::cmp::Ordering::Less) => -1,
        _ => 0,
    }
}

/// A vector of `Q(sqrt d)^3`.
pub(crate) type QVec = [QSqrt; 3];

/// The cross product in `Q(sqrt d)^3`.
pub(crate) fn qcross(u: &QVec, v: &QVec, d: &Rational) -> QVec {
    [
        u[1].mul(&v[2], d).sub(&u[2].mul(&v[1], d)),
        u[2].mul(&v[0], d).sub(&u[0].mul(&v[2], d)),
        u[0].mul(&v[1], d).sub(&u[1].mul(&v[0], d)),
    ]
}

/// The dot product in `Q(sqrt d)^3`.
pub(crate) fn qdot(u: &QVec, v: &QVec, d: &Rational) -> QSqrt {
    u[0].mul(&v[0], d)
        .add(&u[1].mul(&v[1], d))
        .add(&u[2].mul(&v[2], d))
}

/// `u . diag(j) v` in `Q(sqrt d)^3`.
pub(crate) fn qjdot(j: &[Rational; 3], u: &QVec, v: &QVec, d: &Rational) -> QSqrt {
    u[0].mul(&v[0], d)
        .scale(&j[0])
        .add(&u[1].mul(&v[1], d).scale(&j[1]))
        .add(&u[2].mul(&v[2], d).scale(&j[2]))
}

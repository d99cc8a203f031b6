//! The reconstruction of the generic branch on dyadic intervals: the same enclosures as the
//! rational-interval code of `reconstruct.rs`, value for value, without its gcds.
//!
//! Every enclosure of the reconstruction has dyadic ends (`m 2^e`, `m` an integer): the data
//! are the integers `D J`, `D k`, the isolating interval of the projected coordinate has dyadic
//! ends, exact sums and products of dyadics are dyadic, and every quotient and square root is
//! rounded outward to a dyadic grid `2^-prec` right away (`frame::round_out`,
//! `RationalInterval::sqrt`). The rational-interval code therefore spends most of its time
//! (docs/performance.md: 78 % of a case, half of it gcds) normalising fractions whose
//! denominators are powers of two. [`Dy`] keeps the mantissa and the exponent apart: a sum
//! aligns exponents by a shift, a product multiplies mantissas, a rounded quotient is one
//! integer division with floor or ceiling, a rounded square root one integer square root.
//!
//! **Why the results are identical.** Each operation here returns the *same rational values*
//! as the operation it replaces: addition, subtraction, negation, products and scalings are
//! exact in both; `floor(q 2^p)` and `ceil(q 2^p)` of an exact quotient `q = a/b` are computed
//! by integer division with the same rounding direction, and `floor`/`ceil` commute with the
//! `min`/`max` over the four candidate end quotients; the square root is the same integer
//! square root of the same floor. Comparisons (the maximum of `max_by`, signs, zero tests) are
//! exact. So every enclosure, midpoint, residual and verdict equals the rational path's one
//! (rationals are canonical), and the printed output is byte for byte the same. When an input
//! is not dyadic (an isolating interval with another denominator) [`generic`] returns `None`
//! and the caller runs the rational-interval path instead: the fallback is never less
//! rigorous, only slower.

use super::{Equilibrium, EquilibriumBranch};
use crate::exact::traits::{DivRound, FloorSqrt, IsPowerOf2, RoundingMode, ShrRound};
use crate::exact::{Integer, Natural, Rational, RationalInterval};
use crate::poly::ZPoly;
use std::cmp::Ordering;

/// The dyadic number `m 2^e`.
#[derive(Debug, Clone)]
pub(crate) struct Dy {
    m: Integer,
    e: i64,
}

fn zero_int() -> Integer {
    Integer::from(0u32)
}

impl Dy {
    fn int(m: Integer) -> Dy {
        Dy { m, e: 0 }
    }

    fn zero() -> Dy {
        Dy::int(zero_int())
    }

    /// `q` as a dyadic, `None` if its denominator is not a power of two.
    pub(crate) fn from_rational(q: &Rational) -> Option<Dy> {
        let d = q.denominator_ref();
        if !d.is_power_of_2() {
            return None;
        }
        let shift = d.significant_bits_u64() - 1;
        let n = Integer::from(q.numerator_ref().clone());
        let m = if *q < 0u32 { -n } else { n };
        Some(Dy {
            m,
            e: -(shift as i64),
        })
    }

    /// The exact rational value.
    pub(crate) fn to_rational(&self) -> Rational {
        Rational::from(self.m.clone()) << self.e
    }

    fn sign(&self) -> Ordering {
        self.m.cmp(&zero_int())
    }

    fn neg(&self) -> Dy {
        Dy {
            m: -self.m.clone(),
            e: self.e,
        }
    }

    // `add`, `sub`, `cmp` shift only the mantissa with the larger exponent (borrowing the
    // other): the values of aligning both, one allocation instead of two or three
    fn add(&self, o: &Dy) -> Dy {
        self.add_parts(&o.m, o.e)
    }

    /// `self + m 2^e`.
    fn add_parts(&self, m: &Integer, e: i64) -> Dy {
        if *m == 0u32 {
            return self.clone();
        }
        if self.m == 0u32 {
            return Dy { m: m.clone(), e };
        }
        match self.e.cmp(&e) {
            Ordering::Equal => Dy { m: &self.m + m, e },
            Ordering::Greater => Dy {
                m: (&self.m << ((self.e - e) as u64)) + m,
                e,
            },
            Ordering::Less => Dy {
                m: &self.m + (m << ((e - self.e) as u64)),
                e: self.e,
            },
        }
    }

    /// `self - o` (the value of `self + (-o)`).
    fn sub(&self, o: &Dy) -> Dy {
        if o.m == 0u32 {
            return self.clone();
        }
        if self.m == 0u32 {
            return o.neg();
        }
        match self.e.cmp(&o.e) {
            Ordering::Equal => Dy {
                m: &self.m - &o.m,
                e: o.e,
            },
            Ordering::Greater => Dy {
                m: (&self.m << ((self.e - o.e) as u64)) - &o.m,
                e: o.e,
            },
            Ordering::Less => Dy {
                m: &self.m - (&o.m << ((o.e - self.e) as u64)),
                e: self.e,
            },
        }
    }

    fn mul(&self, o: &Dy) -> Dy {
        Dy {
            m: &self.m * &o.m,
            e: self.e + o.e,
        }
    }

    fn cmp(&self, o: &Dy) -> Ordering {
        let (sa, sb) = (self.sign(), o.sign());
        if sa != sb {
            return sa.cmp(&sb);
        }
        match self.e.cmp(&o.e) {
            Ordering::Equal => self.m.cmp(&o.m),
            Ordering::Greater => (&self.m << ((self.e - o.e) as u64)).cmp(&o.m),
            Ordering::Less => self.m.cmp(&(&o.m << ((o.e - self.e) as u64))),
        }
    }

    fn half(&self) -> Dy {
        Dy {
            m: self.m.clone(),
            e: self.e - 1,
        }
    }

    /// `floor` or `ceiling` (by `rm`) of `self 2^prec`, times `2^-prec`.
    fn round(&self, prec: u64, rm: RoundingMode) -> Dy {
        let target = -(prec as i64);
        if self.e >= target {
            return self.clone();
        }
        let (m, _) = (&self.m).shr_round((target - self.e) as u64, rm);
        Dy { m, e: target }
    }

    /// `floor` or `ceiling` (by `rm`) of `(self / o) 2^prec`, times `2^-prec`; `o != 0`.
    fn div_round(&self, o: &Dy, prec: u64, rm: RoundingMode) -> Dy {
        let (num, den) = self.quotient_operands(o, prec);
        let (m, _) = num.div_round(den, rm);
        Dy {
            m,
            e: -(prec as i64),
        }
    }

    /// Integers `num`, `den` with `num / den = (self / o) 2^prec`.
    fn quotient_operands(&self, o: &Dy, prec: u64) -> (Integer, Integer) {
        let s = self.e - o.e + prec as i64;
        if s >= 0 {
            (&self.m << (s as u64), o.m.clone())
        } else {
            (self.m.clone(), &o.m << ((-s) as u64))
        }
    }

    /// Both `floor` and `ceiling` of `(self / o) 2^prec`, times `2^-prec`, from one integer
    /// division (`ceiling = floor + 1` unless the division is exact); `o != 0`.
    fn div_floor_ceil(&self, o: &Dy, prec: u64) -> (Dy, Dy) {
        let (num, den) = self.quotient_operands(o, prec);
        let (q, o) = num.div_round(den, RoundingMode::Floor);
        let exact = o == Ordering::Equal;
        let e = -(prec as i64);
        let c = if exact {
            q.clone()
        } else {
            &q + Integer::from(1u32)
        };
        (Dy { m: q, e }, Dy { m: c, e })
    }

    fn max(self, o: Dy) -> Dy {
        if o.cmp(&self) == Ordering::Greater {
            o
        } else {
            self
        }
    }

    fn min(self, o: Dy) -> Dy {
        if o.cmp(&self) == Ordering::Less {
            o
        } else {
            self
        }
    }
}

/// The interval `[lo, hi]` with dyadic ends (the rational interval of the same ends).
#[derive(Debug, Clone)]
pub(crate) struct DyI {
    lo: Dy,
    hi: Dy,
}

type V3 = [DyI; 3];

impl DyI {
    fn point(d: Dy) -> DyI {
        DyI {
            lo: d.clone(),
            hi: d,
        }
    }

    fn int(m: &Integer) -> DyI {
        DyI::point(Dy::int(m.clone()))
    }

    /// `[lo, hi]` ordered (as `RationalInterval::new`).
    fn new(a: Dy, b: Dy) -> DyI {
        if a.cmp(&b) == Ordering::Greater {
            DyI { lo: b, hi: a }
        } else {
            DyI { lo: a, hi: b }
        }
    }

    pub(crate) fn from_rational(v: &RationalInterval) -> Option<DyI> {
        Some(DyI {
            lo: Dy::from_rational(&v.lo)?,
            hi: Dy::from_rational(&v.hi)?,
        })
    }

    pub(crate) fn to_rational(&self) -> RationalInterval {
        RationalInterval {
            lo: self.lo.to_rational(),
            hi: self.hi.to_rational(),
        }
    }

    fn is_point(&self) -> bool {
        self.lo.cmp(&self.hi) == Ordering::Equal
    }

    fn contains_zero(&self) -> bool {
        self.lo.sign() != Ordering::Greater && self.hi.sign() != Ordering::Less
    }

    fn add(&self, o: &DyI) -> DyI {
        DyI {
            lo: self.lo.add(&o.lo),
            hi: self.hi.add(&o.hi),
        }
    }

    fn sub(&self, o: &DyI) -> DyI {
        DyI {
            lo: self.lo.sub(&o.hi),
            hi: self.hi.sub(&o.lo),
        }
    }

    fn neg(&self) -> DyI {
        DyI {
            lo: self.hi.neg(),
            hi: self.lo.neg(),
        }
    }

    /// Product: the minimum and maximum of the four end products, chosen by the signs of the
    /// ends (two products except when both factors straddle 0).
    fn mul(&self, o: &DyI) -> DyI {
        if self.is_point() && o.is_point() {
            return DyI::point(self.lo.mul(&o.lo));
        }
        let (a, b, c, d) = (&self.lo, &self.hi, &o.lo, &o.hi);
        let nonneg = |x: &Dy| x.sign() != Ordering::Less;
        let nonpos = |x: &Dy| x.sign() != Ordering::Greater;
        let (lo, hi) = if nonneg(a) {
            if nonneg(c) {
                (a.mul(c), b.mul(d))
            } else if nonpos(d) {
                (b.mul(c), a.mul(d))
            } else {
                (b.mul(c), b.mul(d))
            }
        } else if nonpos(b) {
            if nonneg(c) {
                (a.mul(d), b.mul(c))
            } else if nonpos(d) {
                (b.mul(d), a.mul(c))
            } else {
                (a.mul(d), a.mul(c))
            }
        } else if nonneg(c) {
            (a.mul(d), b.mul(d))
        } else if nonpos(d) {
            (b.mul(c), a.mul(c))
        } else {
            (a.mul(d).min(b.mul(c)), a.mul(c).max(b.mul(d)))
        };
        DyI { lo, hi }
    }

    /// Product with an integer.
    fn scale(&self, c: &Integer) -> DyI {
        let times = |d: &Dy| Dy {
            m: &d.m * c,
            e: d.e,
        };
        DyI::new(times(&self.lo), times(&self.hi))
    }

    /// `self + c` for an integer `c` (the value of `add(&DyI::int(c))`).
    fn add_int(&self, c: &Integer) -> DyI {
        DyI {
            lo: self.lo.add_parts(c, 0),
            hi: self.hi.add_parts(c, 0),
        }
    }

    /// `frame::round_out`: the ends rounded outward to the grid `2^-prec`.
    fn round_out(&self, prec: u64) -> DyI {
        DyI {
            lo: self.lo.round(prec, RoundingMode::Floor),
            hi: self.hi.round(prec, RoundingMode::Ceiling),
        }
    }

    /// `round_out(self.div(o), prec)`; `None` if `o` contains zero.
    fn div_round(&self, o: &DyI, prec: u64) -> Option<DyI> {
        if o.contains_zero() {
            return None;
        }
        if self.is_point() && o.is_point() {
            let (lo, hi) = self.lo.div_floor_ceil(&o.lo, prec);
            return Some(DyI { lo, hi });
        }
        // the smallest and the largest of the four end quotients, by the signs (the divisor
        // has one strict sign); floor and ceiling are monotone
        let (x, y) = (&self.lo, &self.hi);
        let nonneg = |v: &Dy| v.sign() != Ordering::Less;
        let (lo, hi) = if o.lo.sign() == Ordering::Greater {
            (
                (x, if nonneg(x) { &o.hi } else { &o.lo }),
                (y, if nonneg(y) { &o.lo } else { &o.hi }),
            )
        } else {
            (
                (y, if nonneg(y) { &o.hi } else { &o.lo }),
                (x, if nonneg(x) { &o.lo } else { &o.hi }),
            )
        };
        Some(DyI {
            lo: lo.0.div_round(lo.1, prec, RoundingMode::Floor),
            hi: hi.0.div_round(hi.1, prec, RoundingMode::Ceiling),
        })
    }

    /// `RationalInterval::sqrt(bits)`.
    fn sqrt(&self, bits: u64) -> Option<DyI> {
        if self.hi.sign() == Ordering::Less {
            return None;
        }
        let root = |d: &Dy| -> Integer {
            // floor(d 4^bits)
            let f = Dy {
                m: d.m.clone(),
                e: d.e + 2 * bits as i64,
            }
            .round(0, RoundingMode::Floor);
            let f = &f.m << (f.e as u64);
            match Natural::try_from(f) {
                Ok(n) => Integer::from(n.floor_sqrt()),
                Err(_) => zero_int(),
            }
        };
        let e = -(bits as i64);
        let lo = if self.lo.sign() != Ordering::Greater {
            Dy::zero()
        } else {
            Dy {
                m: root(&self.lo),
                e,
            }
        };
        let hi = Dy {
            m: root(&self.hi) + Integer::from(1u32),
            e,
        };
        Some(DyI { lo, hi })
    }

    fn midpoint(&self) -> Dy {
        self.lo.add(&self.hi).half()
    }
}

fn dot(u: &V3, v: &V3) -> DyI {
    u[0].mul(&v[0]).add(&u[1].mul(&v[1])).add(&u[2].mul(&v[2]))
}

fn cross(u: &V3, v: &V3) -> V3 {
    [
        u[1].mul(&v[2]).sub(&u[2].mul(&v[1])),
        u[2].mul(&v[0]).sub(&u[0].mul(&v[2])),
        u[0].mul(&v[1]).sub(&u[1].mul(&v[0])),
    ]
}

fn jvec(j: &[Integer; 3], u: &V3) -> V3 {
    [0, 1, 2].map(|i| u[i].scale(&j[i]))
}

fn round3(v: &V3, prec: u64) -> V3 {
    [0, 1, 2].map(|i| v[i].round_out(prec))
}

fn to_rational3(v: &V3) -> [RationalInterval; 3] {
    [0, 1, 2].map(|i| v[i].to_rational())
}

/// `reconstruct::horner`.
fn horner(p: &ZPoly, x: &DyI, prec: u64) -> DyI {
    let mut acc = DyI::point(Dy::zero());
    for c in p.coeffs().iter().rev() {
        acc = acc.mul(x).add_int(c).round_out(prec);
    }
    acc
}

/// `reconstruct::eval_on` (the same `f64` monotonicity test, the same exact end values).
fn eval_on(p: &ZPoly, x: &RationalInterval, xd: &DyI, prec: u64) -> Option<DyI> {
    if super::reconstruct::monotone_on(p, x) {
        // the exact values p(lo), p(hi) (exact dyadic Horner: the same rationals as the
        // homogeneous integer evaluation of `reconstruct::eval_on`)
        let at = |q: &Dy| -> Dy {
            let mut acc = Dy::zero();
            for c in p.coeffs().iter().rev() {
                acc = acc.mul(q).add_parts(c, 0);
            }
            acc
        };
        return Some(DyI::new(at(&xd.lo), at(&xd.hi)));
    }
    Some(horner(p, xd, prec))
}

trait Bits {
    fn significant_bits_u64(&self) -> u64;
}

impl Bits for Natural {
    fn significant_bits_u64(&self) -> u64 {
        use crate::exact::traits::SignificantBits;
        self.significant_bits()
    }
}

/// `reconstruct::inormalize`.
fn normalize(v: &V3, prec: u64) -> Option<V3> {
    let n = dot(v, v).sqrt(prec)?;
    if n.lo.sign() != Ordering::Greater {
        return None;
    }
    let a = v[0].div_round(&n, prec)?;
    let b = v[1].div_round(&n, prec)?;
    let c = v[2].div_round(&n, prec)?;
    Some([a, b, c])
}

/// `frame::iquaternion` followed by `round_out(prec)` of each component.
fn quaternion(alpha: &V3, beta: &V3, gamma: &V3, bits: u64) -> Option<[DyI; 4]> {
    let col = [alpha, beta, gamma];
    let c = |i: usize, jj: usize| &col[jj][i];
    let one = DyI::point(Dy::int(Integer::from(1u32)));
    let sq = [
        one.add(c(0, 0)).add(c(1, 1)).add(c(2, 2)),
        one.add(c(0, 0)).sub(c(1, 1)).sub(c(2, 2)),
        one.sub(c(0, 0)).add(c(1, 1)).sub(c(2, 2)),
        one.sub(c(0, 0)).sub(c(1, 1)).add(c(2, 2)),
    ];
    let mids = [0, 1, 2, 3].map(|i| sq[i].midpoint());
    // `Iterator::max_by` (the last of equal maxima), as in `frame::iquaternion`
    let best = (0..4).max_by(|&i, &k| mids[i].cmp(&mids[k])).expect("4");
    let two_q = sq[best].sqrt(bits)?;
    let four_q = DyI {
        lo: Dy {
            m: two_q.lo.m.clone(),
            e: two_q.lo.e + 1,
        },
        hi: Dy {
            m: two_q.hi.m.clone(),
            e: two_q.hi.e + 1,
        },
    };
    let pair = |i: usize, k: usize| -> DyI {
        let (lo, hi) = if i < k { (i, k) } else { (k, i) };
        match (lo, hi) {
            (0, 1) => c(2, 1).sub(c(1, 2)),
            (0, 2) => c(0, 2).sub(c(2, 0)),
            (0, 3) => c(1, 0).sub(c(0, 1)),
            (1, 2) => c(0, 1).add(c(1, 0)),
            (1, 3) => c(0, 2).add(c(2, 0)),
            (2, 3) => c(1, 2).add(c(2, 1)),
            _ => unreachable!(),
        }
    };
    let mut q = Vec::with_capacity(4);
    // the exact (unrounded) `q0 < 0` of `frame::iquaternion`: `four_q > 0`, so the upper end
    // of `pair / four_q` has the sign of the upper end of `pair`
    let mut negative = false;
    for i in 0..4 {
        if i == best {
            q.push(
                DyI {
                    lo: two_q.lo.half(),
                    hi: two_q.hi.half(),
                }
                .round_out(bits),
            );
        } else {
            let p = pair(best, i);
            if i == 0 {
                negative = p.hi.sign() == Ordering::Less;
            }
            q.push(p.div_round(&four_q, bits)?);
        }
    }
    if best == 0 {
        // `[lo, hi] / 2` with `lo >= 0`: never negative
        negative = false;
    }
    if negative {
        q = q.into_iter().map(|x| x.neg()).collect();
    }
    q.try_into().ok()
}

/// `reconstruct::generic` on dyadic intervals, the same result value for value; `None` if an
/// input is not dyadic or an enclosure fails (the caller then runs the rational path, which
/// gives the rational path's answer in both cases).
#[allow(clippy::too_many_arguments)]
pub(crate) fn generic(
    j: &[Rational; 3],
    k: &[Rational; 3],
    t: &[[Integer; 3]; 3],
    s11: &ZPoly,
    s10: &ZPoly,
    x: &RationalInterval,
    degenerate: bool,
    prec: u64,
    scale: &Rational,
) -> Option<[Equilibrium; 2]> {
    let int = |q: &Rational| -> Option<Integer> { Integer::try_from(q).ok() };
    let ji = [int(&j[0])?, int(&j[1])?, int(&j[2])?];
    let ki = [int(&k[0])?, int(&k[1])?, int(&k[2])?];
    let di = int(scale)?;
    if di <= 0u32 {
        return None;
    }
    let xd = DyI::from_rational(x)?;
    let d = eval_on(s11, x, &xd, prec + 32)?;
    let n = eval_on(s10, x, &xd, prec + 32)?;
    let z = n.div_round(&d, prec + 32)?.neg();
    let y = [xd, DyI::int(&Integer::from(1u32)), z];
    let v: V3 = [0, 1, 2].map(|i| {
        y[0].scale(&t[i][0])
            .add(&y[1].scale(&t[i][1]))
            .add(&y[2].scale(&t[i][2]))
    });
    let a = normalize(&v, prec + 16)?;
    let kv: V3 = [0, 1, 2].map(|i| DyI::int(&ki[i]));
    // gamma = -m/(alpha.k), beta = gamma x alpha; for -alpha the rational code computes
    // exactly -gamma and the same beta (m is even in alpha, alpha.k odd, interval products of
    // two negated factors have the same four end products, and rounding commutes with
    // negation), so they are computed once
    let m = cross(&a, &jvec(&ji, &a));
    let ak = dot(&a, &kv);
    let g0 = m[0].div_round(&ak, prec)?;
    let g1 = m[1].div_round(&ak, prec)?;
    let g2 = m[2].div_round(&ak, prec)?;
    let gamma = [g0.neg(), g1.neg(), g2.neg()];
    let beta = round3(&cross(&gamma, &a), prec);
    let neg_a = [a[0].neg(), a[1].neg(), a[2].neg()];
    let neg_gamma = [g0, g1, g2];
    let first = finish(
        &ji,
        &kv,
        j,
        k,
        round3(&a, prec),
        beta.clone(),
        gamma,
        degenerate,
        prec,
        &di,
        scale,
    )?;
    let second = finish(
        &ji,
        &kv,
        j,
        k,
        round3(&neg_a, prec),
        beta,
        neg_gamma,
        degenerate,
        prec,
        &di,
        scale,
    )?;
    Some([first, second])
}

/// `reconstruct::finish` for the generic branch.
#[allow(clippy::too_many_arguments)]
fn finish(
    ji: &[Integer; 3],
    kv: &V3,
    j: &[Rational; 3],
    k: &[Rational; 3],
    alpha: V3,
    beta: V3,
    gamma: V3,
    degenerate: bool,
    prec: u64,
    di: &Integer,
    scale: &Rational,
) -> Option<Equilibrium> {
    let quaternion = quaternion(&alpha, &beta, &gamma, prec)?;
    // the equation, each end divided by the scale and rounded outward
    let lhs = cross(&beta, &[0, 1, 2].map(|i| beta[i].scale(&ji[i]).add(&kv[i])));
    let rhs = cross(&gamma, &jvec(ji, &gamma));
    let three = Integer::from(3u32);
    let dd = Dy::int(di.clone());
    let eq: V3 = [0, 1, 2].map(|i| {
        let c = lhs[i].sub(&rhs[i].scale(&three));
        DyI {
            lo: c.lo.div_round(&dd, prec, RoundingMode::Floor),
            hi: c.hi.div_round(&dd, prec, RoundingMode::Ceiling),
        }
    });
    let residual = residual_at_midpoint(ji, kv, &alpha, &gamma, scale);
    let (alpha, beta, gamma) = (
        to_rational3(&alpha),
        to_rational3(&beta),
        to_rational3(&gamma),
    );
    // the `f64` enclosures of beta and gamma once, for both filters
    let (bf, gf) = (
        super::lyapunov::enclose3(&beta),
        super::lyapunov::enclose3(&gamma),
    );
    let lyapunov = super::lyapunov::test_enclosed(j, k, &beta, &gamma, &bf, &gf);
    let stability = super::reconstruct::verdict_enclosed(j, k, &beta, &gamma, &bf, &gf);
    let dcm = [0, 1, 2].map(|i| [alpha[i].clone(), beta[i].clone(), gamma[i].clone()]);
    Some(Equilibrium {
        lyapunov,
        stability,
        branch: EquilibriumBranch::Generic,
        degenerate,
        alpha,
        beta,
        gamma,
        dcm,
        quaternion: [0, 1, 2, 3].map(|i| quaternion[i].to_rational()),
        residual,
        equation_enclosure: to_rational3(&eq),
    })
}

fn abs(d: Dy) -> Dy {
    if d.sign() == Ordering::Less {
        d.neg()
    } else {
        d
    }
}

/// `reconstruct::residual_at_midpoint`, exactly (the same rational).
fn residual_at_midpoint(
    ji: &[Integer; 3],
    kv: &V3,
    alpha: &V3,
    gamma: &V3,
    scale: &Rational,
) -> Rational {
    let pt = |d: Dy| DyI::point(d);
    let a: V3 = [0, 1, 2].map(|i| pt(alpha[i].midpoint()));
    let g: V3 = [0, 1, 2].map(|i| pt(gamma[i].midpoint()));
    let b = cross(&g, &a);
    let jb: V3 = [0, 1, 2].map(|i| b[i].scale(&ji[i]).add(&kv[i]));
    let l = cross(&b, &jb);
    let r = cross(&g, &jvec(ji, &g));
    let one = Dy::int(Integer::from(1u32));
    let best = abs(dot(&a, &a).lo.sub(&one))
        .max(abs(dot(&g, &g).lo.sub(&one)))
        .max(abs(dot(&a, &g).lo));
    let three = Integer::from(3u32);
    let mut eq = Dy::zero();
    for i in 0..3 {
        eq = eq.max(abs(l[i].sub(&r[i].scale(&three)).lo));
    }
    // max(|x|)/scale = max(|x|/scale) for scale > 0
    let b = best.to_rational();
    let e = eq.to_rational() / scale;
    if e > b {
        e
    } else {
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gyrostat::frame::round_out;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn random_dyadic(rng: &mut ChaCha8Rng) -> Rational {
        let m: i64 = rng.random_range(-(1i64 << 40)..(1i64 << 40));
        let e: i64 = rng.random_range(-90..10);
        Rational::from(m) << e
    }

    fn random_interval(rng: &mut ChaCha8Rng) -> RationalInterval {
        let a = random_dyadic(rng);
        if rng.random_range(0..4) == 0 {
            return RationalInterval::point(a);
        }
        RationalInterval::new(a, random_dyadic(rng))
    }

    /// Every operation gives the rational-interval operation's value exactly.
    #[test]
    fn operations_equal_the_rational_ones() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for _ in 0..2000 {
            let (a, b) = (random_interval(&mut rng), random_interval(&mut rng));
            let (da, db) = (
                DyI::from_rational(&a).unwrap(),
                DyI::from_rational(&b).unwrap(),
            );
            let prec = rng.random_range(20..140);
            assert_eq!(da.to_rational(), a);
            assert_eq!(da.add(&db).to_rational(), a.add(&b));
            assert_eq!(da.sub(&db).to_rational(), a.sub(&b));
            assert_eq!(da.mul(&db).to_rational(), a.mul(&b));
            assert_eq!(da.neg().to_rational(), a.neg());
            assert_eq!(da.round_out(prec).to_rational(), round_out(&a, prec));
            assert_eq!(da.midpoint().to_rational(), a.midpoint());
            assert_eq!(
                da.div_round(&db, prec).map(|x| x.to_rational()),
                a.div(&b).map(|x| round_out(&x, prec))
            );
            assert_eq!(da.sqrt(prec).map(|x| x.to_rational()), a.sqrt(prec));
            let c = Integer::from(rng.random_range(-50i64..50));
            assert_eq!(da.scale(&c).to_rational(), a.scale(&Rational::from(c)));
        }
    }

    /// A non-dyadic input is declined (the caller then runs the rational path).
    #[test]
    fn non_dyadic_input_falls_back() {
        let third = Rational::from_signeds(1i64, 3i64);
        assert!(Dy::from_rational(&third).is_none());
        let x = RationalInterval::new(third, Rational::from_signeds(1i64, 2i64));
        let one = Rational::from(1u32);
        let p = ZPoly::new(vec![Integer::from(1), Integer::from(2)]);
        let t = [0, 1, 2].map(|i| [0, 1, 2].map(|c| Integer::from(u32::from(i == c))));
        let j = [one.clone(), Rational::from(2u32), Rational::from(3u32)];
        let out = generic(&j, &j, &t, &p, &p, &x, false, 64, &one);
        assert!(out.is_none());
    }
}

//! Sturm sequences over `Z` by primitive pseudo-remainders, and root counting on intervals.

use super::dyadic::{int_sign, sign_dyadic, variations};
use super::interval::{Bound, Interval};
use super::RootError;
use crate::error::AlgebraError;
use crate::exact::traits::Abs;
use crate::exact::{Integer, Rational};
use crate::poly::ZPoly;

/// The pseudo-remainder `lc(b)^(deg a - deg b + 1) a  mod  b` (remainder only, no quotient).
/// `b` must be nonzero and `deg a >= deg b`.
pub(crate) fn prem(a: &[Integer], b: &[Integer]) -> Vec<Integer> {
    let n = b.len() - 1;
    let m = a.len() - 1;
    let lc = &b[n];
    let mut r = a.to_vec();
    for k in (n..=m).rev() {
        let t = std::mem::replace(&mut r[k], Integer::from(0));
        for ri in r[..k].iter_mut() {
            if *ri != 0 {
                *ri *= lc;
            }
        }
        if t != 0 {
            for j in 0..n {
                if b[j] != 0 {
                    r[k - n + j] -= &t * &b[j];
                }
            }
        }
    }
    r.truncate(n);
    while r.last().is_some_and(|c| *c == 0) {
        r.pop();
    }
    r
}

/// `p / |content(p)|`: the primitive polynomial with the *same sign* as `p` everywhere.
pub(crate) fn primitive_same_sign(p: ZPoly) -> ZPoly {
    if p.is_zero() {
        return p;
    }
    let c = p.content().abs();
    if c == 1 {
        p
    } else {
        p.div_exact_scalar(&c)
            .expect("the content (nonzero) divides every coefficient")
    }
}

/// A positive multiple of `-rem(a, b)`, made primitive: the next element of a Sturm sequence.
///
/// `prem(a, b) = lc(b)^(d+1) rem(a, b)` with `d = deg a - deg b`; the multiplier is negative
/// exactly when `lc(b) < 0` and `d + 1` is odd, and then `+prem` is the positive multiple of
/// `-rem`. Dividing by the (positive) absolute content keeps every sign.
pub(crate) fn sturm_step(a: &ZPoly, b: &ZPoly) -> ZPoly {
    let d = a.degree().unwrap_or(0) - b.degree().unwrap_or(0);
    let r = ZPoly::new(prem(a.coeffs(), b.coeffs()));
    let lc_negative = b.leading_coeff_ref().is_some_and(|c| *c < 0);
    let r = if lc_negative && d.is_multiple_of(2) {
        r
    } else {
        r.neg()
    };
    primitive_same_sign(r)
}

/// A (generalised) Sturm sequence `S_0, S_1, ..., S_m` of integer polynomials.
///
/// For [`SturmSequence::new`]: `S_0 = P/G`, `S_1 = P'/G` with `G = gcd(P, P')`, and
/// `S_{i+1} = -c_i rem(S_{i-1}, S_i)` with constants `c_i > 0` chosen so that every `S_i` is a
/// primitive integer polynomial (primitive pseudo-remainders; `-prem` or `+prem` according to the
/// sign of the multiplier `lc(S_i)^(d_i+1)`, see `sturm_step`). The last element is a nonzero
/// constant. Dividing by `G` makes `S_0` the square-free part of `P` and keeps the Sturm property
/// at every real point, including multiple roots of `P` (see `docs/roots.md`).
///
/// **Theorem (Sturm).** For `a < b` real (or infinite), `V(a) - V(b)` is the number of distinct
/// real roots of `P` in the half-open interval `(a, b]`, where `V(x)` is the number of sign
/// variations of `S_0(x), ..., S_m(x)` (zeros skipped); at `+-inf` the signs of the leading terms.
///
/// ```
/// use resultant_toolkit::exact::ratio;
/// use resultant_toolkit::poly::ZPoly;
/// use resultant_toolkit::roots::SturmSequence;
/// let p = ZPoly::from_i64s(&[-2, 0, 1]); // x^2 - 2
/// let s = SturmSequence::new(&p).unwrap();
/// assert_eq!(s.variations_at_infinity(false) - s.variations_at_infinity(true), 2);
/// assert_eq!(s.variations_at(&ratio(0, 1)) - s.variations_at(&ratio(2, 1)), 1);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SturmSequence {
    seq: Vec<ZPoly>,
}

impl SturmSequence {
    /// The Sturm sequence of `P` (reduced by `gcd(P, P')`, so `S_0` is the square-free part of
    /// `P` up to a positive constant). Errors on the zero polynomial.
    pub fn new(p: &ZPoly) -> Result<Self, RootError> {
        if p.is_zero() {
            return Err(AlgebraError::ZeroPolynomial {
                context: "Sturm sequence",
            }
            .into());
        }
        Self::from_pair(p, &p.derivative())
    }

    /// The generalised Sturm sequence of the pair `(P, Q)`: `S_0 = P/G`, `S_1 = Q/G` with
    /// `G = gcd(P, Q)`, then `S_{i+1} = -c_i rem(S_{i-1}, S_i)`, `c_i > 0`. If `deg Q >= deg P` the
    /// first step is taken on `prem(Q, P)` times the sign making it a positive multiple of
    /// `rem(Q, P)` (this does not change the Cauchy index of `Q/P`).
    ///
    /// `V(a) - V(b)` is then the Cauchy index of `Q/P` on `(a, b)` whenever `a`, `b` are not
    /// roots of `P` (the generalised Sturm theorem); with `Q = P'` this is the root count.
    pub fn from_pair(p: &ZPoly, q: &ZPoly) -> Result<Self, RootError> {
        if p.is_zero() {
            return Err(AlgebraError::ZeroPolynomial {
                context: "Sturm sequence",
            }
            .into());
        }
        let s0 = primitive_same_sign(p.clone());
        let mut q = q.clone();
        if q.degree() >= s0.degree() && !q.is_zero() {
            let d = q.degree().unwrap() - s0.degree().unwrap();
            let r = ZPoly::new(prem(q.coeffs(), s0.coeffs()));
            let lc_neg = *s0.leading_coeff_ref().unwrap() < 0;
            q = if lc_neg && d.is_multiple_of(2) {
                r.neg()
            } else {
                r
            };
        }
        let mut seq = vec![s0];
        if !q.is_zero() {
            seq.push(primitive_same_sign(q));
            loop {
                let n = seq.len();
                if seq[n - 1].degree() == Some(0) {
                    break;
                }
                let next = sturm_step(&seq[n - 2], &seq[n - 1]);
                if next.is_zero() {
                    break;
                }
                seq.push(next);
            }
        }
        let last = seq.last().unwrap().clone();
        if last.degree().unwrap_or(0) > 0 {
            for s in seq.iter_mut() {
                *s = s
                    .div_exact(&last)
                    .expect("the last remainder divides the sequence");
            }
        }
        Ok(SturmSequence { seq })
    }

    /// The polynomials `S_0, ..., S_m`.
    pub fn polys(&self) -> &[ZPoly] {
        &self.seq
    }

    /// `S_0`: for [`SturmSequence::new`] the square-free part of `P` (up to a positive factor).
    pub fn first(&self) -> &ZPoly {
        &self.seq[0]
    }

    /// `V(x)`: sign variations of the sequence at the rational `x` (exact).
    pub fn variations_at(&self, x: &Rational) -> usize {
        let (n, d) = crate::poly::split(x);
        variations(
            self.seq
                .iter()
                .map(|s| int_sign(&s.eval_homogeneous(&n, &d))),
        )
    }

    /// `V(c / 2^k)` at a dyadic point.
    pub(crate) fn variations_at_dyadic(&self, c: &Integer, k: i64) -> usize {
        variations(self.seq.iter().map(|s| sign_dyadic(s.coeffs(), c, k)))
    }

    /// `V(+inf)` (`positive = true`) or `V(-inf)`: variations of the leading-term signs.
    pub fn variations_at_infinity(&self, positive: bool) -> usize {
        variations(self.seq.iter().map(|s| s.sign_at_infinity(positive)))
    }

    /// The number of distinct real roots of `P` in `interval` (semantics of [`Interval`]).
    pub fn count_in(&self, interval: &Interval) -> usize {
        if interval.is_empty() {
            return 0;
        }
        let s0 = &self.seq[0];
        if let (Bound::Closed(a), Bound::Closed(b)) = (interval.lower(), interval.upper()) {
            if a == b {
                return usize::from(s0.sign_at(a) == 0);
            }
        }
        let v_lo = match interval.lower() {
            Bound::Unbounded => self.variations_at_infinity(false),
            Bound::Open(a) | Bound::Closed(a) => self.variations_at(a),
        };
        let v_hi = match interval.upper() {
            Bound::Unbounded => self.variations_at_infinity(true),
            Bound::Open(b) | Bound::Closed(b) => self.variations_at(b),
        };
        // V(a) - V(b) counts (a, b]; correct the ends.
        let mut count = v_lo as i64 - v_hi as i64;
        if let Bound::Closed(a) = interval.lower() {
            count += i64::from(s0.sign_at(a) == 0);
        }
        if let Bound::Open(b) = interval.upper() {
            count -= i64::from(s0.sign_at(b) == 0);
        }
        debug_assert!(count >= 0);
        count.max(0) as usize
    }
}

/// The number of distinct real roots of `p` in `interval` (Sturm's theorem; exact).
///
/// Multiple roots count once. Errors on the zero polynomial; constants have no roots.
///
/// ```
/// use resultant_toolkit::exact::ratio;
/// use resultant_toolkit::poly::ZPoly;
/// use resultant_toolkit::roots::{count_real_roots, Interval};
/// // (x - 1)^2 (x - 2): roots 1 (double) and 2
/// let p = ZPoly::from_i64s(&[-1, 1]).pow(2).mul(&ZPoly::from_i64s(&[-2, 1]));
/// let one = ratio(1, 1);
/// let two = ratio(2, 1);
/// assert_eq!(count_real_roots(&p, &Interval::real_line()).unwrap(), 2);
/// assert_eq!(count_real_roots(&p, &Interval::closed(one.clone(), two.clone()).unwrap()).unwrap(), 2);
/// assert_eq!(count_real_roots(&p, &Interval::open(one.clone(), two.clone()).unwrap()).unwrap(), 0);
/// assert_eq!(count_real_roots(&p, &Interval::open_closed(one, two).unwrap()).unwrap(), 1);
/// ```
pub fn count_real_roots(p: &ZPoly, interval: &Interval) -> Result<usize, RootError> {
    if p.is_zero() {
        return Err(AlgebraError::ZeroPolynomial {
            context: "root counting",
        }
        .into());
    }
    if p.degree() == Some(0) {
        return Ok(0);
    }
    Ok(SturmSequence::new(p)?.count_in(interval))
}

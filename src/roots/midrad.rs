//! Midpoint-radius `f64` enclosures of big integers and of polynomial coefficient vectors: the
//! filter in front of the exact sign computations of Descartes/VCA.
//!
//! A pair `(m, r)` with `r >= 0` stands for the real interval `[m - r, m + r]`. Every operation
//! returns a pair whose interval contains the exact result of the operation on any points of the
//! operand intervals:
//!
//! - **sum** `(m1 + m2, (r1 + r2 + 2^-52 |m|) (1 + 2^-50) + 2^-1072)` with `m = fl(m1 + m2)`:
//!   round-to-nearest gives `|fl(x + y) - (x + y)| <= 2^-53 |x + y| <= 2^-52 |fl(x + y)|`
//!   (gradual underflow makes sums in the subnormal range exact), the factor `1 + 2^-50` covers
//!   the three roundings of the radius expression, and the constant absorbs subnormal roundings;
//! - **scaling by `2^j`**: exact for both parts while no overflow or underflow occurs; an
//!   underflow adds the same constant, an overflow gives an infinite radius;
//! - a sign is *decided* only if the interval excludes zero (`m > r` or `-m > r`, comparisons
//!   that are exact), or if `m = r = 0` (the exact value is zero).
//!
//! Non-finite midpoints or radii never decide anything. So a decided sign is the exact sign.

use crate::exact::traits::RoundingMode;
use crate::exact::traits::SignificantBits;
use crate::exact::traits::{ExactFrom, RoundingFrom};
use crate::exact::Integer;

/// Radius slack for subnormal roundings (`2^-1072`).
const TINY: f64 = f64::from_bits(4);
const EPS: f64 = f64::EPSILON; // 2^-52
const GROW: f64 = 1.0 + 4.0 * f64::EPSILON; // > 1 + 2^-50

/// An enclosure `[m - r, m + r]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct MidRad {
    pub(crate) m: f64,
    pub(crate) r: f64,
}

/// `x 2^e`, exact unless it over- or underflows (then rounded, as the multiplication rounds).
#[inline]
pub(crate) fn ldexp(mut x: f64, mut e: i64) -> f64 {
    // steps of at most 2^±1000 keep every factor a normal power of two
    while e > 1000 {
        x *= f64::from_bits((1000 + 1023) << 52);
        e -= 1000;
    }
    while e < -1000 {
        x *= f64::from_bits((1023 - 1000) << 52);
        e += 1000;
    }
    x * f64::from_bits(((e + 1023) as u64) << 52)
}

impl MidRad {
    /// The exact zero.
    pub(crate) const ZERO: MidRad = MidRad { m: 0.0, r: 0.0 };

    /// An enclosure of `c 2^-s`.
    pub(crate) fn from_integer(c: &Integer, s: i64) -> MidRad {
        if *c == 0 {
            return MidRad::ZERO;
        }
        let b = c.unsigned_abs_ref().significant_bits() as i64;
        // |c| = t 2^sh + rest with 0 <= rest < 2^sh, |t| < 2^60
        let (t, sh) = if b > 60 {
            let sh = b - 60;
            let t = i64::exact_from(&(c.unsigned_abs_ref() >> (sh as u64)));
            (if *c < 0 { -t } else { t }, sh)
        } else {
            (i64::exact_from(c), 0)
        };
        // fl(t) has relative error <= 2^-53, the truncation < 2^-59 of |c|
        let (mant, _) = f64::rounding_from(t, RoundingMode::Nearest);
        let m = ldexp(mant, sh - s);
        if b <= 53 && m.abs() >= f64::MIN_POSITIVE {
            // t = c exactly, fl(t) = t, and the scaling by a power of two stayed normal
            return MidRad { m, r: 0.0 };
        }
        let r = ldexp(mant.abs(), sh - s) * (2.0 * EPS) + TINY;
        MidRad { m, r }
    }

    /// The enclosure of the sum.
    #[inline]
    pub(crate) fn add(self, o: MidRad) -> MidRad {
        let m = self.m + o.m;
        MidRad {
            m,
            r: (self.r + o.r + m.abs() * EPS) * GROW + TINY,
        }
    }

    /// The enclosure of `self 2^j` (`j >= 0`).
    #[inline]
    pub(crate) fn shl(self, j: i64) -> MidRad {
        MidRad {
            m: ldexp(self.m, j),
            r: ldexp(self.r, j),
        }
    }

    /// The enclosure of `self 2^-j` (`j >= 0`), with the underflow slack.
    #[inline]
    pub(crate) fn shr(self, j: i64) -> MidRad {
        MidRad {
            m: ldexp(self.m, -j),
            r: ldexp(self.r, -j) + TINY,
        }
    }

    /// The exact sign if decided (see the module documentation).
    #[inline]
    pub(crate) fn sign(self) -> Option<i32> {
        if !(self.m.is_finite() && self.r.is_finite()) {
            None
        } else if self.m > self.r {
            Some(1)
        } else if -self.m > self.r {
            Some(-1)
        } else if self.m == 0.0 && self.r == 0.0 {
            Some(0)
        } else {
            None
        }
    }
}

/// Enclosures of the coefficients `a_i 2^-s`, with `s` chosen so that the largest is about
/// `2^500` (room for the growth of Taylor shifts and bisection scalings before a rescale).
pub(crate) fn poly_from_integers(a: &[Integer]) -> Vec<MidRad> {
    let maxb = a
        .iter()
        .map(|c| c.unsigned_abs_ref().significant_bits() as i64)
        .max()
        .unwrap_or(0);
    let s = maxb - 500;
    a.iter().map(|c| MidRad::from_integer(c, s)).collect()
}

/// Rescales by a power of two (exact up to the underflow slack) when the largest midpoint
/// leaves `[2^-200, 2^700]`, so that later operations do not overflow. Positive scalings never
/// change a sign.
pub(crate) fn renormalize(q: &mut [MidRad]) {
    let mx = q.iter().fold(0.0f64, |acc, c| acc.max(c.m.abs() + c.r));
    if !mx.is_finite() || mx == 0.0 {
        return;
    }
    let e = ((mx.to_bits() >> 52) & 0x7ff) as i64 - 1023;
    if e > 700 {
        for c in q.iter_mut() {
            *c = c.shr(e - 500);
        }
    } else if e < -200 {
        for c in q.iter_mut() {
            *c = c.shl(500 - e);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Rational;

    fn contains(x: MidRad, v: &Rational, s: i64) -> bool {
        // x encloses v 2^-s (an enclosure with a non-finite part decides nothing)
        if !(x.m.is_finite() && x.r.is_finite()) {
            return x.sign().is_none();
        }
        let scaled = if s >= 0 {
            v.clone() >> (s as u64)
        } else {
            v.clone() << ((-s) as u64)
        };
        let lo = Rational::exact_from(x.m) - Rational::exact_from(x.r);
        let hi = Rational::exact_from(x.m) + Rational::exact_from(x.r);
        lo <= scaled && scaled <= hi
    }

    #[test]
    fn conversions_and_sums_enclose() {
        let big = (Integer::from(3) << 2000u64) - Integer::from(12345);
        let vals = [
            Integer::from(0),
            Integer::from(1),
            Integer::from(-7),
            Integer::from(i64::MAX),
            -(Integer::from(1) << 70u64) - Integer::from(1),
            big.clone(),
            -big,
        ];
        for s in [-100i64, 0, 60, 1500] {
            for v in &vals {
                let x = MidRad::from_integer(v, s);
                assert!(contains(x, &Rational::from(v.clone()), s), "{v} at {s}");
                if let Some(sg) = x.sign() {
                    assert_eq!(sg, crate::roots::dyadic::int_sign(v));
                }
                for w in &vals {
                    let y = MidRad::from_integer(w, s);
                    let sum = Rational::from(v.clone()) + Rational::from(w.clone());
                    let z = x.add(y);
                    assert!(contains(z, &sum, s), "{v} + {w} at {s}");
                    assert!(contains(z.shl(3), &(sum.clone() << 3u64), s));
                    assert!(contains(z.shr(3), &(sum >> 3u64), s));
                }
            }
        }
        // cancellation: (2^80 + 1) - 2^80 = 1 is not decided wrongly
        let a = MidRad::from_integer(&((Integer::from(1) << 80u64) + Integer::from(1)), 0);
        let b = MidRad::from_integer(&-(Integer::from(1) << 80u64), 0);
        assert!(a.add(b).sign().is_none());
    }
}

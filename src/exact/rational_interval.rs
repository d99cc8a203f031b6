//! Closed intervals with exact rational ends: rigorous enclosures for rational functions
//! evaluated on an isolating interval of an algebraic number.

use malachite::Rational;
use serde::{Deserialize, Serialize};
use std::fmt;

/// The closed interval `[lo, hi]`, `lo <= hi`, with rational ends.
///
/// Every operation returns an interval containing all results of the operation on points of
/// the operands (inclusion isotonicity); ends are exact, so no rounding error enters.
///
/// Serde: `{"lo": "p/q", "hi": "p/q"}` (exact strings); reading checks `lo <= hi`. `Display`
/// prints `[lo, hi]` exactly.
///
/// ```
/// use resultant_toolkit::exact::{ratio, RationalInterval};
/// let i = RationalInterval::new(ratio(1, 3), ratio(1, 2));
/// assert_eq!(i.to_string(), "[1/3, 1/2]");
/// let text = serde_json::to_string(&i).unwrap();
/// assert_eq!(text, r#"{"lo":"1/3","hi":"1/2"}"#);
/// assert_eq!(serde_json::from_str::<RationalInterval>(&text).unwrap(), i);
/// assert!(serde_json::from_str::<RationalInterval>(r#"{"lo":"1","hi":"0"}"#).is_err());
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "RawInterval")]
pub struct RationalInterval {
    /// Lower end.
    #[serde(with = "super::serde_rational")]
    pub lo: Rational,
    /// Upper end.
    #[serde(with = "super::serde_rational")]
    pub hi: Rational,
}

/// The unchecked serde form of a [`RationalInterval`].
#[derive(Deserialize)]
struct RawInterval {
    #[serde(with = "super::serde_rational")]
    lo: Rational,
    #[serde(with = "super::serde_rational")]
    hi: Rational,
}

impl TryFrom<RawInterval> for RationalInterval {
    type Error = String;
    fn try_from(r: RawInterval) -> Result<Self, String> {
        if r.lo <= r.hi {
            Ok(RationalInterval { lo: r.lo, hi: r.hi })
        } else {
            Err(format!("interval with lo = {} > hi = {}", r.lo, r.hi))
        }
    }
}

impl fmt::Display for RationalInterval {
    /// `[lo, hi]`, both ends exact.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{}, {}]", self.lo, self.hi)
    }
}

impl RationalInterval {
    /// `[lo, hi]`; the ends are swapped if given in the wrong order.
    pub fn new(lo: Rational, hi: Rational) -> Self {
        if lo <= hi {
            RationalInterval { lo, hi }
        } else {
            RationalInterval { lo: hi, hi: lo }
        }
    }
    /// The degenerate interval `[q, q]`.
    pub fn point(q: Rational) -> Self {
        RationalInterval {
            lo: q.clone(),
            hi: q,
        }
    }
    /// `hi - lo`.
    pub fn width(&self) -> Rational {
        &self.hi - &self.lo
    }
    /// `(lo + hi)/2`.
    pub fn midpoint(&self) -> Rational {
        (&self.lo + &self.hi) / Rational::from(2u32)
    }
    /// `true` iff `0` is in the interval.
    pub fn contains_zero(&self) -> bool {
        self.lo <= 0u32 && self.hi >= 0u32
    }
    /// `true` iff `q` is in the interval.
    pub fn contains(&self, q: &Rational) -> bool {
        self.lo <= *q && *q <= self.hi
    }
    /// The sign of every element, if all have the same strict sign (`Some(-1)`/`Some(1)`),
    /// `Some(0)` for `[0, 0]`, `None` if the interval straddles or touches zero otherwise.
    pub fn sign(&self) -> Option<i32> {
        if self.lo > 0u32 {
            Some(1)
        } else if self.hi < 0u32 {
            Some(-1)
        } else if self.lo == 0u32 && self.hi == 0u32 {
            Some(0)
        } else {
            None
        }
    }
    /// Sum.
    pub fn add(&self, o: &Self) -> Self {
        RationalInterval {
            lo: &self.lo + &o.lo,
            hi: &self.hi + &o.hi,
        }
    }
    /// Difference.
    pub fn sub(&self, o: &Self) -> Self {
        RationalInterval {
            lo: &self.lo - &o.hi,
            hi: &self.hi - &o.lo,
        }
    }
    /// Negation.
    pub fn neg(&self) -> Self {
        RationalInterval {
            lo: -self.hi.clone(),
            hi: -self.lo.clone(),
        }
    }
    /// Product (min and max of the four end products).
    pub fn mul(&self, o: &Self) -> Self {
        if self.lo == self.hi && o.lo == o.hi {
            return Self::point(&self.lo * &o.lo);
        }
        let c = [
            &self.lo * &o.lo,
            &self.lo * &o.hi,
            &self.hi * &o.lo,
            &self.hi * &o.hi,
        ];
        let lo = c.iter().min().expect("4").clone();
        let hi = c.iter().max().expect("4").clone();
        RationalInterval { lo, hi }
    }
    /// Product with an exact scalar.
    pub fn scale(&self, c: &Rational) -> Self {
        Self::new(&self.lo * c, &self.hi * c)
    }
    /// Quotient; `None` if the divisor contains zero.
    pub fn div(&self, o: &Self) -> Option<Self> {
        if o.contains_zero() {
            return None;
        }
        let inv = RationalInterval::new(Rational::from(1u32) / &o.hi, Rational::from(1u32) / &o.lo);
        Some(self.mul(&inv))
    }
    /// Square (tight: `[0, ..]` when the interval contains zero).
    pub fn square(&self) -> Self {
        let a = &self.lo * &self.lo;
        let b = &self.hi * &self.hi;
        if self.contains_zero() {
            RationalInterval {
                lo: Rational::from(0u32),
                hi: a.max(b),
            }
        } else {
            Self::new(a.clone().min(b.clone()), a.max(b))
        }
    }
    /// The convex hull of two intervals.
    pub fn hull(&self, o: &Self) -> Self {
        RationalInterval {
            lo: (&self.lo).min(&o.lo).clone(),
            hi: (&self.hi).max(&o.hi).clone(),
        }
    }
}

impl RationalInterval {
    /// An enclosure of `sqrt` of every element (`lo` clamped at 0), with ends on the dyadic
    /// grid `2^-bits`: `[floor(sqrt(lo 4^bits))/2^bits, (floor(sqrt(hi 4^bits)) + 1)/2^bits]`.
    /// `None` if the whole interval is negative.
    pub fn sqrt(&self, bits: u64) -> Option<Self> {
        use malachite::base::num::arithmetic::traits::Floor;
        use malachite::base::num::arithmetic::traits::FloorSqrt;
        if self.hi < 0u32 {
            return None;
        }
        let scale = Rational::from(malachite::Natural::from(1u32) << (2 * bits));
        let root = |q: &Rational| -> malachite::Natural {
            let f = (q * &scale).floor();
            malachite::Natural::try_from(f)
                .map(|n| n.floor_sqrt())
                .unwrap_or_default()
        };
        let den = Rational::from(malachite::Natural::from(1u32) << bits);
        let lo = if self.lo <= 0u32 {
            Rational::from(0u32)
        } else {
            Rational::from(root(&self.lo)) / &den
        };
        let hi = (Rational::from(root(&self.hi)) + Rational::from(1u32)) / &den;
        Some(RationalInterval { lo, hi })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::ratio;

    #[test]
    fn arithmetic_contains_point_results() {
        let x = RationalInterval::new(ratio(-1, 2), ratio(3, 4));
        let y = RationalInterval::new(ratio(2, 1), ratio(5, 2));
        for (px, py) in [
            (ratio(-1, 2), ratio(2, 1)),
            (ratio(1, 3), ratio(9, 4)),
            (ratio(3, 4), ratio(5, 2)),
        ] {
            assert!(x.mul(&y).contains(&(&px * &py)));
            assert!(x.sub(&y).contains(&(&px - &py)));
            assert!(x.div(&y).unwrap().contains(&(&px / &py)));
            assert!(x.square().contains(&(&px * &px)));
        }
        assert!(y.div(&x).is_none());
        assert_eq!(x.square().lo, ratio(0, 1));
        assert_eq!(x.sign(), None);
        assert_eq!(y.sign(), Some(1));
    }
}

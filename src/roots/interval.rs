//! Real intervals with open, closed or infinite ends, the domains of root counts.

use super::RootError;
use crate::error::AlgebraError;
use crate::exact::Rational;

/// One end of an [`Interval`].
///
/// `Unbounded` is `-infinity` when used as the lower end and `+infinity` as the upper end (the
/// infinite end is never a member: intervals are subsets of the reals).
///
/// Serde: `"unbounded"`, `{"open": "p/q"}` or `{"closed": "p/q"}` (exact strings).
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Bound {
    /// No bound: `-infinity` below, `+infinity` above.
    Unbounded,
    /// The end point is excluded.
    Open(#[serde(with = "crate::exact::serde_rational")] Rational),
    /// The end point is included.
    Closed(#[serde(with = "crate::exact::serde_rational")] Rational),
}

impl Bound {
    /// The finite end point, if any.
    pub fn value(&self) -> Option<&Rational> {
        match self {
            Bound::Unbounded => None,
            Bound::Open(a) | Bound::Closed(a) => Some(a),
        }
    }
}

/// A real interval `{x : lower < x (or <=), x < upper (or <=)}` with rational or infinite ends.
///
/// Semantics, used by every count in this module: a `Closed(a)` lower end counts a root at `a`,
/// an `Open(a)` lower end does not; likewise at the upper end; `Unbounded` ends are `-inf`/`+inf`.
/// Invariant: `lower <= upper` when both are finite (an interval like `(a, a)` or `[a, a)` is
/// allowed and empty; `[a, a]` is the single point `a`).
///
/// ```
/// use resultant_toolkit::exact::ratio;
/// use resultant_toolkit::roots::{Bound, Interval};
/// let i = Interval::new(Bound::Open(ratio(0, 1)), Bound::Closed(ratio(1, 1))).unwrap();
/// assert!(i.contains(&ratio(1, 1)) && !i.contains(&ratio(0, 1)));
/// assert!(Interval::closed(ratio(2, 1), ratio(1, 1)).is_err());
/// ```
///
/// Serde: `{"lower": Bound, "upper": Bound}`; reading checks `lower <= upper`. `Display`: the
/// usual notation, `(0, 1]`, `[-1/2, inf)`, `(-inf, inf)`.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "IntervalRepr")]
pub struct Interval {
    lower: Bound,
    upper: Bound,
}

/// The unchecked serde form of an [`Interval`].
#[derive(serde::Deserialize)]
struct IntervalRepr {
    lower: Bound,
    upper: Bound,
}

impl TryFrom<IntervalRepr> for Interval {
    type Error = RootError;
    fn try_from(r: IntervalRepr) -> Result<Self, RootError> {
        Interval::new(r.lower, r.upper)
    }
}

impl std::fmt::Display for Interval {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.lower {
            Bound::Unbounded => f.write_str("(-inf")?,
            Bound::Open(a) => write!(f, "({a}")?,
            Bound::Closed(a) => write!(f, "[{a}")?,
        }
        match &self.upper {
            Bound::Unbounded => f.write_str(", inf)"),
            Bound::Open(b) => write!(f, ", {b})"),
            Bound::Closed(b) => write!(f, ", {b}]"),
        }
    }
}

impl Interval {
    /// The interval with the given ends; [`AlgebraError::EmptyInterval`] if both are finite and
    /// `lower > upper`.
    pub fn new(lower: Bound, upper: Bound) -> Result<Self, RootError> {
        if let (Some(a), Some(b)) = (lower.value(), upper.value()) {
            if a > b {
                return Err(AlgebraError::EmptyInterval {
                    lo: a.to_string(),
                    hi: b.to_string(),
                }
                .into());
            }
        }
        Ok(Interval { lower, upper })
    }

    /// The whole real line `(-inf, +inf)`.
    pub fn real_line() -> Self {
        Interval {
            lower: Bound::Unbounded,
            upper: Bound::Unbounded,
        }
    }

    /// `[a, b]`.
    pub fn closed(a: Rational, b: Rational) -> Result<Self, RootError> {
        Self::new(Bound::Closed(a), Bound::Closed(b))
    }

    /// `(a, b)`.
    pub fn open(a: Rational, b: Rational) -> Result<Self, RootError> {
        Self::new(Bound::Open(a), Bound::Open(b))
    }

    /// `(a, b]`.
    pub fn open_closed(a: Rational, b: Rational) -> Result<Self, RootError> {
        Self::new(Bound::Open(a), Bound::Closed(b))
    }

    /// `[a, b)`.
    pub fn closed_open(a: Rational, b: Rational) -> Result<Self, RootError> {
        Self::new(Bound::Closed(a), Bound::Open(b))
    }

    /// The lower end.
    pub fn lower(&self) -> &Bound {
        &self.lower
    }

    /// The upper end.
    pub fn upper(&self) -> &Bound {
        &self.upper
    }

    /// Membership of a rational.
    pub fn contains(&self, x: &Rational) -> bool {
        let lo_ok = match &self.lower {
            Bound::Unbounded => true,
            Bound::Open(a) => x > a,
            Bound::Closed(a) => x >= a,
        };
        let hi_ok = match &self.upper {
            Bound::Unbounded => true,
            Bound::Open(b) => x < b,
            Bound::Closed(b) => x <= b,
        };
        lo_ok && hi_ok
    }

    /// `true` if the interval has no member (`(a, a)`, `[a, a)`, `(a, a]`).
    pub fn is_empty(&self) -> bool {
        match (&self.lower, &self.upper) {
            (Bound::Closed(a), Bound::Closed(b)) => a > b,
            (l, u) => match (l.value(), u.value()) {
                (Some(a), Some(b)) => a >= b,
                _ => false,
            },
        }
    }
}

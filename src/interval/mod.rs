//! `f64` interval arithmetic with outward rounding: the crate's fast, certified numeric filter.
//!
//! An [`Interval`] `[lo, hi]` stands for every real number `x` with `lo <= x <= hi`. Every
//! operation here returns an interval that **contains the exact real result** of the operation
//! applied to every pair of points of its arguments (the *inclusion property*). The enclosures
//! are cheap but not tight: each endpoint computed by a rounded `f64` operation is pushed one ulp
//! outward with [`f64::next_down`] / [`f64::next_up`]. Because IEEE 754 round-to-nearest makes an
//! error of at most half an ulp, the pushed endpoint is always on the safe side.
//!
//! Conventions (they bite in edge cases):
//! - Endpoints may be infinite; `[-inf, +inf]` is [`Interval::ENTIRE`]. An operation that would
//!   produce NaN (for example `inf - inf`) returns a safe infinite endpoint instead.
//! - `0 * inf` is taken as `0` at endpoints (the standard interval convention: the endpoint
//!   product is a limit of finite products that are all zero).
//! - Division by an interval that contains zero returns [`Interval::ENTIRE`].
//! - [`Interval::sign`] decides a sign only when the interval proves it; `None` means
//!   "undecided at this precision".
//!
//! [`Tracked`] is the cheaper companion for straight-line programs: a double with a running
//! (midpoint-radius) error bound, no directed rounding per operation; the float filter uses it
//! to build `R` and to back-substitute, and [`TrackedLanes`] runs the same arithmetic on many
//! values side by side. [`certify_roots`] and [`certify_roots_midrad`] prove all roots of a
//! real polynomial with interval or midpoint-radius coefficients
//! ([`certify_roots_midrad_with`] leaves the real roots in their inclusion discs, and
//! [`tighten_real_roots`] narrows them later; [`certify_roots_midrad_from`] starts the
//! iteration from the caller's approximations, such as the closed-form [`quartic_roots`]).
//!
//! Elementary functions ([`Interval::sin`], [`Interval::cos`], [`Interval::tan`],
//! [`Interval::atan`], [`Interval::pi`]) are **not** taken from the platform `libm` (whose
//! accuracy is not specified): they are evaluated by Taylor series in interval arithmetic with a
//! rigorous bound on the truncation remainder, after an argument reduction that is itself done in
//! interval arithmetic. See the functions for the guarantee and the widths achieved.
//!
//! ```
//! use resultant_toolkit::interval::Interval;
//! let third = Interval::point(1.0) / Interval::point(3.0);
//! assert!(third.lo() < third.hi());          // 1/3 is not a double: a proper enclosure
//! assert_eq!(third.sign(), Some(1));     // but its sign is certain
//! let s = Interval::pi().sin();          // sin(pi) = 0 is enclosed, sign undecided
//! assert!(s.contains(0.0) && s.sign().is_none());
//! ```

/// Calls `body(args)`, compiled for AVX2 when the processor has it (checked at run time),
/// else for the baseline target. Meant for loops over independent lanes (the float
/// filter's per-root work on [`TrackedLanes`], the proof of the inclusion discs): AVX2 runs
/// four `f64` lanes per instruction where the baseline's SSE2 runs two. Only the width of the vectors changes, never an operation (Rust does not
/// contract `a * b + c` into a fused multiply-add), so both give the same doubles bit for bit,
/// and the same guarantee. The body and what it calls must be `#[inline(always)]` to be
/// compiled into the AVX2 copy.
macro_rules! with_avx2 {
    ($body:ident($($arg:ident: $ty:ty),*) -> $ret:ty) => {{
        #[cfg(target_arch = "x86_64")]
        {
            #[target_feature(enable = "avx2")]
            unsafe fn avx2($($arg: $ty),*) -> $ret {
                $body($($arg),*)
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the processor supports AVX2 (checked just above)
                return unsafe { avx2($($arg),*) };
            }
        }
        $body($($arg),*)
    }};
}

pub(crate) use with_avx2;

mod dd;
mod elementary;
pub mod fixed;
mod inclusion;
mod poly;
mod quartic;
pub mod scalar;
mod tracked;

pub use dd::Dd;
pub(crate) use dd::{two_prod as dd_two_prod, two_sum as dd_two_sum};
pub(crate) use inclusion::inclusion_discs;
pub use inclusion::{
    approximate_roots, certify_roots, certify_roots_midrad, certify_roots_midrad_from,
    certify_roots_midrad_with, tighten_real_roots, IncludedRoot, InclusionFailure, RealRootWidth,
    RootInclusion,
};
pub use poly::IntervalPoly;
pub use quartic::quartic_roots;
pub(crate) use tracked::FloatRing;
pub use tracked::{Tracked, TrackedLanes};

use crate::exact::{f64_exact, rational_to_f64_bracket, Rational};
use std::fmt;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A closed interval `[lo, hi]` of reals with `f64` endpoints, `lo <= hi`.
///
/// The endpoints are private to the crate, so every interval a user holds came through a
/// checked constructor ([`Interval::new`], [`Interval::point`], serde) or an operation that keeps
/// `lo <= hi` with no NaN endpoint; read them with [`Interval::lo`] and [`Interval::hi`].
///
/// Serde: `{"lo": .., "hi": ..}` as JSON numbers (an infinite end does not survive JSON, which
/// has no infinity); reading checks `lo <= hi` and rejects NaN. `Display`: `[lo, hi]` in
/// exponent notation, each end the exact double.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "IntervalRepr", into = "IntervalRepr")]
pub struct Interval {
    /// Lower endpoint (may be `-inf`).
    pub(crate) lo: f64,
    /// Upper endpoint (may be `+inf`).
    pub(crate) hi: f64,
}

/// The serde form of an [`Interval`] (`{"lo", "hi"}`).
#[derive(serde::Serialize, serde::Deserialize)]
struct IntervalRepr {
    lo: f64,
    hi: f64,
}

impl From<Interval> for IntervalRepr {
    fn from(i: Interval) -> Self {
        IntervalRepr { lo: i.lo, hi: i.hi }
    }
}

impl TryFrom<IntervalRepr> for Interval {
    type Error = String;
    /// `[lo, hi]`, checked as [`Interval::new`].
    fn try_from(IntervalRepr { lo, hi }: IntervalRepr) -> Result<Self, String> {
        Interval::new(lo, hi).ok_or_else(|| format!("not an interval: [{lo}, {hi}]"))
    }
}

/// The smallest positive subnormal: the spacing of the doubles near zero.
const ETA: f64 = f64::from_bits(1);

/// The lower endpoint of a rounded result: one ulp below (NaN becomes `-inf`).
#[inline(always)]
pub(crate) fn down(x: f64) -> f64 {
    -up(-x)
}

/// The upper endpoint of a rounded result: one ulp above (NaN becomes `+inf`); the same as
/// `f64::next_up` on the other inputs, with fewer branches.
#[inline(always)]
pub(crate) fn up(x: f64) -> f64 {
    // -0 becomes +0; the next double up is one more in magnitude when positive, one less
    // when negative (+inf and NaN give NaN here, -inf gives -MAX)
    let b = (x + 0.0).to_bits();
    let r = f64::from_bits(if (b as i64) >= 0 {
        b.wrapping_add(1)
    } else {
        b.wrapping_sub(1)
    });
    if r.is_nan() {
        f64::INFINITY
    } else {
        r
    }
}

/// A double at least one ulp below `x`, for finite `x`, in three floating-point operations:
/// `x - (|x| 2^-52 + eta)`. The decrement is at least the spacing of the doubles at `x` (for
/// `2^e <= |x| < 2^(e+1)` the spacing is at most `2^(e-52)`; `eta` is the subnormal spacing),
/// so the correctly rounded difference is at or below the next double under `x` (Rump,
/// Zimmermann, Boldo and Melquiond, "Computing predecessor and successor in rounding to
/// nearest", BIT 2009, with the constant `2^-52`). Sometimes one ulp lower than [`down`].
/// Non-finite inputs give NaN or infinities: callers check finiteness.
#[inline(always)]
pub(crate) fn pred(x: f64) -> f64 {
    x - (x.abs() * f64::EPSILON + ETA)
}

/// A double at least one ulp above `x`, for finite `x` (see [`pred`]).
#[inline(always)]
pub(crate) fn succ(x: f64) -> f64 {
    x + (x.abs() * f64::EPSILON + ETA)
}

/// Endpoint product with the convention `0 * inf = 0`.
#[inline]
fn emul(a: f64, b: f64) -> f64 {
    if a == 0.0 || b == 0.0 {
        0.0
    } else {
        a * b
    }
}

impl Interval {
    /// The whole real line `[-inf, +inf]`.
    pub const ENTIRE: Interval = Interval {
        lo: f64::NEG_INFINITY,
        hi: f64::INFINITY,
    };

    /// The lower endpoint (may be `-inf`, never NaN).
    #[inline(always)]
    pub fn lo(&self) -> f64 {
        self.lo
    }

    /// The upper endpoint (may be `+inf`, never NaN).
    #[inline(always)]
    pub fn hi(&self) -> f64 {
        self.hi
    }

    /// The interval `[lo, hi]`; `None` if an endpoint is NaN or `lo > hi`.
    ///
    /// ```
    /// use resultant_toolkit::interval::Interval;
    /// assert!(Interval::new(1.0, 2.0).is_some());
    /// assert!(Interval::new(2.0, 1.0).is_none());
    /// ```
    pub fn new(lo: f64, hi: f64) -> Option<Interval> {
        if lo.is_nan() || hi.is_nan() || lo > hi {
            None
        } else {
            Some(Interval { lo, hi })
        }
    }

    /// The degenerate interval `[x, x]` (exact: every finite double is a real number).
    /// A NaN gives [`Interval::ENTIRE`].
    pub fn point(x: f64) -> Interval {
        if x.is_nan() {
            Interval::ENTIRE
        } else {
            Interval { lo: x, hi: x }
        }
    }

    /// The tightest interval with `f64` endpoints containing the rational `q`
    /// (endpoints rounded down and up; degenerate when `q` is a double).
    ///
    /// ```
    /// use resultant_toolkit::{exact::ratio, interval::Interval};
    /// let t = Interval::from_rational(&ratio(1, 3));
    /// assert_eq!(t.lo().next_up(), t.hi());
    /// ```
    pub fn from_rational(q: &Rational) -> Interval {
        let (lo, hi) = rational_to_f64_bracket(q);
        Interval { lo, hi }
    }

    /// An enclosure of `n / d` for machine integers (`d != 0`; `d == 0` gives ENTIRE).
    pub fn ratio(n: i64, d: i64) -> Interval {
        if d == 0 {
            return Interval::ENTIRE;
        }
        Interval::from_rational(&Rational::from_signeds(n, d))
    }

    /// The width `hi - lo`, rounded up (an upper bound on the true width).
    pub fn width(&self) -> f64 {
        up(self.hi - self.lo)
    }

    /// The midpoint `(lo + hi) / 2`, rounded to nearest (a point of the interval for finite
    /// endpoints; `0` for ENTIRE).
    pub fn mid(&self) -> f64 {
        if self.lo == f64::NEG_INFINITY && self.hi == f64::INFINITY {
            return 0.0;
        }
        let m = 0.5 * self.lo + 0.5 * self.hi;
        m.clamp(self.lo, self.hi)
    }

    /// The largest absolute value `max(|lo|, |hi|)` (exact).
    pub fn mag(&self) -> f64 {
        self.lo.abs().max(self.hi.abs())
    }

    /// The smallest absolute value of a point of the interval (exact).
    pub fn mig(&self) -> f64 {
        if self.contains(0.0) {
            0.0
        } else {
            self.lo.abs().min(self.hi.abs())
        }
    }

    /// Whether the real `x` lies in the interval.
    pub fn contains(&self, x: f64) -> bool {
        self.lo <= x && x <= self.hi
    }

    /// Whether the exact rational `q` lies in the interval (exact comparison).
    pub fn contains_rational(&self, q: &Rational) -> bool {
        let lo_ok = match f64_exact(self.lo) {
            Some(l) => &l <= q,
            None => self.lo == f64::NEG_INFINITY,
        };
        let hi_ok = match f64_exact(self.hi) {
            Some(h) => q <= &h,
            None => self.hi == f64::INFINITY,
        };
        lo_ok && hi_ok
    }

    /// Whether `other` is a subset of `self`.
    pub fn contains_interval(&self, other: &Interval) -> bool {
        self.lo <= other.lo && other.hi <= self.hi
    }

    /// Whether zero lies in the interval.
    pub fn contains_zero(&self) -> bool {
        self.contains(0.0)
    }

    /// Whether the two intervals have a common point.
    pub fn intersects(&self, other: &Interval) -> bool {
        self.lo <= other.hi && other.lo <= self.hi
    }

    /// The intersection, `None` if empty.
    pub fn intersect(&self, other: &Interval) -> Option<Interval> {
        Interval::new(self.lo.max(other.lo), self.hi.min(other.hi))
    }

    /// The smallest interval containing both (the convex hull).
    pub fn hull(&self, other: &Interval) -> Interval {
        Interval {
            lo: self.lo.min(other.lo),
            hi: self.hi.max(other.hi),
        }
    }

    /// The certified sign of every point of the interval: `Some(1)` if `lo > 0`, `Some(-1)` if
    /// `hi < 0`, `Some(0)` if the interval is `[0, 0]`, and `None` ("undecided at this
    /// precision") when the interval contains zero and another point.
    pub fn sign(&self) -> Option<i8> {
        if self.lo > 0.0 {
            Some(1)
        } else if self.hi < 0.0 {
            Some(-1)
        } else if self.lo == 0.0 && self.hi == 0.0 {
            Some(0)
        } else {
            None
        }
    }

    /// Whether every point is `> 0` (certified).
    pub fn is_positive(&self) -> bool {
        self.lo > 0.0
    }

    /// Whether every point is `< 0` (certified).
    pub fn is_negative(&self) -> bool {
        self.hi < 0.0
    }

    /// The enclosure of `x^2` over the interval (tighter than `x * x` when `0` is inside:
    /// the result is never negative).
    pub fn sqr(&self) -> Interval {
        let a = self.lo.abs();
        let b = self.hi.abs();
        if self.contains(0.0) {
            Interval {
                lo: 0.0,
                hi: up(emul(a.max(b), a.max(b))),
            }
        } else {
            let (m, n) = if a < b { (a, b) } else { (b, a) };
            Interval {
                lo: down(emul(m, m)).max(0.0),
                hi: up(emul(n, n)),
            }
        }
    }

    /// The enclosure of `sqrt(x)` over the part of the interval in `[0, inf)`; `None` if the
    /// whole interval is negative. IEEE `sqrt` is correctly rounded, so one ulp outward is safe.
    pub fn sqrt(&self) -> Option<Interval> {
        if self.hi < 0.0 {
            return None;
        }
        let lo = if self.lo <= 0.0 {
            0.0
        } else {
            down(self.lo.sqrt()).max(0.0)
        };
        Some(Interval {
            lo,
            hi: up(self.hi.sqrt()),
        })
    }

    /// The enclosure of `x^n` for an integer `n` (negative powers divide `1` by `x^|n|`; even
    /// powers are computed through [`Interval::sqr`] so that they are never negative).
    ///
    /// ```
    /// use resultant_toolkit::interval::Interval;
    /// let x = Interval::new(-2.0, 1.0).unwrap();
    /// let y = x.powi(2);
    /// assert!(y.lo() == 0.0 && y.contains(4.0));
    /// ```
    pub fn powi(&self, n: i32) -> Interval {
        if n == 0 {
            return Interval::point(1.0);
        }
        if n < 0 {
            return Interval::point(1.0) / self.powi(n.unsigned_abs() as i32);
        }
        if n == 1 {
            return *self;
        }
        if n % 2 == 0 {
            self.sqr().powi(n / 2)
        } else {
            *self * self.sqr().powi(n / 2)
        }
    }

    /// The enclosure of `|x|` (exact).
    pub fn abs(&self) -> Interval {
        Interval {
            lo: self.mig(),
            hi: self.mag(),
        }
    }

    /// The enclosure of `1 / x` (ENTIRE if `0` is in the interval).
    pub fn recip(&self) -> Interval {
        Interval::point(1.0) / *self
    }

    /// The enclosure of `x * c` for an exact double `c`.
    pub fn scale(&self, c: f64) -> Interval {
        *self * Interval::point(c)
    }
}

impl fmt::Display for Interval {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{:e}, {:e}]", self.lo, self.hi)
    }
}

impl Neg for Interval {
    type Output = Interval;
    /// Exact: `-[lo, hi] = [-hi, -lo]`.
    fn neg(self) -> Interval {
        Interval {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
}

impl Add for Interval {
    type Output = Interval;
    /// `[a.lo + b.lo, a.hi + b.hi]`, rounded outward.
    fn add(self, o: Interval) -> Interval {
        Interval {
            lo: down(self.lo + o.lo),
            hi: up(self.hi + o.hi),
        }
    }
}

impl Sub for Interval {
    type Output = Interval;
    /// `[a.lo - b.hi, a.hi - b.lo]`, rounded outward.
    fn sub(self, o: Interval) -> Interval {
        Interval {
            lo: down(self.lo - o.hi),
            hi: up(self.hi - o.lo),
        }
    }
}

impl Mul for Interval {
    type Output = Interval;
    /// The hull of the four endpoint products, rounded outward.
    fn mul(self, o: Interval) -> Interval {
        // next_down/next_up are monotone, so rounding the extreme products outward once
        // bounds every product
        let (a, b) = (emul(self.lo, o.lo), emul(self.lo, o.hi));
        let (c, d) = (emul(self.hi, o.lo), emul(self.hi, o.hi));
        Interval {
            lo: down(a.min(b).min(c.min(d))),
            hi: up(a.max(b).max(c.max(d))),
        }
    }
}

impl Div for Interval {
    type Output = Interval;
    /// The hull of the four endpoint quotients, rounded outward; ENTIRE when the divisor
    /// contains zero.
    fn div(self, o: Interval) -> Interval {
        if o.contains(0.0) {
            return Interval::ENTIRE;
        }
        let q = |a: f64, b: f64| -> f64 {
            if a == 0.0 {
                0.0
            } else {
                a / b
            }
        };
        let (a, b) = (q(self.lo, o.lo), q(self.lo, o.hi));
        let (c, d) = (q(self.hi, o.lo), q(self.hi, o.hi));
        Interval {
            lo: down(a.min(b).min(c.min(d))),
            hi: up(a.max(b).max(c.max(d))),
        }
    }
}

impl From<f64> for Interval {
    fn from(x: f64) -> Interval {
        Interval::point(x)
    }
}

#[cfg(test)]
mod tests;

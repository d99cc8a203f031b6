//! Double-double enclosures: a midpoint `hi + lo` (an unevaluated sum of two doubles, about
//! 106 bits) and a radius, with rigorous bounds for `+`, `-`, `*`, `/` and `sqrt`.
//!
//! A [`Dd`] `(hi, lo, rad)` stands for every real `X` with `|X - (hi + lo)| <= rad`, the sum
//! and the difference taken exactly. Every operation returns an enclosure of the exact result
//! for every pair of points of its arguments. The midpoints are computed with the classical
//! error-free transformations, written here (no crate):
//!
//! * `two_sum(a, b) = (s, e)` with `s = fl(a + b)` and `s + e = a + b` exactly (Knuth; exact
//!   whenever no intermediate overflows, underflow included);
//! * `two_prod(a, b) = (p, e)` with `p = fl(a b)`, `e = fl(a b - p)` by one fused
//!   multiply-add ([`f64::mul_add`]); exact unless `a b` is near the underflow threshold.
//!
//! Only a handful of plain `f64` operations per dd operation are inexact, and each of them is
//! bounded **at run time** by the standard model: a correctly rounded sum `s` errs by at most
//! `u |s|` (`u = 2^-53`; sums are exact in the subnormal range), a product or quotient `p` by
//! at most `u |p| + eta / 2` (`eta = 2^-1074`, the subnormal spacing). The radius of a result
//! is the propagated radii of the operands (midpoint-radius rules) plus those rounding terms:
//!
//! ```text
//! x + y:  rad = rx + ry + u (|g| + |h|)                      (g, h: the two inexact sums)
//! x * y:  rad = |mx| ry + rx |my| + rx ry + |lx ly|
//!               + u (|e| + |t1| + |t2| + |t3| + |t4|) + 4 eta   (the inexact products and sums)
//! x / y:  rad = (|rho| + rad(rho)) / L + (rx + (|q| + that) ry) / (L - ry)
//! sqrt x: rad = (|rho| + rad(rho)) / s + rx / (s - that)
//! ```
//!
//! where for `/` the dd quotient `q` is checked a posteriori: `rho = mx - q my` is evaluated
//! in dd with its own rigorous radius, so `|mx/my - q| <= (|rho| + rad(rho)) / |my|` whatever
//! the division algorithm did, and `L <= |my| - ry` is a lower bound rounded down (the divisor
//! must have a certified sign, else `None`); for `sqrt` likewise `rho = mx - s^2`,
//! `|sqrt(mx) - s| = |rho| / (sqrt(mx) + s) <= (|rho| + rad(rho)) / s`, and
//! `|sqrt(X) - sqrt(mx)| <= rx / sqrt(mx)` (the argument must be certified positive).
//!
//! **The radii's own rounding.** Each radius expression is evaluated in round to nearest from
//! nonnegative data, with at most 24 roundings on any path; its exact value is then at most
//! `z (1 + u)^24 + 16 eta` for the computed `z` (each product that underflows loses at most
//! `eta / 2`, and is only summed afterwards, never multiplied: where a quotient follows, its
//! numerator is first finished as below). Every radius is *finished* as
//! `fl(fl(z F) + T)` with `F = 1 + 2^-45 = 1 + 256 u` and `T = 2^-1050`:
//! `fl(fl(z F) + T) >= z F (1 - u)^2 + T (1 - u) >= z (1 + 25 u) + 16 eta`, which covers it.
//! So every radius is at least `2^-1050` (an exact zero is never certified, as with
//! [`Tracked`](super::Tracked)).
//!
//! **Overflow and underflow: decline rather than be wrong.** An overflow anywhere makes the
//! midpoint or the radius infinite or NaN, and a `Dd` whose `hi`, `lo` or radius is not
//! finite claims nothing ([`Dd::radius`] is `None`, [`Dd::sign`] undecided, `/` and `sqrt`
//! refuse). Underflow is covered by the `eta` terms above and by `T` (so the radius is
//! rigorous, if useless, for values near `2^-1000`).
//!
//! The tests compare every operation with exact rational arithmetic on random and hostile
//! operands (cancellation, magnitudes from `2^-1000` to `2^1000`, inexact operands).

use super::{pred, succ, Interval};
use crate::exact::{dyadic_to_f64, f64_exact, rational_to_f64_nearest, Rational};

/// Unit roundoff of `f64`.
const U: f64 = f64::EPSILON / 2.0;
/// The smallest positive subnormal.
const ETA: f64 = f64::from_bits(1);
/// The finishing factor of every radius, `1 + 2^-45` (see the module documentation).
const FINISH: f64 = 1.0 + 256.0 * U;
/// The finishing floor of every radius, `2^-1050`.
const FLOOR: f64 = f64::from_bits(1 << 24);

/// `fl(fl(z F) + T)`: a bound on the exact value of a radius expression computed as `z`.
#[inline(always)]
fn finish(z: f64) -> f64 {
    z * FINISH + FLOOR
}

/// `(s, e)`, `s = fl(a + b)`, `s + e = a + b` exactly (unless an intermediate overflows).
#[inline(always)]
pub(crate) fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

/// `(p, e)`, `p = fl(a b)`, `e = fl(a b - p)` by a fused multiply-add.
#[inline(always)]
pub(crate) fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// A double-double midpoint `hi + lo` and a radius: every real within `rad` of `hi + lo`.
///
/// ```
/// use resultant_toolkit::interval::Dd;
/// let third = Dd::exact(1.0).checked_div(Dd::exact(3.0)).unwrap();
/// let r = third.radius().unwrap();
/// assert!(r < 1e-32);
/// let x = third * Dd::exact(3.0) - Dd::exact(1.0); // exactly 0, enclosed
/// assert!(x.hi().abs() + x.lo().abs() <= x.radius().unwrap());
/// assert_eq!((third - Dd::exact(1.0 / 3.0)).sign(), Some(1)); // 1/3 > fl(1/3)
/// ```
///
/// Serde (write only: the radius is an invariant of the arithmetic, not an input):
/// `{"hi": .., "lo": .., "rad": ..}`. `Display`: `hi + lo +- rad` in exponent notation
/// (`+- unbounded` when no radius is claimed).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Dd {
    hi: f64,
    lo: f64,
    rad: f64,
}

impl Dd {
    /// The exact zero.
    pub const ZERO: Dd = Dd {
        hi: 0.0,
        lo: 0.0,
        rad: 0.0,
    };

    /// An exact double (radius 0). Non-finite inputs claim nothing.
    #[inline(always)]
    pub fn exact(x: f64) -> Dd {
        Dd {
            hi: x,
            lo: 0.0,
            rad: 0.0,
        }
    }

    /// The exact double-double number `hi + lo` (radius 0).
    #[inline(always)]
    pub fn exact_sum(hi: f64, lo: f64) -> Dd {
        Dd { hi, lo, rad: 0.0 }
    }

    /// The enclosure of every real within `rad` of `hi + lo` (the caller vouches for the
    /// claim: this is how a bound proved elsewhere enters). A negative or NaN `rad` claims
    /// nothing.
    pub fn with_radius(hi: f64, lo: f64, rad: f64) -> Dd {
        Dd {
            hi,
            lo,
            rad: if rad >= 0.0 { rad } else { f64::NAN },
        }
    }

    /// An enclosure of an exact rational: the nearest double `h`, the nearest double `l` to
    /// `q - h` (exact rational arithmetic; skipped when `q` is a double), and the radius
    /// `u |l| + eta / 2` (finished) bounding `|q - h - l|`. `None` beyond the `f64` range
    /// (`|q| > 2^1000` or `0 < |q| < 2^-960`, where the dd operations would not be tight).
    pub fn from_rational(q: &Rational) -> Option<Dd> {
        if let Some(x) = dyadic_to_f64(q) {
            if x == 0.0 || (x.abs() < 2f64.powi(1000) && x.abs() > 2f64.powi(-960)) {
                return Some(Dd::exact(x));
            }
            return None;
        }
        let h = rational_to_f64_nearest(q);
        if h.is_nan() || h.abs() >= 2f64.powi(1000) || h.abs() <= 2f64.powi(-960) {
            return None;
        }
        let rest = q - f64_exact(h)?;
        let l = rational_to_f64_nearest(&rest);
        let (hi, lo) = two_sum(h, l);
        Some(Dd {
            hi,
            lo,
            rad: finish(U * l.abs() + ETA),
        })
    }

    /// The leading double of the midpoint.
    #[inline(always)]
    pub fn hi(&self) -> f64 {
        self.hi
    }

    /// The trailing double of the midpoint.
    #[inline(always)]
    pub fn lo(&self) -> f64 {
        self.lo
    }

    /// Whether the enclosure claims anything (midpoint and radius finite).
    #[inline(always)]
    pub fn is_claimed(&self) -> bool {
        self.hi.is_finite() && self.lo.is_finite() && self.rad.is_finite()
    }

    /// The radius, a rigorous bound on `|exact - (hi + lo)|`, or `None` when nothing is
    /// claimed (an overflow on the way).
    #[inline(always)]
    pub fn radius(&self) -> Option<f64> {
        self.is_claimed().then_some(self.rad)
    }

    /// An upper bound on `|hi + lo|` (rounded up).
    #[inline(always)]
    fn mag_mid(&self) -> f64 {
        // |hi| + |lo| computed once (one rounding): the finish of the caller covers it
        self.hi.abs() + self.lo.abs()
    }

    /// The certified sign: `Some(+-1)` when `|hi + lo| > rad` is proved, else `None`.
    #[inline(always)]
    pub fn sign(&self) -> Option<i8> {
        if !self.is_claimed() {
            return None;
        }
        // |hi + lo| >= |hi| - |lo| >= pred(|hi| - |lo|) (one rounding, then one ulp down)
        let low = pred(self.hi.abs() - self.lo.abs());
        if low > self.rad {
            Some(if self.hi > 0.0 { 1 } else { -1 })
        } else {
            None
        }
    }

    /// An `f64` interval containing the enclosure (`None` when nothing is claimed).
    pub fn to_interval(&self) -> Option<Interval> {
        if !self.is_claimed() {
            return None;
        }
        // hi + lo - rad >= pred(pred(fl(hi + lo)) - rad): each pred is at least one ulp
        let m = self.hi + self.lo;
        let lo = pred(pred(m) - self.rad);
        let hi = succ(succ(m) + self.rad);
        (lo.is_finite() && hi.is_finite()).then_some(Interval { lo, hi })
    }

    /// The exact ends `hi + lo -+ rad` as rationals (`None` when nothing is claimed). For
    /// tests and the exact fallback of the decimal output.
    pub fn bounds_rational(&self) -> Option<(Rational, Rational)> {
        if !self.is_claimed() {
            return None;
        }
        let m = f64_exact(self.hi)? + f64_exact(self.lo)?;
        let r = f64_exact(self.rad)?;
        Some((&m - &r, m + r))
    }

    /// The exact midpoint `hi + lo` as a rational.
    pub fn mid_rational(&self) -> Option<Rational> {
        Some(f64_exact(self.hi)? + f64_exact(self.lo)?)
    }

    /// `2 x` (exact scaling; an overflow shows as an unclaimed result).
    #[inline(always)]
    pub fn double(self) -> Dd {
        Dd {
            hi: 2.0 * self.hi,
            lo: 2.0 * self.lo,
            rad: 2.0 * self.rad,
        }
    }

    /// `x^2`.
    #[inline(always)]
    pub fn sqr(self) -> Dd {
        self * self
    }

    /// `|x|`: the same radius, the midpoint's sign flipped when `hi < 0` (then `|X|` is within
    /// `rad` of `-(hi + lo)` for every `X` of the enclosure, as `||X| - |m|| <= |X - m|`).
    #[inline(always)]
    pub fn abs(self) -> Dd {
        if self.hi < 0.0 {
            -self
        } else {
            self
        }
    }

    /// `x / y` for a divisor with a certified sign (else `None`): see the module
    /// documentation for the a-posteriori bound.
    #[inline(always)]
    pub fn checked_div(self, y: Dd) -> Option<Dd> {
        if !self.is_claimed() || y.sign().is_none() {
            return None;
        }
        // the dd quotient: q1 = hx / hy, then one correction from the dd residual
        let q1 = self.hi / y.hi;
        let r1 = Dd::exact_sum(self.hi, self.lo) - Dd::exact_sum(y.hi, y.lo) * Dd::exact(q1);
        let q2 = (r1.hi + r1.lo) / y.hi;
        let (qh, ql) = two_sum(q1, q2);
        // a-posteriori: rho = mx - q my in dd, with its rigorous radius
        let rho =
            Dd::exact_sum(self.hi, self.lo) - Dd::exact_sum(y.hi, y.lo) * Dd::exact_sum(qh, ql);
        if !rho.is_claimed() {
            return None;
        }
        // L <= |my| - ry and L0 <= |my|, rounded down
        let l0 = pred(y.hi.abs() - y.lo.abs());
        let l = pred(l0 - y.rad);
        if l.is_nan() || l <= 0.0 {
            return None;
        }
        let e_q = finish(finish(rho.mag_mid() + rho.rad) / l0);
        let num = finish(self.rad + finish((qh.abs() + ql.abs() + e_q) * y.rad));
        let rad = finish(e_q + num / l);
        Some(Dd {
            hi: qh,
            lo: ql,
            rad,
        })
    }

    /// `1 / x` for a certified sign (else `None`).
    #[inline(always)]
    pub fn recip(self) -> Option<Dd> {
        Dd::exact(1.0).checked_div(self)
    }

    /// `sqrt(x)` for an argument certified positive (else `None`): see the module
    /// documentation.
    #[inline(always)]
    pub fn sqrt(self) -> Option<Dd> {
        if self.sign() != Some(1) {
            return None;
        }
        let s1 = self.hi.sqrt();
        // one Newton (Heron) correction in dd: s = s1 + (m - s1^2) / (2 s1)
        let (p, e) = two_prod(s1, s1);
        let r = ((self.hi - p) - e) + self.lo;
        let (sh, sl) = two_sum(s1, r / (2.0 * s1));
        let s = Dd::exact_sum(sh, sl);
        let rho = Dd::exact_sum(self.hi, self.lo) - s * s;
        if !rho.is_claimed() {
            return None;
        }
        // s >= s_low > 0
        let s_low = pred(sh - sl.abs());
        if s_low.is_nan() || s_low <= 0.0 {
            return None;
        }
        let e_s = finish(finish(rho.mag_mid() + rho.rad) / s_low);
        // sqrt(mx) >= s - e_s
        let root_low = pred(s_low - e_s);
        if root_low.is_nan() || root_low <= 0.0 {
            return None;
        }
        let rad = finish(e_s + finish(self.rad) / root_low);
        Some(Dd {
            hi: sh,
            lo: sl,
            rad,
        })
    }

    /// An enclosure of the segment between the midpoints of `a` and `b` (taken as exact
    /// points, in either order): its computed centre `c` (radius `rc`) and half-width `h`
    /// (radius `rh`) give every point within `|h| + rh + rc` of `c`.
    #[inline(always)]
    pub fn between(a: Dd, b: Dd) -> Dd {
        let (a, b) = (Dd::exact_sum(a.hi, a.lo), Dd::exact_sum(b.hi, b.lo));
        let c = (a + b) * 0.5;
        let h = (b - a) * 0.5;
        Dd {
            hi: c.hi,
            lo: c.lo,
            rad: finish((h.mag_mid() + h.rad) + c.rad),
        }
    }

    /// `p(x)` by Horner's rule (coefficients lowest degree first).
    #[inline(always)]
    pub fn horner(c: &[Dd], x: Dd) -> Dd {
        let mut acc = *c.last().unwrap_or(&Dd::ZERO);
        for k in (0..c.len().saturating_sub(1)).rev() {
            acc = acc * x + c[k];
        }
        acc
    }
}

/// `(p, e)` with `p = fl(a b)` and `p + e = a b` exactly, by Dekker's splitting (no fused
/// multiply-add: no library call in the hot loops of the approximate operations). Exact
/// unless `|a|` or `|b|` exceeds about `2^996` (the split overflows: the result is then not
/// finite) or the product is near the underflow threshold. Bit for bit [`two_prod`]'s `e`
/// whenever both are exact.
#[inline(always)]
pub(crate) fn two_prod_split(a: f64, b: f64) -> (f64, f64) {
    #[inline(always)]
    fn split(a: f64) -> (f64, f64) {
        let t = 134217729.0 * a;
        let hi = t - (t - a);
        (hi, a - hi)
    }
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

/// **Approximate** double-double arithmetic on the midpoints alone, for iterations whose
/// output is checked exactly elsewhere (the Newton and Aberth steps of the roots filter,
/// `src/roots/filter.rs`). The results carry **no** radius: they claim nothing
/// ([`Dd::radius`] is `None`, [`Dd::sign`] undecided); read them with [`Dd::hi`], [`Dd::lo`]
/// and [`Dd::mid_rational`]. Cheaper than the certified operators (the "sloppy" addition of
/// Dekker and Bailey, no radius terms).
impl Dd {
    /// The approximate double-double number `hi + lo` (claims nothing, see above).
    #[inline(always)]
    pub fn approx(hi: f64, lo: f64) -> Dd {
        Dd {
            hi,
            lo,
            rad: f64::NAN,
        }
    }

    /// The approximate sum of the midpoints: `two_sum` of the leading doubles, the trailing
    /// ones added to its error, renormalised (claims nothing).
    #[inline(always)]
    pub fn approx_add(self, y: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, y.hi);
        let e = e + self.lo + y.lo;
        let (hi, lo) = two_sum(s, e);
        Dd::approx(hi, lo)
    }

    /// The approximate product of the midpoints: the exact product of the leading doubles
    /// plus the cross terms, renormalised (claims nothing).
    #[inline(always)]
    pub fn approx_mul(self, y: Dd) -> Dd {
        let (p, e) = two_prod_split(self.hi, y.hi);
        let e = e + (self.hi * y.lo + self.lo * y.hi);
        let (hi, lo) = two_sum(p, e);
        Dd::approx(hi, lo)
    }

    /// The approximate midpoint scaled by `f` (each double multiplied; claims nothing).
    #[inline(always)]
    pub fn approx_scale(self, f: f64) -> Dd {
        Dd::approx(self.hi * f, self.lo * f)
    }
}

impl std::ops::Add for Dd {
    type Output = Dd;
    #[inline(always)]
    fn add(self, y: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, y.hi);
        let (t, f) = two_sum(self.lo, y.lo);
        let g = e + t; // inexact: |error| <= u |g|
        let (s, e) = two_sum(s, g);
        let h = e + f; // inexact: |error| <= u |h|
        let (hi, lo) = two_sum(s, h);
        let z = (self.rad + y.rad) + U * (g.abs() + h.abs());
        Dd {
            hi,
            lo,
            rad: finish(z),
        }
    }
}

impl std::ops::Sub for Dd {
    type Output = Dd;
    #[inline(always)]
    fn sub(self, y: Dd) -> Dd {
        self + (-y)
    }
}

impl std::ops::Neg for Dd {
    type Output = Dd;
    #[inline(always)]
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
            rad: self.rad,
        }
    }
}

impl std::ops::Mul for Dd {
    type Output = Dd;
    #[inline(always)]
    fn mul(self, y: Dd) -> Dd {
        let (p, e) = two_prod(self.hi, y.hi); // e: |error| <= u |e| + eta/2
        let t1 = self.hi * y.lo; // |error| <= u |t1| + eta/2
        let t2 = self.lo * y.hi; // likewise
        let t3 = t1 + t2; // <= u |t3|
        let t4 = t3 + e; // <= u |t4|
        let (hi, lo) = two_sum(p, t4);
        // the omitted lx ly, and the rounding terms above
        let round =
            (self.lo * y.lo).abs() + U * (e.abs() + t1.abs() + t2.abs() + t3.abs() + t4.abs());
        let prop = (self.mag_mid() * y.rad + self.rad * y.mag_mid()) + self.rad * y.rad;
        Dd {
            hi,
            lo,
            rad: finish(prop + round + 4.0 * ETA),
        }
    }
}

impl std::ops::Mul<f64> for Dd {
    type Output = Dd;
    /// Product by an exact double.
    #[inline(always)]
    fn mul(self, y: f64) -> Dd {
        self * Dd::exact(y)
    }
}

impl std::fmt::Display for Dd {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.radius() {
            Some(r) => write!(f, "{:e} + {:e} +- {:e}", self.hi, self.lo, r),
            None => write!(f, "{:e} + {:e} +- unbounded", self.hi, self.lo),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// A random dd enclosure with its exact interval: hostile shapes (a trailing part near
    /// half an ulp, exact doubles, radii zero or relative `1e-30 .. 1e-5`), magnitudes
    /// `2^-e .. 2^e`.
    fn random_dd(rng: &mut ChaCha8Rng, emax: i32) -> Dd {
        let e = rng.random_range(-emax..=emax);
        let hi = rng.random_range(-1.0..1.0) * 2f64.powi(e);
        let lo = match rng.random_range(0..4) {
            0 => 0.0,
            1 => hi * U * rng.random_range(-1.0..1.0),
            2 => hi * U * if rng.random_bool(0.5) { 0.5 } else { -0.5 },
            _ => hi * U * rng.random_range(-1.0..1.0) * 1e-3,
        };
        let (hi, lo) = two_sum(hi, lo);
        let rad = match rng.random_range(0..3) {
            0 => 0.0,
            1 => hi.abs() * 10f64.powi(-rng.random_range(5..31)),
            _ => hi.abs() * 1e-32,
        };
        Dd { hi, lo, rad }
    }

    /// The exact interval's ends of an enclosure.
    fn ends(x: &Dd) -> (Rational, Rational) {
        x.bounds_rational().unwrap()
    }

    /// `q` is in the enclosure, or the enclosure claims nothing (an overflow: declined).
    fn inside(x: &Dd, q: &Rational) -> bool {
        if !x.is_claimed() {
            return true;
        }
        let (lo, hi) = ends(x);
        lo <= *q && *q <= hi
    }

    /// A point of `[lo, hi]` chosen among the ends and the middle.
    fn points(x: &Dd) -> [Rational; 3] {
        let (lo, hi) = ends(x);
        let mid = (&lo + &hi) / Rational::from(2u32);
        [lo, mid, hi]
    }

    fn check_binary(x: Dd, y: Dd) {
        for px in points(&x) {
            for py in points(&y) {
                let s = x + y;
                assert!(inside(&s, &(&px + &py)), "{x:?} + {y:?} = {s:?}");
                let d = x - y;
                assert!(inside(&d, &(&px - &py)), "{x:?} - {y:?} = {d:?}");
                let m = x * y;
                assert!(inside(&m, &(&px * &py)), "{x:?} * {y:?} = {m:?}");
                if let Some(q) = x.checked_div(y) {
                    assert!(py != 0u32);
                    assert!(inside(&q, &(&px / &py)), "{x:?} / {y:?} = {q:?}");
                }
            }
        }
    }

    #[test]
    fn operations_enclose_the_exact_results() {
        let mut rng = ChaCha8Rng::seed_from_u64(61);
        for i in 0..4000 {
            let emax = if i % 4 == 0 { 1000 } else { 30 };
            let x = random_dd(&mut rng, emax);
            let mut y = random_dd(&mut rng, emax);
            if i % 3 == 0 {
                // cancellation: y close to -x (or to x, for the difference)
                let eps = x.hi * 10f64.powi(-rng.random_range(1..35));
                y = Dd::exact_sum(-x.hi, -x.lo) + Dd::exact(eps);
                y.rad = x.rad * rng.random_range(0.0..2.0);
            }
            check_binary(x, y);
            if let Some(s) = x.sqrt() {
                // sqrt is checked through its square: the ends of s squared bracket the
                // ends of x (monotone), that is s encloses sqrt of every point
                let (xl, xh) = ends(&x);
                let (sl, sh) = ends(&s);
                assert!(sl <= 0u32 || &sl * &sl <= xl, "sqrt {x:?} = {s:?}");
                assert!(&sh * &sh >= xh, "sqrt {x:?} = {s:?}");
            }
        }
    }

    #[test]
    fn widths_are_double_double() {
        let third = Dd::exact(1.0).checked_div(Dd::exact(3.0)).unwrap();
        assert!(inside(&third, &crate::exact::ratio(1, 3)));
        assert!(third.radius().unwrap() < 1e-32);
        let two = Dd::exact(2.0).sqrt().unwrap();
        let (lo, hi) = ends(&two);
        assert!(&lo * &lo <= 2u32 && &hi * &hi >= 2u32);
        assert!(two.radius().unwrap() < 1e-31);
        // a stable chain of 100 products and sums stays near 1e-30 relative
        let mut x = third;
        for _ in 0..100 {
            x = (x + third * Dd::exact(3.0) - Dd::exact(2.0) * third) * Dd::exact(0.5);
        }
        assert!(inside(&x, &crate::exact::ratio(1, 3)));
        assert!(x.radius().unwrap() < 1e-28, "{x:?}");
    }

    #[test]
    fn overflow_and_bad_divisors_are_refused() {
        let big = Dd::exact(f64::MAX);
        let p = big * big;
        assert!(p.radius().is_none() && p.sign().is_none());
        assert!(Dd::exact(1.0).checked_div(p).is_none());
        assert!(Dd::exact(1.0).checked_div(Dd::ZERO).is_none());
        let fuzzy = Dd {
            hi: 1.0,
            lo: 0.0,
            rad: 1.0,
        };
        assert!(Dd::exact(1.0).checked_div(fuzzy).is_none());
        assert!(fuzzy.sqrt().is_none());
        assert!(Dd::exact(-1.0).sqrt().is_none());
        let s = big + big;
        assert!(s.radius().is_none());
        // tiny magnitudes: still enclosed (the radius floor), never wrong
        let t = Dd::exact(1e-300) * Dd::exact(1e-300);
        assert!(inside(
            &t,
            &(f64_exact(1e-300).unwrap() * f64_exact(1e-300).unwrap())
        ));
    }

    #[test]
    fn rationals_are_enclosed() {
        let mut rng = ChaCha8Rng::seed_from_u64(62);
        for _ in 0..500 {
            let q = Rational::from_signeds(
                rng.random_range(-1_000_000_007i64..1_000_000_007),
                rng.random_range(1i64..1_000_000_007),
            );
            let d = Dd::from_rational(&q).unwrap();
            assert!(inside(&d, &q));
            assert!(d.radius().unwrap() <= 1e-30 * (d.hi.abs() + 1e-300));
        }
        assert_eq!(
            Dd::from_rational(&Rational::from(3u32)),
            Some(Dd::exact(3.0))
        );
    }
}

//! Running error bounds: a double together with a bound on its distance to the exact value.
//!
//! A [`Tracked`] value is the result `v` of a straight-line program of `+`, `-`, `*` (and
//! certified reciprocals) evaluated in `f64` (round to nearest, no FMA contraction), carried
//! along with `e`, an a-posteriori bound on `|v - X|` (`X` the exact result), accumulated by
//! the rules of midpoint-radius arithmetic (Higham, *Accuracy and Stability*, §3.3, "running
//! error analysis"):
//!
//! ```text
//! x + y:  v = fl(vx + vy),  e = ex + ey + u |v| + eta
//! x * y:  v = fl(vx vy),    e = |vx| ey + ex |vy| + ex ey + u |v| + 3 eta
//! ```
//!
//! with `u = 2^-53` and `eta = 2^-1074`: round to nearest makes `|fl(s) - s| <= u |fl(s)|` in
//! the normal range, and at most `eta / 2` in the subnormal range (where additions are exact
//! anyway), so `X` stays within `e` of `v` by induction. The `eta` terms also cover what the
//! bound's own products may lose below the normal range (at most `eta / 2` each: one in a
//! sum's `u |v|`, four in a product's terms), which the relative argument below does not. The bounds `e` are themselves
//! computed in round to nearest, but from nonnegative data only, so every rounding of theirs
//! is a relative perturbation: after at most `k` roundings on any path (the *depth*, also
//! tracked), the exact bound is at most `fl(e) / (1 - u)^k <= fl(e) (1 + 1.01 k u)` for
//! `k u <= 1e-3`. [`Tracked::radius`] returns that, rounded up, or `None` ("undecided") when
//! something overflowed or the depth is too large.
//!
//! Unlike a depth-times-magnitude bound, this is as tight as interval arithmetic (the radius
//! grows with the actual intermediate magnitudes, so cancellations do not inflate later
//! products), at about half the cost: no directed rounding, no endpoint comparisons and no
//! branches in `+`, `-`, `*`. That is what makes the float filter cheap.
//!
//! [`Tracked::recip`] and [`Tracked::sqrt`] restart the bound (depth 0) from an argument whose
//! sign is certified, with every operation of the new bound rounded up. [`TrackedLanes`] holds
//! `L` independent tracked values by component and applies the same rules (the functions of
//! the private `rules` module serve both types), so that a program over many values -- the
//! float filter's per-root work at every real root of `R` -- runs as vectorised loops with
//! the same guarantee in each lane.

use super::{pred as down, succ as up, Interval};

/// Unit roundoff of `f64`.
const U: f64 = f64::EPSILON / 2.0;

/// The smallest positive subnormal: a bound on any rounding error in the subnormal range.
use super::ETA;

/// The largest depth of the bounds' own computation for which a radius is claimed.
const MAX_DEPTH: f64 = 1e-3 / U;

/// An `f64` result with a running bound on its error (see the module documentation).
///
/// ```
/// use resultant_toolkit::interval::{Interval, Tracked};
/// let third = Tracked::from_interval(Interval::ratio(1, 3)).unwrap();
/// let x = third * Tracked::exact(3.0) - Tracked::exact(1.0); // exactly 0
/// let r = x.radius().unwrap();
/// assert!(x.value().abs() <= r && r < 1e-15);
/// assert_eq!(x.sign(), None); // zero is never certified by a bound
/// assert_eq!((third - Tracked::exact(0.3)).sign(), Some(1));
/// ```
///
/// `Display`: `value +- radius` in exponent notation (`+- unbounded` when no bound is claimed).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tracked {
    v: f64,
    e: f64,
    k: u32,
}

impl Tracked {
    /// The exact zero.
    pub const ZERO: Tracked = Tracked {
        v: 0.0,
        e: 0.0,
        k: 0,
    };

    /// An exact double. NaN and infinities give a value whose radius is `None`.
    #[inline(always)]
    pub fn exact(x: f64) -> Tracked {
        Tracked {
            v: x,
            e: if x.is_finite() { 0.0 } else { f64::INFINITY },
            k: 0,
        }
    }

    /// Some real known only to lie in `iv`: its midpoint, with the larger distance to an
    /// endpoint (rounded up) as the error. `None` when `iv` is not finite.
    pub fn from_interval(iv: Interval) -> Option<Tracked> {
        if !(iv.lo.is_finite() && iv.hi.is_finite()) {
            return None;
        }
        if iv.lo == iv.hi {
            return Some(Tracked::exact(iv.lo));
        }
        let m = iv.mid();
        Some(Tracked {
            v: m,
            e: up(iv.hi - m).max(up(m - iv.lo)),
            k: 0,
        })
    }

    /// The computed value.
    #[inline(always)]
    pub fn value(&self) -> f64 {
        self.v
    }

    /// A rigorous bound on `|value - exact|`, or `None` when no bound is claimed (an
    /// overflow, or a depth beyond `1e-3 / u`).
    #[inline(always)]
    pub fn radius(&self) -> Option<f64> {
        let (r, claimed) = rules::radius(self.v, self.e, self.k);
        claimed.then_some(r)
    }

    /// An enclosure of the exact value ([`Interval::ENTIRE`] when no bound is claimed).
    pub fn to_interval(&self) -> Interval {
        self.enclosure().unwrap_or(Interval::ENTIRE)
    }

    /// An enclosure of the exact value, `[v - r, v + r]` rounded outwards (the point `v` when
    /// `r = 0`), or `None` when no bound is claimed.
    #[inline(always)]
    pub fn enclosure(&self) -> Option<Interval> {
        let r = self.radius()?;
        Some(if r == 0.0 {
            Interval::point(self.v)
        } else {
            Interval {
                lo: down(self.v - r),
                hi: up(self.v + r),
            }
        })
    }

    /// The certified sign of the exact value: `Some(+-1)` when `|value| > radius`, else
    /// `None` (an exact zero is reported as undecided too).
    #[inline(always)]
    pub fn sign(&self) -> Option<i8> {
        let r = self.radius()?;
        if self.v > r {
            Some(1)
        } else if self.v < -r {
            Some(-1)
        } else {
            None
        }
    }

    /// `2 x` (exact: a power-of-two scaling; an overflow shows in the radius).
    #[inline(always)]
    pub fn double(self) -> Tracked {
        Tracked {
            v: 2.0 * self.v,
            e: 2.0 * self.e,
            k: self.k,
        }
    }

    /// `x^2`.
    #[inline(always)]
    pub fn sqr(self) -> Tracked {
        self * self
    }

    /// `1 / x` for a divisor whose sign is certified (`|v| > radius`; else `None`): every
    /// `1/X` with `|X - v| <= r` is within `r / (|v| (|v| - r))` of `1/v`, and `fl(1/v)`
    /// within `u |fl(1/v)| + eta` of `1/v`; both computed with upward rounding.
    #[inline(always)]
    pub fn recip(self) -> Option<Tracked> {
        let (q, e, ok) = rules::recip(self.v, self.radius()?);
        ok.then_some(Tracked { v: q, e, k: 0 })
    }

    /// `sqrt(x)` for a value certified positive (`v - radius > 0`; else `None`): every
    /// `sqrt(X)` with `|X - v| <= r` is within `|X - v| / (sqrt(X) + sqrt(v)) <= r / sqrt(v)`
    /// of `sqrt(v)`, and the correctly rounded `fl(sqrt(v))` within `u fl(sqrt(v))` of
    /// `sqrt(v)`; both computed with upward rounding.
    #[inline(always)]
    pub fn sqrt(self) -> Option<Tracked> {
        let (s, e, ok) = rules::sqrt(self.v, self.radius()?);
        ok.then_some(Tracked { v: s, e, k: 0 })
    }
}

/// The rules of the module documentation, shared by [`Tracked`] and [`TrackedLanes`] (one
/// source for the arithmetic that the proofs rest on).
mod rules {
    use super::{down, up, ETA, MAX_DEPTH, U};

    /// The radius of `(v, e, k)`: `fl(e) (1 + 1.01 k u)` rounded up (exactly 0 when `e = 0`),
    /// and whether it is claimed (`v`, `e` finite and `k u <= 1e-3`). Branch-free, so that
    /// the lanes' loop vectorises.
    #[inline(always)]
    pub fn radius(v: f64, e: f64, k: u32) -> (f64, bool) {
        let depth = f64::from(k);
        let r = up(e * up(1.0 + 1.01 * depth * U));
        let exact = e == 0.0;
        let claimed = exact | (e.is_finite() & v.is_finite() & (depth <= MAX_DEPTH));
        (if exact { 0.0 } else { r }, claimed)
    }

    /// `1/X` for `|X - v| <= r`: the value `q = fl(1/v)`, its bound
    /// `r / (|v| (|v| - r)) + u |q| + eta` rounded up, and whether it holds (`|v| > r`, both
    /// finite); see [`Tracked::recip`](super::Tracked::recip).
    #[inline(always)]
    pub fn recip(v: f64, r: f64) -> (f64, f64, bool) {
        let m = v.abs();
        let q = 1.0 / v;
        let spread = up(r / down(m * down(m - r)));
        let e = up(up(spread + up(U * q.abs())) + ETA);
        (q, e, (m > r) & q.is_finite() & e.is_finite())
    }

    /// `sqrt(X)` for `|X - v| <= r`: the value `s = fl(sqrt(v))`, its bound
    /// `r / down(s) + u s + eta` rounded up, and whether it holds (`down(v - r) > 0`, so that
    /// every such `X` is positive, `down(s) > 0`, all finite); see
    /// [`Tracked::sqrt`](super::Tracked::sqrt). `down(s)` is below `sqrt(v)` (correct
    /// rounding is within half an ulp), so `r / down(s)` bounds `r / sqrt(v)`.
    #[inline(always)]
    pub fn sqrt(v: f64, r: f64) -> (f64, f64, bool) {
        let s = v.sqrt();
        let s_low = down(s);
        let e = up(up(up(r / s_low) + up(U * s)) + ETA);
        let ok = (down(v - r) > 0.0) & (s_low > 0.0) & s.is_finite() & e.is_finite();
        (s, e, ok)
    }

    /// The bound of `v = fl(x +- y)`: `ex + ey + u |v| + eta`.
    #[inline(always)]
    pub fn sum_bound(ex: f64, ey: f64, v: f64) -> f64 {
        ex + ey + (U * v.abs() + ETA)
    }

    /// The bound of `v = fl(x y)`: `|vx| ey + ex |vy| + ex ey + u |v| + 3 eta`, computed as
    /// `(|vx| + ex) ey + ex |vy| + (u |v| + 3 eta)` (one product fewer; at most 4 roundings
    /// on any path; three products of bounds and the value's own rounding may each lose up
    /// to `eta / 2` below the normal range: `3 eta` covers them).
    #[inline(always)]
    pub fn product_bound(vx: f64, ex: f64, vy: f64, ey: f64, v: f64) -> f64 {
        (vx.abs() + ex) * ey + ex * vy.abs() + (U * v.abs() + 3.0 * ETA)
    }

    /// The depth of a sum's bound: its inputs' plus 3 roundings.
    #[inline(always)]
    pub fn sum_depth(kx: u32, ky: u32) -> u32 {
        kx.max(ky).saturating_add(3)
    }

    /// The depth of a product's bound: its inputs' plus 5 roundings.
    #[inline(always)]
    pub fn product_depth(kx: u32, ky: u32) -> u32 {
        kx.max(ky).saturating_add(5)
    }
}

impl std::ops::Add for Tracked {
    type Output = Tracked;
    #[inline(always)]
    fn add(self, o: Tracked) -> Tracked {
        let v = self.v + o.v;
        Tracked {
            v,
            e: rules::sum_bound(self.e, o.e, v),
            k: rules::sum_depth(self.k, o.k),
        }
    }
}

impl std::ops::Sub for Tracked {
    type Output = Tracked;
    #[inline(always)]
    fn sub(self, o: Tracked) -> Tracked {
        let v = self.v - o.v;
        Tracked {
            v,
            e: rules::sum_bound(self.e, o.e, v),
            k: rules::sum_depth(self.k, o.k),
        }
    }
}

impl std::ops::Mul for Tracked {
    type Output = Tracked;
    #[inline(always)]
    fn mul(self, o: Tracked) -> Tracked {
        let v = self.v * o.v;
        Tracked {
            v,
            e: rules::product_bound(self.v, self.e, o.v, o.e, v),
            k: rules::product_depth(self.k, o.k),
        }
    }
}

impl std::ops::Neg for Tracked {
    type Output = Tracked;
    #[inline(always)]
    fn neg(self) -> Tracked {
        Tracked { v: -self.v, ..self }
    }
}

/// `L` independent [`Tracked`] values operated on together, stored by component (all values,
/// all bounds, all depths), so that each operation is a loop over the lanes that the compiler
/// vectorises.
///
/// Every lane follows exactly the rules of [`Tracked`] (the same functions compute them), so
/// [`TrackedLanes::lane`] is bit for bit the [`Tracked`] that the scalar program would give,
/// with the same guarantee. The float filter uses it for the real roots of `R`: the per-root
/// work is a long chain of dependent operations, and running the chains of all the roots side
/// by side keeps the processor busy where one chain would wait on each result.
///
/// ```
/// use resultant_toolkit::interval::{Tracked, TrackedLanes};
/// let x = TrackedLanes::from_lanes([Tracked::exact(0.1), Tracked::exact(3.0)]);
/// let y = x * x - TrackedLanes::splat(Tracked::exact(1.0));
/// assert_eq!(y.lane(1), Tracked::exact(3.0) * Tracked::exact(3.0) - Tracked::exact(1.0));
/// assert_eq!(y.lane(1).sign(), Some(1));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackedLanes<const L: usize> {
    v: [f64; L],
    e: [f64; L],
    k: [u32; L],
}

impl<const L: usize> TrackedLanes<L> {
    /// The same value in every lane.
    #[inline(always)]
    pub fn splat(t: Tracked) -> Self {
        TrackedLanes {
            v: [t.v; L],
            e: [t.e; L],
            k: [t.k; L],
        }
    }

    /// The lanes `t[0], ..., t[L - 1]`.
    #[inline(always)]
    pub fn from_lanes(t: [Tracked; L]) -> Self {
        TrackedLanes {
            v: t.map(|x| x.v),
            e: t.map(|x| x.e),
            k: t.map(|x| x.k),
        }
    }

    /// Lane `i` as a [`Tracked`] value. Panics if `i >= L`.
    #[inline(always)]
    pub fn lane(&self, i: usize) -> Tracked {
        Tracked {
            v: self.v[i],
            e: self.e[i],
            k: self.k[i],
        }
    }

    /// Every lane's radius (as [`Tracked::radius`]), or `None` when some lane claims none.
    #[inline(always)]
    pub fn radii(&self) -> Option<[f64; L]> {
        let mut r = [0.0; L];
        let mut claimed = true;
        for (i, ri) in r.iter_mut().enumerate() {
            let (radius, c) = rules::radius(self.v[i], self.e[i], self.k[i]);
            *ri = radius;
            claimed &= c;
        }
        claimed.then_some(r)
    }

    /// Every lane's certified sign (as [`Tracked::sign`]), or `None` when some lane's is
    /// undecided.
    #[inline(always)]
    pub fn signs(&self) -> Option<[i8; L]> {
        let r = self.radii()?;
        let mut out = [0i8; L];
        let mut decided = true;
        for i in 0..L {
            let (pos, neg) = (self.v[i] > r[i], self.v[i] < -r[i]);
            out[i] = i8::from(pos) - i8::from(neg);
            decided &= pos | neg;
        }
        decided.then_some(out)
    }

    /// Every lane's enclosure (as [`Tracked::enclosure`]), or `None` when some lane claims
    /// no bound.
    #[inline(always)]
    pub fn enclosures(&self) -> Option<[Interval; L]> {
        let r = self.radii()?;
        let mut out = [Interval::point(0.0); L];
        for (i, o) in out.iter_mut().enumerate() {
            let (v, exact) = (self.v[i], r[i] == 0.0);
            *o = Interval {
                lo: if exact { v } else { down(v - r[i]) },
                hi: if exact { v } else { up(v + r[i]) },
            };
        }
        Some(out)
    }

    /// `1/x` in every lane (as [`Tracked::recip`]), or `None` when some divisor's sign is
    /// not certified.
    #[inline(always)]
    pub fn recip(&self) -> Option<Self> {
        let r = self.radii()?;
        let mut out = *self;
        let mut ok = true;
        for (i, &ri) in r.iter().enumerate() {
            let (q, e, oki) = rules::recip(self.v[i], ri);
            out.v[i] = q;
            out.e[i] = e;
            out.k[i] = 0;
            ok &= oki;
        }
        ok.then_some(out)
    }

    /// `sqrt(x)` in every lane (as [`Tracked::sqrt`]), or `None` when some lane is not
    /// certified positive.
    #[inline(always)]
    pub fn sqrt(&self) -> Option<Self> {
        let r = self.radii()?;
        let mut out = *self;
        let mut ok = true;
        for (i, &ri) in r.iter().enumerate() {
            let (s, e, oki) = rules::sqrt(self.v[i], ri);
            out.v[i] = s;
            out.e[i] = e;
            out.k[i] = 0;
            ok &= oki;
        }
        ok.then_some(out)
    }

    /// Horner's rule `(..(c_n y + c_(n-1)) y + ..) y + c_0` on scalar coefficients (lowest
    /// degree first, at least one), at the lanes' points; the same operations as the scalar
    /// rule in each lane.
    #[inline(always)]
    pub fn horner(c: &[Tracked], y: Self) -> Self {
        let (last, rest) = c.split_last().expect("at least one coefficient");
        let mut acc = TrackedLanes::splat(*last);
        for &ck in rest.iter().rev() {
            acc = acc * y + TrackedLanes::splat(ck);
        }
        acc
    }
}

impl<const L: usize> TrackedLanes<L> {
    /// A sum or difference in every lane: the value by `value`, the bound and depth by the
    /// sum rules (the same for both).
    #[inline(always)]
    fn sum_with(self, o: Self, value: impl Fn(f64, f64) -> f64) -> Self {
        let mut out = self;
        for i in 0..L {
            out.v[i] = value(self.v[i], o.v[i]);
            out.e[i] = rules::sum_bound(self.e[i], o.e[i], out.v[i]);
            out.k[i] = rules::sum_depth(self.k[i], o.k[i]);
        }
        out
    }
}

impl<const L: usize> std::ops::Add for TrackedLanes<L> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        self.sum_with(o, |x, y| x + y)
    }
}

impl<const L: usize> std::ops::Sub for TrackedLanes<L> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        self.sum_with(o, |x, y| x - y)
    }
}

impl<const L: usize> std::ops::Mul for TrackedLanes<L> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        let mut out = self;
        for i in 0..L {
            out.v[i] = self.v[i] * o.v[i];
            out.e[i] = rules::product_bound(self.v[i], self.e[i], o.v[i], o.e[i], out.v[i]);
            out.k[i] = rules::product_depth(self.k[i], o.k[i]);
        }
        out
    }
}

/// Every lane times the same scalar.
impl<const L: usize> std::ops::Mul<Tracked> for TrackedLanes<L> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Tracked) -> Self {
        self * TrackedLanes::splat(o)
    }
}

impl<const L: usize> std::ops::Neg for TrackedLanes<L> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        TrackedLanes {
            v: self.v.map(|x| -x),
            ..self
        }
    }
}

impl std::fmt::Display for Tracked {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.radius() {
            Some(r) => write!(f, "{:e} +- {:e}", self.v, r),
            None => write!(f, "{:e} +- unbounded", self.v),
        }
    }
}

/// The ring operations of a straight-line program over doubles, on [`Tracked`] values (the
/// certified quantities) and on plain `f64` (the uncertified starting points): a program
/// written once over it (the float filter's polynomial products and circle quartic,
/// `gyrostat::fast`) computes, on tracked values, exactly the doubles it computes on plain
/// ones (the tracked value is the plain `f64` result, its bound rides along).
pub(crate) trait FloatRing:
    Copy
    + std::ops::Add<Output = Self>
    + std::ops::Sub<Output = Self>
    + std::ops::Mul<Output = Self>
    + std::ops::Neg<Output = Self>
{
    /// An exact constant.
    fn constant(x: f64) -> Self;
    /// `2 x` (exact).
    fn twice(self) -> Self;
    /// `1 / x`, or `None` when `x` may vanish (tracked: no certified sign; plain: `x = 0`).
    fn inverse(self) -> Option<Self>;
}

impl FloatRing for Tracked {
    fn constant(x: f64) -> Self {
        Tracked::exact(x)
    }
    fn twice(self) -> Self {
        self.double()
    }
    fn inverse(self) -> Option<Self> {
        self.recip()
    }
}

impl FloatRing for f64 {
    fn constant(x: f64) -> Self {
        x
    }
    fn twice(self) -> Self {
        2.0 * self
    }
    fn inverse(self) -> Option<Self> {
        let q = 1.0 / self;
        (self != 0.0 && q.is_finite()).then_some(q)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::traits::Abs;
    use crate::exact::{f64_exact, Rational};
    use rand::{Rng, SeedableRng};

    /// A value with the exact rational it stands for.
    #[derive(Clone)]
    struct Both(Tracked, Rational);

    fn check(b: &Both) {
        if let Some(r) = b.0.radius() {
            let err = (f64_exact(b.0.value()).unwrap() - &b.1).abs();
            assert!(
                err <= f64_exact(r).unwrap(),
                "error {err} beyond radius {r:e} (value {:e})",
                b.0.value()
            );
        }
    }

    fn combine(rng: &mut impl Rng, x: &Both, y: &Both) -> Both {
        match rng.random_range(0..3) {
            0 => Both(x.0 + y.0, &x.1 + &y.1),
            1 => Both(x.0 - y.0, &x.1 - &y.1),
            _ => Both(x.0 * y.0, &x.1 * &y.1),
        }
    }

    #[test]
    fn random_programs_stay_within_the_bound() {
        // random straight-line programs over inputs with heavy cancellation: near-equal
        // values, rationals that are not doubles, and exact zeros
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(17);
        for _ in 0..3000 {
            let mut pool: Vec<Both> = Vec::new();
            for _ in 0..6 {
                let kind = rng.random_range(0..4);
                let b = match kind {
                    0 => {
                        let x: f64 = rng.random_range(-2.0..2.0);
                        Both(Tracked::exact(x), f64_exact(x).unwrap())
                    }
                    1 => {
                        let q = Rational::from_signeds(
                            rng.random_range(-1000i64..1000),
                            rng.random_range(1i64..999),
                        );
                        let t = Tracked::from_interval(Interval::from_rational(&q))
                            .unwrap_or(Tracked::exact(0.0));
                        if t.value() == 0.0 {
                            Both(Tracked::exact(0.0), Rational::from(0u32))
                        } else {
                            Both(t, q)
                        }
                    }
                    2 => {
                        // 1 + tiny: cancels against 1
                        let x = 1.0 + rng.random_range(-1e-12..1e-12);
                        Both(Tracked::exact(x), f64_exact(x).unwrap())
                    }
                    _ => Both(Tracked::exact(1.0), Rational::from(1u32)),
                };
                pool.push(b);
            }
            for _ in 0..14 {
                let i = rng.random_range(0..pool.len());
                let j = rng.random_range(0..pool.len());
                let c = combine(&mut rng, &pool[i], &pool[j]);
                check(&c);
                pool.push(c);
            }
        }
    }

    #[test]
    fn branch_free_steps_pass_the_next_double() {
        let mut x = 1.2345e-300f64;
        let mut probes = vec![
            0.0,
            -0.0,
            5e-324,
            -5e-324,
            2.2250738585072014e-308,
            1.0,
            -1.0,
            2.0,
            -2.0,
            0.5,
            f64::MAX / 4.0,
        ];
        for _ in 0..3000 {
            x *= -1.7320508;
            if x.abs() > 1e300 {
                x = 1.234e-305;
            }
            probes.push(x);
        }
        for p in [f64::INFINITY, f64::NEG_INFINITY, f64::MAX, -f64::MAX] {
            assert_eq!(super::super::up(p), p.next_up());
            assert_eq!(super::super::down(p), p.next_down());
        }
        assert_eq!(super::super::up(f64::NAN), f64::INFINITY);
        assert_eq!(super::super::down(f64::NAN), f64::NEG_INFINITY);
        for p in probes {
            assert!(up(p) >= p.next_up(), "{p:e}");
            assert!(down(p) <= p.next_down(), "{p:e}");
            assert_eq!(super::super::up(p), p.next_up(), "{p:e}");
            assert_eq!(super::super::down(p), p.next_down(), "{p:e}");
        }
    }

    #[test]
    fn cancellation_to_exact_zero_is_never_a_sign() {
        let third = Tracked::from_interval(Interval::ratio(1, 3)).unwrap();
        let z = third * Tracked::exact(3.0) - Tracked::exact(1.0);
        assert_eq!(z.sign(), None);
        let y = Tracked::exact(0.1) * Tracked::exact(0.1) - Tracked::exact(0.1 * 0.1);
        // 0.1*0.1 in doubles differs from the exact square: the bound must cover it
        let exact =
            f64_exact(0.1).unwrap() * f64_exact(0.1).unwrap() - f64_exact(0.1 * 0.1).unwrap();
        assert!(
            (f64_exact(y.value()).unwrap() - exact).abs()
                <= f64_exact(y.radius().unwrap()).unwrap()
        );
    }

    #[test]
    fn underflow_is_covered_and_overflow_refused() {
        // 1e-200^2 underflows to 0: the radius still covers the exact 1e-400
        let tiny = Tracked::exact(1e-200);
        let sq = tiny * tiny;
        assert_eq!(sq.value(), 0.0);
        assert!(sq.radius().unwrap() > 0.0);
        let exact = f64_exact(1e-200).unwrap() * f64_exact(1e-200).unwrap();
        assert!(exact <= f64_exact(sq.radius().unwrap()).unwrap());
        let huge = Tracked::exact(1e200);
        assert_eq!((huge * huge).radius(), None);
        assert_eq!((huge * huge * Tracked::exact(0.0)).radius(), None);
        assert_eq!(Tracked::exact(f64::NAN).radius(), None);
    }

    #[test]
    fn products_below_the_normal_range_are_covered() {
        // the value's product and the bound's products all underflow
        for (lo, hi) in [
            (1e-170, 1.000001e-170),
            (-3e-162, -2.9e-162),
            (7e-155, 7.5e-155),
        ] {
            let x = Tracked::from_interval(Interval::new(lo, hi).unwrap()).unwrap();
            let y = x * x * Tracked::exact(3.0) + x * x;
            let r = f64_exact(y.radius().unwrap()).unwrap();
            let v = f64_exact(y.value()).unwrap();
            for end in [lo, hi] {
                let e = f64_exact(end).unwrap();
                let exact = &e * &e * Rational::from(4u32);
                assert!((&v - exact).abs() <= r, "{lo:e}..{hi:e}");
            }
        }
    }

    #[test]
    fn reciprocal_encloses_the_exact_reciprocal() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for _ in 0..2000 {
            let q = Rational::from_signeds(
                rng.random_range(1i64..10_000),
                rng.random_range(1i64..10_000),
            );
            let t = Tracked::from_interval(Interval::from_rational(&q)).unwrap();
            let s = t * t - Tracked::exact(0.5);
            let exact = &q * &q - Rational::from_signeds(1, 2);
            if let Some(r) = s.recip() {
                check(&Both(r, Rational::from(1u32) / &exact));
                // and it composes
                check(&Both(
                    r * t + Tracked::exact(1.0),
                    Rational::from(1u32) / &exact * &q + Rational::from(1u32),
                ));
            }
        }
        assert_eq!(Tracked::exact(0.0).recip(), None);
    }

    #[test]
    fn lanes_are_the_scalar_programs_bit_for_bit() {
        // random programs run once on four lanes and once per lane on scalars: every lane
        // must be the scalar result exactly (value, bound and depth), so the lanes inherit
        // the scalar guarantee checked above
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(29);
        for _ in 0..500 {
            let mut scalar: Vec<[Tracked; 4]> = Vec::new();
            let mut lanes: Vec<TrackedLanes<4>> = Vec::new();
            for _ in 0..4 {
                let t: [Tracked; 4] = [0; 4].map(|_| {
                    let x: f64 = rng.random_range(-3.0..3.0);
                    Tracked::from_interval(Interval::new(x, x + 1e-13).unwrap()).unwrap()
                });
                scalar.push(t);
                lanes.push(TrackedLanes::from_lanes(t));
            }
            let c: Vec<Tracked> = (0..5)
                .map(|_| Tracked::from_interval(Interval::ratio(rng.random_range(-9..9), 7)))
                .map(Option::unwrap)
                .collect();
            for _ in 0..12 {
                let (i, j) = (
                    rng.random_range(0..scalar.len()),
                    rng.random_range(0..scalar.len()),
                );
                let op = rng.random_range(0..6);
                let s: [Tracked; 4] = std::array::from_fn(|l| {
                    let (x, y) = (scalar[i][l], scalar[j][l]);
                    match op {
                        0 => x + y,
                        1 => x - y,
                        2 => x * y,
                        3 => x * c[0],
                        4 => -x,
                        _ => c[4] * x + c[3],
                    }
                });
                let (x, y) = (lanes[i], lanes[j]);
                let v = match op {
                    0 => x + y,
                    1 => x - y,
                    2 => x * y,
                    3 => x * c[0],
                    4 => -x,
                    _ => TrackedLanes::horner(&c[3..], x),
                };
                for (l, want) in s.iter().enumerate() {
                    assert_eq!(v.lane(l), *want, "op {op}, lane {l}");
                }
                // radii, signs and reciprocals: each lane as the scalar, `None` when any is
                let all = |f: &dyn Fn(&Tracked) -> bool| s.iter().all(f);
                let radii: Option<Vec<f64>> = s.iter().map(Tracked::radius).collect();
                assert_eq!(v.radii().map(|r| r.to_vec()), radii);
                let signs: Option<Vec<i8>> = s.iter().map(Tracked::sign).collect();
                assert_eq!(v.signs().map(|r| r.to_vec()), signs);
                match v.recip() {
                    Some(r) => {
                        for (l, x) in s.iter().enumerate() {
                            assert_eq!(Some(r.lane(l)), x.recip(), "recip, lane {l}");
                        }
                    }
                    None => assert!(!all(&|x| x.recip().is_some())),
                }
                let enclosures: Option<Vec<Interval>> = s.iter().map(Tracked::enclosure).collect();
                assert_eq!(v.enclosures().map(|e| e.to_vec()), enclosures);
                match v.sqrt() {
                    Some(r) => {
                        for (l, x) in s.iter().enumerate() {
                            assert_eq!(Some(r.lane(l)), x.sqrt(), "sqrt, lane {l}");
                        }
                    }
                    None => assert!(!all(&|x| x.sqrt().is_some())),
                }
                scalar.push(s);
                lanes.push(v);
            }
        }
        assert_eq!(
            TrackedLanes::<3>::splat(Tracked::exact(2.5)).lane(2),
            Tracked::exact(2.5)
        );
    }

    #[test]
    fn square_root_encloses_the_exact_square_root() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(31);
        for _ in 0..2000 {
            let q = Rational::from_signeds(
                rng.random_range(1000i64..100_000),
                rng.random_range(1i64..1000),
            );
            let t = Tracked::from_interval(Interval::from_rational(&q)).unwrap();
            // cancellation first, so the radius is not negligible
            let x = t * t - Tracked::exact(0.25);
            let exact = &q * &q - Rational::from_signeds(1, 4);
            let s = x.sqrt().expect("positive");
            let (v, r) = (s.value(), s.radius().unwrap());
            // the exact ends v -+ r (as rationals): sqrt(exact) must lie between them
            let (ve, re) = (f64_exact(v).unwrap(), f64_exact(r).unwrap());
            let (lo, hi) = (&ve - &re, &ve + &re);
            assert!(
                lo > 0u32 && &lo * &lo <= exact,
                "{q}: sqrt below {v} - {r:e}"
            );
            assert!(&hi * &hi >= exact, "{q}: sqrt above {v} + {r:e}");
        }
        // wide arguments: the bound holds for every X within the radius, both ends included
        for _ in 0..2000 {
            let lo = Rational::from_signeds(rng.random_range(1i64..10_000), 1000);
            let hi = &lo + Rational::from_signeds(rng.random_range(1i64..10_000), 997);
            let iv = Interval::from_rational(&lo).hull(&Interval::from_rational(&hi));
            let x = Tracked::from_interval(iv).unwrap();
            let Some(s) = x.sqrt() else {
                continue;
            };
            let (v, r) = (s.value(), s.radius().unwrap());
            let (ve, re) = (f64_exact(v).unwrap(), f64_exact(r).unwrap());
            let (slo, shi) = (&ve - &re, &ve + &re);
            assert!(
                slo <= 0u32 || &slo * &slo <= lo,
                "sqrt of [{lo}, {hi}]: low end"
            );
            assert!(&shi * &shi >= hi, "sqrt of [{lo}, {hi}]: high end");
        }
        assert_eq!(Tracked::exact(4.0).sqrt().unwrap().value(), 2.0);
        assert_eq!(Tracked::exact(0.0).sqrt(), None);
        let around_zero = Tracked::from_interval(Interval::new(-1e-300, 1e-300).unwrap());
        assert_eq!(around_zero.unwrap().sqrt(), None);
    }

    #[test]
    fn intervals_round_trip_and_infinite_ones_are_refused() {
        assert!(Tracked::from_interval(Interval::ENTIRE).is_none());
        for (lo, hi) in [
            (-1e-300, 1e-300),
            (1.0, 1.1),
            (1.0, 1.0 + 1e-12),
            (-3.0, -2.0),
        ] {
            let t = Tracked::from_interval(Interval::new(lo, hi).unwrap()).unwrap();
            assert!(t.to_interval().contains(lo) && t.to_interval().contains(hi));
        }
        let z = Tracked::from_interval(Interval::new(-1.0, 2.0).unwrap()).unwrap();
        assert_eq!(z.sign(), None);
        assert_eq!(z.recip(), None);
    }
}

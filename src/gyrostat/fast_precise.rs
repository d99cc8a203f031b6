//! The float filter's middle tier: the filter's orientations again, every quantity as a
//! double-double enclosure ([`Dd`], relative width about `1e-30` for well-conditioned roots),
//! so that 15 to about 28 significant digits are certified without the exact path.
//!
//! The proof, step by step (`docs/filter.md`, "The double-double tier"):
//!
//! 1. The exact inputs become [`Dd`] enclosures (exact when they are doubles, as `float53`
//!    inputs are; else the nearest double-double with its rounding bound), `J21`, `J32` by
//!    rigorous dd division, and `F1`, `F2`, the first subresultant `s11 x + s10` and
//!    `R = s10^2 - s11 (B1 C2 - B2 C1)` are built with the formulas of the filter
//!    (`fast.rs`), on enclosures: each coefficient of `R` encloses the exact coefficient.
//! 2. Each real root of `R` is already isolated by the filter: its interval `I` (the
//!    [`FloatOrientation::y`] of the filter's list) holds exactly one root of every polynomial
//!    of the filter's coefficient box, so exactly one root `y*` of the exact `R`, and it is
//!    simple. Newton's iteration in double-double (not trusted) from the middle of `I` gives
//!    `y~`; two exact double-double points `y~ -+ delta` (clamped to `I`) at which the
//!    enclosures of `R` have certified opposite signs bracket a root of the exact `R`, which
//!    can only be `y*`. Else `delta` grows, and after three tries the tier declines
//!    ([`FilterFailure::Undecided`]): the caller runs the exact path.
//! 3. The back-substitution of the filter (`x = -s10/s11`, `gamma`, `alpha`,
//!    `beta = gamma x alpha`, `k`, the quaternion by Shepperd's method with `w >= 0`) runs on
//!    the enclosure of `y*`; every divisor and the quaternion's pivot and `w` need certified
//!    signs (else the tier declines). Which pointing each root realises is the filter's
//!    (already certified).
//!
//! The arithmetic runs compiled for FMA and AVX2 when the processor has them (checked at run
//! time): [`f64::mul_add`] is correctly rounded either way, so both copies compute the same
//! doubles bit for bit.

#![allow(clippy::needless_range_loop)] // lane loops read best with the lane index

use super::fast::{filtered_orientations, FilterFailure, FloatOrientation};
use super::input::Problem;
use super::solve::Realises;
use crate::exact::Rational;
use crate::interval::{dd_two_prod as two_prod, dd_two_sum as two_sum, Dd, Interval};

/// One orientation from the double-double tier, every quantity as a [`Dd`] enclosure.
///
/// Guarantee: the exact equilibrium (for the exact rational inputs) lies inside every
/// enclosure. The orientations are those of [`filtered_orientations`], in the same order
/// (increasing `y`), with the same `realises`; each enclosure lies within the corresponding
/// `f64` one up to rounding (both contain the same exact value). Typical relative widths:
/// `1e-31 .. 1e-28` for well-conditioned roots.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PreciseOrientation {
    /// `b`, the mirror, or both (`a_beta = 0`).
    pub realises: Realises,
    /// `y = gamma2/gamma1`, a root of `R`.
    pub y: Dd,
    /// `x = alpha2/alpha3`.
    pub x: Dd,
    /// `alpha` in body coordinates.
    pub alpha: [Dd; 3],
    /// `beta = gamma x alpha`.
    pub beta: [Dd; 3],
    /// `gamma`.
    pub gamma: [Dd; 3],
    /// The gyrostatic moment `k = -(alpha.J.beta) alpha + k_beta beta - 4 (gamma.J.beta) gamma`.
    pub k: [Dd; 3],
    /// Unit quaternion `(w, x, y, z)`, scalar first, orbital -> body, `w >= 0`.
    pub quaternion: [Dd; 4],
}

/// A quantity that is not enclosed (an input beyond the dd range, an overflow).
const UNBOUNDED: FilterFailure = FilterFailure::Undecided("a double-double bound");

/// An exact input as a [`Dd`] enclosure, or the tier declines.
fn dd(q: &Rational) -> Result<Dd, FilterFailure> {
    Dd::from_rational(q).ok_or(UNBOUNDED)
}

/// `N` independent enclosures side by side (the real roots of `R`, as in the filter's
/// lanes): every operation is a loop over the lanes, so the dependent chains of different
/// roots overlap in the processor (and the compiler may vectorise them).
#[derive(Clone, Copy)]
struct Lanes<const N: usize>([Dd; N]);

impl<const N: usize> Lanes<N> {
    #[inline(always)]
    fn splat(x: Dd) -> Self {
        Lanes([x; N])
    }
    #[inline(always)]
    fn horner(c: &[Dd], y: Self) -> Self {
        let mut acc = Lanes::splat(*c.last().unwrap_or(&Dd::ZERO));
        for k in (0..c.len().saturating_sub(1)).rev() {
            acc = acc * y + Lanes::splat(c[k]);
        }
        acc
    }
    /// `num / den` lane by lane, each divisor's sign certified (else the tier declines).
    #[inline(always)]
    fn div(self, den: Self, what: &'static str) -> Result<Self, FilterFailure> {
        let mut out = [Dd::ZERO; N];
        for l in 0..N {
            out[l] = self.0[l]
                .checked_div(den.0[l])
                .ok_or(FilterFailure::Undecided(what))?;
        }
        Ok(Lanes(out))
    }
    #[inline(always)]
    fn scale(self, c: f64) -> Self {
        self * Lanes::splat(Dd::exact(c))
    }
}

macro_rules! lane_op {
    ($tr:ident, $f:ident) => {
        impl<const N: usize> std::ops::$tr for Lanes<N> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                let mut out = [Dd::ZERO; N];
                for l in 0..N {
                    out[l] = std::ops::$tr::$f(self.0[l], o.0[l]);
                }
                Lanes(out)
            }
        }
    };
}
lane_op!(Add, add);
lane_op!(Sub, sub);
lane_op!(Mul, mul);

impl<const N: usize> std::ops::Neg for Lanes<N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Lanes(self.0.map(|x| -x))
    }
}

/// The instance in double-double: `J`, `a`, `b`, `J21`, `J32`, `k_beta`.
struct DdImage {
    j: [Dd; 3],
    a: [Dd; 3],
    b: [Dd; 3],
    j21: Dd,
    j32: Dd,
    k_beta: Dd,
}

impl DdImage {
    fn of(p: &Problem, k_beta: &Rational) -> Result<DdImage, FilterFailure> {
        let three = |v: &[Rational; 3]| -> Result<[Dd; 3], FilterFailure> {
            Ok([dd(&v[0])?, dd(&v[1])?, dd(&v[2])?])
        };
        let j = three(p.moments())?;
        let d31 = j[2] - j[0];
        Ok(DdImage {
            j,
            a: three(p.a())?,
            b: three(p.b())?,
            j21: (j[1] - j[0]).checked_div(d31).ok_or(UNBOUNDED)?,
            j32: (j[2] - j[1]).checked_div(d31).ok_or(UNBOUNDED)?,
            k_beta: dd(k_beta)?,
        })
    }
}

/// The product of two polynomials (lowest degree first).
#[inline(always)]
fn pmul<const A: usize, const B: usize, const C: usize>(x: &[Dd; A], y: &[Dd; B]) -> [Dd; C] {
    let mut out = [Dd::ZERO; C];
    for i in 0..A {
        for j in 0..B {
            out[i + j] = out[i + j] + x[i] * y[j];
        }
    }
    out
}

/// `(s11, s10, R)` on enclosures: the formulas of the filter's `TrackedSystem` (the
/// coefficients of `F1 = A1 x^2 + B1 x + C1`, `F2 = A2 x^2 + B2 x + C2` from
/// `ReducedSystem::new`, then `s11 = A1 B2 - A2 B1`, `s10 = A1 C2 - A2 C1`,
/// `R = s10^2 - s11 (B1 C2 - B2 C1)`).
#[inline(always)]
fn system(f: &DdImage) -> ([Dd; 5], [Dd; 5], [Dd; 9]) {
    let [a1, a2, a3] = f.a;
    let [aa, _, ag] = f.b;
    let (j21, j32) = (f.j21, f.j32);
    let (ag2, aa2) = (ag.sqr(), aa.sqr());
    let c1 = [ag2 - a1.sqr(), -(a1 * a2).double(), ag2 - a2.sqr()];
    let b1 = [(a3 * j21 * a1).double(), (a3 * j21 * a2).double()]; // times y
    let alpha = j21.sqr() * (ag2 - a3.sqr()); // A1 = alpha y^2
    let c2 = aa2 - a3.sqr();
    let b2 = [-(a3 * a2).double(), (a3 * a1 * j32).double()];
    let a2p = [
        aa2 - a2.sqr(),
        (a1 * a2 * j32).double(),
        (aa2 - a1.sqr()) * j32.sqr(),
    ];
    let q: [Dd; 4] = pmul(&a2p, &b1);
    let s11 = [
        Dd::ZERO,
        -q[0],
        alpha * b2[0] - q[1],
        alpha * b2[1] - q[2],
        -q[3],
    ];
    let w: [Dd; 5] = pmul(&a2p, &c1);
    let s10 = [-w[0], -w[1], alpha * c2 - w[2], -w[3], -w[4]];
    let u: [Dd; 4] = pmul(&b2, &c1);
    let t = [-u[0], c2 * b1[0] - u[1], c2 * b1[1] - u[2], -u[3]];
    let sq: [Dd; 9] = pmul(&s10, &s10);
    let st: [Dd; 7] = pmul(&[s11[1], s11[2], s11[3], s11[4]], &t);
    let mut r = sq;
    for k in 1..8 {
        r[k] = sq[k] - st[k - 1];
    }
    (s11, s10, r)
}

/// `(R(y), R'(y))` at the double-double point `(yh, yl)`, in plain double-double on the
/// coefficients' midpoints (for Newton's iteration: not trusted, so no bounds).
#[inline(always)]
fn value_and_slope(r: &[(f64, f64); 9], (yh, yl): (f64, f64)) -> (f64, f64) {
    let mul = |(ah, al): (f64, f64)| -> (f64, f64) {
        let (p, e) = two_prod(ah, yh);
        let t = e + (ah * yl + al * yh);
        two_sum(p, t)
    };
    let add = |(ah, al): (f64, f64), (bh, bl): (f64, f64)| -> (f64, f64) {
        let (s, e) = two_sum(ah, bh);
        two_sum(s, e + (al + bl))
    };
    let mut v = r[8];
    let mut d = (0.0, 0.0);
    for k in (0..8).rev() {
        d = add(mul(d), v);
        v = add(mul(v), r[k]);
    }
    (v.0 + v.1, d.0 + d.1)
}

/// Newton's iteration on `R` in plain double-double from the middle of `iv` (not trusted:
/// the bracket proves the root); the middle itself if the iterate leaves `iv`.
#[inline(always)]
fn newton(mids: &[(f64, f64); 9], iv: Interval) -> (f64, f64) {
    let mut y = (iv.mid(), 0.0);
    for _ in 0..6 {
        let (v, d) = value_and_slope(mids, y);
        let s = v / d;
        if !s.is_finite() {
            break;
        }
        let (h, e) = two_sum(y.0, -s);
        y = two_sum(h, e + y.1);
        if s.abs() <= y.0.abs() * 2f64.powi(-104) {
            break;
        }
    }
    if iv.lo <= y.0 && y.0 <= iv.hi {
        y
    } else {
        (iv.mid(), 0.0)
    }
}

/// The bracket's first half-width, from the rigorous value `at_y` of `R` at the iterate:
/// `|R(y)|` plus its radius over the slope (`R` is nearly linear that close to a simple
/// root), doubled, plus `2^-104 |y|`; the width of `iv` if that is not finite.
#[inline(always)]
fn first_delta(mids: &[(f64, f64); 9], y: (f64, f64), at_y: Dd, iv: Interval) -> f64 {
    let slope = value_and_slope(mids, y).1.abs();
    let noise = (at_y.hi().abs() + at_y.radius().unwrap_or(f64::INFINITY)) / slope;
    let delta = 2.0 * noise + y.0.abs() * 2f64.powi(-104) + f64::from_bits(1 << 40);
    if delta.is_finite() {
        delta
    } else {
        iv.width()
    }
}

/// The exact dd points `y -+ delta`, each replaced by the end of `iv` where it would leave
/// it: a normalised dd point `p` (`|p.lo|` at most half an ulp of `p.hi`, as `two_sum`
/// leaves it) with `p.hi > iv.lo` is at least the double below `p.hi`, so at least `iv.lo`
/// (and likewise at the upper end).
#[inline(always)]
fn bracket(y: Dd, delta: f64, iv: Interval) -> (Dd, Dd) {
    let lo = y - Dd::exact(delta);
    let hi = y + Dd::exact(delta);
    let lo = if lo.hi() > iv.lo {
        Dd::exact_sum(lo.hi(), lo.lo())
    } else {
        Dd::exact(iv.lo)
    };
    let hi = if hi.hi() < iv.hi {
        Dd::exact_sum(hi.hi(), hi.lo())
    } else {
        Dd::exact(iv.hi)
    };
    (lo, hi)
}

/// The exact root `y*` of `R` in the filter's isolating interval `iv`, enclosed in double
/// double (step 2 of the module documentation), root by root, with up to three brackets.
fn refine_root(r: &[Dd; 9], mids: &[(f64, f64); 9], iv: Interval) -> Result<Dd, FilterFailure> {
    let y = newton(mids, iv);
    let ym = Dd::exact_sum(y.0, y.1);
    let mut delta = first_delta(mids, y, Dd::horner(r, ym), iv);
    for _ in 0..3 {
        let (lo, hi) = bracket(ym, delta, iv);
        let (sl, sh) = (Dd::horner(r, lo).sign(), Dd::horner(r, hi).sign());
        if let (Some(a), Some(b)) = (sl, sh) {
            if a != b {
                return Ok(Dd::between(lo, hi));
            }
        }
        delta *= 64.0;
    }
    Err(FilterFailure::Undecided("a root of R in double-double"))
}

/// The orientations at the enclosed roots `y` (at most `N`; step 3 of the module
/// documentation), appended to `out` (unused lanes repeat the first root and are dropped).
#[inline(always)]
fn reconstruct<const N: usize>(
    f: &DdImage,
    s11: &[Dd; 5],
    s10: &[Dd; 5],
    y: Lanes<N>,
    realises: &[Realises],
    out: &mut Vec<PreciseOrientation>,
) -> Result<(), FilterFailure> {
    let sp = Lanes::<N>::splat;
    let x = -Lanes::horner(s10, y).div(Lanes::horner(s11, y), "s11(y*) (the common root x*)")?;
    let [a1, a2, a3] = f.a.map(sp);
    let xy = x * y;
    let (p, m) = (xy * sp(f.j21), xy * sp(f.j32));
    let d1 = a1 + a2 * y - a3 * p;
    let d2 = a3 + a2 * x - a1 * m;
    let w = [y + p * x, p * m - sp(Dd::exact(1.0)), x + m * y];
    let [aa, _, ag] = f.b.map(sp);
    let g1 = ag.div(d1, "gamma1 (a.(1, y, -J21 x y))")?;
    let gamma = [g1, g1 * y, -(g1 * p)];
    let al3 = aa.div(d2, "alpha3 (a.(-J32 x y, x, 1))")?;
    let alpha = [-(al3 * m), al3 * x, al3];
    let g1_al3 = g1 * al3;
    let beta = [w[0] * g1_al3, w[1] * g1_al3, w[2] * g1_al3];
    let j = f.j.map(sp);
    let jb = [beta[0] * j[0], beta[1] * j[1], beta[2] * j[2]];
    let dot = |u: &[Lanes<N>; 3], v: &[Lanes<N>; 3]| u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    let ka = -dot(&alpha, &jb);
    let kg = dot(&gamma, &jb).scale(-4.0);
    let free = f.k_beta != Dd::ZERO;
    let mut k = [sp(Dd::ZERO); 3];
    for i in 0..3 {
        k[i] = ka * alpha[i] + kg * gamma[i];
        if free {
            k[i] = k[i] + beta[i] * sp(f.k_beta);
        }
    }
    for (l, &realises) in realises.iter().enumerate() {
        let lane = |v: &[Lanes<N>; 3]| [v[0].0[l], v[1].0[l], v[2].0[l]];
        let (al, be, ga) = (lane(&alpha), lane(&beta), lane(&gamma));
        out.push(PreciseOrientation {
            realises,
            y: y.0[l],
            x: x.0[l],
            alpha: al,
            beta: be,
            gamma: ga,
            k: lane(&k),
            quaternion: shepperd(&al, &be, &ga)?,
        });
    }
    Ok(())
}

/// Shepperd's method, as in the filter: the largest of the four candidates
/// `1 +- c00 +- c11 +- c22 = 4 q_m^2` is the pivot, `2 q_m` its certified square root, the
/// other components `pair / (4 q_m)`; then `q -> -q` when `w` is certified negative (the
/// tier declines when the sign of `w` is undecided).
#[inline(always)]
fn shepperd(alpha: &[Dd; 3], beta: &[Dd; 3], gamma: &[Dd; 3]) -> Result<[Dd; 4], FilterFailure> {
    let col = [alpha, beta, gamma];
    let c = |i: usize, j: usize| col[j][i];
    let one = Dd::exact(1.0);
    let (plus, minus) = (one + c(0, 0), one - c(0, 0));
    let (sum, diff) = (c(1, 1) + c(2, 2), c(1, 1) - c(2, 2));
    let sq = [plus + sum, plus - sum, minus + diff, minus - diff];
    let best = (0..4)
        .max_by(|&i, &m| sq[i].hi().total_cmp(&sq[m].hi()))
        .expect("4 candidates");
    let pair = |i: usize| -> Dd {
        let (lo, hi) = (best.min(i), best.max(i));
        match (lo, hi) {
            (0, 1) => c(2, 1) - c(1, 2),
            (0, 2) => c(0, 2) - c(2, 0),
            (0, 3) => c(1, 0) - c(0, 1),
            (1, 2) => c(0, 1) + c(1, 0),
            (1, 3) => c(0, 2) + c(2, 0),
            _ => c(1, 2) + c(2, 1),
        }
    };
    let two_q = sq[best]
        .sqrt()
        .ok_or(FilterFailure::Undecided("quaternion pivot"))?;
    let inv = two_q
        .double()
        .recip()
        .ok_or(FilterFailure::Undecided("quaternion pivot"))?;
    let mut q = [Dd::ZERO; 4];
    for (i, qi) in q.iter_mut().enumerate() {
        *qi = if i == best {
            two_q * 0.5
        } else {
            pair(i) * inv
        };
    }
    match q[0].sign() {
        Some(1) => Ok(q),
        Some(_) => Ok(q.map(|t| -t)),
        None => Err(FilterFailure::Undecided("the sign of the quaternion's w")),
    }
}

/// The roots in `ivs` (at most `N`) refined side by side: Newton's iteration root by root
/// (plain double-double), then the rigorous values of `R` at the iterates and at the two
/// ends of each bracket in lanes; a root whose first bracket fails goes through
/// [`refine_root`] alone (with its wider retries).
#[inline(always)]
fn refine_roots<const N: usize>(
    r: &[Dd; 9],
    mids: &[(f64, f64); 9],
    ivs: &[Interval],
) -> Result<Lanes<N>, FilterFailure> {
    let iv = |l: usize| ivs[if l < ivs.len() { l } else { 0 }];
    let mut ys = [(0.0, 0.0); N];
    for (l, y) in ys.iter_mut().enumerate() {
        *y = newton(mids, iv(l));
    }
    let ym = Lanes(ys.map(|(h, l)| Dd::exact_sum(h, l)));
    let at_y = Lanes::horner(r, ym);
    let (mut lo, mut hi) = ([Dd::ZERO; N], [Dd::ZERO; N]);
    for l in 0..N {
        let delta = first_delta(mids, ys[l], at_y.0[l], iv(l));
        (lo[l], hi[l]) = bracket(ym.0[l], delta, iv(l));
    }
    let (rl, rh) = (Lanes::horner(r, Lanes(lo)), Lanes::horner(r, Lanes(hi)));
    let mut out = [Dd::ZERO; N];
    for l in 0..N {
        out[l] = match (rl.0[l].sign(), rh.0[l].sign()) {
            (Some(a), Some(b)) if a != b => Dd::between(lo[l], hi[l]),
            _ => refine_root(r, mids, iv(l))?,
        };
    }
    Ok(Lanes(out))
}

/// The orientations at the real roots in `group` (at most `N` of them), appended to `out`.
#[inline(always)]
fn group<const N: usize>(
    f: &DdImage,
    sys: &([Dd; 5], [Dd; 5], [Dd; 9]),
    mids: &[(f64, f64); 9],
    group: &[FloatOrientation],
    out: &mut Vec<PreciseOrientation>,
) -> Result<(), FilterFailure> {
    let ivs: Vec<Interval> = group.iter().map(|o| o.y).collect();
    let y = refine_roots::<N>(&sys.2, mids, &ivs)?;
    let realises: Vec<Realises> = group.iter().map(|o| o.realises).collect();
    reconstruct::<N>(f, &sys.0, &sys.1, y, &realises, out)
}

/// The whole tier on one instance (compiled twice, see [`precise_orientations_from`]): the
/// roots in groups of at most 8, each group in the narrowest lanes that hold it.
#[inline(always)]
fn body(
    f: &DdImage,
    filtered: &[FloatOrientation],
) -> Result<Vec<PreciseOrientation>, FilterFailure> {
    let sys = system(f);
    for c in &sys.2 {
        if !c.is_claimed() {
            return Err(UNBOUNDED);
        }
    }
    let mids = sys.2.map(|c| (c.hi(), c.lo()));
    let mut out = Vec::with_capacity(filtered.len());
    for g in filtered.chunks(8) {
        match g.len() {
            1..=2 => group::<2>(f, &sys, &mids, g, &mut out)?,
            3..=4 => group::<4>(f, &sys, &mids, g, &mut out)?,
            5..=6 => group::<6>(f, &sys, &mids, g, &mut out)?,
            _ => group::<8>(f, &sys, &mids, g, &mut out)?,
        }
    }
    Ok(out)
}

/// The filter's orientations of `p` in double-double enclosures, or the reason the tier
/// declined (the caller then runs the exact path).
///
/// `filtered` **must** be the list [`filtered_orientations`]`(p, k_beta)` returned for the
/// same `p` (its `y` intervals are the certified isolating intervals of the real roots of
/// `R` that step 2 of the module documentation relies on, its `realises` the certified
/// pointings); `k_beta` is the free component `k.beta` (exact). The result has the same
/// length and order. Cost: a few microseconds per instance on top of the filter.
///
/// ```
/// use resultant_toolkit::gyrostat::{filtered_orientations, precise_orientations_from, Problem, InputOptions};
/// use resultant_toolkit::exact::{certified_significant_dd, Rational};
/// let p = Problem::from_numbers(["1", "2", "3"].map(Into::into), ["2/7", "3/7", "6/7"].map(Into::into),
///     ["1/9", "4/9", "8/9"].map(Into::into), InputOptions::default()).unwrap();
/// let k_beta = Rational::from(0u32);
/// let fast = filtered_orientations(&p, &k_beta).unwrap();
/// let precise = precise_orientations_from(&p, &k_beta, &fast).unwrap();
/// assert_eq!(precise.len(), fast.len());
/// for o in &precise {
///     assert!(certified_significant_dd(&o.quaternion[0], 15).is_some());
/// }
/// ```
pub fn precise_orientations_from(
    p: &Problem,
    k_beta: &Rational,
    filtered: &[FloatOrientation],
) -> Result<Vec<PreciseOrientation>, FilterFailure> {
    let f = DdImage::of(p, k_beta)?;
    #[cfg(target_arch = "x86_64")]
    {
        #[target_feature(enable = "avx2,fma")]
        unsafe fn fma(
            f: &DdImage,
            filtered: &[FloatOrientation],
        ) -> Result<Vec<PreciseOrientation>, FilterFailure> {
            body(f, filtered)
        }
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            // SAFETY: the processor supports AVX2 and FMA (checked just above)
            return unsafe { fma(&f, filtered) };
        }
    }
    body(&f, filtered)
}

/// [`filtered_orientations`] followed by [`precise_orientations_from`]: every orientation of
/// the float filter in double-double enclosures, or why the filter or the tier declined.
pub fn precise_orientations(
    p: &Problem,
    k_beta: &Rational,
) -> Result<Vec<PreciseOrientation>, FilterFailure> {
    let filtered = filtered_orientations(p, k_beta)?;
    precise_orientations_from(p, k_beta, &filtered)
}

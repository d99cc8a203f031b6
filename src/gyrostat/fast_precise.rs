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
#[derive(Clone, Debug, PartialEq)]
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

/// The exact root `y*` of `R` in the filter's isolating interval `iv`, enclosed in double
/// double (step 2 of the module documentation).
#[inline(always)]
fn refine_root(r: &[Dd; 9], mids: &[(f64, f64); 9], iv: Interval) -> Result<Dd, FilterFailure> {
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
    if !(iv.lo <= y.0 && y.0 <= iv.hi) {
        y = (iv.mid(), 0.0);
    }
    // the bracket's half-width from the rigorous value at y: |R(y)| + its radius over the
    // slope (R is nearly linear that close to a simple root), with room to spare
    let ym = Dd::exact_sum(y.0, y.1);
    let at_y = Dd::horner(r, ym);
    let slope = value_and_slope(mids, y).1.abs();
    let noise = (at_y.hi().abs() + at_y.radius().unwrap_or(f64::INFINITY)) / slope;
    let mut delta = 2.0 * noise + y.0.abs() * 2f64.powi(-104) + f64::from_bits(1 << 40);
    if !delta.is_finite() {
        delta = iv.width();
    }
    for _ in 0..3 {
        // the ends, inside the isolating interval: a normalised dd point p (|p.lo| at most
        // half an ulp of p.hi, as two_sum leaves it) with p.hi > iv.lo is at least the double
        // below p.hi, so at least iv.lo (and likewise at the upper end); else the end itself
        let lo = ym - Dd::exact(delta);
        let hi = ym + Dd::exact(delta);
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

/// `u . v`.
#[inline(always)]
fn dot(u: &[Dd; 3], v: &[Dd; 3]) -> Dd {
    u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
}

/// `num / den`, the divisor's sign certified (else the tier declines with `what`).
#[inline(always)]
fn div(num: Dd, den: Dd, what: &'static str) -> Result<Dd, FilterFailure> {
    num.checked_div(den).ok_or(FilterFailure::Undecided(what))
}

/// The orientation at the enclosed root `y` (step 3 of the module documentation).
#[inline(always)]
fn reconstruct(
    f: &DdImage,
    s11: &[Dd; 5],
    s10: &[Dd; 5],
    y: Dd,
    realises: Realises,
) -> Result<PreciseOrientation, FilterFailure> {
    let x = -div(
        Dd::horner(s10, y),
        Dd::horner(s11, y),
        "s11(y*) (the common root x*)",
    )?;
    let [a1, a2, a3] = f.a;
    let xy = x * y;
    let (p, m) = (xy * f.j21, xy * f.j32);
    let d1 = a1 + a2 * y - a3 * p;
    let d2 = a3 + a2 * x - a1 * m;
    let w = [y + p * x, p * m - Dd::exact(1.0), x + m * y];
    let [aa, _, ag] = f.b;
    let g1 = div(ag, d1, "gamma1 (a.(1, y, -J21 x y))")?;
    let gamma = [g1, g1 * y, -(g1 * p)];
    let al3 = div(aa, d2, "alpha3 (a.(-J32 x y, x, 1))")?;
    let alpha = [-(al3 * m), al3 * x, al3];
    let g1_al3 = g1 * al3;
    let beta = [w[0] * g1_al3, w[1] * g1_al3, w[2] * g1_al3];
    let j = &f.j;
    let jb = [beta[0] * j[0], beta[1] * j[1], beta[2] * j[2]];
    let ka = -dot(&alpha, &jb);
    let kg = dot(&gamma, &jb) * -4.0;
    let free = f.k_beta != Dd::ZERO;
    let k = [0, 1, 2].map(|i| {
        let v = ka * alpha[i] + kg * gamma[i];
        if free {
            v + beta[i] * f.k_beta
        } else {
            v
        }
    });
    let quaternion = shepperd(&alpha, &beta, &gamma)?;
    Ok(PreciseOrientation {
        realises,
        y,
        x,
        alpha,
        beta,
        gamma,
        k,
        quaternion,
    })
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

/// The whole tier on one instance (compiled twice, see [`precise_orientations_from`]).
#[inline(always)]
fn body(
    f: &DdImage,
    filtered: &[FloatOrientation],
) -> Result<Vec<PreciseOrientation>, FilterFailure> {
    let (s11, s10, r) = system(f);
    for c in &r {
        if !c.is_claimed() {
            return Err(UNBOUNDED);
        }
    }
    let mids = r.map(|c| (c.hi(), c.lo()));
    let mut out = Vec::with_capacity(filtered.len());
    for o in filtered {
        let y = refine_root(&r, &mids, o.y)?;
        out.push(reconstruct(f, &s11, &s10, y, o.realises)?);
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
///     assert!(certified_significant_dd(&o.quaternion[0], 25).is_some());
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

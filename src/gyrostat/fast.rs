//! The float filter: certified counts and orientations at `f64` speed, with an exact fallback.
//!
//! Everything here is a **proof in `f64` arithmetic with rigorous error bounds** or an honest
//! refusal:
//!
//! 1. The exact inputs (`J`, `a`, `b`; `J21`, `J32` on the enclosures of `J`) become
//!    [`Tracked`] values: a double and a bound on its distance to the exact value (zero when
//!    the input is a double).
//! 2. `F1`, `F2` are built on tracked values (the formulas of
//!    [`ReducedSystem::new`](super::ReducedSystem::new)), in fixed-size arrays, and
//!    `R = Res_x(F1, F2)` from the fraction-free closed form for two quadratics,
//!    `R = (A1 C2 - A2 C1)^2 - (A1 B2 - A2 B1)(B1 C2 - B2 C1)`: no rational normalisation at
//!    all, and every coefficient of `R` comes with a rigorous radius.
//! 3. All roots of that coefficient box are certified by Aberth approximations and
//!    Weierstrass/Gerschgorin inclusion discs ([`certify_roots_midrad_from`]): the exact
//!    number of real roots, each in an interval that holds no other root. The iteration starts
//!    at the closed-form roots ([`quartic_roots`]) of the circle quartics `g_b`, `g_b'`, mapped
//!    to `y` (`R = c Q_b Q_b'` for unit inputs, so these are `R`'s roots up to rounding, and
//!    one sweep finishes them). The counts use the discs themselves and tighten them
//!    ([`tighten_real_roots`]) only when a sign at a root is undecided; the orientations
//!    always tighten (to a few ulps).
//! 4. At the real roots `y*` -- all of them side by side, in [`TrackedLanes`], compiled for
//!    AVX2 where the processor has it (the same doubles either way) -- the first
//!    subresultant gives `x* = -s10(y*)/s11(y*)` (certified when `s11(y*)` has a certified
//!    sign), then `alpha`, `gamma`, `beta = gamma x alpha`, `k` and the quaternion (its
//!    pivots' square roots and reciprocals certified) on tracked values; `b` versus the mirror
//!    is the product of five certified signs (see [`common_roots`]).
//! 5. For exactly unit inputs the orientation counts come from the circle quartics `g_b`,
//!    `g_b'` (as in the exact path), certified the same way, and the generic orientations must
//!    account for all of them.
//! 6. When a sign of step 4 stays undecided, the real roots are narrowed once more with the
//!    exact rational `R` ([`tighten_exactly`]), and step 4 runs again.
//!
//! Any sign that the enclosures do not decide -- a leading coefficient that may vanish, roots
//! too close for `f64`, `s11(y*)` or `a.beta` not bounded away from zero, a special-branch
//! coincidence `+-a_i = a_alpha` or `+-a_i = a_gamma` (decided exactly on the input), counts
//! that do not match -- returns a [`FilterFailure`]; [`Problem::counts`](super::Problem::counts)
//! then runs the exact path. The answer is the same either way: the filter only changes the
//! speed. See `docs/theory.md` ("The float filter") for the inclusion theorem, and
//! `docs/filter.md` for the error bounds and the measured decline rates.

use super::input::Problem;
use super::solve::{Counts, Realises};
use super::system::exact_counts::cell_interval;
use crate::exact::Rational;
use crate::interval::{
    certify_roots_midrad_from, certify_roots_midrad_with, quartic_roots, tighten_real_roots,
    with_avx2, FloatRing, InclusionFailure, Interval, RealRootWidth, RootInclusion, Tracked,
    TrackedLanes,
};
use crate::roots::isolate_if_squarefree;

/// Why the float filter declined an instance (the exact path answers instead).
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum FilterFailure {
    /// The resultant branch does not apply (`a_alpha = 0` or `a_gamma = 0`): left to the
    /// exact circle method.
    #[error("the resultant branch does not apply (a_alpha = 0 or a_gamma = 0)")]
    ResultantBranchAbsent,
    /// The input satisfies a special-branch coincidence (`+-a_i = a_alpha` or
    /// `+-a_i = a_gamma`, decided exactly), where `R` acquires spurious or multiple roots.
    #[error("special-branch input (+-a_i = a_alpha or +-a_i = a_gamma)")]
    SpecialBranch,
    /// `b = -a` (or the mirror): the circle's base frame is not the half-turn about `a + b`.
    #[error("b = -a: the circle's half-turn base frame is undefined")]
    AntipodalPointing,
    /// Certifying the roots of `R` failed.
    #[error("roots of R: {0}")]
    Resultant(InclusionFailure),
    /// Certifying the roots of a circle quartic failed.
    #[error("roots of the circle quartic: {0}")]
    CircleQuartic(InclusionFailure),
    /// A sign needed by the reconstruction is not decided by the enclosures.
    #[error("undecided sign in the reconstruction: {0}")]
    Undecided(&'static str),
    /// The generic orientations do not account for every orientation on the circle (an
    /// orientation outside the generic branch: `alpha3 = 0` or `gamma1 = 0`).
    #[error("the circle has orientations outside the generic branch")]
    OutsideGenericBranch,
    /// Two principal moments are equal (a symmetric body): left to the exact circle method.
    #[error("a symmetric body (equal moments): solved by the exact circle method")]
    SymmetricBody,
}

/// One orientation from the float filter, every quantity as a rigorous [`Interval`] enclosure.
///
/// Guarantee: the exact equilibrium (for the exact rational inputs) lies inside every
/// enclosure. Typical widths are `1e-15 .. 1e-13` relative for well-conditioned roots.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FloatOrientation {
    /// `b`, the mirror, or both (`a_beta = 0`).
    pub realises: Realises,
    /// `y = gamma2/gamma1`, a root of `R`.
    pub y: Interval,
    /// `x = alpha2/alpha3`.
    pub x: Interval,
    /// `alpha` in body coordinates.
    pub alpha: [Interval; 3],
    /// `beta = gamma x alpha`.
    pub beta: [Interval; 3],
    /// `gamma`.
    pub gamma: [Interval; 3],
    /// The gyrostatic moment `k = -(alpha.J.beta) alpha + k_beta beta - 4 (gamma.J.beta) gamma`.
    pub k: [Interval; 3],
    /// Unit quaternion `(w, x, y, z)`, scalar first, orbital -> body, `w >= 0` (the convention
    /// of [`Orientation::quaternion`](super::Orientation)).
    pub quaternion: [Interval; 4],
}

/// The instance carried into floating point once, every quantity a [`Tracked`] value (its
/// rounding error bounded by the running-error theorem).
struct FloatImage {
    j: [Tracked; 3],
    a: [Tracked; 3],
    b: [Tracked; 3],
    j21: Tracked,
    j32: Tracked,
    /// The exact signs of `b = (a_alpha, a_beta, a_gamma)` (-1, 0, 1), compared once.
    b_sign: [i8; 3],
}

/// An exact rational input as a [`Tracked`] value (exact when it is a double, else the
/// midpoint of its tightest enclosure with the half-width as its error); the filter declines
/// inputs beyond the range of `f64`.
fn tracked(q: &Rational) -> Result<Tracked, FilterFailure> {
    Tracked::from_interval(Interval::from_rational(q)).ok_or(BEYOND_RANGE)
}

/// An input (or `J21`, `J32`) whose enclosure is not finite: beyond the range of `f64`.
const BEYOND_RANGE: FilterFailure = FilterFailure::Undecided("an input beyond the f64 range");

/// A result whose rounding bound is not claimed (an underflow or overflow on the way).
const UNBOUNDED: FilterFailure =
    FilterFailure::Undecided("a rounding bound (underflow or overflow)");

impl FloatImage {
    fn of(p: &Problem) -> Result<FloatImage, FilterFailure> {
        if let Some(f) = p.float_inputs() {
            return FloatImage::of_doubles(f);
        }
        let ji = p.moments().each_ref().map(Interval::from_rational);
        let track3 = |v: &[Rational; 3]| -> Result<[Tracked; 3], FilterFailure> {
            Ok([tracked(&v[0])?, tracked(&v[1])?, tracked(&v[2])?])
        };
        let from = |iv: Interval| Tracked::from_interval(iv).ok_or(BEYOND_RANGE);
        let b = track3(p.b())?;
        // the sign of a nonzero double is that of its image; only an enclosure that
        // contains 0 (a zero, or a rational below the f64 range) needs the exact comparison
        let b_sign = [0, 1, 2].map(|i| {
            b[i].sign().unwrap_or_else(|| {
                let q = &p.b()[i];
                i8::from(*q > 0u32) - i8::from(*q < 0u32)
            })
        });
        Ok(FloatImage {
            j: [from(ji[0])?, from(ji[1])?, from(ji[2])?],
            a: track3(p.a())?,
            b,
            // J21, J32 on the enclosures of J (no rational division), then tracked
            j21: from((ji[1] - ji[0]) / (ji[2] - ji[0]))?,
            j32: from((ji[2] - ji[1]) / (ji[2] - ji[0]))?,
            b_sign,
        })
    }

    /// [`FloatImage::of`] for inputs given as doubles: each input is its own exact image (the
    /// point enclosure that [`Interval::from_rational`] gives its exact value; `-0` read as
    /// `+0`, as the rational zero converts), so the same image without a rational.
    fn of_doubles([j, a, b]: [[f64; 3]; 3]) -> Result<FloatImage, FilterFailure> {
        let point = |x: f64| Interval::point(x + 0.0);
        let ji = j.map(point);
        let from = |iv: Interval| Tracked::from_interval(iv).ok_or(BEYOND_RANGE);
        let track3 = |v: [f64; 3]| -> Result<[Tracked; 3], FilterFailure> {
            Ok([from(point(v[0]))?, from(point(v[1]))?, from(point(v[2]))?])
        };
        Ok(FloatImage {
            j: [from(ji[0])?, from(ji[1])?, from(ji[2])?],
            a: track3(a)?,
            b: track3(b)?,
            j21: from((ji[1] - ji[0]) / (ji[2] - ji[0]))?,
            j32: from((ji[2] - ji[1]) / (ji[2] - ji[0]))?,
            b_sign: b.map(|x| i8::from(x > 0.0) - i8::from(x < 0.0)),
        })
    }
}

fn exact(x: f64) -> Tracked {
    Tracked::exact(x)
}

const ZERO: Tracked = Tracked::ZERO;

/// The product of two polynomials (lowest degree first), `C = A + B - 1` coefficients.
fn pmul<T: FloatRing, const A: usize, const B: usize, const C: usize>(
    x: &[T; A],
    y: &[T; B],
) -> [T; C] {
    debug_assert_eq!(C, A + B - 1);
    let mut out = [T::constant(0.0); C];
    for i in 0..A {
        for j in 0..B {
            out[i + j] = out[i + j] + x[i] * y[j];
        }
    }
    out
}

/// `F1`, `F2` as `[C, B, A]` (coefficients of `x^0, x^1, x^2`, each a polynomial in `y`, three
/// coefficients each), the formulas of [`ReducedSystem::new`](super::ReducedSystem::new).
struct TrackedSystem {
    c1: [Tracked; 3],
    b1: [Tracked; 3],
    a1: [Tracked; 3],
    c2: [Tracked; 1],
    b2: [Tracked; 2],
    a2: [Tracked; 3],
}

impl TrackedSystem {
    fn of(f: &FloatImage) -> TrackedSystem {
        let [a1, a2, a3] = f.a;
        let [aa, _, ag] = f.b;
        let (j21, j32) = (f.j21, f.j32);
        let ag2 = ag.sqr();
        let aa2 = aa.sqr();
        TrackedSystem {
            c1: [ag2 - a1.sqr(), -(a1 * a2).double(), ag2 - a2.sqr()],
            b1: [ZERO, (a3 * j21 * a1).double(), (a3 * j21 * a2).double()],
            a1: [ZERO, ZERO, j21.sqr() * (ag2 - a3.sqr())],
            c2: [aa2 - a3.sqr()],
            b2: [-(a3 * a2).double(), (a3 * a1 * j32).double()],
            a2: [
                aa2 - a2.sqr(),
                (a1 * a2 * j32).double(),
                (aa2 - a1.sqr()) * j32.sqr(),
            ],
        }
    }

    /// `(s11, s10)`: the first subresultant `s11 x + s10`, `s11 = A1 B2 - A2 B1`,
    /// `s10 = A1 C2 - A2 C1`, and `R = s10^2 - s11 (B1 C2 - B2 C1)`.
    ///
    /// The products use the shape of the system: `A1 = alpha y^2` is a monomial and
    /// `B1 = y (b11 + b12 y)` has no constant term, so `s11` has none either, and `s10^2` is
    /// a square (each cross term formed once and doubled exactly). That is 57 products where
    /// the dense formulas take 81, and no products by exact zeros.
    fn subresultant_and_resultant(&self) -> ([Tracked; 5], [Tracked; 5], [Tracked; 9]) {
        let alpha = self.a1[2];
        let b1 = [self.b1[1], self.b1[2]];
        let (a2, b2, c1, c2) = (&self.a2, &self.b2, &self.c1, self.c2[0]);
        // A2 B1 = y q(y)
        let q: [Tracked; 4] = pmul(a2, &b1);
        let s11 = [
            ZERO,
            -q[0],
            alpha * b2[0] - q[1],
            alpha * b2[1] - q[2],
            -q[3],
        ];
        let w: [Tracked; 5] = pmul(a2, c1);
        let s10 = [-w[0], -w[1], alpha * c2 - w[2], -w[3], -w[4]];
        // t = B1 C2 - B2 C1
        let u: [Tracked; 4] = pmul(b2, c1);
        let t = [-u[0], c2 * b1[0] - u[1], c2 * b1[1] - u[2], -u[3]];
        // R = s10^2 - y (s11 / y) t
        let sq = psqr(&s10);
        let st: [Tracked; 7] = pmul(&[s11[1], s11[2], s11[3], s11[4]], &t);
        let mut r = sq;
        for k in 1..8 {
            r[k] = sq[k] - st[k - 1];
        }
        (s11, s10, r)
    }
}

/// The square of a polynomial with [`Tracked`] coefficients (lowest degree first): each
/// cross product `x_i x_j` (`i < j`) formed once, their sum doubled (exact), plus the square
/// `x_(k/2)^2` for even `k`.
fn psqr(x: &[Tracked; 5]) -> [Tracked; 9] {
    let mut cross = [ZERO; 9];
    for i in 0..5 {
        for j in (i + 1)..5 {
            cross[i + j] = cross[i + j] + x[i] * x[j];
        }
    }
    let mut out = [ZERO; 9];
    for k in 0..9 {
        out[k] = cross[k].double();
        if k % 2 == 0 {
            out[k] = out[k] + x[k / 2].sqr();
        }
    }
    out
}

/// Midpoints and rigorous radii of [`Tracked`] coefficients, for
/// [`certify_roots_midrad_with`]; declines when a bound is not claimed.
fn midpoint_radius<const N: usize>(
    c: &[Tracked; N],
) -> Result<([f64; N], [f64; N]), FilterFailure> {
    let mut mid = [0.0; N];
    let mut rad = [0.0; N];
    for k in 0..N {
        mid[k] = c[k].value();
        rad[k] = c[k]
            .radius()
            .ok_or(FilterFailure::Undecided("a coefficient's rounding bound"))?;
    }
    Ok((mid, rad))
}

/// Exact test of the special-branch coincidences `+-a_i = a_alpha` or `+-a_i = a_gamma` on
/// the input. The tracked images decide most pairs at once: two reals whose enclosures of
/// `|a_i|` and `|b_j|` are disjoint differ; only overlapping pairs are compared exactly.
fn special_branch(p: &Problem, f: &FloatImage) -> bool {
    let apart = |x: Tracked, y: Tracked| {
        let (x, y) = (x.to_interval().abs(), y.to_interval().abs());
        x.hi < y.lo || y.hi < x.lo
    };
    let floats = p.float_inputs();
    (0..3).any(|i| {
        [0, 2].iter().any(|&j| {
            if apart(f.a[i], f.b[j]) {
                return false;
            }
            if let Some([_, a, b]) = floats {
                // doubles are equal iff their exact values are
                return a[i] == b[j] || -a[i] == b[j];
            }
            let (ai, bj) = (&p.a()[i], &p.b()[j]);
            let m = -ai.clone();
            *ai == *bj || m == *bj
        })
    })
}

/// The circle quartic `g(t) = N_alpha(t) . J . N_gamma(t)` for the pointing `b` (see
/// [`Circle`](super::Circle)), and the numerator `N_gamma(t)` (three components, each three
/// coefficients in `t`); `None` when `|a + b|^2` may vanish (`b = -a`).
fn circle_quartic<T: FloatRing>(
    a: &[T; 3],
    j: &[T; 3],
    b: &[T; 3],
) -> Option<([T; 5], [[T; 3]; 3])> {
    let u = [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
    let inv = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).inverse()?;
    // columns alpha0 (k = 0) and gamma0 (k = 2) of the half-turn 2 u u^T / |u|^2 - I
    let col = |k: usize| -> [T; 3] {
        [0, 1, 2].map(|i| {
            let v = (u[i] * u[k] * inv).twice();
            if i == k {
                v - T::constant(1.0)
            } else {
                v
            }
        })
    };
    let numerator = |v: &[T; 3]| -> [[T; 3]; 3] {
        let axv = cross(a, v);
        let av = dot(a, v);
        [0, 1, 2].map(|i| [v[i], axv[i].twice(), (av * a[i]).twice() - v[i]])
    };
    let na = numerator(&col(0));
    let ng = numerator(&col(2));
    let mut g = [T::constant(0.0); 5];
    for i in 0..3 {
        let term: [T; 5] = pmul(&na[i], &ng[i]);
        for k in 0..5 {
            g[k] = g[k] + term[k] * j[i];
        }
    }
    Some((g, ng))
}

/// The circle quartic `g` and the numerator `N_gamma` for `b` and for the mirror `b'`.
type Circles<T> = [([T; 5], [[T; 3]; 3]); 2];

/// [`circle_quartic`] for `b` and for the mirror `b' = (a_alpha, -a_beta, a_gamma)`; `None`
/// when either `|a + b|^2` may vanish.
fn circle_pair<T: FloatRing>(a: &[T; 3], j: &[T; 3], b: &[T; 3]) -> Option<Circles<T>> {
    Some([
        circle_quartic(a, j, b)?,
        circle_quartic(a, j, &[b[0], -b[1], b[2]])?,
    ])
}

/// Starting points for the Aberth iteration on `R`: the images `y = N_gamma2(t) /
/// N_gamma1(t)` of the roots `t` of the circle quartics `g_b`, `g_b'` (Ferrari's method,
/// [`quartic_roots`]), in plain doubles. For exactly unit inputs `R = c Q_b Q_b'` and these are
/// `R`'s roots up to rounding (`Q_b` is the image of `g_b`, `docs/theory.md`); for inputs unit
/// to within rounding, nearly so. Nothing here is trusted: the inclusion proves whatever the
/// iteration finds, and restarts from its default points when these lead nowhere. `None` when
/// a step fails.
fn resultant_starts(circles: &Circles<f64>) -> Option<[(f64, f64); 8]> {
    let mut out = [(0.0, 0.0); 8];
    for (half, (g, ng)) in circles.iter().enumerate() {
        for (k, (tr, ti)) in quartic_roots(g)?.into_iter().enumerate() {
            // N(t) = n0 + n1 t + n2 t^2 at complex t, for the components 1 and 2 of gamma
            let (t2r, t2i) = (tr * tr - ti * ti, 2.0 * tr * ti);
            let at = |n: &[f64; 3]| (n[0] + n[1] * tr + n[2] * t2r, n[1] * ti + n[2] * t2i);
            let ((pr, pi), (qr, qi)) = (at(&ng[1]), at(&ng[0]));
            let m = 1.0 / (qr * qr + qi * qi);
            let y = ((pr * qr + pi * qi) * m, (pi * qr - pr * qi) * m);
            if !(y.0.is_finite() && y.1.is_finite()) {
                return None;
            }
            out[4 * half + k] = y;
        }
    }
    Some(out)
}

/// The values of tracked circle quartics: the plain-double program's results, bit for bit.
fn circle_values(c: &Circles<Tracked>) -> Circles<f64> {
    c.map(|(g, ng)| (g.map(|t| t.value()), ng.map(|n| n.map(|t| t.value()))))
}

/// Orientations realising a pointing on its circle: real roots of its quartic `g` plus
/// `t = infinity` when `deg g < 4`. The filter requires `deg g = 4` certified (else the exact
/// path decides).
fn circle_count(g: &[Tracked; 5]) -> Result<usize, FilterFailure> {
    if g[4].sign().is_none() {
        return Err(FilterFailure::CircleQuartic(
            InclusionFailure::LeadingCoefficientMayVanish,
        ));
    }
    let (mid, rad) = midpoint_radius(g)?;
    // only the number of real roots is needed: the discs suffice
    certify_roots_midrad_with(&mid, &rad, RealRootWidth::Disc)
        .map(|r| r.real_count())
        .map_err(FilterFailure::CircleQuartic)
}

/// The circle counts for `b` and for the mirror `b'` (the same circle when `a_beta = 0`), from
/// the tracked circles of an exactly unit instance (`None`: `b = -a` or its mirror).
fn circle_counts(
    f: &FloatImage,
    circles: Option<&Circles<Tracked>>,
) -> Result<(usize, usize), FilterFailure> {
    let [(gb, _), (gm, _)] = circles.ok_or(FilterFailure::AntipodalPointing)?;
    let nb = circle_count(gb)?;
    let nm = if f.b_sign[1] == 0 {
        nb
    } else {
        circle_count(gm)?
    };
    Ok((nb, nm))
}

/// `u . v`, for tracked values or lanes of them.
#[inline(always)]
fn dot<T>(u: &[T; 3], v: &[T; 3]) -> T
where
    T: Copy + std::ops::Add<Output = T> + std::ops::Mul<Output = T>,
{
    u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
}

/// `u x v`, for tracked values or lanes of them.
#[inline(always)]
fn cross<T>(u: &[T; 3], v: &[T; 3]) -> [T; 3]
where
    T: Copy + std::ops::Sub<Output = T> + std::ops::Mul<Output = T>,
{
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

/// The analysed resultant branch of one instance.
struct Analysis {
    image: FloatImage,
    /// The tracked circle quartics, for exactly unit inputs (their counts are needed too).
    circles: Option<Circles<Tracked>>,
    s11: [Tracked; 5],
    s10: [Tracked; 5],
    /// The coefficient box of `R` (midpoints, radii), kept to tighten the roots later.
    r_box: ([f64; 9], [f64; 9]),
    roots: RootInclusion,
}

impl Analysis {
    /// Narrows the real roots from their inclusion discs to a few ulps (see
    /// [`tighten_real_roots`]).
    fn tighten(&mut self) {
        tighten_real_roots(&self.r_box.0, &self.r_box.1, &mut self.roots);
    }
}

/// The tracked system, `R` and its certified roots, the real ones as wide as `width` says.
fn analyse(p: &Problem, width: RealRootWidth) -> Result<Analysis, FilterFailure> {
    if p.symmetry() != super::input::Symmetry::Triaxial {
        return Err(FilterFailure::SymmetricBody);
    }
    if p.b_sign(0) == 0 || p.b_sign(2) == 0 {
        return Err(FilterFailure::ResultantBranchAbsent);
    }
    let image = FloatImage::of(p)?;
    if special_branch(p, &image) {
        return Err(FilterFailure::SpecialBranch);
    }
    let (s11, s10, r) = TrackedSystem::of(&image).subresultant_and_resultant();
    // an instance whose R may have degree < 8 is special (a degree drop): exact path
    if r[8].sign().is_none() {
        return Err(FilterFailure::Resultant(
            InclusionFailure::LeadingCoefficientMayVanish,
        ));
    }
    let r_box = midpoint_radius(&r)?;
    // the circles are built once: tracked when their counts are needed (exactly unit
    // inputs), else in plain doubles for the starting points alone; none when b is its own
    // mirror (R is then a square, whose double roots the filter cannot separate)
    let circles = if p.is_exactly_unit() {
        circle_pair(&image.a, &image.j, &image.b)
    } else {
        None
    };
    let starts = if image.b_sign[1] == 0 {
        None
    } else if let Some(c) = &circles {
        resultant_starts(&circle_values(c))
    } else {
        let value = |v: &[Tracked; 3]| v.map(|t| t.value());
        circle_pair(&value(&image.a), &value(&image.j), &value(&image.b))
            .and_then(|c| resultant_starts(&c))
    };
    let roots = match starts {
        Some(starts) => certify_roots_midrad_from(&r_box.0, &r_box.1, width, &starts),
        None => certify_roots_midrad_with(&r_box.0, &r_box.1, width),
    }
    .map_err(FilterFailure::Resultant)?;
    Ok(Analysis {
        image,
        circles,
        s11,
        s10,
        r_box,
        roots,
    })
}

/// The real roots of `R` side by side (see [`TrackedLanes`]).
type Lanes<const L: usize> = TrackedLanes<L>;

/// The certified sign in every lane, declining with `what` when one is undecided.
#[inline(always)]
fn signs<const L: usize>(t: &Lanes<L>, what: &'static str) -> Result<[i8; L], FilterFailure> {
    t.signs().ok_or(FilterFailure::Undecided(what))
}

/// `1/t` in every lane, each divisor's sign certified (else the filter declines).
#[inline(always)]
fn recips<const L: usize>(t: &Lanes<L>, what: &'static str) -> Result<Lanes<L>, FilterFailure> {
    t.recip().ok_or(FilterFailure::Undecided(what))
}

/// The real roots `y*` of `R`, `L` at a time, with what every later step needs: `x* =
/// -s10/s11`; `p = J21 x* y*` and `m = J32 x* y*`, so that `gamma` is along
/// `u = (1, y, -p)` and `alpha` along `v = (-m, x, 1)`; `w = u x v = (y + p x, p m - 1,
/// x + m y)`; the denominators `d1 = a.u`, `d2 = a.v` of `gamma1`, `alpha3`, each certified
/// nonzero (else the filter declines); and which pointing each realises.
struct CommonRoots<const L: usize> {
    y: Lanes<L>,
    x: Lanes<L>,
    p: Lanes<L>,
    m: Lanes<L>,
    w: [Lanes<L>; 3],
    d1: Lanes<L>,
    d2: Lanes<L>,
    realises: [Realises; L],
}

/// The roots in `ys` (at most `L`; unused lanes repeat the first root, and their results are
/// dropped by the callers).
#[inline(always)]
fn common_roots<const L: usize>(
    an: &Analysis,
    ys: &[Interval],
) -> Result<CommonRoots<L>, FilterFailure> {
    let mut lanes = [ZERO; L];
    for (i, lane) in lanes.iter_mut().enumerate() {
        *lane = Tracked::from_interval(ys[if i < ys.len() { i } else { 0 }])
            .ok_or(FilterFailure::Undecided("y* (a root of R at or near 0)"))?;
    }
    let y = Lanes::from_lanes(lanes);
    let s11 = recips(&Lanes::horner(&an.s11, y), "s11(y*) (the common root x*)")?;
    let x = -(Lanes::horner(&an.s10, y) * s11);
    let f = &an.image;
    let (a1, a2, a3) = (
        Lanes::splat(f.a[0]),
        Lanes::splat(f.a[1]),
        Lanes::splat(f.a[2]),
    );
    let xy = x * y;
    let (p, m) = (xy * f.j21, xy * f.j32);
    let d1 = a1 + a2 * y - a3 * p;
    let d1_sign = signs(&d1, "gamma1 (a.(1, y, -J21 x y))")?;
    let d2 = a3 + a2 * x - a1 * m;
    let d2_sign = signs(&d2, "alpha3 (a.(-J32 x y, x, 1))")?;
    let w = [y + p * x, p * m - Lanes::splat(exact(1.0)), x + m * y];
    let realises = if f.b_sign[1] == 0 {
        [Realises::Both; L]
    } else {
        // the sign of a.beta, without building the frame: gamma = (a_gamma/d1) u and
        // alpha = (a_alpha/d2) v, so a.beta = a.(gamma x alpha) = a_gamma a_alpha (a.w) /
        // (d1 d2): the product of five certified signs (a.w is decided more often than
        // a.beta from the built frame, which carries the two divisions)
        let det = signs(&dot(&[a1, a2, a3], &w), "a.beta (b or mirror)")?;
        let mut out = [Realises::Both; L];
        for i in 0..L {
            let s = f.b_sign[2] * f.b_sign[0] * d1_sign[i] * d2_sign[i] * det[i];
            out[i] = if s == f.b_sign[1] {
                Realises::B
            } else {
                Realises::Mirror
            };
        }
        out
    };
    Ok(CommonRoots {
        y,
        x,
        p,
        m,
        w,
        d1,
        d2,
        realises,
    })
}

/// The work at one group of real roots of `R` (at most `L` of them, `L` the lane width),
/// one result per root appended to `out`.
trait PerGroup {
    type Out;
    fn group<const L: usize>(
        &self,
        ys: &[Interval],
        out: &mut Vec<Self::Out>,
    ) -> Result<(), FilterFailure>;
}

/// `work` at every real root of `R`, in increasing `y`: the roots are handled in groups of 8,
/// each group by the narrowest lane width that holds it (real roots of the degree-8 `R`
/// come in even numbers, so the lanes are usually full).
#[inline(always)]
fn for_real_roots<W: PerGroup>(an: &Analysis, work: &W) -> Result<Vec<W::Out>, FilterFailure> {
    let ys = &an.roots.real;
    let mut out = Vec::with_capacity(ys.len());
    for group in ys.chunks(8) {
        match group.len() {
            1..=2 => work.group::<2>(group, &mut out)?,
            3..=4 => work.group::<4>(group, &mut out)?,
            5..=6 => work.group::<6>(group, &mut out)?,
            _ => work.group::<8>(group, &mut out)?,
        }
    }
    Ok(out)
}

/// Which pointing each root realises ([`common_roots`]).
struct Realising<'a>(&'a Analysis);

impl PerGroup for Realising<'_> {
    type Out = Realises;
    #[inline(always)]
    fn group<const L: usize>(
        &self,
        ys: &[Interval],
        out: &mut Vec<Realises>,
    ) -> Result<(), FilterFailure> {
        out.extend_from_slice(&common_roots::<L>(self.0, ys)?.realises[..ys.len()]);
        Ok(())
    }
}

/// The full orientation at each root ([`reconstruct`]).
struct Reconstructing<'a> {
    an: &'a Analysis,
    k_beta: Tracked,
}

impl PerGroup for Reconstructing<'_> {
    type Out = FloatOrientation;
    #[inline(always)]
    fn group<const L: usize>(
        &self,
        ys: &[Interval],
        out: &mut Vec<FloatOrientation>,
    ) -> Result<(), FilterFailure> {
        reconstruct::<L>(self.an, ys, self.k_beta, out)
    }
}

/// Which pointing each real root of `R` realises (in increasing `y`), compiled for AVX2
/// where the processor has it (see [`with_avx2`]).
fn realises_all(an: &Analysis) -> Result<Vec<Realises>, FilterFailure> {
    with_avx2!(realises_all_body(an: &Analysis) -> Result<Vec<Realises>, FilterFailure>)
}

#[inline(always)]
fn realises_all_body(an: &Analysis) -> Result<Vec<Realises>, FilterFailure> {
    for_real_roots(an, &Realising(an))
}

/// The full orientations at the real roots in `ys` (at most `L`), appended to `out`: the
/// frame (`gamma = (a_gamma/d1) u`, `alpha = (a_alpha/d2) v`, `beta = gamma x alpha =
/// (a_gamma/d1)(a_alpha/d2) w`, see [`CommonRoots`]), `k` and the quaternion, every quantity
/// enclosed lane by lane.
#[inline(always)]
fn reconstruct<const L: usize>(
    an: &Analysis,
    ys: &[Interval],
    k_beta: Tracked,
    out: &mut Vec<FloatOrientation>,
) -> Result<(), FilterFailure> {
    let CommonRoots {
        y,
        x,
        p,
        m,
        w,
        d1,
        d2,
        realises,
    } = common_roots::<L>(an, ys)?;
    let f = &an.image;
    let [aa, _, ag] = f.b;
    let g1 = recips(&d1, "gamma1 (a.(1, y, -J21 x y))")? * ag;
    let gamma = [g1, g1 * y, -(g1 * p)];
    let al3 = recips(&d2, "alpha3 (a.(-J32 x y, x, 1))")? * aa;
    let alpha = [-(al3 * m), al3 * x, al3];
    let g1_al3 = g1 * al3;
    let beta = [w[0] * g1_al3, w[1] * g1_al3, w[2] * g1_al3];
    let j = &f.j;
    // J beta once for both products
    let jb = [beta[0] * j[0], beta[1] * j[1], beta[2] * j[2]];
    let ka = -dot(&alpha, &jb);
    let kg = dot(&gamma, &jb) * exact(-4.0);
    let mut k = [Lanes::<L>::splat(ZERO); 3];
    for i in 0..3 {
        k[i] = ka * alpha[i] + kg * gamma[i];
        // the free component (zero unless the caller chose one) only where it is nonzero
        if k_beta != ZERO {
            k[i] = k[i] + beta[i] * k_beta;
        }
    }
    let quaternion = quaternions(&alpha, &beta, &gamma)?;
    // every quantity's enclosures, lane by lane
    #[inline(always)]
    fn enc<const L: usize>(t: &Lanes<L>) -> Result<[Interval; L], FilterFailure> {
        t.enclosures().ok_or(UNBOUNDED)
    }
    #[inline(always)]
    fn enc3<const L: usize>(v: &[Lanes<L>; 3]) -> Result<[[Interval; L]; 3], FilterFailure> {
        Ok([enc(&v[0])?, enc(&v[1])?, enc(&v[2])?])
    }
    let (ex, ea, eb, eg, ek) = (
        enc(&x)?,
        enc3(&alpha)?,
        enc3(&beta)?,
        enc3(&gamma)?,
        enc3(&k)?,
    );
    let eq = [
        enc(&quaternion[0])?,
        enc(&quaternion[1])?,
        enc(&quaternion[2])?,
        enc(&quaternion[3])?,
    ];
    for (i, &y) in ys.iter().enumerate() {
        out.push(FloatOrientation {
            realises: realises[i],
            // y is reported as the certified root interval itself
            y,
            x: ex[i],
            alpha: [ea[0][i], ea[1][i], ea[2][i]],
            beta: [eb[0][i], eb[1][i], eb[2][i]],
            gamma: [eg[0][i], eg[1][i], eg[2][i]],
            k: [ek[0][i], ek[1][i], ek[2][i]],
            quaternion: [eq[0][i], eq[1][i], eq[2][i], eq[3][i]],
        });
    }
    Ok(())
}

/// Shepperd's method (the convention of the exact path) in every lane: the four
/// candidates `1 +- c00 +- c11 +- c22 = 4 q_m^2` and the six off-diagonal sums and
/// differences side by side; per lane, the largest candidate's certified square root
/// `2 q_m` and the other components `pair / (4 q_m)`, then `q -> -q` where needed for
/// `w >= 0`. All on tracked values.
#[inline(always)]
fn quaternions<const L: usize>(
    alpha: &[Lanes<L>; 3],
    beta: &[Lanes<L>; 3],
    gamma: &[Lanes<L>; 3],
) -> Result<[Lanes<L>; 4], FilterFailure> {
    let col = [alpha, beta, gamma];
    let c = |i: usize, j: usize| col[j][i];
    let one = Lanes::splat(exact(1.0));
    let (plus, minus) = (one + c(0, 0), one - c(0, 0));
    let (sum, diff) = (c(1, 1) + c(2, 2), c(1, 1) - c(2, 2));
    let sq = [plus + sum, plus - sum, minus + diff, minus - diff];
    // pair[m][i]: the numerator 4 q_m q_i of q_i when q_m is the pivot (the diagonal is
    // never read: the pivot itself is the square root)
    let (p01, p02, p03) = (c(2, 1) - c(1, 2), c(0, 2) - c(2, 0), c(1, 0) - c(0, 1));
    let (p12, p13, p23) = (c(0, 1) + c(1, 0), c(0, 2) + c(2, 0), c(1, 2) + c(2, 1));
    let pair = [
        [p01, p01, p02, p03],
        [p01, p01, p12, p13],
        [p02, p12, p12, p23],
        [p03, p13, p23, p23],
    ];
    // per lane, the largest candidate is the pivot (unused lanes repeat the first root, so
    // they succeed or fail with it); its certified square root and reciprocal in lanes
    let mut best = [0usize; L];
    let mut pivot = [ZERO; L];
    for l in 0..L {
        best[l] = (0..4)
            .max_by(|&i, &m| sq[i].lane(l).value().total_cmp(&sq[m].lane(l).value()))
            .expect("4 candidates");
        pivot[l] = sq[best[l]].lane(l);
    }
    let two_q = Lanes::from_lanes(pivot)
        .sqrt()
        .ok_or(FilterFailure::Undecided("quaternion pivot"))?;
    let inv = recips(&(two_q * exact(2.0)), "quaternion pivot")?;
    let half = two_q * exact(0.5);
    let component = |i: usize| {
        let mut num = [ZERO; L];
        for l in 0..L {
            num[l] = pair[best[l]][i].lane(l);
        }
        Lanes::from_lanes(num) * inv
    };
    let parts = [component(0), component(1), component(2), component(3)];
    let mut q = [[ZERO; L]; 4];
    for l in 0..L {
        for (i, qi) in q.iter_mut().enumerate() {
            qi[l] = if i == best[l] {
                half.lane(l)
            } else {
                parts[i].lane(l)
            };
        }
    }
    // the convention w >= 0 needs the sign of w; when w may vanish (a near half-turn)
    // the exact path decides which of q, -q is reported, so the filter declines
    let w_sign = signs(&Lanes::from_lanes(q[0]), "the sign of the quaternion's w")?;
    let mut out = [Lanes::<L>::splat(ZERO); 4];
    for (o, qi) in out.iter_mut().zip(&mut q) {
        for l in 0..L {
            if w_sign[l] < 0 {
                qi[l] = -qi[l];
            }
        }
        *o = Lanes::from_lanes(*qi);
    }
    Ok(out)
}

/// The second tier of the filter: the real roots of `R` narrowed with the **exact** rational
/// resultant, for an instance whose reconstruction the `f64` enclosures of the roots left
/// undecided.
///
/// `f64` pins a root of `R` only to the evaluation noise of `R`'s coefficient box over the
/// slope of `R` there, which is wide where roots come in close pairs; a quotient such as
/// `x* = -s10/s11` near a small `s11(y*)` then magnifies that width. The exact path's own
/// pieces narrow them: the real roots of the exact `R` isolated exactly
/// ([`isolate_if_squarefree`]) and refined by exact signs to 60 relative bits
/// ([`RootInterval::refine_relative`](crate::roots::RootInterval::refine_relative)). The filter's intervals are disjoint, sorted, and hold
/// exactly one root of every polynomial of the box each, the exact `R` among them; when the
/// exact isolation finds as many real roots, the `i`-th interval holds the `i`-th root, which
/// then lies in the intersection of the two enclosures. Otherwise (or if the isolation does not
/// apply) the intervals are kept as they are. Cost: the exact `R`, its isolation and the
/// refinement, a few hundred microseconds, where the exact path's full solve takes
/// milliseconds.
fn tighten_exactly(p: &Problem, an: &mut Analysis) {
    let rz = p.resultant().to_primitive_zpoly();
    let Some(mut cells) = isolate_if_squarefree(&rz) else {
        return;
    };
    if cells.len() != an.roots.real.len() {
        return;
    }
    cells.sort_by_key(|c| c.lo());
    for (iv, cell) in an.roots.real.iter_mut().zip(&mut cells) {
        if cell.refine_relative(&rz, 60).is_err() {
            continue;
        }
        let exact = cell_interval(cell);
        let meet = Interval {
            lo: iv.lo.max(exact.lo),
            hi: iv.hi.min(exact.hi),
        };
        if meet.lo <= meet.hi {
            *iv = meet;
        }
    }
}

/// Certified counts by the float filter, or the reason it declined.
///
/// Same meaning and guarantee as [`Problem::counts`](super::Problem::counts) (which calls this
/// first and falls back to the exact path on `Err`).
pub fn filtered_counts(p: &Problem) -> Result<Counts, FilterFailure> {
    // the counts need the roots only in isolating intervals: the inclusion discs usually
    // decide every sign, and the roots are tightened only when one is undecided
    let mut an = analyse(p, RealRootWidth::Disc)?;
    let real_roots = an.roots.real_count();
    if p.is_exactly_unit() {
        let (nb, nm) = circle_counts(&an.image, an.circles.as_ref())?;
        return Ok(Counts {
            real_roots: Some(real_roots),
            orientations_b: nb,
            orientations_mirror: nm,
            continuum: false,
        });
    }
    let (mut nb, mut nm) = (0, 0);
    let realises = match realises_all(&an) {
        Err(FilterFailure::Undecided(_)) => {
            an.tighten();
            match realises_all(&an) {
                // still undecided in f64: the exact signs of R narrow the roots further
                Err(FilterFailure::Undecided(_)) => {
                    tighten_exactly(p, &mut an);
                    realises_all(&an)?
                }
                other => other?,
            }
        }
        other => other?,
    };
    for realises in realises {
        nb += usize::from(realises != Realises::Mirror);
        nm += usize::from(realises != Realises::B);
    }
    Ok(Counts {
        real_roots: Some(real_roots),
        orientations_b: nb,
        orientations_mirror: nm,
        continuum: false,
    })
}

/// The orientations at every real root of `R`: [`reconstruct`] over the groups of
/// [`for_real_roots`], compiled for AVX2 where the processor has it (see [`with_avx2`]).
fn orientations_of(an: &Analysis, k_beta: Tracked) -> Result<Vec<FloatOrientation>, FilterFailure> {
    with_avx2!(orientations_of_body(an: &Analysis, k_beta: Tracked) -> Result<Vec<FloatOrientation>, FilterFailure>)
}

#[inline(always)]
fn orientations_of_body(
    an: &Analysis,
    k_beta: Tracked,
) -> Result<Vec<FloatOrientation>, FilterFailure> {
    for_real_roots(an, &Reconstructing { an, k_beta })
}

/// Every orientation by the float filter (generic branch, in increasing `y`), or the reason it
/// declined. For exactly unit inputs the circle counts must equal the generic ones (so no
/// orientation outside the generic branch exists); otherwise the exact path is needed.
///
/// `k_beta` is the free component `k.beta` (exact; enclosed here).
///
/// ```
/// use resultant_toolkit::gyrostat::{filtered_orientations, Problem, InputOptions, Realises};
/// use resultant_toolkit::exact::Rational;
/// let p = Problem::from_numbers(["1", "2", "3"].map(Into::into), ["2/7", "3/7", "6/7"].map(Into::into),
///     ["1/9", "4/9", "8/9"].map(Into::into), InputOptions::default()).unwrap();
/// let list = filtered_orientations(&p, &Rational::from(0u32)).unwrap();
/// assert_eq!(list.len(), 4);
/// assert_eq!(list.iter().filter(|o| o.realises == Realises::B).count(), 2);
/// ```
pub fn filtered_orientations(
    p: &Problem,
    k_beta: &Rational,
) -> Result<Vec<FloatOrientation>, FilterFailure> {
    filtered_solution(p, k_beta).map(|(_, list)| list)
}

/// The certified counts and every orientation from one analysis by the float filter, or the
/// reason it declined: what [`filtered_counts`] and [`filtered_orientations`] give, without
/// certifying the roots of `R` twice.
///
/// When the filter answers, `R` has degree 8 and 8 distinct roots (each in its own inclusion
/// disc), every real root yields exactly one generic-branch orientation, and (exactly unit
/// inputs) the circle method counts the same orientations: there is no spurious root, no
/// special-branch orientation and no continuum.
pub(crate) fn filtered_solution(
    p: &Problem,
    k_beta: &Rational,
) -> Result<(Counts, Vec<FloatOrientation>), FilterFailure> {
    let mut an = analyse(p, RealRootWidth::Tight)?;
    let k_beta = tracked(k_beta)?;
    let list = match orientations_of(&an, k_beta) {
        // the roots' f64 enclosures left a sign of the reconstruction undecided: narrow them
        // by exact signs of R and try once more
        Err(FilterFailure::Undecided(_)) => {
            tighten_exactly(p, &mut an);
            orientations_of(&an, k_beta)?
        }
        other => other?,
    };
    if p.is_exactly_unit() {
        let (nb, nm) = circle_counts(&an.image, an.circles.as_ref())?;
        let gb = list
            .iter()
            .filter(|o| o.realises != Realises::Mirror)
            .count();
        let gm = list.iter().filter(|o| o.realises != Realises::B).count();
        if (gb, gm) != (nb, nm) {
            return Err(FilterFailure::OutsideGenericBranch);
        }
    }
    let counts = Counts {
        real_roots: Some(an.roots.real_count()),
        orientations_b: list
            .iter()
            .filter(|o| o.realises != Realises::Mirror)
            .count(),
        orientations_mirror: list.iter().filter(|o| o.realises != Realises::B).count(),
        continuum: false,
    };
    Ok((counts, list))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gyrostat::{InputOptions, Number};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn stereo(p: Rational, q: Rational) -> [Rational; 3] {
        let one = Rational::from(1u32);
        let s2 = &p * &p + &q * &q;
        let d = &one + &s2;
        [
            Rational::from(2u32) * &p / &d,
            Rational::from(2u32) * &q / &d,
            (&one - &s2) / &d,
        ]
    }

    /// A problem given as doubles (the lazy path of `Problem::from_numbers`, which keeps the
    /// doubles) against the same values through the general path (`J` written as the exact
    /// decimal expansion of its doubles, `a`, `b` as doubles): the same validation result and
    /// error, equal problems and statuses, bit-identical float images (`FloatImage::of_doubles`
    /// against the rationals' enclosures), the same filter counts, orientations and refusals,
    /// for the mirror too. Instances: random float53 ones, and ones with zero, `-0`, tiny,
    /// subnormal and huge components, exactly unit and non-unit vectors, equal and unordered
    /// moments, `b = +-a`, with and without `normalize`.
    #[test]
    fn doubles_kept_as_doubles_are_the_rationals() {
        let mut rng = ChaCha8Rng::seed_from_u64(20261225);
        let specials: [[f64; 3]; 12] = [
            [0.6, 0.8, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, -1.0, -0.0],
            [-0.0, 0.6, 0.8],
            [0.28, 0.96, 1e-300],
            [5e-324, 1.0, 0.0],
            [1.0, 1e-200, 0.0],
            [0.5, 0.5, 0.5],
            [1e300, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [f64::NAN, 0.0, 1.0],
            [0.6, -0.8, 0.0],
        ];
        let exact_text = |x: f64| Number::Text(format!("{x:.800e}"));
        let (mut fast, mut checked) = (0, 0);
        for case in 0..3000 {
            let mut j: [f64; 3] = [0, 1, 2].map(|_| rng.random_range(0.1..10.0));
            j.sort_by(f64::total_cmp);
            let mut a = float_unit(&mut rng);
            let mut b = float_unit(&mut rng);
            match case % 10 {
                0 => a = specials[rng.random_range(0..specials.len())],
                1 => b = specials[rng.random_range(0..specials.len())],
                2 => j[1] = j[rng.random_range(0..3)],
                3 => {
                    b = if rng.random_bool(0.5) {
                        a
                    } else {
                        a.map(|x| -x)
                    }
                }
                4 => j = [j[2], j[0], j[1]],
                5 => j[0] = [0.0, -1.0, 1e-300, 1e300, f64::INFINITY][rng.random_range(0..5)],
                6 => b[1] = -0.0 * b[1].signum(),
                _ => {}
            }
            let normalize = case % 7 == 0;
            let options = InputOptions { normalize };
            let floats = Problem::from_numbers(
                j.map(Number::Float),
                a.map(Number::Float),
                b.map(Number::Float),
                options,
            );
            if j.iter().any(|x| !x.is_finite()) {
                assert!(floats.is_err());
                continue;
            }
            let general = Problem::from_numbers(
                j.map(exact_text),
                a.map(Number::Float),
                b.map(Number::Float),
                options,
            );
            let (pf, pg) = match (floats, general) {
                (Ok(pf), Ok(pg)) => (pf, pg),
                (Err(ef), Err(eg)) => {
                    assert_eq!(ef, eg, "case {case}");
                    continue;
                }
                (f, g) => panic!("case {case}: {f:?} against {g:?}"),
            };
            assert!(pg.float_inputs().is_none());
            fast += usize::from(pf.float_inputs().is_some());
            for (pf, pg) in [(pf.clone(), pg.clone()), (pf.mirror(), pg.mirror())] {
                assert_eq!(pf, pg, "case {case}");
                assert_eq!(pf.is_exactly_unit(), pg.is_exactly_unit());
                assert_eq!(pf.symmetry(), pg.symmetry());
                assert_eq!(pf.normalized(), pg.normalized());
                assert_eq!(
                    (0..3).map(|i| pf.b_sign(i)).collect::<Vec<_>>(),
                    (0..3).map(|i| pg.b_sign(i)).collect::<Vec<_>>()
                );
                match (FloatImage::of(&pf), FloatImage::of(&pg)) {
                    (Ok(f), Ok(g)) => {
                        let show = |i: &FloatImage| {
                            format!(
                                "{:?} {:?} {:?} {:?} {:?} {:?}",
                                i.j, i.a, i.b, i.j21, i.j32, i.b_sign
                            )
                        };
                        assert_eq!(show(&f), show(&g), "case {case}");
                    }
                    (f, g) => assert_eq!(f.err(), g.err()),
                }
                // a fresh pair, so that the filter meets the unbuilt rationals
                let (f, g) = (pf.clone(), pg.clone());
                assert_eq!(filtered_counts(&f), filtered_counts(&g), "case {case}");
                let k = Rational::from(0u32);
                assert_eq!(filtered_solution(&pf, &k), filtered_solution(&pg, &k));
                checked += 1;
            }
        }
        // most instances take the lazy path, and many are solved both ways
        assert!(fast > 1000, "{fast}");
        assert!(checked > 2000, "{checked}");
    }

    fn float_unit(rng: &mut ChaCha8Rng) -> [f64; 3] {
        let v: [f64; 3] = [0, 1, 2].map(|_| rng.random_range(-1.0..1.0));
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt().max(1e-3);
        v.map(|c| c / n)
    }

    /// Every certified root of `R` (default starting points, tight intervals) has one of the
    /// circle's starting points within `tol` relative, and no start is left over: the starts
    /// are `R`'s roots up to the closed form's accuracy (`quartic_roots` keeps about 1e-7 of a
    /// small root next to a large one, and the map to `y` may amplify it; the first Aberth
    /// sweep repairs that), where a wrong correspondence would be off by order one.
    fn assert_starts_are_roots(p: &Problem, tol: f64) -> bool {
        let image = FloatImage::of(p).unwrap();
        let (_, _, r) = TrackedSystem::of(&image).subresultant_and_resultant();
        let Ok((mid, rad)) = midpoint_radius(&r) else {
            return false;
        };
        let Ok(roots) = certify_roots_midrad_with(&mid, &rad, RealRootWidth::Tight) else {
            return false;
        };
        let value = |v: &[Tracked; 3]| v.map(|t| t.value());
        let plain = circle_pair(&value(&image.a), &value(&image.j), &value(&image.b)).unwrap();
        let starts = resultant_starts(&plain).expect("starting points");
        // the tracked circles' values are the plain program's doubles, bit for bit
        if let Some(tracked) = circle_pair(&image.a, &image.j, &image.b) {
            assert_eq!(circle_values(&tracked), plain);
        }
        let mut centres: Vec<(f64, f64)> = roots.real.iter().map(|iv| (iv.mid(), 0.0)).collect();
        for z in &roots.non_real {
            if let crate::interval::IncludedRoot::NonReal { re, im, .. } = *z {
                centres.push((re, im));
            }
        }
        assert_eq!(centres.len(), 8);
        let mut used = [false; 8];
        for (re, im) in centres {
            let dist = |k: usize| f64::hypot(starts[k].0 - re, starts[k].1 - im);
            let best = (0..8)
                .filter(|&k| !used[k])
                .min_by(|&i, &k| dist(i).total_cmp(&dist(k)))
                .unwrap();
            assert!(
                dist(best) <= tol * (1.0 + f64::hypot(re, im)),
                "root {re} + {im}i: nearest start {:?} ({p:?})",
                starts[best]
            );
            used[best] = true;
        }
        true
    }

    /// The second tier on instance 20 of the peers' `float53` file (close pairs of roots of
    /// `R`): every narrowed interval lies inside its `f64` one, the exact `R` has opposite
    /// signs at its ends (checked here on rationals, independently of the dyadic evaluation),
    /// and it is a few ulps wide where the `f64` one was ~5e-9.
    #[test]
    #[allow(clippy::excessive_precision)] // the peer file's literals, verbatim
    fn exact_signs_narrow_the_roots_to_a_few_ulps() {
        let p = Problem::from_numbers(
            [
                4.3456711673554702e0,
                4.3890593630004568e0,
                8.1869905328362265e0,
            ]
            .map(Number::Float),
            [
                6.7440853363900777e-1,
                5.5711555735555107e-1,
                -4.8455689604761287e-1,
            ]
            .map(Number::Float),
            [
                -4.5684978975302267e-3,
                -9.9321646784420314e-1,
                1.1619026133908666e-1,
            ]
            .map(Number::Float),
            InputOptions::default(),
        )
        .unwrap();
        let mut an = analyse(&p, RealRootWidth::Tight).unwrap();
        let before = an.roots.real.clone();
        assert_eq!(before.len(), 8);
        assert!(before.iter().any(|iv| iv.width() > 1e-9));
        tighten_exactly(&p, &mut an);
        let r = p.resultant();
        let exact_sign = |x: f64| {
            let v = r.eval(&crate::exact::f64_exact(x).unwrap());
            i8::from(v > 0u32) - i8::from(v < 0u32)
        };
        for (old, new) in before.iter().zip(&an.roots.real) {
            assert!(
                old.lo <= new.lo && new.hi <= old.hi,
                "{new:?} outside {old:?}"
            );
            assert!(exact_sign(new.lo) * exact_sign(new.hi) < 0, "{new:?}");
            assert!(new.width() <= 64.0 * f64::EPSILON * new.hi.abs(), "{new:?}");
        }
    }

    #[test]
    fn circle_starting_points_are_the_roots_of_r() {
        let mut rng = ChaCha8Rng::seed_from_u64(17);
        let r = |rng: &mut ChaCha8Rng| {
            Rational::from_signeds(rng.random_range(-30i64..=30), rng.random_range(1i64..=25))
        };
        let (mut unit, mut float) = (0, 0);
        while unit < 200 {
            let (a, b) = (
                stereo(r(&mut rng), r(&mut rng)),
                stereo(r(&mut rng), r(&mut rng)),
            );
            let j = [1u32, 2, 3].map(Rational::from);
            if b[0] == 0u32 || b[1] == 0u32 || b[2] == 0u32 {
                continue;
            }
            let Ok(p) = Problem::new(j, a, b) else {
                continue;
            };
            if special_branch(&p, &FloatImage::of(&p).unwrap()) {
                continue;
            }
            unit += usize::from(assert_starts_are_roots(&p, 1e-5));
        }
        while float < 200 {
            let mut j: [f64; 3] = [0, 1, 2].map(|_| rng.random_range(0.1..10.0));
            j.sort_by(f64::total_cmp);
            let (a, b) = (float_unit(&mut rng), float_unit(&mut rng));
            let p = Problem::from_numbers(
                j.map(Number::Float),
                a.map(Number::Float),
                b.map(Number::Float),
                InputOptions::default(),
            );
            if let Ok(p) = p {
                float += usize::from(assert_starts_are_roots(&p, 1e-5));
            }
        }
    }
}

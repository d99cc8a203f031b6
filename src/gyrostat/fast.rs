//! The float filter: certified counts and orientations at `f64` speed, with an exact fallback.
//!
//! Everything here is a **proof in `f64` interval arithmetic** or an honest refusal:
//!
//! 1. The exact inputs (`J`, `a`, `b`, `J21`, `J32`) are enclosed in [`Interval`]s (tightest
//!    `f64` bounds; exact when the input is a double).
//! 2. `F1`, `F2` are built with interval coefficients (the formulas of
//!    [`ReducedSystem::new`](super::ReducedSystem::new)), and `R = Res_x(F1, F2)` from the
//!    fraction-free closed form for two quadratics,
//!    `R = (A1 C2 - A2 C1)^2 - (A1 B2 - A2 B1)(B1 C2 - B2 C1)`, as an [`IntervalPoly`]:
//!    no rational normalisation at all.
//! 3. All roots of `R` are certified by Aberth approximations and Weierstrass/Gerschgorin
//!    inclusion discs ([`certify_roots`]): exact number of real roots, each in an interval
//!    that holds no other root.
//! 4. At each real root `y*` the first subresultant gives `x* = -s10(y*)/s11(y*)` (certified
//!    when the enclosure of `s11` excludes 0), then `alpha`, `gamma`, `beta = gamma x alpha`,
//!    `k` and the quaternion in interval arithmetic; `b` versus the mirror is the certified sign
//!    of `a.beta`.
//! 5. For exactly unit inputs the orientation counts come from the circle quartics `g_b`,
//!    `g_b'` (as in the exact path), certified the same way, and the generic orientations must
//!    account for all of them.
//!
//! Any sign that the enclosures do not decide -- a leading coefficient that may vanish, roots
//! too close for `f64`, `s11(y*)` or `a.beta` not bounded away from zero, a special-branch
//! coincidence `+-a_i = a_alpha` or `+-a_i = a_gamma` (decided exactly on the input), counts
//! that do not match -- returns a [`FilterFailure`]; [`Problem::counts`](super::Problem::counts)
//! then runs the exact path. The answer is the same either way: the filter only changes the
//! speed. See `docs/theory.md` ("The float filter") for the inclusion theorem and the error
//! bounds.

use super::input::Problem;
use super::solve::{Counts, Realises};
use crate::exact::Rational;
use crate::interval::{certify_roots, InclusionFailure, Interval, IntervalPoly, RootInclusion};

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
}

/// One orientation from the float filter, every quantity as a rigorous [`Interval`] enclosure.
///
/// Guarantee: the exact equilibrium (for the exact rational inputs) lies inside every
/// enclosure. Typical widths are `1e-15 .. 1e-13` relative for well-conditioned roots.
#[derive(Clone, Debug, PartialEq)]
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

/// The instance carried into interval arithmetic once.
struct FloatImage {
    j: [Interval; 3],
    a: [Interval; 3],
    b: [Interval; 3],
    j21: Interval,
    j32: Interval,
}

fn iv(q: &Rational) -> Interval {
    Interval::from_rational(q)
}

impl FloatImage {
    fn of(p: &Problem) -> FloatImage {
        let j = p.moments().each_ref().map(iv);
        FloatImage {
            j,
            a: p.a().each_ref().map(iv),
            b: p.b().each_ref().map(iv),
            // J21, J32 on enclosures (no rational division): a few ulps wider, much cheaper
            j21: (j[1] - j[0]) / (j[2] - j[0]),
            j32: (j[2] - j[1]) / (j[2] - j[0]),
        }
    }
}

fn poly(c: &[Interval]) -> IntervalPoly {
    IntervalPoly::new(c.to_vec())
}

fn pt(x: f64) -> Interval {
    Interval::point(x)
}

/// `F1`, `F2` as `[C, B, A]` (coefficients of `x^0, x^1, x^2`, each a polynomial in `y`).
struct IntervalSystem {
    f1: [IntervalPoly; 3],
    f2: [IntervalPoly; 3],
}

impl IntervalSystem {
    fn of(f: &FloatImage) -> IntervalSystem {
        let [a1, a2, a3] = f.a;
        let [aa, _, ag] = f.b;
        let (j21, j32) = (f.j21, f.j32);
        let two = pt(2.0);
        let zero = pt(0.0);
        let ag2 = ag.sqr();
        let aa2 = aa.sqr();
        let f1 = [
            poly(&[ag2 - a1.sqr(), -(two * a1 * a2), ag2 - a2.sqr()]),
            poly(&[zero, two * a3 * j21 * a1, two * a3 * j21 * a2]),
            poly(&[zero, zero, j21.sqr() * (ag2 - a3.sqr())]),
        ];
        let f2 = [
            poly(&[aa2 - a3.sqr()]),
            poly(&[-(two * a3 * a2), two * a3 * a1 * j32]),
            poly(&[
                aa2 - a2.sqr(),
                two * a1 * a2 * j32,
                (aa2 - a1.sqr()) * j32.sqr(),
            ]),
        ];
        IntervalSystem { f1, f2 }
    }

    /// `(s11, s10)`: the first subresultant `s11 x + s10`, `s11 = A1 B2 - A2 B1`,
    /// `s10 = A1 C2 - A2 C1`.
    fn first_subresultant(&self) -> (IntervalPoly, IntervalPoly) {
        let [c1, b1, a1] = &self.f1;
        let [c2, b2, a2] = &self.f2;
        (a1.mul(b2).sub(&a2.mul(b1)), a1.mul(c2).sub(&a2.mul(c1)))
    }

    /// `R = s10^2 - s11 (B1 C2 - B2 C1)`.
    fn resultant(&self, s11: &IntervalPoly, s10: &IntervalPoly) -> IntervalPoly {
        let [c1, b1, _] = &self.f1;
        let [c2, b2, _] = &self.f2;
        let t = b1.mul(c2).sub(&b2.mul(c1));
        s10.mul(s10).sub(&s11.mul(&t))
    }
}

/// Exact test of the special-branch coincidences on the input.
fn special_branch(p: &Problem) -> bool {
    let b = p.b();
    p.a().iter().any(|ai| {
        let m = -ai.clone();
        *ai == b[0] || m == b[0] || *ai == b[2] || m == b[2]
    })
}

/// The circle quartic `g(t) = N_alpha(t) . J . N_gamma(t)` for the pointing `b` (see
/// [`Circle`](super::Circle)), with interval coefficients.
fn circle_quartic(f: &FloatImage, b: &[Interval; 3]) -> Result<IntervalPoly, FilterFailure> {
    let a = &f.a;
    let u = [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
    let n2 = u[0].sqr() + u[1].sqr() + u[2].sqr();
    if n2.contains(0.0) {
        return Err(FilterFailure::AntipodalPointing);
    }
    let two = pt(2.0);
    // columns alpha0 (k = 0) and gamma0 (k = 2) of the half-turn 2 u u^T / |u|^2 - I
    let col = |k: usize| -> [Interval; 3] {
        [0, 1, 2].map(|i| {
            let v = two * u[i] * u[k] / n2;
            if i == k {
                v - pt(1.0)
            } else {
                v
            }
        })
    };
    let numerator = |v: &[Interval; 3]| -> [IntervalPoly; 3] {
        let axv = icross(a, v);
        let av = idot(a, v);
        [0, 1, 2].map(|i| poly(&[v[i], two * axv[i], two * av * a[i] - v[i]]))
    };
    let na = numerator(&col(0));
    let ng = numerator(&col(2));
    let mut g = IntervalPoly::zero();
    for i in 0..3 {
        g = g.add(&na[i].mul(&ng[i]).scale(f.j[i]));
    }
    Ok(g)
}

/// Orientations realising `b` on its circle: real roots of `g` plus `t = infinity` when
/// `deg g < 4`. The filter requires `deg g = 4` certified (else the exact path decides).
fn circle_count(f: &FloatImage, b: &[Interval; 3]) -> Result<usize, FilterFailure> {
    let g = circle_quartic(f, b)?;
    if g.formal_degree() != Some(4) {
        return Err(FilterFailure::CircleQuartic(
            InclusionFailure::LeadingCoefficientMayVanish,
        ));
    }
    certify_roots(&g)
        .map(|r| r.real_count())
        .map_err(FilterFailure::CircleQuartic)
}

/// The circle counts for `b` and for the mirror `b'` (the same circle when `a_beta = 0`).
fn circle_counts(p: &Problem, f: &FloatImage) -> Result<(usize, usize), FilterFailure> {
    let nb = circle_count(f, &f.b)?;
    let nm = if p.b()[1] == 0u32 {
        nb
    } else {
        circle_count(f, &[f.b[0], -f.b[1], f.b[2]])?
    };
    Ok((nb, nm))
}

fn idot(u: &[Interval; 3], v: &[Interval; 3]) -> Interval {
    u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
}

fn icross(u: &[Interval; 3], v: &[Interval; 3]) -> [Interval; 3] {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

fn ijdot(j: &[Interval; 3], u: &[Interval; 3], v: &[Interval; 3]) -> Interval {
    j[0] * u[0] * v[0] + j[1] * u[1] * v[1] + j[2] * u[2] * v[2]
}

/// The analysed resultant branch of one instance.
struct Analysis {
    image: FloatImage,
    s11: IntervalPoly,
    s10: IntervalPoly,
    roots: RootInclusion,
}

fn analyse(p: &Problem) -> Result<Analysis, FilterFailure> {
    if p.b()[0] == 0u32 || p.b()[2] == 0u32 {
        return Err(FilterFailure::ResultantBranchAbsent);
    }
    if special_branch(p) {
        return Err(FilterFailure::SpecialBranch);
    }
    let image = FloatImage::of(p);
    let system = IntervalSystem::of(&image);
    let (s11, s10) = system.first_subresultant();
    let r = system.resultant(&s11, &s10);
    // an instance whose R has formal degree < 8 is special (a degree drop): exact path
    if r.formal_degree() != Some(8) {
        return Err(FilterFailure::Resultant(
            InclusionFailure::LeadingCoefficientMayVanish,
        ));
    }
    let roots = certify_roots(&r).map_err(FilterFailure::Resultant)?;
    Ok(Analysis {
        image,
        s11,
        s10,
        roots,
    })
}

/// The frame at a real root `y*` of `R`: `x*`, `alpha`, `beta`, `gamma` and which pointing it
/// realises (the certified sign of `a.beta`).
struct Frame {
    realises: Realises,
    x: Interval,
    alpha: [Interval; 3],
    beta: [Interval; 3],
    gamma: [Interval; 3],
}

/// At a real root `y*`: `x* = -s10/s11`, `xy = x* y*` and the denominators
/// `d1 = a.(1, y, -J21 x y)`, `d2 = a.(-J32 x y, x, 1)` of `gamma1`, `alpha3`, each certified
/// nonzero (else the filter declines).
struct CommonRoot {
    x: Interval,
    xy: Interval,
    d1: Interval,
    d2: Interval,
}

fn common_root(an: &Analysis, y: Interval) -> Result<CommonRoot, FilterFailure> {
    let s11 = an.s11.eval(y);
    if s11.contains(0.0) {
        return Err(FilterFailure::Undecided("s11(y*) (the common root x*)"));
    }
    let x = -(an.s10.eval(y) / s11);
    let f = &an.image;
    let [a1, a2, a3] = f.a;
    let xy = x * y;
    let d1 = a1 + a2 * y - a3 * f.j21 * xy;
    if d1.contains(0.0) {
        return Err(FilterFailure::Undecided("gamma1 (a.(1, y, -J21 x y))"));
    }
    let d2 = a3 + a2 * x - a1 * f.j32 * xy;
    if d2.contains(0.0) {
        return Err(FilterFailure::Undecided("alpha3 (a.(-J32 x y, x, 1))"));
    }
    Ok(CommonRoot { x, xy, d1, d2 })
}

fn frame_at(p: &Problem, an: &Analysis, y: Interval) -> Result<Frame, FilterFailure> {
    let CommonRoot { x, xy, d1, d2 } = common_root(an, y)?;
    let f = &an.image;
    let [aa, _, ag] = f.b;
    let g1 = ag / d1;
    let gamma = [g1, g1 * y, -(f.j21 * g1 * xy)];
    let al3 = aa / d2;
    let alpha = [-(f.j32 * al3 * xy), al3 * x, al3];
    let beta = icross(&gamma, &alpha);
    let realises = if p.b()[1] == 0u32 {
        Realises::Both
    } else {
        let s = idot(&f.a, &beta)
            .sign()
            .filter(|s| *s != 0)
            .ok_or(FilterFailure::Undecided("a.beta (b or mirror)"))?;
        let target = if p.b()[1] > 0u32 { 1 } else { -1 };
        if s == target {
            Realises::B
        } else {
            Realises::Mirror
        }
    };
    Ok(Frame {
        realises,
        x,
        alpha,
        beta,
        gamma,
    })
}

/// Which pointing the orientation at a real root `y*` realises, without building the frame:
/// with `u = (1, y, -J21 x y)`, `v = (-J32 x y, x, 1)`, `gamma = (a_gamma/d1) u` and
/// `alpha = (a_alpha/d2) v`, so `a.beta = a.(gamma x alpha) = a_gamma a_alpha det[a; u; v] /
/// (d1 d2)`, and its sign is the product of five certified signs.
fn realises_at(p: &Problem, an: &Analysis, y: Interval) -> Result<Realises, FilterFailure> {
    let CommonRoot { x, xy, d1, d2 } = common_root(an, y)?;
    if p.b()[1] == 0u32 {
        return Ok(Realises::Both);
    }
    let f = &an.image;
    let u = [pt(1.0), y, -(f.j21 * xy)];
    let v = [-(f.j32 * xy), x, pt(1.0)];
    let det = idot(&f.a, &icross(&u, &v))
        .sign()
        .filter(|s| *s != 0)
        .ok_or(FilterFailure::Undecided("a.beta (b or mirror)"))?;
    // d1, d2 exclude zero (common_root), so their signs are their endpoints' signs
    let sign_of = |i: Interval| if i.lo > 0.0 { 1i8 } else { -1 };
    let exact_sign = |q: &Rational| if *q > 0u32 { 1i8 } else { -1 };
    let s = exact_sign(&p.b()[2]) * exact_sign(&p.b()[0]) * sign_of(d1) * sign_of(d2) * det;
    let target = exact_sign(&p.b()[1]);
    Ok(if s == target {
        Realises::B
    } else {
        Realises::Mirror
    })
}

/// The full orientation at a real root `y*`: the frame, `k` and the quaternion.
fn reconstruct(
    p: &Problem,
    an: &Analysis,
    y: Interval,
    k_beta: Interval,
) -> Result<FloatOrientation, FilterFailure> {
    let Frame {
        realises,
        x,
        alpha,
        beta,
        gamma,
    } = frame_at(p, an, y)?;
    let j = &an.image.j;
    let ka = -ijdot(j, &alpha, &beta);
    let kg = pt(-4.0) * ijdot(j, &gamma, &beta);
    let k = [0, 1, 2].map(|i| ka * alpha[i] + k_beta * beta[i] + kg * gamma[i]);
    let quaternion = quaternion(&alpha, &beta, &gamma)?;
    Ok(FloatOrientation {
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

/// Shepperd's method on enclosures (the convention of the exact path).
fn quaternion(
    alpha: &[Interval; 3],
    beta: &[Interval; 3],
    gamma: &[Interval; 3],
) -> Result<[Interval; 4], FilterFailure> {
    let col = [alpha, beta, gamma];
    let c = |i: usize, j: usize| col[j][i];
    let one = pt(1.0);
    let sq = [
        one + c(0, 0) + c(1, 1) + c(2, 2),
        one + c(0, 0) - c(1, 1) - c(2, 2),
        one - c(0, 0) + c(1, 1) - c(2, 2),
        one - c(0, 0) - c(1, 1) + c(2, 2),
    ];
    let best = (0..4)
        .max_by(|&i, &k| sq[i].mid().total_cmp(&sq[k].mid()))
        .expect("4 candidates");
    let two_q = sq[best]
        .sqrt()
        .filter(|s| s.lo > 0.0)
        .ok_or(FilterFailure::Undecided("quaternion pivot"))?;
    let four_q = two_q * pt(2.0);
    let pair = |i: usize, k: usize| -> Interval {
        match (i.min(k), i.max(k)) {
            (0, 1) => c(2, 1) - c(1, 2),
            (0, 2) => c(0, 2) - c(2, 0),
            (0, 3) => c(1, 0) - c(0, 1),
            (1, 2) => c(0, 1) + c(1, 0),
            (1, 3) => c(0, 2) + c(2, 0),
            _ => c(1, 2) + c(2, 1),
        }
    };
    let mut q = [0, 1, 2, 3].map(|i| {
        if i == best {
            two_q * pt(0.5)
        } else {
            pair(best, i) / four_q
        }
    });
    // the convention w >= 0 needs the sign of w; when w may vanish (a near half-turn) the
    // exact path decides which of q, -q is reported, so the filter declines
    match q[0].sign() {
        Some(-1) => q = q.map(|x| -x),
        Some(_) => {}
        None => return Err(FilterFailure::Undecided("the sign of the quaternion's w")),
    }
    Ok(q)
}

/// Certified counts by the float filter, or the reason it declined.
///
/// Same meaning and guarantee as [`Problem::counts`](super::Problem::counts) (which calls this
/// first and falls back to the exact path on `Err`).
pub fn filtered_counts(p: &Problem) -> Result<Counts, FilterFailure> {
    let an = analyse(p)?;
    let real_roots = an.roots.real_count();
    if p.is_exactly_unit() {
        let (nb, nm) = circle_counts(p, &an.image)?;
        return Ok(Counts {
            real_roots: Some(real_roots),
            orientations_b: nb,
            orientations_mirror: nm,
            continuum: false,
        });
    }
    let (mut nb, mut nm) = (0, 0);
    for y in &an.roots.real {
        let realises = realises_at(p, &an, *y)?;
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

fn orientations_of(
    p: &Problem,
    an: &Analysis,
    k_beta: Interval,
) -> Result<Vec<FloatOrientation>, FilterFailure> {
    an.roots
        .real
        .iter()
        .map(|y| reconstruct(p, an, *y, k_beta))
        .collect()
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
    let an = analyse(p)?;
    let list = orientations_of(p, &an, iv(k_beta))?;
    if p.is_exactly_unit() {
        let (nb, nm) = circle_counts(p, &an.image)?;
        let gb = list
            .iter()
            .filter(|o| o.realises != Realises::Mirror)
            .count();
        let gm = list.iter().filter(|o| o.realises != Realises::B).count();
        if (gb, gm) != (nb, nm) {
            return Err(FilterFailure::OutsideGenericBranch);
        }
    }
    Ok(list)
}

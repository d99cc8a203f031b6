//! Certified inclusion of **all** complex roots of a real polynomial, in `f64`.
//!
//! The input is an [`IntervalPoly`] `P` (every real polynomial `p` with coefficients in the
//! boxes). The method:
//!
//! 1. **Approximate** all `n` roots of the midpoint polynomial by the Aberth-Ehrlich
//!    simultaneous iteration (starting points from the Newton polygon of the coefficient
//!    moduli, or the caller's: [`certify_roots_midrad_from`]), in plain `f64` complex
//!    arithmetic. Nothing is trusted yet.
//! 2. **Snap** approximations with a negligible imaginary part onto the real axis.
//! 3. **Prove** with the Weierstrass corrections
//!    `W_i = p(z_i) / (p_n prod_{j != i} (z_i - z_j))`. By Lagrange interpolation,
//!    `p(z)/p_n = prod (z - z_j) + sum_i W_i prod_{j != i} (z - z_j)`, the characteristic
//!    polynomial of `diag(z) - 1 W^T`; Gerschgorin's theorem on its columns puts the roots in
//!    the discs `D(z_i - W_i, (n-1)|W_i|)`, each connected component of `k` discs holding
//!    exactly `k` roots (Braess-Hadeler; Carstensen 1991). These discs lie inside
//!    `D(z_i, n|W_i|)`. We bound `|W_i|` from above **for every `p` in the box**: `|p(z_i)|`
//!    by the computed Horner value plus a rigorous a-priori bound on its rounding error and on
//!    the coefficient radii, `|p_n|` from below by the mignitude of the leading interval, and
//!    the distances `|z_i - z_j|` from below with directed rounding. If the discs
//!    `D(z_i, rho_i)`, `rho_i >= n|W_i|`, are pairwise disjoint, each holds exactly one root.
//! 4. **Classify**: a disc centred on the real axis holds a real root (its root's conjugate is a
//!    root in the same disc, and the disc holds only one); a disc that does not meet the real
//!    axis holds a non-real root. The real roots are then **tightened** by a sign test at two
//!    points close to the centre (with the same rigorous evaluation bound).
//!
//! Every failure (leading interval containing zero, non-convergence, overlapping discs, a disc
//! straddling the real axis) is reported as an [`InclusionFailure`]; the caller falls back to
//! exact arithmetic. A success is a proof: the number of real roots is exact and every real
//! root lies in its interval, which contains no other root of any `p` in the box.
//!
//! Rounding-error bounds (unit roundoff `u = 2^-53`, round to nearest, no FMA contraction):
//! for Horner's rule in complex arithmetic each step multiplies (error `<= sqrt(2) gamma_2`,
//! Higham, *Accuracy and Stability*, Lemma 3.5) and adds (error `<= u`), so
//! `|fl(p(z)) - p(z)| <= ((1 + 4u)^(n+1) - 1) sum |p_k| |z|^k`, which we bound by
//! `5 (n+1) u sum |p_k||z|^k`; for real `z`, `3 (n+1) u` (Higham, eq. (5.3), with margin).
//! An absolute term `4 (n+1) * 2^-1022` covers gradual underflow.
//!
//! # Layout
//!
//! `approximation.rs` (step 1, the Aberth iteration), `proof.rs` (steps 2-4 up to the
//! classification, and the general discs of [`inclusion_discs`]), `tightening.rs` (the real
//! roots narrowed), `evaluation.rs` (the coefficient box and the rounding-error bounds they all
//! use). This file holds the result types and the entry points. Each numerical constant is
//! named where it is used, with the reason its value is safe.

mod approximation;
mod evaluation;
mod proof;
#[cfg(test)]
mod tests;
mod tightening;

pub use approximation::approximate_roots;
pub(crate) use proof::inclusion_discs;
pub use tightening::tighten_real_roots;

use super::poly::IntervalPoly;
use super::{pred as down, succ as up, Interval};
use approximation::aberth;
use evaluation::{MidRad, C};
use proof::prove;
use smallvec::SmallVec;

/// The constant-degree kernels (iteration and proof, points side by side in stack arrays)
/// cover degrees `2..=MAX_FIXED_DEGREE`; above, the general loops run. 8 is the degree of the
/// gyrostat's resultant; the value only chooses code paths, both equally rigorous.
const MAX_FIXED_DEGREE: usize = 8;

/// Unit roundoff of `f64`.
const U: f64 = f64::EPSILON / 2.0;

/// One root of a real polynomial, certified.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IncludedRoot {
    /// A real root in this interval, which holds no other root.
    Real(Interval),
    /// A non-real root in the disc `|z - (re + i im)| <= radius`, which does not meet the real
    /// axis and holds no other root (its conjugate is in the conjugate disc).
    NonReal {
        /// Real part of the centre.
        re: f64,
        /// Imaginary part of the centre.
        im: f64,
        /// Radius (rounded up).
        radius: f64,
    },
}

/// Why the float filter could not certify the roots (the caller must use exact arithmetic).
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum InclusionFailure {
    /// The leading coefficient's interval contains zero: the degree is not certain.
    #[error("the leading coefficient may vanish (its enclosure contains 0)")]
    LeadingCoefficientMayVanish,
    /// A coefficient is infinite, or an evaluation overflowed.
    #[error("a coefficient or an evaluation is not finite")]
    NonFinite,
    /// The Aberth iteration did not converge (typically multiple or clustered roots).
    #[error("the root approximations did not converge (multiple or clustered roots)")]
    NotConverged,
    /// Two inclusion discs overlap: the roots are too close to be separated in `f64`.
    #[error("two inclusion discs overlap (roots too close to separate in f64)")]
    DiscsOverlap,
    /// A disc around a non-real approximation meets the real axis.
    #[error("a root near the real axis cannot be classified as real or non-real in f64")]
    RealAxisUndecided,
}

/// All roots of a real interval polynomial, certified (see the module documentation).
#[derive(Clone, Debug, PartialEq)]
pub struct RootInclusion {
    /// The real roots, in increasing order, each in an interval holding no other root.
    pub real: Vec<Interval>,
    /// The non-real roots, in conjugate pairs.
    pub non_real: Vec<IncludedRoot>,
}

impl RootInclusion {
    /// The number of distinct real roots (all roots are simple when the inclusion succeeds).
    pub fn real_count(&self) -> usize {
        self.real.len()
    }
}

/// Inline capacity of the small buffers: a degree-8 resultant (9 coefficients, 8 roots) and the
/// circle quartics never touch the heap; higher degrees spill transparently.
const INLINE: usize = MAX_FIXED_DEGREE + 1;
type Buf<T> = SmallVec<[T; INLINE]>;

/// Certifies all roots of `p` (see the module documentation).
///
/// ```
/// use resultant_toolkit::interval::{certify_roots, Interval, IntervalPoly};
/// // (x - 1)(x - 2)(x^2 + 1) = x^4 - 3x^3 + 3x^2 - 3x + 2
/// let p = IntervalPoly::new([2.0, -3.0, 3.0, -3.0, 1.0].map(Interval::point).to_vec());
/// let roots = certify_roots(&p).unwrap();
/// assert_eq!(roots.real_count(), 2);
/// assert!(roots.real[0].contains(1.0) && roots.real[1].contains(2.0));
/// assert_eq!(roots.non_real.len(), 2);
/// ```
pub fn certify_roots(p: &IntervalPoly) -> Result<RootInclusion, InclusionFailure> {
    let Some(n) = p.formal_degree() else {
        // the zero polynomial has every number as a root: not a finite root set
        return Err(InclusionFailure::LeadingCoefficientMayVanish);
    };
    let lead = p.coeff(n);
    if lead.contains(0.0) {
        return Err(InclusionFailure::LeadingCoefficientMayVanish);
    }
    if p.has_infinite_coefficient() {
        return Err(InclusionFailure::NonFinite);
    }
    if n == 0 {
        return Ok(RootInclusion {
            real: Vec::new(),
            non_real: Vec::new(),
        });
    }
    if n == 1 {
        let root = -(p.coeff(0) / lead);
        if !root.lo.is_finite() || !root.hi.is_finite() {
            return Err(InclusionFailure::NonFinite);
        }
        return Ok(RootInclusion {
            real: vec![root],
            non_real: Vec::new(),
        });
    }
    certify_midrad(&MidRad::of(p), lead.mig(), RealRootWidth::Tight, None)
}

/// Certifies all roots of every real polynomial `sum p_k x^k` with `|p_k - mid[k]| <= rad[k]`
/// (a midpoint-radius coefficient box; `rad[k] >= 0`, lowest degree first). The same
/// guarantee as [`certify_roots`], which it implements; this form saves building intervals
/// when the caller already has midpoints and rigorous radii (the float filter).
///
/// ```
/// use resultant_toolkit::interval::certify_roots_midrad;
/// // x^2 - 2, the constant known to within 1e-12
/// let roots = certify_roots_midrad(&[-2.0, 0.0, 1.0], &[1e-12, 0.0, 0.0]).unwrap();
/// assert_eq!(roots.real_count(), 2);
/// assert!(roots.real[1].contains(2f64.sqrt()));
/// ```
pub fn certify_roots_midrad(mid: &[f64], rad: &[f64]) -> Result<RootInclusion, InclusionFailure> {
    certify_roots_midrad_with(mid, rad, RealRootWidth::Tight)
}

/// How narrow [`certify_roots_midrad_with`] makes the real roots' intervals.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RealRootWidth {
    /// The real extent of each root's inclusion disc: isolating (exactly one root of every
    /// polynomial of the box), typically some ten times wider than [`RealRootWidth::Tight`],
    /// and free -- enough when only the count, or signs at the roots, are needed.
    Disc,
    /// Narrowed inside the disc to where the certified signs of the polynomial change
    /// (typically a few ulps for a well-conditioned root); see [`tighten_real_roots`].
    Tight,
}

/// [`certify_roots_midrad`] with a choice of how narrow the real roots' intervals are made;
/// every other guarantee is the same. [`tighten_real_roots`] narrows [`RealRootWidth::Disc`]
/// results later, when they turn out to be needed.
///
/// ```
/// use resultant_toolkit::interval::{certify_roots_midrad_with, tighten_real_roots, RealRootWidth};
/// let (mid, rad) = ([-2.0, 0.0, 1.0], [1e-15, 0.0, 0.0]);
/// let mut roots = certify_roots_midrad_with(&mid, &rad, RealRootWidth::Disc).unwrap();
/// let disc = roots.real[1];
/// tighten_real_roots(&mid, &rad, &mut roots);
/// assert!(disc.lo() <= roots.real[1].lo() && roots.real[1].hi() <= disc.hi());
/// assert!(roots.real[1].contains(2f64.sqrt()));
/// ```
pub fn certify_roots_midrad_with(
    mid: &[f64],
    rad: &[f64],
    width: RealRootWidth,
) -> Result<RootInclusion, InclusionFailure> {
    certify_box(mid, rad, width, None)
}

/// [`certify_roots_midrad_with`] with the Aberth iteration started from `starts`, one
/// approximation `(re, im)` per root (for instance the closed-form roots of factors the
/// polynomial nearly has, [`quartic_roots`](super::quartic_roots)), instead of the Newton
/// polygon's circles. Good starting points save most of the iteration (a sweep or two instead
/// of about nine for a degree-8 polynomial); bad ones cost at most a restart from the default
/// points, when the iteration does not converge from them or the proof fails at the points it
/// reaches. Every guarantee is the same: the starting points are never trusted, only the
/// proof.
///
/// Panics when `starts` does not hold one point per root (`mid.len() - 1`).
///
/// ```
/// use resultant_toolkit::interval::{certify_roots_midrad_from, RealRootWidth};
/// // (x^2 - 2)(x^2 + 1), started near its roots
/// let (mid, rad) = ([-2.0, 0.0, -1.0, 0.0, 1.0], [0.0; 5]);
/// let starts = [(1.4, 0.0), (-1.4, 0.0), (0.0, 1.1), (0.0, -1.1)];
/// let roots = certify_roots_midrad_from(&mid, &rad, RealRootWidth::Tight, &starts).unwrap();
/// assert_eq!(roots.real_count(), 2);
/// assert!(roots.real[1].contains(2f64.sqrt()));
/// ```
pub fn certify_roots_midrad_from(
    mid: &[f64],
    rad: &[f64],
    width: RealRootWidth,
    starts: &[(f64, f64)],
) -> Result<RootInclusion, InclusionFailure> {
    assert_eq!(
        starts.len() + 1,
        mid.len(),
        "one starting point per root (the degree)"
    );
    let z: Buf<C> = starts.iter().map(|&(re, im)| C::new(re, im)).collect();
    certify_box(mid, rad, width, Some(&z))
}

/// The body of [`certify_roots_midrad_with`] and [`certify_roots_midrad_from`].
fn certify_box(
    mid: &[f64],
    rad: &[f64],
    width: RealRootWidth,
    starts: Option<&[C]>,
) -> Result<RootInclusion, InclusionFailure> {
    assert_eq!(mid.len(), rad.len(), "one radius per coefficient");
    let coeff = |k: usize| Interval {
        lo: down(mid[k] - rad[k]),
        hi: up(mid[k] + rad[k]),
    };
    let n = match mid.len().checked_sub(1) {
        Some(n) if n >= 2 => n,
        // no coefficients, or degree 0 or 1: the general entry
        _ => return certify_roots(&IntervalPoly::new((0..mid.len()).map(coeff).collect())),
    };
    let lead = coeff(n);
    if lead.contains(0.0) {
        return Err(InclusionFailure::LeadingCoefficientMayVanish);
    }
    if (0..=n).any(|k| {
        let c = coeff(k);
        !(c.lo.is_finite() && c.hi.is_finite() && rad[k].is_finite()) || rad[k] < 0.0
    }) {
        return Err(InclusionFailure::NonFinite);
    }
    certify_midrad(&midrad_box(mid, rad), lead.mig(), width, starts)
}

/// The [`MidRad`] of a finite coefficient box (each radius rounded up once more, so that the
/// box is certainly covered whatever rounding produced `rad`).
fn midrad_box(mid: &[f64], rad: &[f64]) -> MidRad {
    let rad_up: Buf<f64> = rad
        .iter()
        .map(|&r| if r == 0.0 { 0.0 } else { up(r) })
        .collect();
    MidRad::with_radii(mid.iter().copied().collect(), &rad_up)
}

/// The certification proper (degree `n >= 2`, leading coefficients bounded below in modulus by
/// `lead_low > 0`, all finite).
fn certify_midrad(
    mr: &MidRad,
    lead_low: f64,
    width: RealRootWidth,
    starts: Option<&[C]>,
) -> Result<RootInclusion, InclusionFailure> {
    if starts.is_some() {
        let (z, converged) = aberth(mr, starts);
        if converged {
            if let Ok(roots) = prove(mr, lead_low, &z, converged, width) {
                return Ok(roots);
            }
        }
        // the caller's points led nowhere (coincident, far off), or to points the proof
        // rejects (two of them on one root): the default ones decide
    }
    let (z, converged) = aberth(mr, None);
    prove(mr, lead_low, &z, converged, width)
}

//! Tightening: the real roots' intervals narrowed inside their isolating discs to where the
//! certified signs of every polynomial of the box change.
//!
//! The constants below only choose the trial widths; none affects the guarantee, because a
//! trial interval is kept only when it lies inside the isolating disc and the polynomial has
//! certified opposite signs at its ends (then it holds the disc's one root), and every other
//! outcome keeps the disc.

use super::evaluation::MidRad;
use super::{midrad_box, RootInclusion};
use crate::interval::{pred as down, succ as up, Interval};

/// The first trial half-width is at least this many ulps (`f64::EPSILON |x|`) of the centre:
/// narrower intervals cannot have two distinct representable ends on a well-conditioned root.
const MIN_HALF_WIDTH_ULPS: f64 = 4.0;

/// The first trial half-width is at least this multiple of `noise / |slope|`, the distance
/// over which the linear part of the polynomial outgrows its evaluation error bound: at twice
/// that distance the signs are typically decidable.
const FIRST_GUESS_NOISE: f64 = 2.0;

/// The trial half-width grows by this factor per round until the signs differ or the trial
/// leaves the disc (so every root ends within `log_4(disc / first guess)` rounds).
const WIDTH_GROWTH: f64 = 4.0;

/// Narrows every real root's interval in `roots` (as from [`certify_roots_midrad_with`](super::certify_roots_midrad_with) on
/// the same box `mid +- rad`) to where the certified signs of every polynomial of the box
/// change, as [`RealRootWidth::Tight`](super::RealRootWidth::Tight) does. Each new interval lies inside the old one, and
/// holds its root whenever the old one isolated it (a sign change inside an interval that
/// holds exactly one root encloses that root); an interval that cannot be narrowed is kept.
pub fn tighten_real_roots(mid: &[f64], rad: &[f64], roots: &mut RootInclusion) {
    assert_eq!(mid.len(), rad.len(), "one radius per coefficient");
    let finite = mid.iter().chain(rad).all(|x| x.is_finite());
    if mid.len() < 3 || !finite {
        return;
    }
    let mr = midrad_box(mid, rad);
    // an interval that is not finite gets no centre (NaN), and is kept as it is
    let centres: Vec<f64> = roots
        .real
        .iter()
        .map(|iv| {
            if iv.lo.is_finite() && iv.hi.is_finite() {
                iv.mid()
            } else {
                f64::NAN
            }
        })
        .collect();
    tighten_all(&mr, &centres, &mut roots.real);
}

/// Up to this many roots are tightened side by side (two evaluation points each).
pub(super) const TIGHTEN_LANES: usize = 8;

/// The real root in `discs[i]` (an interval that holds exactly one root, with `centres[i]`
/// inside it) lies in any subinterval at whose ends every polynomial of the box has opposite,
/// certified signs; for each root, try a few widths about its centre from a few ulps upwards
/// and keep the smallest that works (an interval that cannot be narrowed is kept).
///
/// The roots are handled [`TIGHTEN_LANES`] at a time, the evaluations at both ends of every
/// pending root in one pass ([`MidRad::signs_at`]): independent Horner chains side by side,
/// where one root at a time would wait on each step of a single chain.
#[inline(always)]
pub(super) fn tighten_all(mr: &MidRad, centres: &[f64], discs: &mut [Interval]) {
    for (cs, ds) in centres
        .chunks(TIGHTEN_LANES)
        .zip(discs.chunks_mut(TIGHTEN_LANES))
    {
        tighten_group(mr, cs, ds);
    }
}

#[inline(always)]
fn tighten_group(mr: &MidRad, centres: &[f64], discs: &mut [Interval]) {
    const M: usize = TIGHTEN_LANES;
    let m = centres.len();
    let (mut x, mut delta, mut rho) = ([0.0; M], [0.0; M], [0.0; M]);
    let mut pending = [false; M];
    x[..m].copy_from_slice(centres);
    // first guess: twice the evaluation error over the slope (the width at which the signs
    // become decidable), at least 4 ulps
    let (_, slope, noise) = mr.real_horner_at::<M, true>(&x);
    for i in 0..m {
        let d = discs[i];
        rho[i] = (d.hi - x[i]).max(x[i] - d.lo);
        delta[i] = (MIN_HALF_WIDTH_ULPS * f64::EPSILON * x[i].abs())
            .max(FIRST_GUESS_NOISE * noise[i] / slope[i].abs())
            .max(f64::MIN_POSITIVE);
        // (an interval with infinite or NaN ends, from a caller of tighten_real_roots, is
        // kept as it is)
        pending[i] = d.lo != d.hi && delta[i].is_finite() && rho[i].is_finite();
    }
    let (mut lo, mut hi) = ([0.0; M], [0.0; M]);
    while pending.iter().any(|p| *p) {
        for i in 0..m {
            if !pending[i] {
                continue;
            }
            lo[i] = down(x[i] - delta[i]);
            hi[i] = up(x[i] + delta[i]);
            // widths beyond the disc: keep the disc (delta grows by [`WIDTH_GROWTH`] each round, so every
            // lane ends here or with a sign change)
            let inside = delta[i] < rho[i] && lo[i] >= discs[i].lo && hi[i] <= discs[i].hi;
            if !inside {
                pending[i] = false;
            }
        }
        let (sl, sh) = (mr.signs_at(&lo), mr.signs_at(&hi));
        for i in 0..m {
            if !pending[i] {
                continue;
            }
            if sl[i] * sh[i] < 0 {
                discs[i] = Interval {
                    lo: lo[i],
                    hi: hi[i],
                };
                pending[i] = false;
            } else {
                delta[i] *= WIDTH_GROWTH;
            }
        }
    }
}

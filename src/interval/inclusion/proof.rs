//! The proof: inclusion discs from the Weierstrass corrections at the approximations
//! (Gerschgorin on the Weierstrass matrix, Braess-Hadeler, Carstensen 1991), their
//! disjointness, and the classification of the roots as real or non-real.

use super::approximation::aberth;
use super::evaluation::{abs_up, dist2_down, dist_down, MidRad, C};
use super::tightening::tighten_all;
use super::{
    midrad_box, Buf, IncludedRoot, InclusionFailure, RealRootWidth, RootInclusion, MAX_FIXED_DEGREE,
};
use crate::interval::{pred as down, succ as up, Interval};
use smallvec::SmallVec;

/// An approximation with `|Im z| <= SNAP_REL |z|` is snapped onto the real axis before the
/// proof. Safe for any value: a disc centred on the axis that is proved to hold exactly one
/// root holds a real one (a non-real root's conjugate would be a second root in the same
/// disc), so a wrong snap cannot produce a wrong answer, only a failed proof.
const SNAP_REL: f64 = 1e-7;

/// Snaps the nearly real approximations onto the real axis (see [`SNAP_REL`]).
fn snap_to_axis(z: &mut [C]) {
    for c in z.iter_mut() {
        if c.im.abs() <= SNAP_REL * c.abs() {
            c.im = 0.0;
        }
    }
}

/// The proof of [`certify_midrad`](super::certify_midrad) at the approximations `z` (one per root), compiled for
/// AVX2 where the processor has it (see [`with_avx2`](crate::interval::with_avx2)).
pub(super) fn prove(
    mr: &MidRad,
    lead_low: f64,
    z: &[C],
    converged: bool,
    width: RealRootWidth,
) -> Result<RootInclusion, InclusionFailure> {
    with_avx2!(prove_body(mr: &MidRad, lead_low: f64, z: &[C], converged: bool, width: RealRootWidth) -> Result<RootInclusion, InclusionFailure>)
}

#[inline(always)]
fn prove_body(
    mr: &MidRad,
    lead_low: f64,
    z: &[C],
    converged: bool,
    width: RealRootWidth,
) -> Result<RootInclusion, InclusionFailure> {
    let n = mr.degree();
    if z.len() != n || z.iter().any(|c| !c.is_finite()) {
        return Err(InclusionFailure::NotConverged);
    }
    let mut z: Buf<C> = z.iter().copied().collect();
    // snap nearly real approximations onto the axis (a wrong snap only makes the proof fail)
    snap_to_axis(&mut z);
    let failure = if converged {
        InclusionFailure::DiscsOverlap
    } else {
        InclusionFailure::NotConverged
    };
    // constant degrees: the points side by side in stack arrays
    #[inline(always)]
    fn fixed<const N: usize>(
        mr: &MidRad,
        lead_low: f64,
        z: &[C],
        failure: InclusionFailure,
    ) -> Result<Buf<f64>, InclusionFailure> {
        Ok(Buf::from_slice(&radii_fixed::<N>(
            mr, lead_low, z, failure,
        )?))
    }
    let radius = match n {
        2 => fixed::<2>(mr, lead_low, &z, failure)?,
        3 => fixed::<3>(mr, lead_low, &z, failure)?,
        4 => fixed::<4>(mr, lead_low, &z, failure)?,
        5 => fixed::<5>(mr, lead_low, &z, failure)?,
        6 => fixed::<6>(mr, lead_low, &z, failure)?,
        7 => fixed::<7>(mr, lead_low, &z, failure)?,
        8 => fixed::<8>(mr, lead_low, &z, failure)?,
        _ => radii_general(mr, lead_low, &z, failure)?,
    };
    classify(mr, &z, &radius, width)
}

/// The inclusion radii `n |p(z_i)| / (|c_n| prod_{j != i} |z_i - z_j|)` (every bound
/// rounded the safe way: `|p(z_i)|` up over the whole box, the distances and the product
/// down), after checking that the discs are pairwise disjoint; `failure` when they are not
/// or a denominator is not positive. One point at a time: the reference for
/// [`radii_fixed`], and the path for degrees above 8.
pub(super) fn radii_general(
    mr: &MidRad,
    lead_low: f64,
    z: &[C],
    failure: InclusionFailure,
) -> Result<Buf<f64>, InclusionFailure> {
    let n = z.len();
    let nf = n as f64;
    // lower bounds of the pairwise distances, computed once
    let mut dist = vec![0.0; n * n];
    for i in 0..n {
        for j in (i + 1)..n {
            let d = dist_down(z[i], z[j]);
            dist[i * n + j] = d;
            dist[j * n + i] = d;
        }
    }
    let mut radius: Buf<f64> = SmallVec::from_elem(0.0, n);
    for i in 0..n {
        let num = mr.abs_value_bound(z[i]);
        let mut den = lead_low;
        for j in 0..n {
            if j != i {
                den = down(den * dist[i * n + j]);
            }
        }
        if !num.is_finite() || den.is_nan() {
            return Err(InclusionFailure::NonFinite);
        }
        if den <= 0.0 {
            return Err(failure);
        }
        radius[i] = up(nf * up(num / den));
        if !radius[i].is_finite() {
            return Err(InclusionFailure::NotConverged);
        }
    }
    for i in 0..n {
        for j in (i + 1)..n {
            if dist[i * n + j] <= up(radius[i] + radius[j]) {
                return Err(failure);
            }
        }
    }
    Ok(radius)
}

/// [`radii_general`] for a constant degree `N`, written across the points (as
/// [`aberth_fixed`](super::approximation::aberth_fixed)): `|p(z_i)|` bounded at all points at once (complex Horner's rule, which
/// at a real point computes exactly the real rule's values, with the real or the complex
/// error terms lane by lane), and the pairs `(i, i + s mod N)` taken by shifts `s`. The
/// product of the distances is formed in the order of the shifts rather than of `j`, so the
/// radii may differ from [`radii_general`]'s in the last bits; both are rigorous.
#[inline(always)]
pub(super) fn radii_fixed<const N: usize>(
    mr: &MidRad,
    lead_low: f64,
    z: &[C],
    failure: InclusionFailure,
) -> Result<[f64; N], InclusionFailure> {
    let (c, er, ec) = (
        &mr.mid[..N + 1],
        &mr.err_real[..N + 1],
        &mr.err_complex[..N + 1],
    );
    let (mut zr, mut zi, mut real) = ([0.0; N], [0.0; N], [false; N]);
    for i in 0..N {
        zr[i] = z[i].re;
        zi[i] = z[i].im;
        real[i] = z[i].im == 0.0;
    }
    // |p(z_i)| over the box: Horner's rule and the bound of its error (MidRad::abs_value_bound)
    let (mut pr, mut pi) = ([c[N]; N], [0.0; N]);
    let (mut t, mut s) = ([0.0; N], [0.0; N]);
    for i in 0..N {
        t[i] = if real[i] {
            zr[i].abs()
        } else {
            abs_up(C::new(zr[i], zi[i]))
        };
        s[i] = if real[i] { er[N] } else { ec[N] };
    }
    for k in (0..N).rev() {
        for i in 0..N {
            let re = pr[i] * zr[i] - pi[i] * zi[i];
            let im = pr[i] * zi[i] + pi[i] * zr[i];
            pr[i] = re + c[k];
            pi[i] = im + 0.0;
            s[i] = s[i] * t[i] + if real[i] { er[k] } else { ec[k] };
        }
    }
    let mut num = [0.0; N];
    let mut finite = true;
    for i in 0..N {
        let e = MidRad::inflated(s[i], N);
        let value = if real[i] {
            pr[i].abs()
        } else {
            abs_up(C::new(pr[i], pi[i]))
        };
        num[i] = up(value + e);
        finite &= num[i].is_finite();
    }
    if !finite {
        return Err(InclusionFailure::NonFinite);
    }
    // the squared distances to the point `shift` places on (mod N: the points twice over, so
    // that every shift is a contiguous slice), rounded down, and their product: then one
    // square root per point instead of one per pair
    let (mut zr2, mut zi2) = ([0.0; 2 * MAX_FIXED_DEGREE], [0.0; 2 * MAX_FIXED_DEGREE]);
    zr2[..N].copy_from_slice(&zr);
    zr2[N..2 * N].copy_from_slice(&zr);
    zi2[..N].copy_from_slice(&zi);
    zi2[N..2 * N].copy_from_slice(&zi);
    let mut den2 = [down(lead_low * lead_low); N];
    let mut dist2 = [[0.0; N]; N];
    for (shift, d2) in dist2.iter_mut().enumerate().skip(1) {
        let (wr, wi) = (&zr2[shift..shift + N], &zi2[shift..shift + N]);
        for i in 0..N {
            d2[i] = dist2_down(zr[i] - wr[i], zi[i] - wi[i]);
            den2[i] = down(den2[i] * d2[i]);
        }
    }
    let (mut radius, mut radius2) = ([0.0; N], [0.0; 2 * MAX_FIXED_DEGREE]);
    let (mut positive, mut nan) = (true, false);
    for i in 0..N {
        // the correctly rounded square root, one step down
        let den = down(den2[i].max(0.0).sqrt());
        nan |= den2[i].is_nan();
        positive &= den > 0.0;
        radius[i] = up(N as f64 * up(num[i] / den));
    }
    if nan {
        return Err(InclusionFailure::NonFinite);
    }
    if !positive {
        return Err(failure);
    }
    if radius.iter().any(|r| !r.is_finite()) {
        return Err(InclusionFailure::NotConverged);
    }
    radius2[..N].copy_from_slice(&radius);
    radius2[N..2 * N].copy_from_slice(&radius);
    // disjoint: |z_i - z_j|^2 > (r_i + r_j)^2, both sides rounded the safe way
    let mut apart = true;
    for (shift, d2) in dist2.iter().enumerate().skip(1) {
        let rj = &radius2[shift..shift + N];
        for i in 0..N {
            let sum = up(radius[i] + rj[i]);
            apart &= d2[i] > up(sum * sum);
        }
    }
    if apart {
        Ok(radius)
    } else {
        Err(failure)
    }
}

/// The certified roots from disjoint inclusion discs: a disc centred on the real axis holds a
/// real root (the polynomials are real, so a non-real root's conjugate would be a second root
/// in the same disc), a disc clear of the axis a non-real one; a disc centred off the axis
/// that touches it is undecided. The real ones are tightened when `width` asks for it.
#[inline(always)]
fn classify(
    mr: &MidRad,
    z: &[C],
    radius: &[f64],
    width: RealRootWidth,
) -> Result<RootInclusion, InclusionFailure> {
    let n = z.len();
    let mut real = Vec::with_capacity(n);
    let mut non_real = Vec::with_capacity(n);
    let mut centres: Buf<f64> = Buf::new();
    for i in 0..n {
        if z[i].im == 0.0 {
            let disc = if radius[i] == 0.0 {
                Interval::point(z[i].re)
            } else {
                Interval {
                    lo: down(z[i].re - radius[i]),
                    hi: up(z[i].re + radius[i]),
                }
            };
            real.push(disc);
            centres.push(z[i].re);
        } else if z[i].im.abs() > radius[i] {
            non_real.push(IncludedRoot::NonReal {
                re: z[i].re,
                im: z[i].im,
                radius: radius[i],
            });
        } else {
            return Err(InclusionFailure::RealAxisUndecided);
        }
    }
    if width == RealRootWidth::Tight {
        tighten_all(mr, &centres, &mut real);
    }
    real.sort_by(|a, b| a.lo.total_cmp(&b.lo));
    Ok(RootInclusion { real, non_real })
}

/// One inclusion disc `|z - (re + i im)| <= radius` of [`inclusion_discs`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Disc {
    /// Real part of the centre.
    pub(crate) re: f64,
    /// Imaginary part of the centre (exactly `0.0` for a centre on the real axis).
    pub(crate) im: f64,
    /// Radius, rounded up.
    pub(crate) radius: f64,
}

/// Inclusion discs for **all** roots of every real polynomial `sum p_k x^k` with
/// `|p_k - mid[k]| <= rad[k]` (degree `n = mid.len() - 1 >= 2`), at the Aberth approximations,
/// **without** requiring the discs to be disjoint: the general form of the proof of
/// [`certify_roots`](super::certify_roots) for the general-polynomial filter (`roots::real_roots`).
///
/// The discs are `D(z_i, n |W_i|)` with the same rigorous bounds as in [`certify_roots`](super::certify_roots)
/// (`|p(z_i)|` up over the whole box, distances and the leading coefficient down). They contain
/// the Gerschgorin discs of the Weierstrass matrix, so (Braess-Hadeler, Carstensen 1991) every
/// connected component of their union made of `k` discs holds exactly `k` roots counted with
/// multiplicity, for every polynomial of the box; the union holds all `n` roots. This holds for
/// any pairwise distinct points `z_i`, converged or not; convergence only makes the discs small.
/// Approximations with a negligible imaginary part are snapped onto the real axis first (as in
/// [`certify_roots`](super::certify_roots)), so a disc with `im == 0.0` is centred on the axis.
///
/// Errors: the leading coefficient's interval contains zero, a non-finite coefficient or
/// bound, or two approximations that coincide (no finite radius).
pub(crate) fn inclusion_discs(mid: &[f64], rad: &[f64]) -> Result<Vec<Disc>, InclusionFailure> {
    assert_eq!(mid.len(), rad.len(), "one radius per coefficient");
    let n = mid.len().saturating_sub(1);
    assert!(n >= 2, "inclusion_discs needs degree 2 or more");
    if mid.iter().chain(rad).any(|x| !x.is_finite()) || rad.iter().any(|r| *r < 0.0) {
        return Err(InclusionFailure::NonFinite);
    }
    let lead = Interval {
        lo: down(mid[n] - rad[n]),
        hi: up(mid[n] + rad[n]),
    };
    if lead.contains(0.0) {
        return Err(InclusionFailure::LeadingCoefficientMayVanish);
    }
    let mr = midrad_box(mid, rad);
    let (z, _converged) = aberth(&mr, None);
    if z.len() != n || z.iter().any(|c| !c.is_finite()) {
        return Err(InclusionFailure::NotConverged);
    }
    let mut z: Vec<C> = z.to_vec();
    snap_to_axis(&mut z);
    let nf = n as f64;
    let lead_low = lead.mig();
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let num = mr.abs_value_bound(z[i]);
        let mut den = lead_low;
        for j in 0..n {
            if j != i {
                den = down(den * dist_down(z[i], z[j]));
            }
        }
        if !num.is_finite() || den.is_nan() {
            return Err(InclusionFailure::NonFinite);
        }
        if den <= 0.0 {
            return Err(InclusionFailure::NotConverged);
        }
        let radius = up(nf * up(num / den));
        if !radius.is_finite() {
            return Err(InclusionFailure::NotConverged);
        }
        out.push(Disc {
            re: z[i].re,
            im: z[i].im,
            radius,
        });
    }
    Ok(out)
}

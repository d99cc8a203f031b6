//! Certified inclusion of **all** complex roots of a real polynomial, in `f64`.
//!
//! The input is an [`IntervalPoly`] `P` (every real polynomial `p` with coefficients in the
//! boxes). The method:
//!
//! 1. **Approximate** all `n` roots of the midpoint polynomial by the Aberth-Ehrlich
//!    simultaneous iteration (starting points from the Newton polygon of the coefficient
//!    moduli), in plain `f64` complex arithmetic. Nothing is trusted yet.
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

use super::poly::IntervalPoly;
use super::{down, up, Interval};

/// Unit roundoff of `f64`.
const U: f64 = f64::EPSILON / 2.0;

/// How many Aberth sweeps before giving up.
const MAX_SWEEPS: usize = 80;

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

#[derive(Clone, Copy, Debug, PartialEq)]
struct C {
    re: f64,
    im: f64,
}

impl C {
    fn new(re: f64, im: f64) -> C {
        C { re, im }
    }
    fn add(self, o: C) -> C {
        C::new(self.re + o.re, self.im + o.im)
    }
    fn sub(self, o: C) -> C {
        C::new(self.re - o.re, self.im - o.im)
    }
    fn mul(self, o: C) -> C {
        C::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
    fn div(self, o: C) -> C {
        // Smith's algorithm (no premature overflow); accuracy only matters for the iteration
        if o.re.abs() >= o.im.abs() {
            let r = o.im / o.re;
            let d = o.re + o.im * r;
            C::new((self.re + self.im * r) / d, (self.im - self.re * r) / d)
        } else {
            let r = o.re / o.im;
            let d = o.re * r + o.im;
            C::new((self.re * r + self.im) / d, (self.im * r - self.re) / d)
        }
    }
    /// `|z|` (plain float; only the iteration uses it).
    fn abs(self) -> f64 {
        (self.re * self.re + self.im * self.im).sqrt()
    }
    fn is_finite(self) -> bool {
        self.re.is_finite() && self.im.is_finite()
    }
}

/// `|z|` rounded up.
fn abs_up(z: C) -> f64 {
    up(up(up(z.re * z.re) + up(z.im * z.im)).sqrt())
}

/// `|z - w|` rounded down (a lower bound on the exact distance of the two points).
fn dist_down(z: C, w: C) -> f64 {
    // fl(a - b) = (a - b)(1 + d), |d| <= u: the exact difference is >= |fl| (1 - u); one
    // next_down after the correctly rounded sqrt covers the sqrt, a second the (1 - u)
    let dr = (z.re - w.re).abs();
    let di = (z.im - w.im).abs();
    let s = down(down(dr * dr) + down(di * di)).max(0.0);
    down(down(s.sqrt())).max(0.0)
}

/// Midpoints and radii of the coefficients, with the terms of the error bounds.
struct MidRad {
    mid: Vec<f64>,
    /// `up(gamma_real |m_k| + r_k)`: the terms of the rigorous bound at real points.
    err_real: Vec<f64>,
    /// `up(gamma_complex |m_k| + r_k)`: the same at complex points.
    err_complex: Vec<f64>,
}

impl MidRad {
    fn of(p: &IntervalPoly) -> MidRad {
        let mid: Vec<f64> = p.coeffs().iter().map(|c| c.mid()).collect();
        let rad: Vec<f64> = p
            .coeffs()
            .iter()
            .zip(&mid)
            .map(|(c, &m)| up(c.hi - m).max(up(m - c.lo)).max(0.0))
            .collect();
        MidRad::with_radii(mid, &rad)
    }

    fn with_radii(mid: Vec<f64>, rad: &[f64]) -> MidRad {
        let n1 = mid.len() as f64;
        let (gr, gc) = (3.0 * n1 * U, 5.0 * n1 * U);
        let terms = |g: f64| -> Vec<f64> {
            mid.iter()
                .zip(rad)
                .map(|(m, r)| up(up(g * m.abs()) + r))
                .collect()
        };
        let (err_real, err_complex) = (terms(gr), terms(gc));
        MidRad {
            mid,
            err_real,
            err_complex,
        }
    }

    fn degree(&self) -> usize {
        self.mid.len() - 1
    }

    /// `(p(z), p'(z))` of the midpoint polynomial (plain floats).
    fn eval_with_derivative(&self, z: C) -> (C, C) {
        let mut p = C::new(self.mid[self.degree()], 0.0);
        let mut dp = C::new(0.0, 0.0);
        for k in (0..self.degree()).rev() {
            dp = dp.mul(z).add(p);
            p = p.mul(z).add(C::new(self.mid[k], 0.0));
        }
        (p, dp)
    }

    /// An upper bound on `|p(z) - fl(p_mid(z))|` for every `p` in the box, given the terms
    /// `up(gamma |m_k| + r_k)` of the rounding-error bound and `t >= |z|`.
    ///
    /// The nonnegative sum `S = sum term_k t^k` is evaluated by Horner's rule in round to
    /// nearest; with nonnegative data every rounding is a relative perturbation, so
    /// `S <= fl(S) / (1 - u)^(2n) <= fl(S) (1 + 4 (n+1) u)`, and the final product is rounded up.
    fn error_bound(terms: &[f64], t: f64) -> f64 {
        let n = terms.len() - 1;
        let mut s = terms[n];
        for k in (0..n).rev() {
            s = s * t + terms[k];
        }
        let n1 = n as f64 + 1.0;
        up(up(s * (1.0 + 4.0 * n1 * U)) + 4.0 * n1 * f64::MIN_POSITIVE)
    }

    /// `fl(p_mid(x))` by Horner's rule at a real point (error bounded by
    /// [`MidRad::error_bound`] with `err_real`).
    fn eval_real(&self, x: f64) -> f64 {
        let mut v = self.mid[self.degree()];
        for k in (0..self.degree()).rev() {
            v = v * x + self.mid[k];
        }
        v
    }

    /// An upper bound on `|p(z)|` for every `p` in the box, at the point `z`.
    fn abs_value_bound(&self, z: C) -> f64 {
        if z.im == 0.0 {
            let v = self.eval_real(z.re);
            let e = MidRad::error_bound(&self.err_real, z.re.abs());
            up(v.abs() + e)
        } else {
            let (v, _) = self.eval_with_derivative(z);
            let e = MidRad::error_bound(&self.err_complex, abs_up(z));
            up(abs_up(v) + e)
        }
    }

    /// The sign of every `p` in the box at the real point `x`, if it is the same for all.
    fn sign_at(&self, x: f64) -> Option<i8> {
        let v = self.eval_real(x);
        let e = MidRad::error_bound(&self.err_real, x.abs());
        if !v.is_finite() || !e.is_finite() {
            None
        } else if v > e {
            Some(1)
        } else if v < -e {
            Some(-1)
        } else {
            None
        }
    }
}

/// Starting points on circles given by the upper convex hull of `(k, log2 |p_k|)` (the Newton
/// polygon): roughly the right number of roots on roughly the right radius.
fn initial_points(mid: &[f64]) -> Vec<C> {
    let n = mid.len() - 1;
    let logs: Vec<f64> = mid
        .iter()
        .map(|c| {
            if *c == 0.0 {
                f64::NEG_INFINITY
            } else {
                c.abs().log2()
            }
        })
        .collect();
    // vertices of the upper hull (indices), among the finite points
    let mut hull: Vec<usize> = Vec::new();
    for k in 0..=n {
        if logs[k] == f64::NEG_INFINITY {
            continue;
        }
        while hull.len() >= 2 {
            let (i, j) = (hull[hull.len() - 2], hull[hull.len() - 1]);
            // remove j if it lies on or below the segment i -> k
            let cross = (logs[j] - logs[i]) * (k - i) as f64 - (logs[k] - logs[i]) * (j - i) as f64;
            if cross <= 0.0 {
                hull.pop();
            } else {
                break;
            }
        }
        hull.push(k);
    }
    let mut points = Vec::with_capacity(n);
    let first = hull.first().copied().unwrap_or(0);
    // roots at (or very near) zero for vanishing low coefficients
    let smallest = if hull.len() >= 2 {
        ((logs[hull[0]] - logs[hull[1]]) / (hull[1] - hull[0]) as f64).exp2()
    } else {
        1.0
    };
    for j in 0..first {
        let angle = 2.0 * std::f64::consts::PI * j as f64 / first as f64 + 0.3;
        points.push(C::new(
            1e-3 * smallest * angle.cos(),
            1e-3 * smallest * angle.sin(),
        ));
    }
    for w in hull.windows(2) {
        let (i, k) = (w[0], w[1]);
        let m = k - i;
        let r = ((logs[i] - logs[k]) / m as f64).exp2();
        for j in 0..m {
            let angle = 2.0 * std::f64::consts::PI * j as f64 / m as f64 + 0.7 + 0.25 * i as f64;
            points.push(C::new(r * angle.cos(), r * angle.sin()));
        }
    }
    points
}

/// Aberth-Ehrlich iteration (Gauss-Seidel updates) on the midpoint polynomial. Returns the
/// approximations and whether every one met the stopping test.
fn aberth(mr: &MidRad) -> (Vec<C>, bool) {
    let n = mr.degree();
    let mut z = initial_points(&mr.mid);
    let mut done = vec![false; n];
    for _ in 0..MAX_SWEEPS {
        let mut all = true;
        for i in 0..n {
            if done[i] {
                continue;
            }
            let (p, dp) = mr.eval_with_derivative(z[i]);
            if !p.is_finite() || !dp.is_finite() {
                return (z, false);
            }
            // stop when the value is at the level of its own rounding noise
            let noise = MidRad::error_bound(&mr.err_complex, z[i].abs());
            if p.abs() <= noise {
                done[i] = true;
                continue;
            }
            all = false;
            // Aberth's correction w = N/(1 - N s), N = p/p', s = sum_{j != i} 1/(z_i - z_j),
            // with s = num/den accumulated by products (one division per update instead of n):
            // w = p den / (p' den - p num)
            let mut num = C::new(0.0, 0.0);
            let mut den = C::new(1.0, 0.0);
            for j in 0..n {
                if j != i {
                    let d = z[i].sub(z[j]);
                    num = num.mul(d).add(den);
                    den = den.mul(d);
                }
            }
            let mut w = p.mul(den).div(dp.mul(den).sub(p.mul(num)));
            if !w.is_finite() {
                // the products left the range of f64: the sum term by term instead
                let mut s = C::new(0.0, 0.0);
                for j in 0..n {
                    if j != i {
                        s = s.add(C::new(1.0, 0.0).div(z[i].sub(z[j])));
                    }
                }
                let ratio = p.div(dp);
                w = ratio.div(C::new(1.0, 0.0).sub(ratio.mul(s)));
            }
            if !w.is_finite() {
                return (z, false);
            }
            z[i] = z[i].sub(w);
            if w.abs() <= 4.0 * U * z[i].abs() {
                done[i] = true;
            }
        }
        if all {
            return (z, true);
        }
    }
    let ok = done.iter().all(|d| *d);
    (z, ok)
}

/// Uncertified approximations `(re, im)` of all roots of the real polynomial with `f64`
/// coefficients `c` (lowest degree first, `c[n] != 0`): the Aberth-Ehrlich step of
/// [`certify_roots`] alone. **No guarantee** -- this is the float baseline the certified filter
/// is measured against, and a convenience for plotting.
///
/// ```
/// use resultant_toolkit::interval::approximate_roots;
/// let z = approximate_roots(&[-2.0, 0.0, 1.0]);
/// assert!(z.iter().any(|&(re, im)| (re - 2f64.sqrt()).abs() < 1e-14 && im.abs() < 1e-14));
/// ```
pub fn approximate_roots(c: &[f64]) -> Vec<(f64, f64)> {
    if c.len() < 2 || c[c.len() - 1] == 0.0 {
        return Vec::new();
    }
    let mr = MidRad::with_radii(c.to_vec(), &vec![0.0; c.len()]);
    aberth(&mr).0.into_iter().map(|z| (z.re, z.im)).collect()
}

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
    let mr = MidRad::of(p);
    let (mut z, converged) = aberth(&mr);
    if z.len() != n || z.iter().any(|c| !c.is_finite()) {
        return Err(InclusionFailure::NotConverged);
    }
    // snap nearly real approximations onto the axis (a wrong snap only makes the proof fail)
    for c in z.iter_mut() {
        if c.im.abs() <= 1e-7 * c.abs() {
            c.im = 0.0;
        }
    }
    let lead_low = lead.mig();
    let nf = n as f64;
    // lower bounds of the pairwise distances, computed once
    let mut dist = vec![0.0f64; n * n];
    for i in 0..n {
        for j in (i + 1)..n {
            let d = dist_down(z[i], z[j]);
            dist[i * n + j] = d;
            dist[j * n + i] = d;
        }
    }
    let mut radius = vec![0.0f64; n];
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
            return Err(if converged {
                InclusionFailure::DiscsOverlap
            } else {
                InclusionFailure::NotConverged
            });
        }
        radius[i] = up(nf * up(num / den));
        if !radius[i].is_finite() {
            return Err(InclusionFailure::NotConverged);
        }
    }
    for i in 0..n {
        for j in (i + 1)..n {
            if dist[i * n + j] <= up(radius[i] + radius[j]) {
                return Err(if converged {
                    InclusionFailure::DiscsOverlap
                } else {
                    InclusionFailure::NotConverged
                });
            }
        }
    }
    let mut real = Vec::new();
    let mut non_real = Vec::new();
    for i in 0..n {
        if z[i].im == 0.0 {
            real.push(tighten(&mr, z[i].re, radius[i]));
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
    real.sort_by(|a, b| a.lo.total_cmp(&b.lo));
    Ok(RootInclusion { real, non_real })
}

/// The real root in the disc `[x - rho, x + rho]` (which holds exactly one root) lies in any
/// subinterval at whose ends every polynomial of the box has opposite, certified signs; try a
/// few widths from a few ulps upwards and keep the smallest that works.
fn tighten(mr: &MidRad, x: f64, rho: f64) -> Interval {
    let disc = Interval {
        lo: down(x - rho),
        hi: up(x + rho),
    };
    if rho == 0.0 {
        return Interval::point(x);
    }
    // first guess: twice the evaluation error over the slope (the width at which the signs
    // become decidable), at least 4 ulps
    let (_, slope) = mr.eval_with_derivative(C::new(x, 0.0));
    let noise = MidRad::error_bound(&mr.err_real, x.abs());
    let mut delta = (4.0 * f64::EPSILON * x.abs())
        .max(2.0 * noise / slope.re.abs())
        .max(f64::MIN_POSITIVE);
    if !delta.is_finite() {
        return disc;
    }
    while delta < rho {
        let (lo, hi) = (down(x - delta), up(x + delta));
        if lo < disc.lo || hi > disc.hi {
            break;
        }
        if let (Some(sl), Some(sh)) = (mr.sign_at(lo), mr.sign_at(hi)) {
            if sl * sh < 0 {
                return Interval { lo, hi };
            }
        }
        delta *= 4.0;
    }
    disc
}

#[cfg(test)]
mod tests {
    use super::*;

    fn exact(v: &[f64]) -> IntervalPoly {
        IntervalPoly::new(v.iter().map(|&x| Interval::point(x)).collect())
    }

    fn from_roots(roots: &[f64]) -> IntervalPoly {
        let mut p = exact(&[1.0]);
        for r in roots {
            p = p.mul(&exact(&[-r, 1.0]));
        }
        p
    }

    #[test]
    fn planted_real_roots_are_enclosed_and_tight() {
        let roots = [-3.0, -0.5, 0.25, 1.0, 2.0, 7.0, 11.0, 100.0];
        let inc = certify_roots(&from_roots(&roots)).unwrap();
        assert_eq!(inc.real_count(), 8);
        for (iv, r) in inc.real.iter().zip(roots) {
            assert!(iv.contains(r), "{iv} misses {r}");
            assert!(iv.width() <= 1e-10 * r.abs().max(1.0), "{iv} too wide");
        }
    }

    #[test]
    fn complex_pairs_are_classified() {
        // (x^2 + 1)(x^2 - 2x + 5)(x - 3)
        let p = exact(&[1.0, 0.0, 1.0])
            .mul(&exact(&[5.0, -2.0, 1.0]))
            .mul(&exact(&[-3.0, 1.0]));
        let inc = certify_roots(&p).unwrap();
        assert_eq!(inc.real_count(), 1);
        assert!(inc.real[0].contains(3.0));
        assert_eq!(inc.non_real.len(), 4);
    }

    #[test]
    fn double_root_is_not_certified() {
        let p = from_roots(&[1.0, 1.0, 2.0]);
        assert!(certify_roots(&p).is_err());
    }

    #[test]
    fn leading_coefficient_containing_zero_is_refused() {
        let p = IntervalPoly::new(vec![
            Interval::point(1.0),
            Interval::new(-1e-300, 1e-300).unwrap(),
        ]);
        assert_eq!(
            certify_roots(&p),
            Err(InclusionFailure::LeadingCoefficientMayVanish)
        );
    }

    #[test]
    fn wide_coefficients_give_wide_but_valid_enclosures() {
        // x^2 - 2 with the constant known only to [-2 - 1e-9, -2 + 1e-9]
        let p = IntervalPoly::new(vec![
            Interval::new(-2.0 - 1e-9, -2.0 + 1e-9).unwrap(),
            Interval::point(0.0),
            Interval::point(1.0),
        ]);
        let inc = certify_roots(&p).unwrap();
        assert_eq!(inc.real_count(), 2);
        let s = 2f64.sqrt();
        assert!(inc.real[1].contains(s) && inc.real[0].contains(-s));
        // every polynomial of the box has its root inside: the ends of the box
        assert!(inc.real[1].contains((2.0f64 + 1e-9).sqrt() - 1e-16));
        assert!(inc.real[1].width() >= 1e-10);
    }

    #[test]
    fn roots_of_very_different_sizes() {
        let roots = [1e-6, 1e-3, 1.0, 1e3, 1e6];
        let inc = certify_roots(&from_roots(&roots)).unwrap();
        assert_eq!(inc.real_count(), 5);
        for (iv, r) in inc.real.iter().zip(roots) {
            assert!(iv.contains(r));
        }
    }
}

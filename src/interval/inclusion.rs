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

use super::poly::IntervalPoly;
use super::{pred as down, succ as up, Interval};
use smallvec::SmallVec;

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
    #[inline(always)]
    fn new(re: f64, im: f64) -> C {
        C { re, im }
    }
    #[inline(always)]
    fn add(self, o: C) -> C {
        C::new(self.re + o.re, self.im + o.im)
    }
    #[inline(always)]
    fn sub(self, o: C) -> C {
        C::new(self.re - o.re, self.im - o.im)
    }
    #[inline(always)]
    fn mul(self, o: C) -> C {
        C::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
    /// `|z|` (plain float; only the iteration uses it).
    #[inline(always)]
    fn abs(self) -> f64 {
        (self.re * self.re + self.im * self.im).sqrt()
    }
    #[inline(always)]
    fn is_finite(self) -> bool {
        self.re.is_finite() && self.im.is_finite()
    }
}

/// `|z|` rounded up.
#[inline(always)]
fn abs_up(z: C) -> f64 {
    up(up(up(z.re * z.re) + up(z.im * z.im)).sqrt())
}

/// `|z - w|` rounded down (a lower bound on the exact distance of the two points).
#[inline(always)]
fn dist_down(z: C, w: C) -> f64 {
    // fl(a - b) = (a - b)(1 + d), |d| <= u: the exact difference is >= |fl| (1 - u); one
    // next_down after the correctly rounded sqrt covers the sqrt, a second the (1 - u)
    let dr = (z.re - w.re).abs();
    let di = (z.im - w.im).abs();
    let s = down(down(dr * dr) + down(di * di)).max(0.0);
    down(down(s.sqrt())).max(0.0)
}

/// `|z - w|^2` rounded down, from `dr = fl(z.re - w.re)`, `di = fl(z.im - w.im)`: each
/// computed difference is within a factor `1 + u` of the exact one (and exact below the
/// normal range), so the exact square is at least `(dr^2 + di^2)(1 - u)^2`. The downward
/// steps on the two squares and on their sum bound `dr^2 + di^2` from below, and two more
/// (each at least a factor `1 - u`) the `(1 - u)^2`.
#[inline(always)]
fn dist2_down(dr: f64, di: f64) -> f64 {
    down(down(down(down(dr * dr) + down(di * di)))).max(0.0)
}

/// Inline capacity of the small buffers: a degree-8 resultant (9 coefficients, 8 roots) and the
/// circle quartics never touch the heap; higher degrees spill transparently.
const INLINE: usize = 9;
type Buf<T> = SmallVec<[T; INLINE]>;

/// Midpoints and radii of the coefficients, with the terms of the error bounds.
struct MidRad {
    mid: Buf<f64>,
    /// `up(gamma_real |m_k| + r_k)`: the terms of the rigorous bound at real points.
    err_real: Buf<f64>,
    /// `up(gamma_complex |m_k| + r_k)`: the same at complex points.
    err_complex: Buf<f64>,
}

impl MidRad {
    fn of(p: &IntervalPoly) -> MidRad {
        let mid: Buf<f64> = p.coeffs().iter().map(|c| c.mid()).collect();
        let rad: Buf<f64> = p
            .coeffs()
            .iter()
            .zip(&mid)
            .map(|(c, &m)| up(c.hi - m).max(up(m - c.lo)).max(0.0))
            .collect();
        MidRad::with_radii(mid, &rad)
    }

    fn with_radii(mid: Buf<f64>, rad: &[f64]) -> MidRad {
        let n1 = mid.len() as f64;
        let (gr, gc) = (3.0 * n1 * U, 5.0 * n1 * U);
        let terms = |g: f64| -> Buf<f64> {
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

    /// `fl(p_mid(z))` by complex Horner's rule (the evaluation whose rounding error
    /// [`MidRad::error_bound`] with `err_complex` bounds).
    #[inline(always)]
    fn eval_complex(&self, z: C) -> C {
        let mid = &self.mid[..];
        let n = mid.len() - 1;
        let mut p = C::new(mid[n], 0.0);
        for k in (0..n).rev() {
            p = p.mul(z).add(C::new(mid[k], 0.0));
        }
        p
    }

    /// An upper bound on `|p(z) - fl(p_mid(z))|` for every `p` in the box, given the terms
    /// `up(gamma |m_k| + r_k)` of the rounding-error bound and `t >= |z|`.
    ///
    /// The nonnegative sum `S = sum term_k t^k` is evaluated by Horner's rule in round to
    /// nearest; with nonnegative data every rounding is a relative perturbation, so
    /// `S <= fl(S) / (1 - u)^(2n) <= fl(S) (1 + 4 (n+1) u)`, and the final product is rounded up.
    #[inline(always)]
    fn error_bound(terms: &[f64], t: f64) -> f64 {
        let n = terms.len() - 1;
        let mut s = terms[n];
        for k in (0..n).rev() {
            s = s * t + terms[k];
        }
        MidRad::inflated(s, n)
    }

    /// The rigorous bound from `fl(S)`, the Horner sum of [`MidRad::error_bound`] for degree
    /// `n`: `fl(S) (1 + 4 (n+1) u)` plus the underflow term, rounded up.
    #[inline(always)]
    fn inflated(s: f64, n: usize) -> f64 {
        let n1 = n as f64 + 1.0;
        up(up(s * (1.0 + 4.0 * n1 * U)) + 4.0 * n1 * f64::MIN_POSITIVE)
    }

    /// `fl(p_mid(x))` by Horner's rule at a real point (error bounded by
    /// [`MidRad::error_bound`] with `err_real`).
    #[inline(always)]
    fn eval_real(&self, x: f64) -> f64 {
        let mid = &self.mid[..];
        let n = mid.len() - 1;
        let mut v = mid[n];
        for k in (0..n).rev() {
            v = v * x + mid[k];
        }
        v
    }

    /// An upper bound on `|p(z)|` for every `p` in the box, at the point `z`.
    #[inline(always)]
    fn abs_value_bound(&self, z: C) -> f64 {
        if z.im == 0.0 {
            let v = self.eval_real(z.re);
            let e = MidRad::error_bound(&self.err_real, z.re.abs());
            up(v.abs() + e)
        } else {
            let v = self.eval_complex(z);
            let e = MidRad::error_bound(&self.err_complex, abs_up(z));
            up(abs_up(v) + e)
        }
    }

    /// At each of `M` real points, side by side: `fl(p_mid(x))`, `p_mid'(x)` when `SLOPE`
    /// (plain floats, else zeros), and [`MidRad::error_bound`] of the real evaluation (the
    /// same operations in the same order as there, so the same bound).
    #[inline(always)]
    fn real_horner_at<const M: usize, const SLOPE: bool>(
        &self,
        x: &[f64; M],
    ) -> ([f64; M], [f64; M], [f64; M]) {
        let mid = &self.mid[..];
        let n = mid.len() - 1;
        let mut t = [0.0; M];
        for i in 0..M {
            t[i] = x[i].abs();
        }
        let (mut p, mut dp, mut s) = ([mid[n]; M], [0.0; M], [self.err_real[n]; M]);
        for k in (0..n).rev() {
            for i in 0..M {
                if SLOPE {
                    dp[i] = dp[i] * x[i] + p[i];
                }
                p[i] = p[i] * x[i] + mid[k];
                s[i] = s[i] * t[i] + self.err_real[k];
            }
        }
        let mut noise = [0.0; M];
        for i in 0..M {
            noise[i] = MidRad::inflated(s[i], n);
        }
        (p, dp, noise)
    }

    /// The sign of every `p` in the box at each of `M` real points, as `+-1` where it is the
    /// same for all, else 0: `fl(p_mid(x))` against [`MidRad::error_bound`] with `err_real`,
    /// the points side by side.
    #[inline(always)]
    fn signs_at<const M: usize>(&self, x: &[f64; M]) -> [i8; M] {
        let (v, _, e) = self.real_horner_at::<M, false>(x);
        let mut out = [0i8; M];
        for i in 0..M {
            let ok = v[i].is_finite() && e[i].is_finite();
            out[i] = i8::from(ok && v[i] > e[i]) - i8::from(ok && v[i] < -e[i]);
        }
        out
    }
}

/// `log2 |x|` to within 0.09 for finite `x != 0` (exponent plus the linear interpolation of the
/// mantissa): the starting points only need roughly the right radii, and this avoids `libm`.
fn rough_log2(x: f64) -> f64 {
    let bits = x.abs().to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i64;
    if exp == 0 {
        // subnormal: the library function (rare)
        return x.abs().log2();
    }
    let mantissa = f64::from_bits((bits & ((1u64 << 52) - 1)) | (1023u64 << 52)); // in [1, 2)
    (exp - 1023) as f64 + (mantissa - 1.0)
}

/// `2^x` to within 6% (the inverse of [`rough_log2`]), saturating outside the `f64` range.
fn rough_exp2(x: f64) -> f64 {
    let x = x.clamp(-1020.0, 1020.0);
    let k = x.floor();
    (1.0 + (x - k)) * f64::from_bits(((k as i64 + 1023) as u64) << 52)
}

/// The unit complex number `e^(i theta)`.
fn unit(theta: f64) -> C {
    let (s, c) = theta.sin_cos();
    C::new(c, s)
}

/// `e^(2 pi i / m)` for `m = 1..=8` (`ROOTS_OF_UNITY[m - 1]`), to spare `libm` in the common case.
const ROOTS_OF_UNITY: [(f64, f64); 8] = [
    (1.0, 0.0),
    (-1.0, 0.0),
    (-0.5, 0.8660254037844386),
    (0.0, 1.0),
    (0.30901699437494745, 0.9510565162951535),
    (0.5, 0.8660254037844386),
    (0.6234898018587336, 0.7818314824680298),
    (
        std::f64::consts::FRAC_1_SQRT_2,
        std::f64::consts::FRAC_1_SQRT_2,
    ),
];

/// Starting points on circles given by the upper convex hull of `(k, log2 |p_k|)` (the Newton
/// polygon): roughly the right number of roots on roughly the right radius, spread evenly on
/// each circle with an offset that differs between circles. Writes the `n = mid.len() - 1`
/// points to `zr`, `zi`, using `logs` (`n + 1` entries) and `hull` (`n + 1`) as scratch, so
/// that the constant-degree kernels keep everything on the stack.
fn initial_points(
    mid: &[f64],
    logs: &mut [f64],
    hull: &mut [usize],
    zr: &mut [f64],
    zi: &mut [f64],
) {
    let n = mid.len() - 1;
    for (l, c) in logs.iter_mut().zip(mid) {
        *l = if *c == 0.0 {
            f64::NEG_INFINITY
        } else {
            rough_log2(*c)
        };
    }
    // vertices of the upper hull (indices), among the finite points
    let mut h = 0;
    for k in 0..=n {
        if logs[k] == f64::NEG_INFINITY {
            continue;
        }
        while h >= 2 {
            let (i, j) = (hull[h - 2], hull[h - 1]);
            // remove j if it lies on or below the segment i -> k
            let cross = (logs[j] - logs[i]) * (k - i) as f64 - (logs[k] - logs[i]) * (j - i) as f64;
            if cross <= 0.0 {
                h -= 1;
            } else {
                break;
            }
        }
        hull[h] = k;
        h += 1;
    }
    let hull = &hull[..h];
    let first = hull.first().copied().unwrap_or(0);
    // roots at (or very near) zero for vanishing low coefficients
    let smallest = if hull.len() >= 2 {
        rough_exp2((logs[hull[0]] - logs[hull[1]]) / (hull[1] - hull[0]) as f64)
    } else {
        1.0
    };
    let mut at = 0;
    // m points on a circle of radius r: r e^(i offset) w^j, w = e^(2 pi i / m), by rotation
    let mut circle = |m: usize, r: f64, offset: C| {
        let w = match ROOTS_OF_UNITY.get(m - 1) {
            Some(&(re, im)) => C::new(re, im),
            None => unit(2.0 * std::f64::consts::PI / m as f64),
        };
        let mut z = offset;
        for _ in 0..m {
            if at < zr.len() {
                zr[at] = r * z.re;
                zi[at] = r * z.im;
                at += 1;
            }
            z = z.mul(w);
        }
    };
    // offsets e^(0.3 i), then e^(0.7 i) turned by e^(0.25 i) per hull index
    let (base, turn) = (
        C::new(0.7648421872844885, 0.644217687237691),
        C::new(0.9689124217106447, 0.24740395925452294),
    );
    if first > 0 {
        circle(
            first,
            1e-3 * smallest,
            C::new(0.955336489125606, 0.29552020666133955),
        );
    }
    let mut offset = base;
    let mut turned = 0;
    for w in hull.windows(2) {
        let (i, k) = (w[0], w[1]);
        while turned < i {
            offset = offset.mul(turn);
            turned += 1;
        }
        let m = k - i;
        circle(m, rough_exp2((logs[i] - logs[k]) / m as f64), offset);
    }
}

/// Aberth-Ehrlich iteration on the midpoint polynomial, in total-step (Jacobi) form: every
/// sweep evaluates `p`, `p'` and `s_i = sum_{j != i} 1/(z_i - z_j)` at the active points, then
/// corrects them, `z_i -= p / (p' - p s_i)` (Aberth's `N/(1 - N s)` with `N = p/p'`, one
/// complex division). Since the coefficients are real, `p(z)` is evaluated by the two-term
/// recurrence of the division by `x^2 - 2 Re(z) x + |z|^2` (4 real operations per
/// coefficient instead of a complex Horner step), and `p'(z)` by the same recurrence on the
/// derivative's coefficients. A point stops when its correction is below `1e-9 |z|` (Aberth's
/// method converges cubically, so the next correction would be below the rounding level) or
/// its value is at the level of its own rounding noise. Returns the approximations and
/// whether every point stopped. Nothing here is trusted: [`certify_midrad`] proves.
fn aberth(mr: &MidRad, starts: Option<&[C]>) -> (Buf<C>, bool) {
    // constant degrees let the compiler unroll the loops and drop the bounds checks
    match mr.degree() {
        2 => aberth_fixed::<2>(mr, starts),
        3 => aberth_fixed::<3>(mr, starts),
        4 => aberth_fixed::<4>(mr, starts),
        5 => aberth_fixed::<5>(mr, starts),
        6 => aberth_fixed::<6>(mr, starts),
        7 => aberth_fixed::<7>(mr, starts),
        8 => aberth_fixed::<8>(mr, starts),
        n => {
            let mut buf = vec![0.0; 4 * n];
            let mut done = vec![false; n];
            let (zr, rest) = buf.split_at_mut(n);
            let (zi, rest) = rest.split_at_mut(n);
            let (wr, wi) = rest.split_at_mut(n);
            aberth_kernel(mr, starts, zr, zi, wr, wi, &mut done)
        }
    }
}

/// The starting points: the caller's, or the Newton polygon's ([`initial_points`]).
fn starting_points(mid: &[f64], starts: Option<&[C]>, zr: &mut [f64], zi: &mut [f64]) {
    match starts {
        Some(s) => {
            for (k, z) in s.iter().enumerate().take(zr.len()) {
                zr[k] = z.re;
                zi[k] = z.im;
            }
        }
        None => {
            // scratch on the stack up to degree 8 (the small buffers' inline capacity)
            let mut logs: Buf<f64> = SmallVec::from_elem(0.0, mid.len());
            let mut hull: Buf<usize> = SmallVec::from_elem(0, mid.len());
            initial_points(mid, &mut logs, &mut hull, zr, zi);
        }
    }
}

/// [`aberth`] for a constant degree `N`, written across the points: every loop runs over the
/// `N` approximations at once (independent lanes the compiler vectorises), the pairs
/// `(i, i + s mod N)` are taken by shifts `s` (contiguous slices, no self-pair), and points
/// that have stopped are frozen by a mask rather than skipped.
fn aberth_fixed<const N: usize>(mr: &MidRad, starts: Option<&[C]>) -> (Buf<C>, bool) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2 (checked just above)
        return unsafe { aberth_fixed_avx2::<N>(mr, starts) };
    }
    aberth_fixed_body::<N>(mr, starts)
}

/// [`aberth_fixed_body`] compiled for AVX2 (four lanes), selected at run time.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn aberth_fixed_avx2<const N: usize>(mr: &MidRad, starts: Option<&[C]>) -> (Buf<C>, bool) {
    aberth_fixed_body::<N>(mr, starts)
}

#[inline(always)]
fn aberth_fixed_body<const N: usize>(mr: &MidRad, starts: Option<&[C]>) -> (Buf<C>, bool) {
    let c = &mr.mid[..N + 1];
    let ec = &mr.err_complex[..N + 1];
    let (mut zr, mut zi) = ([0.0; N], [0.0; N]);
    starting_points(c, starts, &mut zr, &mut zi);
    let noise_factor = 1.0 + 4.0 * (N as f64 + 1.0) * U;
    let mut done = [false; N];
    let to_c =
        |zr: &[f64; N], zi: &[f64; N]| -> Buf<C> { (0..N).map(|i| C::new(zr[i], zi[i])).collect() };
    for _ in 0..MAX_SWEEPS {
        // p(z) = A z + B and p'(z) = A' z + B' by the two-term recurrences, at every point
        let mut s = [0.0; N];
        let mut t2 = [0.0; N];
        for i in 0..N {
            s[i] = 2.0 * zr[i];
            t2[i] = zr[i] * zr[i] + zi[i] * zi[i];
        }
        let (mut a, mut b) = ([0.0; N], [c[N]; N]);
        let (mut da, mut db) = ([0.0; N], [N as f64 * c[N]; N]);
        for k in (1..N).rev() {
            let (ck, dck) = (c[k], k as f64 * c[k]);
            for i in 0..N {
                let a1 = a[i] * s[i] + b[i];
                b[i] = ck - a[i] * t2[i];
                a[i] = a1;
                let da1 = da[i] * s[i] + db[i];
                db[i] = dck - da[i] * t2[i];
                da[i] = da1;
            }
        }
        let (mut pr, mut pi, mut dr, mut di) = ([0.0; N], [0.0; N], [0.0; N], [0.0; N]);
        let mut noise = [ec[N]; N];
        let mut t = [0.0; N];
        for i in 0..N {
            let a1 = a[i] * s[i] + b[i];
            let b1 = c[0] - a[i] * t2[i];
            pr[i] = a1 * zr[i] + b1;
            pi[i] = a1 * zi[i];
            dr[i] = da[i] * zr[i] + db[i];
            di[i] = da[i] * zi[i];
            t[i] = t2[i].sqrt();
        }
        for k in (0..N).rev() {
            for i in 0..N {
                noise[i] = noise[i] * t[i] + ec[k];
            }
        }
        // s_i = sum_{j != i} 1/(z_i - z_j), by shifts j = i + s mod N (no self-pair)
        let (mut sr, mut si) = ([0.0; N], [0.0; N]);
        for shift in 1..N {
            for i in 0..N {
                let j = if i + shift < N {
                    i + shift
                } else {
                    i + shift - N
                };
                let (er, ei) = (zr[i] - zr[j], zi[i] - zi[j]);
                let m = 1.0 / (er * er + ei * ei);
                sr[i] += er * m;
                si[i] -= ei * m;
            }
        }
        // corrections w = p / (p' - p s), frozen where stopped
        let (mut wr, mut wi) = ([0.0; N], [0.0; N]);
        let mut finite = true;
        for i in 0..N {
            let qr = dr[i] - (pr[i] * sr[i] - pi[i] * si[i]);
            let qi = di[i] - (pr[i] * si[i] + pi[i] * sr[i]);
            let m = 1.0 / (qr * qr + qi * qi);
            wr[i] = (pr[i] * qr + pi[i] * qi) * m;
            wi[i] = (pi[i] * qr - pr[i] * qi) * m;
            let nb = noise[i] * noise_factor;
            // the value at the level of its own rounding noise: stop here
            done[i] |= pr[i] * pr[i] + pi[i] * pi[i] <= nb * nb;
            if done[i] {
                wr[i] = 0.0;
                wi[i] = 0.0;
            }
            finite &= wr[i].is_finite() && wi[i].is_finite();
        }
        if !finite {
            return (to_c(&zr, &zi), false);
        }
        let mut all = true;
        for i in 0..N {
            zr[i] -= wr[i];
            zi[i] -= wi[i];
            let z2 = zr[i] * zr[i] + zi[i] * zi[i];
            done[i] |= wr[i] * wr[i] + wi[i] * wi[i] <= 1e-18 * z2;
            all &= done[i];
        }
        if all {
            return (to_c(&zr, &zi), true);
        }
    }
    (to_c(&zr, &zi), done.iter().all(|d| *d))
}

/// The iteration of [`aberth`] on caller-provided storage of length `n` (the degree).
#[inline(always)]
fn aberth_kernel(
    mr: &MidRad,
    starts: Option<&[C]>,
    zr: &mut [f64],
    zi: &mut [f64],
    wr: &mut [f64],
    wi: &mut [f64],
    done: &mut [bool],
) -> (Buf<C>, bool) {
    let n = zr.len();
    let c = &mr.mid[..n + 1];
    let ec = &mr.err_complex[..n + 1];
    let (zi, wr, wi, done) = (&mut zi[..n], &mut wr[..n], &mut wi[..n], &mut done[..n]);
    starting_points(c, starts, zr, zi);
    let noise_factor = 1.0 + 4.0 * (n as f64 + 1.0) * U;
    let to_c =
        |zr: &[f64], zi: &[f64]| -> Buf<C> { (0..n).map(|i| C::new(zr[i], zi[i])).collect() };
    for _ in 0..MAX_SWEEPS {
        let mut all = true;
        for i in 0..n {
            wr[i] = 0.0;
            wi[i] = 0.0;
            if done[i] {
                continue;
            }
            let (re, im) = (zr[i], zi[i]);
            let (s, t2) = (2.0 * re, re * re + im * im);
            // p(z) = A z + B and p'(z) = A' z + B' by the two-term recurrences, with the
            // derivative's coefficients k c_k formed on the fly
            let (mut a, mut b) = (0.0, c[n]);
            let (mut da, mut db) = (0.0, n as f64 * c[n]);
            for k in (1..n).rev() {
                let a1 = a * s + b;
                b = c[k] - a * t2;
                a = a1;
                let da1 = da * s + db;
                db = k as f64 * c[k] - da * t2;
                da = da1;
            }
            let a1 = a * s + b;
            b = c[0] - a * t2;
            a = a1;
            let p = C::new(a * re + b, a * im);
            let dp = C::new(da * re + db, da * im);
            if !p.is_finite() || !dp.is_finite() {
                return (to_c(zr, zi), false);
            }
            // the value at the level of its own rounding noise: stop
            let t = t2.sqrt();
            let mut e = ec[n];
            for k in (0..n).rev() {
                e = e * t + ec[k];
            }
            let nb = e * noise_factor;
            if p.re * p.re + p.im * p.im <= nb * nb {
                done[i] = true;
                continue;
            }
            let (mut sum_re, mut sum_im) = (0.0, 0.0);
            for j in 0..n {
                if j != i {
                    let (er, ei) = (re - zr[j], im - zi[j]);
                    let m = 1.0 / (er * er + ei * ei);
                    sum_re += er * m;
                    sum_im -= ei * m;
                }
            }
            let q = dp.sub(p.mul(C::new(sum_re, sum_im)));
            let m = 1.0 / (q.re * q.re + q.im * q.im);
            wr[i] = (p.re * q.re + p.im * q.im) * m;
            wi[i] = (p.im * q.re - p.re * q.im) * m;
            if !(wr[i].is_finite() && wi[i].is_finite()) {
                return (to_c(zr, zi), false);
            }
            all = false;
        }
        if all {
            return (to_c(zr, zi), true);
        }
        for i in 0..n {
            zr[i] -= wr[i];
            zi[i] -= wi[i];
            let z2 = zr[i] * zr[i] + zi[i] * zi[i];
            if wr[i] * wr[i] + wi[i] * wi[i] <= 1e-18 * z2 {
                done[i] = true;
            }
        }
    }
    (to_c(zr, zi), done.iter().all(|d| *d))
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
    let mr = MidRad::with_radii(c.iter().copied().collect(), &vec![0.0; c.len()]);
    aberth(&mr, None)
        .0
        .into_iter()
        .map(|z| (z.re, z.im))
        .collect()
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
/// assert!(disc.lo <= roots.real[1].lo && roots.real[1].hi <= disc.hi);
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

/// Narrows every real root's interval in `roots` (as from [`certify_roots_midrad_with`] on
/// the same box `mid +- rad`) to where the certified signs of every polynomial of the box
/// change, as [`RealRootWidth::Tight`] does. Each new interval lies inside the old one, and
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

/// The proof of [`certify_midrad`] at the approximations `z` (one per root), compiled for
/// AVX2 where the processor has it (see [`with_avx2`]).
fn prove(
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
    for c in z.iter_mut() {
        if c.im.abs() <= 1e-7 * c.abs() {
            c.im = 0.0;
        }
    }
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
fn radii_general(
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
/// [`aberth_fixed`]): `|p(z_i)|` bounded at all points at once (complex Horner's rule, which
/// at a real point computes exactly the real rule's values, with the real or the complex
/// error terms lane by lane), and the pairs `(i, i + s mod N)` taken by shifts `s`. The
/// product of the distances is formed in the order of the shifts rather than of `j`, so the
/// radii may differ from [`radii_general`]'s in the last bits; both are rigorous.
#[inline(always)]
fn radii_fixed<const N: usize>(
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
    let (mut zr2, mut zi2) = ([0.0; 16], [0.0; 16]);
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
    let (mut radius, mut radius2) = ([0.0; N], [0.0; 16]);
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

/// Up to this many roots are tightened side by side (two evaluation points each).
const TIGHTEN_LANES: usize = 8;

/// The real root in `discs[i]` (an interval that holds exactly one root, with `centres[i]`
/// inside it) lies in any subinterval at whose ends every polynomial of the box has opposite,
/// certified signs; for each root, try a few widths about its centre from a few ulps upwards
/// and keep the smallest that works (an interval that cannot be narrowed is kept).
///
/// The roots are handled [`TIGHTEN_LANES`] at a time, the evaluations at both ends of every
/// pending root in one pass ([`MidRad::signs_at`]): independent Horner chains side by side,
/// where one root at a time would wait on each step of a single chain.
#[inline(always)]
fn tighten_all(mr: &MidRad, centres: &[f64], discs: &mut [Interval]) {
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
        delta[i] = (4.0 * f64::EPSILON * x[i].abs())
            .max(2.0 * noise[i] / slope[i].abs())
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
            // widths beyond the disc: keep the disc (delta grows by 4 each round, so every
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
                delta[i] *= 4.0;
            }
        }
    }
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
/// [`certify_roots`] for the general-polynomial filter (`roots::real_roots`).
///
/// The discs are `D(z_i, n |W_i|)` with the same rigorous bounds as in [`certify_roots`]
/// (`|p(z_i)|` up over the whole box, distances and the leading coefficient down). They contain
/// the Gerschgorin discs of the Weierstrass matrix, so (Braess-Hadeler, Carstensen 1991) every
/// connected component of their union made of `k` discs holds exactly `k` roots counted with
/// multiplicity, for every polynomial of the box; the union holds all `n` roots. This holds for
/// any pairwise distinct points `z_i`, converged or not; convergence only makes the discs small.
/// Approximations with a negligible imaginary part are snapped onto the real axis first (as in
/// [`certify_roots`]), so a disc with `im == 0.0` is centred on the axis.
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
    for c in z.iter_mut() {
        if c.im.abs() <= 1e-7 * c.abs() {
            c.im = 0.0;
        }
    }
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

    /// The side-by-side radii (constant degrees) against the one-point-at-a-time reference,
    /// at Aberth's approximations of random polynomials with planted real roots and complex
    /// pairs, some nearly coincident: the same verdict, and radii equal up to the rounding of
    /// the different orders of operations.
    #[test]
    fn fixed_degree_radii_are_the_general_ones() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(41);
        let (mut agreed_ok, mut agreed_err) = (0, 0);
        for _ in 0..3000 {
            let n = rng.random_range(2..=8usize);
            let mut p = exact(&[rng.random_range(0.5..4.0)]);
            let (mut k, mut last) = (0, 0.0);
            while k < n {
                let re: f64 = rng.random_range(-3.0..3.0);
                if n - k >= 2 && rng.random_bool(0.4) {
                    let im: f64 = rng.random_range(0.01..2.0);
                    p = p.mul(&exact(&[re * re + im * im, -2.0 * re, 1.0]));
                    k += 2;
                } else {
                    // now and then a root at 1e-9, 1e-13 or 0 from the previous one
                    let r = if k > 0 && rng.random_bool(0.15) {
                        last + [1e-9, 1e-13, 0.0][rng.random_range(0..3)]
                    } else {
                        re
                    };
                    last = r;
                    p = p.mul(&exact(&[-r, 1.0]));
                    k += 1;
                }
            }
            let mr = MidRad::of(&p);
            let lead_low = p.coeffs()[n].mig();
            let (z, converged) = aberth(&mr, None);
            if z.iter().any(|c| !c.is_finite()) {
                continue;
            }
            let failure = if converged {
                InclusionFailure::DiscsOverlap
            } else {
                InclusionFailure::NotConverged
            };
            let general = radii_general(&mr, lead_low, &z, failure);
            let fixed: Result<Vec<f64>, _> = match n {
                2 => radii_fixed::<2>(&mr, lead_low, &z, failure).map(|r| r.to_vec()),
                3 => radii_fixed::<3>(&mr, lead_low, &z, failure).map(|r| r.to_vec()),
                4 => radii_fixed::<4>(&mr, lead_low, &z, failure).map(|r| r.to_vec()),
                5 => radii_fixed::<5>(&mr, lead_low, &z, failure).map(|r| r.to_vec()),
                6 => radii_fixed::<6>(&mr, lead_low, &z, failure).map(|r| r.to_vec()),
                7 => radii_fixed::<7>(&mr, lead_low, &z, failure).map(|r| r.to_vec()),
                _ => radii_fixed::<8>(&mr, lead_low, &z, failure).map(|r| r.to_vec()),
            };
            match (general, fixed) {
                (Ok(g), Ok(f)) => {
                    for (a, b) in g.iter().zip(&f) {
                        assert!((a - b).abs() <= 1e-12 * a.abs(), "radius {a} vs {b}");
                    }
                    agreed_ok += 1;
                }
                (Err(g), Err(f)) => {
                    assert_eq!(g, f);
                    agreed_err += 1;
                }
                (g, f) => panic!("verdicts differ: {g:?} vs {f:?} for {z:?}"),
            }
        }
        // both verdicts occur (the close pairs make some discs overlap)
        assert!(
            agreed_ok > 1500 && agreed_err > 100,
            "{agreed_ok} / {agreed_err}"
        );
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
    fn disc_width_isolates_and_tightening_narrows_inside_it() {
        let roots = [-3.0, -0.5, 0.25, 1.0, 2.0, 7.0, 11.0, 100.0];
        let p = from_roots(&roots);
        let mid: Vec<f64> = p.coeffs().iter().map(|c| c.mid()).collect();
        // a coefficient box a little wider than the exact one: roots stay simple
        let rad: Vec<f64> = mid.iter().map(|m| m.abs() * 1e-14).collect();
        let mut discs = certify_roots_midrad_with(&mid, &rad, RealRootWidth::Disc).unwrap();
        let tight = certify_roots_midrad_with(&mid, &rad, RealRootWidth::Tight).unwrap();
        assert_eq!(discs.real_count(), 8);
        assert_eq!(tight.real_count(), 8);
        let before = discs.real.clone();
        for w in before.windows(2) {
            assert!(w[0].hi < w[1].lo, "discs {} and {} overlap", w[0], w[1]);
        }
        tighten_real_roots(&mid, &rad, &mut discs);
        let mut narrowed = 0;
        for (((d, t), after), r) in before.iter().zip(&tight.real).zip(&discs.real).zip(roots) {
            assert!(d.contains(r) && t.contains(r) && after.contains(r), "{r}");
            assert!(d.lo <= t.lo && t.hi <= d.hi, "{t} not inside {d}");
            assert!(
                d.lo <= after.lo && after.hi <= d.hi,
                "{after} not inside {d}"
            );
            narrowed += usize::from(after.width() < d.width());
        }
        assert!(narrowed >= 6, "only {narrowed} of 8 narrowed");
        // intervals that are not finite are kept (and do not stall the loop)
        let mut odd = RootInclusion {
            real: vec![
                Interval::ENTIRE,
                Interval {
                    lo: f64::NAN,
                    hi: 1.0,
                },
                Interval::point(2.0),
            ],
            non_real: Vec::new(),
        };
        tighten_real_roots(&mid, &rad, &mut odd);
        assert_eq!(odd.real[0], Interval::ENTIRE);
        assert!(odd.real[1].lo.is_nan() && odd.real[1].hi == 1.0);
        assert_eq!(odd.real[2], Interval::point(2.0));
    }

    #[test]
    fn starting_points_change_the_work_not_the_answer() {
        // (x - 1)(x + 2)(x - 3.5)(x - 0.25)(x^2 + 1)(x^2 - 2x + 5): 4 real roots, 2 pairs
        let p = from_roots(&[1.0, -2.0, 3.5, 0.25])
            .mul(&exact(&[1.0, 0.0, 1.0]))
            .mul(&exact(&[5.0, -2.0, 1.0]));
        let mid: Vec<f64> = p.coeffs().iter().map(|c| c.mid()).collect();
        let rad = vec![1e-14; mid.len()];
        let default = certify_roots_midrad_with(&mid, &rad, RealRootWidth::Tight).unwrap();
        let near = [
            (1.01, 0.0),
            (-2.01, 0.0),
            (3.49, 0.0),
            (0.26, 0.0),
            (0.01, 1.01),
            (0.01, -1.01),
            (1.01, 2.01),
            (1.01, -2.01),
        ];
        // good points, all points at one place (the iteration cannot start: a restart),
        // points far off, two points on one root: the same certified roots every time
        let bad = [(7.0, 0.0); 8];
        let far: Vec<(f64, f64)> = (0..8).map(|k| (1e6 * (k as f64 + 1.0), 1e5)).collect();
        // two points exactly on the root 1 and none near -2: both stop at once (their values
        // vanish), the iteration ends, and the proof fails at the points it reached (a restart)
        let mut twice = near;
        twice[0] = (1.0, 0.0);
        twice[1] = (1.0, 0.0);
        for starts in [&near[..], &bad[..], &far[..], &twice[..]] {
            let got = certify_roots_midrad_from(&mid, &rad, RealRootWidth::Tight, starts).unwrap();
            assert_eq!(got.real_count(), 4);
            assert_eq!(got.non_real.len(), 4);
            for (g, d) in got.real.iter().zip(&default.real) {
                assert!(g.lo <= d.hi && d.lo <= g.hi, "{g:?} and {d:?} are apart");
            }
            for (root, iv) in [-2.0, 0.25, 1.0, 3.5].iter().zip(&got.real) {
                assert!(iv.contains(*root));
            }
        }
    }

    #[test]
    #[should_panic(expected = "one starting point per root")]
    fn starting_points_must_match_the_degree() {
        let _ = certify_roots_midrad_from(
            &[-2.0, 0.0, 1.0],
            &[0.0; 3],
            RealRootWidth::Disc,
            &[(1.0, 0.0)],
        );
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
    fn degrees_above_the_constant_kernels_use_the_general_ones() {
        // degree 10 (> 8): the run-time-degree Aberth and certification kernels
        let roots = [-4.0, -2.5, -1.0, 0.5, 1.5, 3.0];
        let p = from_roots(&roots)
            .mul(&exact(&[1.0, 0.0, 1.0]))
            .mul(&exact(&[13.0, -4.0, 1.0]));
        assert_eq!(p.formal_degree(), Some(10));
        let inc = certify_roots(&p).unwrap();
        assert_eq!(inc.real_count(), 6);
        assert_eq!(inc.non_real.len(), 4);
        for (iv, r) in inc.real.iter().zip(roots) {
            assert!(iv.contains(r) && iv.width() <= 1e-10, "{iv} vs {r}");
        }
        let m: Vec<f64> = p.coeffs().iter().map(|c| c.mid()).collect();
        let z = approximate_roots(&m);
        assert_eq!(z.len(), 10);
        assert!(roots.iter().all(|r| z
            .iter()
            .any(|&(re, im)| (re - r).abs() < 1e-9 && im.abs() < 1e-9)));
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

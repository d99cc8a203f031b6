//! Approximation: the Aberth-Ehrlich simultaneous iteration on the midpoint polynomial, from
//! the Newton polygon's starting points or the caller's. Nothing here is trusted; the
//! [proof](super::proof) decides.

use super::evaluation::{MidRad, C, HORNER_SUM};
use super::{Buf, U};
use smallvec::SmallVec;

/// A point stops when the square of its correction is at most `STOP_CORRECTION2 |z|^2`, that
/// is `|w| <= 1e-9 |z|`: Aberth's method converges cubically, so the next correction would be
/// below the rounding level. Safe for any value: the approximations are never trusted, a
/// looser or tighter stop only moves the work between the iteration and the proof (which
/// fails, and sends the caller to exact arithmetic, when the points are not good enough).
const STOP_CORRECTION2: f64 = 1e-18;

/// The first circle, for the roots at (or very near) zero that vanishing low coefficients
/// give, has this fraction of the smallest Newton-polygon radius: inside all other roots,
/// well inside the next circle and off zero itself. Only a
/// starting point: any positive value is safe.
const ZERO_ROOTS_RADIUS: f64 = 1e-3;

/// [`rough_exp2`] clamps its argument to `[-EXP2_CLAMP, EXP2_CLAMP]`, so that the exponent
/// `k + 1023` it builds stays within the normal range `1..=2046` of `f64` (no overflow into
/// infinity or the sign bit).
const EXP2_CLAMP: f64 = 1020.0;

/// `e^(0.3 i)` as `(cos 0.3, sin 0.3)`: the angular offset of the circle of roots near zero.
/// Any offset is safe; different offsets on different circles keep starting points apart.
const OFFSET_ZERO: (f64, f64) = (0.955336489125606, 0.29552020666133955);

/// `e^(0.7 i)`: the offset of the first Newton-polygon circle (see [`OFFSET_ZERO`]).
const OFFSET_BASE: (f64, f64) = (0.7648421872844885, 0.644217687237691);

/// `e^(0.25 i)`: the offset turns by this per hull index, so that no two circles share one.
const OFFSET_TURN: (f64, f64) = (0.9689124217106447, 0.24740395925452294);

/// How many Aberth sweeps before giving up. A degree-8 polynomial from the Newton polygon's
/// points needs about nine; a limit only turns a slow iteration into
/// [`InclusionFailure::NotConverged`](super::InclusionFailure::NotConverged) (the exact path then
/// answers), so any value is safe.
const MAX_SWEEPS: usize = 80;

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
    let x = x.clamp(-EXP2_CLAMP, EXP2_CLAMP);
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
        C::new(OFFSET_BASE.0, OFFSET_BASE.1),
        C::new(OFFSET_TURN.0, OFFSET_TURN.1),
    );
    if first > 0 {
        circle(
            first,
            ZERO_ROOTS_RADIUS * smallest,
            C::new(OFFSET_ZERO.0, OFFSET_ZERO.1),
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
/// derivative's coefficients. A point stops when its correction is below `1e-9 |z|` ([`STOP_CORRECTION2`]) (Aberth's
/// method converges cubically, so the next correction would be below the rounding level) or
/// its value is at the level of its own rounding noise. Returns the approximations and
/// whether every point stopped. Nothing here is trusted: [`certify_midrad`](super::certify_midrad) proves.
pub(super) fn aberth(mr: &MidRad, starts: Option<&[C]>) -> (Buf<C>, bool) {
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
    let noise_factor = 1.0 + HORNER_SUM * (N as f64 + 1.0) * U;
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
            done[i] |= wr[i] * wr[i] + wi[i] * wi[i] <= STOP_CORRECTION2 * z2;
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
    let noise_factor = 1.0 + HORNER_SUM * (n as f64 + 1.0) * U;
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
            if wr[i] * wr[i] + wi[i] * wi[i] <= STOP_CORRECTION2 * z2 {
                done[i] = true;
            }
        }
    }
    (to_c(zr, zi), done.iter().all(|d| *d))
}

/// Uncertified approximations `(re, im)` of all roots of the real polynomial with `f64`
/// coefficients `c` (lowest degree first, `c[n] != 0`): the Aberth-Ehrlich step of
/// [`certify_roots`](super::certify_roots) alone. **No guarantee** -- this is the float baseline the certified filter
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

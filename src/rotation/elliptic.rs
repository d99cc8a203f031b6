//! Complete elliptic integrals of the first and second kind, to full double precision.
//!
//! # Modulus convention
//!
//! The paper (and this module's names) use the **modulus** `k`:
//!
//! ```text
//! K(k) = \int_0^{\pi/2} d\phi / \sqrt{1 - k^2 \sin^2\phi},
//! E(k) = \int_0^{\pi/2} \sqrt{1 - k^2 \sin^2\phi} d\phi .
//! ```
//!
//! Many libraries (mpmath, scipy, `ellip`) take the *parameter* `m = k^2` instead. The averaged
//! equations carry `k^2` as a state variable, so the workhorse functions here take `m = k^2`
//! ([`complete_ke_m`], [`w_over_k2`]); [`complete_k`] / [`complete_e`] take the modulus `k`, and
//! [`complete_ke_kc`] takes the complementary modulus `k' = sqrt(1 - k^2)` for use near `k -> 1`.
//!
//! # Algorithms and accuracy
//!
//! * Main path: Carlson's symmetric forms (DLMF 19.25.1),
//!   `K = R_F(0, k'^2, 1)`, `E = (k'^2/3) [R_D(0, k'^2, 1) + R_D(0, 1, k'^2)]`, evaluated by the
//!   duplication theorem with the 1995 stopping rule (B. C. Carlson, Numer. Algorithms 10 (1995)),
//!   which bounds the truncation error below `2^-53` relative. Every term is positive, so no
//!   cancellation happens anywhere in `0 <= m <= 1`; the only input needed near `k = 1` is
//!   `k'^2`, and for `m >= 1/2` the subtraction `1 - m` is exact in floating point (Sterbenz), so
//!   relative accuracy is kept as `k^2 -> 1 - 1e-15`. Callers holding `k'` directly should use
//!   [`complete_ke_kc`] and never form `m = 1 - k'^2`.
//! * Twin: the arithmetic-geometric mean, `K = pi / (2 AGM(1, k'))` and
//!   `E = K (1 - sum 2^(n-1) c_n^2)` ([`complete_ke_agm`]); it is used to cross-check the main path
//!   in the tests (it loses about `log10 K` digits of `E` near `k = 1`, by cancellation).
//! * `W(k)/k^2 = (K - E)/(K k^2)` (the two expressions of the issue are the same function, since
//!   `W = 1 - E/K = (K - E)/K`): by its Maclaurin series for `m < 1/16`, otherwise as
//!   `R_D(0, k'^2, 1) / (3 R_F(0, k'^2, 1))` (from `K - E = (m/3) R_D(0, k'^2, 1)`), which again
//!   involves no cancellation.
//!
//! Measured against mpmath (40 digits) the results are within a few ulp (see
//! `tests/rotation_elliptic.rs`).

use std::f64::consts::FRAC_PI_2;

/// Relative truncation tolerance of the duplication loops: the `(3 r)^(-1/6)` rule with `r`
/// equal to half the machine epsilon.
fn carlson_q_factor() -> f64 {
    (3.0 * f64::EPSILON / 2.0).powf(-1.0 / 6.0)
}

/// Carlson's symmetric integral of the first kind,
/// `R_F(x, y, z) = 1/2 \int_0^\infty dt / \sqrt{(t+x)(t+y)(t+z)}`, for `x, y, z >= 0` with at most
/// one of them zero.
///
/// Float with relative error of a few ulp. Returns NaN for negative arguments or when two of
/// them are zero (the integral diverges there).
///
/// ```
/// use resultant_toolkit::rotation::elliptic::carlson_rf;
/// // R_F(0, 1, 1) = pi / 2
/// assert!((carlson_rf(0.0, 1.0, 1.0) - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// ```
pub fn carlson_rf(x: f64, y: f64, z: f64) -> f64 {
    if !(x >= 0.0 && y >= 0.0 && z >= 0.0)
        || (x == 0.0) as u8 + (y == 0.0) as u8 + (z == 0.0) as u8 > 1
    {
        return f64::NAN;
    }
    let (mut x, mut y, mut z) = (x, y, z);
    let a0 = (x + y + z) / 3.0;
    let mut a = a0;
    let mut q = carlson_q_factor() * (a0 - x).abs().max((a0 - y).abs()).max((a0 - z).abs());
    while q >= a.abs() {
        let (sx, sy, sz) = (x.sqrt(), y.sqrt(), z.sqrt());
        let lam = sx * (sy + sz) + sy * sz;
        x = (x + lam) * 0.25;
        y = (y + lam) * 0.25;
        z = (z + lam) * 0.25;
        a = (a + lam) * 0.25;
        q *= 0.25;
    }
    // X = (A0 - x0)/(4^n A_n) = (A_n - x_n)/A_n
    let xx = (a - x) / a;
    let yy = (a - y) / a;
    let zz = -(xx + yy);
    let e2 = xx * yy - zz * zz;
    let e3 = xx * yy * zz;
    (1.0 - e2 / 10.0 + e3 / 14.0 + e2 * e2 / 24.0 - 3.0 * e2 * e3 / 44.0) / a.sqrt()
}

/// Carlson's symmetric integral of the third kind degenerate in its last two arguments,
/// `R_D(x, y, z) = 3/2 \int_0^\infty dt / ((t+z) \sqrt{(t+x)(t+y)(t+z)})`, for `x, y >= 0`
/// (not both zero) and `z > 0`.
///
/// Float with relative error of a few ulp; NaN outside the domain.
///
/// ```
/// use resultant_toolkit::rotation::elliptic::carlson_rd;
/// // R_D(0, 1, 1) = 3 pi / 4
/// assert!((carlson_rd(0.0, 1.0, 1.0) - 0.75 * std::f64::consts::PI).abs() < 1e-15);
/// ```
pub fn carlson_rd(x: f64, y: f64, z: f64) -> f64 {
    if !(x >= 0.0 && y >= 0.0 && z > 0.0) || (x == 0.0 && y == 0.0) {
        return f64::NAN;
    }
    let (mut x, mut y, mut z) = (x, y, z);
    let a0 = (x + y + 3.0 * z) / 5.0;
    let mut a = a0;
    // Carlson's rule for R_D: (r/4)^(-1/6) with r = eps/2.
    let mut q = (f64::EPSILON / 8.0).powf(-1.0 / 6.0)
        * (a0 - x).abs().max((a0 - y).abs()).max((a0 - z).abs());
    let mut sum = 0.0;
    let mut pow4 = 1.0;
    while q >= a.abs() {
        let (sx, sy, sz) = (x.sqrt(), y.sqrt(), z.sqrt());
        let lam = sx * (sy + sz) + sy * sz;
        sum += pow4 / (sz * (z + lam));
        x = (x + lam) * 0.25;
        y = (y + lam) * 0.25;
        z = (z + lam) * 0.25;
        a = (a + lam) * 0.25;
        q *= 0.25;
        pow4 *= 0.25;
    }
    // X = (A0 - x0)/(4^n A_n) = (A_n - x_n)/A_n
    let xx = (a - x) / a;
    let yy = (a - y) / a;
    let zz = -(xx + yy) / 3.0;
    let e2 = xx * yy - 6.0 * zz * zz;
    let e3 = (3.0 * xx * yy - 8.0 * zz * zz) * zz;
    let e4 = 3.0 * (xx * yy - zz * zz) * zz * zz;
    let e5 = xx * yy * zz * zz * zz;
    let series = 1.0 - 3.0 * e2 / 14.0 + e3 / 6.0 + 9.0 * e2 * e2 / 88.0
        - 3.0 * e4 / 22.0
        - 9.0 * e2 * e3 / 52.0
        + 3.0 * e5 / 26.0;
    3.0 * sum + pow4 * series / (a * a.sqrt())
}

/// `K(k)` and `E(k)` from the parameter `m = k^2` in `[0, 1]` (Carlson path).
///
/// `m = 1` gives `(inf, 1)`. Returns `(NaN, NaN)` for `m` outside `[0, 1]` or NaN.
/// Float, a few ulp relative (see the module docs).
///
/// ```
/// use resultant_toolkit::rotation::elliptic::complete_ke_m;
/// let (k, e) = complete_ke_m(0.5);
/// assert!((k - 1.8540746773013719).abs() < 4e-16 * k);
/// assert!((e - 1.3506438810476755).abs() < 4e-16 * e);
/// ```
pub fn complete_ke_m(m: f64) -> (f64, f64) {
    if !(0.0..=1.0).contains(&m) {
        return (f64::NAN, f64::NAN);
    }
    complete_ke_kc2(1.0 - m)
}

/// `K` and `E` from the complementary modulus `k' = sqrt(1 - k^2)` in `[0, 1]`.
///
/// Use this near `k = 1`: the logarithmic singularity `K ~ ln(4/k')` is resolved from `k'`
/// itself, with no loss of relative accuracy even for `k' = 1e-100`. `k' = 0` gives `(inf, 1)`.
///
/// ```
/// use resultant_toolkit::rotation::elliptic::complete_ke_kc;
/// let (k, e) = complete_ke_kc(1e-10);
/// assert!((k - 24.412145291060347).abs() < 1e-14 * k);
/// assert!((e - 1.0).abs() < 1e-16);
/// ```
pub fn complete_ke_kc(kc: f64) -> (f64, f64) {
    if !(0.0..=1.0).contains(&kc) {
        return (f64::NAN, f64::NAN);
    }
    if kc > 0.0 && kc < 1e-150 {
        // k'^2 would underflow: K = ln(4/k') + O(k'^2 ln k'), E = 1 + O(k'^2 ln k'), and both
        // corrections are far below one ulp here.
        return (4.0f64.ln() - kc.ln(), 1.0);
    }
    complete_ke_kc2(kc * kc)
}

/// Internal: `(K, E)` from `k'^2` (which must be in `[0, 1]`).
fn complete_ke_kc2(kc2: f64) -> (f64, f64) {
    if kc2 == 0.0 {
        return (f64::INFINITY, 1.0);
    }
    let k = carlson_rf(0.0, kc2, 1.0);
    let e = kc2 / 3.0 * (carlson_rd(0.0, kc2, 1.0) + carlson_rd(0.0, 1.0, kc2));
    (k, e)
}

/// `K(k)` for the modulus `k` in `[0, 1]` (note: modulus, not `m = k^2`).
///
/// ```
/// use resultant_toolkit::rotation::elliptic::complete_k;
/// assert_eq!(complete_k(0.0), std::f64::consts::FRAC_PI_2);
/// assert!((complete_k(0.5f64.sqrt()) - 1.8540746773013719).abs() < 1e-15);
/// ```
pub fn complete_k(k: f64) -> f64 {
    complete_ke_modulus(k).0
}

/// `E(k)` for the modulus `k` in `[0, 1]` (note: modulus, not `m = k^2`).
///
/// ```
/// use resultant_toolkit::rotation::elliptic::complete_e;
/// assert_eq!(complete_e(1.0), 1.0);
/// assert!((complete_e(0.5f64.sqrt()) - 1.3506438810476755).abs() < 1e-15);
/// ```
pub fn complete_e(k: f64) -> f64 {
    complete_ke_modulus(k).1
}

fn complete_ke_modulus(k: f64) -> (f64, f64) {
    if !(0.0..=1.0).contains(&k) {
        return (f64::NAN, f64::NAN);
    }
    // 1 - k^2 = (1 - k)(1 + k) is exact to one rounding even for k close to 1.
    let kc2 = (1.0 - k) * (1.0 + k);
    complete_ke_kc2(kc2)
}

/// The twin algorithm: `K` and `E` by the arithmetic-geometric mean, from `m = k^2` and
/// `k'^2 = 1 - m` given separately (pass `kc2 = 1 - m`, or the exact value if known).
///
/// `a_0 = 1, b_0 = k', c_0^2 = m`; `a_{n+1} = (a_n + b_n)/2`, `b_{n+1} = sqrt(a_n b_n)`,
/// `c_{n+1} = (a_n - b_n)/2`; `K = pi/(2 a_inf)`, `E = K (1 - sum_{n>=0} 2^(n-1) c_n^2)`.
/// Float; `K` to a few ulp, `E` loses about `log10 K` digits near `k = 1`.
///
/// ```
/// use resultant_toolkit::rotation::elliptic::complete_ke_agm;
/// let (k, e) = complete_ke_agm(0.5, 0.5);
/// assert!((k - 1.8540746773013719).abs() < 1e-15);
/// assert!((e - 1.3506438810476755).abs() < 1e-15);
/// ```
pub fn complete_ke_agm(m: f64, kc2: f64) -> (f64, f64) {
    if !(0.0..=1.0).contains(&m) || !(0.0..=1.0).contains(&kc2) {
        return (f64::NAN, f64::NAN);
    }
    if kc2 == 0.0 {
        return (f64::INFINITY, 1.0);
    }
    let mut a = 1.0f64;
    let mut b = kc2.sqrt();
    let mut sum = 0.5 * m; // 2^(-1) c_0^2
    let mut pow2 = 0.5;
    for _ in 0..64 {
        let c = 0.5 * (a - b);
        let an = 0.5 * (a + b);
        let bn = (a * b).sqrt();
        pow2 *= 2.0;
        sum += pow2 * c * c;
        a = an;
        b = bn;
        if c.abs() <= f64::EPSILON * a * 0.5 {
            break;
        }
    }
    let k = FRAC_PI_2 / a;
    (k, k * (1.0 - sum))
}

/// Threshold in `m = k^2` below which [`w_over_k2`] uses its Maclaurin series.
pub const W_SERIES_THRESHOLD: f64 = 1.0 / 16.0;

/// `W(k)/k^2 = (K - E)/(K k^2)` as a function of `m = k^2` in `[0, 1]`, where `W = 1 - E/K`.
///
/// The value at `m = 0` is the limit `1/2`; at `m = 1` it is `1` (`E/K -> 0`). For
/// `m < W_SERIES_THRESHOLD` the Maclaurin series is summed,
/// `(K - E)/m = (pi/2) sum_{n>=1} c_n^2 (2n/(2n-1)) m^(n-1)` with `c_n = (2n)!/(4^n n!^2)`,
/// `K = (pi/2) sum_{n>=0} c_n^2 m^n`; otherwise `R_D(0, k'^2, 1) / (3 R_F(0, k'^2, 1))`.
/// Float, a few ulp relative; NaN outside `[0, 1]`.
///
/// ```
/// use resultant_toolkit::rotation::elliptic::w_over_k2;
/// assert_eq!(w_over_k2(0.0), 0.5);
/// assert!((w_over_k2(1e-12) - 0.5000000000000625).abs() < 1e-16);
/// ```
pub fn w_over_k2(m: f64) -> f64 {
    if !(0.0..=1.0).contains(&m) {
        return f64::NAN;
    }
    if m == 1.0 {
        return 1.0;
    }
    if m < W_SERIES_THRESHOLD {
        w_over_k2_series(m)
    } else {
        let kc2 = 1.0 - m;
        carlson_rd(0.0, kc2, 1.0) / (3.0 * carlson_rf(0.0, kc2, 1.0))
    }
}

/// The Maclaurin-series branch of [`w_over_k2`], exposed for testing; accurate for small `m`
/// (it converges for `m < 1`, but slowly as `m -> 1`). Sums until the terms drop below half an
/// ulp.
pub fn w_over_k2_series(m: f64) -> f64 {
    // Sum both series with the common factor pi/2 dropped.
    let mut c2 = 1.0f64; // c_n^2, n = 0
    let mut mk = 1.0f64; // m^n
    let mut k_sum = 1.0f64;
    let mut d_sum = 0.0f64; // sum_{n>=1} c_n^2 2n/(2n-1) m^(n-1)
    let mut mk1 = 1.0f64; // m^(n-1)
    for n in 1..400u32 {
        let nf = f64::from(n);
        let r = (2.0 * nf - 1.0) / (2.0 * nf);
        c2 *= r * r;
        mk *= m;
        let kt = c2 * mk;
        let dt = c2 * (2.0 * nf / (2.0 * nf - 1.0)) * mk1;
        k_sum += kt;
        d_sum += dt;
        mk1 *= m;
        if dt <= 0.25 * f64::EPSILON * d_sum && kt <= 0.25 * f64::EPSILON * k_sum {
            break;
        }
    }
    d_sum / k_sum
}

/// `E(k)/K(k)` from `m = k^2`, with the limits `1` at `m = 0` and `0` at `m = 1`.
///
/// Computed as `1 - m W/k^2` so that it is accurate near `m = 0` as well.
///
/// ```
/// use resultant_toolkit::rotation::elliptic::e_over_k;
/// assert_eq!(e_over_k(0.0), 1.0);
/// assert_eq!(e_over_k(1.0), 0.0);
/// ```
pub fn e_over_k(m: f64) -> f64 {
    if m == 1.0 {
        return 0.0;
    }
    if m >= 0.5 {
        let (k, e) = complete_ke_m(m);
        return e / k;
    }
    1.0 - m * w_over_k2(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_and_carlson_meet_at_the_threshold() {
        for &m in &[0.03, 0.05, W_SERIES_THRESHOLD, 0.07] {
            let kc2 = 1.0 - m;
            let carl = carlson_rd(0.0, kc2, 1.0) / (3.0 * carlson_rf(0.0, kc2, 1.0));
            let ser = w_over_k2_series(m);
            assert!(
                (carl - ser).abs() <= 4.0 * f64::EPSILON * ser,
                "m={m}: {carl} vs {ser}"
            );
        }
    }

    #[test]
    fn domain_errors_give_nan() {
        assert!(complete_ke_m(-0.1).0.is_nan());
        assert!(complete_ke_m(1.1).1.is_nan());
        assert!(w_over_k2(f64::NAN).is_nan());
        assert!(carlson_rf(0.0, 0.0, 1.0).is_nan());
        assert!(carlson_rd(0.0, 1.0, 0.0).is_nan());
    }
}

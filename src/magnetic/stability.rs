//! Linear stability of a regime: the characteristic polynomial
//! `lambda^6 + A1 lambda^4 + A2 lambda^2 + A3` of (1.4) linearised at the regime, computed from the
//! Jacobian, and the certified decision whether all its roots are purely imaginary and simple.
//!
//! # Structure of the Jacobian
//! At a regime the force function is even in the deviations of `Y = (Sigma, kappa, phi)` from
//! their regime values (see [`super::regimes`]); together with `sin phi0 cos phi0 = 0` this makes
//! the system reversible, and the Jacobian in the order `X = (rho, theta, L)`, `Y` has the block
//! form `[[0, M], [N, 0]]` (checked on the enclosures: the diagonal blocks must contain zero).
//! Hence `det(lambda I - J) = det(lambda^2 I - M N)`, and with `mu = lambda^2`
//! `P(mu) = mu^3 + A1 mu^2 + A2 mu + A3` with `A1 = -tr(MN)`, `A2 = E2(MN)` (sum of the principal
//! 2x2 minors), `A3 = -det(MN)`. `M`, `N` are the paper's `a_i`:
//! `M = [[a1, a2, a3], [a6, a7, a8], [a15, a16, a17]]`,
//! `N = [[a4, a5, 0], [a9, a10, a11], [a12, a13, a14]]`.
//!
//! # The exact criterion
//! The regime is stable in the first approximation (all `lambda` purely imaginary and simple)
//! iff the three roots `mu` are real, distinct and negative, iff
//! `Delta > 0` and `A1 > 0, A2 > 0, A3 > 0`, where
//! `Delta = 18 A1 A2 A3 - 4 A1^3 A3 + A1^2 A2^2 - 4 A2^3 - 27 A3^2` is the discriminant
//! (`Delta > 0` iff three distinct real roots; all real roots negative iff all coefficients are
//! positive, by Descartes' rule / since `P(mu) > 0` for `mu >= 0`). It is unstable
//! (a `lambda` with positive real part) if `Delta < 0` (a non-real `mu`), or `A3 < 0` (`P(0) < 0`:
//! a real `mu > 0`), or `A1 < 0` (the roots sum to `-A1 > 0`), or `Delta > 0, A3 > 0, A2 < 0`
//! (all roots real, not all negative, none zero). Everything else -- in particular the boundary
//! `Delta = 0` or `A3 = 0`, where roots collide and the linear approximation does not decide --
//! is reported as undecided at this precision.
//!
//! The paper's (3.2) (`A1, A2, A3 > 0`, `A2^2 > 4 A1 A3`) is the leading-order form of this
//! criterion for a nearly spherical body (`A1 ~ eps`, `A2 ~ eps^3`, `A3 ~ eps^5`, where
//! `Delta = A1^2 (A2^2 - 4 A1 A3) + O(eps^9)`); for general cubics it is neither necessary
//! (`(6, 11, 6)`) nor sufficient (`(1, 1, 0.2)`).

use super::force::{force_gradient, jacobian, scaled_force_hessian};
use super::regimes::Regime;
use super::MagneticError;
use crate::interval::scalar::Scalar;
use crate::interval::Interval;
use serde::Serialize;

/// State indices of `X = (rho, theta, L)`.
pub const X_IDX: [usize; 3] = [0, 3, 2];
/// State indices of `Y = (Sigma, kappa, phi)`.
pub const Y_IDX: [usize; 3] = [1, 4, 5];

/// The verdict on a cubic `mu^3 + A1 mu^2 + A2 mu + A3`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(tag = "verdict", content = "reason", rename_all = "lowercase")]
pub enum Verdict {
    /// Certified: three distinct negative real roots `mu` (all `lambda` simple, imaginary).
    Stable,
    /// Certified: some `lambda` has a positive real part; the reason says which test proved it.
    Unstable(&'static str),
    /// Not decided at this precision (the enclosures straddle a boundary), with the reason.
    Undecided(&'static str),
}

impl Verdict {
    /// `"stable"`, `"unstable"` or `"undecided"`.
    pub fn label(&self) -> &'static str {
        match self {
            Verdict::Stable => "stable",
            Verdict::Unstable(_) => "unstable",
            Verdict::Undecided(_) => "undecided",
        }
    }
}

/// The discriminant `18 A1 A2 A3 - 4 A1^3 A3 + A1^2 A2^2 - 4 A2^3 - 27 A3^2` of
/// `mu^3 + A1 mu^2 + A2 mu + A3` (enclosure in the scalar type `S`).
pub fn cubic_discriminant<S: Scalar>(a1: S, a2: S, a3: S) -> S {
    let c = S::cst;
    c(18.0) * a1.clone() * a2.clone() * a3.clone() - c(4.0) * a1.clone() * a1.sq() * a3.clone()
        + a1.sq() * a2.sq()
        - c(4.0) * a2.clone() * a2.sq()
        - c(27.0) * a3.sq()
}

/// The certified decision on `mu^3 + A1 mu^2 + A2 mu + A3` (see the module docs).
///
/// ```
/// use resultant_toolkit::interval::Interval;
/// use resultant_toolkit::magnetic::{decide_cubic, Verdict};
/// let p = |x: f64| Interval::point(x);
/// // (mu + 1)(mu + 2)(mu + 3): stable, although (3.2) fails (121 < 144)
/// assert_eq!(decide_cubic(p(6.0), p(11.0), p(6.0)), Verdict::Stable);
/// ```
pub fn decide_cubic(a1: Interval, a2: Interval, a3: Interval) -> Verdict {
    decide_cubic_with(a1, a2, a3, cubic_discriminant(a1, a2, a3))
}

/// [`decide_cubic`] with an enclosure `disc` of the discriminant computed elsewhere (e.g. at
/// higher precision and rounded outward); the logic is the same.
pub fn decide_cubic_with(a1: Interval, a2: Interval, a3: Interval, disc: Interval) -> Verdict {
    if disc.is_negative() {
        return Verdict::Unstable("discriminant < 0: a non-real mu, so some lambda has Re > 0");
    }
    if a3.is_negative() {
        return Verdict::Unstable("A3 < 0: P(0) < 0, so a real root mu > 0");
    }
    if a1.is_negative() {
        return Verdict::Unstable("A1 < 0: the roots mu sum to -A1 > 0");
    }
    if disc.is_positive() {
        if a1.is_positive() && a2.is_positive() && a3.is_positive() {
            return Verdict::Stable;
        }
        if a3.is_positive() && a2.is_negative() {
            return Verdict::Unstable("discriminant > 0, A3 > 0, A2 < 0: a real root mu > 0");
        }
        return Verdict::Undecided("discriminant > 0 but the sign of A1, A2 or A3 is undecided");
    }
    Verdict::Undecided("the sign of the discriminant is undecided (roots mu nearly collide)")
}

/// The paper's condition (3.2): `A1 > 0, A2 > 0, A3 > 0, A2^2 > 4 A1 A3`. `Some(true)` if all
/// four are certified, `Some(false)` if one is certified false, `None` if undecided.
pub fn condition_3_2(a1: Interval, a2: Interval, a3: Interval) -> Option<bool> {
    condition_3_2_with(a1, a2, a3, a2.sqr() - Interval::point(4.0) * a1 * a3)
}

/// [`condition_3_2`] with an enclosure `q` of `A2^2 - 4 A1 A3` computed elsewhere.
pub fn condition_3_2_with(a1: Interval, a2: Interval, a3: Interval, q: Interval) -> Option<bool> {
    let tests = [a1, a2, a3, q];
    if tests.iter().any(|t| t.hi <= 0.0) {
        Some(false)
    } else if tests.iter().all(|t| t.lo > 0.0) {
        Some(true)
    } else {
        None
    }
}

/// The characteristic polynomial of a regime with its certified verdict.
#[derive(Clone, Debug, PartialEq)]
pub struct CharPoly {
    /// `A1`, `A2`, `A3` (enclosures) of `lambda^6 + A1 lambda^4 + A2 lambda^2 + A3`
    /// (time in units of `1/omega0`).
    pub a: [Interval; 3],
    /// The blocks `M` (rows rho', theta', L'; columns Sigma, kappa, phi) and `N` (rows Sigma',
    /// kappa', phi'; columns rho, theta, L) of the Jacobian.
    pub m: [[Interval; 3]; 3],
    /// See `m`.
    pub n: [[Interval; 3]; 3],
    /// The certified decision on the cubic in `mu = lambda^2`.
    pub verdict: Verdict,
    /// The paper's condition (3.2) on the same coefficients (`None`: undecided).
    pub condition_3_2: Option<bool>,
}

fn mat_mul<S: Scalar>(m: &[[S; 3]; 3], n: &[[S; 3]; 3]) -> [[S; 3]; 3] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            (0..3).fold(S::cst(0.0), |s, k| s + m[i][k].clone() * n[k][j].clone())
        })
    })
}

fn det3<S: Scalar>(a: &[[S; 3]; 3]) -> S {
    let e = |i: usize, j: usize| a[i][j].clone();
    e(0, 0) * (e(1, 1) * e(2, 2) - e(1, 2) * e(2, 1))
        - e(0, 1) * (e(1, 0) * e(2, 2) - e(1, 2) * e(2, 0))
        + e(0, 2) * (e(1, 0) * e(2, 1) - e(1, 1) * e(2, 0))
}

/// `(A1, A2, A3) = (-tr K, E2(K), -det K)` for `K = M N` (in any scalar type: `Interval`, or
/// [`crate::interval::fixed::Fx`] on the high-precision path).
pub fn coefficients_from_blocks<S: Scalar>(m: &[[S; 3]; 3], n: &[[S; 3]; 3]) -> [S; 3] {
    let k = mat_mul(m, n);
    let e = |i: usize, j: usize| k[i][j].clone();
    let tr = e(0, 0) + e(1, 1) + e(2, 2);
    let e2 = (e(0, 0) * e(1, 1) - e(0, 1) * e(1, 0))
        + (e(0, 0) * e(2, 2) - e(0, 2) * e(2, 0))
        + (e(1, 1) * e(2, 2) - e(1, 2) * e(2, 1));
    // det(MN) = det M det N (tighter than expanding K)
    [-tr, e2, -(det3(m) * det3(n))]
}

/// The characteristic polynomial of (1.4) linearised at an exact regime (`eps != 0`), from the
/// Jacobian computed by dual numbers on enclosures, and its certified verdict.
///
/// Errors: a leading-order regime (`eps = 0`, not an equilibrium of (1.4) with `A != C`), or a
/// Jacobian whose diagonal blocks do not contain zero (the structure argument failed: a bug).
pub fn characteristic(regime: &Regime) -> Result<CharPoly, MagneticError> {
    if regime.eps == 0.0 {
        return Err(MagneticError::Parameter {
            name: "eps",
            value: 0.0,
            reason: "stability needs the exact regime at some eps = (A - C)/A != 0",
        });
    }
    let prm = regime.params();
    let j = jacobian(&prm, &regime.state);
    for (blk, idx) in [(X_IDX, X_IDX), (Y_IDX, Y_IDX)] {
        for &r in &blk {
            for &c in &idx {
                if !j[r][c].contains_zero() {
                    return Err(MagneticError::Structure {
                        row: r,
                        col: c,
                        value: j[r][c].mid(),
                    });
                }
            }
        }
    }
    let m: [[Interval; 3]; 3] =
        std::array::from_fn(|r| std::array::from_fn(|c| j[X_IDX[r]][Y_IDX[c]]));
    let n: [[Interval; 3]; 3] =
        std::array::from_fn(|r| std::array::from_fn(|c| j[Y_IDX[r]][X_IDX[c]]));
    let a = coefficients_from_blocks(&m, &n);
    Ok(CharPoly {
        a,
        m,
        n,
        verdict: decide_cubic(a[0], a[1], a[2]),
        condition_3_2: condition_3_2(a[0], a[1], a[2]),
    })
}

/// The paper's coefficients `a1 .. a17` of (3.1), evaluated from their printed definitions
/// (second derivatives of `<U>` at the regime; index `k` holds `a_{k+1}`).
pub fn paper_a(regime: &Regime) -> [Interval; 17] {
    let prm = regime.params();
    let x = &regime.state;
    let ang = super::force::angles_of(x);
    let h = scaled_force_hessian(&prm, &ang);
    let k = prm.force_scale::<Interval>();
    let u2 = |i: usize, j: usize| k * h[i][j];
    let (_, g) = force_gradient(&prm, &ang);
    let (r, s, t, kk, f) = (0usize, 1usize, 2usize, 3usize, 4usize);
    let l = x[2];
    let (sr, cr) = (x[0].sin(), x[0].cos());
    let (st, ct) = (x[3].sin(), x[3].cos());
    let (sp, cp) = (x[5].sin(), x[5].cos());
    let (a, b, c) = prm.moments::<Interval>();
    let one = Interval::point(1.0);
    let cotr = cr / sr;
    let cott = ct / st;
    let kin = one / c - sp.sqr() / a - cp.sqr() / b;
    let u_t = g[t];
    let cos2p = (Interval::point(2.0) * x[5]).cos();
    [
        cotr * u2(kk, s) / l - u2(s, s) / (l * sr),
        cotr * u2(kk, kk) / l - u2(s, kk) / (l * sr),
        cotr * u2(kk, f) / l - u2(s, f) / (l * sr),
        u2(r, r) / (l * sr),
        u2(r, t) / (l * sr),
        cott * u2(kk, s) / l - u2(f, s) / (l * st),
        cott * u2(kk, kk) / l - u2(f, kk) / (l * st),
        cott * u2(kk, f) / l - u2(f, f) / (l * st) + l * cos2p * st * (one / a - one / b),
        -(cott * u2(t, r) / l) - cotr * u2(r, r) / l,
        -(cott * u2(t, t) / l) - cotr * u2(r, t) / l + u_t / (l * st.sqr()),
        sp.sqr() / a + cp.sqr() / b + cott * u_t / l.sqr(),
        u2(t, r) / (l * st),
        u2(t, t) / (l * st) - cott * u_t / (l * st) - l * st * kin,
        -(u_t / (l.sqr() * st)) + ct * kin,
        u2(kk, s),
        u2(kk, kk),
        u2(kk, f),
    ]
}

/// The paper's printed `A1, A2, A3` of (3.1) from `a1 .. a17` (index `k` holds `a_{k+1}`).
/// With `corrected = true` the two misprinted terms of `A3` read `a1 a5 a8 a12 a16` and
/// `-a1 a5 a7 a12 a17` (printed: `a4` in place of `a1`). These are the leading-order terms in
/// `eps`: the terms linear in `a11` (the only `O(1)` entry) of the exact coefficients with
/// `a9 = a10 = a14 = 0` (all of `A3`).
pub fn paper_coefficients(a: &[Interval; 17], corrected: bool) -> [Interval; 3] {
    let v = |i: usize| a[i - 1];
    let pr = |ix: &[usize]| ix.iter().fold(Interval::point(1.0), |s, &i| s * v(i));
    let a1 = -(v(11) * v(16));
    let a2 = v(11)
        * (pr(&[1, 4, 16]) + pr(&[3, 12, 16]) + pr(&[5, 6, 16]) + pr(&[8, 13, 16])
            - pr(&[2, 4, 15])
            - pr(&[7, 13, 17])
            - pr(&[2, 12, 17])
            - pr(&[5, 7, 15]));
    let x = if corrected { 1 } else { 4 };
    let a3 = v(11)
        * (pr(&[1, 4, 7, 13, 17])
            + pr(&[2, 4, 8, 13, 15])
            + pr(&[3, 4, 6, 13, 16])
            + pr(&[2, 5, 6, 12, 17])
            + pr(&[3, 5, 7, 12, 15])
            + pr(&[x, 5, 8, 12, 16])
            - pr(&[1, 4, 8, 13, 16])
            - pr(&[2, 4, 6, 13, 17])
            - pr(&[3, 4, 7, 13, 15])
            - pr(&[3, 5, 6, 12, 16])
            - pr(&[x, 5, 7, 12, 17])
            - pr(&[2, 5, 8, 12, 15]));
    [a1, a2, a3]
}

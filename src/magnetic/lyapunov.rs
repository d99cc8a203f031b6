//! Lyapunov (nonlinear) stability of a regime by the integral (1.5): the paper's "bundle of
//! integrals" (3.3), made certified.
//!
//! # What (3.3) amounts to
//! The paper writes the perturbations as `cos rho = cos rho0 + xi1`, `sin rho = sin rho0 + xi2`,
//! ..., `L = L0 + xi11` (eleven variables for six degrees of freedom) and adds to the integral
//! (1.5) `V1` the functions `V2 .. V6`. These are not integrals of motion but the *identities*
//! `cos^2 + sin^2 - 1 = 0` of the five angles written in the `xi` (for instance
//! `V2 = xi3^2 - 2 xi4 + xi4^2` is `cos^2 Sigma + sin^2 Sigma - 1` at `Sigma0 = 3 pi / 2`); they
//! vanish identically on every motion. So `V = V1 + sum (mu_i V_i + lambda_i V_i^2)` equals `V1`
//! on the phase space, the `mu_i` are Lagrange multipliers that remove the linear terms, and the
//! quadratic part of `V`, restricted to the tangent space of the constraint surface, is the
//! Hessian of `V1` in the six slow variables `(rho, Sigma, L, theta, kappa, phi)`; the
//! `lambda_i V_i^2` terms can make it definite on all of `xi`-space exactly when it is definite
//! on that tangent space (Finsler's lemma). The argument is valid, and it is Lyapunov's theorem
//! with the integral as Lyapunov function: **if the Hessian of (1.5) at the regime is
//! sign-definite, the regime is Lyapunov-stable** (for the averaged system (1.4)). The regime is
//! a critical point of (1.5) (checked: `dH = 0` there follows from (2.1) and the regime
//! conditions). The condition is only sufficient: an indefinite Hessian decides nothing (the
//! regime may still be stable, gyroscopically, or unstable), and the verdict is then
//! "not decided by this method".
//!
//! # Certification
//! The Hessian is computed by nested dual numbers on interval enclosures at the certified
//! regime, and Sylvester's criterion is applied through symmetric Gaussian elimination without
//! pivoting in the order `(L, rho, theta, Sigma, kappa, phi)`: the `k`-th pivot encloses
//! `D_k / D_{k-1}` (`D_k` the leading principal minors), so all pivots certified `> 0` prove
//! positive definiteness, all `< 0` negative definiteness, and two certified pivots of opposite
//! signs prove that the Hessian is indefinite. A pivot whose enclosure contains zero before that
//! leaves the question undecided at this precision.

use super::force::integral_hessian;
use super::regimes::Regime;
use super::MagneticError;
use crate::interval::Interval;
use serde::Serialize;

/// The order of the state variables in the elimination: `L, rho, theta, Sigma, kappa, phi`.
pub const ORDER: [usize; 6] = [2, 0, 3, 1, 4, 5];

/// The certified sign structure of a symmetric interval matrix.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Definiteness {
    /// Certified positive definite (all pivots `> 0`).
    Positive,
    /// Certified negative definite (all pivots `< 0`).
    Negative,
    /// Certified indefinite (two pivots of opposite certified signs).
    Indefinite,
    /// Not decided: a pivot's enclosure contains zero (first such pivot, 0-based).
    Undecided {
        /// Index of the pivot.
        pivot: usize,
    },
}

/// Sylvester's criterion on a symmetric matrix of enclosures, through symmetric Gaussian
/// elimination without pivoting. Returns the verdict and the pivot enclosures computed (the
/// `k`-th encloses `D_k / D_{k-1}`).
///
/// ```
/// use resultant_toolkit::interval::Interval;
/// use resultant_toolkit::magnetic::{sylvester, Definiteness};
/// let p = Interval::point;
/// let a = vec![vec![p(2.0), p(1.0)], vec![p(1.0), p(2.0)]];
/// assert_eq!(sylvester(&a).0, Definiteness::Positive);
/// let b = vec![vec![p(1.0), p(2.0)], vec![p(2.0), p(1.0)]]; // det = -3
/// assert_eq!(sylvester(&b).0, Definiteness::Indefinite);
/// ```
pub fn sylvester(a: &[Vec<Interval>]) -> (Definiteness, Vec<Interval>) {
    let n = a.len();
    let mut m: Vec<Vec<Interval>> = a.to_vec();
    let mut pivots = Vec::with_capacity(n);
    let (mut pos, mut neg) = (false, false);
    for k in 0..n {
        let p = m[k][k];
        pivots.push(p);
        if p.is_positive() {
            pos = true;
        } else if p.is_negative() {
            neg = true;
        } else {
            return (
                if pos && neg {
                    Definiteness::Indefinite
                } else {
                    Definiteness::Undecided { pivot: k }
                },
                pivots,
            );
        }
        if pos && neg {
            return (Definiteness::Indefinite, pivots);
        }
        let row_k = m[k].clone();
        for row in m.iter_mut().skip(k + 1) {
            let f = row[k] / p;
            for (e, &r) in row.iter_mut().zip(row_k.iter()).skip(k + 1) {
                *e = *e - f * r;
            }
        }
    }
    (
        if pos {
            Definiteness::Positive
        } else {
            Definiteness::Negative
        },
        pivots,
    )
}

/// The nonlinear verdict by the integral (1.5).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(tag = "verdict", content = "reason", rename_all = "snake_case")]
pub enum LyapunovVerdict {
    /// Certified: the Hessian of (1.5) is sign-definite, so (1.5) has a strict local extremum at
    /// the regime and the regime is Lyapunov-stable (for the averaged system).
    Stable(&'static str),
    /// The Hessian is certified indefinite: this method decides nothing.
    NotDecided(&'static str),
    /// A leading minor's sign is undecided at this precision.
    Undecided(&'static str),
}

impl LyapunovVerdict {
    /// `"Lyapunov-stable (certified)"`, `"not decided by this method"` or
    /// `"undecided at this precision"`.
    pub fn label(&self) -> &'static str {
        match self {
            LyapunovVerdict::Stable(_) => "Lyapunov-stable (certified)",
            LyapunovVerdict::NotDecided(_) => "not decided by this method",
            LyapunovVerdict::Undecided(_) => "undecided at this precision",
        }
    }
}

/// The Hessian of (1.5) at a regime, its Sylvester pivots and the verdict.
#[derive(Clone, Debug, PartialEq)]
pub struct LyapunovReport {
    /// The Hessian in the state order `[rho, Sigma, L, theta, kappa, phi]` (enclosures).
    pub hessian: [[Interval; 6]; 6],
    /// Sign structure (in the elimination order [`ORDER`]).
    pub definiteness: Definiteness,
    /// The pivots computed (in the order [`ORDER`]).
    pub pivots: Vec<Interval>,
    /// The verdict.
    pub verdict: LyapunovVerdict,
}

/// Lyapunov stability of an exact regime (`eps != 0`) by the definiteness of the Hessian of the
/// integral (1.5) (see the module docs).
pub fn lyapunov(regime: &Regime) -> Result<LyapunovReport, MagneticError> {
    if regime.eps == 0.0 {
        return Err(MagneticError::Parameter {
            name: "eps",
            value: 0.0,
            reason: "Lyapunov stability needs the exact regime at some eps = (A - C)/A != 0",
        });
    }
    let prm = regime.params();
    Ok(lyapunov_from_hessian(integral_hessian(&prm, &regime.state)))
}

/// The Sylvester decision and verdict for a Hessian of (1.5) at a regime (state order
/// `[rho, Sigma, L, theta, kappa, phi]`, or the polar chart's `[rho1, Sigma1, L, ...]`).
pub fn lyapunov_from_hessian(h: [[Interval; 6]; 6]) -> LyapunovReport {
    let a: Vec<Vec<Interval>> = ORDER
        .iter()
        .map(|&i| ORDER.iter().map(|&j| h[i][j]).collect())
        .collect();
    let (definiteness, pivots) = sylvester(&a);
    let verdict = match definiteness {
        Definiteness::Positive => LyapunovVerdict::Stable(
            "the Hessian of the integral (1.5) is positive definite (Sylvester, certified)",
        ),
        Definiteness::Negative => LyapunovVerdict::Stable(
            "the Hessian of the integral (1.5) is negative definite (Sylvester, certified)",
        ),
        Definiteness::Indefinite => LyapunovVerdict::NotDecided(
            "the Hessian of (1.5) is certified indefinite, so no bundle (3.3) is sign-definite; \
             the linear verdict stands",
        ),
        Definiteness::Undecided { .. } => LyapunovVerdict::Undecided(
            "a leading principal minor of the Hessian of (1.5) straddles zero",
        ),
    };
    LyapunovReport {
        hessian: h,
        definiteness,
        pivots,
        verdict,
    }
}

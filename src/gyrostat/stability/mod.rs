//! Stability of a relative equilibrium (`../shared/PROBLEM.md` section 4, `docs/stability.md`).
//!
//! Linearised about an equilibrium `(alpha, beta, gamma, k)` (orbital rate 1), the small rotation
//! `theta` of the body relative to the orbital frame obeys `J theta'' + G theta' + C theta = 0`
//! with
//!
//! ```text
//! G = J [beta] + [beta] J - [J beta + k]                                  (skew-symmetric)
//! C = ([beta] J - [J beta] - [k]) [beta] - 3 ([gamma] J - [J gamma]) [gamma]   (symmetric at
//!                                                                          an equilibrium)
//! ```
//!
//! and `P(lambda) = det(J lambda^2 + G lambda + C)` is a cubic `P(mu)` in `mu = lambda^2`. The
//! [`Verdict`]s:
//! - [`VerdictKind::Lyapunov`]: `C` positive definite (`C11 > 0`, `C11 C22 - C12^2 > 0`,
//!   `det C > 0`): the Jacobi integral has a strict minimum, stable by Lyapunov's theorem;
//! - [`VerdictKind::Unstable`]: a root `lambda` with `Re lambda > 0` is proved: `det C < 0`
//!   (then `P(0) < 0 < P(+inf)`, a root `mu > 0`), or the discriminant of `P(mu)` is negative (a
//!   non-real pair `mu`), or a coefficient of `P(mu)` is `<= 0` while all roots are real (a
//!   root `mu > 0`);
//! - [`VerdictKind::Gyroscopic`]: `det C > 0`, `C` not positive definite (so exactly two
//!   negative eigenvalues), discriminant `> 0` and every coefficient of `P(mu)` `> 0`: three
//!   distinct negative roots `mu`, stable in the linear approximation;
//! - [`VerdictKind::Undecided`]: a boundary (`det C = 0`, a double negative root `mu`), or a
//!   sign the enclosures could not decide -- with the reason, never a guess.
//!
//! Three evaluation paths share the same formulas: [`ExactEquilibrium`] (every sign exact: the
//! equilibrium lies in a real number field `Q(theta*)`), enclosures
//! ([`classify_enclosure`], [`classify_refining`]) and the `f64` filter ([`classify_float`]).
//! [`ExactEquilibrium::k_beta_ranges`] gives the verdict for every `k_beta` as sorted unions of
//! open intervals with real algebraic ends, and [`stability_json`] the machine-readable object of
//! `resultant-cli stability` and `solve --stability`.

mod exact;
pub(crate) mod formulas;
mod modnorm;
mod output;

pub use exact::{EndSource, ExactEquilibrium, KBetaRanges, RangeEnd, RangePiece};
pub use output::{
    algebraic_string, stability_json, stability_jsons, stability_report, stability_reports,
    StabilityReport,
};
pub use output::{
    KBetaRangesObject, OrientationStability, RangeEndReport, StabilityCommandReport,
    StabilityObject,
};

use crate::exact::{Rational, RationalInterval};
use crate::interval::Interval;
use formulas::{quantities, Quantities, RatIv};

/// The stability class of an equilibrium (see the [module documentation](self)); serialised
/// as its JSON name ([`VerdictKind::as_str`]).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum VerdictKind {
    /// `C` positive definite: stable (Lyapunov, with the Jacobi integral).
    Lyapunov,
    /// Two negative eigenvalues of `C`, three distinct negative roots `mu`: linearly stable.
    Gyroscopic,
    /// A root `lambda` with positive real part: unstable.
    Unstable,
    /// A boundary case or an undecided sign.
    Undecided,
}

impl VerdictKind {
    /// `"lyapunov"`, `"gyroscopic"`, `"unstable"`, `"undecided"` (the JSON names).
    pub fn as_str(self) -> &'static str {
        match self {
            VerdictKind::Lyapunov => "lyapunov",
            VerdictKind::Gyroscopic => "gyroscopic",
            VerdictKind::Unstable => "unstable",
            VerdictKind::Undecided => "undecided",
        }
    }
}

/// A verdict and the one-sentence reason (which minor of `C`, which root of `P`).
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Verdict {
    /// The class.
    pub kind: VerdictKind,
    /// Why, in one sentence.
    pub reason: String,
}

impl Verdict {
    fn new(kind: VerdictKind, reason: &str) -> Verdict {
        Verdict {
            kind,
            reason: reason.to_string(),
        }
    }
}

/// An error of the stability analysis.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum StabilityError {
    /// The exact analysis needs exactly unit `a` and `b` (the circle of frames).
    #[error("the exact stability analysis needs exactly unit a and b (use --normalize)")]
    NotExactlyUnit,
    /// The orientation's circle of equilibria is a continuum.
    #[error("the orientation lies on a continuum of equilibria: its stability is not analysed")]
    Continuum,
    /// The orientation could not be matched to a root of the circle quartic.
    #[error("the orientation could not be matched to an exact root of the circle quartic")]
    Unmatched,
    /// A value is outside the accepted range.
    #[error("{field}: {reason}")]
    BadInput {
        /// The offending field.
        field: &'static str,
        /// Why.
        reason: String,
    },
}

/// Which quantity a sign is asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Which {
    Det,
    C11,
    M2,
    Disc,
    P1,
    P2,
}

/// The verdict from the signs of `det C`, `C11`, `C11 C22 - C12^2`, the discriminant and the
/// coefficients `p1`, `p2` of `P(mu)` (`p3 = det J > 0`). `sign` returns `None` when undecided;
/// it is called only for the signs the decision needs.
pub(crate) fn decide(sign: &mut dyn FnMut(Which) -> Option<i32>) -> Verdict {
    use VerdictKind::*;
    match sign(Which::Det) {
        None => {
            return Verdict::new(
                Undecided,
                "the enclosure of det C contains 0: its sign is not decided",
            )
        }
        Some(0) => {
            return Verdict::new(
                Undecided,
                "det C = 0 exactly: mu = 0 is a root of P (a boundary case)",
            )
        }
        Some(s) if s < 0 => {
            return Verdict::new(
                Unstable,
                "det C < 0: C has an odd number of negative eigenvalues and P(mu) has a real root mu > 0",
            )
        }
        _ => {}
    }
    let s11 = sign(Which::C11);
    let positive_definite = match s11 {
        Some(s) if s <= 0 => Some(false),
        _ => match sign(Which::M2) {
            Some(s) if s <= 0 => Some(false),
            Some(_) if s11 == Some(1) => Some(true),
            _ => None,
        },
    };
    match positive_definite {
        None => {
            return Verdict::new(
                Undecided,
                "det C > 0, but the enclosures do not decide whether C is positive definite",
            )
        }
        Some(true) => {
            return Verdict::new(
                Lyapunov,
                "C is positive definite (C11 > 0, C11 C22 - C12^2 > 0, det C > 0): U has a strict minimum",
            )
        }
        Some(false) => {}
    }
    let coefficients = |sign: &mut dyn FnMut(Which) -> Option<i32>| -> Option<bool> {
        match (sign(Which::P1), sign(Which::P2)) {
            (Some(a), Some(b)) if a > 0 && b > 0 => Some(true),
            (Some(a), _) if a <= 0 => Some(false),
            (_, Some(b)) if b <= 0 => Some(false),
            _ => None,
        }
    };
    // a coefficient <= 0: not all roots mu are real and negative (a real-rooted cubic with
    // negative roots has positive coefficients), and none is 0 (det C != 0): some root mu is
    // positive or non-real, so some lambda has Re lambda > 0 -- whatever the discriminant
    let coeffs = coefficients(sign);
    if coeffs == Some(false) {
        return Verdict::new(
            Unstable,
            "C has two negative eigenvalues and a coefficient of P(mu) is <= 0: a root mu is positive or non-real, so a root lambda has Re lambda > 0",
        );
    }
    match sign(Which::Disc) {
        None => Verdict::new(
            Undecided,
            "C has two negative eigenvalues, but the sign of the discriminant of P(mu) is not decided",
        ),
        Some(s) if s < 0 => Verdict::new(
            Unstable,
            "C has two negative eigenvalues and the discriminant of P(mu) is negative: a non-real pair mu, so a root lambda with Re lambda > 0",
        ),
        Some(s) => match coeffs {
            None | Some(false) => Verdict::new(
                Undecided,
                "C has two negative eigenvalues, but the signs of the coefficients of P(mu) are not decided",
            ),
            Some(true) if s > 0 => Verdict::new(
                Gyroscopic,
                "C has two negative eigenvalues (det C > 0, C not positive definite) and P(mu) has three distinct negative roots (discriminant > 0, all coefficients > 0)",
            ),
            Some(true) => Verdict::new(
                Undecided,
                "C has two negative eigenvalues and P(mu) has a double negative root mu (discriminant = 0): a boundary case",
            ),
        },
    }
}

fn pick<T>(q: &Quantities<T>, w: Which) -> &T {
    match w {
        Which::Det => &q.p[0],
        Which::C11 => &q.c11,
        Which::M2 => &q.m2,
        Which::Disc => &q.disc,
        Which::P1 => &q.p[1],
        Which::P2 => &q.p[2],
    }
}

/// The verdict from rigorous rational enclosures of an equilibrium: `beta`, `gamma` (body
/// frame) and the full gyrostatic moment `k` (divided by the orbital rate). Every sign is
/// decided on the enclosures; a sign they do not decide gives [`VerdictKind::Undecided`] with
/// the reason (refine and call again, or use [`classify_refining`]). The enclosures must contain
/// an exact equilibrium (the formulas assume `C` symmetric only through the verdict logic).
///
/// ```
/// use resultant_toolkit::exact::{Rational, RationalInterval};
/// use resultant_toolkit::gyrostat::stability::{classify_enclosure, VerdictKind};
/// let p = |n: i64| RationalInterval::point(Rational::from(n));
/// // rigid body, J = (1, 2, 3), beta = e3 (largest moment), gamma = e1 (smallest): Lagrange
/// let v = classify_enclosure(&[1, 2, 3].map(Rational::from), &[p(0), p(0), p(1)], &[p(1), p(0), p(0)], &[p(0), p(0), p(0)]);
/// assert_eq!(v.kind, VerdictKind::Lyapunov);
/// ```
pub fn classify_enclosure(
    j: &[Rational; 3],
    beta: &[RationalInterval; 3],
    gamma: &[RationalInterval; 3],
    k: &[RationalInterval; 3],
) -> Verdict {
    let ar = RatIv;
    let jj = j.clone().map(RationalInterval::point);
    let q = quantities(&ar, &jj, beta, gamma, k);
    decide(&mut |w| pick(&q, w).sign())
}

/// [`classify_enclosure`] with refinement: `enclose(bits)` returns enclosures
/// `(beta, gamma, k)` of width about `2^-bits` (or `None` if it cannot); the precision starts at
/// `start_bits` and doubles until the verdict is decided or `max_bits` is passed. A verdict
/// still undecided then is returned as such (a boundary case never becomes decided by
/// refinement; use [`ExactEquilibrium`] to recognise it exactly).
pub fn classify_refining(
    j: &[Rational; 3],
    enclose: &mut dyn FnMut(u64) -> Option<[[RationalInterval; 3]; 3]>,
    start_bits: u64,
    max_bits: u64,
) -> Verdict {
    let mut bits = start_bits.max(16);
    let mut last = Verdict::new(
        VerdictKind::Undecided,
        "no enclosure of the equilibrium was available",
    );
    while bits <= max_bits {
        if let Some([beta, gamma, k]) = enclose(bits) {
            last = classify_enclosure(j, &beta, &gamma, &k);
            if last.kind != VerdictKind::Undecided {
                return last;
            }
        }
        bits *= 2;
    }
    last
}

/// The `f64` filter: the verdict from outward-rounded `f64` enclosures (e.g. a
/// [`FloatOrientation`](super::FloatOrientation)'s `beta`, `gamma`, `k`). `None` when some sign
/// it needs is not decided, or when the enclosures of `C_rs` and `C_sr` are disjoint (then they
/// hold no equilibrium; use the exact path); a verdict it returns is proved, and
/// boundary cases are never returned (they cannot be decided on enclosures).
///
/// ```
/// use resultant_toolkit::interval::Interval;
/// use resultant_toolkit::gyrostat::stability::{classify_float, VerdictKind};
/// let p = Interval::point;
/// let v = classify_float(&[1.0, 2.0, 3.0].map(p), &[p(0.0), p(0.0), p(1.0)], &[p(1.0), p(0.0), p(0.0)], &[p(0.0); 3]);
/// assert_eq!(v.unwrap().kind, VerdictKind::Lyapunov);
/// ```
pub fn classify_float(
    j: &[Interval; 3],
    beta: &[Interval; 3],
    gamma: &[Interval; 3],
    k: &[Interval; 3],
) -> Option<Verdict> {
    verdict_of_float_signs(&formulas::float_signs(j, beta, gamma, k)?)
}

/// The verdict decided by the enclosures `[det C, C11, C11 C22 - C12^2, disc, p1, p2]` of
/// `formulas::float_signs` (`None` when a sign it needs is undecided); the verdict holds at
/// every point the enclosures are valid for (e.g. every `k_beta` of an interval).
pub(crate) fn verdict_of_float_signs(s: &[Interval; 6]) -> Option<Verdict> {
    let [det, c11, m2, disc, p1, p2] = *s;
    let v = decide(&mut |w| {
        match w {
            Which::Det => det,
            Which::C11 => c11,
            Which::M2 => m2,
            Which::Disc => disc,
            Which::P1 => p1,
            Which::P2 => p2,
        }
        .sign()
        .map(i32::from)
    });
    (v.kind != VerdictKind::Undecided).then_some(v)
}

/// `C` and `G` at an equilibrium given by enclosures (`C` is computed by its formula and is
/// not symmetrised: away from an equilibrium it is not symmetric, a test of the formula).
pub fn matrices_enclosed(
    j: &[Rational; 3],
    beta: &[RationalInterval; 3],
    gamma: &[RationalInterval; 3],
    k: &[RationalInterval; 3],
) -> ([[RationalInterval; 3]; 3], [[RationalInterval; 3]; 3]) {
    let ar = RatIv;
    let jj = j.clone().map(RationalInterval::point);
    let q = quantities(&ar, &jj, beta, gamma, k);
    (q.c, q.g)
}

/// The coefficients `p0..p3` of `P(mu) = det(J mu + G sqrt(mu) + C)`-even part (`p0 = det C`,
/// `p3 = J1 J2 J3`) and the odd coefficients of `P(lambda)` (zero at an equilibrium), from
/// enclosures.
pub fn characteristic_enclosed(
    j: &[Rational; 3],
    beta: &[RationalInterval; 3],
    gamma: &[RationalInterval; 3],
    k: &[RationalInterval; 3],
) -> ([RationalInterval; 4], [RationalInterval; 3]) {
    let ar = RatIv;
    let jj = j.clone().map(RationalInterval::point);
    let q = quantities(&ar, &jj, beta, gamma, k);
    (q.p, q.odd)
}

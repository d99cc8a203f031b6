//! Stability intervals in the inclination `I`, with certified ends, and the paper's printed
//! intervals for comparison.
//!
//! # Method and guarantee
//! `I` runs over a grid `step, 2 step, ..` in `(0, 90)` degrees; at each grid point the exact
//! regime (for the given `eps`) is computed and its characteristic cubic decided
//! ([`super::stability::decide_cubic`]). Between two grid points with different outcomes the
//! change is pinned by bisection on `I` to a bracket `[lo, hi]` with `hi - lo <= tol` (default
//! `1e-8` degrees) such that one end is *certified stable* and the other *certified not stable*
//! (unstable, or certified non-physical moments). A point the double-precision enclosures leave
//! undecided is re-decided in 256-bit arithmetic ([`precise_characteristic`]); if undecided
//! points still separate the two outcomes, the bracket is widened to the nearest certified points
//! on both sides and flagged, with the reason. Hence every reported end is certified;
//! what the scan cannot certify is that no stability interval shorter than the grid step was
//! missed between two grid points of the same outcome (documented, not hidden).

use super::lyapunov::{lyapunov, LyapunovVerdict};
use super::precise::precise_characteristic;
use super::regimes::{regime, System, NONPHYSICAL};
use super::stability::{characteristic, Verdict};
use super::MagneticError;
use serde::Serialize;

/// Which criterion classifies a point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Criterion {
    /// The exact, certified decision on the cubic (discriminant and signs).
    Exact,
    /// The paper's (3.2) evaluated on the same certified coefficients.
    Paper32,
    /// Lyapunov stability by the integral (1.5) ([`super::lyapunov`](fn@super::lyapunov)): "stable" where its
    /// Hessian is certified definite, "unstable" standing for "certified indefinite" (the
    /// method decides nothing there; it is *not* a proof of instability).
    Lyapunov,
}

/// The outcome at one inclination.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum PointClass {
    /// Certified stable (or (3.2) certified to hold).
    Stable,
    /// Certified unstable (or (3.2) certified to fail).
    Unstable,
    /// Not decided at this precision.
    Undecided,
    /// No regime: the linear system is singular or the exact condition has no certified root.
    NoRegime,
}

/// Classifies the regime of `system` with parameter `p` at inclination `i_deg` and
/// `eps = (A - C)/A`.
pub fn classify(system: System, i_deg: f64, p: f64, eps: f64, criterion: Criterion) -> PointClass {
    classify_detail(system, i_deg, p, eps, criterion).0
}

/// [`classify`] with the reason when the outcome is undecided.
///
/// The double-precision path decides most points; a point it leaves undecided is re-evaluated
/// in 256-bit arithmetic ([`precise_characteristic`]), so "undecided" is returned only when the
/// 256-bit enclosures straddle the boundary too. [`PointClass::NoRegime`] is returned only when
/// the absence of a physical regime is certified (moments certified non-physical); a regime that
/// could not be found or certified is "undecided", never counted as "not stable".
pub fn classify_detail(
    system: System,
    i_deg: f64,
    p: f64,
    eps: f64,
    criterion: Criterion,
) -> (PointClass, Option<&'static str>) {
    let r = match regime(system, i_deg, p, eps) {
        Ok(r) => r,
        Err(MagneticError::NoRegime { reason }) if reason == NONPHYSICAL => {
            return (PointClass::NoRegime, None)
        }
        Err(MagneticError::NoRegime { reason }) => return (PointClass::Undecided, Some(reason)),
        Err(MagneticError::Undecided { what }) => return (PointClass::Undecided, Some(what)),
        Err(_) => return (PointClass::Undecided, Some("no regime could be computed")),
    };
    if criterion == Criterion::Lyapunov {
        return match lyapunov(&r) {
            Ok(rep) => match rep.verdict {
                LyapunovVerdict::Stable(_) => (PointClass::Stable, None),
                LyapunovVerdict::NotDecided(_) => (PointClass::Unstable, None),
                LyapunovVerdict::Undecided(why) => (PointClass::Undecided, Some(why)),
            },
            Err(_) => (
                PointClass::Undecided,
                Some("no Hessian of (1.5) at this regime"),
            ),
        };
    }
    if let Ok(cp) = characteristic(&r) {
        let c = class_of(criterion, &cp.verdict, cp.condition_3_2);
        if c.0 != PointClass::Undecided {
            return c;
        }
    }
    match precise_characteristic(system, i_deg, p, eps) {
        Ok(pc) => class_of(criterion, &pc.verdict, pc.condition_3_2),
        Err(MagneticError::Undecided { what }) => (PointClass::Undecided, Some(what)),
        Err(_) => (
            PointClass::Undecided,
            Some("the 256-bit re-evaluation failed (Jacobian structure not confirmed)"),
        ),
    }
}

fn class_of(
    criterion: Criterion,
    verdict: &Verdict,
    c32: Option<bool>,
) -> (PointClass, Option<&'static str>) {
    match criterion {
        Criterion::Exact => match verdict {
            Verdict::Stable => (PointClass::Stable, None),
            Verdict::Unstable(_) => (PointClass::Unstable, None),
            Verdict::Undecided(why) => (PointClass::Undecided, Some(why)),
        },
        Criterion::Paper32 => match c32 {
            Some(true) => (PointClass::Stable, None),
            Some(false) => (PointClass::Unstable, None),
            None => (
                PointClass::Undecided,
                Some("the sign of an inequality of (3.2) is undecided at 256 bits"),
            ),
        },
        Criterion::Lyapunov => (PointClass::Undecided, Some("not a cubic criterion")),
    }
}

/// One end of a stability interval.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum End {
    /// A certified change of outcome inside `[lo, hi]` (degrees): the end nearer the interval is
    /// certified stable, the other certified not stable. `resolved` is false when undecided
    /// points made the bracket wider than the tolerance.
    Certified {
        /// Lower end of the bracket (degrees).
        lo: f64,
        /// Upper end of the bracket (degrees).
        hi: f64,
        /// Whether `hi - lo <= tol`.
        resolved: bool,
        /// When not resolved: why the points inside the bracket are undecided (after the
        /// 256-bit re-evaluation).
        reason: Option<&'static str>,
    },
    /// The interval reaches the first or last grid point; not resolved towards `0` or `90`
    /// degrees, where the regime coordinates degenerate.
    GridEdge {
        /// The last grid point that is certified stable (degrees).
        at: f64,
    },
}

impl End {
    /// A representative value in degrees (bracket midpoint or grid edge).
    pub fn value(&self) -> f64 {
        match *self {
            End::Certified { lo, hi, .. } => 0.5 * (lo + hi),
            End::GridEdge { at } => at,
        }
    }
}

/// A stability interval `[from, to]` in degrees.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StabilityInterval {
    /// Lower end.
    pub from: End,
    /// Upper end.
    pub to: End,
}

/// Options of the interval search.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct IntervalOptions {
    /// Grid step in degrees.
    pub step_deg: f64,
    /// Width to which each end is pinned, in degrees.
    pub tol_deg: f64,
    /// The criterion.
    pub criterion: Criterion,
}

impl Default for IntervalOptions {
    fn default() -> Self {
        IntervalOptions {
            step_deg: 0.25,
            tol_deg: 1e-8,
            criterion: Criterion::Exact,
        }
    }
}

/// The stability intervals of `system` with parameter `p` for `eps = (A - C)/A` (its sign is the
/// sign of `A - C`).
pub fn stability_intervals(
    system: System,
    p: f64,
    eps: f64,
    opt: &IntervalOptions,
) -> Vec<StabilityInterval> {
    scan_intervals(
        &|i: f64| classify_detail(system, i, p, eps, opt.criterion),
        opt,
    )
}

/// The scan over the grid `step, 2 step, ..` and the certified pinning of every change of
/// outcome, for any point classifier `cls` (the exact regimes here, the leading order in
/// [`super::leading`]).
pub(crate) fn scan_intervals(
    cls: &dyn Fn(f64) -> (PointClass, Option<&'static str>),
    opt: &IntervalOptions,
) -> Vec<StabilityInterval> {
    let n = (90.0 / opt.step_deg).round() as usize;
    let grid: Vec<f64> = (1..n).map(|k| k as f64 * opt.step_deg).collect();
    let classes: Vec<PointClass> = grid.iter().map(|&i| cls(i).0).collect();
    let mut out = Vec::new();
    let mut k = 0;
    while k < grid.len() {
        if classes[k] != PointClass::Stable {
            k += 1;
            continue;
        }
        let start = k;
        while k + 1 < grid.len() && classes[k + 1] == PointClass::Stable {
            k += 1;
        }
        let from = if start == 0 {
            End::GridEdge { at: grid[0] }
        } else {
            pin(cls, grid[start], grid[start - 1], opt.tol_deg)
        };
        let to = if k + 1 == grid.len() {
            End::GridEdge { at: grid[k] }
        } else {
            pin(cls, grid[k], grid[k + 1], opt.tol_deg)
        };
        out.push(StabilityInterval { from, to });
        k += 1;
    }
    out
}

/// Pins the change between a certified stable `inside` and a not-stable `outside` point.
fn pin(
    cls: &dyn Fn(f64) -> (PointClass, Option<&'static str>),
    inside: f64,
    outside: f64,
    tol: f64,
) -> End {
    let certified_out = |c: PointClass| matches!(c, PointClass::Unstable | PointClass::NoRegime);
    let mut reason = None;
    // pass 1: a = certified stable, b = not certified stable
    let (mut a, mut b) = (inside, outside);
    let mut b_class = cls(b);
    while (a - b).abs() > tol {
        let m = 0.5 * (a + b);
        if m == a || m == b {
            break;
        }
        let cm = cls(m);
        if cm.0 == PointClass::Stable {
            a = m;
        } else {
            b = m;
            b_class = cm;
        }
    }
    // pass 2: make the outer end certified not stable
    let mut c = outside;
    if !certified_out(b_class.0) {
        reason = b_class.1;
        let mut u = b; // undecided
        while (u - c).abs() > tol {
            let m = 0.5 * (u + c);
            if m == u || m == c {
                break;
            }
            let cm = cls(m);
            if certified_out(cm.0) {
                c = m;
            } else {
                u = m;
                if cm.1.is_some() {
                    reason = cm.1;
                }
            }
        }
    } else {
        c = b;
    }
    let (lo, hi) = if a < c { (a, c) } else { (c, a) };
    let resolved = hi - lo <= tol * 1.000001;
    End::Certified {
        lo,
        hi,
        resolved,
        reason: if resolved {
            None
        } else {
            reason.or(Some("undecided points separate the certified ends"))
        },
    }
}

/// The sign of `A - C` in a printed interval.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum SignAC {
    /// `A > C`.
    Plus,
    /// `A < C`.
    Minus,
}

impl SignAC {
    /// `+1` or `-1`.
    pub fn sign(&self) -> f64 {
        match self {
            SignAC::Plus => 1.0,
            SignAC::Minus => -1.0,
        }
    }
}

/// One family of the paper's printed stability intervals (section 3): system, parameter `p`,
/// sign of `A - C`, and the intervals in degrees (minutes converted; `0` and `90` are the
/// printed open ends `0 < I` and `I < pi/2`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PaperIntervals {
    /// The system.
    pub system: &'static str,
    /// The parameter `p`.
    pub p: f64,
    /// The sign of `A - C`.
    pub sign: SignAC,
    /// The printed intervals `(from, to)` in degrees.
    pub intervals: &'static [(f64, f64)],
}

const fn dm(d: f64, m: f64) -> f64 {
    d + m / 60.0
}

/// The stability intervals printed in section 3 of the paper (where (3.2) "holds").
pub const PAPER_INTERVALS: &[PaperIntervals] = &[
    PaperIntervals {
        system: "2.3",
        p: -10.0,
        sign: SignAC::Plus,
        intervals: &[(dm(41.0, 20.0), dm(53.0, 42.0))],
    },
    PaperIntervals {
        system: "2.3",
        p: -10.0,
        sign: SignAC::Minus,
        intervals: &[(dm(58.0, 12.0), 90.0)],
    },
    PaperIntervals {
        system: "2.3",
        p: -5.0,
        sign: SignAC::Plus,
        intervals: &[(dm(44.0, 42.0), dm(52.0, 12.0))],
    },
    PaperIntervals {
        system: "2.3",
        p: -5.0,
        sign: SignAC::Minus,
        intervals: &[(dm(54.0, 50.0), 90.0)],
    },
    PaperIntervals {
        system: "2.3",
        p: 0.0,
        sign: SignAC::Minus,
        intervals: &[(0.0, 90.0)],
    },
    PaperIntervals {
        system: "2.3",
        p: 5.0,
        sign: SignAC::Minus,
        intervals: &[(dm(47.0, 12.0), dm(59.0, 30.0))],
    },
    PaperIntervals {
        system: "2.3",
        p: 5.0,
        sign: SignAC::Plus,
        intervals: &[(dm(64.0, 36.0), 90.0)],
    },
    PaperIntervals {
        system: "2.3",
        p: 10.0,
        sign: SignAC::Minus,
        intervals: &[(dm(49.0, 12.0), dm(55.0, 14.0))],
    },
    PaperIntervals {
        system: "2.3",
        p: 10.0,
        sign: SignAC::Plus,
        intervals: &[(dm(64.0, 54.0), 90.0)],
    },
    PaperIntervals {
        system: "2.5",
        p: -10.0,
        sign: SignAC::Minus,
        intervals: &[(0.0, dm(55.0, 34.0))],
    },
    PaperIntervals {
        system: "2.5",
        p: -5.0,
        sign: SignAC::Minus,
        intervals: &[(0.0, dm(60.0, 18.0))],
    },
    PaperIntervals {
        system: "2.5",
        p: 0.0,
        sign: SignAC::Minus,
        intervals: &[(dm(19.0, 45.0), dm(40.0, 13.0))],
    },
    PaperIntervals {
        system: "2.5",
        p: 5.0,
        sign: SignAC::Plus,
        intervals: &[(0.0, dm(9.0, 31.0))],
    },
    PaperIntervals {
        system: "2.5",
        p: 10.0,
        sign: SignAC::Plus,
        intervals: &[(0.0, dm(14.0, 5.0))],
    },
    PaperIntervals {
        system: "2.6",
        p: -10.0,
        sign: SignAC::Minus,
        intervals: &[(0.0, dm(39.0, 10.0)), (dm(47.0, 21.0), dm(65.0, 44.0))],
    },
    PaperIntervals {
        system: "2.6",
        p: -5.0,
        sign: SignAC::Minus,
        intervals: &[(0.0, dm(40.0, 33.0)), (dm(45.0, 39.0), dm(66.0, 50.0))],
    },
    PaperIntervals {
        system: "2.6",
        p: 0.0,
        sign: SignAC::Plus,
        intervals: &[
            (dm(13.0, 32.0), dm(32.0, 45.0)),
            (dm(56.0, 41.0), dm(71.0, 14.0)),
        ],
    },
    PaperIntervals {
        system: "2.6",
        p: 5.0,
        sign: SignAC::Plus,
        intervals: &[(dm(49.0, 21.0), dm(61.0, 29.0))],
    },
    PaperIntervals {
        system: "2.6",
        p: 10.0,
        sign: SignAC::Plus,
        intervals: &[(0.0, dm(19.0, 17.0)), (dm(48.0, 53.0), dm(61.0, 21.0))],
    },
];

/// Formats degrees as `D°M'` (minutes rounded), like the paper.
pub fn deg_min(x: f64) -> String {
    let total = (x * 60.0).round() as i64;
    format!("{}°{:02}'", total / 60, total % 60)
}

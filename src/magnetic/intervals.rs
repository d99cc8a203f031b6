//! Stability intervals in the inclination `I`, with certified ends, and the paper's printed
//! intervals for comparison.
//!
//! # Method and guarantee
//! `I` runs over a grid `step, 2 step, ..` in `(0, 90)` degrees; at each grid point the exact
//! regime (for the given `eps`) is computed and its characteristic cubic decided
//! ([`super::stability::decide_cubic`]). Between two grid points with different outcomes the
//! change is pinned by bisection on `I` to a bracket `[lo, hi]` with `hi - lo <= tol` (default
//! `1e-8` degrees) such that one end is *certified stable* and the other *certified not stable*
//! (unstable, or no regime). If undecided points separate them, the bracket is widened to the
//! nearest certified points on both sides and flagged. Hence every reported end is certified;
//! what the scan cannot certify is that no stability interval shorter than the grid step was
//! missed between two grid points of the same outcome (documented, not hidden).

use super::regimes::{regime, System};
use super::stability::{characteristic, condition_3_2, Verdict};
use serde::Serialize;

/// Which criterion classifies a point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Criterion {
    /// The exact, certified decision on the cubic (discriminant and signs).
    Exact,
    /// The paper's (3.2) evaluated on the same certified coefficients.
    Paper32,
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
    let Ok(r) = regime(system, i_deg, p, eps) else {
        return PointClass::NoRegime;
    };
    let Ok(cp) = characteristic(&r) else {
        return PointClass::Undecided;
    };
    match criterion {
        Criterion::Exact => match cp.verdict {
            Verdict::Stable => PointClass::Stable,
            Verdict::Unstable(_) => PointClass::Unstable,
            Verdict::Undecided(_) => PointClass::Undecided,
        },
        Criterion::Paper32 => match condition_3_2(cp.a[0], cp.a[1], cp.a[2]) {
            Some(true) => PointClass::Stable,
            Some(false) => PointClass::Unstable,
            None => PointClass::Undecided,
        },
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
    let n = (90.0 / opt.step_deg).round() as usize;
    let grid: Vec<f64> = (1..n).map(|k| k as f64 * opt.step_deg).collect();
    let cls = |i: f64| classify(system, i, p, eps, opt.criterion);
    let classes: Vec<PointClass> = grid.iter().map(|&i| cls(i)).collect();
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
            pin(&cls, grid[start], grid[start - 1], opt.tol_deg)
        };
        let to = if k + 1 == grid.len() {
            End::GridEdge { at: grid[k] }
        } else {
            pin(&cls, grid[k], grid[k + 1], opt.tol_deg)
        };
        out.push(StabilityInterval { from, to });
        k += 1;
    }
    out
}

/// Pins the change between a certified stable `inside` and a not-stable `outside` point.
fn pin(cls: &dyn Fn(f64) -> PointClass, inside: f64, outside: f64, tol: f64) -> End {
    let certified_out = |c: PointClass| matches!(c, PointClass::Unstable | PointClass::NoRegime);
    // pass 1: a = certified stable, b = not certified stable
    let (mut a, mut b) = (inside, outside);
    while (a - b).abs() > tol {
        let m = 0.5 * (a + b);
        if m == a || m == b {
            break;
        }
        if cls(m) == PointClass::Stable {
            a = m;
        } else {
            b = m;
        }
    }
    // pass 2: make the outer end certified not stable
    let mut c = outside;
    if !certified_out(cls(b)) {
        let mut u = b; // undecided
        while (u - c).abs() > tol {
            let m = 0.5 * (u + c);
            if m == u || m == c {
                break;
            }
            if certified_out(cls(m)) {
                c = m;
            } else {
                u = m;
            }
        }
    } else {
        c = b;
    }
    let (lo, hi) = if a < c { (a, c) } else { (c, a) };
    End::Certified {
        lo,
        hi,
        resolved: hi - lo <= tol * 1.000001,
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

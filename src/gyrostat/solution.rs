//! One solving entry point: [`Problem::solve`] gives the certified counts, every orientation
//! with its digits certified, the continuum flag and the spurious roots of `R` from a single
//! pass, the float filter first and the exact path only where the filter cannot answer.
//!
//! # Which path answers
//!
//! 1. The float filter ([`filtered_counts`](super::filtered_counts)'s analysis, done once)
//!    certifies the roots of `R`, the counts and every orientation as `f64` enclosures. When the
//!    filter answers there is no spurious root, no special-branch orientation and no continuum
//!    (it declines every input where those can occur).
//! 2. If every value of every orientation certifies its rounding to the requested digits from
//!    its `f64` enclosure, that is the answer.
//! 3. Otherwise the orientations are recomputed on the exact path (the counts stay the
//!    filter's proof), refining the root enclosures up to three times until every printed value
//!    is certified.
//! 4. When the filter declines, the exact path answers everything: counts
//!    ([`Problem::counts_exact`]) and orientations with their spurious roots from one run of
//!    the resultant pipeline ([`Problem::orientations_and_roots`]).
//!
//! # Guarantee
//!
//! The counts are proofs on either path. A printed value ([`PrintedOrientation`]) is the
//! rounding to `digits` significant digits of *every* point of its enclosure, so it is the
//! correctly rounded true value whichever path produced it: the filter's output and the exact
//! path's are the same strings (`tests/solve_paths.rs` checks it character for character). Only
//! when the budget of refinements is exhausted (a true value on a rounding boundary, which an
//! enclosure can never decide) does a value fall back to its enclosure's midpoint; then
//! [`PrintedOrientation::certified`] is `false`.

use super::fast::{filtered_solution, FilterFailure, FloatOrientation};
use super::frame::max_residual;
use super::input::Problem;
use super::solve::{Branch, Counts, Orientation, Realises, RootKind, RootOfR, SolveOptions};
use crate::exact::{
    certified_significant, f64_exact, format_significant, parse_number, Rational, RationalInterval,
};
use crate::interval::Interval;

/// Which algorithm [`Problem::solve`] may use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SolvePath {
    /// The float filter first, the exact path where it declines or cannot certify the digits.
    #[default]
    Auto,
    /// Exact arithmetic only (the filter off): the same answer, slower. The reference twin.
    Exact,
}

/// What proved the counts of a [`Solution`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProvedBy {
    /// The float filter: `f64` arithmetic with rigorous error bounds.
    Filter,
    /// Exact rational arithmetic.
    Exact,
}

impl ProvedBy {
    /// `"filter"` or `"exact"`, the JSON spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            ProvedBy::Filter => "filter",
            ProvedBy::Exact => "exact",
        }
    }
}

/// What [`Problem::solve`] is asked for.
#[derive(Clone, Debug, PartialEq)]
pub struct SolveRequest {
    /// The free component `k.beta` of the gyrostatic moment.
    pub k_beta: Rational,
    /// Significant digits every printed value must be certified to (at least 1).
    pub digits: usize,
    /// The algorithm.
    pub path: SolvePath,
}

impl Default for SolveRequest {
    fn default() -> Self {
        SolveRequest {
            k_beta: Rational::from(0u32),
            digits: 20,
            path: SolvePath::Auto,
        }
    }
}

impl SolveRequest {
    /// `digits` significant digits, `k.beta = 0`, [`SolvePath::Auto`].
    pub fn digits(digits: usize) -> Self {
        SolveRequest {
            digits,
            ..SolveRequest::default()
        }
    }
}

/// One orientation of a [`Solution`], as enclosures from whichever path computed it (the
/// variants are of similar use and are kept inline: a solution holds at most eight).
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)]
pub enum SolvedOrientation {
    /// The float filter's `f64` enclosures (generic branch, a simple root of `R`).
    Float(FloatOrientation),
    /// The exact path's rational enclosures.
    Exact(Orientation),
}

impl SolvedOrientation {
    /// The branch that produced it.
    pub fn branch(&self) -> Branch {
        match self {
            SolvedOrientation::Float(_) => Branch::Generic,
            SolvedOrientation::Exact(o) => o.branch,
        }
    }

    /// `b`, the mirror, or both.
    pub fn realises(&self) -> Realises {
        match self {
            SolvedOrientation::Float(o) => o.realises,
            SolvedOrientation::Exact(o) => o.realises,
        }
    }

    /// Multiplicity of `y` as a root of `R` (the filter's roots are simple).
    pub fn multiplicity(&self) -> usize {
        match self {
            SolvedOrientation::Float(_) => 1,
            SolvedOrientation::Exact(o) => o.multiplicity,
        }
    }
}

/// An orientation as decimal strings: each the rounding to the requested significant digits of
/// every point of its enclosure (see the [module documentation](self)).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PrintedOrientation {
    /// The branch that produced it.
    pub branch: Branch,
    /// `b`, the mirror, or both.
    pub realises: Realises,
    /// `y = gamma2/gamma1`, when `gamma1 != 0`.
    pub y: Option<String>,
    /// `x = alpha2/alpha3`, when `alpha3 != 0`.
    pub x: Option<String>,
    /// Multiplicity of `y` as a root of `R`.
    pub multiplicity: usize,
    /// `alpha` (along-track) in body coordinates.
    pub alpha: [String; 3],
    /// `beta` (orbit normal) in body coordinates.
    pub beta: [String; 3],
    /// `gamma` (local vertical) in body coordinates.
    pub gamma: [String; 3],
    /// The gyrostatic moment `k` (divided by the orbital rate).
    pub k: [String; 3],
    /// The unit quaternion `(w, x, y, z)`, scalar first, orbital -> body.
    pub quaternion: [String; 4],
    /// The largest residual of the eight equations (1) at the printed values of `alpha`,
    /// `gamma` and `k` (with `beta = gamma x alpha`), computed exactly and rounded to 3
    /// significant digits: what a reader who checks the printed numbers finds. It is about
    /// `10^-digits`; it does not depend on the path that produced the enclosures.
    pub residual: String,
    /// `true` iff every value above is certified; `false` when some enclosure could not decide
    /// its rounding within the refinement budget and its midpoint was printed instead.
    pub certified: bool,
}

/// The answer of [`Problem::solve`].
#[derive(Clone, Debug)]
pub struct Solution {
    /// The certified counts.
    pub counts: Counts,
    /// What proved them.
    pub proved_by: ProvedBy,
    /// Why the float filter declined, when it did (`None` when it answered or was off).
    pub filter_declined: Option<FilterFailure>,
    /// Every isolated orientation, in the order of [`Problem::orientations`].
    pub orientations: Vec<SolvedOrientation>,
    /// The same orientations as certified decimal strings, at [`Solution::digits`].
    pub printed: Vec<PrintedOrientation>,
    /// The significant digits of [`Solution::printed`].
    pub digits: usize,
    /// `true` if some circle of frames is a continuum of equilibria (the counts and the list
    /// then hold only the isolated ones).
    pub continuum: bool,
    /// The real roots of `R` that yield no orientation, with the reason (exact path only: when
    /// the filter answers there are none).
    pub spurious_roots: Vec<RootOfR>,
}

/// Refinements of the exact path's root enclosures (each doubling the bits) before a value that
/// still cannot be certified is printed from its midpoint.
const EXACT_REFINEMENTS: usize = 3;

impl Problem {
    /// Every equilibrium of this case, certified, from one pass (see the
    /// [module documentation](super::solution) for which path answers).
    ///
    /// Guarantee: `counts` is proved; every string of `printed` with `certified == true` is the
    /// correctly rounded value of the true quantity, the same on either [`SolvePath`].
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::{InputOptions, Problem, ProvedBy, SolvePath, SolveRequest};
    /// let p = Problem::from_numbers(["1", "2", "3"].map(Into::into), ["2/7", "3/7", "6/7"].map(Into::into),
    ///     ["1/9", "4/9", "8/9"].map(Into::into), InputOptions::default()).unwrap();
    /// let fast = p.solve(&SolveRequest::digits(6));
    /// assert_eq!(fast.proved_by, ProvedBy::Filter);
    /// assert_eq!((fast.counts.orientations_b, fast.counts.orientations_mirror), (2, 2));
    /// let exact = p.solve(&SolveRequest { path: SolvePath::Exact, ..SolveRequest::digits(6) });
    /// assert_eq!(fast.printed, exact.printed);
    /// ```
    pub fn solve(&self, request: &SolveRequest) -> Solution {
        let digits = request.digits.max(1);
        let declined = match request.path {
            SolvePath::Exact => None,
            SolvePath::Auto => match filtered_solution(self, &request.k_beta) {
                Ok((counts, list)) => {
                    let printed: Option<Vec<PrintedOrientation>> =
                        list.iter().map(|o| print_float(self, o, digits)).collect();
                    if let Some(printed) = printed {
                        return Solution {
                            counts,
                            proved_by: ProvedBy::Filter,
                            filter_declined: None,
                            orientations: list.into_iter().map(SolvedOrientation::Float).collect(),
                            printed,
                            digits,
                            continuum: false,
                            spurious_roots: Vec::new(),
                        };
                    }
                    // the f64 enclosures cannot certify the digits asked for: the exact path
                    // for the orientations only, the counts stay the filter's proof
                    let (orientations, printed, continuum, spurious_roots) =
                        exact_orientations(self, &request.k_beta, digits);
                    return Solution {
                        counts,
                        proved_by: ProvedBy::Filter,
                        filter_declined: None,
                        orientations,
                        printed,
                        digits,
                        continuum,
                        spurious_roots,
                    };
                }
                Err(why) => Some(why),
            },
        };
        let counts = self.counts_exact();
        let (orientations, printed, continuum, spurious_roots) =
            exact_orientations(self, &request.k_beta, digits);
        Solution {
            continuum: continuum || counts.continuum,
            counts,
            proved_by: ProvedBy::Exact,
            filter_declined: declined,
            orientations,
            printed,
            digits,
            spurious_roots,
        }
    }
}

/// The exact path's orientations with every printed value certified where the enclosures allow
/// it: the root enclosures are refined up to [`EXACT_REFINEMENTS`] times to get there.
fn exact_orientations(
    p: &Problem,
    k_beta: &Rational,
    digits: usize,
) -> (
    Vec<SolvedOrientation>,
    Vec<PrintedOrientation>,
    bool,
    Vec<RootOfR>,
) {
    let mut options = SolveOptions::for_digits(digits);
    options.k_beta = k_beta.clone();
    let mut refinements = 0;
    loop {
        let (list, continuum, roots) = p.orientations_and_roots(&options);
        let printed: Vec<PrintedOrientation> =
            list.iter().map(|o| print_exact(p, o, digits)).collect();
        if printed.iter().all(|o| o.certified) || refinements == EXACT_REFINEMENTS {
            let spurious = roots
                .into_iter()
                .filter(|r| matches!(r.kind, RootKind::Spurious(_)))
                .collect();
            let list = list.into_iter().map(SolvedOrientation::Exact).collect();
            return (list, printed, continuum, spurious);
        }
        options.bits *= 2;
        refinements += 1;
    }
}

/// The rounding of every point of `[lo, hi]` to `digits` significant digits, if they agree.
fn certified_f64(iv: &Interval, digits: usize) -> Option<String> {
    certified_significant(&f64_exact(iv.lo)?, &f64_exact(iv.hi)?, digits)
}

/// The filter's orientation printed, or `None` if some value's `f64` enclosure does not
/// certify its rounding.
fn print_float(p: &Problem, o: &FloatOrientation, digits: usize) -> Option<PrintedOrientation> {
    let three = |v: &[Interval; 3]| -> Option<[String; 3]> {
        Some([
            certified_f64(&v[0], digits)?,
            certified_f64(&v[1], digits)?,
            certified_f64(&v[2], digits)?,
        ])
    };
    let q = &o.quaternion;
    let alpha = three(&o.alpha)?;
    let gamma = three(&o.gamma)?;
    let k = three(&o.k)?;
    let residual = printed_residual(p, &alpha, &gamma, &k);
    Some(PrintedOrientation {
        branch: Branch::Generic,
        realises: o.realises,
        y: Some(certified_f64(&o.y, digits)?),
        x: Some(certified_f64(&o.x, digits)?),
        multiplicity: 1,
        alpha,
        beta: three(&o.beta)?,
        gamma,
        k,
        quaternion: [
            certified_f64(&q[0], digits)?,
            certified_f64(&q[1], digits)?,
            certified_f64(&q[2], digits)?,
            certified_f64(&q[3], digits)?,
        ],
        residual,
        certified: true,
    })
}

/// The exact path's orientation printed; a value whose enclosure does not decide its rounding
/// is printed from the midpoint and the result is marked uncertified.
fn print_exact(p: &Problem, o: &Orientation, digits: usize) -> PrintedOrientation {
    let mut certified = true;
    let mut show = |iv: &RationalInterval| -> String {
        certified_significant(&iv.lo, &iv.hi, digits).unwrap_or_else(|| {
            certified = false;
            format_significant(&iv.midpoint(), digits)
        })
    };
    let y = o.y.as_ref().map(&mut show);
    let x = o.x.as_ref().map(&mut show);
    let alpha = [0, 1, 2].map(|i| show(&o.alpha[i]));
    let beta = [0, 1, 2].map(|i| show(&o.beta[i]));
    let gamma = [0, 1, 2].map(|i| show(&o.gamma[i]));
    let k = [0, 1, 2].map(|i| show(&o.k[i]));
    let quaternion = [0, 1, 2, 3].map(|i| show(&o.quaternion[i]));
    let residual = printed_residual(p, &alpha, &gamma, &k);
    PrintedOrientation {
        branch: o.branch,
        realises: o.realises,
        y,
        x,
        multiplicity: o.multiplicity,
        alpha,
        beta,
        gamma,
        k,
        quaternion,
        residual,
        certified,
    }
}

/// The largest residual of equations (1) at the printed values (exact, 3 significant digits).
fn printed_residual(
    p: &Problem,
    alpha: &[String; 3],
    gamma: &[String; 3],
    k: &[String; 3],
) -> String {
    let value = |s: &String| parse_number(s).expect("a printed decimal parses");
    let vec = |v: &[String; 3]| [value(&v[0]), value(&v[1]), value(&v[2])];
    let r = max_residual(p.moments(), p.a(), p.b(), &vec(alpha), &vec(gamma), &vec(k));
    format_significant(&r, 3)
}

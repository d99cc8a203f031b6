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
//! 3. Otherwise the filter's double-double tier ([`precise_orientations_from`]) encloses the
//!    same orientations to about 30 digits, and each orientation whose enclosures certify
//!    every value is printed from them (15 digits are certified this way for nearly every
//!    orientation of floating-point instances).
//! 4. An orientation the double-double tier cannot print (or every orientation, when the tier
//!    declines) is reconstructed on the exact path alone: the filter's certified isolating
//!    interval of its root of `R` is refined by exact bisection and the orientation rebuilt
//!    exactly as the resultant pipeline builds it (`Problem::generic_orientation_in`), with up
//!    to three doublings of the bits until every value is certified; the other roots are
//!    never isolated. The counts stay the filter's proof.
//! 5. If that still leaves a value uncertified (never seen), the whole instance is recomputed
//!    on the exact path, refining the root enclosures up to three times.
//! 6. When the filter declines, the exact path answers everything: counts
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
use super::fast_precise::{precise_orientations_from, PreciseOrientation};
use super::frame::max_residual;
use super::input::Problem;
use super::solve::{
    Branch, Counts, GenericRootContext, Orientation, Realises, RootKind, RootOfR, SolveOptions,
};
use crate::exact::{
    certified_significant, certified_significant_dd_parts, certified_significant_f64,
    format_significant, parse_number, Rational, RationalInterval, Rounded,
};
use crate::interval::{Dd, Interval};

/// Which algorithm [`Problem::solve`] may use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SolvePath {
    /// The float filter first, the exact path where it declines or cannot certify the digits.
    #[default]
    Auto,
    /// Exact arithmetic only (the filter off): the same answer, slower. The reference twin.
    Exact,
}

/// What proved the counts of a [`Solution`] (serde: [`ProvedBy::as_str`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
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
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SolveRequest {
    /// The free component `k.beta` of the gyrostatic moment.
    #[serde(with = "crate::exact::serde_rational")]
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
///
/// Serde (write only): `{"float": ..}`, `{"precise": ..}` or `{"exact": ..}`.
#[derive(Clone, Debug, serde::Serialize)]
#[serde(rename_all = "lowercase")]
#[allow(clippy::large_enum_variant)]
pub enum SolvedOrientation {
    /// The float filter's `f64` enclosures (generic branch, a simple root of `R`).
    Float(FloatOrientation),
    /// The filter's double-double tier (generic branch, a simple root of `R`).
    Precise(PreciseOrientation),
    /// The exact path's rational enclosures.
    Exact(Orientation),
}

impl SolvedOrientation {
    /// The branch that produced it.
    pub fn branch(&self) -> Branch {
        match self {
            SolvedOrientation::Float(_) | SolvedOrientation::Precise(_) => Branch::Generic,
            SolvedOrientation::Exact(o) => o.branch,
        }
    }

    /// `b`, the mirror, or both.
    pub fn realises(&self) -> Realises {
        match self {
            SolvedOrientation::Float(o) => o.realises,
            SolvedOrientation::Precise(o) => o.realises,
            SolvedOrientation::Exact(o) => o.realises,
        }
    }

    /// Multiplicity of `y` as a root of `R` (the filter's roots are simple).
    pub fn multiplicity(&self) -> usize {
        match self {
            SolvedOrientation::Float(_) | SolvedOrientation::Precise(_) => 1,
            SolvedOrientation::Exact(o) => o.multiplicity,
        }
    }
}

/// An orientation as decimal strings: each the rounding to the requested significant digits of
/// every point of its enclosure (see the [module documentation](self)).
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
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
    /// An upper bound on the largest residual of the eight equations (1) at the printed values
    /// of `alpha`, `gamma` and `k` (with `beta = gamma x alpha`), rounded up to 3 significant
    /// digits: what a reader who checks the printed numbers finds, about `10^-digits`. Bounded
    /// in double-double interval arithmetic up to 28 digits, exact above; it depends only on
    /// the printed strings, not on the path that produced the enclosures.
    pub residual: String,
    /// `true` iff every value above is certified; `false` when some enclosure could not decide
    /// its rounding within the refinement budget and its midpoint was printed instead.
    pub certified: bool,
}

/// The answer of [`Problem::solve`]. Serde (write only): every field, `filter_declined` as
/// its message (not the `solve --format json` contract, which is [`super::SolveReport`]).
#[derive(Clone, Debug, serde::Serialize)]
pub struct Solution {
    /// The certified counts.
    pub counts: Counts,
    /// What proved them.
    pub proved_by: ProvedBy,
    /// Why the float filter declined, when it did (`None` when it answered or was off).
    #[serde(serialize_with = "display_option")]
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
    /// The real roots of `R` that yield no orientation, with the reason
    /// ([`RootKind::Spurious`]), and any whose orientations were not reconstructed
    /// ([`RootKind::Undecided`]: the list then misses them, and the report's notes say so).
    /// Exact path only: when the filter answers there are none.
    pub spurious_roots: Vec<RootOfR>,
}

fn display_option<S: serde::Serializer, T: std::fmt::Display>(
    v: &Option<T>,
    s: S,
) -> Result<S::Ok, S::Error> {
    match v {
        Some(v) => s.collect_str(v),
        None => s.serialize_none(),
    }
}

/// Refinements of the exact path's root enclosures (each doubling the bits) before a value that
/// still cannot be certified is printed from its midpoint.
const EXACT_REFINEMENTS: usize = 3;

impl Problem {
    /// Certified counts (see [`Counts`]): the float filter
    /// ([`filtered_counts`](super::filtered_counts)) first, the exact path
    /// ([`Problem::counts_exact`]) whenever the filter declines. Both are proofs and give the
    /// same answer; the filter only changes the speed.
    ///
    /// Cost: a few microseconds when the filter answers (`cargo bench --bench filter`; about
    /// 5 us per line of `count --batch` on `float53` inputs, parsing included); the exact path
    /// (resultant, square-free part, exact root isolation, signs at the roots) is tens to
    /// hundreds of microseconds for short rationals. Errors and panics: none for a validated
    /// [`Problem`].
    ///
    /// # Examples
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::{InputOptions, Problem};
    /// let p = Problem::from_numbers(["1", "2", "3"].map(Into::into), ["2/7", "3/7", "6/7"].map(Into::into),
    ///     ["1/9", "4/9", "8/9"].map(Into::into), InputOptions::default()).unwrap();
    /// let c = p.counts();
    /// assert_eq!((c.real_roots, c.orientations_b, c.orientations_mirror), (Some(4), 2, 2));
    /// assert_eq!(c, p.counts_exact());
    /// ```
    pub fn counts(&self) -> Counts {
        self.counts_traced().0
    }

    /// [`Problem::counts`], together with the reason the float filter declined (`None` when
    /// the filter answered, `Some(reason)` when the exact path did).
    pub fn counts_traced(&self) -> (Counts, Option<FilterFailure>) {
        match super::filtered_counts(self) {
            Ok(c) => (c, None),
            Err(why) => (self.counts_exact(), Some(why)),
        }
    }

    /// Every equilibrium of this case, certified, from one pass (see the
    /// [module documentation](super::solution) for which path answers).
    ///
    /// Guarantee: `counts` is proved; every string of `printed` with `certified == true` is the
    /// correctly rounded value of the true quantity, the same on either [`SolvePath`].
    ///
    /// Cost: the float filter answers most instances with float or short rational inputs in
    /// microseconds (about 75 us per `float53` line of `solve --batch --digits 15` including
    /// parsing and printing, `docs/performance.md`); the exact path (a declined instance, or
    /// [`SolvePath::Exact`]) runs the resultant pipeline, whose cost grows with the bit size of
    /// `J`, `a`, `b` (tens of microseconds to milliseconds for short rationals).
    ///
    /// Errors and panics: none. A [`Problem`] is validated when it is built, so every case has
    /// an answer; a value whose enclosure cannot certify the digits asked for after
    /// three exact refinements (each doubling the bits) is printed from its midpoint with
    /// `certified == false`, never passed off as certified.
    ///
    /// # Examples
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
        let printer = Printer::new(self);
        let declined = match request.path {
            SolvePath::Exact => None,
            SolvePath::Auto => match filtered_solution(self, &request.k_beta) {
                Ok((counts, list)) => {
                    let printed: Option<Vec<PrintedOrientation>> = list
                        .iter()
                        .map(|o| print_float(&printer, o, digits))
                        .collect();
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
                    // the f64 enclosures cannot certify the digits asked for: orientation by
                    // orientation, the double-double tier, else the exact reconstruction of
                    // that orientation's root alone; the counts stay the filter's proof
                    let (orientations, printed, continuum, spurious_roots) =
                        match per_orientation(&printer, &request.k_beta, &list, digits) {
                            Some((orientations, printed)) => {
                                (orientations, printed, false, Vec::new())
                            }
                            None => exact_orientations(self, &request.k_beta, digits),
                        };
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

/// The filter's orientations `list` printed one by one: from the double-double tier's
/// enclosure when it certifies every value, else from the exact reconstruction of that
/// orientation's root alone ([`exact_one`]). `None` (the caller then runs the whole exact
/// path) when the double-double tier declined and some orientation's exact reconstruction
/// fails too, so that a value is never printed uncertified here.
///
/// The strings are those of the exact path: each certified value is the correct rounding of
/// the true value whatever enclosure certified it, and the residual depends on the strings
/// only.
fn per_orientation(
    printer: &Printer<'_>,
    k_beta: &Rational,
    list: &[FloatOrientation],
    digits: usize,
) -> Option<(Vec<SolvedOrientation>, Vec<PrintedOrientation>)> {
    let p = printer.problem;
    let precise = precise_orientations_from(p, k_beta, list).ok();
    let mut context = None;
    let mut orientations = Vec::with_capacity(list.len());
    let mut printed = Vec::with_capacity(list.len());
    for (i, o) in list.iter().enumerate() {
        if let Some(pr) = precise.as_ref().map(|v| &v[i]) {
            if let Some(text) = print_precise(printer, pr, digits) {
                orientations.push(SolvedOrientation::Precise(pr.clone()));
                printed.push(text);
                continue;
            }
        }
        let context = context.get_or_insert_with(|| p.generic_root_context());
        let (exact, text) = exact_one(printer, context, o, k_beta, digits)?;
        orientations.push(SolvedOrientation::Exact(exact));
        printed.push(text);
    }
    Some((orientations, printed))
}

/// The exact path's orientation at the filter's orientation `o` (its certified isolating
/// interval of a simple root of `R` as the starting enclosure,
/// [`Problem::generic_orientation_in`]), printed, with up to [`EXACT_REFINEMENTS`]
/// doublings of the bits as [`exact_orientations`] does; `None` if it is still not certified
/// (or the reconstruction fails, or its pointing disagrees with the filter's: never expected,
/// and then the whole exact path decides).
fn exact_one(
    printer: &Printer<'_>,
    context: &GenericRootContext,
    o: &FloatOrientation,
    k_beta: &Rational,
    digits: usize,
) -> Option<(Orientation, PrintedOrientation)> {
    let lo = crate::exact::f64_exact(o.y.lo)?;
    let hi = crate::exact::f64_exact(o.y.hi)?;
    let mut options = SolveOptions::for_digits(digits);
    options.k_beta = k_beta.clone();
    for _ in 0..=EXACT_REFINEMENTS {
        let exact = printer
            .problem
            .generic_orientation_in(context, &lo, &hi, &options)?;
        if exact.realises != o.realises {
            return None;
        }
        let text = print_exact(printer, &exact, digits);
        if text.certified {
            return Some((exact, text));
        }
        options.bits *= 2;
    }
    None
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
    let printer = Printer::new(p);
    let mut options = SolveOptions::for_digits(digits);
    options.k_beta = k_beta.clone();
    let mut refinements = 0;
    loop {
        let (list, continuum, roots) = p.orientations_and_roots(&options);
        let printed: Vec<PrintedOrientation> = list
            .iter()
            .map(|o| print_exact(&printer, o, digits))
            .collect();
        if printed.iter().all(|o| o.certified) || refinements == EXACT_REFINEMENTS {
            let spurious = roots
                .into_iter()
                .filter(|r| matches!(r.kind, RootKind::Spurious(_) | RootKind::Undecided(_)))
                .collect();
            let list = list.into_iter().map(SolvedOrientation::Exact).collect();
            return (list, printed, continuum, spurious);
        }
        options.bits *= 2;
        refinements += 1;
    }
}

/// What printing the orientations of one case needs besides the enclosures: the problem, and
/// (computed once, on first use) the double-double enclosures of its moments and of `a`, `b`
/// for the residual's bound.
struct Printer<'a> {
    problem: &'a Problem,
    inputs: std::cell::OnceCell<Option<[[Dd; 3]; 3]>>,
}

impl<'a> Printer<'a> {
    fn new(problem: &'a Problem) -> Self {
        Printer {
            problem,
            inputs: std::cell::OnceCell::new(),
        }
    }

    /// `[J, a, b]` enclosed in double-double ([`Dd::from_rational`]), `None` if some value is
    /// beyond its range.
    fn inputs(&self) -> Option<&[[Dd; 3]; 3]> {
        self.inputs
            .get_or_init(|| {
                let three = |v: &[Rational; 3]| -> Option<[Dd; 3]> {
                    Some([
                        Dd::from_rational(&v[0])?,
                        Dd::from_rational(&v[1])?,
                        Dd::from_rational(&v[2])?,
                    ])
                };
                let p = self.problem;
                Some([three(p.moments())?, three(p.a())?, three(p.b())?])
            })
            .as_ref()
    }
}

/// A generic-branch orientation of the filter (`f64` or double-double enclosures of type `T`)
/// printed with `one`, the certified rounding of one enclosure, or `None` if some value does
/// not certify its rounding.
#[allow(clippy::too_many_arguments)]
fn print_generic<T>(
    p: &Printer<'_>,
    realises: Realises,
    y: &T,
    x: &T,
    frame: [&[T; 3]; 4],
    quaternion: &[T; 4],
    digits: usize,
    one: impl Fn(&T) -> Option<(String, Option<Rounded>)>,
) -> Option<PrintedOrientation> {
    let text = |v: &T| one(v).map(|(s, _)| s);
    let three = |v: &[T; 3]| -> Option<([String; 3], [Option<Rounded>; 3])> {
        let [a, b, c] = [one(&v[0])?, one(&v[1])?, one(&v[2])?];
        Some(([a.0, b.0, c.0], [a.1, b.1, c.1]))
    };
    let [alpha, beta, gamma, k] = frame;
    let ((alpha, ra), (beta, _), (gamma, rg), (k, rk)) =
        (three(alpha)?, three(beta)?, three(gamma)?, three(k)?);
    let q = quaternion;
    let residual = printed_residual(p, &alpha, &gamma, &k, digits, Some(&[ra, rg, rk]));
    Some(PrintedOrientation {
        branch: Branch::Generic,
        realises,
        y: Some(text(y)?),
        x: Some(text(x)?),
        multiplicity: 1,
        alpha,
        beta,
        gamma,
        k,
        quaternion: [text(&q[0])?, text(&q[1])?, text(&q[2])?, text(&q[3])?],
        residual,
        certified: true,
    })
}

/// The filter's orientation printed, or `None` if some value's `f64` enclosure does not
/// certify its rounding.
fn print_float(p: &Printer<'_>, o: &FloatOrientation, digits: usize) -> Option<PrintedOrientation> {
    let frame = [&o.alpha, &o.beta, &o.gamma, &o.k];
    print_generic(
        p,
        o.realises,
        &o.y,
        &o.x,
        frame,
        &o.quaternion,
        digits,
        |iv: &Interval| certified_significant_f64(iv.lo, iv.hi, digits).map(|s| (s, None)),
    )
}

/// The double-double tier's orientation printed, or `None` if some value's enclosure does not
/// certify its rounding.
fn print_precise(
    p: &Printer<'_>,
    o: &PreciseOrientation,
    digits: usize,
) -> Option<PrintedOrientation> {
    let frame = [&o.alpha, &o.beta, &o.gamma, &o.k];
    print_generic(
        p,
        o.realises,
        &o.y,
        &o.x,
        frame,
        &o.quaternion,
        digits,
        |x: &Dd| certified_significant_dd_parts(x, digits),
    )
}

/// The exact path's orientation printed; a value whose enclosure does not decide its rounding
/// is printed from the midpoint and the result is marked uncertified.
fn print_exact(p: &Printer<'_>, o: &Orientation, digits: usize) -> PrintedOrientation {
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
    let residual = printed_residual(p, &alpha, &gamma, &k, digits, None);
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

/// Most significant digits for which the residual of the printed values is bounded in
/// double-double arithmetic (its rounding, ~`1e-31`, stays far below `10^-digits`); above, it
/// is computed exactly.
const DD_RESIDUAL_DIGITS: usize = 28;

/// An upper bound on the largest residual of equations (1) at the printed values, rounded up to
/// 3 significant digits: bounded in double-double interval arithmetic for `digits <=`
/// [`DD_RESIDUAL_DIGITS`], exact above (and where the double-double bound is not available).
/// A function of the printed strings and the inputs only, so the same on every path: `parts`
/// may give the digits some of the strings were laid out from ([`Rounded`], for `alpha`,
/// `gamma`, `k` in this order), whose double-double images are then those of the strings
/// without reading them back ([`dd_of_rounded`] equals [`dd_of_decimal`] of the layout).
fn printed_residual(
    p: &Printer<'_>,
    alpha: &[String; 3],
    gamma: &[String; 3],
    k: &[String; 3],
    digits: usize,
    parts: Option<&[[Option<Rounded>; 3]; 3]>,
) -> String {
    if digits <= DD_RESIDUAL_DIGITS {
        let images = |which: usize, v: &[String; 3]| -> Option<[Dd; 3]> {
            let one = |i: usize| match parts.and_then(|r| r[which][i]) {
                Some(r) => dd_of_rounded(r, digits),
                None => dd_of_decimal(&v[i]),
            };
            Some([one(0)?, one(1)?, one(2)?])
        };
        let bound = match (images(0, alpha), images(1, gamma), images(2, k)) {
            (Some(al), Some(ga), Some(kk)) => p
                .inputs()
                .and_then(|[j, a, b]| dd_residual_bound(j, a, b, &al, &ga, &kk)),
            _ => None,
        };
        if let Some(u) = bound {
            if let Some(s) = format_up_3_f64(u) {
                return s;
            }
        }
    }
    let value = |s: &String| parse_number(s).expect("a printed decimal parses");
    let vec = |v: &[String; 3]| [value(&v[0]), value(&v[1]), value(&v[2])];
    let p = p.problem;
    format_up_3(&max_residual(
        p.moments(),
        p.a(),
        p.b(),
        &vec(alpha),
        &vec(gamma),
        &vec(k),
    ))
}

/// A double `u >= 0` rounded up to 3 significant digits, in the layout of
/// [`format_significant`], without rational arithmetic in the common case.
///
/// The result is the least `m 10^k` (`100 <= m <= 999`) at least `u`: with `u = M 2^E` (`M`
/// an integer below `2^53`) and `10^(k+2) <= u < 10^(k+3)`, `m = ceil(u / 10^k)`, computed
/// exactly in `u128` for `-27 <= k < 0` (`u / 10^k = M 5^-k 2^(E-k)`, `5^27 < 2^63`) and for
/// `k >= 0` when `M 2^E` is an integer below `2^128` (`ceil(M 2^E / 10^k)`); `k` is the
/// floating-point estimate of `log10 u - 2`, corrected by the exact test `100 <= floor(u /
/// 10^k) < 1000`. `m = 1000` is `100 10^(k+1)`. Elsewhere (and for the rare `u` where the
/// estimate is off by more than one) the nearest 3-digit decimal is corrected up by an exact
/// comparison, as before. Tests: `tests::rounding_up_to_three_digits_is_the_exact_rule` (both paths).
fn format_up_3_f64(u: f64) -> Option<String> {
    if !(u.is_finite() && u >= 0.0) {
        return None;
    }
    if u == 0.0 {
        return Some("0".into());
    }
    if let Some((m, e)) = ceil_3_digits(u) {
        let m = [m / 100, m / 10 % 10, m % 10].map(|d| b'0' + d as u8);
        let m = std::str::from_utf8(&m).expect("ASCII digits");
        return Some(crate::exact::layout(false, m, e, 3));
    }
    format_up_3_f64_general(u)
}

/// `(m, e)` with `m 10^(e-2)` the least 3-significant-digit decimal `>= u` (`u > 0` finite),
/// `100 <= m <= 999`, when the `u128` arithmetic of [`format_up_3_f64`] applies.
fn ceil_3_digits(u: f64) -> Option<(u64, i64)> {
    let bits = u.to_bits();
    let (mant, exp) = ((bits & ((1u64 << 52) - 1)), ((bits >> 52) & 0x7ff) as i64);
    if exp == 0 {
        return None; // subnormal: the general path
    }
    // u = m2 2^e2
    let (m2, e2) = (u128::from(mant | (1u64 << 52)), exp - 1075);
    // floor and ceil of u / 10^k, or None outside the exact range
    let quotient = |k: i64| -> Option<(u128, u128)> {
        if (-27..0).contains(&k) {
            let p = m2 * 5u128.pow((-k) as u32); // < 2^116
            let s = e2 - k; // u / 10^k = p 2^s
            if s >= 0 {
                let v = p.checked_shl(s as u32).filter(|v| v >> (s as u32) == p)?;
                Some((v, v))
            } else {
                let s = (-s) as u32;
                if s >= 128 {
                    return None;
                }
                let f = p >> s;
                Some((f, f + u128::from(f << s != p)))
            }
        } else if (0..=38).contains(&k) && (0..=74).contains(&e2) {
            let n = m2 << e2; // < 2^127
            let d = 10u128.pow(k as u32);
            let f = n / d;
            Some((f, f + u128::from(f * d != n)))
        } else {
            None
        }
    };
    let mut k = u.log10().floor() as i64 - 2;
    for _ in 0..2 {
        let (f, c) = quotient(k)?;
        if f < 100 {
            k -= 1;
        } else if f >= 1000 {
            k += 1;
        } else {
            return Some(if c == 1000 {
                (100, k + 3)
            } else {
                (c as u64, k + 2)
            });
        }
    }
    None
}

/// [`format_up_3_f64`] by the nearest 3-digit decimal (Rust's correctly rounded `{:.2e}`),
/// moved up one unit when an exact comparison finds it below `u`.
fn format_up_3_f64_general(u: f64) -> Option<String> {
    if !(u.is_finite() && u >= 0.0) {
        return None;
    }
    if u == 0.0 {
        return Some("0".into());
    }
    // Rust's `{:.2e}` is the correctly rounded (ties to even) 3-digit decimal `d.dd e E`
    let nearest = format!("{u:.2e}");
    let (mantissa, exponent) = nearest.split_once('e')?;
    let mut m: u32 = mantissa.replace('.', "").parse().ok()?;
    let mut e: i64 = exponent.parse().ok()?;
    let v: f64 = nearest.parse().ok()?;
    // v is the double nearest to the decimal; v > u (v < u) proves decimal > u (decimal < u)
    let below = if v == u {
        crate::exact::parse_number(&nearest).ok()? < crate::exact::f64_exact(u)?
    } else {
        v < u
    };
    if below {
        m += 1;
        if m == 1000 {
            m = 100;
            e += 1;
        }
    }
    Some(crate::exact::layout(false, &m.to_string(), e, 3))
}

/// `q >= 0` rounded up to 3 significant digits, in the layout of [`format_significant`].
fn format_up_3(q: &Rational) -> String {
    let s = format_significant(q, 3);
    let v = parse_number(&s).expect("a printed decimal parses");
    if v >= *q {
        return s;
    }
    // one unit in the last of the three places: every digit of the mantissa to 0, the last to 1
    let (mantissa, exponent) = s.split_once('e').map_or((s.as_str(), ""), |(m, e)| (m, e));
    let last = mantissa
        .rfind(|c: char| c.is_ascii_digit())
        .expect("a digit");
    let unit: String = mantissa
        .char_indices()
        .map(|(i, c)| match c {
            _ if i == last => '1',
            '0'..='9' => '0',
            other => other,
        })
        .collect();
    let unit = if exponent.is_empty() {
        unit
    } else {
        format!("{unit}e{exponent}")
    };
    format_significant(&(v + parse_number(&unit).expect("a decimal")), 3)
}

/// The exact value of a printed decimal (`-0.00123`, `1.2345e-7`) as a double-double
/// enclosure, without rational arithmetic when it has at most 31 significant digits and a
/// moderate exponent; `None` otherwise.
fn dd_of_decimal(s: &str) -> Option<Dd> {
    let (negative, s) = match s.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, s),
    };
    let (mantissa, exponent) = match s.split_once('e') {
        Some((m, e)) => (m, e.parse::<i32>().ok()?),
        None => (s, 0),
    };
    let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let digits: String = [int, frac].concat();
    if digits.len() > 31 || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    let m: u128 = digits.parse().ok()?;
    dd_of_digits(negative, m, exponent - frac.len() as i32)
}

/// `-+ m 10^scale` (`m < 10^31`) as a double-double enclosure of its exact value: the one
/// computation behind [`dd_of_decimal`] and [`dd_of_rounded`], so both give the same bits.
fn dd_of_digits(negative: bool, m: u128, scale: i32) -> Option<Dd> {
    let mut v = if m < 1 << 53 {
        // exactly a double: the general split below gives the same (m, 0), without the
        // 128-bit conversions
        Dd::exact_sum(m as u64 as f64, 0.0)
    } else {
        // m < 10^31 < 2^106: hi is m rounded to a double, and m - hi (below 2^53) is exact
        let hi = m as f64;
        let lo = (m as i128 - hi as i128) as f64;
        Dd::exact_sum(hi, lo)
    };
    if scale != 0 {
        v = v * power_of_ten(scale)?;
    }
    Some(if negative { -v } else { v })
}

/// [`dd_of_decimal`] of the string the rounding `r` to `digits` significant digits is laid out
/// as (`exact::layout`), from its digits: `m 10^(e - digits + 1)`, declined where
/// [`dd_of_decimal`] declines (more than 31 written digits: fixed notation for
/// `-5 <= e < 0` writes `digits - e` of them, leading zeros included).
fn dd_of_rounded(r: Rounded, digits: usize) -> Option<Dd> {
    match r {
        Rounded::Zero => dd_of_digits(false, 0, 0),
        Rounded::Digits { negative, m, e } => {
            let d = i64::try_from(digits).ok()?;
            let written = if (-5..0).contains(&e) { d - e } else { d };
            if written > 31 {
                return None;
            }
            dd_of_digits(negative, m, i32::try_from(e - d + 1).ok()?)
        }
    }
}

/// `10^n` as a double-double enclosure, for `|n| <= 60` (from a table built once).
fn power_of_ten(n: i32) -> Option<Dd> {
    use std::sync::OnceLock;
    static TABLE: OnceLock<Vec<Option<Dd>>> = OnceLock::new();
    let table = TABLE.get_or_init(|| {
        (-60i64..=60)
            .map(|k| {
                let ten = Rational::from(10u32);
                let mut q = Rational::from(1u32);
                for _ in 0..k.unsigned_abs() {
                    q *= &ten;
                }
                if k < 0 {
                    q = Rational::from(1u32) / q;
                }
                Dd::from_rational(&q)
            })
            .collect()
    });
    table.get(usize::try_from(n + 60).ok()?).copied().flatten()
}

/// A rigorous upper bound (a double) on the largest residual of the eight equations at the
/// printed values (as [`max_residual`] defines them), given as the double-double enclosures
/// `al`, `ga`, `kk` of their exact values (of `alpha`, `gamma`, `k`), with the moments `j`
/// and the vectors `a`, `b` enclosed the same way ([`Printer::inputs`]), by double-double
/// interval arithmetic; `None` if a division is not decided.
fn dd_residual_bound(
    j: &[Dd; 3],
    a: &[Dd; 3],
    b: &[Dd; 3],
    al: &[Dd; 3],
    ga: &[Dd; 3],
    kk: &[Dd; 3],
) -> Option<f64> {
    let (j, a, b, al, ga, kk) = (*j, *a, *b, *al, *ga, *kk);
    let dot = |u: &[Dd; 3], v: &[Dd; 3]| u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    let jdot =
        |u: &[Dd; 3], v: &[Dd; 3]| j[0] * u[0] * v[0] + j[1] * u[1] * v[1] + j[2] * u[2] * v[2];
    // beta = gamma x alpha
    let be = [
        ga[1] * al[2] - ga[2] * al[1],
        ga[2] * al[0] - ga[0] * al[2],
        ga[0] * al[1] - ga[1] * al[0],
    ];
    let one = Dd::exact(1.0);
    let residuals = [
        jdot(&al, &ga),
        dot(&al, &ga),
        dot(&al, &al) - one,
        dot(&ga, &ga) - one,
        dot(&a, &al) - b[0],
        dot(&a, &ga) - b[2],
        (dot(&kk, &al) + jdot(&al, &be)).checked_div(j[2])?,
        (dot(&kk, &ga) + jdot(&ga, &be) * 4.0).checked_div(j[2])?,
    ];
    let mut bound = 0.0f64;
    for r in residuals {
        let iv = r.to_interval()?;
        bound = bound.max(iv.hi.max(-iv.lo));
    }
    Some(bound)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `float53` lines of `benches/peers` (seed 20261213) with a small component of `b`, where
    /// the double-double tier cannot certify every value at 15 digits.
    const HARD: [([&str; 3], [&str; 3], [&str; 3]); 6] = [
        (
            ["4.132447088671196", "8.281838182716442", "9.93414783143629"],
            [
                "-0.4970082167118982",
                "0.7178462285055617",
                "-0.4875239735040725",
            ],
            [
                "0.0001826813219331966",
                "0.8656469243396068",
                "0.5006549400624284",
            ],
        ),
        (
            ["5.965265887730517", "6.19109677921993", "7.176831199135966"],
            [
                "0.2329696975585484",
                "-0.7657693443169228",
                "-0.5994350935037993",
            ],
            [
                "0.006060204556431012",
                "-0.9922454686538102",
                "-0.12414589746227839",
            ],
        ),
        (
            ["4.34567116735547", "4.389059363000457", "8.186990532836226"],
            [
                "0.6744085336390078",
                "0.5571155573555511",
                "-0.4845568960476129",
            ],
            [
                "-0.004568497897530227",
                "-0.9932164678442031",
                "0.11619026133908666",
            ],
        ),
        (
            [
                "1.4201699926233595",
                "1.4213901188561897",
                "7.820396671046421",
            ],
            [
                "0.5907182354269899",
                "0.6886700791442518",
                "0.4204586643482013",
            ],
            [
                "-0.9031458951306637",
                "-0.29206515794220894",
                "0.31468307171633",
            ],
        ),
        (
            [
                "2.3885582573253554",
                "2.5251534037546897",
                "8.453338939576525",
            ],
            [
                "0.1586530774200587",
                "-0.9870580784838578",
                "-0.023357027312974094",
            ],
            [
                "0.05571460697949952",
                "0.0007546755960425991",
                "-0.9984464497577548",
            ],
        ),
        (
            [
                "2.0756597262780394",
                "3.358676924229742",
                "5.6786769398939665",
            ],
            [
                "-0.8095872950452502",
                "0.5714613950194675",
                "-0.13416514340065855",
            ],
            [
                "0.9999248066124015",
                "-0.001727553244909006",
                "0.012140703477874486",
            ],
        ),
    ];

    fn problem(j: [&str; 3], a: [&str; 3], b: [&str; 3]) -> Problem {
        Problem::from_numbers(
            j.map(Into::into),
            a.map(Into::into),
            b.map(Into::into),
            super::super::InputOptions::default(),
        )
        .unwrap()
    }

    /// The per-orientation exact fallback is the exact path's twin: for every orientation the
    /// filter encloses, the exact reconstruction of its root alone (from the filter's interval)
    /// prints the strings the whole exact path prints, at 6, 15 and 20 digits, on the hard
    /// lines and on short rational inputs.
    #[test]
    fn the_per_orientation_fallback_is_the_exact_paths_twin() {
        let mut cases: Vec<Problem> = HARD.iter().map(|&(j, a, b)| problem(j, a, b)).collect();
        cases.push(problem(
            ["1", "2", "3"],
            ["2/7", "3/7", "6/7"],
            ["1/9", "4/9", "8/9"],
        ));
        cases.push(problem(
            ["1.5", "2", "3.25"],
            ["0.6", "0", "0.8"],
            ["0.36", "0.48", "0.8"],
        ));
        let zero = Rational::from(0u32);
        let mut compared = 0;
        for p in &cases {
            let Ok((_, list)) = filtered_solution(p, &zero) else {
                continue;
            };
            let printer = Printer::new(p);
            let context = p.generic_root_context();
            for digits in [6, 15, 20] {
                let (_, exact, _, _) = exact_orientations(p, &zero, digits);
                assert_eq!(list.len(), exact.len());
                for (o, e) in list.iter().zip(&exact) {
                    let (_, text) = exact_one(&printer, &context, o, &zero, digits)
                        .expect("the fallback certifies where the exact path does");
                    assert!(e.certified);
                    assert_eq!(&text, e);
                    compared += 1;
                }
            }
        }
        assert!(compared >= 60, "{compared}");
    }

    /// On the hard lines `solve` takes the per-orientation fallback (some orientation comes
    /// from the exact path, the counts from the filter) and prints what the exact path prints.
    #[test]
    fn solve_falls_back_orientation_by_orientation() {
        let mut fallbacks = 0;
        for &(j, a, b) in &HARD {
            let p = problem(j, a, b);
            let fast = p.solve(&SolveRequest::digits(15));
            let exact = p.solve(&SolveRequest {
                path: SolvePath::Exact,
                ..SolveRequest::digits(15)
            });
            assert_eq!(fast.printed, exact.printed);
            assert_eq!(fast.counts, exact.counts);
            let from_exact = fast
                .orientations
                .iter()
                .filter(|o| matches!(o, SolvedOrientation::Exact(_)))
                .count();
            if fast.proved_by == ProvedBy::Filter && from_exact > 0 {
                fallbacks += 1;
            }
        }
        assert!(fallbacks >= 1, "no hard line took the fallback");
    }

    /// The fast rounding up (its `u128` path and its general path) agrees with the exact one
    /// on doubles of every magnitude, on 3-digit decimals themselves and next to them, and at
    /// the carries (9.995 -> 10.0).
    #[test]
    fn rounding_up_to_three_digits_is_the_exact_rule() {
        let mut cases = vec![
            1.0, 9.995, 9.99e-7, 0.000999, 0.00123, 123.0, 999.5, 1e-300, 7e300,
        ];
        let mut x: f64 = 1.234_567e-20;
        for _ in 0..400 {
            cases.push(x);
            cases.push(f64::from_bits(x.to_bits() + 1));
            x *= 1.379;
        }
        for d in ["1.09e-12", "0.00250", "3.00", "1.00e-5"] {
            let v: f64 = d.parse().unwrap();
            cases.extend([
                v,
                f64::from_bits(v.to_bits() - 1),
                f64::from_bits(v.to_bits() + 1),
            ]);
        }
        // the decades of the u128 path's range and beyond it: powers of ten, the 3-digit
        // carries and the decimals 1.01 10^j, each with its neighbouring doubles
        for j in -32..42 {
            for t in ["1", "9.995", "9.99", "1.01", "5.005"] {
                let v: f64 = format!("{t}e{j}").parse().unwrap();
                cases.extend([
                    v,
                    f64::from_bits(v.to_bits() - 1),
                    f64::from_bits(v.to_bits() + 1),
                ]);
            }
        }
        cases.extend([f64::MIN_POSITIVE, 4.9e-324, f64::MAX, 2f64.powi(74) * 1.5]);
        let mut fast = 0;
        for u in cases {
            let exact = format_up_3(&crate::exact::f64_exact(u).unwrap());
            assert_eq!(format_up_3_f64(u).unwrap(), exact, "{u:e}");
            assert_eq!(format_up_3_f64_general(u).unwrap(), exact, "{u:e}");
            fast += usize::from(ceil_3_digits(u).is_some());
            // and it is an upper bound with three digits
            assert!(parse_number(&exact).unwrap() >= crate::exact::f64_exact(u).unwrap());
        }
        assert!(fast > 600, "{fast}");
    }

    /// The residual's image of a decimal taken from its digits is, bit for bit, the image of
    /// the printed string read back, at every layout (fixed, leading zeros, scientific, zero).
    #[test]
    fn images_from_digits_are_the_images_of_the_strings() {
        let mut x = 1.234_567_891_234_5e-9;
        let mut checked = 0;
        for i in 0..600 {
            let v = if i % 3 == 0 { -x } else { x };
            for digits in [1, 6, 12, 15, 20, 25, 28] {
                let enclosure = Dd::exact(v) * Dd::exact(1.0 + 1e-3 * f64::from(i % 7));
                if let Some((s, Some(r))) = certified_significant_dd_parts(&enclosure, digits) {
                    let (a, b) = (dd_of_rounded(r, digits), dd_of_decimal(&s));
                    assert_eq!(
                        a.map(|d| (d.hi(), d.lo(), d.radius())),
                        b.map(|d| (d.hi(), d.lo(), d.radius())),
                        "{s}"
                    );
                    checked += 1;
                }
            }
            x *= 1.173;
        }
        let zero = certified_significant_dd_parts(&Dd::ZERO, 15).unwrap();
        assert_eq!(zero.0, "0");
        let z = dd_of_rounded(zero.1.unwrap(), 15).unwrap();
        assert_eq!((z.hi(), z.lo()), (0.0, 0.0));
        assert!(checked > 3000, "{checked}");
    }

    /// A printed decimal is enclosed exactly by its double-double image.
    #[test]
    fn decimals_become_enclosures_of_their_exact_value() {
        for s in [
            "-0.236804235998",
            "1.2345e-7",
            "0.000012",
            "-2.66649683856",
            "3",
            "0",
        ] {
            let q = parse_number(s).unwrap();
            let (lo, hi) = dd_of_decimal(s).unwrap().bounds_rational().unwrap();
            assert!(lo <= q && q <= hi, "{s}");
        }
        assert!(dd_of_decimal("1.2345678901234567890123456789012345").is_none());
    }
}

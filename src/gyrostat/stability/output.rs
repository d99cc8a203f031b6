//! The stability report of one orientation: the verdict at the given `k_beta`, certified
//! enclosures of the eigenvalues of `C` and of the roots `mu` of `P(mu)`, and the `k_beta`
//! ranges; and its JSON form.

use super::exact::{EndSource, ExactEquilibrium, KBetaRanges, RangeEnd};
use super::formulas::M3;
use super::{StabilityError, Verdict, VerdictKind, Which};
use crate::exact::{certified_significant, format_significant, Rational, RationalInterval};
use crate::gyrostat::input::Problem;
use crate::gyrostat::solve::Orientation;
use crate::interval::approximate_roots;
use crate::roots::RealAlgebraic;
use serde_json::Value;

/// Everything `resultant-cli stability` reports for one orientation.
#[derive(Debug, Clone)]
pub struct StabilityReport {
    /// The `k_beta` used.
    pub k_beta: Rational,
    /// The exact verdict there.
    pub verdict: Verdict,
    /// Enclosures `(lo, hi)` of the eigenvalues of `C`, increasing.
    pub c_eigenvalues: [(Rational, Rational); 3],
    /// Enclosures of the roots `mu` of `P(mu)`: `((re_lo, re_hi), (im_lo, im_hi))`, by
    /// increasing real part (a real root has the point imaginary part 0).
    pub mu: Vec<((Rational, Rational), (Rational, Rational))>,
    /// The verdict for every `k_beta`.
    pub ranges: KBetaRanges,
    /// The exact equilibrium.
    pub equilibrium: ExactEquilibrium,
}

/// The stability of one equilibrium orientation `o` of `problem` at the gyrostatic-moment
/// component `k_beta`, with the verdict for every other `k_beta`: the entry point of
/// `resultant-cli stability` and `solve --stability`.
///
/// Computes, for the linearisation `J theta'' + G theta' + C theta = 0` about `o` (module
/// documentation), the [`Verdict`] at `k_beta`, enclosures of the eigenvalues of `C` and of
/// the roots `mu = lambda^2` of `P(mu) = det(J mu + G sqrt(mu) + C)`, and the
/// [`KBetaRanges`]: the real `k_beta` line cut at the real algebraic zeros of `det C` and of
/// the discriminant of `P`, each open piece with its verdict.
///
/// **Guarantee.** Exact: the equilibrium is represented in the number field `Q(t*)` of its
/// root of the circle quartic ([`ExactEquilibrium`]), every sign deciding a verdict is proved
/// there (an `"undecided"` verdict names the vanishing quantity, never a guess), and every
/// enclosure is rigorous, about `2^-bits` wide or better with `bits` chosen from `digits`.
///
/// **Complexity.** Dominated by the norms of `det C` and of the discriminant of `P(mu)` over
/// `Q(t*)` (the coefficients exactly in integer arithmetic over the quartic order, the norms
/// modulo word primes, docs/stability.md) and by isolating the range ends; polynomial in the
/// bit sizes of the inputs, milliseconds for the paper's cases.
///
/// # Errors
///
/// [`StabilityError::BadInput`] for `digits` outside `1..=1000`; the errors of
/// [`ExactEquilibrium::from_orientation`]: [`StabilityError::NotExactlyUnit`] (`a` or `b`
/// not exactly unit), [`StabilityError::Continuum`], [`StabilityError::Unmatched`]. No panic.
///
/// # Examples
///
/// ```
/// use resultant_toolkit::exact::Rational;
/// use resultant_toolkit::gyrostat::stability::stability_report;
/// use resultant_toolkit::gyrostat::{InputOptions, Problem, SolveOptions};
/// use resultant_toolkit::poly::ZPoly;
/// let p = Problem::from_numbers(["1", "2", "3"].map(Into::into),
///     ["2/7", "3/7", "6/7"].map(Into::into), ["1/9", "4/9", "8/9"].map(Into::into),
///     InputOptions::default()).unwrap();
/// let (list, _) = p.orientations(&SolveOptions::for_digits(20));
/// let r = stability_report(&p, &list[0], &Rational::from(0u32), 10).unwrap();
/// // the verdict at k_beta = 0 is the one of the range piece that contains 0 (exact signs)
/// let x = ZPoly::from_i64s(&[0, 1]);
/// let at_zero = r.ranges.pieces.iter().find(|piece| {
///     piece.lo.as_ref().is_none_or(|e| e.value.sign_of(&x) < 0)
///         && piece.hi.as_ref().is_none_or(|e| e.value.sign_of(&x) > 0)
/// });
/// assert_eq!(at_zero.map(|piece| piece.kind), Some(r.verdict.kind));
/// assert!(stability_report(&p, &list[0], &Rational::from(0u32), 0).is_err());
/// ```
pub fn stability_report(
    problem: &Problem,
    o: &Orientation,
    k_beta: &Rational,
    digits: usize,
) -> Result<StabilityReport, StabilityError> {
    check_digits(digits)?;
    let e = ExactEquilibrium::from_orientation(problem, o)?;
    let ranges = e.k_beta_ranges();
    Ok(report_of(e, ranges, k_beta, digits))
}

fn check_digits(digits: usize) -> Result<(), StabilityError> {
    if digits == 0 || digits > 1000 {
        return Err(StabilityError::BadInput {
            field: "digits",
            reason: format!("must be between 1 and 1000, got {digits}"),
        });
    }
    Ok(())
}

/// The report of `e` at `k_beta` given its ranges.
fn report_of(
    e: ExactEquilibrium,
    ranges: KBetaRanges,
    k_beta: &Rational,
    digits: usize,
) -> StabilityReport {
    let verdict = e.classify(k_beta);
    let bits = (digits as f64 * 3.33).ceil() as u64 * 2 + 64;
    let (c, _, p) = e.enclosures(k_beta, bits);
    let c_eigenvalues = eigenvalues(&c, digits);
    let disc = e.sign_at(k_beta, Which::Disc);
    let mu = mu_roots(&p, disc, digits, bits);
    StabilityReport {
        k_beta: k_beta.clone(),
        verdict,
        c_eigenvalues,
        mu,
        ranges,
        equilibrium: e,
    }
}

/// [`stability_report`] of every orientation in `list` (of `problem`), in order: the same
/// reports (and errors), with the ranges of all orientations computed together by
/// [`ExactEquilibrium::k_beta_ranges_all`], which computes the norms and their roots once for
/// orientations whose number field and polynomials are exactly equal (the orientations
/// realising the same vector, roots of one circle quartic). The entry point of `resultant-cli
/// stability`, `plot stability` and `solve --stability`.
///
/// ```
/// use resultant_toolkit::exact::Rational;
/// use resultant_toolkit::gyrostat::stability::{stability_report, stability_reports};
/// use resultant_toolkit::gyrostat::{InputOptions, Problem, SolveOptions};
/// let p = Problem::from_numbers(["1", "2", "3"].map(Into::into),
///     ["2/7", "3/7", "6/7"].map(Into::into), ["1/9", "4/9", "8/9"].map(Into::into),
///     InputOptions::default()).unwrap();
/// let (list, _) = p.orientations(&SolveOptions::for_digits(20));
/// let k = Rational::from(0u32);
/// let all = stability_reports(&p, &list, &k, 10);
/// for (o, r) in list.iter().zip(&all) {
///     let one = stability_report(&p, o, &k, 10).unwrap();
///     assert_eq!(r.as_ref().unwrap().to_json(10), one.to_json(10));
/// }
/// ```
pub fn stability_reports(
    problem: &Problem,
    list: &[Orientation],
    k_beta: &Rational,
    digits: usize,
) -> Vec<Result<StabilityReport, StabilityError>> {
    if let Err(err) = check_digits(digits) {
        return list.iter().map(|_| Err(err.clone())).collect();
    }
    let exact: Vec<Result<ExactEquilibrium, StabilityError>> = list
        .iter()
        .map(|o| ExactEquilibrium::from_orientation(problem, o))
        .collect();
    let ok: Vec<&ExactEquilibrium> = exact.iter().filter_map(|e| e.as_ref().ok()).collect();
    let mut ranges = ExactEquilibrium::k_beta_ranges_all(&ok).into_iter();
    exact
        .into_iter()
        .map(|e| {
            let e = e?;
            let r = ranges.next().expect("one range per exact equilibrium");
            Ok(report_of(e, r, k_beta, digits))
        })
        .collect()
}

/// [`stability_json`] of every orientation in `list`, in order, through
/// [`stability_reports`] (the same objects and errors).
pub fn stability_jsons(
    problem: &Problem,
    list: &[Orientation],
    k_beta: &Rational,
    digits: usize,
) -> Vec<Result<Value, StabilityError>> {
    stability_reports(problem, list, k_beta, digits)
        .into_iter()
        .map(|r| r.map(|r| r.to_json(digits)))
        .collect()
}

/// Serde (write only) of the raw report: every field exactly, each enclosure `(lo, hi)` as a
/// [`RationalInterval`] `{"lo", "hi"}` of exact strings, `mu` as `[re, im]` pairs of them (the
/// certified decimal contract is [`StabilityObject`]).
impl serde::Serialize for StabilityReport {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        #[derive(serde::Serialize)]
        struct Raw<'a> {
            #[serde(with = "crate::exact::serde_rational")]
            k_beta: &'a Rational,
            verdict: &'a Verdict,
            c_eigenvalues: Vec<RationalInterval>,
            mu: Vec<[RationalInterval; 2]>,
            ranges: &'a KBetaRanges,
            equilibrium: &'a ExactEquilibrium,
        }
        let iv = |(lo, hi): &(Rational, Rational)| RationalInterval::new(lo.clone(), hi.clone());
        Raw {
            k_beta: &self.k_beta,
            verdict: &self.verdict,
            c_eigenvalues: self.c_eigenvalues.iter().map(iv).collect(),
            mu: self.mu.iter().map(|(re, im)| [iv(re), iv(im)]).collect(),
            ranges: &self.ranges,
            equilibrium: &self.equilibrium,
        }
        .serialize(s)
    }
}

/// The `"stability"` object of one orientation (the contract of `solve --stability`):
///
/// ```text
/// {"k_beta": "<the value used>", "verdict": "lyapunov" | "gyroscopic" | "unstable" | "undecided",
///  "reason": "<one sentence>", "C_eigenvalues": ["..", "..", ".."],
///  "mu": [["re", "im"], ["re", "im"], ["re", "im"]],
///  "k_beta_ranges": {"lyapunov": [["lo", "hi"], ...], "gyroscopic": [...], "unstable": [...]}}
/// ```
///
/// Numbers are decimal strings with `digits` significant digits, certified by their enclosures
/// (fewer digits when an enclosure does not certify them all); unbounded ends are `"-inf"` and
/// `"inf"`. The ranges are open intervals; every `k_beta` that is not a range end belongs to
/// exactly one of them (a key `"undecided"` is added only if some range is undecided, which
/// happens only in degenerate cases where `det C` or the discriminant vanishes identically).
///
/// Errors: [`StabilityError`] (not exactly unit inputs, a continuum, bad `digits`).
pub fn stability_json(
    problem: &Problem,
    o: &Orientation,
    k_beta: &Rational,
    digits: usize,
) -> Result<Value, StabilityError> {
    Ok(stability_report(problem, o, k_beta, digits)?.to_json(digits))
}

/// The `"stability"` object of [`stability_json`] as a serde type: serialised, it gives
/// exactly the JSON of the contract (the field order is the contract's).
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct StabilityObject {
    /// The `k_beta` used, to the requested digits.
    pub k_beta: String,
    /// The verdict there.
    pub verdict: VerdictKind,
    /// Why, in one sentence.
    pub reason: String,
    /// The eigenvalues of `C`, increasing, certified decimal strings.
    #[serde(rename = "C_eigenvalues")]
    pub c_eigenvalues: Vec<String>,
    /// The roots `mu` of `P(mu)` as `[re, im]`.
    pub mu: Vec<[String; 2]>,
    /// The `k_beta` ranges of each verdict.
    pub k_beta_ranges: KBetaRangesObject,
}

/// The `"k_beta_ranges"` member: open intervals `[lo, hi]` (`"-inf"`, `"inf"` for unbounded
/// ends) of each verdict; `undecided` only when some range is undecided.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct KBetaRangesObject {
    /// Where `C` is positive definite.
    pub lyapunov: Vec<[String; 2]>,
    /// Where the equilibrium is gyroscopically stable.
    pub gyroscopic: Vec<[String; 2]>,
    /// Where it is unstable.
    pub unstable: Vec<[String; 2]>,
    /// Undecided pieces (degenerate cases only); absent when there is none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub undecided: Option<Vec<[String; 2]>>,
}

impl StabilityReport {
    /// The serde form of the `"stability"` object ([`StabilityObject`]).
    pub fn to_object(&self, digits: usize) -> StabilityObject {
        let f = |(lo, hi): &(Rational, Rational)| fmt_enclosure(lo, hi, digits);
        let list = |kind: VerdictKind| -> Vec<[String; 2]> {
            self.ranges
                .of(kind)
                .map(|p| {
                    [
                        end_string(p.lo.as_ref(), digits, "-inf"),
                        end_string(p.hi.as_ref(), digits, "inf"),
                    ]
                })
                .collect()
        };
        let undecided = list(VerdictKind::Undecided);
        StabilityObject {
            k_beta: format_significant(&self.k_beta, digits),
            verdict: self.verdict.kind,
            reason: self.verdict.reason.clone(),
            c_eigenvalues: self.c_eigenvalues.iter().map(f).collect(),
            mu: self.mu.iter().map(|(re, im)| [f(re), f(im)]).collect(),
            k_beta_ranges: KBetaRangesObject {
                lyapunov: list(VerdictKind::Lyapunov),
                gyroscopic: list(VerdictKind::Gyroscopic),
                unstable: list(VerdictKind::Unstable),
                undecided: (!undecided.is_empty()).then_some(undecided),
            },
        }
    }

    /// The JSON object of [`stability_json`] (the serialisation of
    /// [`StabilityReport::to_object`]).
    pub fn to_json(&self, digits: usize) -> Value {
        serde_json::to_value(self.to_object(digits)).expect("plain strings and arrays")
    }
}

/// A range end printed to `digits` significant digits, certified (the isolating interval is
/// refined until both ends round alike).
pub(crate) fn end_string(end: Option<&RangeEnd>, digits: usize, unbounded: &str) -> String {
    match end {
        None => unbounded.to_string(),
        Some(e) => algebraic_string(&e.value, digits),
    }
}

/// A real algebraic number to `digits` significant digits, certified.
pub fn algebraic_string(x: &RealAlgebraic, digits: usize) -> String {
    if let Some(r) = x.to_rational() {
        return format_significant(&r, digits);
    }
    let mut a = x.clone();
    let mut bits = (digits as f64 * 3.33).ceil() as u64 + 16;
    for _ in 0..8 {
        a.refine_relative(bits);
        let (lo, hi) = a.interval();
        if let Some(s) = certified_significant(&lo, &hi, digits) {
            return s;
        }
        bits *= 2;
    }
    a.to_decimal(digits)
}

/// The rounding of `[lo, hi]` to the most significant digits (at most `digits`) that the
/// enclosure certifies; `"0"` for an enclosure of a number that may be 0 and certifies no
/// digit.
pub(crate) fn fmt_enclosure(lo: &Rational, hi: &Rational, digits: usize) -> String {
    for d in (1..=digits).rev() {
        if let Some(s) = certified_significant(lo, hi, d) {
            return s;
        }
    }
    if *lo <= 0u32 && *hi >= 0u32 {
        "0".to_string()
    } else {
        format_significant(&((lo + hi) / Rational::from(2)), 1)
    }
}

fn pt(q: &Rational) -> RationalInterval {
    RationalInterval::point(q.clone())
}

fn det3(c: &M3<RationalInterval>) -> RationalInterval {
    let m = |a: &RationalInterval, b: &RationalInterval| a.mul(b);
    let t0 = m(&c[0][0], &m(&c[1][1], &c[2][2]).sub(&m(&c[1][2], &c[2][1])));
    let t1 = m(&c[0][1], &m(&c[1][0], &c[2][2]).sub(&m(&c[1][2], &c[2][0])));
    let t2 = m(&c[0][2], &m(&c[1][0], &c[2][1]).sub(&m(&c[1][1], &c[2][0])));
    t0.sub(&t1).add(&t2)
}

/// The number of eigenvalues of the symmetric `C` below `x`: the sign changes of the leading
/// principal minors of `C - x I` (Jacobi), when all are decided nonzero.
fn count_below(c: &M3<RationalInterval>, x: &Rational) -> Option<usize> {
    let mut s = c.clone();
    for (i, row) in s.iter_mut().enumerate() {
        row[i] = row[i].sub(&pt(x));
    }
    let d1 = s[0][0].clone();
    let d2 = s[0][0].mul(&s[1][1]).sub(&s[0][1].mul(&s[1][0]));
    let d3 = det3(&s);
    let signs = [1, d1.sign()?, d2.sign()?, d3.sign()?];
    if signs.contains(&0) {
        return None;
    }
    Some(signs.windows(2).filter(|w| w[0] != w[1]).count())
}

fn to_f64(q: &Rational) -> f64 {
    crate::exact::rational_to_f64_nearest(q)
}

fn from_f64(x: f64) -> Rational {
    Rational::try_from(x).unwrap_or_else(|_| Rational::from(0))
}

/// Certified enclosures of the eigenvalues of the symmetric `C` (increasing), by bisection on
/// the inertia count [`count_below`], started from `f64` approximations.
fn eigenvalues(c: &M3<RationalInterval>, digits: usize) -> [(Rational, Rational); 3] {
    let mid: [[f64; 3]; 3] =
        std::array::from_fn(|r| std::array::from_fn(|s| to_f64(&c[r][s].midpoint())));
    let approx = sym_eigen_f64(&mid);
    let bound: f64 = mid
        .iter()
        .map(|r| r.iter().map(|x| x.abs()).sum::<f64>())
        .fold(0.0, f64::max)
        + 1.0;
    std::array::from_fn(|i| {
        let ok_lo = |x: &Rational| count_below(c, x).is_some_and(|n| n <= i);
        let ok_hi = |x: &Rational| count_below(c, x).is_some_and(|n| n > i);
        let mut delta = approx[i].abs().max(1e-300) * 1e-13 + 1e-300;
        let (mut lo, mut hi) = (None, None);
        for _ in 0..200 {
            let l = from_f64(approx[i] - delta);
            let h = from_f64(approx[i] + delta);
            if lo.is_none() && ok_lo(&l) {
                lo = Some(l);
            }
            if hi.is_none() && ok_hi(&h) {
                hi = Some(h);
            }
            if lo.is_some() && hi.is_some() {
                break;
            }
            delta *= 4.0;
            if delta > 4.0 * bound {
                break;
            }
        }
        let (Some(mut lo), Some(mut hi)) = (lo, hi) else {
            // the enclosure of C is too wide: fall back to Gershgorin's bound (certified)
            let b = from_f64(bound) + c_width(c);
            return (-b.clone(), b);
        };
        for _ in 0..(4 * digits + 64) {
            if certified_significant(&lo, &hi, digits).is_some() {
                break;
            }
            let m = (&lo + &hi) / Rational::from(2);
            match count_below(c, &m) {
                Some(n) if n > i => hi = m,
                Some(_) => lo = m,
                None => break,
            }
        }
        (lo, hi)
    })
}

fn c_width(c: &M3<RationalInterval>) -> Rational {
    let mut w = Rational::from(0);
    for r in c {
        for x in r {
            w += x.width();
        }
    }
    w
}

/// Eigenvalues of a symmetric 3x3 `f64` matrix, increasing (the trigonometric formula; an
/// approximation only, certified afterwards).
fn sym_eigen_f64(a: &[[f64; 3]; 3]) -> [f64; 3] {
    let p1 = a[0][1].powi(2) + a[0][2].powi(2) + a[1][2].powi(2);
    let q = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
    if p1 == 0.0 {
        let mut d = [a[0][0], a[1][1], a[2][2]];
        d.sort_by(f64::total_cmp);
        return d;
    }
    let p2 = (a[0][0] - q).powi(2) + (a[1][1] - q).powi(2) + (a[2][2] - q).powi(2) + 2.0 * p1;
    let p = (p2 / 6.0).sqrt();
    let b: [[f64; 3]; 3] = std::array::from_fn(|r| {
        std::array::from_fn(|s| (a[r][s] - if r == s { q } else { 0.0 }) / p)
    });
    let detb = b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1])
        - b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0])
        + b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0]);
    let r = (detb / 2.0).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    let e1 = q + 2.0 * p * phi.cos();
    let e3 = q + 2.0 * p * (phi + 2.0 * std::f64::consts::PI / 3.0).cos();
    let e2 = 3.0 * q - e1 - e3;
    let mut e = [e1, e2, e3];
    e.sort_by(f64::total_cmp);
    e
}

fn peval(p: &[RationalInterval; 4], x: &Rational) -> RationalInterval {
    let xi = pt(x);
    let mut acc = p[3].clone();
    for c in p[..3].iter().rev() {
        acc = acc.mul(&xi).add(c);
    }
    acc
}

type Complex = ((Rational, Rational), (Rational, Rational));

/// Enclosures of the roots `mu` of `P(mu) = p0 + p1 mu + p2 mu^2 + p3 mu^3` (enclosed
/// coefficients), given the exact sign `disc` of its discriminant: real roots by sign changes
/// and bisection; a non-real pair (`disc < 0`) from the real root through
/// `mu1 + 2 Re = -p2/p3` and `mu1 |mu|^2 = -p0/p3`; a double root (`disc = 0`) through the
/// closed forms.
fn mu_roots(p: &[RationalInterval; 4], disc: i32, digits: usize, bits: u64) -> Vec<Complex> {
    let zero = || (Rational::from(0), Rational::from(0));
    let c: Vec<f64> = p.iter().map(|x| to_f64(&x.midpoint())).collect();
    let mut approx = approximate_roots(&c);
    approx.sort_by(|a, b| a.0.total_cmp(&b.0));
    let bracket = |x: f64| -> Option<(Rational, Rational)> {
        let mut delta = x.abs().max(1e-300) * 1e-13 + 1e-300;
        for _ in 0..120 {
            let (l, h) = (from_f64(x - delta), from_f64(x + delta));
            let (sl, sh) = (peval(p, &l).sign(), peval(p, &h).sign());
            if let (Some(a), Some(b)) = (sl, sh) {
                if a * b < 0 {
                    return Some(bisect(p, l, h, a, digits));
                }
            }
            delta *= 4.0;
        }
        None
    };
    let reals: Vec<f64> = if disc > 0 {
        approx.iter().map(|z| z.0).collect()
    } else {
        // the real root: the approximation with the smallest |im|
        let best = approx
            .iter()
            .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
            .map(|z| z.0)
            .unwrap_or(0.0);
        vec![best]
    };
    let mut out: Vec<Complex> = Vec::new();
    if disc > 0 {
        for x in reals {
            match bracket(x) {
                Some(r) => out.push((r, zero())),
                None => out.push(((from_f64(x), from_f64(x)), zero())),
            }
        }
        return out;
    }
    let Some(r) = bracket(reals[0]) else {
        return approx
            .iter()
            .map(|z| {
                (
                    (from_f64(z.0), from_f64(z.0)),
                    (from_f64(z.1), from_f64(z.1)),
                )
            })
            .collect();
    };
    let ri = RationalInterval::new(r.0.clone(), r.1.clone());
    let s = p[2].div(&p[3]).map(|x| x.neg()); // sum of the roots
    let prod = p[0].div(&p[3]).map(|x| x.neg()); // product of the roots
    let (Some(s), Some(prod)) = (s, prod) else {
        return vec![(r, zero())];
    };
    let half = Rational::from_signeds(1, 2);
    let re = s.sub(&ri).scale(&half);
    let Some(modsq) = prod.div(&ri) else {
        return vec![(r, zero())];
    };
    let im2 = modsq.sub(&re.square());
    let iv = |x: &RationalInterval| (x.lo.clone(), x.hi.clone());
    if disc < 0 {
        let im = im2.sqrt(bits).unwrap_or_else(|| {
            RationalInterval::new(Rational::from(0), im2.hi.clone().max(Rational::from(0)))
        });
        out.push((r, zero()));
        out.push((iv(&re), (-im.hi.clone(), -im.lo.clone())));
        out.push((iv(&re), iv(&im)));
    } else {
        // disc = 0: a double real root re (im2 = 0 exactly); the simple root r
        out.push((r, zero()));
        out.push((iv(&re), zero()));
        out.push((iv(&re), zero()));
    }
    out.sort_by(|a, b| a.0 .0.cmp(&b.0 .0));
    out
}

fn bisect(
    p: &[RationalInterval; 4],
    mut lo: Rational,
    mut hi: Rational,
    s_lo: i32,
    digits: usize,
) -> (Rational, Rational) {
    for _ in 0..(4 * digits + 64) {
        if certified_significant(&lo, &hi, digits).is_some() {
            break;
        }
        let m = (&lo + &hi) / Rational::from(2);
        match peval(p, &m).sign() {
            Some(0) => return (m.clone(), m),
            Some(s) if s == s_lo => lo = m,
            Some(_) => hi = m,
            None => break,
        }
    }
    (lo, hi)
}

/// One end of a `k_beta` range in `resultant-cli stability --format json`: its value to the
/// requested digits, the square-free polynomial over `Z` it is a root of, where it comes from
/// and whether the verdict changes there.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct RangeEndReport {
    /// The end, certified decimal.
    pub value: String,
    /// Its polynomial in `k` (as text, `ZPoly::to_text`).
    pub polynomial: String,
    /// `"det C"` or `"discriminant"`.
    pub source: EndSource,
    /// [`RangeEnd::verdict_changes`].
    pub verdict_changes: bool,
}

impl RangeEndReport {
    /// The end `e` to `digits` significant digits.
    pub fn new(e: &RangeEnd, digits: usize) -> Self {
        RangeEndReport {
            value: algebraic_string(&e.value, digits),
            polynomial: e.polynomial().to_text("k"),
            source: e.source,
            verdict_changes: e.verdict_changes,
        }
    }
}

/// One orientation of `resultant-cli stability --format json`.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct OrientationStability {
    /// 1-based position in the list of orientations (the order of `Problem::orientations`).
    pub index: usize,
    /// `generic`, `circle`, `group1` .. `group4`.
    pub branch: String,
    /// `b`, `mirror` or `both`.
    pub realises: String,
    /// The stability object ([`StabilityObject`], the contract of `solve --stability`).
    pub stability: StabilityObject,
    /// Every distinct end of the `k_beta` ranges, increasing.
    pub k_beta_ends: Vec<RangeEndReport>,
}

/// The answer of `resultant-cli stability --format json`:
/// `{"k_beta", "continuum", "orientations": [..]}` (no attitude is printed: the verdicts do
/// not depend on a choice of frame).
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct StabilityCommandReport {
    /// The `k_beta` used, to the requested digits.
    pub k_beta: String,
    /// `true` if some circle of frames is a continuum (only isolated orientations are listed).
    pub continuum: bool,
    /// Every isolated orientation with its report.
    pub orientations: Vec<OrientationStability>,
}

impl StabilityCommandReport {
    /// The report of `list` (each orientation with its [`StabilityReport`]) at `k_beta`, every
    /// number to `digits` significant digits.
    pub fn new(
        k_beta: &Rational,
        continuum: bool,
        list: &[(Orientation, StabilityReport)],
        digits: usize,
    ) -> Self {
        StabilityCommandReport {
            k_beta: format_significant(k_beta, digits),
            continuum,
            orientations: list
                .iter()
                .enumerate()
                .map(|(i, (o, r))| OrientationStability {
                    index: i + 1,
                    branch: o.branch.as_str().to_string(),
                    realises: o.realises.as_str().to_string(),
                    stability: r.to_object(digits),
                    k_beta_ends: r
                        .ranges
                        .ends()
                        .into_iter()
                        .map(|e| RangeEndReport::new(e, digits))
                        .collect(),
                })
                .collect(),
        }
    }
}

//! The machine-readable answers of the gyrostat commands, as serde types: one home for the JSON
//! contract of `resultant-cli solve --format json`, `solve --batch` and `count --batch`
//! (`docs/solve.schema.json`), shared by the command line and the Python package.
//!
//! The types only arrange what [`Problem::solve`] proved; every decimal string in them comes
//! from [`PrintedOrientation`] (certified roundings) or from exact values.

use super::circle::Circle;
use super::frames::Conventions;
use super::input::{Problem, UnitStatus};
use super::solution::{PrintedOrientation, ProvedBy, Solution, SolveRequest};
use super::solve::{Counts, Realises, RootKind};
use crate::exact::{certified_significant, format_significant, push_integer, Rational};
use serde::Serialize;
use serde_json::Value;

/// How much of the resultant `R` a solve report carries (`--resultant`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ResultantDetail {
    /// Degrees and the exact coefficients (the default; hundreds of digits each for
    /// floating-point inputs).
    #[default]
    Exact,
    /// `degree`, `squarefree_degree` and `factor_degrees`, without `coeffs`.
    Summary,
    /// `"resultant": null`.
    None,
}

/// What a solve report shows besides the solution.
#[derive(Clone, Debug, Default)]
pub struct ReportOptions {
    /// How much of `R`.
    pub resultant: ResultantDetail,
    /// The batch line's `"id"`, printed first (`None` for a single case: no `"id"` key).
    pub id: Option<Value>,
}

/// The inputs of a case as exact strings (`"input"`), so that an output line can be read
/// without its input line.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct InputEcho {
    /// The principal moments, exactly (`"3/2"`).
    #[serde(rename = "J")]
    pub j: [String; 3],
    /// `a` as solved (after `--normalize`, the replacement).
    pub a: [String; 3],
    /// `b` as solved.
    pub b: [String; 3],
    /// The free component `k.beta`.
    pub k_beta: String,
}

impl InputEcho {
    /// The exact values of `problem`'s vectors and of `k_beta`.
    pub fn of(problem: &Problem, k_beta: &Rational) -> Self {
        let s = |v: &[Rational; 3]| [0, 1, 2].map(|i| rational_string(&v[i]));
        InputEcho {
            j: s(problem.moments()),
            a: s(problem.a()),
            b: s(problem.b()),
            k_beta: rational_string(k_beta),
        }
    }
}

/// `q.to_string()` (`"-3/8"`, `"5"`), through `u64` formatting when the numerator and the
/// denominator fit (every `f64` input does), else malachite's.
fn rational_string(q: &Rational) -> String {
    let (n, d) = (q.numerator_ref(), q.denominator_ref());
    match (u64::try_from(n), u64::try_from(d)) {
        (Ok(n), Ok(d)) => {
            let mut out = String::with_capacity(42);
            push_integer(&mut out, *q < 0u32, n);
            if d != 1 {
                out.push('/');
                push_integer(&mut out, false, d);
            }
            out
        }
        _ => q.to_string(),
    }
}

/// The resultant's part of a solve report.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct ResultantReport {
    /// The degree of `R` in `y`.
    pub degree: Option<usize>,
    /// The exact coefficients, lowest degree first ([`ResultantDetail::Exact`] only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub coeffs: Option<Vec<String>>,
    /// The degree of the square-free part of `R`.
    pub squarefree_degree: Option<usize>,
    /// The degrees of the quartic factors `Q_b`, `Q_b'` (exactly unit inputs), else `[deg R]`.
    pub factor_degrees: Vec<usize>,
}

/// The certified counts of a report (`"counts"`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct CountsReport {
    /// Distinct real roots of `R` (`null` where the resultant branch does not apply).
    pub real_roots: Option<usize>,
    /// Orientations realising `b`.
    pub orientations_b: usize,
    /// Orientations realising the mirror.
    pub orientations_mirror: usize,
}

impl From<&Counts> for CountsReport {
    fn from(c: &Counts) -> Self {
        CountsReport {
            real_roots: c.real_roots,
            orientations_b: c.orientations_b,
            orientations_mirror: c.orientations_mirror,
        }
    }
}

/// One orientation of a report: [`PrintedOrientation`] with the JSON spelling of its enums.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct OrientationReport {
    /// `generic`, `circle`, `group1` .. `group4`.
    pub branch: &'static str,
    /// `b`, `mirror` or `both`.
    pub realises: &'static str,
    /// `y = gamma2/gamma1`, or `null`.
    pub y: Option<String>,
    /// `x = alpha2/alpha3`, or `null`.
    pub x: Option<String>,
    /// Multiplicity of `y` as a root of `R`.
    pub multiplicity: usize,
    /// `alpha`, body frame.
    pub alpha: [String; 3],
    /// `beta`, body frame.
    pub beta: [String; 3],
    /// `gamma`, body frame.
    pub gamma: [String; 3],
    /// The gyrostatic moment `k`.
    pub k: [String; 3],
    /// `(w, x, y, z)`, scalar first, orbital -> body.
    pub quaternion: [String; 4],
    /// The residual of equations (1) at the printed values.
    pub residual: String,
    /// The stability analysis (`solve --stability`): the object of
    /// [`stability_json`](super::stability::stability_json), or `{"error": ..}` when it could
    /// not be made (inputs not exactly unit, a continuum).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stability: Option<Value>,
    /// The DCM of the body relative to the report's frame (`--frame`): rows are body axes in
    /// frame coordinates ([`frames::dcm_from_axes`](super::dcm_from_axes)).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dcm: Option<[[String; 3]; 3]>,
    /// Euler angles in degrees relative to the report's frame (`--euler`), in the printed order
    /// of [`EulerSequence`](super::EulerSequence); `null` for an undecided angle.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub euler_deg: Option<[Option<String>; 3]>,
    /// Initial conditions for a simulator (`solve --export`, [`super::export`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub export: Option<ExportReport>,
}

impl From<&PrintedOrientation> for OrientationReport {
    fn from(o: &PrintedOrientation) -> Self {
        OrientationReport::from(o.clone())
    }
}

impl From<PrintedOrientation> for OrientationReport {
    fn from(o: PrintedOrientation) -> Self {
        OrientationReport {
            branch: o.branch.as_str(),
            realises: o.realises.as_str(),
            y: o.y,
            x: o.x,
            multiplicity: o.multiplicity,
            alpha: o.alpha,
            beta: o.beta,
            gamma: o.gamma,
            k: o.k,
            quaternion: o.quaternion,
            residual: o.residual,
            stability: None,
            dcm: None,
            euler_deg: None,
            export: None,
        }
    }
}

/// The answer of `solve --format json` (and of one `solve --batch` line).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SolveReport {
    /// The batch line's id (batch mode only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub id: Option<Value>,
    /// Always `true` (failures are [`BatchLineError`](super::BatchLineError) lines).
    pub ok: bool,
    /// The inputs as solved.
    pub input: InputEcho,
    /// `R`, as much as asked for; `null` if the resultant branch does not apply or with
    /// [`ResultantDetail::None`].
    pub resultant: Option<ResultantReport>,
    /// The certified counts.
    pub counts: CountsReport,
    /// Every isolated orientation.
    pub orientations: Vec<OrientationReport>,
    /// Notes: inputs not exactly unit or replaced, continua, spurious roots of `R`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
    /// The conventions of every attitude number above (frame, quaternion order and meaning,
    /// DCM direction, Euler sequence, units).
    pub conventions: Conventions,
}

impl SolveReport {
    /// The report as one line of compact JSON: byte for byte `serde_json::to_string(self)`
    /// (the batch modes' output; `tests` in this module check the equality, escapes
    /// included), written by pushes into one `String`. A string that needs no JSON escape (no
    /// `"`, `\`, or control character: every decimal, every name) is copied as it is; any other
    /// string, and the optional objects (`stability`, `dcm`, `euler_deg`, `export`, the `id`),
    /// go through `serde_json`.
    pub fn to_json_string(&self) -> String {
        let mut out = String::with_capacity(4096);
        out.push('{');
        if let Some(id) = &self.id {
            out.push_str("\"id\":");
            json_id(&mut out, id);
            out.push(',');
        }
        out.push_str(if self.ok {
            "\"ok\":true"
        } else {
            "\"ok\":false"
        });
        let i = &self.input;
        out.push_str(",\"input\":{\"J\":");
        json_strs(&mut out, &i.j);
        out.push_str(",\"a\":");
        json_strs(&mut out, &i.a);
        out.push_str(",\"b\":");
        json_strs(&mut out, &i.b);
        out.push_str(",\"k_beta\":");
        json_str(&mut out, &i.k_beta);
        out.push_str("},\"resultant\":");
        match &self.resultant {
            None => out.push_str("null"),
            Some(r) => {
                out.push_str("{\"degree\":");
                json_usize(&mut out, r.degree);
                if let Some(coeffs) = &r.coeffs {
                    out.push_str(",\"coeffs\":");
                    json_strs(&mut out, coeffs);
                }
                out.push_str(",\"squarefree_degree\":");
                json_usize(&mut out, r.squarefree_degree);
                out.push_str(",\"factor_degrees\":[");
                for (n, d) in r.factor_degrees.iter().enumerate() {
                    if n > 0 {
                        out.push(',');
                    }
                    json_usize(&mut out, Some(*d));
                }
                out.push_str("]}");
            }
        }
        let c = &self.counts;
        out.push_str(",\"counts\":{\"real_roots\":");
        json_usize(&mut out, c.real_roots);
        out.push_str(",\"orientations_b\":");
        json_usize(&mut out, Some(c.orientations_b));
        out.push_str(",\"orientations_mirror\":");
        json_usize(&mut out, Some(c.orientations_mirror));
        out.push_str("},\"orientations\":[");
        for (n, o) in self.orientations.iter().enumerate() {
            if n > 0 {
                out.push(',');
            }
            o.write_json(&mut out);
        }
        out.push(']');
        if let Some(note) = &self.note {
            out.push_str(",\"note\":");
            json_str(&mut out, note);
        }
        let v = &self.conventions;
        out.push_str(",\"conventions\":{\"frame\":");
        for (key, value) in [
            ("", v.frame),
            ("frame_axes", v.frame_axes),
            ("quaternion_order", v.quaternion_order),
            ("quaternion", v.quaternion),
            ("dcm", v.dcm),
        ] {
            if !key.is_empty() {
                out.push_str(",\"");
                out.push_str(key);
                out.push_str("\":");
            }
            json_str(&mut out, value);
        }
        out.push_str(",\"euler\":");
        match v.euler {
            Some(e) => json_str(&mut out, e),
            None => out.push_str("null"),
        }
        out.push_str(",\"vectors\":");
        json_str(&mut out, v.vectors);
        out.push_str(",\"units\":");
        json_str(&mut out, v.units);
        out.push_str("}}");
        out
    }
}

impl OrientationReport {
    /// This orientation as compact JSON appended to `out` (see [`SolveReport::to_json_string`]).
    fn write_json(&self, out: &mut String) {
        out.push_str("{\"branch\":");
        json_str(out, self.branch);
        out.push_str(",\"realises\":");
        json_str(out, self.realises);
        out.push_str(",\"y\":");
        json_opt_str(out, self.y.as_deref());
        out.push_str(",\"x\":");
        json_opt_str(out, self.x.as_deref());
        out.push_str(",\"multiplicity\":");
        json_usize(out, Some(self.multiplicity));
        out.push_str(",\"alpha\":");
        json_strs(out, &self.alpha);
        out.push_str(",\"beta\":");
        json_strs(out, &self.beta);
        out.push_str(",\"gamma\":");
        json_strs(out, &self.gamma);
        out.push_str(",\"k\":");
        json_strs(out, &self.k);
        out.push_str(",\"quaternion\":");
        json_strs(out, &self.quaternion);
        out.push_str(",\"residual\":");
        json_str(out, &self.residual);
        if let Some(v) = &self.stability {
            out.push_str(",\"stability\":");
            json_serde(out, v);
        }
        if let Some(v) = &self.dcm {
            out.push_str(",\"dcm\":");
            json_serde(out, v);
        }
        if let Some(v) = &self.euler_deg {
            out.push_str(",\"euler_deg\":");
            json_serde(out, v);
        }
        if let Some(v) = &self.export {
            out.push_str(",\"export\":");
            json_serde(out, v);
        }
        out.push('}');
    }
}

/// `s` as a JSON string: copied between quotes when it needs no escape (serde_json escapes
/// exactly `"`, `\` and the control characters below `0x20`), else serde_json's escaping.
fn json_str(out: &mut String, s: &str) {
    // a fold without early exit, so that the compiler vectorises the scan
    let needs_escape = s.bytes().fold(false, |any, b| {
        any | (b < 0x20) | (b == b'"') | (b == b'\\')
    });
    if !needs_escape {
        out.push('"');
        out.push_str(s);
        out.push('"');
    } else {
        json_serde(out, s);
    }
}

/// `null` or [`json_str`].
fn json_opt_str(out: &mut String, s: Option<&str>) {
    match s {
        Some(s) => json_str(out, s),
        None => out.push_str("null"),
    }
}

/// A JSON array of strings.
fn json_strs(out: &mut String, v: &[String]) {
    out.push('[');
    for (n, s) in v.iter().enumerate() {
        if n > 0 {
            out.push(',');
        }
        json_str(out, s);
    }
    out.push(']');
}

/// `null` or the decimal integer.
fn json_usize(out: &mut String, n: Option<usize>) {
    match n {
        Some(n) => push_integer(out, false, n as u64),
        None => out.push_str("null"),
    }
}

/// A line's `id` as serde_json writes it: integers directly, any other value through
/// serde_json.
fn json_id(out: &mut String, id: &Value) {
    match id {
        Value::Number(n) if n.is_u64() => push_integer(out, false, n.as_u64().expect("a u64")),
        Value::Number(n) if n.is_i64() => {
            let v = n.as_i64().expect("an i64");
            push_integer(out, v < 0, v.unsigned_abs());
        }
        other => json_serde(out, other),
    }
}

/// Any serialisable value, by serde_json (the rare parts of a report).
fn json_serde<T: Serialize + ?Sized>(out: &mut String, v: &T) {
    out.push_str(&serde_json::to_string(v).expect("a report value serialises"));
}

/// The resultant part of a report. When the float filter proved the counts it also proved that
/// `R` has degree 8 with 8 distinct roots, so only the coefficients need the exact `R`.
fn resultant_report(
    p: &Problem,
    solution: &Solution,
    detail: ResultantDetail,
) -> Option<ResultantReport> {
    if detail == ResultantDetail::None {
        return None;
    }
    let unit = p.is_exactly_unit();
    if solution.proved_by == ProvedBy::Filter {
        let coeffs = (detail == ResultantDetail::Exact)
            .then(|| super::system::resultant_coefficient_strings(p));
        return Some(ResultantReport {
            degree: Some(8),
            coeffs,
            squarefree_degree: Some(8),
            factor_degrees: if unit { vec![4, 4] } else { vec![8] },
        });
    }
    if !p.resultant_branch_applies() {
        return None;
    }
    let r = p.resultant();
    let rz = r.to_primitive_zpoly();
    let factor_degrees: Vec<usize> = if unit {
        [Circle::new(p), Circle::new(&p.mirror())]
            .into_iter()
            .filter_map(|c| c.ok())
            .map(|c| c.quartic_in_y().degree().unwrap_or(0))
            .collect()
    } else {
        vec![rz.degree().unwrap_or(0)]
    };
    Some(ResultantReport {
        degree: r.degree(),
        coeffs: (detail == ResultantDetail::Exact)
            .then(|| r.coeffs().iter().map(|c| c.to_string()).collect()),
        squarefree_degree: rz.squarefree_part().degree(),
        factor_degrees,
    })
}

/// The notes of a report, `;`-separated.
fn notes(p: &Problem, solution: &Solution) -> Option<String> {
    let mut notes: Vec<String> = Vec::new();
    if p.symmetry() != super::input::Symmetry::Triaxial {
        notes.push("a symmetric body (equal moments): alpha.J.gamma = (J_s - J_o) alpha_s gamma_s, no resultant; orientations come from the circle method".into());
    } else if solution.proved_by == ProvedBy::Exact && !p.resultant_branch_applies() {
        notes.push("the resultant branch does not apply (a_alpha = 0, a_gamma = 0 or R = 0); orientations come from the circle method".into());
    }
    for (name, st) in [("a", p.a_status()), ("b", p.b_status())] {
        match st {
            UnitStatus::Approximate { .. } => notes.push(format!(
                "{name} is not exactly unit; equations (1) are solved for the values as given"
            )),
            UnitStatus::Normalized { deviation } => notes.push(format!(
                "{name} was replaced by an exact unit vector (deviation {deviation:.3e})"
            )),
            UnitStatus::Exact => {}
        }
    }
    if solution.continuum {
        notes.push("a continuum of equilibria exists on the circle of frames with C b = a".into());
    }
    // the list against the proved counts: a mismatch is stated, never left for the reader
    let listed_b = solution
        .printed
        .iter()
        .filter(|o| o.realises != Realises::Mirror)
        .count();
    let listed_m = solution
        .printed
        .iter()
        .filter(|o| o.realises != Realises::B)
        .count();
    let (nb, nm) = (
        solution.counts.orientations_b,
        solution.counts.orientations_mirror,
    );
    if (listed_b, listed_m) != (nb, nm) {
        notes.push(format!(
            "the list holds {listed_b} orientations for b and {listed_m} for the mirror, the \
             certified counts are {nb} and {nm}: the counts are the proof, and the list misses \
             or merges orientations it could not separate"
        ));
    }
    let digits = solution.digits.min(20);
    for r in &solution.spurious_roots {
        let y = || {
            certified_significant(&r.y.lo, &r.y.hi, digits)
                .unwrap_or_else(|| format_significant(&r.y.midpoint(), digits))
        };
        match r.kind {
            RootKind::Spurious(reason) => notes.push(format!(
                "R has a real root y = {} (multiplicity {}) that gives no generic-branch orientation: {reason}",
                y(),
                r.multiplicity
            )),
            RootKind::Undecided(reason) => notes.push(format!(
                "R has a real root y = {} (multiplicity {}) whose orientations are missing from the list: {reason}",
                y(),
                r.multiplicity
            )),
            RootKind::Orientations(_) => {}
        }
    }
    (!notes.is_empty()).then(|| notes.join("; "))
}

/// Adds the stability analysis of every orientation to `report` (`solve --stability`): each
/// orientation of the exact path (the same list, in the same order, as the report's) is
/// classified at `k_beta`, with its `k.beta` ranges ([`stability_jsons`](super::stability::stability_jsons),
/// the objects of [`stability_json`](super::stability::stability_json)).
/// Milliseconds to seconds per case: the ranges are computed in the number field of the
/// equilibrium.
pub fn add_stability(
    report: &mut SolveReport,
    problem: &Problem,
    k_beta: &Rational,
    digits: usize,
) {
    let mut options = super::SolveOptions::for_digits(digits);
    options.k_beta = k_beta.clone();
    let (exact, _) = problem.orientations(&options);
    if exact.len() != report.orientations.len() {
        for o in &mut report.orientations {
            o.stability = Some(
                serde_json::json!({"error": "the orientations could not be matched with the exact path's"}),
            );
        }
        return;
    }
    // all orientations at once (those in one number field share the norms)
    let objects = super::stability::stability_jsons(problem, &exact, k_beta, digits);
    for (o, v) in report.orientations.iter_mut().zip(objects) {
        o.stability = Some(v.unwrap_or_else(|err| serde_json::json!({"error": err.to_string()})));
    }
}

/// The solve report of `solution` (of `problem`, for `k_beta`).
pub fn solve_report(
    problem: &Problem,
    solution: &Solution,
    k_beta: &Rational,
    options: &ReportOptions,
) -> SolveReport {
    SolveReport {
        id: options.id.clone(),
        ok: true,
        input: InputEcho::of(problem, k_beta),
        resultant: resultant_report(problem, solution, options.resultant),
        counts: CountsReport::from(&solution.counts),
        orientations: solution
            .printed
            .iter()
            .map(OrientationReport::from)
            .collect(),
        note: notes(problem, solution),
        conventions: Conventions::default(),
    }
}

/// [`solve_report`], moving the printed strings out of `solution` instead of copying them (the
/// batch modes' path): the same report, and `solution.printed` is left empty. The enclosures
/// (`solution.orientations`), which the frame conventions and the export read, stay.
pub fn solve_report_moving(
    problem: &Problem,
    solution: &mut Solution,
    k_beta: &Rational,
    options: &ReportOptions,
) -> SolveReport {
    // the notes compare the printed list with the counts: before the strings move
    let note = notes(problem, solution);
    let printed = std::mem::take(&mut solution.printed);
    SolveReport {
        id: options.id.clone(),
        ok: true,
        input: InputEcho::of(problem, k_beta),
        resultant: resultant_report(problem, solution, options.resultant),
        counts: CountsReport::from(&solution.counts),
        orientations: printed.into_iter().map(OrientationReport::from).collect(),
        note,
        conventions: Conventions::default(),
    }
}

/// `resultant-cli solve --format json` for one case, as a JSON value: [`Problem::solve`] with
/// `digits` and `k_beta`, and [`solve_report`] with the exact resultant.
///
/// ```
/// use resultant_toolkit::gyrostat::{solve_json, InputOptions, Problem};
/// use resultant_toolkit::exact::Rational;
/// let p = Problem::from_numbers(["1", "2", "3"].map(Into::into), ["2/7", "3/7", "6/7"].map(Into::into),
///     ["1/9", "4/9", "8/9"].map(Into::into), InputOptions::default()).unwrap();
/// let v = solve_json(&p, 12, &Rational::from(0u32));
/// assert_eq!(v["counts"]["orientations_b"], 2);
/// assert_eq!(v["orientations"][0]["y"], "0.505859893739");
/// ```
pub fn solve_json(problem: &Problem, digits: usize, k_beta: &Rational) -> Value {
    let request = SolveRequest {
        k_beta: k_beta.clone(),
        ..SolveRequest::digits(digits)
    };
    let solution = problem.solve(&request);
    let report = solve_report(problem, &solution, k_beta, &ReportOptions::default());
    serde_json::to_value(report).expect("a solve report serialises")
}

/// One `--interval` count of `count --format json`: the distinct real roots of `R` in it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct IntervalCount {
    /// The interval as the user wrote it (`"[-inf, 0]"`).
    pub interval: String,
    /// The certified number of distinct real roots of `R` in it; `None` if `R` vanishes
    /// identically or the resultant branch does not apply.
    pub real_roots: Option<usize>,
}

/// The inputs echoed by `count --format json` (`J`, `a`, `b` as solved, exact strings).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CountInput {
    /// The principal moments.
    #[serde(rename = "J")]
    pub j: [String; 3],
    /// `a` as solved (after `--normalize`, the replacement).
    pub a: [String; 3],
    /// `b` as solved.
    pub b: [String; 3],
}

/// `count --format json` for one case (the JSON contract of `docs/cli.md`, "count"): the
/// certified counts, the roots inside condition (4) and in each `--interval`, the path that
/// proved them and the inputs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CountCaseReport {
    /// Distinct real roots of `R` (`None`: `R` vanishes identically or does not apply).
    pub real_roots: Option<usize>,
    /// Orientations realising `b`.
    pub orientations_b: usize,
    /// Orientations realising the mirror `b'`.
    pub orientations_mirror: usize,
    /// `true` if a continuum of equilibria exists.
    pub continuum: bool,
    /// Distinct real roots inside the corrected region of condition (4).
    pub real_roots_in_condition4: Option<usize>,
    /// The `--interval` counts, in the order given.
    pub intervals: Vec<IntervalCount>,
    /// `"filter"` or `"exact"`.
    pub path: &'static str,
    /// Why the float filter declined (`None`: it did not, or it was switched off).
    pub filter_declined: Option<String>,
    /// The inputs as solved.
    pub input: CountInput,
    /// Notes (`--normalize`'s vector, the principal axes of an `--inertia` tensor), joined by
    /// `"; "`; left out when there are none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

/// The counts of `count --batch` (and `count --format json`'s core).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CountReport {
    /// The batch line's id (batch mode only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub id: Option<Value>,
    /// Always `true`.
    pub ok: bool,
    /// The certified counts.
    pub counts: CountsReport,
    /// `true` if a continuum of equilibria exists (then the counts are of the isolated ones).
    pub continuum: bool,
    /// `"filter"` or `"exact"`.
    pub proved_by: &'static str,
}

impl CountReport {
    /// The report as one line of JSON: the same bytes as `serde_json::to_string(self)`
    /// (`{"id":...,"ok":true,"counts":{...},"continuum":...,"proved_by":"..."}`, the id
    /// left out when `None`), written directly (the id through `serde_json` unless it is an
    /// integer). Test: `tests::count_line_is_serde_json`.
    pub fn to_json_line(&self) -> String {
        let mut s = String::with_capacity(128);
        self.write_json_line(&mut s);
        s
    }

    /// Appends [`CountReport::to_json_line`]'s bytes to `s` (no newline): a batch writes its
    /// lines into one buffer without a `String` per line.
    pub fn write_json_line(&self, s: &mut String) {
        s.push('{');
        if let Some(id) = &self.id {
            s.push_str("\"id\":");
            json_id(s, id);
            s.push(',');
        }
        s.push_str(if self.ok {
            "\"ok\":true"
        } else {
            "\"ok\":false"
        });
        s.push_str(",\"counts\":{\"real_roots\":");
        json_usize(s, self.counts.real_roots);
        s.push_str(",\"orientations_b\":");
        json_usize(s, Some(self.counts.orientations_b));
        s.push_str(",\"orientations_mirror\":");
        json_usize(s, Some(self.counts.orientations_mirror));
        s.push_str(if self.continuum {
            "},\"continuum\":true,\"proved_by\":"
        } else {
            "},\"continuum\":false,\"proved_by\":"
        });
        json_str(s, self.proved_by);
        s.push('}');
    }
}

/// [`Problem::counts`] as a count report, with what proved it.
pub fn count_report(problem: &Problem, id: Option<Value>) -> CountReport {
    let (counts, declined) = problem.counts_traced();
    CountReport {
        id,
        ok: true,
        counts: CountsReport::from(&counts),
        continuum: counts.continuum,
        proved_by: if declined.is_some() {
            ProvedBy::Exact.as_str()
        } else {
            ProvedBy::Filter.as_str()
        },
    }
}

/// One orientation's initial conditions (`"export"`), every number a certified decimal.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct ExportReport {
    /// The frame of `quaternion` (the report's `--frame`).
    pub frame: &'static str,
    /// The attitude relative to `frame`, in the report's quaternion order.
    pub quaternion: [String; 4],
    /// The body's inertial angular velocity `omega beta`, body frame, rad/s.
    pub omega_body_rad_s: [String; 3],
    /// The rotor's angular momentum `omega k`, body frame, N m s (for `J` in kg m^2).
    #[serde(rename = "rotor_momentum_Nms")]
    pub rotor_momentum_nms: [String; 3],
    /// The orbit rate `omega`, rad/s.
    pub orbit_rate_rad_s: String,
    /// The attitude relative to the inertial frame of `--r`, `--v` (same order and meaning as
    /// `quaternion`), at the instant of that state.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub quaternion_inertial: Option<[String; 4]>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gyrostat::SolvePath;
    use serde_json::json;

    /// The worked example of the reference notes: `J = (1, 2, 3)`, `a = (2, 3, 6)/7`,
    /// `b = (1, 4, 8)/9`.
    fn worked_example() -> Problem {
        Problem::from_numbers(
            ["1", "2", "3"].map(Into::into),
            ["2/7", "3/7", "6/7"].map(Into::into),
            ["1/9", "4/9", "8/9"].map(Into::into),
            crate::gyrostat::InputOptions::default(),
        )
        .unwrap()
    }

    /// A list that does not match the proved counts is stated in the notes (here one
    /// orientation is removed by hand: the pipeline itself never produced such a list on the
    /// 6,000 `benches/peers` instances).
    #[test]
    fn a_list_shorter_than_the_counts_is_noted() {
        let p = worked_example();
        let zero = Rational::from(0u32);
        let mut solution = p.solve(&SolveRequest::digits(6));
        let full = solve_report(&p, &solution, &zero, &ReportOptions::default());
        assert!(full
            .note
            .as_deref()
            .is_none_or(|n| !n.contains("certified counts")));
        solution.printed.pop();
        solution.orientations.pop();
        let short = solve_report(&p, &solution, &zero, &ReportOptions::default());
        let note = short.note.unwrap();
        assert!(note.contains("the certified counts are 2 and 2"), "{note}");
    }

    /// The hand-written JSON of a solve report is serde_json's, byte for byte: on reports of
    /// both paths with every resultant detail, with ids of every JSON type, with the optional
    /// orientation fields, and with strings that need escapes (quotes, backslashes, control
    /// characters, non-ASCII).
    #[test]
    fn hand_written_json_is_serde_json() {
        let p = worked_example();
        let q = Problem::from_numbers(
            ["1.5", "2", "3.25"].map(Into::into),
            ["0.6", "0", "0.8"].map(Into::into),
            ["0.36", "0.48", "0.8"].map(Into::into),
            crate::gyrostat::InputOptions::default(),
        )
        .unwrap();
        let zero = Rational::from(0u32);
        let mut reports = Vec::new();
        for problem in [&p, &q] {
            for path in [SolvePath::Auto, SolvePath::Exact] {
                let request = SolveRequest {
                    path,
                    ..SolveRequest::digits(12)
                };
                let solution = problem.solve(&request);
                for (detail, id) in [
                    (ResultantDetail::Exact, None),
                    (ResultantDetail::Summary, Some(json!(7))),
                    (ResultantDetail::None, Some(json!("a \"quoted\" id\n"))),
                    (
                        ResultantDetail::Exact,
                        Some(json!({"k": [1.5, null, true]})),
                    ),
                ] {
                    let options = ReportOptions {
                        resultant: detail,
                        id,
                    };
                    reports.push(solve_report(problem, &solution, &zero, &options));
                }
            }
        }
        let mut odd = reports[0].clone();
        odd.note = Some("tab\there, back\\slash, \u{1} and \u{7f}, é, \"q\"".into());
        odd.orientations[0].residual = "1e-3\r".into();
        odd.orientations[0].y = None;
        odd.orientations[0].stability = Some(json!({"verdict": "stable", "n": 2}));
        odd.orientations[0].dcm = Some([0, 1, 2].map(|i| [0, 1, 2].map(|j| format!("{i}{j}"))));
        odd.orientations[0].euler_deg = Some([Some("1.5".into()), None, Some("-2".into())]);
        odd.conventions.euler = Some("zyx");
        reports.push(odd);
        let mut failed = reports[1].clone();
        failed.ok = false;
        failed.orientations.clear();
        reports.push(failed);
        for r in &reports {
            assert_eq!(r.to_json_string(), serde_json::to_string(r).unwrap());
        }
    }

    /// The fast decimal strings of the input echo are malachite's.
    #[test]
    fn rational_strings_are_malachites() {
        let mut cases: Vec<Rational> = [
            "0",
            "1",
            "-1",
            "3/8",
            "-3/8",
            "5831166535088947/4503599627370496",
        ]
        .iter()
        .map(|s| crate::exact::parse_number(s).unwrap())
        .collect();
        let big = Rational::from(u64::MAX);
        cases.extend([
            big.clone(),
            -big.clone(),
            &big + Rational::from(1u32),
            Rational::from(1u32) / &big,
            Rational::from(-1i32) / (&big + Rational::from(1u32)),
        ]);
        for x in [0.1f64, -2.5e-300, 1e300, 7.0, -0.0] {
            cases.push(crate::exact::f64_exact(x).unwrap());
        }
        for q in &cases {
            assert_eq!(rational_string(q), q.to_string());
        }
    }

    /// `count --format json`'s contract (`docs/cli.md`): the keys in this order, `note` only
    /// when there is one, undecided counts as `null`.
    #[test]
    fn count_case_report_is_the_count_json_contract() {
        let three = |v: [&str; 3]| v.map(str::to_string);
        let mut r = CountCaseReport {
            real_roots: Some(4),
            orientations_b: 2,
            orientations_mirror: 2,
            continuum: false,
            real_roots_in_condition4: None,
            intervals: vec![IntervalCount {
                interval: "[-inf, 0]".into(),
                real_roots: Some(0),
            }],
            path: "filter",
            filter_declined: None,
            input: CountInput {
                j: three(["1", "2", "3"]),
                a: three(["2/7", "3/7", "6/7"]),
                b: three(["1/9", "4/9", "8/9"]),
            },
            note: None,
        };
        assert_eq!(
            serde_json::to_string(&r).unwrap(),
            r#"{"real_roots":4,"orientations_b":2,"orientations_mirror":2,"continuum":false,"real_roots_in_condition4":null,"intervals":[{"interval":"[-inf, 0]","real_roots":0}],"path":"filter","filter_declined":null,"input":{"J":["1","2","3"],"a":["2/7","3/7","6/7"],"b":["1/9","4/9","8/9"]}}"#
        );
        r.note = Some("a used = (..)".into());
        assert!(serde_json::to_string(&r)
            .unwrap()
            .ends_with(r#""b":["1/9","4/9","8/9"]},"note":"a used = (..)"}"#));
    }

    /// `CountReport::to_json_line` prints the bytes `serde_json` prints, over ids of every
    /// JSON kind (integers at the `i64`/`u64` edges, floats, strings that need escapes,
    /// objects), with and without `real_roots` and the continuum, by both provers.
    #[test]
    fn count_line_is_serde_json() {
        let ids = [
            None,
            Some(json!(0)),
            Some(json!(17)),
            Some(json!(-5)),
            Some(json!(u64::MAX)),
            Some(json!(i64::MIN)),
            Some(json!(2.5)),
            Some(json!(-0.0)),
            Some(json!(1e300)),
            Some(json!("x")),
            Some(json!("a \"quoted\" \\ line\n\u{1}é")),
            Some(json!(null)),
            Some(json!(true)),
            Some(json!({"k": [1, "2"]})),
        ];
        let mut n = 0;
        for id in ids {
            for real_roots in [None, Some(0), Some(8)] {
                for (b, m) in [(0, 0), (2, 4), (12, 3)] {
                    for continuum in [false, true] {
                        for proved_by in ["filter", "exact"] {
                            let r = CountReport {
                                id: id.clone(),
                                ok: true,
                                counts: CountsReport {
                                    real_roots,
                                    orientations_b: b,
                                    orientations_mirror: m,
                                },
                                continuum,
                                proved_by,
                            };
                            assert_eq!(r.to_json_line(), serde_json::to_string(&r).unwrap());
                            n += 1;
                        }
                    }
                }
            }
        }
        assert_eq!(n, 14 * 3 * 3 * 2 * 2);
    }
}

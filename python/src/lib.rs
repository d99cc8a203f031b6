//! `resultant_toolkit._native`: the PyO3 face of the resultant-toolkit library.
//!
//! The Python package `resultant_toolkit` (python/resultant_toolkit/) wraps these functions:
//! it turns Python numbers (`int`, `fractions.Fraction`, `str`, `float`) into the two kinds the
//! library knows (exact text, or a binary double taken at its exact value), builds the result
//! objects (dicts, NumPy arrays, pandas DataFrames) and documents the API. Every function here
//! validates its input with the library's own checks and raises
//! `resultant_toolkit.InputError` (field, kind, message) on bad input; nothing here panics on
//! input (a panic inside the library becomes a Python exception, or, in the batch functions, a
//! row marked as failed).
//!
//! The batch functions (`counts_many`, `sweep_run_shard`) copy their input out of Python
//! objects, release the GIL (`Python::detach`) and spread the work over rayon threads.

/// The allocator of the extension's Rust allocations (Python's own objects keep Python's
/// allocator): the exact arithmetic allocates a limb vector for nearly every big integer, and
/// the batch functions do so from several rayon threads at once. As in `resultant-cli`
/// (docs/performance.md, "The allocator of the command line").
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

use numpy::{PyArray2, PyArrayMethods, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyInt, PyString, PyTuple};
use rayon::prelude::*;
use resultant_toolkit::exact::{parse_number, rational_to_f64_nearest, Rational};
use resultant_toolkit::gyrostat::check_number_sizes;
use resultant_toolkit::gyrostat::{
    solve_report, Counts, Grid, GridKind, InputError, InputOptions, Number, Problem, ReportOptions,
    ResultantDetail, Shard, SolvePath, SolveRequest, SweepConfig, SweepError, SweepRecord,
    SweepTarget, CSV_HEADER,
};
use resultant_toolkit::poly::{
    is_valid_variable_name, parse_mpoly, MPoly, PolyParseError, QPoly, UPoly, MAX_EXPONENT,
};
use resultant_toolkit::roots::{
    count_real_roots as sturm_count, Bound as End, Interval, MAX_REPORT_DEGREE, MAX_REPORT_DIGITS,
};

// ---------------------------------------------------------------------------------------------
// errors

/// Raises `resultant_toolkit.InputError(message, field, kind)`; `str(e)` is `"field: message"`,
/// the text the CLI prints after `error: `.
fn input_error(py: Python<'_>, field: &str, kind: &str, message: impl Into<String>) -> PyErr {
    let message = message.into();
    let class = py
        .import("resultant_toolkit._errors")
        .and_then(|m| m.getattr("InputError"));
    match class.and_then(|c| c.call1((message.clone(), field, kind))) {
        Ok(obj) => PyErr::from_value(obj),
        // the package is not importable (the module used on its own): a plain ValueError
        Err(_) => PyValueError::new_err(format!("{field}: {message}")),
    }
}

fn gyro_error(py: Python<'_>, e: &InputError) -> PyErr {
    input_error(py, e.field.as_str(), e.kind.as_str(), e.message.clone())
}

// ---------------------------------------------------------------------------------------------
// numbers

/// One component as the Python wrapper hands it over: `str` (exact notation, parsed by the
/// library) or `float` (its exact binary value). A Python `int` is taken as its decimal text.
fn number(py: Python<'_>, field: &str, index: usize, obj: &Bound<'_, PyAny>) -> PyResult<Number> {
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(Number::Text(s.extract::<String>()?));
    }
    if obj.is_instance_of::<PyFloat>() {
        return Ok(Number::Float(obj.extract::<f64>()?));
    }
    if obj.is_instance_of::<PyInt>() && !obj.is_instance_of::<pyo3::types::PyBool>() {
        return Ok(Number::Text(obj.str()?.extract::<String>()?));
    }
    Err(input_error(
        py,
        field,
        "parse",
        format!(
            "component {}: expected an int, fractions.Fraction, str or float, got {}",
            index + 1,
            obj.get_type().name()?
        ),
    ))
}

fn vector3(py: Python<'_>, field: &str, obj: &Bound<'_, PyAny>) -> PyResult<[Number; 3]> {
    let items: Vec<Bound<'_, PyAny>> = match obj.cast::<PyTuple>() {
        Ok(t) => t.iter().collect(),
        Err(_) => obj
            .try_iter()
            .map_err(|_| {
                input_error(
                    py,
                    field,
                    "parse",
                    format!("{field} must be a sequence of three numbers"),
                )
            })?
            .collect::<PyResult<Vec<_>>>()?,
    };
    if items.len() != 3 {
        return Err(input_error(
            py,
            field,
            "parse",
            format!("{field} needs three components, got {}", items.len()),
        ));
    }
    let mut out = Vec::with_capacity(3);
    for (i, c) in items.iter().enumerate() {
        out.push(number(py, field, i, c)?);
    }
    let v: [Number; 3] = out.try_into().expect("three components");
    // the CLI's size limit: a 10,000-digit input would run for hours
    check_number_sizes(&v).map_err(|e| input_error(py, field, "parse", e.to_string()))?;
    Ok(v)
}

fn problem(
    py: Python<'_>,
    j: &Bound<'_, PyAny>,
    a: &Bound<'_, PyAny>,
    b: &Bound<'_, PyAny>,
    normalize: bool,
) -> PyResult<Problem> {
    let (j, a, b) = (
        vector3(py, "J", j)?,
        vector3(py, "a", a)?,
        vector3(py, "b", b)?,
    );
    Problem::from_numbers(j, a, b, InputOptions { normalize }).map_err(|e| gyro_error(py, &e))
}

fn exact(py: Python<'_>, field: &str, s: &str) -> PyResult<Rational> {
    parse_number(s.trim()).map_err(|e| input_error(py, field, "parse", e.to_string()))
}

// ---------------------------------------------------------------------------------------------
// polynomials

/// The parse error with the input and a caret under the column (as `resultant-cli` prints it).
fn poly_error(py: Python<'_>, field: &str, input: &str, e: PolyParseError) -> PyErr {
    let message = match e.column() {
        Some(c) if input.chars().count() <= 200 => {
            format!("{e}\n  {input}\n  {}^", " ".repeat(c.saturating_sub(1)))
        }
        _ => e.to_string(),
    };
    input_error(py, field, "parse", message)
}

fn parse_poly(py: Python<'_>, field: &str, input: &str) -> PyResult<MPoly> {
    parse_mpoly(input).map_err(|e| poly_error(py, field, input, e))
}

/// The variable: given, or the only one occurring in `p`, or `x` (the CLI's rule).
fn pick_var(py: Python<'_>, var: Option<&str>, p: &MPoly) -> PyResult<String> {
    if let Some(v) = var {
        if !is_valid_variable_name(v) {
            return Err(input_error(
                py,
                "var",
                "parse",
                format!("{v:?}: expected an identifier [A-Za-z_][A-Za-z0-9_]*"),
            ));
        }
        return Ok(v.to_string());
    }
    let vs = p.occurring_vars();
    match vs.len() {
        0 => Ok("x".to_string()),
        1 => Ok(vs[0].to_string()),
        _ => Err(input_error(
            py,
            "var",
            "invalid",
            format!(
                "the input has several variables ({}); name the variable with var=",
                vs.join(", ")
            ),
        )),
    }
}

fn univariate(py: Python<'_>, poly: &str, var: Option<&str>) -> PyResult<QPoly> {
    let m = parse_poly(py, "poly", poly)?;
    let var = pick_var(py, var, &m)?;
    m.to_qpoly(&var)
        .map_err(|e| input_error(py, "poly", "invalid", e.to_string()))
}

fn bound(py: Python<'_>, end: Option<&str>) -> PyResult<End> {
    match end {
        None => Ok(End::Unbounded),
        Some(s) => Ok(End::Closed(exact(py, "interval", s)?)),
    }
}

/// `[lo, hi]`, an absent end unbounded.
fn interval(py: Python<'_>, ends: Option<(Option<String>, Option<String>)>) -> PyResult<Interval> {
    let Some((lo, hi)) = ends else {
        return Ok(Interval::real_line());
    };
    Interval::new(bound(py, lo.as_deref())?, bound(py, hi.as_deref())?)
        .map_err(|e| input_error(py, "interval", "invalid", e.to_string()))
}

/// `(lo, hi, multiplicity, value, approx)` of one root.
type RootTuple = (String, String, usize, String, f64);

/// Certified real roots: `(lo, hi, multiplicity, value, approx)` per distinct root in the
/// interval, increasing. `approx` is the double nearest to the root's value certified to 17
/// significant digits (within one ulp of the root; the root itself when `lo == hi`).
#[pyfunction]
#[pyo3(signature = (poly, interval_ends, digits, var=None))]
fn real_roots(
    py: Python<'_>,
    poly: &str,
    interval_ends: Option<(Option<String>, Option<String>)>,
    digits: usize,
    var: Option<&str>,
) -> PyResult<Vec<RootTuple>> {
    if digits == 0 || digits > MAX_REPORT_DIGITS {
        return Err(input_error(
            py,
            "digits",
            "invalid",
            format!("digits must be between 1 and {MAX_REPORT_DIGITS}, got {digits}"),
        ));
    }
    let p = univariate(py, poly, var)?;
    let iv = interval(py, interval_ends)?;
    // the entry point of the CLI's `roots` (Method::Auto: the float filter first)
    let report = |d: usize| {
        let opts = resultant_toolkit::roots::RootOptions {
            digits: d,
            ..Default::default()
        };
        py.detach(|| resultant_toolkit::roots::real_roots(&p, &iv, &opts))
            .map_err(|e| input_error(py, "poly", "invalid", e.to_string()))
    };
    let r = report(digits)?;
    let fine = if digits >= 17 {
        None
    } else {
        Some(report(17)?)
    };
    Ok(r.roots
        .iter()
        .enumerate()
        .map(|(i, x)| {
            let approx = if x.lo == x.hi {
                rational_to_f64_nearest(&x.lo)
            } else {
                let v = fine
                    .as_ref()
                    .and_then(|f| f.roots.get(i))
                    .map_or(&x.decimal, |r| &r.decimal);
                v.parse::<f64>().unwrap_or(f64::NAN)
            };
            (
                x.lo.to_string(),
                x.hi.to_string(),
                x.multiplicity,
                x.decimal.clone(),
                approx,
            )
        })
        .collect())
}

/// The exact number of distinct real roots in the interval (Sturm).
#[pyfunction]
#[pyo3(signature = (poly, interval_ends, var=None))]
fn count_real_roots(
    py: Python<'_>,
    poly: &str,
    interval_ends: Option<(Option<String>, Option<String>)>,
    var: Option<&str>,
) -> PyResult<usize> {
    let p = univariate(py, poly, var)?;
    let iv = interval(py, interval_ends)?;
    if let Some(d) = p.degree() {
        if d > MAX_REPORT_DEGREE {
            return Err(input_error(
                py,
                "poly",
                "invalid",
                format!("the degree {d} is above the limit {MAX_REPORT_DEGREE}"),
            ));
        }
    }
    if p.is_zero() {
        return Err(input_error(
            py,
            "poly",
            "invalid",
            "the zero polynomial has infinitely many roots",
        ));
    }
    let z = p.to_primitive_zpoly();
    py.detach(|| sturm_count(&z, &iv))
        .map_err(|e| input_error(py, "poly", "invalid", e.to_string()))
}

/// `Res_var(f, g)` as text (the other variables stay symbolic), by the subresultant PRS.
#[pyfunction]
fn resultant(py: Python<'_>, f: &str, g: &str, var: &str) -> PyResult<String> {
    let fm = parse_poly(py, "f", f)?;
    let gm = parse_poly(py, "g", g)?;
    if !is_valid_variable_name(var) {
        return Err(input_error(
            py,
            "var",
            "parse",
            format!("{var:?}: expected an identifier [A-Za-z_][A-Za-z0-9_]*"),
        ));
    }
    let fu: UPoly<MPoly> = fm.to_univariate(var);
    let gu: UPoly<MPoly> = gm.to_univariate(var);
    let (m, n) = (fu.degree().unwrap_or(0), gu.degree().unwrap_or(0));
    for (name, d) in [("f", m), ("g", n)] {
        if d > MAX_REPORT_DEGREE {
            return Err(input_error(
                py,
                name,
                "invalid",
                format!("the degree {d} in {var} is above the limit {MAX_REPORT_DEGREE}"),
            ));
        }
    }
    // the CLI's bound: every coefficient of Res has total degree <= n tdeg(f) + m tdeg(g)
    let bound = 2
        * (n as u64 * fm.total_degree().unwrap_or(0) as u64
            + m as u64 * gm.total_degree().unwrap_or(0) as u64);
    if bound > MAX_EXPONENT as u64 {
        return Err(input_error(
            py,
            "f",
            "invalid",
            format!(
                "the resultant may reach total degree {bound} in the other variables, the limit is {MAX_EXPONENT}"
            ),
        ));
    }
    py.detach(|| resultant_toolkit::resultant::try_resultant(&fu, &gu))
        .map(|r| r.to_text())
        .map_err(|e| input_error(py, "f", "invalid", e.to_string()))
}

// ---------------------------------------------------------------------------------------------
// gyrostat

type CountsTuple = (Option<usize>, usize, usize, bool);

fn counts_tuple(c: &Counts) -> CountsTuple {
    (
        c.real_roots,
        c.orientations_b,
        c.orientations_mirror,
        c.continuum,
    )
}

/// Certified counts of one case: `(real_roots, orientations_b, orientations_mirror,
/// continuum)` (`real_roots` is `None` where the resultant branch does not apply).
#[pyfunction]
#[pyo3(signature = (j, a, b, normalize=false))]
fn counts(
    py: Python<'_>,
    j: &Bound<'_, PyAny>,
    a: &Bound<'_, PyAny>,
    b: &Bound<'_, PyAny>,
    normalize: bool,
) -> PyResult<CountsTuple> {
    let p = problem(py, j, a, b, normalize)?;
    Ok(counts_tuple(&py.detach(|| p.counts())))
}

/// `resultant-cli solve --format json` for one case, as JSON text (the library's
/// [`solve_report`], the CLI's own serialisation): `resultant` is `"exact"`, `"summary"` or
/// `"none"` (`--resultant`), `path` is `"auto"` or `"exact"` (`--path`).
#[pyfunction]
#[pyo3(signature = (j, a, b, digits, k_beta, normalize=false, resultant="exact", path="auto", stability=false))]
#[allow(clippy::too_many_arguments)]
fn solve_json(
    py: Python<'_>,
    j: &Bound<'_, PyAny>,
    a: &Bound<'_, PyAny>,
    b: &Bound<'_, PyAny>,
    digits: usize,
    k_beta: &str,
    normalize: bool,
    resultant: &str,
    path: &str,
    stability: bool,
) -> PyResult<String> {
    if digits == 0 || digits > 1000 {
        return Err(input_error(
            py,
            "digits",
            "invalid",
            format!("digits must be between 1 and 1000, got {digits}"),
        ));
    }
    let detail = match resultant {
        "exact" => ResultantDetail::Exact,
        "summary" => ResultantDetail::Summary,
        "none" => ResultantDetail::None,
        r => {
            return Err(input_error(
                py,
                "resultant",
                "invalid",
                format!("{r:?}: expected \"exact\", \"summary\" or \"none\""),
            ))
        }
    };
    let path = match path {
        "auto" => SolvePath::Auto,
        "exact" => SolvePath::Exact,
        p => {
            return Err(input_error(
                py,
                "path",
                "invalid",
                format!("{p:?}: expected \"auto\" or \"exact\""),
            ))
        }
    };
    let p = problem(py, j, a, b, normalize)?;
    let k_beta = exact(py, "k_beta", k_beta)?;
    let text = py.detach(|| {
        let request = SolveRequest {
            k_beta: k_beta.clone(),
            digits,
            path,
        };
        let solution = p.solve(&request);
        let options = ReportOptions {
            resultant: detail,
            id: None,
        };
        let mut report = solve_report(&p, &solution, &k_beta, &options);
        if stability {
            resultant_toolkit::gyrostat::add_stability(&mut report, &p, &k_beta, digits);
        }
        serde_json::to_string(&report)
    });
    text.map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
}

/// `resultant-cli equilibria --format json` for one case, as JSON text (the library's
/// `gyrostat::direct::report::equilibria_json`): every relative equilibrium for given `J` and
/// `k`, certified, with stability verdicts; an undecided case is `{"ok": false, ...}`.
#[pyfunction]
#[pyo3(signature = (j, k, digits))]
fn equilibria_json(
    py: Python<'_>,
    j: &Bound<'_, PyAny>,
    k: &Bound<'_, PyAny>,
    digits: usize,
) -> PyResult<String> {
    if digits == 0 || digits > 1000 {
        return Err(input_error(
            py,
            "digits",
            "invalid",
            format!("digits must be between 1 and 1000, got {digits}"),
        ));
    }
    let (j, k) = (vector3(py, "J", j)?, vector3(py, "k", k)?);
    let v =
        py.detach(|| resultant_toolkit::gyrostat::direct::report::equilibria_json(j, k, digits));
    if v["ok"] == false && v["error"]["kind"] == "input" {
        let field = v["error"]["field"].as_str().unwrap_or("").to_string();
        let message = v["error"]["message"].as_str().unwrap_or("").to_string();
        return Err(input_error(py, &field, "invalid", message));
    }
    Ok(v.to_string())
}

/// The doubles whose exact values pass the CLI's size limit without computing them (see
/// `batch_line::MAX_BATCH_NUMBER_DIGITS`: every double in `[1e-84, 1e99]` and `0`).
fn plainly_small(v: &[f64; 3]) -> bool {
    v.iter()
        .all(|x| *x == 0.0 || (1e-84..=1e99).contains(&x.abs()))
}

/// One row of `counts_many`: the counts, or the reason the row is invalid.
fn count_row(j: &[f64; 3], a: &[f64; 3], b: &[f64; 3]) -> Result<Counts, String> {
    let nums = |v: &[f64; 3]| v.map(Number::Float);
    for (field, v) in [("J", j), ("a", a), ("b", b)] {
        if !plainly_small(v) {
            check_number_sizes(&nums(v)).map_err(|m| format!("{field}: {m}"))?;
        }
    }
    let p = Problem::from_numbers(nums(j), nums(a), nums(b), InputOptions::default())
        .map_err(|e| e.to_string())?;
    std::panic::catch_unwind(|| p.counts()).map_err(|panic| {
        let msg = panic
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| panic.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".into());
        format!("internal failure: {msg}")
    })
}

fn rows3(py: Python<'_>, field: &str, x: &PyReadonlyArray2<'_, f64>) -> PyResult<Vec<[f64; 3]>> {
    let v = x.as_array();
    if v.ncols() != 3 {
        return Err(input_error(
            py,
            field,
            "parse",
            format!("{field} must have shape (n, 3), got {:?}", v.shape()),
        ));
    }
    Ok(v.rows().into_iter().map(|r| [r[0], r[1], r[2]]).collect())
}

fn pool(py: Python<'_>, threads: Option<usize>) -> PyResult<Option<rayon::ThreadPool>> {
    match threads {
        None => Ok(None),
        Some(0) => Err(input_error(
            py,
            "threads",
            "invalid",
            "threads must be at least 1 (None: all cores)",
        )),
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map(Some)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(format!("thread pool: {e}"))),
    }
}

fn run_in<T: Send>(pool: &Option<rayon::ThreadPool>, f: impl FnOnce() -> T + Send) -> T {
    match pool {
        Some(p) => p.install(f),
        None => f(),
    }
}

/// Counts of many float cases: an `(n, 3)` int64 array `(real_roots, orientations_b,
/// orientations_mirror)` and, per row, `None` or the reason the row is invalid (then the row is
/// `-1, -1, -1`). A valid row whose resultant branch does not apply has `real_roots = -1`.
#[pyfunction]
#[pyo3(signature = (j, a, b, threads=None))]
#[allow(clippy::type_complexity)]
fn counts_many<'py>(
    py: Python<'py>,
    j: PyReadonlyArray2<'py, f64>,
    a: PyReadonlyArray2<'py, f64>,
    b: PyReadonlyArray2<'py, f64>,
    threads: Option<usize>,
) -> PyResult<(Bound<'py, PyArray2<i64>>, Vec<Option<String>>)> {
    let (jr, ar, br) = (
        rows3(py, "J", &j)?,
        rows3(py, "a", &a)?,
        rows3(py, "b", &b)?,
    );
    let n = jr.len();
    if ar.len() != n || br.len() != n {
        return Err(input_error(
            py,
            "a",
            "parse",
            format!(
                "J, a and b must have the same number of rows, got {n}, {} and {}",
                ar.len(),
                br.len()
            ),
        ));
    }
    let pool = pool(py, threads)?;
    let results: Vec<Result<Counts, String>> = py.detach(|| {
        run_in(&pool, || {
            (0..n)
                .into_par_iter()
                .with_min_len(16)
                .map(|i| count_row(&jr[i], &ar[i], &br[i]))
                .collect()
        })
    });
    let mut flat: Vec<i64> = Vec::with_capacity(3 * n);
    let mut reasons = Vec::with_capacity(n);
    for r in results {
        match r {
            Ok(c) => {
                flat.extend([
                    c.real_roots.map_or(-1, |k| k as i64),
                    c.orientations_b as i64,
                    c.orientations_mirror as i64,
                ]);
                reasons.push(None);
            }
            Err(why) => {
                flat.extend([-1, -1, -1]);
                reasons.push(Some(why));
            }
        }
    }
    let arr = numpy::PyArray1::from_vec(py, flat).reshape([n, 3])?;
    Ok((arr, reasons))
}

// ---------------------------------------------------------------------------------------------
// sweeps

/// A validated sweep from the wrapper's parameters, with the CLI's rules (`sweep` flags):
/// the fixed vector must be exactly unit (fractions, or `normalize`).
#[allow(clippy::too_many_arguments)]
fn sweep_config(
    py: Python<'_>,
    target: &str,
    grid: &str,
    resolution: f64,
    j: &Bound<'_, PyAny>,
    fixed: &Bound<'_, PyAny>,
    j2_steps: Option<u64>,
    tolerance: f64,
    normalize: bool,
) -> PyResult<SweepConfig> {
    let target = match target {
        "b" => SweepTarget::B,
        "a" => SweepTarget::A,
        t => {
            return Err(input_error(
                py,
                "target",
                "invalid",
                format!("{t:?}: expected \"b\" (sweep b, a fixed) or \"a\" (sweep a, b fixed)"),
            ))
        }
    };
    let kind = match grid {
        "latlon" => GridKind::LatLon,
        "equal-area" | "equal_area" => GridKind::EqualArea,
        g => {
            return Err(input_error(
                py,
                "grid",
                "invalid",
                format!("{g:?}: expected \"equal-area\" or \"latlon\""),
            ))
        }
    };
    let pole = || ["0", "0", "1"].map(Number::from);
    let name = target.as_str();
    let other = if name == "b" { "a" } else { "b" };
    let jv = vector3(py, "J", j)?;
    let fv = vector3(py, other, fixed)?;
    let (a, b) = match target {
        SweepTarget::B => (fv, pole()),
        SweepTarget::A => (pole(), fv),
    };
    let p = Problem::from_numbers(jv, a, b, InputOptions { normalize })
        .map_err(|e| gyro_error(py, &e))?;
    if !p.is_exactly_unit() {
        return Err(input_error(
            py,
            other,
            "not_unit",
            format!(
                "{other} must be an exact unit vector for a certified sweep; use fractions or normalize=True"
            ),
        ));
    }
    let fixed = match target {
        SweepTarget::B => p.a().clone(),
        SweepTarget::A => p.b().clone(),
    };
    SweepConfig::from_parts(
        target,
        Grid::new(kind, resolution).map_err(|e| sweep_error(py, &e))?,
        p.moments().clone(),
        fixed,
        j2_steps,
        tolerance,
    )
    .map_err(|e| sweep_error(py, &e))
}

fn sweep_error(py: Python<'_>, e: &SweepError) -> PyErr {
    let (field, msg) = match e {
        SweepError::Resolution(m) => ("resolution", m.clone()),
        SweepError::Steps(m) => ("j2_steps", m.clone()),
        SweepError::Input(m) => ("J", m.clone()),
        SweepError::Tolerance(m) => ("tolerance", m.clone()),
        SweepError::Shard(m) => ("shard", m.clone()),
        other => ("id", other.to_string()),
    };
    input_error(py, field, "invalid", msg)
}

fn shard(py: Python<'_>, index: u64, count: u64) -> PyResult<Shard> {
    Shard::parse(&format!("{index}/{count}")).map_err(|e| sweep_error(py, &e))
}

/// The sweep's parameters as the wrapper passes them (see `resultant_toolkit.sweep.SweepConfig`).
#[derive(FromPyObject)]
struct SweepParams<'py> {
    #[pyo3(attribute)]
    target: String,
    #[pyo3(attribute)]
    grid: String,
    #[pyo3(attribute)]
    resolution: f64,
    #[pyo3(attribute("J"))]
    j: Bound<'py, PyAny>,
    #[pyo3(attribute)]
    fixed: Bound<'py, PyAny>,
    #[pyo3(attribute)]
    j2_steps: Option<u64>,
    #[pyo3(attribute)]
    tolerance: f64,
    #[pyo3(attribute)]
    normalize: bool,
}

impl SweepParams<'_> {
    fn config(&self, py: Python<'_>) -> PyResult<SweepConfig> {
        sweep_config(
            py,
            &self.target,
            &self.grid,
            self.resolution,
            &self.j,
            &self.fixed,
            self.j2_steps,
            self.tolerance,
            self.normalize,
        )
    }
}

/// Validates a sweep configuration; returns its number of points.
#[pyfunction]
fn sweep_len(py: Python<'_>, config: SweepParams<'_>) -> PyResult<u64> {
    Ok(config.config(py)?.len())
}

/// `((id, lat, lon, lat_lo, lat_hi, lon_lo, lon_hi), (ratio_index, j2, v1, v2, v3, deviation))`
type PointTuple = (
    (u64, f64, f64, f64, f64, f64, f64),
    (u64, String, String, String, String, f64),
);

/// The points of shard `index/count` without counts ([`PointTuple`]s), by increasing id.
#[pyfunction]
fn sweep_points(
    py: Python<'_>,
    config: SweepParams<'_>,
    index: u64,
    count: u64,
) -> PyResult<Vec<PointTuple>> {
    let cfg = config.config(py)?;
    let s = shard(py, index, count)?;
    let ids: Vec<u64> = s.ids(cfg.len()).collect();
    let pts = py.detach(|| {
        ids.par_iter()
            .map(|&id| {
                let (c, step, exact, p) = cfg.point(id).map_err(|e| e.to_string())?;
                let [v1, v2, v3] = exact.vector.map(|q| q.to_string());
                Ok((
                    (id, c.lat, c.lon, c.lat_lo, c.lat_hi, c.lon_lo, c.lon_hi),
                    (
                        step,
                        p.moments()[1].to_string(),
                        v1,
                        v2,
                        v3,
                        exact.deviation,
                    ),
                ))
            })
            .collect::<Result<Vec<_>, String>>()
    });
    pts.map_err(pyo3::exceptions::PyRuntimeError::new_err)
}

type RowTuple = (
    PointTuple,
    Option<usize>,
    Option<usize>,
    Option<usize>,
    Option<bool>,
    bool,
    u64,
    Option<String>,
);

fn evaluate(cfg: &SweepConfig, id: u64) -> Result<SweepRecord, String> {
    let run = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        cfg.evaluate(id, |p| p.counts())
    }));
    match run {
        Ok(r) => r.map_err(|e| e.to_string()),
        Err(panic) => {
            let msg = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            let (cell, step, exact, _) = cfg.point(id).map_err(|e| e.to_string())?;
            Ok(SweepRecord {
                id,
                cell,
                ratio_index: step,
                j2: cfg.j2(step),
                vector: exact.vector,
                deviation: exact.deviation,
                counts: None,
                certified: false,
                error: Some(format!("internal failure: {msg}")),
                micros: 0,
                stability: None,
            })
        }
    }
}

/// Certified counts of every point of shard `index/count` (the rows of `resultant-cli sweep
/// --shard index/count`, by increasing id): `(point, real_roots, orientations_b,
/// orientations_mirror, continuum, certified, time_us, error)`.
#[pyfunction]
#[pyo3(signature = (config, index, count, threads=None))]
fn sweep_run_shard(
    py: Python<'_>,
    config: SweepParams<'_>,
    index: u64,
    count: u64,
    threads: Option<usize>,
) -> PyResult<Vec<RowTuple>> {
    let cfg = config.config(py)?;
    let s = shard(py, index, count)?;
    let pool = pool(py, threads)?;
    let ids: Vec<u64> = s.ids(cfg.len()).collect();
    let recs = py.detach(|| {
        run_in(&pool, || {
            ids.par_iter()
                .with_max_len(1)
                .map(|&id| evaluate(&cfg, id))
                .collect::<Result<Vec<_>, String>>()
        })
    });
    let recs = recs.map_err(pyo3::exceptions::PyRuntimeError::new_err)?;
    Ok(recs
        .into_iter()
        .map(|r| {
            let c = &r.cell;
            let [v1, v2, v3] = r.vector.map(|q| q.to_string());
            let counts = r.counts.as_ref();
            (
                (
                    (r.id, c.lat, c.lon, c.lat_lo, c.lat_hi, c.lon_lo, c.lon_hi),
                    (r.ratio_index, r.j2.to_string(), v1, v2, v3, r.deviation),
                ),
                counts.and_then(|c| c.real_roots),
                counts.map(|c| c.orientations_b),
                counts.map(|c| c.orientations_mirror),
                counts.map(|c| c.continuum),
                r.certified,
                r.micros,
                r.error,
            )
        })
        .collect())
}

/// The module `resultant_toolkit._native`.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(real_roots, m)?)?;
    m.add_function(wrap_pyfunction!(count_real_roots, m)?)?;
    m.add_function(wrap_pyfunction!(resultant, m)?)?;
    m.add_function(wrap_pyfunction!(counts, m)?)?;
    m.add_function(wrap_pyfunction!(counts_many, m)?)?;
    m.add_function(wrap_pyfunction!(solve_json, m)?)?;
    m.add_function(wrap_pyfunction!(equilibria_json, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_len, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_points, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_run_shard, m)?)?;
    m.add("CSV_HEADER", CSV_HEADER)?;
    m.add("VERSION", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}

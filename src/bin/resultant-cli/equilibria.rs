//! `resultant-cli equilibria`: every relative equilibrium for given J and k (the direct
//! problem), certified; batches of cases; bifurcations along a ray k = kappa u; and
//! `plot bifurcation`.

use crate::{usage, CliError};
use clap::{Args, ValueEnum};
use resultant_toolkit::exact::{
    format_significant, format_significant_fast, parse_number, Rational, RationalInterval,
};
use resultant_toolkit::gyrostat::direct::direct_attitudes;
use resultant_toolkit::gyrostat::direct::{
    bifurcations, kappa_enclosure, DirectError, DirectOptions, DirectProblem, DirectSolution,
};
use resultant_toolkit::gyrostat::inertia::{InertiaTensor, PrincipalAxes};
use resultant_toolkit::gyrostat::{FrameOptions, Number};
use serde_json::{json, Value};
use std::io::{BufRead, Write};
use std::path::PathBuf;

/// Output formats of `equilibria`.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum EqFormat {
    /// Human-readable text.
    Text,
    /// JSON.
    Json,
}

/// Arguments of `equilibria`.
#[derive(Args, Debug)]
pub struct EquilibriaArgs {
    /// Principal moments J1,J2,J3 with 0 < J1 <= J2 <= J3 (exact: "3/2", "1.1", "1e-3"). No
    /// default: a case needs --J (or --inertia) and --k (or --k-direction with --bifurcations).
    #[arg(long = "J", allow_hyphen_values = true, value_name = "J1,J2,J3")]
    j: Option<String>,
    /// Instead of --J: the full inertia tensor Ixx,Iyy,Izz,Ixy,Ixz,Iyz in your body axes (its
    /// matrix entries; `solve --inertia`): solved in the principal axes, k rotated into them,
    /// the frames rotated back, with a note. --J in any order is sorted the same way. No default.
    #[arg(
        long = "inertia",
        allow_hyphen_values = true,
        value_name = "Ixx,Iyy,Izz,Ixy,Ixz,Iyz",
        conflicts_with = "j"
    )]
    inertia: Option<String>,
    /// Accept an --inertia tensor with J3 > J1 + J2.
    #[arg(long = "allow-nonphysical")]
    allow_nonphysical: bool,
    /// Gyrostatic moment k1,k2,k3 (body frame, divided by the orbital rate). No default.
    #[arg(long = "k", allow_hyphen_values = true, value_name = "k1,k2,k3")]
    k: Option<String>,
    /// Direction u of the ray k = kappa u (with --bifurcations; no default).
    #[arg(
        long = "k-direction",
        allow_hyphen_values = true,
        value_name = "u1,u2,u3"
    )]
    k_direction: Option<String>,
    /// Bifurcation values of kappa along the ray and the counts between them.
    #[arg(long)]
    bifurcations: bool,
    /// Largest kappa of the ray (default: 4 J3 / max|u_i|).
    #[arg(long = "kappa-max", value_name = "K")]
    kappa_max: Option<String>,
    /// Significant digits of the printed values (each one certified).
    #[arg(long, default_value_t = 17)]
    digits: usize,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    format: EqFormat,
    /// JSON lines {"id", "J", "k"} from FILE or - (stdin): one JSON output line per input line,
    /// in input order. Default: one case from --J and --k.
    #[arg(long, value_name = "FILE|-")]
    batch: Option<String>,
    #[command(flatten)]
    frames: crate::gyrostat_cmd::FrameArgs,
}

/// Arguments of `plot bifurcation`.
#[derive(Args, Debug, Clone)]
pub struct PlotBifurcationArgs {
    /// Principal moments J1,J2,J3 with 0 < J1 <= J2 <= J3 (required).
    #[arg(long = "J", allow_hyphen_values = true, value_name = "J1,J2,J3")]
    j: String,
    /// Direction u of the ray k = kappa u (required).
    #[arg(
        long = "k-direction",
        allow_hyphen_values = true,
        value_name = "u1,u2,u3"
    )]
    k_direction: String,
    /// Largest kappa (default: 4 J3 / max|u_i|).
    #[arg(long = "kappa-max", value_name = "K")]
    kappa_max: Option<String>,
    /// Image to write: .png or .svg.
    output: PathBuf,
}

const MAX_DIGITS: usize = 1000;

fn split3(field: &str, s: &str) -> Result<[Number; 3], CliError> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 3 {
        return Err(usage(format!(
            "--{field} needs three comma-separated numbers, got {} in \"{s}\"",
            parts.len()
        )));
    }
    Ok([0, 1, 2].map(|i| Number::Text(parts[i].trim().to_string())))
}

fn exact3(field: &str, v: &[Number; 3]) -> Result<[Rational; 3], CliError> {
    let mut out = Vec::new();
    for (i, n) in v.iter().enumerate() {
        let q = match n {
            Number::Text(s) => parse_number(s)
                .map_err(|e| usage(format!("--{field}: component {}: {e}", i + 1)))?,
            Number::Exact(q) => q.clone(),
            Number::Float(x) => resultant_toolkit::exact::f64_exact(*x)
                .ok_or_else(|| usage(format!("--{field}: component {} is not finite", i + 1)))?,
        };
        out.push(q);
    }
    Ok([out[0].clone(), out[1].clone(), out[2].clone()])
}

use resultant_toolkit::exact::decimal_of_enclosure as decimal;
use resultant_toolkit::gyrostat::direct::report::{
    verdict, BifurcationsReport, ContinuumReport, DirectCounts, EquilibriaReport, RayIntervalReport,
};

fn solution_text(s: &DirectSolution, digits: usize, frames: &FrameOptions) -> String {
    let attitudes = direct_attitudes(s, frames, digits);
    let mut t = String::new();
    if let Some(r) = &s.continuum {
        t.push_str(&format!("continuum of equilibria: {r}\n"));
        // the families, exactly enumerated (none is isolated)
        t.push_str(&format!("families: {}\n", s.continua.len()));
        for (i, f) in s.continua.iter().enumerate() {
            let f = ContinuumReport::new(f, digits);
            let line = if let Some(u) = &f.axis_in_orbit_frame {
                format!(
                    "circle: symmetry axis {} along ({}) in the orbital frame (alpha, beta, gamma)",
                    f.symmetry_axis.as_deref().unwrap_or("?"),
                    u.join(", ")
                )
            } else if let Some(b) = &f.beta {
                format!(
                    "circle: beta = ({}) in the body frame, any rotation about it",
                    b.join(", ")
                )
            } else {
                "every orientation".to_string()
            };
            t.push_str(&format!("  #{}: {line}\n", i + 1));
        }
        return t;
    }
    let c = DirectCounts::from(s);
    let n = |x: Option<usize>| x.map_or("null".to_string(), |x| x.to_string());
    t.push_str(&format!(
        "equilibria: {} (certified)\nlyapunov: {}, gyroscopic: {}, unstable: {}, undecided: {}\n",
        n(c.equilibria),
        n(c.lyapunov),
        n(c.gyroscopic),
        n(c.unstable),
        n(c.undecided)
    ));
    for (i, e) in s.equilibria.iter().enumerate() {
        let f = |v: &[RationalInterval]| {
            v.iter()
                .map(|c| decimal(c, digits))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let (v, r) = verdict(e);
        t.push_str(&format!(
            "#{}{}\n",
            i + 1,
            if e.degenerate {
                " (degenerate: a multiple solution)"
            } else {
                ""
            }
        ));
        t.push_str(&format!("  alpha      = ({})\n", f(&e.alpha)));
        t.push_str(&format!("  beta       = ({})\n", f(&e.beta)));
        t.push_str(&format!("  gamma      = ({})\n", f(&e.gamma)));
        let a = &attitudes[i];
        t.push_str(&format!("  quaternion = ({})\n", a.quaternion.join(", ")));
        if let Some(dcm) = &a.dcm {
            let rows: Vec<String> = dcm.iter().map(|r| format!("({})", r.join(", "))).collect();
            t.push_str(&format!("  dcm        = ({})\n", rows.join(", ")));
        }
        if let Some(angles) = &a.euler_deg {
            let v: Vec<&str> = angles
                .iter()
                .map(|x| x.as_deref().unwrap_or("undecided"))
                .collect();
            t.push_str(&format!("  euler_deg  = ({})\n", v.join(", ")));
        }
        t.push_str(&format!(
            "  residual   = {}\n",
            format_significant_fast(&e.residual, 3)
        ));
        t.push_str(&format!("  stability  = {v} ({r})\n"));
    }
    t
}

fn options(digits: usize) -> DirectOptions {
    DirectOptions::for_digits(digits)
}

fn solve_case(j: [Number; 3], k: [Number; 3], digits: usize) -> Result<DirectSolution, Value> {
    resultant_toolkit::gyrostat::direct::report::solve_case(j, k, &options(digits))
}

/// Runs `equilibria`.
pub fn run(a: &EquilibriaArgs) -> Result<(), CliError> {
    if a.digits == 0 || a.digits > MAX_DIGITS {
        return Err(usage(format!(
            "--digits must be between 1 and {MAX_DIGITS}"
        )));
    }
    if let Some(src) = &a.batch {
        if a.j.is_some() || a.k.is_some() || a.bifurcations {
            return Err(usage(
                "--batch takes the cases from its input: no --J, --k or --bifurcations",
            ));
        }
        return run_batch(src, a.digits, &a.frames.options(), a.allow_nonphysical);
    }
    if a.bifurcations {
        let u = a
            .k_direction
            .as_deref()
            .ok_or_else(|| usage("--bifurcations needs --k-direction u1,u2,u3"))?;
        if a.k.is_some() {
            return Err(usage("--bifurcations takes --k-direction, not --k"));
        }
        let axes = user_axes(a)?;
        return run_bifurcations(&axes, u, a.kappa_max.as_deref(), a.digits, a.format);
    }
    if a.inertia.is_some() {
        return run_in_axes(a);
    }
    let j =
        a.j.as_deref()
            .ok_or_else(|| usage("missing --J J1,J2,J3"))?;
    if let Ok(jq) = exact3("J", &split3("J", j)?) {
        if jq.iter().all(|x| *x > 0u32) && !(jq[0] <= jq[1] && jq[1] <= jq[2]) {
            return run_in_axes(a);
        }
    }
    if a.k_direction.is_some() || a.kappa_max.is_some() {
        return Err(usage("--k-direction and --kappa-max need --bifurcations"));
    }
    let k =
        a.k.as_deref()
            .ok_or_else(|| usage("missing --k k1,k2,k3"))?;
    let (jn, kn) = (split3("J", j)?, split3("k", k)?);
    match solve_case(jn, kn, a.digits) {
        Ok(s) => {
            print_solution(&s, a);
            Ok(())
        }
        Err(v) => {
            if v["error"]["kind"] == "input" {
                Err(usage(format!(
                    "--{}: {}",
                    v["error"]["field"].as_str().unwrap_or(""),
                    v["error"]["message"].as_str().unwrap_or("")
                )))
            } else {
                if a.format == EqFormat::Json {
                    println!("{v}");
                }
                Err(CliError::Internal(format!(
                    "undecided: {}",
                    v["error"]["message"].as_str().unwrap_or("")
                )))
            }
        }
    }
}

/// The principal axes of `--inertia` or `--J` (any order; the identity for sorted moments).
fn user_axes(a: &EquilibriaArgs) -> Result<PrincipalAxes, CliError> {
    let tensor = match (&a.inertia, &a.j) {
        (Some(t), _) => {
            let t = InertiaTensor::parse(t).map_err(|e| usage(format!("--{e}")))?;
            t.check_physical(a.allow_nonphysical)
                .map_err(|e| usage(format!("--{e}")))?;
            t
        }
        (None, Some(j)) => {
            let jq = exact3("J", &split3("J", j)?)?;
            if jq.iter().any(|x| *x <= 0u32) {
                // sorted or not, the model's own message names the bad moment
                DirectProblem::from_rationals(jq.clone(), [0, 0, 0].map(Rational::from))
                    .map_err(|e| usage(format!("--{}: {}", e.field, e.reason)))?;
            }
            InertiaTensor::diagonal(jq)
        }
        (None, None) => return Err(usage("missing --J J1,J2,J3")),
    };
    tensor.principal().map_err(|e| usage(format!("--{e}")))
}

/// `equilibria --inertia` (or `--J` unsorted): the principal problem, `k` rotated into it, the
/// solution rotated back to the user's body axes.
fn run_in_axes(a: &EquilibriaArgs) -> Result<(), CliError> {
    let axes = user_axes(a)?;
    if a.k_direction.is_some() || a.kappa_max.is_some() {
        return Err(usage("--k-direction and --kappa-max need --bifurcations"));
    }
    let k =
        a.k.as_deref()
            .ok_or_else(|| usage("missing --k k1,k2,k3"))?;
    let kp = axes.to_principal(&exact3("k", &split3("k", k)?)?);
    let principal = solve_case(
        axes.moments().clone().map(Number::Exact),
        kp.map(Number::Exact),
        a.digits,
    )
    .map_err(|v| {
        usage(format!(
            "--{}: {}",
            v["error"]["field"].as_str().unwrap_or("J"),
            v["error"]["message"].as_str().unwrap_or("")
        ))
    })?;
    let bits = (a.digits as f64 * std::f64::consts::LOG2_10).ceil() as u64 + 64;
    let s = axes
        .rotate_direct_solution(&principal, bits)
        .ok_or_else(|| {
            CliError::Internal("undecided: the rotated quaternion could not be enclosed".into())
        })?;
    if let Some(note) = axes.note() {
        eprintln!("note: {note}");
    }
    print_solution(&s, a);
    Ok(())
}

/// Prints one case's solution in the chosen format and conventions.
fn print_solution(s: &DirectSolution, a: &EquilibriaArgs) {
    match a.format {
        EqFormat::Json => println!(
            "{}",
            serde_json::to_string(&EquilibriaReport::new(s, a.digits, &a.frames.options()))
                .expect("the report serialises")
        ),
        EqFormat::Text => print!("{}", solution_text(s, a.digits, &a.frames.options())),
    }
}

fn json_number3(v: &Value, field: &str) -> Result<[Number; 3], String> {
    match v {
        Value::Array(items) if items.len() == 3 => {
            let mut out = Vec::new();
            for (i, it) in items.iter().enumerate() {
                match it {
                    Value::String(s) => out.push(Number::Text(s.clone())),
                    Value::Number(n) => out.push(Number::Text(n.to_string())),
                    _ => {
                        return Err(format!(
                            "{field}: component {} must be a number or a string",
                            i + 1
                        ))
                    }
                }
            }
            Ok([out[0].clone(), out[1].clone(), out[2].clone()])
        }
        Value::String(s) => {
            let parts: Vec<&str> = s.split(',').collect();
            if parts.len() != 3 {
                return Err(format!("{field}: needs three comma-separated numbers"));
            }
            Ok([0, 1, 2].map(|i| Number::Text(parts[i].trim().to_string())))
        }
        Value::Null => Err(format!("{field}: missing")),
        _ => Err(format!("{field}: must be an array of three numbers")),
    }
}

/// One `--batch` line with `"inertia": [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]` (six numbers or strings,
/// or one comma-separated string) instead of `"J"`: solved in the principal axes with `k`
/// rotated in, the answer rotated back to the line's body axes, with a `"note"`
/// (`"allow_nonphysical": true` on the line, or `--allow-nonphysical`, accepts
/// `J3 > J1 + J2`). Failures are the error objects of the other lines, field `"inertia"`.
fn inertia_batch_case(
    v: &Value,
    digits: usize,
    frames: &FrameOptions,
    allow_nonphysical: bool,
) -> Result<EquilibriaReport, Value> {
    let input = |field: &str, m: String| json!({"ok": false, "error": {"kind": "input", "field": field, "message": m}});
    if v.get("J").is_some_and(|j| !j.is_null()) {
        return Err(input(
            "inertia",
            "give \"J\" (principal moments) or \"inertia\" (the full tensor), not both".into(),
        ));
    }
    let six: Vec<Number> = match &v["inertia"] {
        Value::Array(items) => items
            .iter()
            .enumerate()
            .map(|(i, it)| match it {
                Value::String(s) => Ok(Number::Text(s.clone())),
                Value::Number(n) => Ok(Number::Text(n.to_string())),
                _ => Err(input(
                    "inertia",
                    format!("inertia: component {} must be a number or a string", i + 1),
                )),
            })
            .collect::<Result<_, _>>()?,
        Value::String(s) => s
            .split(',')
            .map(|t| Number::Text(t.trim().into()))
            .collect(),
        _ => {
            return Err(input(
                "inertia",
                "inertia: must be an array of six numbers [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]".into(),
            ))
        }
    };
    let six: [Number; 6] = six.try_into().map_err(|s: Vec<Number>| {
        input(
            "inertia",
            format!(
                "inertia: needs six components [Ixx, Iyy, Izz, Ixy, Ixz, Iyz], got {}",
                s.len()
            ),
        )
    })?;
    let allow = allow_nonphysical || v.get("allow_nonphysical") == Some(&Value::Bool(true));
    let bad = |e: resultant_toolkit::gyrostat::inertia::InertiaError| {
        let m = e.to_string().replace(
            "(--allow-nonphysical)",
            "(\"allow_nonphysical\": true on the line, or --allow-nonphysical)",
        );
        input("inertia", m)
    };
    let tensor = InertiaTensor::from_numbers(six).map_err(bad)?;
    tensor.check_physical(allow).map_err(bad)?;
    let axes = tensor.principal().map_err(bad)?;
    let k = json_number3(v.get("k").unwrap_or(&Value::Null), "k").map_err(|m| input("k", m))?;
    let k = exact3("k", &k).map_err(|e| {
        let m = match e {
            CliError::Usage(m) | CliError::Internal(m) => m,
        };
        input("k", m.replacen("--k: ", "k: ", 1))
    })?;
    let principal = solve_case(
        axes.moments().clone().map(Number::Exact),
        axes.to_principal(&k).map(Number::Exact),
        digits,
    )?;
    let bits = (digits as f64 * std::f64::consts::LOG2_10).ceil() as u64 + 64;
    let s = axes.rotate_direct_solution(&principal, bits).ok_or_else(|| {
        json!({"ok": false, "error": {"kind": "undecided", "message": "the rotated quaternion could not be enclosed"}})
    })?;
    let mut r = EquilibriaReport::new(&s, digits, frames);
    r.note = axes.note();
    Ok(r)
}

fn run_batch(
    src: &str,
    digits: usize,
    frames: &FrameOptions,
    allow_nonphysical: bool,
) -> Result<(), CliError> {
    let reader: Box<dyn BufRead> = if src == "-" {
        Box::new(std::io::BufReader::new(std::io::stdin()))
    } else {
        let f = std::fs::File::open(src).map_err(|e| usage(format!("--batch {src}: {e}")))?;
        Box::new(std::io::BufReader::new(f))
    };
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    for (n, line) in reader.lines().enumerate() {
        let line = line.map_err(|e| CliError::Internal(format!("reading --batch: {e}")))?;
        if line.trim().is_empty() {
            continue;
        }
        let v: Value = match serde_json::from_str(&line) {
            Ok(v) => v,
            Err(e) => {
                let o = json!({"id": null, "line": n + 1, "ok": false, "error": {"kind": "input", "field": "line", "message": format!("not JSON: {e}")}});
                writeln!(out, "{o}").map_err(|e| CliError::Internal(e.to_string()))?;
                continue;
            }
        };
        let id = v.get("id").cloned().unwrap_or(Value::Null);
        if v.get("inertia").is_some_and(|t| !t.is_null()) {
            let text = match inertia_batch_case(&v, digits, frames, allow_nonphysical) {
                Ok(mut r) => {
                    r.id = Some(id);
                    serde_json::to_string(&r).expect("the report serialises")
                }
                Err(mut e) => {
                    let mut obj = serde_json::Map::new();
                    obj.insert("id".into(), id);
                    if let Value::Object(m) = e.take() {
                        obj.extend(m);
                    }
                    Value::Object(obj).to_string()
                }
            };
            writeln!(out, "{text}").map_err(|e| CliError::Internal(e.to_string()))?;
            continue;
        }
        let parsed = json_number3(v.get("J").unwrap_or(&Value::Null), "J")
            .map_err(|m| ("J", m))
            .and_then(|j| {
                json_number3(v.get("k").unwrap_or(&Value::Null), "k")
                    .map(|k| (j, k))
                    .map_err(|m| ("k", m))
            });
        let mut o = match parsed {
            Err((field, m)) => {
                json!({"ok": false, "error": {"kind": "input", "field": field, "message": m}})
            }
            Ok((j, k)) => match solve_case(j, k, digits) {
                Ok(s) => {
                    let mut r = EquilibriaReport::new(&s, digits, frames);
                    r.id = Some(id);
                    let text = serde_json::to_string(&r).expect("the report serialises");
                    writeln!(out, "{text}").map_err(|e| CliError::Internal(e.to_string()))?;
                    continue;
                }
                Err(e) => e,
            },
        };
        let mut obj = serde_json::Map::new();
        obj.insert("id".into(), id);
        if let Value::Object(m) = o.take() {
            obj.extend(m);
        }
        writeln!(out, "{}", Value::Object(obj)).map_err(|e| CliError::Internal(e.to_string()))?;
    }
    Ok(())
}

/// One interval of the ray: enclosures of its ends (`None`: 0 or `kappa_max`) and its counts.
type RayStep = (
    Option<RationalInterval>,
    Option<RationalInterval>,
    usize,
    Option<usize>,
);

struct RayResult {
    direction: [Rational; 3],
    kappa_max: Rational,
    values: Vec<RationalInterval>,
    steps: Vec<RayStep>,
}

/// The bifurcations along `k = kappa u`, `u` in the user's body axes: solved in the principal
/// axes of `axes` (`u` rotated into them; `kappa`, the counts and the bifurcation values do not
/// depend on the axes), the direction reported as given.
fn compute_ray(
    axes: &PrincipalAxes,
    u: &str,
    kmax: Option<&str>,
    digits: usize,
) -> Result<RayResult, CliError> {
    let jq = axes.moments().clone();
    let user_u = exact3("k-direction", &split3("k-direction", u)?)?;
    let uq = axes.to_principal(&user_u);
    DirectProblem::from_rationals(jq.clone(), uq.clone())
        .map_err(|e| usage(format!("--{}: {}", e.field, e.reason)))?;
    if uq.iter().all(|c| *c == 0u32) {
        return Err(usage("--k-direction: the direction must be nonzero"));
    }
    let kappa_max = match kmax {
        Some(s) => {
            let q = parse_number(s).map_err(|e| usage(format!("--kappa-max: {e}")))?;
            if q <= 0u32 {
                return Err(usage("--kappa-max: must be positive"));
            }
            q
        }
        None => {
            let m = user_u
                .iter()
                .map(|c| if *c < 0u32 { -c.clone() } else { c.clone() })
                .max()
                .expect("3");
            Rational::from(4u32) * &jq[2] / m
        }
    };
    let b = bifurcations(&jq, &uq, &kappa_max, &options(digits.min(30))).map_err(
        |DirectError::Undecided { reason }| CliError::Internal(format!("undecided: {reason}")),
    )?;
    let bits = (digits as f64 * std::f64::consts::LOG2_10).ceil() as u64 + 16;
    let values = b.values.iter().map(|l| kappa_enclosure(l, bits)).collect();
    let steps = b
        .intervals
        .iter()
        .map(|iv| {
            (
                iv.lo.as_ref().map(|l| kappa_enclosure(l, bits)),
                iv.hi.as_ref().map(|l| kappa_enclosure(l, bits)),
                iv.equilibria,
                iv.lyapunov,
            )
        })
        .collect();
    Ok(RayResult {
        direction: user_u,
        kappa_max,
        values,
        steps,
    })
}

fn run_bifurcations(
    axes: &PrincipalAxes,
    u: &str,
    kmax: Option<&str>,
    digits: usize,
    format: EqFormat,
) -> Result<(), CliError> {
    let r = compute_ray(axes, u, kmax, digits)?;
    if let Some(note) = axes.note() {
        eprintln!("note: {note}; the direction u was rotated into the principal axes (kappa, the counts and the bifurcation values do not depend on the axes)");
    }
    let zero = "0".to_string();
    let kmax_s = format_significant(&r.kappa_max, digits);
    match format {
        EqFormat::Json => {
            let intervals = r
                .steps
                .iter()
                .map(|(lo, hi, n, l)| RayIntervalReport {
                    kappa_lo: lo.as_ref().map_or(zero.clone(), |v| decimal(v, digits)),
                    kappa_hi: hi.as_ref().map_or(kmax_s.clone(), |v| decimal(v, digits)),
                    equilibria: *n,
                    lyapunov: *l,
                })
                .collect();
            let o = BifurcationsReport {
                ok: true,
                direction: r
                    .direction
                    .iter()
                    .map(|c| format_significant(c, digits))
                    .collect(),
                bifurcations: r.values.iter().map(|v| decimal(v, digits)).collect(),
                intervals,
            };
            println!(
                "{}",
                serde_json::to_string(&o).expect("the report serialises")
            );
        }
        EqFormat::Text => {
            println!(
                "bifurcation values of kappa in (0, {kmax_s}): {}",
                r.values.len()
            );
            for v in &r.values {
                println!("  kappa = {}", decimal(v, digits));
            }
            for (lo, hi, n, l) in &r.steps {
                println!(
                    "  {} < kappa < {}: {} equilibria, {} Lyapunov-stable",
                    lo.as_ref().map_or(zero.clone(), |v| decimal(v, digits)),
                    hi.as_ref().map_or(kmax_s.clone(), |v| decimal(v, digits)),
                    n,
                    l.map_or("undecided".to_string(), |x| x.to_string())
                );
            }
        }
    }
    Ok(())
}

/// Runs `plot bifurcation`.
pub fn run_plot_bifurcation(a: &PlotBifurcationArgs) -> Result<(), CliError> {
    match a.output.extension().and_then(|e| e.to_str()) {
        Some("png") | Some("svg") => {}
        _ => {
            return Err(usage(format!(
                "{}: the output must end in .png or .svg",
                a.output.display()
            )))
        }
    }
    let jq = exact3("J", &split3("J", &a.j)?)?;
    let axes = InertiaTensor::diagonal(jq)
        .principal()
        .map_err(|e| usage(format!("--J: {}", e.message)))?;
    let r = compute_ray(&axes, &a.k_direction, a.kappa_max.as_deref(), 17)?;
    let f = |v: &RationalInterval| resultant_toolkit::exact::rational_to_f64_nearest(&v.midpoint());
    let kmax = resultant_toolkit::exact::rational_to_f64_nearest(&r.kappa_max);
    let steps: Vec<resultant_toolkit::plot::bifurcation::Step> = r
        .steps
        .iter()
        .map(|(lo, hi, n, l)| {
            (
                lo.as_ref().map_or(0.0, f),
                hi.as_ref().map_or(kmax, f),
                *n,
                *l,
            )
        })
        .collect();
    let values: Vec<f64> = r.values.iter().map(f).collect();
    let title = format!("Equilibria along k = kappa ({})", a.k_direction);
    resultant_toolkit::plot::bifurcation::draw_bifurcation(&title, &steps, &values, &a.output)
        .map_err(|e| CliError::Internal(e.to_string()))?;
    eprintln!("wrote {}", a.output.display());
    Ok(())
}

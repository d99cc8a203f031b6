//! `resultant-cli magnetic ...`: regimes and certified stability of paper 001.

use crate::{usage, CliError};
use clap::{Args, Subcommand, ValueEnum};
use resultant_toolkit::magnetic::deg_min;
use resultant_toolkit::magnetic::{
    beta, characteristic, leading_characteristic, leading_order_regime, lyapunov,
    precise_characteristic, regime, stability_intervals, stability_intervals_leading, Criterion,
    End, IntervalOptions, LyapunovVerdict, SignAC, StabilityInterval, System, Verdict,
    PAPER_INTERVALS,
};
use resultant_toolkit::magnetic::{polar_characteristic, polar_lyapunov, polar_regime};
use serde::Serialize;
use std::path::PathBuf;

/// Results of this subcommand: [`CliError::Usage`] for input errors (exit 2),
/// [`CliError::Internal`] for failures to write the figures (exit 1).
type Result<T> = std::result::Result<T, CliError>;

/// `return Err(usage(format!(...)))`.
macro_rules! bail {
    ($($t:tt)*) => {
        return Err(usage(format!($($t)*)))
    };
}

/// Arguments of `magnetic`.
#[derive(Args, Debug)]
pub struct MagneticArgs {
    #[command(subcommand)]
    command: MagneticCommand,
}

#[derive(Subcommand, Debug)]
enum MagneticCommand {
    /// delta1, delta4 and beta of the regimes on a grid of (p, I).
    Regimes(RegimesArgs),
    /// Certified stability intervals in I.
    Stability(StabilityArgs),
}

#[derive(Copy, Clone, Debug, ValueEnum)]
enum Format {
    Json,
    Csv,
}

#[derive(Copy, Clone, Debug, ValueEnum, PartialEq)]
enum StabFormat {
    Json,
    Text,
}

#[derive(Copy, Clone, Debug, ValueEnum)]
enum CriterionArg {
    /// The exact decision (discriminant and signs of the cubic).
    Exact,
    /// The paper's condition (3.2) on the same certified coefficients.
    Paper,
    /// Lyapunov stability by the integral (1.5) (Sylvester on its Hessian; the bundle (3.3)).
    Lyapunov,
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
enum OrderArg {
    /// The exact regime and characteristic cubic at the given eps.
    Exact,
    /// The limit eps -> 0 (with the sign of A - C): the paper's order.
    Leading,
}

#[derive(Args, Debug)]
struct RegimesArgs {
    /// The paper's system: 2.3, 2.4, 2.5 or 2.6.
    #[arg(long, default_value = "2.3")]
    system: String,
    /// Comma-separated values of p = delta3 cos(phi0) (2.3, 2.5) or delta2 sin(phi0) (2.4, 2.6).
    #[arg(long, allow_hyphen_values = true, default_value = "-10,-5,0,5,10")]
    p: String,
    /// Comma-separated inclinations in degrees, 0 < I <= 90 (I = 90: the polar orbit, see --delta1).
    #[arg(
        long = "I",
        allow_hyphen_values = true,
        default_value = "10,30,45,60,80"
    )]
    i: String,
    /// eps = (A - C)/A; 0 (default) gives the paper's leading-order linear systems.
    #[arg(long, allow_hyphen_values = true, default_value_t = 0.0)]
    eps: f64,
    /// At I = 90 (polar orbit) the regime exists for p = 0 and any delta1, delta4: the values
    /// to report (default: none, reported as null).
    #[arg(long, allow_hyphen_values = true)]
    delta1: Option<f64>,
    /// delta4 of the polar regime at I = 90, reported with --delta1 (default: none).
    #[arg(long, allow_hyphen_values = true)]
    delta4: Option<f64>,
    /// Output format. Unlike `solve` and `magnetic stability` (text by default), the default is
    /// JSON: the answer is a table of numbers, meant for a program; csv for a spreadsheet.
    #[arg(long, value_enum, default_value = "json")]
    format: Format,
    /// Also draw delta1(I), delta4(I), beta(I) into this directory (PNG and SVG; default: no
    /// figures).
    #[arg(long)]
    plot: Option<PathBuf>,
}

#[derive(Args, Debug)]
struct StabilityArgs {
    /// The paper's system: 2.3, 2.4, 2.5 or 2.6.
    #[arg(long, default_value = "2.3")]
    system: String,
    /// Comma-separated values of the family parameter p.
    #[arg(long, allow_hyphen_values = true, default_value = "-10,-5,0,5,10")]
    p: String,
    /// Sign of A - C: + (A > C) or - (A < C). Required.
    #[arg(long = "sign-a-minus-c", allow_hyphen_values = true)]
    sign_a_minus_c: String,
    /// |A - C| / A in (0, 0.5] (the oblateness magnitude; the averaged model needs it small).
    /// Default 0.01. `--eps 0` means the limit, the same as `--order leading`.
    #[arg(long)]
    eps: Option<f64>,
    /// exact: the exact regime and cubic at the given eps; leading: the limit eps -> 0 with the
    /// sign of A - C, the paper's own order ((3.1) and (3.2) are leading-order formulas; in the
    /// limit the exact criterion and (3.2) coincide). A leading-order verdict holds for every
    /// sufficiently small |eps| of that sign. Not with --criterion lyapunov or --I 90.
    #[arg(long, value_enum, default_value = "exact")]
    order: OrderArg,
    /// Grid step in degrees, in (0, 10], of the scan of I before bisection (intervals shorter
    /// than it can be missed).
    #[arg(long, default_value_t = 0.25)]
    step: f64,
    /// Width in degrees, in (0, step), to which each end of an interval is pinned.
    #[arg(long, default_value_t = 1e-8)]
    tol: f64,
    /// Stability criterion.
    #[arg(long, value_enum, default_value = "exact")]
    criterion: CriterionArg,
    /// Output format: text for a person (as `solve`), json for a program.
    #[arg(long, value_enum, default_value = "text")]
    format: StabFormat,
    /// Also draw the stability intervals into this directory (PNG and SVG: solid bars certified,
    /// dots the paper's printed intervals, both at their p; default: no figure).
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Instead of intervals: the verdicts (linear, (3.2), Lyapunov) at these inclinations in
    /// degrees, 0 < I <= 90 (I = 90: the polar chart, needs p = 0 and --delta1, --delta4).
    /// Default: none (the intervals are computed).
    #[arg(long = "I", allow_hyphen_values = true)]
    i: Option<String>,
    /// delta1 of the polar regime (needed with --I 90; no default).
    #[arg(long, allow_hyphen_values = true)]
    delta1: Option<f64>,
    /// delta4 of the polar regime (needed with --I 90; no default).
    #[arg(long, allow_hyphen_values = true)]
    delta4: Option<f64>,
}

fn parse_list(name: &str, s: &str) -> Result<Vec<f64>> {
    s.split(',')
        .filter(|t| !t.trim().is_empty())
        .map(|t| {
            t.trim()
                .parse::<f64>()
                .map_err(|e| usage(format!("--{name}: {t:?} is not a number: {e}")))
        })
        .collect()
}

#[derive(Serialize)]
struct RegimeRow {
    system: String,
    p: f64,
    #[serde(rename = "I_deg")]
    i_deg: f64,
    delta1: Option<f64>,
    delta4: Option<f64>,
    beta: Option<f64>,
}

/// Runs `magnetic`: input errors exit with 2, failures to write plots with 1.
pub fn run(args: &MagneticArgs) -> Result<()> {
    match &args.command {
        MagneticCommand::Regimes(a) => run_regimes(a),
        MagneticCommand::Stability(a) => run_stability(a),
    }
}

fn run_regimes(a: &RegimesArgs) -> Result<()> {
    let system: System = a.system.parse().map_err(usage)?;
    let ps = parse_list("p", &a.p)?;
    let is = parse_list("I", &a.i)?;
    let mut rows = Vec::new();
    for &p in &ps {
        for &i in &is {
            if i == 90.0 {
                // polar orbit: regimes only for p = 0, with delta1, delta4 free
                let given = p == 0.0;
                let d1 = a.delta1.filter(|_| given);
                let d4 = a.delta4.filter(|_| given);
                rows.push(RegimeRow {
                    system: system.name().into(),
                    p,
                    i_deg: i,
                    delta1: d1,
                    delta4: d4,
                    // nu = 90 deg, rho0 = 0: beta = -6 delta4 for both phi0 families
                    beta: d4.map(|v| -6.0 * v),
                });
                continue;
            }
            let row = match regime(system, i, p, a.eps) {
                Ok(r) => RegimeRow {
                    system: system.name().into(),
                    p,
                    i_deg: i,
                    delta1: Some(r.delta1().mid()),
                    delta4: Some(r.delta4().mid()),
                    beta: Some(beta(&r).mid()),
                },
                Err(resultant_toolkit::magnetic::MagneticError::NoRegime { .. }) => RegimeRow {
                    system: system.name().into(),
                    p,
                    i_deg: i,
                    delta1: None,
                    delta4: None,
                    beta: None,
                },
                Err(e) => return Err(usage(e)),
            };
            rows.push(row);
        }
    }
    match a.format {
        Format::Json => println!(
            "{}",
            serde_json::to_string_pretty(&rows).map_err(|e| CliError::Internal(e.to_string()))?
        ),
        Format::Csv => {
            println!("system,p,I_deg,delta1,delta4,beta");
            let f = |x: Option<f64>| x.map(|v| format!("{v:.17e}")).unwrap_or_default();
            for r in &rows {
                println!(
                    "{},{},{},{},{},{}",
                    r.system,
                    r.p,
                    r.i_deg,
                    f(r.delta1),
                    f(r.delta4),
                    f(r.beta)
                );
            }
        }
    }
    if let Some(dir) = &a.plot {
        let stems = resultant_toolkit::plot::magnetic::plot_regimes(dir, system, &ps, a.eps)
            .map_err(|e| CliError::Internal(format!("plot: {e}")))?;
        for s in stems {
            eprintln!("wrote {}.png and .svg", s.display());
        }
    }
    Ok(())
}

#[derive(Serialize)]
struct StabilityRow {
    system: String,
    p: f64,
    sign_a_minus_c: String,
    eps: f64,
    /// "exact" (at `eps`) or "leading" (the limit eps -> 0; `eps` is then 0).
    order: &'static str,
    criterion: String,
    intervals: Vec<StabilityInterval>,
    paper: Option<Vec<(f64, f64)>>,
}

fn run_stability(a: &StabilityArgs) -> Result<()> {
    let system: System = a.system.parse().map_err(usage)?;
    let ps = parse_list("p", &a.p)?;
    let sign = match a.sign_a_minus_c.trim() {
        "+" | "plus" => SignAC::Plus,
        "-" | "minus" => SignAC::Minus,
        other => bail!("--sign-a-minus-c: expected + or -, got {other:?}"),
    };
    let leading = match (a.order, a.eps) {
        (OrderArg::Leading, Some(e)) if e != 0.0 => {
            bail!("--eps {e} and --order leading exclude each other: the leading order is the limit eps -> 0")
        }
        (OrderArg::Leading, _) | (OrderArg::Exact, Some(0.0)) => true,
        (OrderArg::Exact, _) => false,
    };
    let eps_abs = if leading { 0.0 } else { a.eps.unwrap_or(0.01) };
    if !(leading || eps_abs > 0.0 && eps_abs <= 0.5) {
        bail!("--eps: |A - C|/A must be in (0, 0.5] (or 0 for the limit), got {eps_abs}");
    }
    let step_ok = a.step > 0.0 && a.step <= 10.0;
    let tol_ok = a.tol > 0.0 && a.tol < a.step;
    if !(step_ok && tol_ok) {
        bail!("--step must be in (0, 10] and --tol in (0, step)");
    }
    let criterion = match a.criterion {
        CriterionArg::Exact => Criterion::Exact,
        CriterionArg::Paper => Criterion::Paper32,
        CriterionArg::Lyapunov => Criterion::Lyapunov,
    };
    let opt = IntervalOptions {
        step_deg: a.step,
        tol_deg: a.tol,
        criterion,
    };
    if leading && criterion == Criterion::Lyapunov {
        bail!("--criterion lyapunov has no leading-order form: use --criterion exact or paper with --order leading");
    }
    let eps = sign.sign() * eps_abs;
    if let Some(list) = &a.i {
        let is = parse_list("I", list)?;
        if leading {
            return run_points_leading(a, system, &ps, &is, sign);
        }
        return run_points(a, system, &ps, &is, eps);
    }
    let intervals_of = |p: f64| -> Result<Vec<StabilityInterval>> {
        if leading {
            stability_intervals_leading(system, p, sign, &opt).map_err(usage)
        } else {
            Ok(stability_intervals(system, p, eps, &opt))
        }
    };
    let mut rows = Vec::new();
    for &p in &ps {
        let iv = intervals_of(p)?;
        let paper = PAPER_INTERVALS
            .iter()
            .find(|e| e.system == system.name() && e.p == p && e.sign == sign)
            .map(|e| e.intervals.to_vec());
        rows.push(StabilityRow {
            system: system.name().into(),
            p,
            sign_a_minus_c: if sign == SignAC::Plus { "+" } else { "-" }.into(),
            eps,
            order: if leading { "leading" } else { "exact" },
            criterion: format!("{criterion:?}"),
            intervals: iv,
            paper,
        });
    }
    if a.format == StabFormat::Json {
        println!(
            "{}",
            serde_json::to_string_pretty(&rows).map_err(|e| CliError::Internal(e.to_string()))?
        );
    } else {
        for r in &rows {
            let eps_text = if leading {
                "0 (the limit eps -> 0: leading order)".to_string()
            } else {
                r.eps.to_string()
            };
            println!(
                "system {} p = {} sign(A-C) = {} eps = {} criterion = {}",
                r.system, r.p, r.sign_a_minus_c, eps_text, r.criterion
            );
            if r.intervals.is_empty() {
                println!("  no stability interval found on the grid");
            }
            for iv in &r.intervals {
                println!("  {} .. {}", end_text(&iv.from), end_text(&iv.to));
            }
            match &r.paper {
                Some(list) => {
                    let s: Vec<String> = list
                        .iter()
                        .map(|(a, b)| format!("{} .. {}", deg_min(*a), deg_min(*b)))
                        .collect();
                    println!("  paper: {}", s.join(", "));
                }
                None => println!("  paper: no interval printed (unstable)"),
            }
        }
    }
    if let Some(dir) = &a.plot {
        let stem = if leading {
            resultant_toolkit::plot::magnetic::plot_stability_leading(dir, system, &ps, sign, &opt)
        } else {
            resultant_toolkit::plot::magnetic::plot_stability(dir, system, &ps, eps, &opt)
        }
        .map_err(|e| CliError::Internal(format!("plot: {e}")))?;
        eprintln!("wrote {}.png and .svg", stem.display());
    }
    Ok(())
}

fn end_text(e: &End) -> String {
    match e {
        End::Certified {
            lo,
            hi,
            resolved,
            reason,
        } => {
            let flag = if *resolved {
                String::new()
            } else {
                format!(
                    " (undecided zone: {})",
                    reason.unwrap_or("undecided points")
                )
            };
            format!("[{lo:.9}, {hi:.9}]{flag} ({})", deg_min(0.5 * (lo + hi)))
        }
        End::GridEdge { at } => format!("grid edge {at}"),
    }
}

#[derive(Serialize)]
struct PointRow {
    system: String,
    p: f64,
    #[serde(rename = "I_deg")]
    i_deg: f64,
    eps: f64,
    delta1: Option<f64>,
    delta4: Option<f64>,
    /// "stable" / "unstable" / "undecided" (linear, certified).
    linear: String,
    linear_reason: Option<String>,
    /// "double" or "256-bit" (the precision that decided the linear verdict) or "polar chart".
    precision: String,
    condition_3_2: Option<bool>,
    lyapunov: Option<String>,
    lyapunov_reason: Option<String>,
    error: Option<String>,
}

impl PointRow {
    /// A row with nothing decided yet.
    fn undecided(system: System, p: f64, i_deg: f64, eps: f64, precision: &str) -> PointRow {
        PointRow {
            system: system.name().into(),
            p,
            i_deg,
            eps,
            delta1: None,
            delta4: None,
            linear: "undecided".into(),
            linear_reason: None,
            precision: precision.into(),
            condition_3_2: None,
            lyapunov: None,
            lyapunov_reason: None,
            error: None,
        }
    }
}

fn lyapunov_reason(v: &LyapunovVerdict) -> String {
    match v {
        LyapunovVerdict::Stable(s)
        | LyapunovVerdict::NotDecided(s)
        | LyapunovVerdict::Undecided(s) => (*s).into(),
    }
}

fn verdict_reason(v: &Verdict) -> Option<String> {
    match v {
        Verdict::Stable => None,
        Verdict::Unstable(r) | Verdict::Undecided(r) => Some((*r).into()),
    }
}

/// `--I` with `--order leading`: the verdict in the limit at each inclination.
fn run_points_leading(
    a: &StabilityArgs,
    system: System,
    ps: &[f64],
    is: &[f64],
    sign: SignAC,
) -> Result<()> {
    if is.contains(&90.0) {
        bail!("--I 90 (the polar chart) has no leading-order mode: use --order exact with --eps");
    }
    let mut rows = Vec::new();
    for &p in ps {
        for &i in is {
            let mut row = PointRow::undecided(system, p, i, 0.0, "leading order");
            row.lyapunov_reason = Some("not computed at leading order".into());
            match leading_order_regime(system, i, p)
                .and_then(|r| leading_characteristic(system, i, p, sign).map(|lc| (r, lc)))
            {
                Ok((r, lc)) => {
                    row.delta1 = Some(r.delta1().mid());
                    row.delta4 = Some(r.delta4().mid());
                    row.linear = lc.verdict.label().into();
                    row.linear_reason = verdict_reason(&lc.verdict);
                    row.condition_3_2 = lc.condition_3_2;
                }
                Err(e) => row.error = Some(e.to_string()),
            }
            rows.push(row);
        }
    }
    print_points(a, &rows)
}

fn run_points(a: &StabilityArgs, system: System, ps: &[f64], is: &[f64], eps: f64) -> Result<()> {
    let mut rows = Vec::new();
    for &p in ps {
        for &i in is {
            let mut row = PointRow::undecided(system, p, i, eps, "double");
            if i == 90.0 {
                let (Some(d1), Some(d4)) = (a.delta1, a.delta4) else {
                    bail!("--I 90 (polar orbit) needs --delta1 and --delta4 (the regime exists for any)");
                };
                row.precision = "polar chart".into();
                row.delta1 = Some(d1);
                row.delta4 = Some(d4);
                match polar_regime(system, p, d1, d4, eps)
                    .and_then(|r| polar_characteristic(&r).map(|pc| (pc, polar_lyapunov(&r))))
                {
                    Ok((pc, l)) => {
                        row.linear = pc.verdict.label().into();
                        row.linear_reason = verdict_reason(&pc.verdict);
                        row.condition_3_2 = pc.condition_3_2;
                        row.lyapunov = Some(l.verdict.label().into());
                        row.lyapunov_reason = Some(lyapunov_reason(&l.verdict));
                    }
                    Err(e) => row.error = Some(e.to_string()),
                }
                rows.push(row);
                continue;
            }
            match regime(system, i, p, eps) {
                Ok(r) => {
                    row.delta1 = Some(r.delta1().mid());
                    row.delta4 = Some(r.delta4().mid());
                    if let Ok(cp) = characteristic(&r) {
                        row.linear = cp.verdict.label().into();
                        row.linear_reason = verdict_reason(&cp.verdict);
                        row.condition_3_2 = cp.condition_3_2;
                    }
                    if row.linear == "undecided" {
                        if let Ok(pc) = precise_characteristic(system, i, p, eps) {
                            row.precision = "256-bit".into();
                            row.linear = pc.verdict.label().into();
                            row.linear_reason = verdict_reason(&pc.verdict);
                            row.condition_3_2 = pc.condition_3_2;
                        }
                    }
                    match lyapunov(&r) {
                        Ok(l) => {
                            row.lyapunov = Some(l.verdict.label().into());
                            row.lyapunov_reason = Some(lyapunov_reason(&l.verdict));
                        }
                        Err(e) => row.lyapunov_reason = Some(e.to_string()),
                    }
                }
                Err(e) => row.error = Some(e.to_string()),
            }
            rows.push(row);
        }
    }
    print_points(a, &rows)
}

fn print_points(a: &StabilityArgs, rows: &[PointRow]) -> Result<()> {
    if a.format == StabFormat::Json {
        println!(
            "{}",
            serde_json::to_string_pretty(rows).map_err(|e| CliError::Internal(e.to_string()))?
        );
    } else {
        for r in rows {
            let f = |x: Option<f64>| x.map(|v| format!("{v:.12}")).unwrap_or("-".into());
            println!(
                "system {} p = {} I = {} eps = {}: delta1 = {}, delta4 = {}",
                r.system,
                r.p,
                r.i_deg,
                r.eps,
                f(r.delta1),
                f(r.delta4)
            );
            if let Some(e) = &r.error {
                println!("  no regime: {e}");
                continue;
            }
            println!(
                "  linear: {} ({}){}",
                r.linear,
                r.precision,
                r.linear_reason
                    .as_ref()
                    .map(|s| format!(": {s}"))
                    .unwrap_or_default()
            );
            println!("  (3.2): {:?}", r.condition_3_2);
            if let Some(l) = &r.lyapunov {
                println!(
                    "  Lyapunov: {l}: {}",
                    r.lyapunov_reason.clone().unwrap_or_default()
                );
            }
        }
    }
    Ok(())
}

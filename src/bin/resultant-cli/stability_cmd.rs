//! `resultant-cli stability`: the certified stability of every orientation of one case and the
//! k.beta ranges of each verdict; `plot stability`: the k.beta axis of each orientation coloured
//! by verdict.

use crate::gyrostat_cmd::CaseArgs;
use crate::{usage, CliError, OutputFormat};
use clap::Args;
use resultant_toolkit::exact::{parse_number, Rational};
use resultant_toolkit::gyrostat::stability::{
    stability_reports, StabilityCommandReport, StabilityReport, VerdictKind,
};
use resultant_toolkit::gyrostat::{Orientation, Problem, SolveOptions};
use resultant_toolkit::plot::stability::{StabilityPiece, StabilityRow, StabilityStrips};
use std::path::PathBuf;

/// Arguments of `stability`.
#[derive(Args, Debug)]
pub struct StabilityArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// The free component k.beta of the gyrostatic moment at which the verdict is given.
    #[arg(long = "k-beta", default_value = "0", allow_hyphen_values = true)]
    pub k_beta: String,
    /// Significant digits of every printed value.
    #[arg(long, default_value_t = 12)]
    pub digits: usize,
    /// Output format (text or json).
    #[arg(long, value_enum, default_value_t = OutputFormat::Text)]
    pub format: OutputFormat,
}

/// Arguments of `plot stability`.
#[derive(Args, Debug, Clone)]
pub struct PlotStabilityArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Image to write: .png or .svg.
    pub output: PathBuf,
    /// The k.beta to mark on every axis.
    #[arg(long = "k-beta", default_value = "0", allow_hyphen_values = true)]
    pub k_beta: String,
    /// Title (default: names the case).
    #[arg(long)]
    pub title: Option<String>,
    /// Image width in pixels.
    #[arg(long, default_value_t = 1200)]
    pub width: u32,
    /// Image height in pixels (default: from the number of orientations).
    #[arg(long)]
    pub height: Option<u32>,
}

use resultant_toolkit::gyrostat::stability::algebraic_string;

pub(crate) fn parse_k_beta(s: &str) -> Result<Rational, CliError> {
    parse_number(s.trim()).map_err(|e| usage(format!("--k-beta \"{s}\": {e}")))
}

fn reports(
    p: &Problem,
    k_beta: &Rational,
    digits: usize,
) -> Result<(Vec<(Orientation, StabilityReport)>, bool), CliError> {
    let (list, continuum) = p.orientations(&SolveOptions::for_digits(digits.max(20)));
    // all orientations at once: those in one number field share the norms
    let reports = stability_reports(p, &list, k_beta, digits);
    let mut out = Vec::new();
    for (o, r) in list.into_iter().zip(reports) {
        out.push((o, r.map_err(usage)?));
    }
    Ok((out, continuum))
}

/// Runs `stability`.
pub fn run_stability(args: &StabilityArgs) -> Result<(), CliError> {
    if args.digits == 0 || args.digits > 1000 {
        return Err(usage(format!(
            "--digits must be between 1 and 1000, got {}",
            args.digits
        )));
    }
    if args.format == OutputFormat::Latex {
        return Err(usage(
            "--format latex is not available for stability; use text or json",
        ));
    }
    let (p, axes) = args.case.problem_and_axes()?;
    // the verdicts, the eigenvalues of C and the k.beta ranges do not depend on the body axes
    if let Some(note) = axes.as_ref().and_then(|a| a.note()) {
        eprintln!("note: {note}");
    }
    let k_beta = parse_k_beta(&args.k_beta)?;
    let (list, continuum) = reports(&p, &k_beta, args.digits)?;
    let d = args.digits;
    if args.format == OutputFormat::Json {
        let v = StabilityCommandReport::new(&k_beta, continuum, &list, d);
        println!(
            "{}",
            serde_json::to_string_pretty(&v).map_err(|e| CliError::Internal(e.to_string()))?
        );
        return Ok(());
    }
    println!(
        "Stability of {} orientation(s) at k.beta = {} (certified; ranges are open intervals of k.beta)",
        list.len(),
        resultant_toolkit::exact::format_significant(&k_beta, d)
    );
    if continuum {
        println!("Note: a circle of equilibria is a continuum; only the isolated orientations are analysed.");
    }
    for (i, (o, r)) in list.iter().enumerate() {
        let j = r.to_json(d);
        println!();
        println!(
            "orientation {} ({}, realises {})",
            i + 1,
            o.branch.describe(),
            o.realises.as_str()
        );
        println!(
            "  verdict: {} -- {}",
            r.verdict.kind.as_str(),
            r.verdict.reason
        );
        let strs = |v: &serde_json::Value| -> Vec<String> {
            v.as_array()
                .map(|a| a.iter().map(|x| x.to_string().replace('"', "")).collect())
                .unwrap_or_default()
        };
        println!(
            "  eigenvalues of C: {}",
            strs(&j["C_eigenvalues"]).join(", ")
        );
        let mus: Vec<String> = j["mu"]
            .as_array()
            .map(|a| {
                a.iter()
                    .map(|z| {
                        let re = z[0].as_str().unwrap_or("?");
                        let im = z[1].as_str().unwrap_or("?");
                        if im == "0" {
                            re.to_string()
                        } else if let Some(m) = im.strip_prefix('-') {
                            format!("{re} - {m} i")
                        } else {
                            format!("{re} + {im} i")
                        }
                    })
                    .collect()
            })
            .unwrap_or_default();
        println!("  roots mu = lambda^2 of P: {}", mus.join(", "));
        println!("  k.beta ranges:");
        for piece in &r.ranges.pieces {
            let lo = piece
                .lo
                .as_ref()
                .map_or("-inf".to_string(), |e| algebraic_string(&e.value, d));
            let hi = piece
                .hi
                .as_ref()
                .map_or("inf".to_string(), |e| algebraic_string(&e.value, d));
            println!("    ({lo}, {hi}): {}", piece.kind.as_str());
        }
        let ends = r.ranges.ends();
        if !ends.is_empty() {
            println!("  range ends (each a real root of a polynomial over Q in k.beta; --format json gives it):");
            for e in ends {
                println!(
                    "    {}: root of a polynomial of degree {} (the norm of {}){}",
                    algebraic_string(&e.value, d),
                    e.polynomial().degree().unwrap_or(0),
                    e.source.as_str(),
                    if e.verdict_changes {
                        ""
                    } else {
                        "; the same verdict on both sides, but the end is not proved an ordinary point (det C or the discriminant may vanish there)"
                    }
                );
            }
        }
    }
    Ok(())
}

/// Runs `plot stability`.
pub fn run_plot_stability(args: &PlotStabilityArgs) -> Result<(), CliError> {
    let (p, axes) = args.case.problem_and_axes()?;
    // the verdicts, the eigenvalues of C and the k.beta ranges do not depend on the body axes
    if let Some(note) = axes.as_ref().and_then(|a| a.note()) {
        eprintln!("note: {note}");
    }
    let k_beta = parse_k_beta(&args.k_beta)?;
    let (list, _) = reports(&p, &k_beta, 8)?;
    if list.is_empty() {
        return Err(usage(
            "this case has no isolated orientation: nothing to plot",
        ));
    }
    let f = |r: &Rational| resultant_toolkit::exact::rational_to_f64_nearest(r);
    let rows: Vec<StabilityRow> = list
        .iter()
        .enumerate()
        .map(|(i, (o, r))| StabilityRow {
            label: format!("#{} ({})", i + 1, o.realises.as_str()),
            pieces: r
                .ranges
                .pieces
                .iter()
                .map(|pc| StabilityPiece {
                    lo: pc.lo.as_ref().map(|e| e.value.to_f64()),
                    hi: pc.hi.as_ref().map(|e| e.value.to_f64()),
                    verdict: match pc.kind {
                        VerdictKind::Lyapunov => "lyapunov",
                        VerdictKind::Gyroscopic => "gyroscopic",
                        VerdictKind::Unstable => "unstable",
                        VerdictKind::Undecided => "undecided",
                    },
                })
                .collect(),
        })
        .collect();
    let title = args.title.clone().unwrap_or_else(|| {
        format!(
            "Stability vs k.beta: J = {}, a = {}, b = {}",
            args.case.j.clone().unwrap_or_default(),
            args.case.a.clone().unwrap_or_default(),
            args.case.b.clone().unwrap_or_default()
        )
    });
    let n = rows.len() as u32;
    let strips = StabilityStrips {
        title,
        rows,
        marker: Some(f(&k_beta)),
        size: (args.width, args.height.unwrap_or(180 + 70 * n)),
    };
    strips.write(&args.output).map_err(|e| match e {
        resultant_toolkit::plot::PlotError::Format { .. } => usage(e),
        other => CliError::Internal(other.to_string()),
    })?;
    eprintln!(
        "plot stability: {} orientation(s) -> {}",
        list.len(),
        args.output.display()
    );
    Ok(())
}

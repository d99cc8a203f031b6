//! `resultant-cli rotation`: the averaged evolution of paper 002 (fast rotation with drag).
//!
//! Prints chi, N (exact rationals and decimals), T(0) and, per output time, the state
//! `{tau, G, T, k2, delta, lambda}` as JSON or CSV; `--plot DIR` writes the figures.

use crate::CliError;
use clap::{Args, ValueEnum};
use resultant_toolkit::exact::{parse_number, rational_to_f64_nearest, Rational};
use resultant_toolkit::plot::rotation::plot_rotation;
use resultant_toolkit::rotation::{
    chi_n_exact, evolve, t_from_k2_exact, Evolution, EvolveOptions, Initial, Method, ModelStop,
    NuMode, Satellite, StopReason,
};
use serde_json::json;
use std::path::{Path, PathBuf};

/// Input checks of this subcommand: the message of a usage error (exit 2).
type Result<T> = std::result::Result<T, String>;

/// How the true anomaly enters.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum NuModeArg {
    /// Averaged over nu (consistent first approximation; delta constant).
    Averaged,
    /// nu = nu0 + tau/eps (needs --eps, optional --nu0).
    Fast,
    /// nu frozen at nu0 (the paper's figures).
    Frozen,
}

/// Output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FormatArg {
    /// One JSON document.
    Json,
    /// CSV with `#` comment lines for chi, N, T(0).
    Csv,
}

/// Integrator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// Implicit Adams-Moulton, Newton corrector (default; as in the paper).
    Adams,
    /// Adams-Bashforth-Moulton PECE.
    Pece,
    /// Explicit Runge-Kutta DOP853.
    Dop853,
}

/// Arguments of `resultant-cli rotation`.
#[derive(Debug, Args)]
pub struct RotationArgs {
    /// Paper preset (default: none, every value from the flags): 1 (I = 2.322, 1.31, 1.425;
    /// chi < -3) or 2 (I = 0.919, 5.228, 1.666; chi > 0),
    /// both with A = 3.2, 2.6, 1.67, G = 1, k2 = 0.99, delta = lambda = pi/4. Explicit flags override.
    #[arg(long, value_parser = clap::value_parser!(u8).range(1..=2))]
    pub case: Option<u8>,
    /// Principal moments of inertia A1 > A2 > A3 > 0 (exact numbers: 3.2, 16/5, 1e-1). Required
    /// unless --case gives them (3.2, 2.6, 1.67).
    #[arg(long = "A", value_delimiter = ',')]
    pub a: Option<Vec<String>>,
    /// Drag coefficients: I11,I22,I33 (diagonal) or 9 values of the full matrix row by row (the
    /// averaged model uses the diagonal only: the off-diagonal terms average out). Required unless
    /// --case gives them.
    #[arg(long, value_delimiter = ',')]
    pub drag: Option<Vec<String>>,
    /// k^2(0) in [0, 1]. Required unless --case (then 0.99).
    #[arg(long)]
    pub k2: Option<String>,
    /// G(0) > 0. Required unless --case (then 1).
    #[arg(long = "G")]
    pub g: Option<String>,
    /// delta(0), radians (angle of G from the orbit normal). Required unless --case (then pi/4).
    #[arg(long, allow_hyphen_values = true)]
    pub delta: Option<String>,
    /// lambda(0), radians (azimuth of G about the orbit normal). Required unless --case (then
    /// pi/4).
    #[arg(long, allow_hyphen_values = true)]
    pub lambda: Option<String>,
    /// How the true anomaly nu enters.
    #[arg(long, value_enum, default_value_t = NuModeArg::Averaged)]
    pub nu_mode: NuModeArg,
    /// eps = omega0/omega > 0: required with --nu-mode fast, ignored otherwise (no default).
    #[arg(long)]
    pub eps: Option<f64>,
    /// nu0, the true anomaly at tau = 0 (radians), for --nu-mode fast or frozen; ignored with
    /// averaged.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub nu0: f64,
    /// Output slow times tau: finite, >= 0, non-decreasing. The run stops early, and says so
    /// with the last valid time, where the model stops applying (G or T decayed to atol,
    /// k^2 at the separatrix or out of [0, 1], step-size collapse).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "0,0.5,1,2,5",
        allow_hyphen_values = true
    )]
    pub tau: Vec<f64>,
    /// Output format. Unlike `solve` (text by default), the default here is JSON: the answer is
    /// a table of numbers, meant for a program; `csv` gives the same table for a spreadsheet.
    #[arg(long, value_enum, default_value_t = FormatArg::Json)]
    pub format: FormatArg,
    /// Integrator (all three with the same error control; they cross-check each other).
    #[arg(long, value_enum, default_value_t = MethodArg::Adams)]
    pub method: MethodArg,
    /// Relative tolerance of the integrator, in [1e-15, 0.1]; the absolute tolerance is
    /// atol = rtol/100.
    #[arg(long, default_value_t = 1e-10, allow_hyphen_values = true)]
    pub rtol: f64,
    /// Write G, T, k^2 against tau and the hodograph (3 projections + 3D) as PNG and SVG into
    /// this directory (created if missing; default: no figures).
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

struct Prepared {
    a_q: [Rational; 3],
    diag_q: [Rational; 3],
    g_q: Rational,
    k2_q: Rational,
    sat: Satellite,
    init: Initial,
    opts: EvolveOptions,
}

fn parse_q(field: &str, s: &str) -> Result<Rational> {
    parse_number(s.trim()).map_err(|e| format!("--{field}: {e}"))
}

fn prepare(args: &RotationArgs) -> Result<Prepared> {
    let (pa, pd): (&[&str], &[&str]) = match args.case {
        Some(1) => (&["3.2", "2.6", "1.67"], &["2.322", "1.31", "1.425"]),
        Some(2) => (&["3.2", "2.6", "1.67"], &["0.919", "5.228", "1.666"]),
        _ => (&[], &[]),
    };
    let preset = args.case.is_some();
    let a_s: Vec<String> = match (&args.a, preset) {
        (Some(v), _) => v.clone(),
        (None, true) => pa.iter().map(|s| s.to_string()).collect(),
        (None, false) => return Err("--A is required (or use --case 1|2)".to_string()),
    };
    let d_s: Vec<String> = match (&args.drag, preset) {
        (Some(v), _) => v.clone(),
        (None, true) => pd.iter().map(|s| s.to_string()).collect(),
        (None, false) => return Err("--drag is required (or use --case 1|2)".to_string()),
    };
    if a_s.len() != 3 {
        return Err(format!(
            "--A: expected 3 comma-separated values, got {}",
            a_s.len()
        ));
    }
    let a_q: Vec<Rational> = a_s.iter().map(|s| parse_q("A", s)).collect::<Result<_>>()?;
    let d_q: Vec<Rational> = d_s
        .iter()
        .map(|s| parse_q("drag", s))
        .collect::<Result<_>>()?;
    let mut drag = [[0.0; 3]; 3];
    let diag_q: [Rational; 3] = match d_q.len() {
        3 => {
            for i in 0..3 {
                drag[i][i] = rational_to_f64_nearest(&d_q[i]);
            }
            [d_q[0].clone(), d_q[1].clone(), d_q[2].clone()]
        }
        9 => {
            for i in 0..3 {
                for j in 0..3 {
                    drag[i][j] = rational_to_f64_nearest(&d_q[3 * i + j]);
                }
            }
            [d_q[0].clone(), d_q[4].clone(), d_q[8].clone()]
        }
        n => {
            return Err(format!(
                "--drag: expected 3 (diagonal) or 9 (matrix) values, got {n}"
            ))
        }
    };
    let a_f: Vec<f64> = a_q.iter().map(rational_to_f64_nearest).collect();
    let sat = Satellite {
        a1: a_f[0],
        a2: a_f[1],
        a3: a_f[2],
        drag,
    };
    sat.validate().map_err(|e| format!("{e}"))?;
    let pi4 = std::f64::consts::FRAC_PI_4;
    let get = |field: &str, v: &Option<String>, default: Option<&str>| -> Result<Rational> {
        match (v, default, preset) {
            (Some(s), _, _) => parse_q(field, s),
            (None, Some(d), true) => parse_q(field, d),
            (None, _, _) => Err(format!("--{field} is required (or use --case 1|2)")),
        }
    };
    let g_q = get("G", &args.g, Some("1"))?;
    let k2_q = get("k2", &args.k2, Some("0.99"))?;
    let angle = |field: &str, v: &Option<String>| -> Result<f64> {
        match v {
            Some(s) => Ok(rational_to_f64_nearest(&parse_q(field, s)?)),
            None if preset => Ok(pi4),
            None => Err(format!("--{field} is required (or use --case 1|2)")),
        }
    };
    let init = Initial {
        g: rational_to_f64_nearest(&g_q),
        k2: rational_to_f64_nearest(&k2_q),
        delta: angle("delta", &args.delta)?,
        lambda: angle("lambda", &args.lambda)?,
    };
    let nu_mode = match args.nu_mode {
        NuModeArg::Averaged => NuMode::Averaged,
        NuModeArg::Frozen => NuMode::Frozen { nu0: args.nu0 },
        NuModeArg::Fast => NuMode::Fast {
            eps: args
                .eps
                .ok_or_else(|| "--eps is required with --nu-mode fast".to_string())?,
            nu0: args.nu0,
        },
    };
    check_taus(&args.tau)?;
    if !(args.rtol.is_finite() && (1e-15..=0.1).contains(&args.rtol)) {
        return Err(format!(
            "--rtol: must be a number in [1e-15, 0.1] (the absolute tolerance is rtol/100), got {}",
            args.rtol
        ));
    }
    let method = match args.method {
        MethodArg::Adams => Method::AdamsNewton,
        MethodArg::Pece => Method::AdamsPece,
        MethodArg::Dop853 => Method::Dop853,
    };
    let opts = EvolveOptions {
        nu_mode,
        method,
        rtol: args.rtol,
        atol: args.rtol * 1e-2,
    };
    Ok(Prepared {
        a_q: [a_q[0].clone(), a_q[1].clone(), a_q[2].clone()],
        diag_q,
        g_q,
        k2_q,
        sat,
        init,
        opts,
    })
}

/// `--tau`: finite, `>= 0`, non-decreasing.
fn check_taus(taus: &[f64]) -> Result<()> {
    if taus.is_empty() {
        return Err("--tau: give at least one output time".to_string());
    }
    for (i, &t) in taus.iter().enumerate() {
        if !(t.is_finite() && t >= 0.0) {
            return Err(format!(
                "--tau: output times must be finite and >= 0; entry {} is {t}",
                i + 1
            ));
        }
        if i > 0 && t < taus[i - 1] {
            return Err(format!(
                "--tau: output times must be non-decreasing; entry {} ({t}) is below entry {} ({})",
                i + 1,
                i,
                taus[i - 1]
            ));
        }
    }
    Ok(())
}

fn exact_json(q: &Option<Rational>) -> serde_json::Value {
    match q {
        Some(q) => json!({ "exact": q.to_string(), "value": rational_to_f64_nearest(q) }),
        None => json!(null),
    }
}

/// Runs the subcommand: input problems are [`CliError::Usage`] (exit 2), failures of the
/// integrator or of the figures [`CliError::Internal`] (exit 1).
pub fn run(args: RotationArgs) -> std::result::Result<(), CliError> {
    let args = &args;
    let p = prepare(args).map_err(CliError::Usage)?;
    let ex = chi_n_exact(&p.a_q, &p.diag_q);
    let t0_q = t_from_k2_exact(&p.a_q, &p.g_q, &p.k2_q);
    let ev = evolve(&p.sat, &p.init, &args.tau, &p.opts).map_err(|e| {
        use resultant_toolkit::rotation::RotationError as E;
        match e {
            E::Ode(_) => CliError::Internal(e.to_string()),
            _ => CliError::Usage(e.to_string()),
        }
    })?;
    let mode = match p.opts.nu_mode {
        NuMode::Averaged => json!({"mode": "averaged"}),
        NuMode::Fast { eps, nu0 } => json!({"mode": "fast", "eps": eps, "nu0": nu0}),
        NuMode::Frozen { nu0 } => json!({"mode": "frozen", "nu0": nu0}),
    };
    match args.format {
        FormatArg::Json => {
            let doc = json!({
                "A": [p.sat.a1, p.sat.a2, p.sat.a3],
                "drag": p.sat.drag,
                "chi": exact_json(&ex.chi),
                "N": exact_json(&ex.n),
                "T0": exact_json(&t0_q),
                "nu_mode": mode,
                "method": format!("{:?}", p.opts.method),
                "rtol": p.opts.rtol,
                "samples": ev.samples,
                "stop": ev.stop.as_ref().map(stop_json),
            });
            println!(
                "{}",
                serde_json::to_string_pretty(&doc)
                    .map_err(|e| CliError::Internal(e.to_string()))?
            );
        }
        FormatArg::Csv => {
            let show = |q: &Option<Rational>| match q {
                Some(q) => format!("{} = {:.15e}", q, rational_to_f64_nearest(q)),
                None => "undefined (I33 A1 = I11 A3)".to_string(),
            };
            println!("# chi = {}", show(&ex.chi));
            println!("# N = {}", show(&ex.n));
            println!("# T0 = {}", show(&t0_q));
            println!("# nu_mode = {mode}");
            if let Some(st) = &ev.stop {
                println!("# stopped: {}", stop_sentence(st));
            }
            println!("tau,G,T,k2,delta,lambda");
            for s in &ev.samples {
                println!(
                    "{},{:.17e},{:.17e},{:.17e},{:.17e},{:.17e}",
                    s.tau, s.g, s.t, s.k2, s.delta, s.lambda
                );
            }
        }
    }
    if let Some(st) = &ev.stop {
        eprintln!("note: stopped: {}", stop_sentence(st));
    }
    if let Some(dir) = &args.plot {
        plot_all(&p, &ev, args, dir)?;
    }
    Ok(())
}

fn stop_sentence(st: &ModelStop) -> String {
    let mut s = format!(
        "{}; last valid tau = {} (invalid by tau = {}); no sample after it",
        st.reason.explain(),
        st.last_valid_tau,
        st.first_invalid_tau
    );
    if let Some(d) = &st.detail {
        s.push_str(&format!(" ({d})"));
    }
    if matches!(
        st.reason,
        StopReason::GReachedZero | StopReason::TReachedZero
    ) {
        s.push_str("; a smaller --rtol (atol = rtol/100) resolves smaller G and T");
    }
    s
}

fn stop_json(st: &ModelStop) -> serde_json::Value {
    json!({
        "reason": st.reason,
        "message": stop_sentence(st),
        "last_valid_tau": st.last_valid_tau,
        "first_invalid_tau": st.first_invalid_tau,
        "last_valid": st.last_valid,
    })
}

/// The figures of `--plot DIR`: the evolution again on a fine grid (for smooth curves) up to
/// the last output time (or the last valid time of a stopped run), drawn by
/// [`plot_rotation`] with the output times marked.
fn plot_all(
    p: &Prepared,
    ev: &Evolution,
    args: &RotationArgs,
    dir: &Path,
) -> std::result::Result<(), CliError> {
    std::fs::create_dir_all(dir)
        .map_err(|e| CliError::Internal(format!("creating {}: {e}", dir.display())))?;
    let tmax = match &ev.stop {
        Some(st) => st.last_valid_tau,
        None => args.tau.iter().copied().fold(0.0f64, f64::max),
    };
    if tmax <= 0.0 {
        return Err(CliError::Internal(
            "--plot needs a positive output time in --tau".into(),
        ));
    }
    // a fine grid for smooth curves
    let n = 600;
    let grid: Vec<f64> = (0..=n).map(|i| tmax * i as f64 / n as f64).collect();
    let fine =
        evolve(&p.sat, &p.init, &grid, &p.opts).map_err(|e| CliError::Internal(e.to_string()))?;
    plot_rotation(dir, &fine.samples, &ev.samples, ev.chi, &p.opts.nu_mode)
        .map_err(|e| CliError::Internal(e.to_string()))?;
    eprintln!(
        "wrote {0}/rotation_evolution.{{png,svg}} and {0}/rotation_hodograph.{{png,svg}}",
        dir.display()
    );
    Ok(())
}

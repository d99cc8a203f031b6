//! The gyrostat subcommands: `example`, `count`, `solve`, `resultant`.

use crate::{usage, CliError, OutputFormat};
use clap::Args;
use resultant_toolkit::exact::{
    certified_significant, format_significant, parse_number, Rational, RationalInterval,
};
use resultant_toolkit::gyrostat::batch_line::check_number_sizes;
use resultant_toolkit::gyrostat::{
    Branch, Circle, InputOptions, Moments, Number, Orientation, Problem, RootKind, SolveOptions,
    SymbolicSystem, UnitStatus,
};
use resultant_toolkit::poly::MPoly;
use resultant_toolkit::roots::{Bound, Interval as RootInterval};
use serde_json::{json, Value};

/// The three vectors of a single case.
#[derive(Args, Debug, Clone)]
pub struct CaseArgs {
    /// Principal moments J1,J2,J3 with 0 < J1 < J2 < J3 (integers, fractions like 3/7, decimals).
    #[arg(allow_hyphen_values = true, long = "J", value_name = "J1,J2,J3")]
    pub j: Option<String>,
    /// Body-fixed unit vector a = a1,a2,a3.
    #[arg(allow_hyphen_values = true, long = "a", value_name = "a1,a2,a3")]
    pub a: Option<String>,
    /// Orbital-frame unit vector b = a_alpha,a_beta,a_gamma.
    #[arg(
        allow_hyphen_values = true,
        long = "b",
        value_name = "a_alpha,a_beta,a_gamma"
    )]
    pub b: Option<String>,
    /// Replace a vector that is not exactly unit by a nearby exact rational unit vector.
    #[arg(long)]
    pub normalize: bool,
}

/// Splits `--field x,y,z` into three user numbers (usage error unless exactly three).
pub fn split3(field: &str, s: &str) -> Result<[Number; 3], CliError> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 3 {
        return Err(CliError::Usage(format!(
            "--{field} needs three comma-separated numbers, got {} in \"{s}\"",
            parts.len()
        )));
    }
    Ok([0, 1, 2].map(|i| Number::Text(parts[i].trim().to_string())))
}

impl CaseArgs {
    pub fn problem(&self) -> Result<Problem, CliError> {
        let need = |v: &Option<String>, name: &str| -> Result<String, CliError> {
            v.clone().ok_or_else(|| {
                CliError::Usage(format!("missing --{name}: a case needs --J, --a and --b"))
            })
        };
        // the same size limit as batch lines: a 10,000-digit input would run for hours
        let sized = |field: &str, v: [Number; 3]| -> Result<[Number; 3], CliError> {
            check_number_sizes(&v).map_err(|m| CliError::Usage(format!("--{field} {m}")))?;
            Ok(v)
        };
        Problem::from_numbers(
            sized("J", split3("J", &need(&self.j, "J")?)?)?,
            sized("a", split3("a", &need(&self.a, "a")?)?)?,
            sized("b", split3("b", &need(&self.b, "b")?)?)?,
            InputOptions {
                normalize: self.normalize,
            },
        )
        .map_err(|e| CliError::Usage(e.to_string()))
    }
}

/// Orientations with every printed value certified to `digits` significant digits where the
/// enclosures allow it (the root enclosures are refined up to three times to get there).
pub fn certified_orientations(
    p: &Problem,
    digits: usize,
    k_beta: &Rational,
) -> (Vec<Orientation>, bool) {
    let mut opts = SolveOptions::for_digits(digits);
    opts.k_beta = k_beta.clone();
    let mut last = p.orientations(&opts);
    for _ in 0..3 {
        if last.0.iter().all(|o| all_decided(o, digits)) {
            break;
        }
        opts.bits *= 2;
        last = p.orientations(&opts);
    }
    last
}

fn all_decided(o: &Orientation, digits: usize) -> bool {
    let mut ivs: Vec<&RationalInterval> = Vec::new();
    ivs.extend(
        o.alpha
            .iter()
            .chain(&o.beta)
            .chain(&o.gamma)
            .chain(&o.k)
            .chain(&o.quaternion),
    );
    ivs.extend(o.y.iter().chain(o.x.iter()));
    ivs.iter()
        .all(|iv| certified_significant(&iv.lo, &iv.hi, digits).is_some())
}

/// The certified rounding of an enclosure, or (if still undecided) its midpoint.
pub fn show(iv: &RationalInterval, digits: usize) -> String {
    certified_significant(&iv.lo, &iv.hi, digits)
        .unwrap_or_else(|| format_significant(&iv.midpoint(), digits))
}

fn show3(v: &[RationalInterval], digits: usize) -> Vec<String> {
    v.iter().map(|c| show(c, digits)).collect()
}

pub fn resultant_json(p: &Problem) -> Value {
    if !p.resultant_branch_applies() {
        return Value::Null;
    }
    let r = p.resultant();
    let rz = r.to_primitive_zpoly();
    let factor_degrees: Vec<usize> = if p.is_exactly_unit() {
        [Circle::new(p), Circle::new(&p.mirror())]
            .into_iter()
            .filter_map(|c| c.ok())
            .map(|c| c.quartic_in_y().degree().unwrap_or(0))
            .collect()
    } else {
        vec![rz.degree().unwrap_or(0)]
    };
    json!({
        "degree": r.degree(),
        "coeffs": r.coeffs().iter().map(|c| c.to_string()).collect::<Vec<_>>(),
        "squarefree_degree": rz.squarefree_part().degree(),
        "factor_degrees": factor_degrees,
    })
}

pub fn solve_json(p: &Problem, digits: usize, k_beta: &Rational) -> Value {
    let counts = p.counts();
    let (list, continuum) = certified_orientations(p, digits, k_beta);
    let orientations: Vec<Value> = list
        .iter()
        .map(|o| {
            json!({
                "branch": o.branch.as_str(),
                "realises": o.realises.as_str(),
                "y": o.y.as_ref().map(|v| show(v, digits)),
                "x": o.x.as_ref().map(|v| show(v, digits)),
                "multiplicity": o.multiplicity,
                "alpha": show3(&o.alpha, digits),
                "beta": show3(&o.beta, digits),
                "gamma": show3(&o.gamma, digits),
                "k": show3(&o.k, digits),
                "quaternion": show3(&o.quaternion, digits),
                "residual": format_significant(&o.residual, 3),
            })
        })
        .collect();
    let mut out = json!({
        "ok": true,
        "resultant": resultant_json(p),
        "counts": {
            "real_roots": counts.real_roots,
            "orientations_b": counts.orientations_b,
            "orientations_mirror": counts.orientations_mirror,
        },
        "orientations": orientations,
    });
    let mut notes: Vec<String> = Vec::new();
    if !p.resultant_branch_applies() {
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
    if continuum {
        notes.push("a continuum of equilibria exists on the circle of frames with C b = a".into());
    }
    for r in p.resultant_pipeline(&SolveOptions::for_digits(digits)).1 {
        if let RootKind::Spurious(reason) = r.kind {
            notes.push(format!(
                "R has a real root y = {} (multiplicity {}) that gives no generic-branch orientation: {reason}",
                show(&r.y, digits.min(20)),
                r.multiplicity
            ));
        }
    }
    if !notes.is_empty() {
        out["note"] = json!(notes.join("; "));
    }
    out
}

/// The text-output description of a `branch` name of the JSON output.
fn branch_description(name: &str) -> &'static str {
    [
        Branch::Generic,
        Branch::Circle,
        Branch::Group1,
        Branch::Group2,
        Branch::Group3,
        Branch::Group4,
    ]
    .into_iter()
    .find(|b| b.as_str() == name)
    .map_or("", |b| b.describe())
}

fn print_text(p: &Problem, digits: usize, k_beta: &Rational, show_resultant: bool) {
    let v = solve_json(p, digits, k_beta);
    if show_resultant {
        let r = p.resultant();
        println!("R(y) = Res_x(F1, F2), lowest degree first:");
        for (i, c) in r.coeffs().iter().enumerate() {
            println!("  y^{i}: {c}");
        }
        if let Some(fd) = v["resultant"]["factor_degrees"].as_array() {
            println!(
                "square-free degree {}, factor degrees {:?}",
                v["resultant"]["squarefree_degree"],
                fd.iter()
                    .map(|d| d.as_u64().unwrap_or(0))
                    .collect::<Vec<_>>()
            );
        }
        println!();
    }
    let c = &v["counts"];
    println!(
        "certified counts: distinct real roots of R = {}, orientations for b = {}, for the mirror = {}",
        c["real_roots"], c["orientations_b"], c["orientations_mirror"]
    );
    if let Some(n) = v.get("note") {
        println!("note: {}", n.as_str().unwrap_or(""));
    }
    for (i, o) in v["orientations"]
        .as_array()
        .into_iter()
        .flatten()
        .enumerate()
    {
        println!();
        let branch = o["branch"].as_str().unwrap_or("");
        println!(
            "orientation {} ({branch} branch, realises {}): y = {}, x = {}{}{}",
            i + 1,
            o["realises"].as_str().unwrap_or(""),
            o["y"].as_str().unwrap_or("-"),
            o["x"].as_str().unwrap_or("-"),
            if branch.starts_with("group") {
                format!(" [{}]", branch_description(branch))
            } else {
                String::new()
            },
            match o["multiplicity"].as_u64() {
                Some(m) if m >= 2 => format!(" (y is a root of R of multiplicity {m})"),
                _ => String::new(),
            }
        );
        for key in ["alpha", "beta", "gamma", "k", "quaternion"] {
            let vals: Vec<&str> = o[key]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(|s| s.as_str())
                .collect();
            println!("  {key:<10} = ({})", vals.join(", "));
        }
        println!("  residual   = {}", o["residual"].as_str().unwrap_or(""));
    }
}

/// `resultant-cli example`.
pub fn run_example() -> Result<(), CliError> {
    let p = Problem::from_numbers(
        ["1", "2", "3"].map(Into::into),
        ["2/7", "3/7", "6/7"].map(Into::into),
        ["1/9", "4/9", "8/9"].map(Into::into),
        InputOptions::default(),
    )
    .map_err(|e| CliError::Internal(e.to_string()))?;
    println!("Worked example: J = (1, 2, 3), a = (2/7, 3/7, 6/7), b = (1/9, 4/9, 8/9), k.beta = 0");
    println!();
    print_text(&p, 20, &Rational::from(0u32), true);
    Ok(())
}

/// Options of `solve`.
#[derive(Args, Debug)]
pub struct SolveArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Solve many cases: one JSON object per line from FILE (`-` for standard input), one JSON
    /// line out per input, in input order.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["j", "a", "b"])]
    pub batch: Option<String>,
    /// Worker threads for --batch (output order is unchanged).
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    /// The free component k.beta of the gyrostatic moment.
    #[arg(long = "k-beta", default_value = "0", allow_hyphen_values = true)]
    pub k_beta: String,
    /// Significant digits of every printed value.
    #[arg(long, default_value_t = 20)]
    pub digits: usize,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Text)]
    pub format: OutputFormat,
}

pub fn run_solve(args: &SolveArgs) -> Result<(), CliError> {
    if args.digits == 0 || args.digits > 1000 {
        return Err(CliError::Usage(format!(
            "--digits must be between 1 and 1000, got {}",
            args.digits
        )));
    }
    if let Some(file) = &args.batch {
        let input: Box<dyn std::io::Read + Send> = if file == "-" {
            Box::new(std::io::stdin())
        } else {
            Box::new(
                std::fs::File::open(file)
                    .map_err(|e| CliError::Usage(format!("--batch {file}: {e}")))?,
            )
        };
        let stdout = std::io::stdout();
        let mut out = stdout.lock();
        return crate::batch::run_batch(
            input,
            &mut out,
            args.jobs,
            args.digits,
            args.case.normalize,
        );
    }
    let p = args.case.problem()?;
    let k_beta = resultant_toolkit::exact::parse_number(&args.k_beta)
        .map_err(|e| CliError::Usage(format!("--k-beta: {e}")))?;
    match args.format {
        OutputFormat::Json => println!("{}", solve_json(&p, args.digits, &k_beta)),
        _ => print_text(&p, args.digits, &k_beta, false),
    }
    Ok(())
}

/// Options of `count`.
#[derive(Args, Debug)]
pub struct CountArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Also count the distinct real roots of R with LO <= y <= HI (exact rationals or
    /// decimals; `-inf` / `inf` for an unbounded end). Repeatable.
    #[arg(long = "interval", value_name = "LO,HI", allow_hyphen_values = true)]
    pub intervals: Vec<String>,
    /// Exact arithmetic only: switch the float filter off (same counts, slower).
    #[arg(long)]
    pub no_filter: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Text)]
    pub format: OutputFormat,
}

/// `LO,HI` as a closed interval of y (an infinite end is unbounded).
fn parse_interval(text: &str) -> Result<(RootInterval, String), CliError> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != 2 {
        return Err(usage(format!(
            "--interval {text:?}: expected LO,HI (two numbers separated by a comma)"
        )));
    }
    let bound = |s: &str, lower: bool| -> Result<Bound, CliError> {
        match s {
            "-inf" if lower => Ok(Bound::Unbounded),
            "inf" | "+inf" if !lower => Ok(Bound::Unbounded),
            _ => parse_number(s).map(Bound::Closed).map_err(|e| {
                usage(format!(
                    "--interval {text:?}: {} end {s:?}: {e}",
                    if lower { "lower" } else { "upper" }
                ))
            }),
        }
    };
    let (lo, hi) = (bound(parts[0], true)?, bound(parts[1], false)?);
    let iv = RootInterval::new(lo, hi).map_err(|e| usage(format!("--interval {text:?}: {e}")))?;
    Ok((iv, format!("[{}, {}]", parts[0], parts[1])))
}

pub fn run_count(args: &CountArgs) -> Result<(), CliError> {
    let p = args.case.problem()?;
    let intervals = args
        .intervals
        .iter()
        .map(|t| parse_interval(t))
        .collect::<Result<Vec<_>, _>>()?;
    let (c, declined) = if args.no_filter {
        (p.counts_exact(), None)
    } else {
        p.counts_traced()
    };
    let path = if args.no_filter {
        "exact (float filter off)".to_string()
    } else if let Some(why) = &declined {
        format!("exact (the float filter declined: {why})")
    } else {
        "float filter (certified in f64 with rigorous error bounds)".to_string()
    };
    let in_intervals: Vec<(String, Option<usize>)> = intervals
        .iter()
        .map(|(iv, label)| (label.clone(), p.real_roots_in(iv)))
        .collect();
    let condition4 = p.real_roots_in_condition4();
    match args.format {
        OutputFormat::Json => {
            let ivs: Vec<_> = in_intervals
                .iter()
                .map(|(label, n)| json!({"interval": label, "real_roots": n}))
                .collect();
            println!(
                "{}",
                json!({"real_roots": c.real_roots, "orientations_b": c.orientations_b,
                       "orientations_mirror": c.orientations_mirror, "continuum": c.continuum,
                       "real_roots_in_condition4": condition4, "intervals": ivs,
                       "path": if args.no_filter || declined.is_some() { "exact" } else { "filter" },
                       "filter_declined": declined.map(|w| w.to_string())})
            )
        }
        _ => {
            match c.real_roots {
                Some(n) => println!("distinct real roots of R: {n}"),
                None => println!("distinct real roots of R: not applicable (the resultant branch does not apply)"),
            }
            if let Some(n) = condition4 {
                println!("  inside the corrected region of condition (4), disc_x F1 >= 0: {n}");
            }
            for (label, n) in &in_intervals {
                match n {
                    Some(n) => println!("  with y in {label}: {n}"),
                    None => println!("  with y in {label}: not applicable"),
                }
            }
            println!("orientations realising b: {}", c.orientations_b);
            println!(
                "orientations realising the mirror b': {}",
                c.orientations_mirror
            );
            if c.continuum {
                println!("a continuum of equilibria exists");
            }
            println!("proved by: {path}");
        }
    }
    Ok(())
}

/// How the moments appear in the symbolic polynomials.
#[derive(Copy, Clone, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum MomentsArg {
    /// J21 and J32 as independent symbols (382 terms in R).
    #[value(name = "j21-j32")]
    J21J32,
    /// J21 only, with J32 = 1 - J21 (703 terms).
    J21,
    /// J1, J2, J3 (F1, F2 multiplied by (J3 - J1)^2, R by (J3 - J1)^8).
    J123,
}

/// Options of `resultant`.
#[derive(Args, Debug)]
pub struct ResultantArgs {
    /// Print F1, F2 and R with symbolic coefficients (in the moments, a1, a2, a3, a_alpha, a_gamma).
    #[arg(long, conflicts_with_all = ["j", "a", "b"])]
    pub symbolic: bool,
    /// How the moments appear (with --symbolic).
    #[arg(long, value_enum, default_value_t = MomentsArg::J21J32)]
    pub moments: MomentsArg,
    #[command(flatten)]
    pub case: CaseArgs,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Text)]
    pub format: OutputFormat,
}

fn terms(p: &MPoly) -> Value {
    p.to_json_value()
}

pub fn run_resultant(args: &ResultantArgs) -> Result<(), CliError> {
    let moments = match args.moments {
        MomentsArg::J21J32 => Moments::J21J32,
        MomentsArg::J21 => Moments::J21,
        MomentsArg::J123 => Moments::J123,
    };
    let sys = SymbolicSystem::new(moments);
    let (f1, f2, by_power, label, numeric) = if args.symbolic {
        let by_power = sys.r_by_powers_of_y();
        (
            sys.f1.clone(),
            sys.f2.clone(),
            by_power,
            moments.as_str(),
            None,
        )
    } else {
        let p = args.case.problem()?;
        let (f1, f2) = SymbolicSystem::new(Moments::J21J32).instantiate_system(&p);
        let r = p.resultant();
        let by_power: Vec<MPoly> = (0..=8).map(|i| MPoly::constant(r.coeff(i))).collect();
        (f1, f2, by_power, "numeric", Some(p))
    };
    match args.format {
        OutputFormat::Json => {
            let mut out = json!({
                "moments": label,
                "F1": terms(&f1),
                "F2": terms(&f2),
                "R": by_power.iter().map(terms).collect::<Vec<_>>(),
            });
            if let Some(p) = &numeric {
                let rz = p.resultant().to_primitive_zpoly();
                out["squarefree"] = json!(rz
                    .squarefree_part()
                    .coeffs()
                    .iter()
                    .map(|c| c.to_string())
                    .collect::<Vec<_>>());
                if let (Ok(cb), Ok(cm)) = (Circle::new(p), Circle::new(&p.mirror())) {
                    out["Q_b"] = json!(cb
                        .quartic_in_y()
                        .to_primitive_zpoly()
                        .coeffs()
                        .iter()
                        .map(|c| c.to_string())
                        .collect::<Vec<_>>());
                    out["Q_mirror"] = json!(cm
                        .quartic_in_y()
                        .to_primitive_zpoly()
                        .coeffs()
                        .iter()
                        .map(|c| c.to_string())
                        .collect::<Vec<_>>());
                }
            }
            println!("{out}");
        }
        OutputFormat::Latex => print!(
            "{}",
            resultant_toolkit::poly::latex::resultant_latex_document(&f1, &f2, &by_power, label)
        ),
        OutputFormat::Text => {
            println!("F1 = {f1}");
            println!("F2 = {f2}");
            println!("R(y) = sum of c_k y^k, k = 0..8, with");
            for (k, c) in by_power.iter().enumerate() {
                println!("c_{k} = {c}");
            }
            if let Some(p) = &numeric {
                let rz = p.resultant().to_primitive_zpoly();
                println!(
                    "square-free part (primitive) = {}",
                    rz.squarefree_part().to_text("y")
                );
                if let (Ok(cb), Ok(cm)) = (Circle::new(p), Circle::new(&p.mirror())) {
                    println!(
                        "Q_b(y)  = {}",
                        cb.quartic_in_y().to_primitive_zpoly().to_text("y")
                    );
                    println!(
                        "Q_b'(y) = {}",
                        cm.quartic_in_y().to_primitive_zpoly().to_text("y")
                    );
                }
            }
        }
    }
    Ok(())
}

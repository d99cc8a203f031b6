//! General polynomial tools: `roots`, `res`, `sturm`, `tarski` on any polynomial the user types.

use crate::{usage, CliError, OutputFormat};
use clap::{Args, ValueEnum};
use resultant_toolkit::exact::{parse_number, Rational};
use resultant_toolkit::poly::{parse_mpoly, MPoly, PolyParseError, QPoly, UPoly, MAX_EXPONENT};
use resultant_toolkit::resultant::{sylvester_resultant, try_resultant};
use resultant_toolkit::roots::{
    real_roots, sign_counts, Bound, Interval, Method, RealRoots, RootOptions, SturmSequence,
    MAX_REPORT_DEGREE,
};
use serde_json::json;

mod roots_batch;

/// Text or JSON.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum TextJson {
    /// Human-readable text.
    Text,
    /// JSON.
    Json,
}

/// Options of `roots`.
#[derive(Args, Debug)]
pub struct RootsArgs {
    /// The polynomial, e.g. "x^8 - 3*x^5 + 1/2*x - 7" (required unless --batch).
    #[arg(long, allow_hyphen_values = true, required_unless_present = "batch")]
    pub poly: Option<String>,
    /// Its variable (default: the only variable that occurs, else x).
    #[arg(long)]
    pub var: Option<String>,
    /// Only roots in the closed interval [LO, HI]; LO, HI rationals or -inf / inf (default: all
    /// real roots).
    #[arg(long, allow_hyphen_values = true, value_name = "LO,HI")]
    pub interval: Option<String>,
    /// Significant digits of each certified root value.
    #[arg(long, default_value_t = 20)]
    pub digits: usize,
    /// Output format.
    #[arg(long, value_enum, default_value_t = TextJson::Text)]
    pub format: TextJson,
    /// Isolation method: auto (float filter with exact fallback), exact, sturm, descartes.
    #[arg(long, value_enum, default_value_t = RootMethod::Auto)]
    pub method: RootMethod,
    /// Only count the distinct real roots in the interval.
    #[arg(long)]
    pub count_only: bool,
    /// Batch mode: one JSON object per line from FILE or - (stdin), e.g.
    /// {"id": "t", "poly": "x^3 - 2*x + 1", "var": "x", "interval": ["0", "inf"], "digits": 20};
    /// one JSON line out per input line, in input order, with "id" and the fields of
    /// --format json. Default: the one polynomial of --poly.
    #[arg(long, value_name = "FILE|-", conflicts_with_all = ["poly", "interval", "var"])]
    pub batch: Option<String>,
    /// Worker threads for --batch.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u16).range(1..=256))]
    pub jobs: u16,
}

/// The isolation method of `roots`.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum RootMethod {
    /// Float filter first, exact Descartes/VCA where it cannot decide.
    Auto,
    /// Exact arithmetic only (Descartes/VCA).
    Exact,
    /// Exact Sturm bisection.
    Sturm,
    /// Exact Descartes/VCA.
    Descartes,
}

impl RootMethod {
    pub(crate) fn method(self) -> Method {
        match self {
            RootMethod::Auto => Method::Auto,
            RootMethod::Exact => Method::Exact,
            RootMethod::Sturm => Method::Sturm,
            RootMethod::Descartes => Method::Descartes,
        }
    }
}

/// Options of `res`.
#[derive(Args, Debug)]
pub struct ResArgs {
    /// First polynomial, e.g. "x^2*y - 3/7" (required).
    #[arg(long, allow_hyphen_values = true)]
    pub f: String,
    /// Second polynomial (required).
    #[arg(long, allow_hyphen_values = true)]
    pub g: String,
    /// The variable to eliminate (required).
    #[arg(long)]
    pub var: String,
    /// Formal degrees m,n (Sylvester matrix of size m+n), at least the true degrees (default:
    /// the true degrees in the variable).
    #[arg(long = "formal-degrees", value_name = "M,N")]
    pub formal_degrees: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Text)]
    pub format: OutputFormat,
}

/// Options of `sturm`.
#[derive(Args, Debug)]
pub struct SturmArgs {
    /// The polynomial, e.g. "x^3 - 2*x + 1" (required).
    #[arg(long, allow_hyphen_values = true)]
    pub poly: String,
    /// Its variable (default: the only variable that occurs, else x).
    #[arg(long)]
    pub var: Option<String>,
    /// Rational points at which to give the sign variations, comma-separated (default: none;
    /// -inf and +inf are always given).
    #[arg(long, allow_hyphen_values = true, value_name = "X1,X2,...")]
    pub at: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = TextJson::Text)]
    pub format: TextJson,
}

/// Options of `tarski`.
#[derive(Args, Debug)]
pub struct TarskiArgs {
    /// The polynomial whose real roots are counted (required).
    #[arg(long, allow_hyphen_values = true)]
    pub p: String,
    /// The polynomial whose sign is taken at the roots of p (required).
    #[arg(long, allow_hyphen_values = true)]
    pub q: String,
    /// The variable (default: the only variable that occurs, else x).
    #[arg(long)]
    pub var: Option<String>,
    /// Only roots in the closed interval [LO, HI]; LO, HI rationals or -inf / inf (default: all
    /// real roots).
    #[arg(long, allow_hyphen_values = true, value_name = "LO,HI")]
    pub interval: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = TextJson::Text)]
    pub format: TextJson,
}

/// A parse error with the input and a caret under the column.
fn parse_error(field: &str, input: &str, e: PolyParseError) -> CliError {
    match e.column() {
        Some(c) if input.chars().count() <= 200 => CliError::Usage(format!(
            "--{field}: {e}\n  {input}\n  {}^",
            " ".repeat(c.saturating_sub(1))
        )),
        _ => CliError::Usage(format!("--{field}: {e}")),
    }
}

pub(crate) fn parse(field: &str, input: &str) -> Result<MPoly, CliError> {
    parse_mpoly(input).map_err(|e| parse_error(field, input, e))
}

/// The variable: given, or the only one occurring in `polys`, or `x`.
/// Why [`pick_var`] could not choose the variable.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum VarError {
    /// `--var` is not an identifier.
    InvalidName(String),
    /// No `--var`, and the input has several variables (listed).
    Ambiguous(Vec<String>),
}

impl VarError {
    /// The message without the option name.
    pub(crate) fn reason(&self) -> String {
        match self {
            VarError::InvalidName(v) => {
                format!("{v:?}: expected an identifier [A-Za-z_][A-Za-z0-9_]*")
            }
            VarError::Ambiguous(vs) => format!(
                "the input has several variables ({}); name the variable with --var",
                vs.join(", ")
            ),
        }
    }
}

impl From<VarError> for CliError {
    fn from(e: VarError) -> CliError {
        match e {
            VarError::InvalidName(_) => CliError::Usage(format!("--var {}", e.reason())),
            VarError::Ambiguous(_) => CliError::Usage(e.reason()),
        }
    }
}

/// The variable of a univariate command: `--var` if given (checked), else the one variable
/// that occurs in `polys` (`x` if none does).
pub(crate) fn pick_var(var: &Option<String>, polys: &[&MPoly]) -> Result<String, VarError> {
    if let Some(v) = var {
        if !resultant_toolkit::poly::is_valid_variable_name(v) {
            return Err(VarError::InvalidName(v.clone()));
        }
        return Ok(v.clone());
    }
    let mut vs: Vec<String> = Vec::new();
    for p in polys {
        for v in p.occurring_vars() {
            if !vs.iter().any(|w| w == v) {
                vs.push(v.to_string());
            }
        }
    }
    match vs.len() {
        0 => Ok("x".to_string()),
        1 => Ok(vs.remove(0)),
        _ => Err(VarError::Ambiguous(vs)),
    }
}

pub(crate) fn univariate(field: &str, p: &MPoly, var: &str) -> Result<QPoly, CliError> {
    p.to_qpoly(var)
        .map_err(|e| CliError::Usage(format!("--{field}: {e}")))
}

pub(crate) fn parse_end(field: &str, s: &str, lower: bool) -> Result<Bound, CliError> {
    parse_bound(s, lower).map_err(|m| CliError::Usage(format!("--{field}: {m}")))
}

/// One interval end (`-inf`/`inf` allowed at the matching end), or why not (without the
/// option name).
pub(crate) fn parse_bound(s: &str, lower: bool) -> Result<Bound, String> {
    let t = s.trim();
    match t {
        "-inf" | "-infinity" if lower => Ok(Bound::Unbounded),
        "inf" | "+inf" | "infinity" | "+infinity" if !lower => Ok(Bound::Unbounded),
        "-inf" | "inf" | "+inf" | "-infinity" | "infinity" | "+infinity" => Err(format!(
            "{t} is not allowed as the {} end",
            if lower { "lower" } else { "upper" }
        )),
        _ => parse_number(t)
            .map(Bound::Closed)
            .map_err(|e| e.to_string()),
    }
}

/// `LO,HI` to the closed interval `[LO, HI]` (infinite ends open).
fn parse_interval(field: &str, s: &Option<String>) -> Result<Interval, CliError> {
    let Some(s) = s else {
        return Ok(Interval::real_line());
    };
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 2 {
        return Err(CliError::Usage(format!(
            "--{field} needs LO,HI (two comma-separated numbers or -inf/inf), got \"{s}\""
        )));
    }
    let lo = parse_end(field, parts[0], true)?;
    let hi = parse_end(field, parts[1], false)?;
    Interval::new(lo, hi).map_err(|e| CliError::Usage(format!("--{field}: {e}")))
}

fn interval_text(i: &Interval) -> String {
    let lo = match i.lower() {
        Bound::Unbounded => "(-inf".to_string(),
        Bound::Open(a) => format!("({a}"),
        Bound::Closed(a) => format!("[{a}"),
    };
    let hi = match i.upper() {
        Bound::Unbounded => "+inf)".to_string(),
        Bound::Open(b) => format!("{b})"),
        Bound::Closed(b) => format!("{b}]"),
    };
    format!("{lo}, {hi}")
}

/// The JSON object of `roots --format json` (also each line of `roots --batch`).
pub(crate) fn roots_json(r: &RealRoots, var: &str, count_only: bool) -> serde_json::Value {
    let mut m = serde_json::Map::new();
    m.insert("degree".into(), json!(r.degree));
    m.insert(
        "squarefree_degree".into(),
        json!(r.squarefree.degree().unwrap_or(0)),
    );
    m.insert("real_roots".into(), json!(r.count));
    if !count_only {
        let roots: Vec<_> = r
            .roots
            .iter()
            .map(|x| {
                json!({"lo": x.lo.to_string(), "hi": x.hi.to_string(),
                       "multiplicity": x.multiplicity, "value": x.decimal})
            })
            .collect();
        m.insert("roots".into(), json!(roots));
    }
    m.insert("squarefree".into(), json!(r.squarefree.to_text(var)));
    serde_json::Value::Object(m)
}

/// `roots`.
pub fn run_roots(a: &RootsArgs) -> Result<(), CliError> {
    if let Some(path) = &a.batch {
        let opts = RootOptions {
            digits: a.digits,
            method: a.method.method(),
            count_only: a.count_only,
        };
        return roots_batch::run(path, &opts, a.jobs as usize);
    }
    let text = a.poly.as_deref().unwrap_or_default();
    let m = parse("poly", text)?;
    let var = pick_var(&a.var, &[&m])?;
    let p = univariate("poly", &m, &var)?;
    let interval = parse_interval("interval", &a.interval)?;
    let opts = RootOptions {
        digits: a.digits,
        method: a.method.method(),
        count_only: a.count_only,
    };
    let r = real_roots(&p, &interval, &opts).map_err(|e| match e {
        resultant_toolkit::roots::RootError::BadPrecision { .. } => {
            CliError::Usage(format!("--digits: {e}"))
        }
        resultant_toolkit::roots::RootError::Internal { .. } => CliError::Internal(e.to_string()),
        _ => CliError::Usage(format!("--poly: {e}")),
    })?;
    match a.format {
        TextJson::Json => println!("{}", roots_json(&r, &var, a.count_only)),
        TextJson::Text => {
            println!("degree: {}", r.degree);
            println!(
                "square-free part (degree {}): {}",
                r.squarefree.degree().unwrap_or(0),
                r.squarefree.to_text(&var)
            );
            println!(
                "distinct real roots in {}: {}",
                interval_text(&interval),
                r.count
            );
            for (i, x) in r.roots.iter().enumerate() {
                let iv = if x.lo == x.hi {
                    format!("exactly {}", x.lo)
                } else {
                    format!("in [{}, {}]", x.lo, x.hi)
                };
                println!(
                    "root {}: {}  multiplicity {}  {iv}",
                    i + 1,
                    x.decimal,
                    x.multiplicity
                );
            }
        }
    }
    Ok(())
}

/// `res`.
pub fn run_res(a: &ResArgs) -> Result<(), CliError> {
    let f = parse("f", &a.f)?;
    let g = parse("g", &a.g)?;
    let var = pick_var(&Some(a.var.clone()), &[])?;
    let fu: UPoly<MPoly> = f.to_univariate(&var);
    let gu: UPoly<MPoly> = g.to_univariate(&var);
    let (m, n) = match &a.formal_degrees {
        None => (fu.degree().unwrap_or(0), gu.degree().unwrap_or(0)),
        Some(s) => {
            let parts: Vec<&str> = s.split(',').collect();
            let nums: Vec<Option<usize>> = parts.iter().map(|t| t.trim().parse().ok()).collect();
            match nums.as_slice() {
                [Some(m), Some(n)] => (*m, *n),
                _ => {
                    return Err(CliError::Usage(format!(
                        "--formal-degrees needs M,N (two non-negative integers), got \"{s}\""
                    )))
                }
            }
        }
    };
    for (name, p, d) in [("f", &fu, m), ("g", &gu, n)] {
        let actual = p.degree().unwrap_or(0);
        if !p.is_zero() && actual > d {
            return Err(CliError::Usage(format!(
                "--formal-degrees: the degree of {name} in {var} is {actual}, above the formal degree {d}"
            )));
        }
        if d > MAX_REPORT_DEGREE {
            return Err(CliError::Usage(format!(
                "--formal-degrees: {d} is above the limit {MAX_REPORT_DEGREE}"
            )));
        }
    }
    // every coefficient of Res is a sum of products of n coefficients of f and m of g: its
    // total degree is at most n tdeg(f) + m tdeg(g); intermediate results at most twice that
    let bound = 2
        * (n as u64 * f.total_degree().unwrap_or(0) as u64
            + m as u64 * g.total_degree().unwrap_or(0) as u64);
    if bound > MAX_EXPONENT as u64 {
        return Err(CliError::Usage(format!(
            "the resultant may reach total degree {bound} in the other variables, the limit is {MAX_EXPONENT}"
        )));
    }
    let r = if a.formal_degrees.is_some() {
        sylvester_resultant(&fu, m, &gu, n).map_err(|e| CliError::Internal(e.to_string()))?
    } else {
        // the bound above is at least the library's degree guard, so this error is not
        // expected; it is reported, never a panic
        try_resultant(&fu, &gu).map_err(usage)?
    };
    match a.format {
        OutputFormat::Json => println!("{}", r.to_json_value()),
        OutputFormat::Latex => println!("{}", r.to_latex()),
        OutputFormat::Text => println!("{}", r.to_text()),
    }
    Ok(())
}

/// `sturm`.
pub fn run_sturm(a: &SturmArgs) -> Result<(), CliError> {
    let m = parse("poly", &a.poly)?;
    let var = pick_var(&a.var, &[&m])?;
    let p = univariate("poly", &m, &var)?;
    if p.is_zero() {
        return Err(CliError::Usage(
            "--poly: the zero polynomial has no Sturm sequence".into(),
        ));
    }
    let z = p.to_primitive_zpoly();
    let seq = SturmSequence::new(&z).map_err(|e| CliError::Usage(format!("--poly: {e}")))?;
    let mut points: Vec<(String, Rational)> = Vec::new();
    if let Some(s) = &a.at {
        for t in s.split(',') {
            let x = parse_number(t.trim()).map_err(|e| CliError::Usage(format!("--at: {e}")))?;
            points.push((t.trim().to_string(), x));
        }
    }
    let v_minus = seq.variations_at_infinity(false);
    let v_plus = seq.variations_at_infinity(true);
    let polys: Vec<String> = seq.polys().iter().map(|s| s.to_text(&var)).collect();
    let at: Vec<(String, usize)> = points
        .iter()
        .map(|(t, x)| (t.clone(), seq.variations_at(x)))
        .collect();
    match a.format {
        TextJson::Json => {
            let at_json: Vec<_> = at
                .iter()
                .map(|(t, v)| json!({"point": t, "variations": v}))
                .collect();
            println!(
                "{}",
                json!({"sequence": polys, "variations_minus_inf": v_minus,
                       "variations_plus_inf": v_plus, "at": at_json,
                       "real_roots": v_minus - v_plus})
            );
        }
        TextJson::Text => {
            for (i, s) in polys.iter().enumerate() {
                println!("S_{i} = {s}");
            }
            println!("V(-inf) = {v_minus}");
            println!("V(+inf) = {v_plus}");
            for (t, v) in &at {
                println!("V({t}) = {v}");
            }
            println!("distinct real roots: {}", v_minus - v_plus);
        }
    }
    Ok(())
}

/// `tarski`.
pub fn run_tarski(a: &TarskiArgs) -> Result<(), CliError> {
    let pm = parse("p", &a.p)?;
    let qm = parse("q", &a.q)?;
    let var = pick_var(&a.var, &[&pm, &qm])?;
    let p = univariate("p", &pm, &var)?;
    let q = univariate("q", &qm, &var)?;
    if p.is_zero() {
        return Err(CliError::Usage(
            "--p: the zero polynomial has infinitely many roots".into(),
        ));
    }
    let interval = parse_interval("interval", &a.interval)?;
    let pz = p.to_primitive_zpoly();
    let qz = if q.is_zero() {
        resultant_toolkit::poly::ZPoly::zero()
    } else {
        q.to_primitive_zpoly()
    };
    // to_primitive_zpoly makes the leading coefficient positive: undo a sign flip of q
    let flip = q.leading_coeff_ref().is_some_and(|c| *c < 0u32);
    let c = sign_counts(&qz, &pz, &interval).map_err(|e| CliError::Usage(format!("--p: {e}")))?;
    let (pos, neg) = if flip {
        (c.negative, c.positive)
    } else {
        (c.positive, c.negative)
    };
    match a.format {
        TextJson::Json => println!(
            "{}",
            json!({"positive": pos, "zero": c.zero, "negative": neg,
                   "tarski_query": pos as i64 - neg as i64})
        ),
        TextJson::Text => {
            println!("distinct real roots of p in {}:", interval_text(&interval));
            println!("  with q > 0: {pos}");
            println!("  with q = 0: {}", c.zero);
            println!("  with q < 0: {neg}");
        }
    }
    Ok(())
}

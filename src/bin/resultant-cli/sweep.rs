//! `resultant-cli sweep` (certified counts over a grid of directions, parallel, streamed,
//! resumable, shardable) and `resultant-cli plot atlas` (the map of the counts).

use crate::gyrostat_cmd::split3;
use crate::{usage, CliError};
use clap::{Args, Subcommand, ValueEnum};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;
use resultant_toolkit::exact::Rational;
use resultant_toolkit::gyrostat::{
    csv_header, Grid, GridKind, InputOptions, Number, Problem, Shard, StabilityCount, SweepConfig,
    SweepRecord, SweepTarget, CSV_HEADER,
};
use resultant_toolkit::plot::atlas::{
    Atlas, AtlasCell, AtlasValue, Projection, BODY_FRAME_AXES, ORBITAL_FRAME_AXES,
};
use std::collections::HashSet;
use std::fs::{File, OpenOptions};
use std::io::{IsTerminal, Read, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

mod sweep_merge;

/// Which vector moves.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum TargetArg {
    /// Sweep b over the sphere (a fixed, given by --a).
    B,
    /// Sweep a over the sphere (b fixed, given by --b).
    A,
}

/// Grid kinds.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum GridArg {
    /// Latitude/longitude cell centres.
    Latlon,
    /// Zonal equal-area cells (every cell has area 4 pi / N).
    EqualArea,
}

/// Row formats.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum RowFormat {
    /// Comma-separated values with a header line.
    Csv,
    /// JSON Lines: one JSON object per line.
    Jsonl,
}

/// Arguments of `sweep`.
#[derive(Args, Debug, Clone)]
pub struct SweepArgs {
    /// Principal moments J1,J2,J3 with 0 < J1 <= J2 <= J3 (equal moments: a symmetric body) (with --j2-steps, J2 is replaced). Required, no default.
    #[arg(allow_hyphen_values = true, long = "J", value_name = "J1,J2,J3")]
    pub j: Option<String>,
    /// The fixed body-fixed unit vector a (required when sweeping b, the default target).
    #[arg(allow_hyphen_values = true, long = "a", value_name = "a1,a2,a3")]
    pub a: Option<String>,
    /// The fixed orbital-frame unit vector b (required when sweeping a).
    #[arg(
        allow_hyphen_values = true,
        long = "b",
        value_name = "a_alpha,a_beta,a_gamma"
    )]
    pub b: Option<String>,
    /// Replace a fixed vector that is not exactly unit by a nearby exact rational unit vector.
    #[arg(long)]
    pub normalize: bool,
    /// Which vector moves over the sphere.
    #[arg(long, value_enum, default_value = "b")]
    pub target: TargetArg,
    /// The grid kind.
    #[arg(long, value_enum, default_value = "equal-area")]
    pub grid: GridArg,
    /// Grid resolution in degrees (latitude band height; 180/resolution bands).
    #[arg(long, default_value_t = 5.0)]
    pub resolution: f64,
    /// Sweep J2 over N exact values strictly between J1 and J3: J2 = J1 + (J3-J1) s/(N+1), s = 1..N.
    /// Default: J2 as given by --J.
    #[arg(long, value_name = "N")]
    pub j2_steps: Option<u64>,
    /// Tolerance of the rational stereographic parameters of each exact vector (0 = one ulp).
    #[arg(long, default_value_t = 1e-9)]
    pub tolerance: f64,
    /// Output file (rows are appended and flushed one by one); default: standard output.
    #[arg(long, short = 'o')]
    pub output: Option<PathBuf>,
    /// Row format; by default from the extension of --output (.csv, .jsonl/.json), else csv.
    #[arg(long, value_enum)]
    pub format: Option<RowFormat>,
    /// Skip the points already in the output file (a torn last line is rewritten).
    #[arg(long)]
    pub resume: bool,
    /// Evaluate only shard I of N (ids with id mod N = I, 0 <= I < N; default: every point).
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Do not show the progress bar (it is hidden anyway when stderr is not a terminal).
    #[arg(long)]
    pub no_progress: bool,
    /// Exact arithmetic only: switch the float filter off (same counts, slower; for
    /// cross-checks and timing).
    #[arg(long)]
    pub no_filter: bool,
    /// Append the stability columns: k_beta, lyapunov_some_k_beta (orientations realising b
    /// that are Lyapunov-stable for some k.beta) and lyapunov_at_k_beta (at --k-beta), each a
    /// certified count or "undecided" (slower: every orientation's k.beta ranges are computed
    /// exactly).
    #[arg(long)]
    pub stability: bool,
    /// The k.beta of the lyapunov_at_k_beta column (with --stability; default 0).
    #[arg(long = "k-beta", allow_hyphen_values = true, value_name = "K_BETA")]
    pub k_beta: Option<String>,
    /// `sweep merge`: check and merge shard files.
    #[command(subcommand)]
    pub command: Option<SweepCommand>,
}

impl SweepArgs {
    /// The validated sweep.
    pub fn config(&self) -> Result<SweepConfig, CliError> {
        let target = match self.target {
            TargetArg::B => SweepTarget::B,
            TargetArg::A => SweepTarget::A,
        };
        let pole = || ["0", "0", "1"].map(Number::from);
        let (a, b, fixed) = match target {
            SweepTarget::B => {
                if self.b.is_some() {
                    return Err(usage("--b is swept with --target b; give the fixed vector with --a (or use --target a)"));
                }
                let a = self.a.as_deref().ok_or_else(|| {
                    usage("missing --a: sweeping b needs the fixed body vector --a")
                })?;
                (split3("a", a)?, pole(), "a")
            }
            SweepTarget::A => {
                if self.a.is_some() {
                    return Err(usage("--a is swept with --target a; give the fixed vector with --b (or use --target b)"));
                }
                let b = self.b.as_deref().ok_or_else(|| {
                    usage("missing --b: sweeping a needs the fixed orbital vector --b")
                })?;
                (pole(), split3("b", b)?, "b")
            }
        };
        let j = self.j.as_deref().ok_or_else(|| {
            usage("missing --J: a sweep needs the principal moments --J J1,J2,J3")
        })?;
        let p = Problem::from_numbers(
            split3("J", j)?,
            a,
            b,
            InputOptions {
                normalize: self.normalize,
            },
        )
        .map_err(usage)?;
        if !p.is_exactly_unit() {
            return Err(usage(format!(
                "{fixed} must be an exact unit vector for a certified sweep; use fractions or --normalize"
            )));
        }
        let other = match target {
            SweepTarget::B => p.a().clone(),
            SweepTarget::A => p.b().clone(),
        };
        let kind = match self.grid {
            GridArg::Latlon => GridKind::LatLon,
            GridArg::EqualArea => GridKind::EqualArea,
        };
        SweepConfig::from_parts(
            target,
            Grid::new(kind, self.resolution).map_err(usage)?,
            p.moments().clone(),
            other,
            self.j2_steps,
            self.tolerance,
        )
        .map_err(usage)
    }

    /// The `k_beta` of the stability columns (`None` without `--stability`).
    pub fn stability(&self) -> Result<Option<Rational>, CliError> {
        match (self.stability, &self.k_beta) {
            (false, Some(_)) => Err(usage("--k-beta needs --stability")),
            (false, None) => Ok(None),
            (true, kb) => {
                crate::stability_cmd::parse_k_beta(kb.as_deref().unwrap_or("0")).map(Some)
            }
        }
    }

    fn format(&self) -> RowFormat {
        if let Some(f) = self.format {
            return f;
        }
        match self
            .output
            .as_ref()
            .and_then(|p| p.extension())
            .and_then(|e| e.to_str())
        {
            Some("jsonl") | Some("json") | Some("ndjson") => RowFormat::Jsonl,
            _ => RowFormat::Csv,
        }
    }
}

pub(crate) fn row_line(rec: &SweepRecord, format: RowFormat) -> String {
    match format {
        RowFormat::Csv => rec.to_csv(),
        RowFormat::Jsonl => rec.to_json().to_string(),
    }
}

pub(crate) fn parse_row(line: &str, format: RowFormat) -> Result<SweepRecord, String> {
    match format {
        RowFormat::Csv => SweepRecord::from_csv(line),
        RowFormat::Jsonl => SweepRecord::from_json(line),
    }
    .map_err(|e| e.to_string())
}

/// Reads the complete rows of an existing output file, checks that they belong to this sweep
/// and shard, and returns their ids and the byte length of the valid prefix (a torn last line,
/// i.e. one without its newline, is cut off).
fn scan_existing(
    path: &Path,
    format: RowFormat,
    cfg: &SweepConfig,
    shard: Shard,
    stability: Option<&Rational>,
) -> Result<(HashSet<u64>, u64, bool), CliError> {
    let mut bytes = Vec::new();
    File::open(path)
        .and_then(|mut f| f.read_to_end(&mut bytes))
        .map_err(|e| usage(format!("--resume: cannot read {}: {e}", path.display())))?;
    let mut done = HashSet::new();
    let mut valid_end = 0usize;
    let mut has_header = false;
    let mut pos = 0usize;
    let mut line_no = 0usize;
    while let Some(nl) = bytes[pos..].iter().position(|&c| c == b'\n') {
        let end = pos + nl + 1;
        line_no += 1;
        let line = std::str::from_utf8(&bytes[pos..end - 1]).map_err(|_| {
            usage(format!(
                "--resume: line {line_no} of {} is not UTF-8",
                path.display()
            ))
        })?;
        let line = line.trim_end_matches('\r');
        pos = end;
        if format == RowFormat::Csv && line_no == 1 {
            if line != csv_header(stability.is_some()) {
                let other = csv_header(stability.is_none());
                return Err(usage(if line == other {
                    format!(
                        "--resume: {} was written {} --stability; resume it {} --stability",
                        path.display(),
                        if stability.is_some() {
                            "without"
                        } else {
                            "with"
                        },
                        if stability.is_some() {
                            "without"
                        } else {
                            "with"
                        },
                    )
                } else {
                    format!(
                        "--resume: {} does not start with the sweep CSV header (is it a sweep output in CSV?)",
                        path.display()
                    )
                }));
            }
            has_header = true;
            valid_end = end;
            continue;
        }
        if line.trim().is_empty() {
            valid_end = end;
            continue;
        }
        let rec = parse_row(line, format).map_err(|e| {
            usage(format!(
                "--resume: line {line_no} of {} is not a sweep row ({e}); refusing to touch it",
                path.display()
            ))
        })?;
        check_row(&rec, cfg, shard)
            .and_then(|_| check_stability(&rec, stability))
            .map_err(|e| {
                usage(format!(
                "--resume: line {line_no} of {}: {e}; the file was written by a different sweep",
                path.display()
            ))
            })?;
        done.insert(rec.id);
        valid_end = end;
    }
    Ok((done, valid_end as u64, has_header))
}

/// The row has the stability columns iff `stability` is given, at that `k_beta`.
pub(crate) fn check_stability(
    rec: &SweepRecord,
    stability: Option<&Rational>,
) -> Result<(), String> {
    match (&rec.stability, stability) {
        (None, None) => Ok(()),
        (Some(st), Some(kb)) if st.k_beta == *kb => Ok(()),
        (Some(st), Some(kb)) => Err(format!(
            "point {} has the stability columns at k_beta = {}, not {kb}",
            rec.id, st.k_beta
        )),
        (Some(_), None) => Err(format!(
            "point {} has the stability columns (add --stability)",
            rec.id
        )),
        (None, Some(_)) => Err(format!(
            "point {} has no stability columns (drop --stability)",
            rec.id
        )),
    }
}

pub(crate) fn check_row(rec: &SweepRecord, cfg: &SweepConfig, shard: Shard) -> Result<(), String> {
    if !shard.contains(rec.id) {
        return Err(format!(
            "point {} is not in shard {}/{}",
            rec.id, shard.index, shard.count
        ));
    }
    let (cell, step, exact, _) = cfg.point(rec.id).map_err(|e| e.to_string())?;
    if cell != rec.cell || step != rec.ratio_index || exact.vector != rec.vector {
        return Err(format!(
            "point {} has another direction or vector than this grid gives",
            rec.id
        ));
    }
    if rec.j2 != cfg.j2(step) {
        return Err(format!("point {} has another J2", rec.id));
    }
    Ok(())
}

/// How many points the float filter answered and how many went to the exact path.
#[derive(Default)]
struct FilterTally {
    filtered: AtomicU64,
    exact: AtomicU64,
}

fn evaluate(
    cfg: &SweepConfig,
    id: u64,
    filter: bool,
    tally: &FilterTally,
    stability: Option<&Rational>,
) -> Result<SweepRecord, String> {
    let counts = |p: &Problem| {
        if filter {
            let (c, declined) = p.counts_traced();
            let which = if declined.is_some() {
                &tally.exact
            } else {
                &tally.filtered
            };
            which.fetch_add(1, Ordering::Relaxed);
            c
        } else {
            tally.exact.fetch_add(1, Ordering::Relaxed);
            p.counts_exact()
        }
    };
    let run = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| match stability {
        None => cfg.evaluate(id, counts),
        Some(kb) => cfg.evaluate_with_stability(id, counts, kb),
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
                stability: stability.map(|kb| resultant_toolkit::gyrostat::SweepStability {
                    k_beta: kb.clone(),
                    some_k_beta: StabilityCount::Undecided,
                    at_k_beta: StabilityCount::Undecided,
                }),
            })
        }
    }
}

/// Runs `sweep` (or `sweep merge`).
pub fn run_sweep(args: &SweepArgs) -> Result<(), CliError> {
    if let Some(SweepCommand::Merge(m)) = &args.command {
        return sweep_merge::run_merge(args, m);
    }
    let cfg = args.config()?;
    let stability = args.stability()?;
    let header = csv_header(stability.is_some());
    let shard = match &args.shard {
        Some(s) => Shard::parse(s).map_err(usage)?,
        None => Shard::ALL,
    };
    let format = args.format();
    let (mut out, done): (Box<dyn Write>, HashSet<u64>) = match &args.output {
        None => {
            if args.resume {
                return Err(usage("--resume needs --output FILE"));
            }
            let mut w: Box<dyn Write> = Box::new(std::io::stdout().lock());
            if format == RowFormat::Csv {
                writeln!(w, "{header}").map_err(|e| CliError::Internal(e.to_string()))?;
            }
            (w, HashSet::new())
        }
        Some(path) => {
            let exists = path.exists() && std::fs::metadata(path).map(|m| m.len()).unwrap_or(0) > 0;
            if exists && !args.resume {
                return Err(usage(format!(
                    "{} exists; pass --resume to continue it, or remove it",
                    path.display()
                )));
            }
            let (done, valid_len, has_header) = if exists {
                scan_existing(path, format, &cfg, shard, stability.as_ref())?
            } else {
                (HashSet::new(), 0, false)
            };
            let file = OpenOptions::new()
                .create(true)
                .write(true)
                .truncate(false)
                .open(path)
                .map_err(|e| usage(format!("cannot open {}: {e}", path.display())))?;
            // cut a torn last line (a row without its newline) before appending
            file.set_len(valid_len)
                .map_err(|e| CliError::Internal(format!("truncating {}: {e}", path.display())))?;
            drop(file);
            let mut file = OpenOptions::new()
                .append(true)
                .open(path)
                .map_err(|e| usage(format!("cannot open {}: {e}", path.display())))?;
            if format == RowFormat::Csv && !has_header {
                file.write_all(format!("{header}\n").as_bytes())
                    .map_err(|e| CliError::Internal(e.to_string()))?;
            }
            (Box::new(file), done)
        }
    };
    let pending: Vec<u64> = shard
        .ids(cfg.len())
        .filter(|id| !done.contains(id))
        .collect();
    let skipped = done.len();
    let show = !args.no_progress && std::io::stderr().is_terminal();
    let bar = if show {
        ProgressBar::with_draw_target(Some(pending.len() as u64), ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{wide_bar}] {pos}/{len} points  {per_sec}  ETA {eta}",
        )
        .expect("valid template")
        .progress_chars("=> "),
    );
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads.unwrap_or(0))
        .build()
        .map_err(|e| CliError::Internal(format!("thread pool: {e}")))?;
    let start = Instant::now();
    let tally = FilterTally::default();
    let (tx, rx) = std::sync::mpsc::sync_channel::<Result<SweepRecord, String>>(1024);
    let mut written = 0u64;
    let mut failure: Option<CliError> = None;
    std::thread::scope(|scope| {
        let cfg_ref = &cfg;
        let pending_ref = &pending;
        let pool_ref = &pool;
        let tally_ref = &tally;
        let filter = !args.no_filter;
        let stability_ref = stability.as_ref();
        scope.spawn(move || {
            pool_ref.install(|| {
                pending_ref
                    .par_iter()
                    .with_max_len(1)
                    .for_each_with(tx, |tx, &id| {
                        // a closed channel means the writer stopped: nothing left to do
                        let _ = tx.send(evaluate(cfg_ref, id, filter, tally_ref, stability_ref));
                    });
            });
        });
        for msg in rx.iter() {
            if failure.is_some() {
                continue;
            }
            match msg {
                Err(e) => failure = Some(CliError::Internal(e)),
                Ok(rec) => {
                    let mut line = row_line(&rec, format);
                    line.push('\n');
                    // one write per row: after a kill at most the last line is torn
                    if let Err(e) = out.write_all(line.as_bytes()).and_then(|_| out.flush()) {
                        failure = Some(CliError::Internal(format!("writing a row: {e}")));
                        continue;
                    }
                    written += 1;
                    bar.inc(1);
                }
            }
        }
    });
    bar.finish_and_clear();
    if let Some(e) = failure {
        return Err(e);
    }
    let secs = start.elapsed().as_secs_f64();
    let filtered = tally.filtered.load(Ordering::Relaxed);
    let exact = tally.exact.load(Ordering::Relaxed);
    if args.output.is_some() || !std::io::stdout().is_terminal() {
        eprintln!(
            "sweep: {written} points evaluated, {skipped} already present; shard {}/{} of {} points; {:.2} s ({:.1} points/s); float filter answered {filtered}, exact path {exact} ({:.2}% fallback)",
            shard.index,
            shard.count,
            cfg.len(),
            secs,
            written as f64 / secs.max(1e-9),
            100.0 * exact as f64 / ((filtered + exact) as f64).max(1.0)
        );
    }
    Ok(())
}

/// `sweep` subcommands.
#[derive(Subcommand, Debug, Clone)]
pub enum SweepCommand {
    /// Check that shard files hold every grid point exactly once with certified counts, and
    /// merge them (by increasing id) into one file; give the sweep's own flags before `merge`
    /// to check the rows against the grid.
    Merge(sweep_merge::MergeArgs),
}

/// `plot` subcommands.
#[derive(Subcommand, Debug, Clone)]
pub enum PlotCommand {
    /// Map of certified orientation counts over the sphere from a sweep output (CSV or JSON Lines).
    Atlas(AtlasArgs),
    /// Count and Lyapunov-stable count of the direct problem's equilibria against kappa (k = kappa u): `plot bifurcation --J .. --k-direction .. OUT.png|OUT.svg`.
    Bifurcation(crate::equilibria::PlotBifurcationArgs),
    /// Each orientation's k.beta axis coloured by stability verdict: `plot stability --J .. --a .. --b .. OUT.png|OUT.svg`.
    Stability(crate::stability_cmd::PlotStabilityArgs),
}

/// Arguments of `plot atlas`.
#[derive(Args, Debug, Clone)]
pub struct AtlasArgs {
    /// Sweep output: .csv or .jsonl (the format is detected from the first line).
    pub input: PathBuf,
    /// Image to write: .png or .svg.
    pub output: PathBuf,
    /// Map projection.
    #[arg(long, value_enum, default_value = "equirectangular")]
    pub projection: ProjectionArg,
    /// Which count to map.
    #[arg(long, value_enum, default_value = "b")]
    pub count: CountArg,
    /// With a J2 range: which step (ratio_index) to draw.
    #[arg(long, default_value_t = 0)]
    pub slice: u64,
    /// Title (default: names the count and the number of points).
    #[arg(long)]
    pub title: Option<String>,
    /// Image width in pixels.
    #[arg(long, default_value_t = 1400)]
    pub width: u32,
    /// Image height in pixels.
    #[arg(long, default_value_t = 690)]
    pub height: u32,
    /// The vector the sweep varied (its `--target`): names the axes. b (default): pole = local
    /// vertical gamma, longitude 0 = along-track axis alpha, 90 = orbit normal beta; a: pole =
    /// body axis 3, longitude 0 = body axis 1.
    #[arg(long, value_enum, default_value = "b")]
    pub target: TargetArg,
}

/// Projections.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum ProjectionArg {
    /// Longitude and latitude as plane coordinates.
    Equirectangular,
    /// Equal-area Mollweide ellipse.
    Mollweide,
}

/// Which count an atlas shows.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum CountArg {
    /// Orientations realising b.
    B,
    /// Orientations realising the mirror b'.
    Mirror,
    /// Distinct real roots of R.
    Roots,
    /// Orientations realising b that are Lyapunov-stable for some k.beta (a sweep with
    /// --stability).
    LyapunovSome,
    /// Orientations realising b that are Lyapunov-stable at the sweep's --k-beta (a sweep with
    /// --stability).
    LyapunovAt,
}

/// Reads every row of a sweep output (CSV with header or JSON Lines); a torn last line is
/// ignored, any other bad line is an error.
pub fn read_rows(path: &Path) -> Result<Vec<SweepRecord>, CliError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| usage(format!("cannot read {}: {e}", path.display())))?;
    let complete = match text.rfind('\n') {
        Some(i) => &text[..=i],
        None => "",
    };
    let mut lines = complete.lines().enumerate().peekable();
    let format = match lines.peek() {
        Some((_, l)) if l.trim_start().starts_with('{') => RowFormat::Jsonl,
        Some((_, l)) if l.trim_end() == CSV_HEADER || l.trim_end() == csv_header(true) => {
            lines.next();
            RowFormat::Csv
        }
        Some(_) => {
            return Err(usage(format!(
                "{}: neither the sweep CSV header nor a JSON Lines row on line 1",
                path.display()
            )))
        }
        None => return Ok(Vec::new()),
    };
    let mut rows = Vec::new();
    for (i, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        rows.push(
            parse_row(line.trim_end_matches('\r'), format)
                .map_err(|e| usage(format!("{} line {}: {e}", path.display(), i + 1)))?,
        );
    }
    Ok(rows)
}

/// Runs `plot ...`.
pub fn run_plot(cmd: &PlotCommand) -> Result<(), CliError> {
    let args = match cmd {
        PlotCommand::Atlas(a) => a,
        PlotCommand::Bifurcation(b) => return crate::equilibria::run_plot_bifurcation(b),
        PlotCommand::Stability(a) => return crate::stability_cmd::run_plot_stability(a),
    };
    let rows = read_rows(&args.input)?;
    let rows: Vec<&SweepRecord> = rows
        .iter()
        .filter(|r| r.ratio_index == args.slice)
        .collect();
    if rows.is_empty() {
        return Err(usage(format!(
            "{}: no rows with ratio_index {}",
            args.input.display(),
            args.slice
        )));
    }
    let lyapunov = matches!(args.count, CountArg::LyapunovSome | CountArg::LyapunovAt);
    if lyapunov && rows.iter().all(|r| r.stability.is_none()) {
        return Err(usage(format!(
            "{}: --count {}: the rows have no stability columns (run the sweep with --stability)",
            args.input.display(),
            if args.count == CountArg::LyapunovSome {
                "lyapunov-some"
            } else {
                "lyapunov-at"
            }
        )));
    }
    let cells: Vec<AtlasCell> = rows
        .iter()
        .map(|r| {
            let value = match (&r.counts, r.certified) {
                (Some(c), true) if c.continuum && args.count != CountArg::Roots => {
                    AtlasValue::Continuum
                }
                (Some(_), true) if lyapunov => {
                    let n = r.stability.as_ref().map(|st| {
                        if args.count == CountArg::LyapunovSome {
                            st.some_k_beta
                        } else {
                            st.at_k_beta
                        }
                    });
                    match n {
                        Some(StabilityCount::Count(n)) => AtlasValue::Count(n),
                        _ => AtlasValue::Undecided,
                    }
                }
                (Some(c), true) => {
                    if c.continuum && args.count != CountArg::Roots {
                        AtlasValue::Continuum
                    } else {
                        match args.count {
                            CountArg::B => AtlasValue::Count(c.orientations_b),
                            CountArg::Mirror => AtlasValue::Count(c.orientations_mirror),
                            CountArg::Roots => c
                                .real_roots
                                .map(AtlasValue::Count)
                                .unwrap_or(AtlasValue::Undecided),
                            // handled above
                            CountArg::LyapunovSome | CountArg::LyapunovAt => AtlasValue::Undecided,
                        }
                    }
                }
                _ => AtlasValue::Undecided,
            };
            AtlasCell {
                lat_lo: r.cell.lat_lo,
                lat_hi: r.cell.lat_hi,
                lon_lo: r.cell.lon_lo,
                lon_hi: r.cell.lon_hi,
                value,
            }
        })
        .collect();
    let at = rows
        .iter()
        .find_map(|r| r.stability.as_ref())
        .map(|st| short_rational(&st.k_beta))
        .unwrap_or_default();
    let what = match args.count {
        CountArg::B => "orientations realising b".to_string(),
        CountArg::Mirror => "orientations realising the mirror b'".to_string(),
        CountArg::Roots => "distinct real roots of R".to_string(),
        CountArg::LyapunovSome => {
            "orientations realising b Lyapunov-stable for some k.beta".to_string()
        }
        CountArg::LyapunovAt => {
            format!("orientations realising b Lyapunov-stable at k.beta = {at}")
        }
    };
    let j2 = rows[0].j2.clone();
    let title = args.title.clone().unwrap_or_else(|| {
        format!(
            "Certified number of {what} ({} points, J2 = {})",
            rows.len(),
            short_rational(&j2)
        )
    });
    let axes = match args.target {
        TargetArg::B => ORBITAL_FRAME_AXES,
        TargetArg::A => BODY_FRAME_AXES,
    };
    let atlas = Atlas {
        title,
        legend_title: match args.count {
            CountArg::Roots => "real roots".into(),
            CountArg::LyapunovSome | CountArg::LyapunovAt => "Lyapunov-stable".into(),
            _ => "orientations".into(),
        },
        cells,
        projection: match args.projection {
            ProjectionArg::Equirectangular => Projection::Equirectangular,
            ProjectionArg::Mollweide => Projection::Mollweide,
        },
        size: (args.width, args.height),
        x_label: axes.0.into(),
        y_label: axes.1.into(),
    };
    atlas.write(&args.output).map_err(|e| match e {
        resultant_toolkit::plot::PlotError::Format { .. } => usage(e),
        other => CliError::Internal(other.to_string()),
    })?;
    eprintln!("atlas: {} cells -> {}", rows.len(), args.output.display());
    Ok(())
}

fn short_rational(q: &Rational) -> String {
    let s = q.to_string();
    if s.len() <= 24 {
        s
    } else {
        resultant_toolkit::exact::format_significant(q, 8)
    }
}

//! The gyrostat subcommands: `example`, `count`, `solve`, `resultant`.
//!
//! Solving and the JSON contract live in the library ([`Problem::solve`],
//! [`resultant_toolkit::gyrostat::report`]); this file parses arguments and prints text.

use crate::{usage, CliError, OutputFormat};
use clap::{Args, ValueEnum};
use resultant_toolkit::exact::{parse_number, Rational};
use resultant_toolkit::gyrostat::check_number_sizes;
use resultant_toolkit::gyrostat::{
    add_stability, apply_conventions, apply_export, count_report,
    inertia::{InertiaTensor, PrincipalAxes},
    solve_report_moving, Branch, Circle, EulerSequence, FrameOptions, InputError, InputErrorKind,
    InputOptions, Moments, Number, Orbit, OrbitalFrame, Problem, QuaternionOrder, ReportOptions,
    ResultantDetail, SolvePath, SolveReport, SolveRequest, SymbolicSystem, UnitStatus,
};
use resultant_toolkit::gyrostat::{bits_for, export_csv_header, export_csv_rows};
use resultant_toolkit::poly::MPoly;
use resultant_toolkit::roots::{Bound, Interval as RootInterval};
use serde_json::{json, Value};

/// The three vectors of a single case.
#[derive(Args, Debug, Clone)]
pub struct CaseArgs {
    /// Principal moments J1,J2,J3 with 0 < J1 <= J2 <= J3 (integers, fractions like 3/7, decimals;
    /// equal moments: a symmetric body). In any order: the moments are then sorted, the body
    /// axes permuted (a rotation, a with them) and the answers given in your axes again, with a
    /// note. No default: a single case needs --J (or --inertia), --a and --b.
    #[arg(allow_hyphen_values = true, long = "J", value_name = "J1,J2,J3")]
    pub j: Option<String>,
    /// Instead of --J: the full inertia tensor in your body axes, its matrix entries
    /// Ixx,Iyy,Izz,Ixy,Ixz,Iyz (a product of inertia P_xy = int x y dm is Ixy = -P_xy). The
    /// problem is solved in the principal axes (exact when the tensor is diagonal or its
    /// eigenvalues and eigenvectors are rational, otherwise for the principal frame as rounded to
    /// rationals, with a note) and alpha, beta, gamma, k and the quaternion are rotated back.
    /// No default (--J is the usual input).
    #[arg(
        allow_hyphen_values = true,
        long = "inertia",
        value_name = "Ixx,Iyy,Izz,Ixy,Ixz,Iyz",
        conflicts_with = "j"
    )]
    pub inertia: Option<String>,
    /// Accept an --inertia tensor whose largest principal moment exceeds the sum of the other
    /// two (J3 > J1 + J2: no rigid body has one).
    #[arg(long = "allow-nonphysical")]
    pub allow_nonphysical: bool,
    /// Body-fixed unit vector a = a1,a2,a3 (exactly unit unless --normalize). No default.
    #[arg(allow_hyphen_values = true, long = "a", value_name = "a1,a2,a3")]
    pub a: Option<String>,
    /// Orbital-frame unit vector b = a_alpha,a_beta,a_gamma (exactly unit unless --normalize). No
    /// default.
    #[arg(
        allow_hyphen_values = true,
        long = "b",
        value_name = "a_alpha,a_beta,a_gamma"
    )]
    pub b: Option<String>,
    /// Replace a vector that is not exactly unit by a nearby exact rational unit vector (the
    /// vector used and its deviation are printed).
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
    /// The problem as solved (in the principal axes).
    pub fn problem(&self) -> Result<Problem, CliError> {
        Ok(self.problem_and_axes()?.0)
    }

    /// The problem in the principal axes, and the rotation from the user's body axes when it is
    /// not the identity (`--J` unsorted, or `--inertia`).
    pub fn problem_and_axes(&self) -> Result<(Problem, Option<PrincipalAxes>), CliError> {
        let need = |v: &Option<String>, name: &str| -> Result<String, CliError> {
            v.clone().ok_or_else(|| {
                CliError::Usage(format!(
                    "missing --{name}: a case needs --J (or --inertia), --a and --b"
                ))
            })
        };
        let options = InputOptions {
            normalize: self.normalize,
        };
        let sized = |field: &str, v: [Number; 3]| -> Result<[Number; 3], CliError> {
            check_number_sizes(&v).map_err(|m| CliError::Usage(format!("--{field} {m}")))?;
            Ok(v)
        };
        let axes = if let Some(text) = &self.inertia {
            let parts: Vec<Number> = text
                .split(',')
                .map(|t| Number::Text(t.trim().to_string()))
                .collect();
            for chunk in parts.chunks(3) {
                let three: [Number; 3] = std::array::from_fn(|i| {
                    chunk.get(i).cloned().unwrap_or(Number::Text("0".into()))
                });
                sized("inertia", three)?;
            }
            let t = InertiaTensor::parse(text).map_err(|e| CliError::Usage(format!("--{e}")))?;
            t.check_physical(self.allow_nonphysical)
                .map_err(|e| CliError::Usage(format!("--{e}")))?;
            t.principal()
                .map_err(|e| CliError::Usage(format!("--{e}")))?
        } else {
            match self.problem_typed()? {
                Err(e) if e.kind == InputErrorKind::MomentsNotStrictlyOrdered => {
                    let j = sized("J", split3("J", &need(&self.j, "J")?)?)?;
                    let t = InertiaTensor::from_numbers([
                        j[0].clone(),
                        j[1].clone(),
                        j[2].clone(),
                        Number::Exact(Rational::from(0u32)),
                        Number::Exact(Rational::from(0u32)),
                        Number::Exact(Rational::from(0u32)),
                    ])
                    .map_err(|e| CliError::Usage(format!("--J: {}", e.message)))?;
                    t.principal()
                        .map_err(|e| CliError::Usage(format!("--J: {}", e.message)))?
                }
                other => {
                    return other
                        .map(|p| (p, None))
                        .map_err(|e| CliError::Usage(e.to_string()))
                }
            }
        };
        let p = axes
            .problem(
                sized("a", split3("a", &need(&self.a, "a")?)?)?,
                sized("b", split3("b", &need(&self.b, "b")?)?)?,
                options,
            )
            .map_err(|e| CliError::Usage(e.to_string()))?;
        Ok((p, (!axes.is_identity()).then_some(axes)))
    }

    /// The problem as given: a usage error (missing option, oversized number) outside, the
    /// model's typed [`InputError`] inside (so that callers can dispatch on its kind).
    fn problem_typed(&self) -> Result<Result<Problem, InputError>, CliError> {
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
        Ok(Problem::from_numbers(
            sized("J", split3("J", &need(&self.j, "J")?)?)?,
            sized("a", split3("a", &need(&self.a, "a")?)?)?,
            sized("b", split3("b", &need(&self.b, "b")?)?)?,
            InputOptions {
                normalize: self.normalize,
            },
        ))
    }
}

fn parse_frame(s: &str) -> Result<OrbitalFrame, String> {
    s.parse()
        .map_err(|e: resultant_toolkit::gyrostat::ConventionError| e.to_string())
}

fn parse_order(s: &str) -> Result<QuaternionOrder, String> {
    s.parse()
        .map_err(|e: resultant_toolkit::gyrostat::ConventionError| e.to_string())
}

fn parse_euler(s: &str) -> Result<EulerSequence, String> {
    s.parse()
        .map_err(|e: resultant_toolkit::gyrostat::ConventionError| e.to_string())
}

/// The attitude conventions of the output (`docs/conventions.md`), shared by `solve`,
/// `equilibria` and their batch modes.
#[derive(Args, Debug, Clone)]
pub struct FrameArgs {
    /// The orbital frame the attitude (quaternion, DCM, --euler angles) is relative to:
    /// vnc (the paper's alpha, beta, gamma: x along-track, y orbit normal, z radial outward; the
    /// default), rsw = qsw = lvlh = ntw (x radial outward, y along-track, z orbit normal),
    /// lvlh-ccsds (x along-track, y minus the orbit normal, z nadir), tnw (x along-track,
    /// y towards the Earth, z orbit normal). Giving it also prints the DCM (key "dcm":
    /// v_body = dcm v_frame, rows are body axes in frame coordinates). alpha, beta, gamma and
    /// k stay body-frame vectors. Applies to every --batch line.
    #[arg(long, value_name = "FRAME", value_parser = parse_frame)]
    pub frame: Option<OrbitalFrame>,
    /// Quaternion order: wxyz (scalar first, the default) or xyzw (scalar last, as scipy, ROS
    /// and Eigen print it). Either way Hamilton's quaternion (ij = k) of the body relative to
    /// the frame: v_body = q v_frame q^-1 (frame coordinates to body coordinates), w >= 0.
    #[arg(long = "quaternion", value_name = "ORDER", default_value = "wxyz", value_parser = parse_order)]
    pub quaternion: QuaternionOrder,
    /// Euler angles of the body relative to the frame, in degrees (key "euler_deg"): 321
    /// (yaw, pitch, roll: dcm = R1(roll) R2(pitch) R3(yaw)), 313 (phi, theta, psi: dcm =
    /// R3(psi) R1(theta) R3(phi)) or 123 (phi, theta, psi: dcm = R3(psi) R2(theta) R1(phi)).
    /// Default: no Euler angles printed.
    #[arg(long, value_name = "SEQ", value_parser = parse_euler)]
    pub euler: Option<EulerSequence>,
}

impl FrameArgs {
    /// The library's options of these flags.
    pub fn options(&self) -> FrameOptions {
        FrameOptions {
            frame: self.frame.unwrap_or_default(),
            order: self.quaternion,
            euler: self.euler,
            dcm: self.frame.is_some(),
        }
    }
}

/// `--export-format`.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum ExportFormat {
    /// The solve JSON with an "export" object in every orientation.
    Json,
    /// A header line and one CSV line per orientation (single case only).
    Csv,
}

/// `solve --export`: initial conditions for a simulator.
#[derive(Args, Debug, Clone)]
pub struct ExportArgs {
    /// Add the initial conditions of a simulation to every orientation (key "export": the
    /// attitude quaternion relative to --frame, the body rate omega*beta in rad/s (body frame),
    /// the rotor momentum omega*k in N m s for J in kg m^2, the orbit rate). Needs the orbit:
    /// --mean-motion, --altitude-km, or --r with --v.
    #[arg(long)]
    pub export: bool,
    /// The orbit rate omega of the circular orbit, rad/s (no default: one of --mean-motion,
    /// --altitude-km, --r/--v is needed with --export).
    #[arg(long = "mean-motion", value_name = "RAD_S", allow_hyphen_values = true)]
    pub mean_motion: Option<String>,
    /// The altitude of the circular Earth orbit, km: omega = sqrt(mu/(R_E + H)^3),
    /// mu = 398600.4418 km^3/s^2, R_E = 6378.137 km. No default.
    #[arg(long = "altitude-km", value_name = "H", allow_hyphen_values = true)]
    pub altitude_km: Option<String>,
    /// Inertial position, km (with --v): the orbit frame is built from r and v, omega =
    /// |r x v|/|r|^2, and "quaternion_inertial" (the attitude relative to that inertial frame)
    /// is added. The orbit must be circular: eccentricity <= 1e-3. No default.
    #[arg(long = "r", value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub r: Option<String>,
    /// Inertial velocity, km/s (with --r). No default.
    #[arg(long = "v", value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub v: Option<String>,
    /// The export's format: json or csv (csv: a header and one line per orientation).
    #[arg(long = "export-format", value_enum, default_value_t = ExportFormat::Json)]
    pub export_format: ExportFormat,
}

impl ExportArgs {
    /// The orbit of `--export`, `None` without it; usage errors for orbit options without
    /// `--export`, for none or several of them, and for bad values.
    pub fn orbit(&self, digits: usize) -> Result<Option<Orbit>, CliError> {
        if !self.export {
            for (given, name) in [
                (self.mean_motion.is_some(), "mean-motion"),
                (self.altitude_km.is_some(), "altitude-km"),
                (self.r.is_some(), "r"),
                (self.v.is_some(), "v"),
                (self.export_format != ExportFormat::Json, "export-format"),
            ] {
                if given {
                    return Err(usage(format!("--{name} needs --export")));
                }
            }
            return Ok(None);
        }
        Orbit::from_flags(
            self.mean_motion.as_deref(),
            self.altitude_km.as_deref(),
            self.r.as_deref(),
            self.v.as_deref(),
            bits_for(digits),
        )
        .map(Some)
        .map_err(|e| usage(e.to_string()))
    }
}

/// The output formats of `count` and `solve` (LaTeX is `resultant`'s only).
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum CaseFormat {
    /// Human-readable text.
    Text,
    /// JSON (`docs/solve.schema.json`).
    Json,
}

/// `--resultant`: how much of R a solve report carries.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum ResultantArg {
    /// Degrees and the exact coefficients (hundreds of digits each for float inputs).
    Exact,
    /// degree, squarefree_degree and factor_degrees, without coeffs.
    Summary,
    /// "resultant": null.
    None,
}

impl From<ResultantArg> for ResultantDetail {
    fn from(r: ResultantArg) -> Self {
        match r {
            ResultantArg::Exact => ResultantDetail::Exact,
            ResultantArg::Summary => ResultantDetail::Summary,
            ResultantArg::None => ResultantDetail::None,
        }
    }
}

/// `--path`: which algorithm may answer.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum PathArg {
    /// The float filter first, exact arithmetic where it declines or cannot certify the digits.
    Auto,
    /// Exact arithmetic only (same answers, slower).
    Exact,
}

impl From<PathArg> for SolvePath {
    fn from(p: PathArg) -> Self {
        match p {
            PathArg::Auto => SolvePath::Auto,
            PathArg::Exact => SolvePath::Exact,
        }
    }
}

/// What one solve prints: the request and the report options.
#[derive(Clone, Debug)]
pub struct SolveSettings {
    pub digits: usize,
    pub path: SolvePath,
    pub resultant: ResultantDetail,
    /// Add the stability analysis to every orientation (`--stability`).
    pub stability: bool,
    /// The attitude conventions (`--frame`, `--quaternion`, `--euler`).
    pub frame: FrameOptions,
    /// The orbit of `--export`.
    pub export: Option<Orbit>,
}

/// Solves `p` and arranges the report (`id` first in batch mode).
pub fn solve_case(
    p: &Problem,
    k_beta: &Rational,
    settings: &SolveSettings,
    id: Option<Value>,
    stability: bool,
) -> SolveReport {
    solve_case_in_axes(p, None, k_beta, settings, id, stability)
}

/// [`solve_case`] with the answers rotated from the principal axes of `p` to the user's body
/// axes (`axes`), and the note saying so.
pub fn solve_case_in_axes(
    p: &Problem,
    axes: Option<&PrincipalAxes>,
    k_beta: &Rational,
    settings: &SolveSettings,
    id: Option<Value>,
    stability: bool,
) -> SolveReport {
    let request = SolveRequest {
        k_beta: k_beta.clone(),
        digits: settings.digits,
        path: settings.path,
    };
    let mut solution = p.solve(&request);
    if let Some(axes) = axes {
        solution = axes.rotate_solution(p, &solution, k_beta);
    }
    let options = ReportOptions {
        resultant: settings.resultant,
        id,
    };
    let mut report = solve_report_moving(p, &mut solution, k_beta, &options);
    if settings.stability || stability {
        add_stability(&mut report, p, k_beta, settings.digits);
    }
    apply_conventions(&mut report, &solution, &settings.frame);
    if let Some(orbit) = &settings.export {
        apply_export(&mut report, &solution, &settings.frame, orbit);
    }
    if let Some(note) = axes.and_then(PrincipalAxes::note) {
        report.note = Some(match report.note.take() {
            Some(n) => format!("{n}; {note}"),
            None => note,
        });
    }
    report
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

/// The vectors replaced by `--normalize`, as lines `a = (..) (exact), deviation ..`.
fn normalized_lines(p: &Problem) -> Vec<String> {
    let mut lines = Vec::new();
    for (name, v, st) in [("a", p.a(), p.a_status()), ("b", p.b(), p.b_status())] {
        if let UnitStatus::Normalized { deviation } = st {
            lines.push(format!(
                "{name} used = ({}, {}, {}) (exactly unit; deviation from the input {deviation:.3e})",
                v[0], v[1], v[2]
            ));
        }
    }
    lines
}

fn print_text(p: &Problem, report: &SolveReport, show_resultant: bool) {
    if show_resultant {
        let r = p.resultant();
        println!("R(y) = Res_x(F1, F2), lowest degree first:");
        for (i, c) in r.coeffs().iter().enumerate() {
            println!("  y^{i}: {c}");
        }
        if let Some(res) = &report.resultant {
            println!(
                "square-free degree {}, factor degrees {:?}",
                res.squarefree_degree
                    .map_or("-".to_string(), |d| d.to_string()),
                res.factor_degrees
            );
        }
        println!();
    }
    for line in normalized_lines(p) {
        println!("{line}");
    }
    let c = &report.counts;
    println!(
        "certified counts: distinct real roots of R = {}, orientations for b = {}, for the mirror = {}",
        c.real_roots.map_or("not applicable".to_string(), |n| n.to_string()),
        c.orientations_b,
        c.orientations_mirror
    );
    if let Some(n) = &report.note {
        println!("note: {n}");
    }
    let c = &report.conventions;
    if c.frame != "vnc" || c.quaternion_order != "wxyz" || c.euler.is_some() {
        println!(
            "attitude relative to {} ({}); quaternion {} (Hamilton, v_body = q v_frame q^-1){}",
            c.frame,
            c.frame_axes,
            c.quaternion_order,
            c.euler
                .map_or(String::new(), |e| format!("; Euler {e} in degrees"))
        );
    }
    for (i, o) in report.orientations.iter().enumerate() {
        println!();
        let branch = o.branch;
        println!(
            "orientation {} ({branch} branch, realises {}): y = {}, x = {}{}{}",
            i + 1,
            o.realises,
            o.y.as_deref().unwrap_or("-"),
            o.x.as_deref().unwrap_or("-"),
            if branch.starts_with("group") {
                format!(" [{}]", branch_description(branch))
            } else {
                String::new()
            },
            if o.multiplicity >= 2 {
                format!(" (y is a root of R of multiplicity {})", o.multiplicity)
            } else {
                String::new()
            }
        );
        let rows: [(&str, &[String]); 5] = [
            ("alpha", &o.alpha),
            ("beta", &o.beta),
            ("gamma", &o.gamma),
            ("k", &o.k),
            ("quaternion", &o.quaternion),
        ];
        for (key, vals) in rows {
            println!("  {key:<10} = ({})", vals.join(", "));
        }
        if let Some(dcm) = &o.dcm {
            let rows: Vec<String> = dcm.iter().map(|r| format!("({})", r.join(", "))).collect();
            println!("  dcm        = ({})", rows.join(", "));
        }
        if let Some(angles) = &o.euler_deg {
            let a: Vec<&str> = angles
                .iter()
                .map(|a| a.as_deref().unwrap_or("undecided"))
                .collect();
            println!("  euler_deg  = ({})", a.join(", "));
        }
        if let Some(e) = &o.export {
            println!(
                "  export     : frame {}, quaternion ({}), omega_body_rad_s ({}), rotor_momentum_Nms ({}), orbit_rate_rad_s {}",
                e.frame,
                e.quaternion.join(", "),
                e.omega_body_rad_s.join(", "),
                e.rotor_momentum_nms.join(", "),
                e.orbit_rate_rad_s
            );
            if let Some(qi) = &e.quaternion_inertial {
                println!("  export     : quaternion_inertial ({})", qi.join(", "));
            }
        }
        println!("  residual   = {}", o.residual);
    }
}

/// The worked example of the reference notes.
fn example_problem() -> Result<Problem, CliError> {
    Problem::from_numbers(
        ["1", "2", "3"].map(Into::into),
        ["2/7", "3/7", "6/7"].map(Into::into),
        ["1/9", "4/9", "8/9"].map(Into::into),
        InputOptions::default(),
    )
    .map_err(|e| CliError::Internal(e.to_string()))
}

/// Options of `example`.
#[derive(Args, Debug)]
pub struct ExampleArgs {
    /// Output format: text for a person, json for a machine (the `solve --format json` object
    /// of the worked example, at 20 digits, with the exact resultant).
    #[arg(long, value_enum, default_value_t = CaseFormat::Text)]
    pub format: CaseFormat,
}

/// `resultant-cli example`.
pub fn run_example(args: &ExampleArgs) -> Result<(), CliError> {
    let p = example_problem()?;
    let settings = SolveSettings {
        digits: 20,
        path: SolvePath::Auto,
        resultant: ResultantDetail::Exact,
        stability: false,
        frame: FrameOptions::default(),
        export: None,
    };
    let zero = Rational::from(0u32);
    let report = solve_case(&p, &zero, &settings, None, false);
    match args.format {
        CaseFormat::Json => println!("{}", to_json_line(&report)?),
        CaseFormat::Text => {
            println!(
                "Worked example: J = (1, 2, 3), a = (2/7, 3/7, 6/7), b = (1/9, 4/9, 8/9), k.beta = 0"
            );
            println!();
            print_text(&p, &report, true);
        }
    }
    Ok(())
}

/// One JSON line of a serde value.
pub fn to_json_line<T: serde::Serialize>(v: &T) -> Result<String, CliError> {
    serde_json::to_string(v).map_err(|e| CliError::Internal(format!("serialising JSON: {e}")))
}

/// Checks `--digits` (1..=1000).
fn check_digits(digits: usize) -> Result<(), CliError> {
    if digits == 0 || digits > 1000 {
        return Err(CliError::Usage(format!(
            "--digits must be between 1 and 1000, got {digits}"
        )));
    }
    Ok(())
}

/// Opens `--batch FILE` (`-` for standard input).
fn batch_input(file: &str) -> Result<Box<dyn std::io::Read + Send>, CliError> {
    if file == "-" {
        return Ok(Box::new(std::io::stdin()));
    }
    std::fs::File::open(file)
        .map(|f| Box::new(f) as Box<dyn std::io::Read + Send>)
        .map_err(|e| CliError::Usage(format!("--batch {file}: {e}")))
}

/// Options of `solve`.
#[derive(Args, Debug)]
pub struct SolveArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Solve many cases: one JSON object per line from FILE (`-` for standard input), one JSON
    /// line out per input, in input order (`docs/cli.md`). Default: one case from --J, --a, --b.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["j", "a", "b", "inertia"])]
    pub batch: Option<String>,
    /// Worker threads for --batch (output order is unchanged).
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    /// The free component k.beta of the gyrostatic moment.
    #[arg(long = "k-beta", default_value = "0", allow_hyphen_values = true)]
    pub k_beta: String,
    /// Significant digits of every printed value (each certified from its enclosure).
    #[arg(long, default_value_t = 20)]
    pub digits: usize,
    /// How much of R the JSON output carries: exact (degrees and exact coefficients), summary
    /// (degrees only) or none ("resultant": null).
    #[arg(long, value_enum, default_value_t = ResultantArg::Exact)]
    pub resultant: ResultantArg,
    /// Which algorithm may answer: auto (the float filter first) or exact (filter off; the
    /// same output, slower).
    #[arg(long, value_enum, default_value_t = PathArg::Auto)]
    pub path: PathArg,
    /// Add the certified stability analysis to every orientation (JSON key "stability": the
    /// verdict at --k-beta and the k.beta ranges of each verdict; `resultant-cli stability`).
    /// In --batch, for every line (a line can also ask with "stability": true). Needs exactly
    /// unit a and b; costs up to seconds per case.
    #[arg(long)]
    pub stability: bool,
    /// Output format: text for a person, json for a machine (--batch always writes JSON lines).
    #[arg(long, value_enum, default_value_t = CaseFormat::Text)]
    pub format: CaseFormat,
    #[command(flatten)]
    pub frames: FrameArgs,
    #[command(flatten)]
    pub export: ExportArgs,
}

pub fn run_solve(args: &SolveArgs) -> Result<(), CliError> {
    check_digits(args.digits)?;
    let settings = SolveSettings {
        digits: args.digits,
        path: args.path.into(),
        resultant: args.resultant.into(),
        stability: args.stability,
        frame: args.frames.options(),
        export: args.export.orbit(args.digits)?,
    };
    let csv = args.export.export && args.export.export_format == ExportFormat::Csv;
    if csv && args.batch.is_some() {
        return Err(usage(
            "--export-format csv is for a single case (--batch writes JSON lines)".to_string(),
        ));
    }
    if let Some(file) = &args.batch {
        let stdout = std::io::stdout();
        let mut out = stdout.lock();
        let normalize = args.case.normalize;
        return crate::batch::run_batch(
            batch_input(file)?,
            &mut out,
            args.jobs,
            |case, out| {
                let report = solve_case_in_axes(
                    &case.problem,
                    case.axes.as_ref(),
                    &case.k_beta,
                    &settings,
                    Some(case.id.clone()),
                    case.stability,
                );
                out.push_str(&report.to_json_string());
            },
            normalize,
        );
    }
    let (p, axes) = args.case.problem_and_axes()?;
    let k_beta =
        parse_number(&args.k_beta).map_err(|e| CliError::Usage(format!("--k-beta: {e}")))?;
    let report = solve_case_in_axes(&p, axes.as_ref(), &k_beta, &settings, None, false);
    if csv {
        println!(
            "{}",
            export_csv_header(
                settings.frame.order,
                settings
                    .export
                    .as_ref()
                    .is_some_and(|o| o.inertial.is_some())
            )
        );
        for row in export_csv_rows(&report) {
            println!("{row}");
        }
        return Ok(());
    }
    match args.format {
        CaseFormat::Json => println!("{}", to_json_line(&report)?),
        CaseFormat::Text => print_text(&p, &report, false),
    }
    Ok(())
}

/// Options of `count`.
#[derive(Args, Debug)]
pub struct CountArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Count many cases: the JSON-lines input of `solve --batch` from FILE (`-` for standard
    /// input); one line out per input, in input order:
    /// {"id", "ok": true, "counts": {..}, "continuum", "proved_by": "filter"|"exact"}. Default:
    /// one case from --J, --a, --b.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["j", "a", "b", "inertia", "intervals", "no_filter"])]
    pub batch: Option<String>,
    /// Worker threads for --batch (output order is unchanged).
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    /// Also count the distinct real roots of R with LO <= y <= HI (exact rationals or
    /// decimals; `-inf` / `inf` for an unbounded end). Repeatable. Default: none.
    #[arg(long = "interval", value_name = "LO,HI", allow_hyphen_values = true)]
    pub intervals: Vec<String>,
    /// Exact arithmetic only: switch the float filter off (same counts, slower).
    #[arg(long)]
    pub no_filter: bool,
    /// Output format: text for a person, json for a machine.
    #[arg(long, value_enum, default_value_t = CaseFormat::Text)]
    pub format: CaseFormat,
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
    if let Some(file) = &args.batch {
        let stdout = std::io::stdout();
        let mut out = stdout.lock();
        return crate::batch::run_batch(
            batch_input(file)?,
            &mut out,
            args.jobs,
            |case, out| {
                // the bytes serde_json would print (CountReport::to_json_line), written directly
                count_report(&case.problem, Some(case.id.clone())).write_json_line(out)
            },
            args.case.normalize,
        );
    }
    let (p, axes) = args.case.problem_and_axes()?;
    let axes_note = axes.as_ref().and_then(PrincipalAxes::note);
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
        CaseFormat::Json => {
            use resultant_toolkit::gyrostat::{CountCaseReport, CountInput, IntervalCount};
            let zero = Rational::from(0u32);
            let input = resultant_toolkit::gyrostat::InputEcho::of(&p, &zero);
            let mut notes = normalized_lines(&p);
            notes.extend(axes_note.clone());
            let out = CountCaseReport {
                real_roots: c.real_roots,
                orientations_b: c.orientations_b,
                orientations_mirror: c.orientations_mirror,
                continuum: c.continuum,
                real_roots_in_condition4: condition4,
                intervals: in_intervals
                    .iter()
                    .map(|(label, n)| IntervalCount {
                        interval: label.clone(),
                        real_roots: *n,
                    })
                    .collect(),
                path: if args.no_filter || declined.is_some() {
                    "exact"
                } else {
                    "filter"
                },
                filter_declined: declined.map(|w| w.to_string()),
                input: CountInput {
                    j: input.j,
                    a: input.a,
                    b: input.b,
                },
                note: (!notes.is_empty()).then(|| notes.join("; ")),
            };
            println!(
                "{}",
                serde_json::to_string(&out).expect("the count report serialises")
            );
        }
        CaseFormat::Text => {
            for line in normalized_lines(&p) {
                println!("{line}");
            }
            if let Some(n) = &axes_note {
                println!("note: {n}");
            }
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
        if p.symmetry() != resultant_toolkit::gyrostat::Symmetry::Triaxial {
            return Err(crate::usage(
                "J: two moments are equal (a symmetric body): F1, F2 and R assume J1 < J2 < J3 \
                 and do not describe every orientation; `count` and `solve` solve a symmetric \
                 body by the circle method (docs/theory.md, \"Symmetric bodies\")",
            ));
        }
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

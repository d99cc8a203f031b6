//! `resultant-cli`: the command-line face of resultant-toolkit.
//!
//! Exit codes: 0 success; 2 usage or input errors; 1 internal failure.

mod batch;
mod equilibria;
mod gyrostat_cmd;
mod magnetic;
mod polytools;
mod rotation;
mod stability_cmd;
mod sweep;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand, ValueEnum};
use std::process::ExitCode;

/// The process's allocator. The exact arithmetic allocates a limb vector for nearly every big
/// integer it touches, and the batch modes do so from several threads at once: mimalloc's
/// thread-local free lists cut both the per-allocation cost and the contention between the
/// workers (docs/performance.md, "The allocator of the command line"). The library itself
/// leaves the choice to its user.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

#[derive(Parser)]
#[command(
    name = "resultant-cli",
    version,
    about = "Certified resultants and real roots for satellite attitude dynamics"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// Output formats.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum OutputFormat {
    /// Human-readable text.
    Text,
    /// JSON.
    Json,
    /// LaTeX.
    Latex,
}

#[derive(Subcommand)]
enum Command {
    /// The worked example: J = (1,2,3), a = (2/7,3/7,6/7), b = (1/9,4/9,8/9): R, certified counts, every orientation.
    Example(gyrostat_cmd::ExampleArgs),
    /// Certified counts for one case: real roots of R, orientations for b and for the mirror.
    Count(gyrostat_cmd::CountArgs),
    /// Every equilibrium orientation for one case, with alpha, beta, gamma, k, quaternion and residual.
    Solve(gyrostat_cmd::SolveArgs),
    /// F1, F2 and the exact resultant R(y) for one case, its square-free part and its split Q_b Q_b'.
    Resultant(gyrostat_cmd::ResultantArgs),
    /// Averaged evolution of a fast-spinning satellite with drag (paper 002).
    Rotation(Box<rotation::RotationArgs>),
    /// Paper 001: magneto-gravitational stabilisation regimes and their certified stability.
    Magnetic(magnetic::MagneticArgs),
    /// Certified counts over a grid of directions for b (or a): parallel, streamed CSV/JSON Lines, --resume, --shard I/N; `sweep merge` checks and joins shard files.
    Sweep(sweep::SweepArgs),
    /// Certified stability of every orientation of one case and the k.beta ranges of each verdict.
    ///
    /// It prints no attitude (no quaternion, DCM or Euler angles): the verdicts, the eigenvalues
    /// of C and the k.beta ranges do not depend on a choice of frame, so --frame, --quaternion
    /// and --euler do not apply here. For the attitudes with their verdicts use
    /// `solve --stability` (which takes them).
    Stability(stability_cmd::StabilityArgs),
    /// Figures: `plot atlas` (a sweep output on the sphere), `plot bifurcation` (counts against
    /// kappa), `plot stability` (k.beta verdicts per orientation); PNG or SVG by extension.
    #[command(subcommand)]
    Plot(sweep::PlotCommand),
    /// Distinct real roots of any polynomial: isolating intervals, multiplicities, certified values.
    Roots(polytools::RootsArgs),
    /// Res_x(f, g) of two multivariate polynomials (the other variables stay symbolic).
    Res(polytools::ResArgs),
    /// The Sturm sequence of a polynomial and its sign variations at -inf, +inf and given points.
    Sturm(polytools::SturmArgs),
    /// The numbers of real roots of p at which q > 0, q = 0, q < 0.
    Tarski(polytools::TarskiArgs),
    /// The direct problem: every relative equilibrium for given J and k, certified; --batch; --bifurcations along a ray.
    Equilibria(equilibria::EquilibriaArgs),
}

/// An error of the command line: usage/input (exit 2) or internal (exit 1).
#[derive(Debug)]
pub enum CliError {
    /// Bad usage or input; the message says how to fix it.
    Usage(String),
    /// An internal failure.
    Internal(String),
}

/// A usage error with this message (exit code 2).
pub fn usage(e: impl std::fmt::Display) -> CliError {
    CliError::Usage(e.to_string())
}

/// `Cli::parse()`, step for step (the same help, errors and exit codes), except that the
/// command tree and the matches are not dropped: the process is about to exit and freeing
/// clap's whole tree cost about a tenth of a one-line batch's start-up.
fn parse_args() -> Cli {
    let mut command = Cli::command();
    let mut matches = match command.try_get_matches_from_mut(std::env::args_os()) {
        Ok(m) => m,
        Err(e) => e.exit(),
    };
    let cli = match Cli::from_arg_matches_mut(&mut matches) {
        Ok(cli) => cli,
        Err(e) => e.format(&mut Cli::command()).exit(),
    };
    std::mem::forget(matches);
    std::mem::forget(command);
    cli
}

fn main() -> ExitCode {
    // Behave like a Unix filter: exit quietly when the reader of stdout goes away (`| head`).
    #[cfg(unix)]
    // SAFETY: restoring the default disposition of SIGPIPE before any thread is started.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let cli = parse_args();
    let result = match cli.command {
        Command::Example(a) => gyrostat_cmd::run_example(&a),
        Command::Count(a) => gyrostat_cmd::run_count(&a),
        Command::Solve(a) => gyrostat_cmd::run_solve(&a),
        Command::Resultant(a) => gyrostat_cmd::run_resultant(&a),
        Command::Sweep(a) => sweep::run_sweep(&a),
        Command::Stability(a) => stability_cmd::run_stability(&a),
        Command::Plot(c) => sweep::run_plot(&c),
        Command::Roots(a) => polytools::run_roots(&a),
        Command::Res(a) => polytools::run_res(&a),
        Command::Sturm(a) => polytools::run_sturm(&a),
        Command::Tarski(a) => polytools::run_tarski(&a),
        Command::Rotation(args) => rotation::run(*args),
        Command::Magnetic(a) => magnetic::run(&a),
        Command::Equilibria(a) => equilibria::run(&a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError::Usage(m)) => {
            eprintln!("error: {m}");
            ExitCode::from(2)
        }
        Err(CliError::Internal(m)) => {
            eprintln!("internal error: {m}");
            ExitCode::from(1)
        }
    }
}

//! `resultant-cli`: the command-line face of resultant-toolkit.
//!
//! Exit codes: 0 success; 2 usage or input errors; 1 internal failure.

mod magnetic;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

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

#[derive(Subcommand)]
enum Command {
    /// Prints a short self-test of the exact core (placeholder until the gyrostat example lands).
    Example,
    /// Paper 001: magneto-gravitational stabilisation regimes and their certified stability.
    Magnetic(magnetic::MagneticArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result: anyhow::Result<()> = match cli.command {
        Command::Example => {
            println!("resultant-toolkit {}", env!("CARGO_PKG_VERSION"));
            Ok(())
        }
        Command::Magnetic(a) => magnetic::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(1)
        }
    }
}

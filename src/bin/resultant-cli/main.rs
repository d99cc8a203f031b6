//! `resultant-cli`: the command-line face of resultant-toolkit.
//!
//! Exit codes: 0 success; 2 usage or input errors; 1 internal failure.

mod rotation;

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
    /// Averaged evolution of a fast-spinning satellite with drag (paper 002).
    Rotation(Box<rotation::RotationArgs>),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result: anyhow::Result<()> = match cli.command {
        Command::Example => {
            println!("resultant-toolkit {}", env!("CARGO_PKG_VERSION"));
            Ok(())
        }
        Command::Rotation(args) => rotation::run(*args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(1)
        }
    }
}

//! `agvsim`: the command line of the orchestrator.
use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "agvsim",
    version,
    about = "Co-simulation of differential-drive AGVs with FMI 2.0 units"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Variables (causality, type, unit, start, description) and capability
    /// flags of an FMU.
    Inspect { fmu: PathBuf },
}

fn main() -> ExitCode {
    match Cli::parse().command {
        Command::Inspect { fmu } => match fmi2::import::Fmu::load(&fmu) {
            Ok(fmu) => {
                print!("{}", orchestrator::inspect::report(fmu.model_description()));
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("agvsim: {e}");
                ExitCode::FAILURE
            }
        },
    }
}

//! `agvsim`: the command line, parsed by clap and handed to the commands.
// The clap help texts (doc comments) give units in brackets, like [kg].
#![allow(rustdoc::broken_intra_doc_links)]
use agvsim::options::OpenReport;
use agvsim::{design, envelope, fit, inverse, plan, report, run, sweep};
use agvsim_engine::load::{self, Overrides};
use clap::{CommandFactory, Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "agvsim",
    version = agvsim_engine::VERSION,
    about = "Co-simulation of differential-drive AGVs with FMI 2.0 units"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(clap::Args)]
struct Changes {
    /// Stop time [s].
    #[arg(long)]
    stop: Option<f64>,
    /// Macro step [s].
    #[arg(long)]
    step: Option<f64>,
    /// gauss-seidel or jacobi.
    #[arg(long)]
    algorithm: Option<String>,
    /// Worker threads for Jacobi.
    #[arg(long)]
    threads: Option<usize>,
    /// component.variable=value: a parameter or an input's start value.
    #[arg(long = "set", value_name = "COMP.VAR=VALUE")]
    set: Vec<String>,
    /// The robot file replacing the system's `robot` (relative to here).
    #[arg(long, value_name = "FILE")]
    robot: Option<PathBuf>,
}

impl From<Changes> for Overrides {
    fn from(c: Changes) -> Self {
        Self {
            stop: c.stop,
            step: c.step,
            algorithm: c.algorithm,
            threads: c.threads,
            set: c.set,
            robot: c.robot,
        }
    }
}

#[derive(Subcommand)]
enum Command {
    /// Runs a system: DIR/results.csv, DIR/summary.json, its plots and
    /// DIR/report.html.
    Run {
        system: PathBuf,
        /// Output directory.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// No progress bar, no summary line.
        #[arg(long)]
        quiet: bool,
        #[command(flatten)]
        changes: Changes,
        #[command(flatten)]
        open: OpenReport,
    },
    /// Validates a system and lists its unconnected inputs.
    Check {
        system: PathBuf,
        #[command(flatten)]
        changes: Changes,
    },
    /// Variables (causality, type, unit, start, description) and capability
    /// flags of an FMU.
    Inspect { fmu: PathBuf },
    /// Inverse dynamics along a profile: DIR/inverse.csv (forces, torques,
    /// friction use, safety per sample) and five plots.
    Inverse {
        #[command(flatten)]
        options: inverse::InverseOptions,
        #[command(flatten)]
        open: OpenReport,
    },
    /// Safe acceleration and speed limits per load case and heading on the
    /// slope: DIR/envelope.csv, a table, and the safe region per load case.
    Envelope {
        #[command(flatten)]
        options: envelope::EnvelopeOptions,
        #[command(flatten)]
        open: OpenReport,
    },
    /// The fastest safe speed along a path (test4, lap or a path file):
    /// DIR/plan.csv, summary.json, three plots and report.html.
    Plan {
        #[command(flatten)]
        options: plan::PlanOptions,
        #[command(flatten)]
        open: OpenReport,
    },
    /// Writes a system (TOML or SSP) as an SSP 1.0 archive or as an SSP
    /// source directory, or packs an SSP source directory with its FMUs.
    ExportSsp {
        system: PathBuf,
        /// The .ssp archive to write.
        #[arg(long, required_unless_present = "source_dir")]
        out: Option<PathBuf>,
        /// Write the SSD and .ssv files into DIR instead (no FMUs).
        #[arg(long, value_name = "DIR", conflicts_with = "out")]
        source_dir: Option<PathBuf>,
        /// The SSD's file name in --source-dir.
        #[arg(long, default_value = "SystemStructure.ssd", requires = "source_dir")]
        ssd: String,
        /// Where a source directory's FMUs are (e.g. target/fmus).
        #[arg(long)]
        fmus: Option<PathBuf>,
        /// The robot file replacing the system's `robot` (relative to here).
        #[arg(long, value_name = "FILE")]
        robot: Option<PathBuf>,
    },
    /// Speed-controller design (ch. 7.3-7.4): requirements, continuous and
    /// sampled loop analysis or synthesis; DIR/report.md, plots, controller.toml.
    Design {
        #[command(flatten)]
        options: design::DesignOptions,
        #[command(flatten)]
        open: OpenReport,
    },
    /// Transmission friction lines from lifted-wheel tests (ch. 6.1, eq.
    /// 6.4): DIR/friction.toml (robot-file tables) and DIR/friction.svg.
    Fit(fit::FitOptions),
    /// Runs the cases of a sweep file in parallel: DIR/runs.csv (one row
    /// per run: swept values, metrics, verdict), DIR/sweep.json, plots.
    Sweep {
        #[command(flatten)]
        options: sweep::SweepOptions,
        #[command(flatten)]
        open: OpenReport,
    },
    /// Prints the shell's completion script for agvsim, e.g. `agvsim
    /// completions bash > ~/.local/share/bash-completion/completions/agvsim`.
    Completions { shell: clap_complete::Shell },
}

/// The system at `path` with `overrides`, its error as text.
fn load(
    path: &std::path::Path,
    overrides: &Overrides,
) -> Result<agvsim_engine::system::System, String> {
    load::load(path, overrides).map_err(|e| e.to_string())
}

/// Writes the completion script for `shell` to stdout; a reader that
/// stops early (`| head`) is no error.
fn completions(shell: clap_complete::Shell) -> Result<(), String> {
    use std::io::Write;
    let mut script = Vec::new();
    clap_complete::generate(shell, &mut Cli::command(), "agvsim", &mut script);
    match std::io::stdout().write_all(&script) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(format!("stdout: {e}")),
        _ => Ok(()),
    }
}

fn main() -> ExitCode {
    let command = Cli::parse().command;
    // `--open` opens the report the command wrote, however it ended: a
    // failed run's report says why it failed.
    let open = match &command {
        Command::Run { open, .. }
        | Command::Inverse { open, .. }
        | Command::Envelope { open, .. }
        | Command::Plan { open, .. }
        | Command::Design { open, .. }
        | Command::Sweep { open, .. } => open.open,
        _ => false,
    };
    let code = match dispatch(command) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("agvsim: {e}");
            ExitCode::FAILURE
        }
    };
    if open {
        report::open_written();
    }
    code
}

/// Runs `command`: the exit code, or the error to print.
fn dispatch(command: Command) -> Result<ExitCode, String> {
    let result = match command {
        Command::Run { system, out, quiet, changes, open: _ } => {
            return run::run(&system, &out, &changes.into(), quiet);
        }
        Command::Check { system, changes } => run::check(&system, &changes.into()),
        Command::Inspect { fmu } => {
            agvsim_engine::inspect::inspect(&fmu).map(|report| print!("{report}"))
        }
        Command::Inverse { options, .. } => inverse::run(&options),
        Command::Envelope { options, .. } => envelope::run(&options),
        Command::Plan { options, .. } => plan::run(&options),
        Command::ExportSsp { system, out, source_dir, ssd, fmus, robot } => {
            let overrides = Overrides { robot, ..Default::default() };
            match (out, source_dir) {
                (Some(out), _) => {
                    agvsim_engine::ssp::write::command(&system, &out, fmus.as_deref(), &overrides)
                }
                (None, Some(dir)) => load(&system, &overrides)
                    .and_then(|s| agvsim_engine::ssp::write::write_sources(&s, &dir, &ssd)),
                (None, None) => unreachable!("clap requires --out or --source-dir"),
            }
        }
        Command::Design { options, .. } => design::run(&options),
        Command::Fit(options) => fit::run(&options),
        Command::Sweep { options, .. } => return sweep::command(&options),
        Command::Completions { shell } => completions(shell),
    };
    result.map(|()| ExitCode::SUCCESS)
}

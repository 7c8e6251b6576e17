//! `agvsim sweep`: families of runs of one system, described by a sweep
//! file (docs/sweep.md): its cases ([`cases`]) run in parallel in this
//! process or in worker processes ([`pool`], [`case`]), each measured by
//! the file's metrics ([`metrics`]) and judged by its requirements, into
//! `runs.csv` and `sweep.json` ([`output`]) and the plots it declares
//! ([`plots`]); `--shard I/N` runs a slice, `merge` joins slices
//! ([`merge`]), `--list` prints the cases for another driver.
//!
//! Choices: the sweep does not interrupt a run in flight: Ctrl-C (or
//! SIGTERM) stops handing out cases, the cases running finish and are
//! written, and the exit code is 128 + the signal's number; a second
//! signal ends the process at once (the finished rows are on disk). A
//! shard is the cases whose index is I modulo N, so shards interleave and
//! share the work of a sweep whose later cases are slower.
pub mod case;
pub mod cases;
pub mod merge;
pub mod metrics;
pub mod output;
pub mod plots;
pub mod pool;
pub mod spec;
pub mod units;

use crate::interrupt::Interrupt;
use agvsim_engine::system::Value;
use cases::Case;
use spec::Sweep;
use std::path::PathBuf;
use std::process::ExitCode;

/// `agvsim sweep`.
#[derive(Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct SweepOptions {
    #[command(subcommand)]
    pub command: Option<SweepCommand>,
    /// The sweep file.
    pub file: Option<PathBuf>,
    /// Output directory: runs.csv, sweep.json, plots, runs/INDEX/.
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Cases run at once (default: the cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Run the I-th of N slices: the cases whose index is I modulo N.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Keep the rows of runs.csv whose index and hash match a case, run the rest.
    #[arg(long)]
    pub resume: bool,
    /// Print the cases (of the shard) as JSON lines and run nothing.
    #[arg(long)]
    pub list: bool,
    /// Run every case in a worker process (as when an FMU can be
    /// instantiated only once per process).
    #[arg(long)]
    pub processes: bool,
    /// No progress bar, no summary line.
    #[arg(long)]
    pub quiet: bool,
    /// Worker mode: run case I and print its outcome as one JSON line.
    #[arg(long, hide = true, value_name = "I")]
    pub case: Option<usize>,
}

#[derive(Debug, clap::Subcommand)]
pub enum SweepCommand {
    /// Joins the outputs of shards of one sweep into one runs.csv and sweep.json.
    Merge {
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Output directory.
        #[arg(long)]
        out: PathBuf,
    },
}

/// `I/N` of `--shard`.
fn parse_shard(text: &str) -> Result<(usize, usize), String> {
    let bad = || format!("--shard {text}: expected I/N with 0 <= I < N");
    let (i, n) = text.split_once('/').ok_or_else(bad)?;
    let (i, n): (usize, usize) = (i.parse().map_err(|_| bad())?, n.parse().map_err(|_| bad())?);
    if i < n {
        Ok((i, n))
    } else {
        Err(bad())
    }
}

/// Runs `agvsim sweep` as `options` say.
pub fn command(options: &SweepOptions) -> Result<ExitCode, String> {
    if let Some(SweepCommand::Merge { dirs, out }) = &options.command {
        return merge::merge(dirs, out).map(|()| ExitCode::SUCCESS);
    }
    let file = options
        .file
        .as_deref()
        .ok_or("sweep: give a sweep file, or `sweep merge DIR... --out DIR`")?;
    let sweep = spec::read(file)?;
    let all = cases::cases(&sweep)?;
    let shard = options.shard.as_deref().map(parse_shard).transpose()?;
    let mine: Vec<&Case> = match shard {
        Some((i, n)) => all.iter().filter(|c| c.index % n == i).collect(),
        None => all.iter().collect(),
    };
    if options.list {
        use std::io::Write;
        let mut stdout = std::io::stdout().lock();
        // A reader that stops early (`| head`) ends the listing, not in a panic.
        for case in &mine {
            if writeln!(stdout, "{}", list_line(&sweep, case)).is_err() {
                break;
            }
        }
        return Ok(ExitCode::SUCCESS);
    }
    let base = case::base_system(&sweep)?;
    if let Some(i) = options.case {
        let case =
            all.get(i).ok_or_else(|| format!("--case {i}: the sweep has {} cases", all.len()))?;
        // A worker finishes its case on the first signal, as the pool's threads do.
        let _signals = Interrupt::register()?;
        let results = (sweep.keep != spec::Keep::None).then(|| case::results_path(&options.out, i));
        let outcome = case::run(&sweep, &base, case, results.as_deref());
        println!("{}", serde_json::to_string(&outcome).map_err(|e| e.to_string())?);
        return Ok(ExitCode::SUCCESS);
    }
    let (once, _pinned) = check_first(&sweep, &base, &all)?;
    let jobs =
        options.jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    if jobs == 0 {
        return Err("--jobs must be at least 1".to_owned());
    }
    let isolate = match (options.processes, once) {
        (true, _) => true,
        (false, Some(fmu)) => {
            eprintln!("agvsim: each case runs in a worker process: {fmu} can be instantiated only once per process");
            true
        }
        (false, None) => false,
    };
    let settings = pool::Settings { jobs, isolate, resume: options.resume, quiet: options.quiet };
    let shard_text = shard.map(|(i, n)| format!("{i}/{n}"));
    pool::run(&sweep, &base, &all, &mine, &options.out, shard_text, &settings)
}

/// The first case planned, so that a dimension or a metric naming what the
/// system does not have is refused before any case runs. Returns the FMU
/// (its model identifier) of a component that can be instantiated only
/// once per process, if there is one (the cases then run in worker
/// processes), and the case's FMUs loaded, to be held while the sweep runs:
/// a library whose last handle is dropped is unloaded and loaded again by
/// the next case, and what its statics allocated on the heap (the units'
/// variable tables) is lost each time, about 24 kB per case for AgvBody.
fn check_first(
    sweep: &Sweep,
    base: &agvsim_engine::system::System,
    all: &[Case],
) -> Result<(Option<String>, Vec<fmi2::import::Fmu>), String> {
    let first =
        all.first().ok_or_else(|| format!("{}: the sweep has no case", sweep.file.display()))?;
    let system = case::apply(sweep, base, &first.values)?;
    let plan = agvsim_engine::validate::plan(&system).map_err(|e| e.to_string())?;
    metrics::MetricObserver::new(&sweep.metrics, &plan.column_names())?;
    let once = (0..plan.components.len()).find_map(|i| {
        let cs = plan.description(i).co_simulation.as_ref()?;
        cs.can_be_instantiated_only_once_per_process.then(|| cs.model_identifier.clone())
    });
    let mut pinned: Vec<fmi2::import::Fmu> = Vec::new();
    for c in plan.components.iter().filter(|_| once.is_none()) {
        if !pinned.iter().any(|f| f.path() == c.fmu.path()) {
            pinned.push(c.fmu.load().map_err(|e| format!("{}: {e}", c.name))?);
        }
    }
    Ok((once, pinned))
}

/// A case as `--list` prints it: index, hash and the settings by
/// dimension name (target: the canonical target).
fn list_line(sweep: &Sweep, case: &Case) -> String {
    let settings: Vec<serde_json::Value> = (sweep.dimensions.iter().zip(&case.values))
        .map(|(d, v)| serde_json::json!({ "name": d.name, "target": d.target.key(), "value": json_value(v) }))
        .collect();
    serde_json::json!({ "index": case.index, "hash": case.hash, "settings": settings }).to_string()
}

fn json_value(v: &Value) -> serde_json::Value {
    match v {
        Value::Real(x) => serde_json::json!(x),
        Value::Integer(n) => serde_json::json!(n),
        Value::Boolean(b) => serde_json::json!(b),
        Value::String(s) => serde_json::json!(s),
    }
}

//! Running a sweep's cases: `jobs` threads take cases from one queue (an
//! atomic counter over the list, so faster threads take more), each case
//! with its own execution and FMU instances, or, when the FMUs cannot
//! share a process, each in a worker process (this binary's hidden
//! `agvsim sweep FILE --case I`, whose one line of JSON is the outcome).
//! The main thread writes each row to runs.csv as it arrives, draws the
//! progress bar, and at the end sorts runs.csv by index and writes
//! sweep.json and the plots.
use super::case::{self, CaseOutcome};
use super::cases::Case;
use super::output::{self, Identity, Row, RunsFile};
use super::spec::{Keep, Sweep};
use super::{plots, units};
use crate::interrupt::Interrupt;
use agvsim_engine::observer::OutDir;
use agvsim_engine::system::System;
use std::path::Path;
use std::process::{Command, ExitCode, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::Instant;

pub struct Settings {
    pub jobs: usize,
    /// Every case in a worker process.
    pub isolate: bool,
    pub resume: bool,
    pub quiet: bool,
}

/// Runs the cases `mine` of `all` into `out`.
pub fn run(
    sweep: &Sweep,
    base: &System,
    all: &[Case],
    mine: &[&Case],
    out: &Path,
    shard: Option<String>,
    settings: &Settings,
) -> Result<ExitCode, String> {
    let began = Instant::now();
    let dir = OutDir::claim(out)?;
    let header = output::header(sweep);
    let kept = resumed_rows(out, &header, mine, settings.resume)?;
    let done: std::collections::HashSet<&str> = kept.iter().map(|r| r[0].as_str()).collect();
    let todo: Vec<&Case> =
        mine.iter().copied().filter(|c| !done.contains(c.index.to_string().as_str())).collect();
    let mut runs = RunsFile::create(out, &header, &kept)?;
    let mut rows = kept.clone();
    let signal = Interrupt::register()?;
    let mut progress = Progress::new(todo.len(), settings.quiet);
    let next = AtomicUsize::new(0);
    let (tx, rx) = mpsc::channel::<(usize, CaseOutcome, f64)>();
    let written = std::thread::scope(|scope| {
        for _ in 0..settings.jobs.min(todo.len()) {
            let tx = tx.clone();
            let (next, todo, flag) = (&next, &todo, &signal.flag);
            scope.spawn(move || loop {
                if flag.load(Ordering::Relaxed) {
                    break;
                }
                let k = next.fetch_add(1, Ordering::Relaxed);
                let Some(case) = todo.get(k) else { break };
                let results =
                    (sweep.keep != Keep::None).then(|| case::results_path(out, case.index));
                let start = Instant::now();
                let outcome = if settings.isolate {
                    in_worker(sweep, case, out)
                } else {
                    case::run(sweep, base, case, results.as_deref())
                };
                if tx.send((k, outcome, start.elapsed().as_secs_f64())).is_err() {
                    break;
                }
            });
        }
        drop(tx);
        let mut failure = Ok(());
        for (k, outcome, wall) in rx {
            let case = todo[k];
            let row = output::row(sweep, case, &outcome, wall);
            if sweep.keep == Keep::Failed && output::verdict(sweep, &outcome).0 == "pass" {
                // Only the failed keep theirs; a removal that fails leaves a file, no harm.
                let _ = std::fs::remove_dir_all(out.join("runs").join(case.index.to_string()));
            }
            progress.add(output::verdict(sweep, &outcome).0);
            if failure.is_ok() {
                failure = runs.append(&row);
            }
            rows.push(row);
        }
        failure
    });
    progress.finish();
    written?;
    let rows = output::write_sorted(out, &header, rows)?;
    let id = Identity {
        file: &sweep.file.display().to_string(),
        text: &sweep.text,
        system: &sweep.system_written,
        cases: all.len(),
        shard,
        planned: mine.len(),
        wall: began.elapsed().as_secs_f64(),
    };
    output::write_json(out, &id, &header, &rows)?;
    plots::draw(out, sweep, &header, &rows, &units::of_columns(sweep, base))?;
    let verdict = header.iter().position(|h| h == "verdict").unwrap_or(0);
    let count = |v: &str| rows.iter().filter(|r| r[verdict] == v).count();
    let summary = format!(
        "{} of {} cases run: {} passed, {} failed, {} errored; {} in {}",
        rows.len(),
        mine.len(),
        count("pass"),
        count("fail"),
        count("error"),
        output::RUNS,
        out.display()
    );
    let mut files: Vec<String> = sweep.plots.iter().map(|p| p.file.clone()).collect();
    files.extend([output::RUNS.to_owned(), "sweep.json".to_owned()]);
    let printed = format!("{summary}\n\n{}:\n{}", sweep.file.display(), sweep.text);
    let title = format!("agvsim sweep {}", sweep.file.display());
    crate::report::command_page(out, &title, &printed, &files)?;
    drop(dir);
    let interrupted = signal.flag.load(Ordering::Relaxed);
    if !settings.quiet || interrupted {
        eprintln!("agvsim: {summary}");
    }
    if interrupted {
        let (name, code) = signal.received();
        eprintln!(
            "agvsim: interrupted by {name}: the cases in flight finished; `--resume` runs the rest"
        );
        return Ok(ExitCode::from(code));
    }
    Ok(ExitCode::SUCCESS)
}

/// The rows of an existing runs.csv that `--resume` keeps: those whose
/// index and hash are among `mine`. Without `--resume` an existing runs.csv
/// is refused rather than replaced.
fn resumed_rows(
    out: &Path,
    header: &[String],
    mine: &[&Case],
    resume: bool,
) -> Result<Vec<Row>, String> {
    let path = out.join(output::RUNS);
    let (old_header, rows) = output::read_runs(&path)?;
    if old_header.is_empty() {
        return Ok(Vec::new());
    }
    if !resume {
        return Err(format!(
            "{} exists: --resume continues it, or choose another --out",
            path.display()
        ));
    }
    if old_header != header {
        return Err(format!(
            "{}: its columns are not this sweep's ({}): choose another --out",
            path.display(),
            header.join(",")
        ));
    }
    let wanted: std::collections::HashMap<String, &str> =
        mine.iter().map(|c| (c.index.to_string(), c.hash.as_str())).collect();
    let mut kept: Vec<Row> = Vec::new();
    for r in rows {
        if wanted.get(&r[0]) == Some(&r[1].as_str()) && !kept.iter().any(|k| k[0] == r[0]) {
            kept.push(r);
        }
    }
    Ok(kept)
}

/// Runs `case` in a worker process: its outcome, or an error saying how
/// the worker ended.
fn in_worker(sweep: &Sweep, case: &Case, out: &Path) -> CaseOutcome {
    let failed = |error: String| CaseOutcome {
        metrics: Vec::new(),
        status: "worker-failed".to_owned(),
        error,
    };
    let exe = match std::env::current_exe() {
        Ok(e) => e,
        Err(e) => return failed(format!("finding agvsim: {e}")),
    };
    let output = Command::new(exe)
        .arg("sweep")
        .arg(&sweep.file)
        .arg("--out")
        .arg(out)
        .args(["--case", &case.index.to_string()])
        .stdin(Stdio::null())
        .output();
    let output = match output {
        Ok(o) => o,
        Err(e) => return failed(format!("starting a worker: {e}")),
    };
    let stdout = String::from_utf8_lossy(&output.stdout);
    match stdout.lines().last().map(serde_json::from_str::<CaseOutcome>) {
        Some(Ok(outcome)) if output.status.success() => outcome,
        _ => {
            let stderr = String::from_utf8_lossy(&output.stderr);
            let tail: Vec<&str> = stderr.lines().rev().take(3).collect();
            let tail: Vec<&str> = tail.into_iter().rev().collect();
            failed(format!("the worker process ended with {}: {}", output.status, tail.join(" / ")))
        }
    }
}

/// The sweep's progress bar: done/total, failures and the time left.
struct Progress {
    bar: indicatif::ProgressBar,
    failed: usize,
    errored: usize,
}

impl Progress {
    fn new(total: usize, quiet: bool) -> Self {
        let bar = if quiet {
            indicatif::ProgressBar::hidden()
        } else {
            indicatif::ProgressBar::new(total as u64)
        };
        let style = indicatif::ProgressStyle::with_template(
            "{bar:30} {pos}/{len} cases, {msg}, {elapsed} elapsed, ETA {eta}",
        )
        .expect("a valid template");
        bar.set_style(style);
        bar.set_message("0 failed, 0 errored");
        Self { bar, failed: 0, errored: 0 }
    }

    /// A case finished with `verdict`.
    fn add(&mut self, verdict: &str) {
        match verdict {
            "fail" => self.failed += 1,
            "error" => self.errored += 1,
            _ => {}
        }
        self.bar.set_message(format!("{} failed, {} errored", self.failed, self.errored));
        self.bar.inc(1);
    }

    fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

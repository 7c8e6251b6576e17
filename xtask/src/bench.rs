//! `cargo xtask bench [--peers] [cargo bench arguments]`: every benchmark
//! of the workspace (`cargo bench --workspace --bench "*"`; arguments
//! before a `--` replace that selection, e.g. `-p agvsim-engine --bench
//! scaling`, those after it go to the benches), then one table of their
//! figures against the targets, which live here and nowhere else.
//!
//! The figures come from two kinds of file, each written by the run: the
//! criterion benches' `target/criterion/<group>/<function>/new/
//! estimates.json` (the median of the samples, ns per iteration), and the
//! custom-harness benches' records `target/bench/<bench>.json` (named
//! figures; `orchestrator/engine/benches/support`). A file older than this
//! run (a bench left out by the arguments) gives "not run", never a stale
//! figure.
//!
//! `--peers` also runs libcosim and FMPy on the same systems (the closed
//! loop from its SSP, the master-overhead pair, the scaling chains),
//! alternating with agvsim, in `target/venv` made from
//! `tests/requirements.txt` and `orchestrator/engine/benches/
//! requirements.txt`, and adds their ratios to the table.
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::SystemTime;

/// Communication steps of 1 ms in one iteration of the body bench: test
/// 4's 24.49 s (models/benches/body.rs prints them).
const BODY_STEPS: f64 = 24488.0;

/// What a row must reach.
#[derive(Clone, Copy)]
enum Target {
    AtMost(f64),
    AtLeast(f64),
    /// Informational.
    None,
}

/// Where a row's figure comes from.
#[derive(Clone, Copy)]
enum Source {
    /// Criterion's median of `group`/`function` [ns per iteration], turned
    /// into the row's unit.
    Criterion(&'static str, &'static str, fn(f64) -> f64),
    /// A figure of a record `target/bench/<bench>.json`.
    Record(&'static str, &'static str),
    /// The ratio of two figures of one record.
    Ratio(&'static str, &'static str, &'static str),
}

struct Row {
    name: &'static str,
    source: Source,
    unit: &'static str,
    target: Target,
}

const fn row(name: &'static str, source: Source, unit: &'static str, target: Target) -> Row {
    Row { name, source, unit, target }
}

fn body(ns: f64) -> f64 {
    ns / BODY_STEPS / 1e3
}

/// Millions of solves per second from ns per iteration of the bench's
/// 1000 solves.
fn inverse(ns: f64) -> f64 {
    1e6 / ns
}

fn seconds(ns: f64) -> f64 {
    ns * 1e-9
}

fn milliseconds(ns: f64) -> f64 {
    ns * 1e-6
}

/// A row of the body bench's `function`, in us per communication step.
const fn body_row(name: &'static str, function: &'static str, target: Target) -> Row {
    row(name, Source::Criterion("body", function, body), "us/step", target)
}

/// A row of the scaling bench's Gauss-Seidel `figure`, per step and unit.
const fn chain_row(name: &'static str, figure: &'static str) -> Row {
    row(name, Source::Record("scaling", figure), "ns/(step unit)", Target::AtMost(150.0))
}

/// The table (issue 16's targets).
const ROWS: &[Row] = &[
    body_row("body, test 4", "test 4 (24.49 s simulated)", Target::AtMost(3.0)),
    body_row(
        "body, test 4, four castors",
        "test 4, four castors (24.49 s simulated)",
        Target::None,
    ),
    body_row(
        "body, test 4, castor friction",
        "test 4, castor friction (24.49 s simulated)",
        Target::None,
    ),
    body_row(
        "body, test 4, upper volume springs",
        "test 4, upper volume springs (24.49 s simulated)",
        Target::None,
    ),
    body_row(
        "body, test 4, docked 260 kg truck",
        "test 4, docked 260 kg truck (24.49 s simulated)",
        Target::None,
    ),
    row(
        "closed loop, robot alone (demo)",
        Source::Record("closed_loop", "robot_x"),
        "x real time",
        Target::AtLeast(200.0),
    ),
    row(
        "closed loop, docked truck",
        Source::Record("closed_loop", "truck_x"),
        "x real time",
        Target::AtLeast(40.0),
    ),
    row(
        "master, 2 units",
        Source::Record("master_overhead", "per_step_and_unit_ns"),
        "ns/(step unit)",
        Target::AtMost(150.0),
    ),
    row(
        "master, 2 units, CSV every step",
        Source::Record("master_overhead", "per_step_csv_ns"),
        "ns/step",
        Target::AtMost(1000.0),
    ),
    chain_row("master, chain of 10 Gains", "gauss_seidel_10_ns"),
    chain_row("master, chain of 100 Gains", "gauss_seidel_100_ns"),
    chain_row("master, chain of 1000 Gains", "gauss_seidel_1000_ns"),
    row(
        "inverse solves",
        Source::Criterion("inverse", "solve", inverse),
        "million/s",
        Target::AtLeast(5.0),
    ),
    row(
        "inverse solves, bearing friction",
        Source::Criterion("inverse", "solve with bearing friction", inverse),
        "million/s",
        Target::None,
    ),
    row(
        "envelope, 27 load cases",
        Source::Criterion("envelope", "3 carts x 3 slopes x 3 mu, 3 headings", seconds),
        "s",
        Target::AtMost(1.0),
    ),
    row(
        "plan, test 4 at ds = 0.01 m",
        Source::Criterion("plan", "test 4, ds = 0.01 m", milliseconds),
        "ms",
        Target::AtMost(50.0),
    ),
    row(
        "SSP load, 100 units, 1000 connections",
        Source::Record("ssp_load", "load_validate_s"),
        "s",
        Target::AtMost(1.0),
    ),
];

/// A `--peers` row: how many times agvsim's time, figure `peer` over
/// figure `ours` of `record`.
const fn peer(
    name: &'static str,
    record: &'static str,
    peer: &'static str,
    ours: &'static str,
) -> Row {
    row(name, Source::Ratio(record, peer, ours), "x", Target::None)
}

/// The rows `--peers` adds: how many times agvsim's time each peer takes.
const PEER_ROWS: &[Row] = &[
    peer("libcosim / agvsim, closed loop (SSP)", "closed_loop_peers", "libcosim_s", "agvsim_s"),
    peer("FMPy / agvsim, closed loop", "closed_loop_peers", "fmpy_s", "agvsim_s"),
    peer("libcosim / agvsim, 2 units", "master_overhead_peers", "libcosim_ns", "agvsim_ns"),
    peer("FMPy / agvsim, 2 units", "master_overhead_peers", "fmpy_ns", "agvsim_ns"),
    peer("libcosim / agvsim, chain of 10 Gains", "scaling_peers", "libcosim_10_ns", "agvsim_10_ns"),
    peer(
        "libcosim / agvsim, chain of 100 Gains",
        "scaling_peers",
        "libcosim_100_ns",
        "agvsim_100_ns",
    ),
    peer(
        "libcosim / agvsim, chain of 1000 Gains",
        "scaling_peers",
        "libcosim_1000_ns",
        "agvsim_1000_ns",
    ),
];

/// Runs the benches with `args` (`--peers` among them or not) and prints
/// the table; fails when a bench fails, not when a target is missed.
pub fn run(root: &Path, target: &Path, fmus: &Path, args: &[String]) -> Result<(), String> {
    let peers = args.iter().take_while(|a| *a != "--").any(|a| a == "--peers");
    let args: Vec<&String> = args.iter().filter(|a| *a != "--peers").collect();
    let began = SystemTime::now();
    let mut bench = Command::new(super::cargo());
    bench.arg("bench");
    if args.first().is_none_or(|a| *a == "--") {
        // Every bench target; a package or target chosen replaces these.
        bench.args(["--workspace", "--bench", "*"]);
    }
    bench.args(&args).env("AGVSIM_FMU_DIR", fmus).env("AGVSIM_BENCH_DIR", target.join("bench"));
    if peers {
        super::pack_ssps(fmus)?;
        let python = super::venv(&[
            "tests/requirements.txt",
            "orchestrator/engine/benches/requirements.txt",
        ])?;
        bench.env("AGVSIM_PEERS", python);
    }
    let ran = super::run(&mut bench);
    let figures = Figures {
        criterion: target.join("criterion"),
        records: target.join("bench"),
        since: began,
    };
    let rows = ROWS.iter().chain(if peers { PEER_ROWS } else { &[] });
    println!("\n{}", table(rows.map(|r| (r, figures.of(r.source))), root));
    ran
}

/// Reads the figures this run wrote.
struct Figures {
    criterion: PathBuf,
    records: PathBuf,
    /// Files older than this are another run's.
    since: SystemTime,
}

impl Figures {
    /// The figure, or why there is none.
    fn of(&self, source: Source) -> Result<f64, String> {
        match source {
            Source::Criterion(group, function, unit) => self.criterion(group, function).map(unit),
            Source::Record(bench, key) => self.record(bench, key),
            Source::Ratio(bench, over, under) => {
                Ok(self.record(bench, over)? / self.record(bench, under)?)
            }
        }
    }

    fn fresh(&self, path: &Path) -> Result<String, String> {
        let modified = std::fs::metadata(path).and_then(|m| m.modified());
        match modified {
            Ok(t) if t >= self.since => {
                std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))
            }
            _ => Err("not run".into()),
        }
    }

    /// The median of criterion's `group`/`function` [ns]; criterion names
    /// the directory after the function, made safe for file names, so the
    /// function is found by its `benchmark.json`.
    fn criterion(&self, group: &str, function: &str) -> Result<f64, String> {
        let dir = self.criterion.join(group);
        let entries = std::fs::read_dir(&dir).map_err(|_| "not run".to_owned())?;
        for entry in entries.filter_map(Result::ok) {
            let new = entry.path().join("new");
            let Ok(text) = std::fs::read_to_string(new.join("benchmark.json")) else { continue };
            let id: serde_json::Value =
                serde_json::from_str(&text).map_err(|e| format!("{}: {e}", new.display()))?;
            if id["function_id"] == function {
                let estimates: serde_json::Value =
                    serde_json::from_str(&self.fresh(&new.join("estimates.json"))?)
                        .map_err(|e| format!("{}: {e}", new.display()))?;
                return estimates["median"]["point_estimate"]
                    .as_f64()
                    .ok_or_else(|| format!("{}: no median in estimates.json", new.display()));
            }
        }
        Err("not run".into())
    }

    fn record(&self, bench: &str, key: &str) -> Result<f64, String> {
        let path = self.records.join(format!("{bench}.json"));
        let record: serde_json::Value = serde_json::from_str(&self.fresh(&path)?)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        record[key].as_f64().ok_or_else(|| format!("{} has no {key}", path.display()))
    }
}

/// The verdict of `figure` against `target`.
fn verdict(figure: f64, target: Target) -> &'static str {
    match target {
        Target::AtMost(t) if figure <= t => "pass",
        Target::AtLeast(t) if figure >= t => "pass",
        Target::None => "",
        _ => "FAIL",
    }
}

/// The table as text, columns aligned.
fn table<'a>(rows: impl Iterator<Item = (&'a Row, Result<f64, String>)>, root: &Path) -> String {
    let mut lines =
        vec![["benchmark".to_owned(), "figure".into(), "unit".into(), "target".into(), "".into()]];
    for (row, figure) in rows {
        let target = match row.target {
            Target::AtMost(t) => format!("<= {t}"),
            Target::AtLeast(t) => format!(">= {t}"),
            Target::None => "-".into(),
        };
        let (figure, verdict) = match figure {
            Ok(f) => (number(f), verdict(f, row.target).to_owned()),
            Err(why) => ("-".into(), why),
        };
        lines.push([row.name.to_owned(), figure, row.unit.to_owned(), target, verdict]);
    }
    let widths: Vec<usize> =
        (0..5).map(|i| lines.iter().map(|l| l[i].len()).max().unwrap_or(0)).collect();
    let mut text = format!("benchmarks ({}):\n", root.display());
    for l in &lines {
        let line = format!(
            "{:<w0$}  {:>w1$}  {:<w2$}  {:<w3$}  {}",
            l[0],
            l[1],
            l[2],
            l[3],
            l[4],
            w0 = widths[0],
            w1 = widths[1],
            w2 = widths[2],
            w3 = widths[3]
        );
        text += line.trim_end();
        text.push('\n');
    }
    text
}

/// Three significant digits, never in exponent form.
fn number(x: f64) -> String {
    let digits = if x == 0.0 { 0 } else { (2 - x.abs().log10().floor() as i32).max(0) as usize };
    format!("{x:.digits$}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn verdicts_compare_in_the_target_direction() {
        assert_eq!(verdict(2.9, Target::AtMost(3.0)), "pass");
        assert_eq!(verdict(3.1, Target::AtMost(3.0)), "FAIL");
        assert_eq!(verdict(199.0, Target::AtLeast(200.0)), "FAIL");
        assert_eq!(verdict(201.0, Target::AtLeast(200.0)), "pass");
        assert_eq!(verdict(1.0, Target::None), "");
    }

    #[test]
    fn numbers_have_three_significant_digits() {
        assert_eq!(number(13.62), "13.6");
        assert_eq!(number(0.04127), "0.0413");
        assert_eq!(number(1234.4), "1234");
        assert_eq!(number(0.0), "0");
    }

    #[test]
    fn a_file_from_before_the_run_is_not_a_figure() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("old.json"), r#"{"x": 1.0}"#).unwrap();
        let later = SystemTime::now() + std::time::Duration::from_secs(60);
        let figures =
            Figures { criterion: dir.path().into(), records: dir.path().into(), since: later };
        assert_eq!(figures.record("old", "x"), Err("not run".into()));
        let figures = Figures { since: SystemTime::UNIX_EPOCH, ..figures };
        assert_eq!(figures.record("old", "x"), Ok(1.0));
        assert!(figures.record("old", "y").is_err());
    }

    #[test]
    fn criterion_figures_are_found_by_function_name() {
        let dir = tempfile::tempdir().unwrap();
        let new = dir.path().join("body/test 4 _a_/new");
        std::fs::create_dir_all(&new).unwrap();
        std::fs::write(
            new.join("benchmark.json"),
            r#"{"group_id": "body", "function_id": "test 4 (a)"}"#,
        )
        .unwrap();
        std::fs::write(new.join("estimates.json"), r#"{"median": {"point_estimate": 2.5e8}}"#)
            .unwrap();
        let figures = Figures {
            criterion: dir.path().into(),
            records: dir.path().into(),
            since: SystemTime::UNIX_EPOCH,
        };
        assert_eq!(figures.criterion("body", "test 4 (a)"), Ok(2.5e8));
        assert_eq!(figures.criterion("body", "test 5"), Err("not run".into()));
        // 2.5e8 ns over test 4's 24488 steps: 10.2 us each.
        assert!((body(2.5e8) - 10.209).abs() < 1e-3);
    }
}

//! A sweep's outputs: `runs.csv`, one row per finished case, appended and
//! flushed as each case finishes (so an interruption loses no finished
//! row) and sorted by index when the sweep ends; and `sweep.json`, the
//! sweep's identity and counts. Both depend only on the sweep and the
//! runs, apart from the timing (`wall_s`), so two drivers of the same
//! sweep (this one, a Dask driver, a merge of shards) write the same bytes.
use super::case::CaseOutcome;
use super::cases::{hash, Case};
use super::spec::Sweep;
use agvsim_engine::observer::write_number;
use agvsim_engine::system::Value;
use std::fs::File;
use std::path::{Path, PathBuf};

pub const RUNS: &str = "runs.csv";
pub const SWEEP_JSON: &str = "sweep.json";

/// A row of runs.csv, its fields as written.
pub type Row = Vec<String>;

/// runs.csv's columns before the dimensions and the metrics…
pub const LEADING: [&str; 2] = ["index", "hash"];
/// …and after them.
pub const TRAILING: [&str; 5] = ["status", "verdict", "violated", "error", "wall_s"];

/// The columns of runs.csv.
pub fn header(sweep: &Sweep) -> Vec<String> {
    let mut h: Vec<String> = LEADING.map(str::to_owned).to_vec();
    h.extend(sweep.dimensions.iter().map(|d| d.name.clone()));
    h.extend(sweep.metrics.iter().flat_map(|m| m.columns()));
    h.extend(TRAILING.map(str::to_owned));
    h
}

/// `pass`, `fail` (a requirement does not hold) or `error` (the run did
/// not end normally), and the requirements that do not hold.
pub fn verdict(sweep: &Sweep, outcome: &CaseOutcome) -> (&'static str, Vec<String>) {
    if !outcome.ran() {
        return ("error", Vec::new());
    }
    let violated: Vec<String> = (sweep.requirements.iter())
        .filter(|r| {
            let x = outcome.metrics.get(r.column).copied().flatten().unwrap_or(f64::NAN);
            !r.condition.holds(x)
        })
        .map(|r| r.text.clone())
        .collect();
    (if violated.is_empty() { "pass" } else { "fail" }, violated)
}

/// The row of a finished case.
pub fn row(sweep: &Sweep, case: &Case, outcome: &CaseOutcome, wall: f64) -> Row {
    let number = |x: f64| {
        let mut s = String::new();
        write_number(&mut s, x);
        s
    };
    let mut r = vec![case.index.to_string(), case.hash.clone()];
    r.extend(case.values.iter().map(|v| match v {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }));
    let columns: usize = sweep.metrics.iter().map(|m| m.columns().len()).sum();
    r.extend(
        (0..columns)
            .map(|i| outcome.metrics.get(i).copied().flatten().map(number).unwrap_or_default()),
    );
    let (verdict, violated) = verdict(sweep, outcome);
    r.extend([
        outcome.status.clone(),
        verdict.to_owned(),
        violated.join("; "),
        outcome.error.clone(),
    ]);
    r.push(format!("{wall:.3}"));
    r
}

/// runs.csv being written: rows appended as cases finish.
pub struct RunsFile {
    path: PathBuf,
    csv: csv::Writer<File>,
}

impl RunsFile {
    /// A new runs.csv in `out` holding `kept` (the rows a resumed sweep
    /// keeps).
    pub fn create(out: &Path, header: &[String], kept: &[Row]) -> Result<Self, String> {
        let path = out.join(RUNS);
        let fail = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
        let file = File::create(&path).map_err(|e| fail(&e))?;
        let mut this = Self { csv: csv::Writer::from_writer(file), path: path.clone() };
        this.append(header)?;
        for r in kept {
            this.append(r)?;
        }
        Ok(this)
    }

    pub fn append(&mut self, row: &[String]) -> Result<(), String> {
        let fail = |e: &dyn std::fmt::Display| format!("{}: {e}", self.path.display());
        self.csv.write_record(row).map_err(|e| fail(&e))?;
        self.csv.flush().map_err(|e| fail(&e))
    }
}

/// Reads `out/runs.csv`: its header and rows (none when it does not exist).
pub fn read_runs(path: &Path) -> Result<(Vec<String>, Vec<Row>), String> {
    let fail = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    if !path.exists() {
        return Ok((Vec::new(), Vec::new()));
    }
    let mut reader =
        csv::ReaderBuilder::new().has_headers(true).from_path(path).map_err(|e| fail(&e))?;
    let header = reader.headers().map_err(|e| fail(&e))?.iter().map(str::to_owned).collect();
    let rows = (reader.records())
        .map(|r| r.map(|r| r.iter().map(str::to_owned).collect()).map_err(|e| fail(&e)))
        .collect::<Result<_, _>>()?;
    Ok((header, rows))
}

/// Writes runs.csv anew in `out` with `rows` sorted by index (through a
/// temporary file renamed over it, so it is whole at every instant).
pub fn write_sorted(out: &Path, header: &[String], mut rows: Vec<Row>) -> Result<Vec<Row>, String> {
    rows.sort_by_key(|r| r[0].parse::<usize>().unwrap_or(usize::MAX));
    let tmp = out.join(".runs.csv.tmp");
    let fail = |e: &dyn std::fmt::Display| format!("{}: {e}", tmp.display());
    {
        let mut csv = csv::Writer::from_path(&tmp).map_err(|e| fail(&e))?;
        csv.write_record(header).map_err(|e| fail(&e))?;
        for r in &rows {
            csv.write_record(r).map_err(|e| fail(&e))?;
        }
        csv.flush().map_err(|e| fail(&e))?;
    }
    std::fs::rename(&tmp, out.join(RUNS)).map_err(|e| fail(&e))?;
    Ok(rows)
}

/// What sweep.json says beside the rows.
pub struct Identity<'a> {
    pub file: &'a str,
    pub text: &'a str,
    pub system: &'a str,
    pub cases: usize,
    /// `I/N` of a shard.
    pub shard: Option<String>,
    /// The cases this output was to run.
    pub planned: usize,
    pub wall: f64,
}

/// The hash of a sweep definition (its file's text): shards agree on it.
pub fn sweep_hash(text: &str) -> String {
    hash(text)
}

/// Writes `out/sweep.json` for `rows` (sorted) of `header`.
pub fn write_json(
    out: &Path,
    id: &Identity,
    header: &[String],
    rows: &[Row],
) -> Result<(), String> {
    let verdict =
        header.iter().position(|h| h == "verdict").ok_or("runs.csv has no verdict column")?;
    let count = |v: &str| rows.iter().filter(|r| r[verdict] == v).count();
    let json = serde_json::json!({
        "agvsim": env!("CARGO_PKG_VERSION"),
        "sweep": { "file": id.file, "hash": sweep_hash(id.text), "text": id.text },
        "system": id.system,
        "cases": id.cases,
        "shard": id.shard,
        "planned": id.planned,
        "columns": header,
        "runs": rows.len(),
        "passed": count("pass"),
        "failed": count("fail"),
        "errored": count("error"),
        "not_run": id.planned.saturating_sub(rows.len()),
        "wall_s": (id.wall * 1e3).round() / 1e3,
    });
    let path = out.join(SWEEP_JSON);
    let text = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())? + "\n";
    std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))
}

//! `agvsim sweep` on the test units: the swept values reach the runs
//! (final values against the analytic solution), the samplers draw what
//! they promise, failures are recorded and the sweep goes on, and resume,
//! shards, merge, worker processes and Ctrl-C keep runs.csv whole.
#[path = "../common/mod.rs"]
mod common;
mod runs;
mod values;

use common::{agvsim, fmu, stderr};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Output;

/// FirstOrder alone (x' = -k x, y = x), 1 s in steps of 10 ms.
pub const FIRST_ORDER: &str = r#"[experiment]
stop = 1.0
step = 0.01
[components.src]
fmu = "{FirstOrder}"
"#;

/// A temporary directory with `system.toml` (`{Name}` replaced by the FMU's
/// path) and `sweep.toml`.
pub fn sweep_dir(system: &str, sweep: &str) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let mut text = system.to_owned();
    for id in ["FirstOrder", "Gain", "Failing"] {
        text = text.replace(&format!("{{{id}}}"), &fmu(id));
    }
    std::fs::write(dir.path().join("system.toml"), text).unwrap();
    let path = dir.path().join("sweep.toml");
    std::fs::write(&path, sweep).unwrap();
    (dir, path)
}

/// `agvsim sweep FILE --out DIR --quiet` plus `extra`.
pub fn sweep(file: &Path, out: &Path, extra: &[&str]) -> Output {
    let mut args = vec!["sweep", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"];
    args.extend_from_slice(extra);
    agvsim(&args)
}

/// runs.csv as rows of fields by column name.
pub fn runs(out: &Path) -> Vec<HashMap<String, String>> {
    let mut reader = csv::Reader::from_path(out.join("runs.csv")).unwrap();
    let header: Vec<String> = reader.headers().unwrap().iter().map(str::to_owned).collect();
    (reader.records())
        .map(|r| header.iter().cloned().zip(r.unwrap().iter().map(str::to_owned)).collect())
        .collect()
}

pub fn number(row: &HashMap<String, String>, key: &str) -> f64 {
    row[key].parse().unwrap_or_else(|_| panic!("{key} = {:?} in {row:?}", row[key]))
}

pub fn json(out: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(out.join("sweep.json")).unwrap()).unwrap()
}

/// The `--list` lines as JSON.
pub fn list(file: &Path, extra: &[&str]) -> Vec<serde_json::Value> {
    let mut args = vec!["sweep", file.to_str().unwrap(), "--list"];
    args.extend_from_slice(extra);
    let out = agvsim(&args);
    assert!(out.status.success(), "{}", stderr(&out));
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

/// The `value`s of dimension `i` over the listed cases.
pub fn listed(cases: &[serde_json::Value], i: usize) -> Vec<f64> {
    cases.iter().map(|c| c["settings"][i]["value"].as_f64().unwrap()).collect()
}

/// A file's text without the column `wall_s` (runs.csv) or key `wall_s`.
pub fn without_timing(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    if path.extension().unwrap() == "json" {
        return text.lines().filter(|l| !l.contains("\"wall_s\"")).collect::<Vec<_>>().join("\n");
    }
    // wall_s is the last column and never quoted.
    text.lines().map(|l| &l[..l.rfind(',').unwrap()]).collect::<Vec<_>>().join("\n")
}

pub const GRID: &str = r#"system = "system.toml"
require = ["y_end < 0.3"]

[[dimension]]
variable = "src.k"
values = [0.5, 1.0, 2.5]

[[dimension]]
variable = "src.x0"
values = [1, 3]

[[dimension]]
experiment = "stop"
values = [0.5, 1.2]

[[metric]]
name = "y_end"
final = "src.y"

[[metric]]
name = "y_min"
min = "src.y"

[[metric]]
name = "above"
holds = "src.y > 0.4"
"#;

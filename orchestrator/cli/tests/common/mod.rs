//! Helpers of the orchestrator's tests: the packaged FMUs, systems written
//! to a temporary directory, the `agvsim` binary, and results.csv.
#![allow(dead_code)] // each test binary uses a part

pub mod zipped;

use std::path::{Path, PathBuf};
use std::process::Output;

/// Where `cargo xtask fmus` packages the FMUs: `$AGVSIM_FMU_DIR` or
/// `target/fmus`.
fn fmu_dir() -> PathBuf {
    std::env::var_os("AGVSIM_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/fmus"))
}

/// The packaged FMU `id` from `cargo xtask fmus`: `cargo xtask test`
/// packages them before the tests.
pub fn fmu(id: &str) -> String {
    let path = fmu_dir().join(format!("{id}.fmu"));
    assert!(
        path.exists(),
        "{} is missing: run `cargo xtask fmus` (or `cargo xtask test`)",
        path.display()
    );
    path.canonicalize().unwrap().to_string_lossy().into_owned()
}

/// Writes `toml` as `system.toml` in a new temporary directory; `{Name}`
/// is replaced by the path of the FMU `Name`.
pub fn system(toml: &str) -> (tempfile::TempDir, PathBuf) {
    let mut text = toml.to_owned();
    for id in [
        "BldcMotor",
        "Gearbox",
        "SpeedController",
        "FirstOrder",
        "Gain",
        "Failing",
        "Relay",
        "Foreign",
    ] {
        text = text.replace(&format!("{{{id}}}"), &fmu(id));
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("system.toml");
    std::fs::write(&path, text).unwrap();
    (dir, path)
}

/// The project's system file `systems/<file>` copied into a new temporary
/// directory, its FMUs (`"../target/fmus/<id>.fmu"`) pointing at the
/// packaged ones and each `(from, to)` of `edits` replaced (each must
/// occur).
pub fn project_system(file: &str, edits: &[(&str, &str)]) -> (tempfile::TempDir, PathBuf) {
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../systems").join(file);
    let mut text = std::fs::read_to_string(&source).unwrap();
    for (from, to) in edits {
        assert!(text.contains(from), "{} has no {from:?}", source.display());
        text = text.replace(from, to);
    }
    let dir = fmu_dir().canonicalize().expect("the packaged FMUs: run `cargo xtask fmus`");
    let text = text.replace("\"../target/fmus/", &format!("\"{}/", dir.display()));
    let robots = source.parent().unwrap().join("../robots");
    let text = text.replace("\"../robots/", &format!("\"{}/", robots.display()));
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join(file);
    std::fs::write(&path, text).unwrap();
    (tmp, path)
}

/// Runs `agvsim` with `args`.
pub fn agvsim(args: &[&str]) -> Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_agvsim")).args(args).output().unwrap()
}

/// Runs `agvsim run system --out dir/out --quiet` plus `extra`.
pub fn run(system: &Path, extra: &[&str]) -> (Output, PathBuf) {
    let out = system.parent().unwrap().join("out");
    let mut args = vec!["run", system.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"];
    args.extend_from_slice(extra);
    (agvsim(args.as_slice()), out)
}

/// The summary.json of a run into `out`.
pub fn summary(out: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap()
}

/// The header and rows of a results.csv.
pub fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut reader = csv::Reader::from_path(path).unwrap();
    let header = reader.headers().unwrap().iter().map(str::to_owned).collect();
    let rows =
        reader.records().map(|r| r.unwrap().iter().map(|f| f.parse().unwrap()).collect()).collect();
    (header, rows)
}

/// The column of `name`.
pub fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let i = header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"));
    rows.iter().map(|r| r[i]).collect()
}

/// A run's results.csv: its header and rows.
pub struct Results {
    pub header: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Results {
    /// The results.csv at `path`.
    pub fn read(path: &Path) -> Self {
        let (header, rows) = read_csv(path);
        Self { header, rows }
    }

    /// The column of `name`.
    pub fn column(&self, name: &str) -> Vec<f64> {
        column(&self.header, &self.rows, name)
    }

    /// The last value of `name`.
    pub fn last(&self, name: &str) -> f64 {
        *self.column(name).last().unwrap()
    }
}

/// The ch. 7.4 test of the closed loops' headers: straight, a 1 m/s2 ramp
/// to 0.5 m/s and back, 12.5 s.
pub const RAMP_7_4: [&str; 8] = [
    "--set",
    "traj.turn_angle=0",
    "--set",
    "traj.v_max=0.5",
    "--set",
    "traj.a_max=1",
    "--stop",
    "12.5",
];

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Asserts that `agvsim check` and `agvsim run` of the system at `path`,
/// with the options `extra`, both fail with `needle` in their messages.
pub fn refused_by_both(path: &Path, extra: &[&str], needle: &str) {
    for command in ["check", "run"] {
        let out = if command == "run" {
            run(path, extra).0
        } else {
            let mut args = vec!["check", path.to_str().unwrap()];
            args.extend_from_slice(extra);
            agvsim(&args)
        };
        assert!(!out.status.success(), "{command} accepted a bad system");
        let message = stderr(&out);
        assert!(message.contains(needle), "{command}: '{needle}' not in: {message}");
    }
}

/// The head of an SSD (namespaces ssd, ssc, ssv, ssm), up to its root
/// element's opening tag.
pub const SSD_HEAD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" xmlns:ssm="http://ssp-standard.org/SSP1/SystemStructureParameterMapping" version="1.0" name="t">
"#;

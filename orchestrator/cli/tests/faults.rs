//! Outputs that survive faults: a run interrupted by SIGINT or SIGTERM, a
//! unit failing mid-run, a rerun into the same directory and two runs at
//! once each leave results.csv of whole rows and a summary.json that says
//! how the run ended, and never the files of two runs side by side.
mod common;

use common::{agvsim, column, read_csv, run, stderr, summary, system};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// FirstOrder feeding Gain for 1e6 s in steps of 1 ms (it runs for hours:
/// the tests stop it), recorded every 7th step.
const LONG: &str = r#"[experiment]
stop = 1e6
step = 1e-3
[components.src]
fmu = "{FirstOrder}"
parameters = { k = 0.5 }
[components.gain]
fmu = "{Gain}"
connections = ["src.y -> gain.u"]
[recording]
every = 7
"#;

/// Starts `agvsim run system --out out --quiet` in the background.
fn spawn(system: &Path, out: &Path) -> Child {
    Command::new(env!("CARGO_BIN_EXE_agvsim"))
        .args(["run", system.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Waits until `out/results.csv` holds rows beyond its header.
fn wait_for_rows(out: &Path) {
    let began = Instant::now();
    while std::fs::read_to_string(out.join("results.csv")).map_or(0, |t| t.lines().count()) < 3 {
        assert!(began.elapsed() < Duration::from_secs(60), "no rows in {}", out.display());
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn send(child: &Child, signal: &str) {
    let status = Command::new("kill").args([signal, &child.id().to_string()]).status().unwrap();
    assert!(status.success());
}

fn interrupted_by(signal: &str, code: i32) {
    let (dir, path) = system(LONG);
    let out = dir.path().join("out");
    let mut child = spawn(&path, &out);
    wait_for_rows(&out);
    send(&child, signal);
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(code), "exit status after {signal}: {status:?}");
    // read_csv refuses a row with a field missing or a number cut short.
    let (header, rows) = read_csv(&out.join("results.csv"));
    assert_eq!(header, ["time", "src.y", "gain.y"]);
    let s = summary(&out);
    assert_eq!(s["status"], "interrupted");
    assert_eq!(s["component"], serde_json::Value::Null);
    assert_eq!(s["error"], serde_json::Value::Null);
    let t = column(&header, &rows, "time");
    let reached = s["time_reached"].as_f64().unwrap();
    assert_eq!(*t.last().unwrap(), reached, "the last row is at the time reached");
    let steps = s["steps"].as_f64().unwrap();
    assert!(steps > 7.0 && (reached - steps * 1e-3).abs() < 1e-9, "{reached} s, {steps} steps");
    // Every row whole and right: src.y = exp(-k t), gain.y = src.y (gain 1).
    for (row, t) in rows.iter().zip(&t) {
        assert!((row[1] - (-0.5 * t).exp()).abs() < 1e-12, "{row:?}");
        assert_eq!(row[2], row[1], "{row:?}");
    }
    // Rows every 7 steps, then the one at the time reached.
    assert!((t[1] - 7e-3).abs() < 1e-15, "{:?}", &t[..2]);
}

#[test]
fn sigint_stops_the_run_at_a_step_with_whole_rows_and_exit_130() {
    interrupted_by("-INT", 130);
}

#[test]
fn sigterm_stops_the_run_at_a_step_with_whole_rows_and_exit_143() {
    interrupted_by("-TERM", 143);
}

/// A 1 s run of FirstOrder with one plot per name of `plots`.
fn with_plots(plots: &[&str]) -> String {
    let mut toml =
        "[experiment]\nstop = 1.0\nstep = 0.1\n[components.a]\nfmu = \"{FirstOrder}\"\n".to_owned();
    for p in plots {
        toml.push_str(&format!("[[plots]]\nfile = \"{p}\"\ny = [\"a.y\"]\n"));
    }
    toml
}

#[test]
fn a_rerun_into_the_same_directory_leaves_no_file_of_the_first() {
    let (_dir, first) = system(&with_plots(&["a.svg", "b.svg"]));
    let (o, out) = run(&first, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(out.join("a.svg").exists() && out.join("b.svg").exists());
    std::fs::write(out.join("notes.txt"), "the user's own").unwrap();
    let (_dir2, second) = system(&with_plots(&["c.svg"]));
    let o = agvsim(&["run", second.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let mut files: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| !n.starts_with('.'))
        .collect();
    files.sort();
    assert_eq!(files, ["c.svg", "notes.txt", "report.html", "results.csv", "summary.json"]);
    let s = summary(&out);
    assert_eq!(s["status"], "completed");
    assert_eq!(s["time_reached"], 1.0);
    assert_eq!(
        s["files"],
        serde_json::json!(["results.csv", "report.html", "c.svg", "summary.json"])
    );
}

#[test]
fn a_second_run_into_a_directory_in_use_is_refused_naming_the_first() {
    let (dir, path) = system(LONG);
    let out = dir.path().join("out");
    let mut first = spawn(&path, &out);
    wait_for_rows(&out);
    let (second, _) = run(&path, &[]);
    assert!(!second.status.success());
    let message = stderr(&second);
    assert!(message.contains(&format!("pid {}", first.id())), "{message}");
    assert!(message.contains(out.to_str().unwrap()), "{message}");
    // The first run's files are its own, and it goes on to its end.
    assert_eq!(summary(&out)["status"], "running");
    assert_eq!(summary(&out)["pid"], first.id());
    send(&first, "-TERM");
    assert_eq!(first.wait().unwrap().code(), Some(143));
    let (header, rows) = read_csv(&out.join("results.csv"));
    assert_eq!(header.len(), 3);
    assert!(rows.len() > 2);
    // Once the first run has ended, the directory is free.
    let (again, _) = run(&path, &["--stop", "0.01"]);
    assert!(again.status.success(), "{}", stderr(&again));
}

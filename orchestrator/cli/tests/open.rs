//! `--open` and where a run says it wrote. On Linux the `open` crate hands
//! the report to `xdg-open` first, found on PATH (then gio, gnome-open,
//! kde-open), so a script named xdg-open on a PATH of its own stands in
//! for the browser: it records the argument it was given, or fails as
//! xdg-open does when no browser can be started (exit 3, "a required tool
//! could not be found", xdg-open(1)).
#![cfg(all(unix, not(target_os = "macos")))]

mod common;

use common::{stderr, system};
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// FirstOrder alone for 10 steps: a run that writes a report quickly.
const SYSTEM: &str = r#"
[experiment]
stop = 0.1
step = 0.01

[components.f]
fmu = "{FirstOrder}"
"#;

/// A folder holding only a fake `xdg-open` whose body is `script`
/// (`$1` is the path it was given), for PATH.
fn fake_launcher(dir: &Path, script: &str) -> PathBuf {
    let bin = dir.join("bin");
    std::fs::create_dir(&bin).unwrap();
    let path = bin.join("xdg-open");
    std::fs::write(&path, format!("#!/bin/sh\n{script}\n")).unwrap();
    std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755)).unwrap();
    bin
}

/// `agvsim args` in `cwd` with PATH = `bin` alone and no $BROWSER.
fn agvsim_with_path(cwd: &Path, bin: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_agvsim"))
        .args(args)
        .current_dir(cwd)
        .env("PATH", bin)
        .env_remove("BROWSER")
        .output()
        .unwrap()
}

/// A fake xdg-open that writes its argument into `record`.
fn recording(dir: &Path, record: &Path) -> PathBuf {
    fake_launcher(dir, &format!("printf '%s' \"$1\" > '{}'", record.display()))
}

#[test]
fn run_open_hands_the_absolute_path_of_the_report_it_wrote_to_the_launcher() {
    let (dir, path) = system(SYSTEM);
    let record = dir.path().join("opened");
    let bin = recording(dir.path(), &record);
    let o = agvsim_with_path(
        dir.path(),
        &bin,
        &["run", path.to_str().unwrap(), "--out", "out", "--quiet", "--open"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let report = dir.path().canonicalize().unwrap().join("out/report.html");
    assert!(report.is_file());
    assert_eq!(std::fs::read_to_string(&record).unwrap(), report.to_str().unwrap());
    assert!(stderr(&o).contains(&format!("opening {} in the browser", report.display())));
}

#[test]
fn a_browser_that_cannot_start_is_a_warning_and_the_run_succeeds_with_its_files() {
    let (dir, path) = system(SYSTEM);
    let bin = fake_launcher(dir.path(), "exit 3");
    let o = agvsim_with_path(
        dir.path(),
        &bin,
        &["run", path.to_str().unwrap(), "--out", "out", "--quiet", "--open"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let out = dir.path().canonicalize().unwrap().join("out");
    let report = out.join("report.html");
    let warning = format!("agvsim: warning: could not open {} in a browser", report.display());
    assert!(stderr(&o).contains(&warning), "{}", stderr(&o));
    for file in ["report.html", "results.csv", "summary.json"] {
        assert!(out.join(file).is_file(), "{file}");
    }
}

#[test]
fn a_domain_command_opens_its_own_report() {
    let dir = tempfile::tempdir().unwrap();
    let record = dir.path().join("opened");
    let bin = recording(dir.path(), &record);
    let o = agvsim_with_path(
        dir.path(),
        &bin,
        &["inverse", "--profile", "test4", "--out", "inv", "--open"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let report = dir.path().canonicalize().unwrap().join("inv/report.html");
    assert_eq!(std::fs::read_to_string(&record).unwrap(), report.to_str().unwrap());
}

#[test]
fn a_command_that_writes_no_report_opens_nothing_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let record = dir.path().join("opened");
    let bin = recording(dir.path(), &record);
    // An old report in --out is not this command's.
    std::fs::create_dir(dir.path().join("out")).unwrap();
    std::fs::write(dir.path().join("out/report.html"), "old").unwrap();
    let sweep = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../sweeps/payload_slope.toml");
    let o = agvsim_with_path(
        dir.path(),
        &bin,
        &["sweep", sweep.to_str().unwrap(), "--list", "--out", "out", "--open"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("agvsim: warning: --open: no report.html was written"));
    assert!(!record.exists(), "the launcher was called");
}

#[test]
fn a_run_without_out_says_it_wrote_into_out_here() {
    let (dir, path) = system(SYSTEM);
    let o = Command::new(env!("CARGO_BIN_EXE_agvsim"))
        .args(["run", path.to_str().unwrap()])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    // `--out` defaults to `out` (agvsim run --help), relative to here.
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("; results in out, report out/report.html"), "{stdout}");
    // 10 steps of 0.01 s, every one recorded, plus t = 0.
    let (_, rows) = common::read_csv(&dir.path().join("out/results.csv"));
    assert_eq!(rows.len(), 11);
    assert!(dir.path().join("out/report.html").is_file());
}

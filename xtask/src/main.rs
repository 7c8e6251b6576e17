//! `cargo xtask`: the project's build, demo and test commands.
//!
//! - `cargo xtask fmus`: build every unit in release mode and package it as
//!   `target/fmus/<ModelIdentifier>.fmu` with this platform's binary;
//!   `cargo xtask fmus --merge DIR... [--out DIR]` merges such folders,
//!   built on several platforms, into FMUs holding all their binaries
//!   (`merge`, default `target/fmus-merged`);
//! - `cargo xtask demo`: the main job, the closed-loop robot on test 4;
//! - `cargo xtask truck`: the closed loop pulling a loaded truck, with the
//!   bisections over its mass (`truck`), into `target/truck/report.md`;
//! - `cargo xtask test`: every Rust test, then the FMPy tests in a virtual
//!   environment made from `tests/requirements.txt`;
//! - `cargo xtask bench [--peers]`: the benchmarks and one table of their
//!   figures against the targets (`bench`), with `--peers` libcosim and
//!   FMPy on the same systems;
//! - `cargo xtask ssp`: each SSP source `ssp/<system>/` packed with the
//!   built FMUs into `target/ssp/<system>.ssp` (by `agvsim export-ssp`);
//! - `cargo xtask ssp-sources`: regenerates the SSP sources `ssp/<system>/`
//!   of `systems/<system>.toml` from the built FMUs and `robots/`:
//!   `SystemStructure.ssd` with the system's robot, `prototype.ssd` with
//!   `robots/prototype.toml` ([`SSP_SOURCES`]).
mod bench;
mod demo;
mod merge;
mod results;
mod truck;

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// The unit crates, each a cdylib that becomes one FMU. The last three are
/// test units for the orchestrator.
const UNITS: &[&str] = &[
    "bldc_motor",
    "gearbox",
    "speed_controller",
    "trajectory",
    "inverse_dynamics",
    "agv_body",
    "feedforward",
    "first_order",
    "gain",
    "failing",
    "relay",
    "foreign",
];

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("fmus") => match args.get(1).map(String::as_str) {
            None => build_fmus().map(|_| ()),
            Some("--merge") => merge::run(&args[2..], &target_dir().join("fmus-merged")),
            Some(other) => Err(format!("fmus: unknown argument {other}; {USAGE}")),
        },
        Some("demo") => build_fmus().and_then(|fmus| {
            run(Command::new(cargo()).args(["build", "--release", "--quiet", "-p", "agvsim"]))?;
            let agvsim = target_dir().join("release").join("agvsim");
            demo::run(&root(), &fmus, &agvsim, &target_dir().join("demo"))
        }),
        Some("truck") => build_fmus().and_then(|fmus| {
            run(Command::new(cargo()).args(["build", "--release", "--quiet", "-p", "agvsim"]))?;
            let agvsim = target_dir().join("release").join("agvsim");
            truck::run(&root(), &fmus, &agvsim, &target_dir().join("truck"))
        }),
        Some("test") => test(),
        Some("bench") => {
            build_fmus().and_then(|fmus| bench::run(&root(), &target_dir(), &fmus, &args[1..]))
        }
        Some("ssp") => build_fmus().and_then(|fmus| pack_ssps(&fmus)),
        Some("ssp-sources") => build_fmus().and_then(|_| ssp_sources()),
        _ => Err(USAGE.into()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

const USAGE: &str = "usage: cargo xtask <fmus [--merge DIR... [--out DIR]]|demo|truck|test|\
                     bench [--peers]|ssp|ssp-sources>";

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the workspace")
        .to_path_buf()
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root().join("target"))
}

fn cargo() -> String {
    std::env::var("CARGO").unwrap_or_else(|_| "cargo".into())
}

fn run(cmd: &mut Command) -> Result<(), String> {
    let status = cmd.current_dir(root()).status().map_err(|e| format!("{cmd:?}: {e}"))?;
    status.success().then_some(()).ok_or_else(|| format!("{cmd:?} failed ({status})"))
}

/// Builds the units in release mode and packages them into `target/fmus`.
fn build_fmus() -> Result<PathBuf, String> {
    let mut build = Command::new(cargo());
    build.args(["build", "--release", "--quiet"]);
    for unit in UNITS {
        build.args(["-p", unit]);
    }
    run(&mut build)?;
    let out = target_dir().join("fmus");
    for unit in UNITS {
        let library = target_dir().join("release").join(fmi2::platform::cargo_library_name(unit));
        let fmu = fmi2::package::package_library(&library, &out)?;
        let size = std::fs::metadata(&fmu).map_err(|e| e.to_string())?.len();
        println!("packaged {} ({} kB)", fmu.display(), size.div_ceil(1024));
    }
    Ok(out)
}

/// Packages the FMUs (the orchestrator's tests run them), runs all Rust
/// tests, then the Python (FMPy) tests against the same FMUs and binary.
fn test() -> Result<(), String> {
    let fmus = build_fmus()?;
    run(Command::new(cargo()).args(["test", "--workspace"]).env("AGVSIM_FMU_DIR", &fmus))?;
    run(Command::new(cargo()).args(["build", "--quiet", "-p", "agvsim"]))?;
    let python = venv(&["tests/requirements.txt"])?;
    run(Command::new(&python)
        .args(["-m", "pytest", "-q", "tests"])
        .env("AGVSIM_FMU_DIR", &fmus)
        .env("AGVSIM_BIN", target_dir().join("debug").join("agvsim"))
        // tests/test_merge.py runs this very binary's `fmus --merge`.
        .env("AGVSIM_XTASK", std::env::current_exe().map_err(|e| e.to_string())?))
}

/// The Python of `target/venv`, made if missing, with the packages of
/// `requirements` (files relative to the workspace) installed.
fn venv(requirements: &[&str]) -> Result<PathBuf, String> {
    let venv = target_dir().join("venv");
    let python = venv.join("bin").join("python");
    if !python.exists() {
        run(Command::new("python3").arg("-m").arg("venv").arg(&venv))?;
    }
    let mut pip = Command::new(&python);
    pip.args(["-m", "pip", "install", "--quiet", "--disable-pip-version-check"]);
    for file in requirements {
        pip.args(["-r", file]);
    }
    run(&mut pip)?;
    Ok(python)
}

/// Packs every `ssp/<system>/` (a directory with `SystemStructure.ssd`)
/// with the FMUs in `fmus` into `target/ssp/<system>.ssp`, through the
/// orchestrator's own packer (`agvsim export-ssp DIR --fmus`).
fn pack_ssps(fmus: &Path) -> Result<(), String> {
    run(Command::new(cargo()).args(["build", "--release", "--quiet", "-p", "agvsim"]))?;
    let agvsim = target_dir().join("release").join("agvsim");
    let sources = root().join("ssp");
    let mut systems: Vec<PathBuf> = std::fs::read_dir(&sources)
        .map_err(|e| format!("{}: {e}", sources.display()))?
        .filter_map(|e| Some(e.ok()?.path()))
        .filter(|p| p.join("SystemStructure.ssd").is_file())
        .collect();
    systems.sort();
    for dir in systems {
        let name = dir.file_name().expect("a directory").to_string_lossy().into_owned();
        let out = target_dir().join("ssp").join(format!("{name}.ssp"));
        run(Command::new(&agvsim)
            .arg("export-ssp")
            .arg(&dir)
            .arg("--fmus")
            .arg(fmus)
            .arg("--out")
            .arg(&out))?;
        println!("packed {}", out.display());
    }
    Ok(())
}

/// The systems whose SSP sources `ssp/<system>/` are generated.
const SSP_SOURCES: &[&str] = &[
    "closed_loop",
    "closed_loop_ff",
    "closed_loop_truck",
    "closed_loop_truck_ff",
    "validation_ch5",
];

/// Writes each `ssp/<system>/` afresh from `systems/<system>.toml`:
/// `SystemStructure.ssd` with the system's robot and `prototype.ssd` with
/// `robots/prototype.toml`, each with its robot's `.ssv`
/// (`agvsim export-ssp --source-dir`).
fn ssp_sources() -> Result<(), String> {
    run(Command::new(cargo()).args(["build", "--release", "--quiet", "-p", "agvsim"]))?;
    let agvsim = target_dir().join("release").join("agvsim");
    for name in SSP_SOURCES {
        let dir = root().join("ssp").join(name);
        let resources = dir.join("resources");
        if resources.exists() {
            std::fs::remove_dir_all(&resources)
                .map_err(|e| format!("{}: {e}", resources.display()))?;
        }
        let system = root().join("systems").join(format!("{name}.toml"));
        for (ssd, robot) in
            [("SystemStructure.ssd", None), ("prototype.ssd", Some("robots/prototype.toml"))]
        {
            let mut cmd = Command::new(&agvsim);
            cmd.arg("export-ssp").arg(&system).arg("--source-dir").arg(&dir).args(["--ssd", ssd]);
            if let Some(robot) = robot {
                cmd.arg("--robot").arg(root().join(robot));
            }
            run(&mut cmd)?;
        }
        println!("wrote {}", dir.display());
    }
    Ok(())
}

//! The closed-loop robot of ch. 7.4 (systems/closed_loop.toml: 8 unit
//! instances) on test 4, 24.5 s at a 1 ms macro step, Gauss-Seidel,
//! without recording: the wall time of a whole run (median of 5), its
//! real-time factor, and the share of the time in each unit's FMI calls
//! and in the master; then the same loop pulling the docked 260 kg truck
//! (systems/closed_loop_truck.toml).
//!
//! Run with `cargo xtask bench` (it packages the FMUs first). Targets: at
//! least 50x real time on one core alone, 40x with the truck.
use agvsim_engine::execution::{Execution, RunReport};
use agvsim_engine::{system_toml, validate};
use std::path::{Path, PathBuf};
use std::time::Duration;

fn fmu_dir() -> PathBuf {
    std::env::var_os("AGVSIM_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/fmus"))
}

fn main() {
    bench("closed_loop.toml", 50.0);
    bench("closed_loop_truck.toml", 40.0);
}

/// Runs `systems/<file>` five times and prints the median's figures
/// against the real-time `target`.
fn bench(file: &str, target: f64) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let text = std::fs::read_to_string(root.join("systems").join(file)).unwrap();
    let fmus = fmu_dir().canonicalize().expect("the FMUs: run `cargo xtask bench`");
    let robots = root.join("robots").canonicalize().unwrap();
    let text = text
        .replace("\"../target/fmus/", &format!("\"{}/", fmus.display()))
        .replace("\"../robots/", &format!("\"{}/", robots.display()));
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(file);
    std::fs::write(&path, text).unwrap();
    let system = system_toml::read(&path).unwrap();
    let plan = validate::plan(&system).unwrap();
    let simulated = system.experiment.stop - system.experiment.start;

    let mut reports: Vec<RunReport> = (0..5)
        .map(|_| {
            let mut execution = Execution::new(&plan, false).unwrap();
            execution.run(&mut [], &mut |_| {}).into_result().unwrap()
        })
        .collect();
    reports.sort_by_key(|r| r.wall);
    let median = &reports[reports.len() / 2];
    let wall = median.wall.as_secs_f64();
    println!(
        "{file}, test 4: {} steps of {} s ({simulated} s) in {:.3} s: {:.1}x real time (target {target}x)",
        median.steps,
        system.experiment.step,
        wall,
        simulated / wall
    );
    let busy: Duration = median.busy.iter().map(|(_, d)| *d).sum();
    for (name, d) in &median.busy {
        println!(
            "  {name:<8} {:6.1} %  {:8.1} ns/step",
            100.0 * d.as_secs_f64() / wall,
            per_step(*d, median)
        );
    }
    let master = median.wall.saturating_sub(busy);
    println!(
        "  {:<8} {:6.1} %  {:8.1} ns/step",
        "master",
        100.0 * master.as_secs_f64() / wall,
        per_step(master, median)
    );
}

fn per_step(d: Duration, report: &RunReport) -> f64 {
    d.as_secs_f64() * 1e9 / report.steps as f64
}

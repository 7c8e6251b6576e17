//! Per-macro-step overhead of the orchestrator on a 2-unit system
//! (FirstOrder x' = -k x feeding Gain y = u), 1e5 Gauss-Seidel steps,
//! without recording and with a CSV row of both outputs every step, and the
//! same system stepped by FMPy's fixed-step loop in Python for comparison.
//!
//! Run with `cargo xtask bench` (it packages the FMUs first). Targets:
//! at most 300 ns/step without recording, 1 us/step with CSV.
use agvsim_engine::execution::Execution;
use agvsim_engine::observer::{CsvWriter, Observer};
use agvsim_engine::{system_toml, validate};
use std::path::{Path, PathBuf};
use std::time::Instant;

const STEPS: u64 = 100_000;

fn fmu_dir() -> PathBuf {
    std::env::var_os("AGVSIM_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/fmus"))
}

/// Nanoseconds per macro step of one whole run (median of `runs`).
fn measure(system: &Path, out: &Path, record: bool, runs: usize) -> f64 {
    let plan = validate::plan(&system_toml::read(system).unwrap()).unwrap();
    let names = plan.column_names();
    let mut times: Vec<f64> = (0..runs)
        .map(|_| {
            let mut execution = Execution::new(&plan, false).unwrap();
            let mut csv = CsvWriter::create(&out.join("results.csv"), &names, &[]).unwrap();
            let began = Instant::now();
            let mut observers: Vec<&mut dyn Observer> = Vec::new();
            if record {
                observers.push(&mut csv);
            }
            execution.run(&mut observers, &mut |_| {}).into_result().unwrap();
            csv.flush().unwrap();
            began.elapsed().as_secs_f64() * 1e9 / STEPS as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[runs / 2]
}

fn main() {
    let dir = tempfile::tempdir().unwrap();
    let fmus = fmu_dir();
    let (first_order, gain) = (fmus.join("FirstOrder.fmu"), fmus.join("Gain.fmu"));
    assert!(first_order.exists(), "{} is missing: run `cargo xtask bench`", first_order.display());
    let system = dir.path().join("system.toml");
    std::fs::write(
        &system,
        format!(
            r#"[experiment]
stop = {stop}
step = 0.001

[components.decay]
fmu = "{}"
parameters = {{ k = 1.0, g = 0.0, x0 = 1.0 }}

[components.gain]
fmu = "{}"

connections = ["decay.y -> gain.u"]

[recording]
variables = ["decay.y", "gain.y"]
"#,
            first_order.display(),
            gain.display(),
            stop = STEPS as f64 * 0.001,
        ),
    )
    .unwrap();

    let bare = measure(&system, dir.path(), false, 7);
    let csv = measure(&system, dir.path(), true, 7);
    println!("agvsim Gauss-Seidel, 2 units, {STEPS} steps, no recording:      {bare:8.1} ns/step (target 300)");
    println!("agvsim Gauss-Seidel, 2 units, {STEPS} steps, CSV every step:    {csv:8.1} ns/step (target 1000)");

    let python = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/venv/bin/python");
    if !python.exists() {
        println!("FMPy loop: skipped ({} missing: run `cargo xtask test` once)", python.display());
        return;
    }
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/fmpy_loop.py");
    let out = std::process::Command::new(&python)
        .arg(&script)
        .args([first_order.as_os_str(), gain.as_os_str()])
        .arg(STEPS.to_string())
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let fmpy: f64 = String::from_utf8_lossy(&out.stdout).trim().parse().unwrap();
    println!("FMPy fixed-step loop (same FMUs, same order), no recording:  {fmpy:8.1} ns/step");
    println!(
        "ratio FMPy / agvsim: {:.0}x without recording, {:.0}x against agvsim with CSV",
        fmpy / bare,
        fmpy / csv
    );
}

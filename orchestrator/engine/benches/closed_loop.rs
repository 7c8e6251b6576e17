//! The closed-loop robot of ch. 7.4 (systems/closed_loop.toml: 8 unit
//! instances) on test 4, 24.5 s at a 1 ms macro step, Gauss-Seidel, as the
//! demo runs it: a CSV row every 10 ms and the plots' rows kept (drawing
//! the SVGs, the command line's part once the run is over, is not timed).
//! Prints the wall time of a whole run (median of 5), its real-time
//! factor, and the share of the time in each unit's FMI calls and in the
//! master; then the same loop pulling the docked 260 kg truck
//! (systems/closed_loop_truck.toml).
//!
//! Under `cargo xtask bench --peers` the same closed loop from its SSP
//! (target/ssp/closed_loop.ssp, packed by `cargo xtask ssp`) runs through
//! agvsim, libcosim's SSP loader and the FMPy master of the tests,
//! alternating, each timed from loading the system to the stop time.
//! libcosim applies the components' parameter bindings but not the
//! system-level one (resources/parameters.ssv: `gear_R.wheel = 2`,
//! `body.castor_friction = true`), and ignores Enumeration variables such
//! as `wheel` altogether; so all three run with the FMU defaults for those
//! two (`wheel = 1`, `castor_friction = false`).
//!
//! Run with `cargo xtask bench` (it packages the FMUs first; the targets
//! are in its table).
mod support;

use agvsim_engine::execution::{Execution, RunReport};
use agvsim_engine::load::{self, Overrides};
use agvsim_engine::observer::{CsvWriter, Observer, PlotCollector};
use agvsim_engine::system::System;
use agvsim_engine::{system_toml, validate};
use std::path::Path;
use std::time::{Duration, Instant};

/// What libcosim cannot apply: (variable, the system's value, the FMU
/// default every tool gets under `--peers`).
const PEER_SETTINGS: [(&str, &str, &str); 2] =
    [("gear_R.wheel", "2", "1"), ("body.castor_friction", "true", "false")];

fn main() {
    let dir = tempfile::tempdir().unwrap();
    let mut figures = Vec::new();
    for (file, key) in [("closed_loop.toml", "robot_x"), ("closed_loop_truck.toml", "truck_x")] {
        let path = dir.path().join(file);
        std::fs::write(&path, system_text(file)).unwrap();
        figures.push((key, bench(&system_toml::read(&path).unwrap(), file, dir.path())));
    }
    support::record("closed_loop", &figures);
    if let Some(python) = support::peers() {
        peers(&python, dir.path());
    }
}

/// `systems/<file>` with its FMU and robot paths made absolute.
fn system_text(file: &str) -> String {
    let text = std::fs::read_to_string(support::root().join("systems").join(file)).unwrap();
    let robots = support::root().join("robots").canonicalize().unwrap();
    text.replace(
        "\"../target/fmus/",
        &format!("\"{}/", support::fmu_dir().canonicalize().unwrap().display()),
    )
    .replace("\"../robots/", &format!("\"{}/", robots.display()))
}

/// One run of `system` recording as it says into `out`.
fn run(system: &System, out: &Path) -> RunReport {
    let plan = validate::plan(system).unwrap();
    let mut execution = Execution::new(&plan, false).unwrap();
    let names = plan.column_names();
    let mut csv = CsvWriter::create(&out.join("results.csv"), &names, &[]).unwrap();
    let mut plots = PlotCollector::new(&system.plots, &names);
    let mut observers: [&mut dyn Observer; 2] = [&mut csv, &mut plots];
    let report = execution.run(&mut observers, &mut |_| {}).into_result().unwrap();
    csv.finish(&report).unwrap();
    report
}

/// Runs `system` five times and prints the median's figures; returns its
/// real-time factor.
fn bench(system: &System, file: &str, out: &Path) -> f64 {
    let simulated = system.experiment.stop - system.experiment.start;
    let mut reports: Vec<RunReport> = (0..5).map(|_| run(system, out)).collect();
    reports.sort_by_key(|r| r.wall);
    let median = &reports[reports.len() / 2];
    let wall = median.wall.as_secs_f64();
    println!(
        "{file}, test 4, CSV every 10 ms and plot rows: {} steps of {} s ({simulated} s) in {:.3} s: {:.1}x real time",
        median.steps,
        system.experiment.step,
        wall,
        simulated / wall
    );
    let busy: Duration = median.busy.iter().map(|(_, d)| *d).sum();
    let master = median.wall.saturating_sub(busy);
    for (name, d) in median.busy.iter().chain([&("master".to_owned(), master)]) {
        println!(
            "  {name:<8} {:6.1} %  {:8.1} ns/step",
            100.0 * d.as_secs_f64() / wall,
            d.as_secs_f64() * 1e9 / median.steps as f64
        );
    }
    simulated / wall
}

/// The closed loop through agvsim (from the SSP), libcosim (from the SSP)
/// and FMPy (from the TOML), alternating; prints the medians and ratios.
fn peers(python: &Path, out: &Path) {
    let ssp = support::root().join("target/ssp/closed_loop.ssp");
    assert!(ssp.exists(), "{} is missing: run `cargo xtask ssp`", ssp.display());
    let set = PEER_SETTINGS.iter().map(|(name, _, default)| format!("{name}={default}"));
    let overrides = Overrides { set: set.collect(), ..Default::default() };
    let mut toml = system_text("closed_loop.toml");
    for (name, bound, default) in PEER_SETTINGS {
        let variable = name.split_once('.').unwrap().1;
        let bound = format!("{variable} = {bound}");
        assert!(
            toml.contains(&bound),
            "systems/closed_loop.toml no longer sets {name} as `{bound}`"
        );
        toml = toml.replace(&bound, &format!("{variable} = {default}"));
    }
    let toml_path = out.join("closed_loop_peers.toml");
    std::fs::write(&toml_path, toml).unwrap();

    let system = load::load(&ssp, &overrides).unwrap();
    let stop = system.experiment.stop;
    // FMPy steps in agvsim's Gauss-Seidel order.
    let order = run(&system, out).order.join(",");
    let figures = support::paired(&mut [
        &mut || {
            let began = Instant::now();
            run(&load::load(&ssp, &overrides).unwrap(), out);
            began.elapsed().as_secs_f64()
        },
        &mut || {
            support::peer(
                python,
                &["closed-loop", "libcosim", ssp.to_str().unwrap(), &stop.to_string()],
            )
        },
        &mut || {
            support::peer(python, &["closed-loop", "fmpy", toml_path.to_str().unwrap(), &order])
        },
    ]);
    let [agvsim, libcosim, fmpy] = figures[..] else { unreachable!() };
    println!(
        "peers, closed_loop.ssp ({} alternating runs each, medians, from loading the system to {stop} s at 1 ms):",
        support::PAIRS
    );
    println!(
        "  all three with {} (FMU defaults: libcosim applies neither the system-level binding nor Enumerations)",
        PEER_SETTINGS.map(|(name, _, default)| format!("{name} = {default}")).join(", ")
    );
    println!("  agvsim   {agvsim:7.3} s  {:7.1}x real time (CSV every 10 ms and plot rows, as the SSP says)", stop / agvsim);
    println!("  libcosim {libcosim:7.3} s  {:7.1}x real time, {:.1}x agvsim's time (no observer but the last value)", stop / libcosim, libcosim / agvsim);
    println!("  FMPy     {fmpy:7.3} s  {:7.1}x real time, {:.1}x agvsim's time (the tests' Python master, recording every 10 ms)", stop / fmpy, fmpy / agvsim);
    support::record(
        "closed_loop_peers",
        &[("agvsim_s", agvsim), ("libcosim_s", libcosim), ("fmpy_s", fmpy)],
    );
}

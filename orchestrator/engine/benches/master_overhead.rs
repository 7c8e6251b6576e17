//! Per-macro-step overhead of the orchestrator on a 2-unit system
//! (FirstOrder x' = -k x feeding Gain y = u), 1e5 Gauss-Seidel steps,
//! without recording and with a CSV row of both outputs every step.
//!
//! Under `cargo xtask bench --peers` the same pair, same FMUs and step, is
//! also stepped by libcosim's fixed-step master (the pair built through its
//! API) and by FMPy's fixed-step loop in Python (`benches/peers.py chain`),
//! alternating with agvsim, and the ratios are printed.
//!
//! Run with `cargo xtask bench` (it packages the FMUs first; the targets
//! are in its table).
mod support;

use agvsim_engine::execution::Execution;
use agvsim_engine::observer::{CsvWriter, Observer};
use agvsim_engine::plan::Plan;
use agvsim_engine::{system_toml, validate};
use std::path::Path;
use std::time::Instant;

const STEPS: u64 = 100_000;
/// The peers are 100x slower: fewer steps keep their runs short.
const PEER_STEPS: u64 = 20_000;

/// Nanoseconds per macro step of one whole run.
fn measure(plan: &Plan, out: &Path, record: bool) -> f64 {
    let mut execution = Execution::new(plan, false).unwrap();
    let mut csv = CsvWriter::create(&out.join("results.csv"), &plan.column_names(), &[]).unwrap();
    let began = Instant::now();
    let mut observers: Vec<&mut dyn Observer> = Vec::new();
    if record {
        observers.push(&mut csv);
    }
    execution.run(&mut observers, &mut |_| {}).into_result().unwrap();
    csv.flush().unwrap();
    began.elapsed().as_secs_f64() * 1e9 / STEPS as f64
}

fn main() {
    let dir = tempfile::tempdir().unwrap();
    let system = dir.path().join("system.toml");
    std::fs::write(&system, support::chain(1, STEPS, "gauss-seidel", 1)).unwrap();
    let plan = validate::plan(&system_toml::read(&system).unwrap()).unwrap();
    let median = |record| {
        support::median(&mut (0..7).map(|_| measure(&plan, dir.path(), record)).collect::<Vec<_>>())
    };
    let (bare, csv) = (median(false), median(true));
    println!("agvsim Gauss-Seidel, 2 units, {STEPS} steps, no recording:   {bare:8.1} ns/step, {:.1} ns per step and unit", bare / 2.0);
    println!("agvsim Gauss-Seidel, 2 units, {STEPS} steps, CSV every step: {csv:8.1} ns/step");
    support::record(
        "master_overhead",
        &[("per_step_ns", bare), ("per_step_and_unit_ns", bare / 2.0), ("per_step_csv_ns", csv)],
    );

    let Some(python) = support::peers() else { return };
    let (first_order, gain) = (support::fmu("FirstOrder"), support::fmu("Gain"));
    let steps = PEER_STEPS.to_string();
    let (first_order, gain) = (first_order.to_str().unwrap(), gain.to_str().unwrap());
    let peer = |tool| support::peer(&python, &["chain", tool, first_order, gain, "1", &steps]);
    let figures = support::paired(&mut [
        &mut || measure(&plan, dir.path(), false),
        &mut || peer("libcosim"),
        &mut || peer("fmpy"),
    ]);
    let [agvsim, libcosim, fmpy] = figures[..] else { unreachable!() };
    println!(
        "peers, the pair without recording ({} alternating runs each, medians; peers {PEER_STEPS} steps):",
        support::PAIRS
    );
    println!("  agvsim   {agvsim:10.1} ns/step");
    println!("  libcosim {libcosim:10.1} ns/step  {:6.0}x agvsim's (its own API: the pair added as slaves and connected)", libcosim / agvsim);
    println!(
        "  FMPy     {fmpy:10.1} ns/step  {:6.0}x agvsim's (the fixed-step loop in Python)",
        fmpy / agvsim
    );
    support::record(
        "master_overhead_peers",
        &[("agvsim_ns", agvsim), ("libcosim_ns", libcosim), ("fmpy_ns", fmpy)],
    );
}

//! How the master's cost grows with the system: FirstOrder feeding a chain
//! of N Gain units (N = 10, 100, 1000), each Gain with one connection in,
//! without recording. The cost per step and unit stays flat when the
//! master is linear in units and connections (a unit's step is a few FMI
//! calls; each connection one copy).
//!
//! Then Jacobi serially and on 2 threads on the same chains (and the
//! 2-unit pair): the pool's hand-off costs microseconds per step, so it
//! pays only when the units' steps cost more than that, and the master
//! keeps it only where its first steps were faster (`src/algorithm/
//! jacobi.rs`): 2 threads should never take much more than serial.
//!
//! Under `cargo xtask bench --peers`, libcosim's fixed-step master on the
//! same chains (built through its API), alternating with agvsim.
//!
//! Run with `cargo xtask bench` (it packages the FMUs first; the targets
//! are in its table).
mod support;

use agvsim_engine::execution::Execution;
use agvsim_engine::{system_toml, validate};
use std::time::Instant;

const CHAINS: [usize; 3] = [10, 100, 1000];
/// Unit steps per run (steps x units): about 0.2 s of agvsim.
const UNIT_STEPS: u64 = 2_000_000;
/// The same for libcosim, 100x slower per unit step.
const PEER_UNIT_STEPS: u64 = 100_000;

fn steps(gains: usize, unit_steps: u64) -> u64 {
    unit_steps / (gains as u64 + 1)
}

/// Nanoseconds per step and unit of a run of the chain of `gains`.
fn measure(gains: usize, algorithm: &str, threads: usize) -> f64 {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("chain.toml");
    let steps = steps(gains, UNIT_STEPS);
    std::fs::write(&path, support::chain(gains, steps, algorithm, threads)).unwrap();
    let plan = validate::plan(&system_toml::read(&path).unwrap()).unwrap();
    let mut execution = Execution::new(&plan, false).unwrap();
    let began = Instant::now();
    execution.run(&mut [], &mut |_| {}).into_result().unwrap();
    began.elapsed().as_secs_f64() * 1e9 / (steps * (gains as u64 + 1)) as f64
}

fn median_of_5(f: impl Fn() -> f64) -> f64 {
    support::median(&mut (0..5).map(|_| f()).collect::<Vec<_>>())
}

fn main() {
    let mut figures = Vec::new();
    for gains in CHAINS {
        let ns = median_of_5(|| measure(gains, "gauss-seidel", 1));
        println!(
            "scaling: FirstOrder + {gains:4} Gains, {gains:4} connections, Gauss-Seidel: {ns:6.1} ns per step and unit"
        );
        figures.push((format!("gauss_seidel_{gains}_ns"), ns));
    }
    for gains in [1, 10, 100, 1000] {
        let serial = median_of_5(|| measure(gains, "jacobi", 1));
        let parallel = median_of_5(|| measure(gains, "jacobi", 2));
        println!(
            "scaling: FirstOrder + {gains:4} Gains, Jacobi serial {serial:6.1}, on 2 threads {parallel:6.1} ns per step and unit ({:.2}x serial's time)",
            parallel / serial
        );
        figures.push((format!("jacobi_{gains}_serial_ns"), serial));
        figures.push((format!("jacobi_{gains}_2_threads_ns"), parallel));
    }
    support::record("scaling", &figures);

    let Some(python) = support::peers() else { return };
    let (first_order, gain) = (support::fmu("FirstOrder"), support::fmu("Gain"));
    let mut peers = Vec::new();
    println!(
        "peers, the chains without recording ({} alternating runs each, medians):",
        support::PAIRS
    );
    for gains in CHAINS {
        let steps = steps(gains, PEER_UNIT_STEPS);
        let args = ["chain", "libcosim", first_order.to_str().unwrap(), gain.to_str().unwrap()]
            .map(String::from);
        let args = [&args[..], &[gains.to_string(), steps.to_string()]].concat();
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let figures =
            support::paired(&mut [&mut || measure(gains, "gauss-seidel", 1), &mut || {
                support::peer(&python, &args) / (gains + 1) as f64
            }]);
        let [agvsim, libcosim] = figures[..] else { unreachable!() };
        println!(
            "  {gains:4} Gains: agvsim {agvsim:6.1}, libcosim {libcosim:8.1} ns per step and unit ({:.0}x agvsim's; libcosim {steps} steps)",
            libcosim / agvsim
        );
        peers.push((format!("libcosim_{gains}_ns"), libcosim));
        peers.push((format!("agvsim_{gains}_ns"), agvsim));
    }
    support::record("scaling_peers", &peers);
}

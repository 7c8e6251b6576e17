//! What the engine's benchmarks share: where the FMUs and the workspace
//! are, the record each writes for `cargo xtask bench`'s table, and the
//! Python of the peers (libcosim, FMPy) when `cargo xtask bench --peers`
//! asks for them.
//!
//! A record is `<AGVSIM_BENCH_DIR>/<bench>.json` (by default
//! `target/bench/`): one JSON object of named figures, each a number in
//! the unit its name ends with (`_ns`, `_s`, `_x`). The table, with the
//! targets, is xtask's (`xtask/src/bench.rs`), so a bench prints figures,
//! not verdicts.
#![allow(dead_code)] // each bench uses a part

use std::path::{Path, PathBuf};
use std::process::Command;

pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

pub fn fmu_dir() -> PathBuf {
    std::env::var_os("AGVSIM_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target/fmus"))
}

/// The packaged FMU `name` (e.g. `Gain`), or a panic saying how to make it.
pub fn fmu(name: &str) -> PathBuf {
    let path = fmu_dir().join(format!("{name}.fmu"));
    assert!(path.exists(), "{} is missing: run `cargo xtask bench`", path.display());
    path.canonicalize().unwrap()
}

/// Writes the figures of `bench` for the table.
pub fn record(bench: &str, figures: &[(impl AsRef<str>, f64)]) {
    let dir = std::env::var_os("AGVSIM_BENCH_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target/bench"));
    std::fs::create_dir_all(&dir).unwrap();
    let object: serde_json::Map<String, serde_json::Value> =
        figures.iter().map(|(name, value)| (name.as_ref().to_string(), (*value).into())).collect();
    let path = dir.join(format!("{bench}.json"));
    std::fs::write(&path, serde_json::to_string_pretty(&object).unwrap()).unwrap();
}

/// The peers' Python (`AGVSIM_PEERS`, set by `cargo xtask bench --peers`),
/// or `None`: the bench measures agvsim alone.
pub fn peers() -> Option<PathBuf> {
    std::env::var_os("AGVSIM_PEERS").map(PathBuf::from)
}

/// Runs `benches/peers.py` with `args` under `python`; its last line of
/// output is the figure.
pub fn peer(python: &Path, args: &[&str]) -> f64 {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/peers.py");
    let out = Command::new(python).arg(&script).args(args).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "peers.py {args:?}: {}{}",
        text,
        String::from_utf8_lossy(&out.stderr)
    );
    let last = text.lines().last().unwrap_or_default();
    last.trim().parse().unwrap_or_else(|_| panic!("peers.py {args:?} printed {text:?}"))
}

/// The median of `xs`.
pub fn median(xs: &mut [f64]) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

/// The system TOML of FirstOrder (x' = -x from 1) feeding a chain of
/// `gains` Gain units, each Gain's `u` from the unit before it (one
/// connection each; 1 gain: the master-overhead pair), `steps` steps of
/// 1 ms by `algorithm` on `threads`, recording the first and last output.
pub fn chain(gains: usize, steps: u64, algorithm: &str, threads: usize) -> String {
    let (first_order, gain) = (fmu("FirstOrder"), fmu("Gain"));
    let mut text = format!(
        "[experiment]\nstop = {stop}\nstep = 0.001\nalgorithm = \"{algorithm}\"\nthreads = {threads}\n\n\
         [components.decay]\nfmu = \"{}\"\nparameters = {{ k = 1.0, g = 0.0, x0 = 1.0 }}\n",
        first_order.display(),
        stop = steps as f64 * 0.001,
    );
    let mut connections = Vec::new();
    for i in 0..gains {
        text += &format!("\n[components.gain{i}]\nfmu = \"{}\"\n", gain.display());
        let from = if i == 0 { "decay".to_owned() } else { format!("gain{}", i - 1) };
        connections.push(format!("\"{from}.y -> gain{i}.u\""));
    }
    let last = gains - 1;
    format!(
        "connections = [{}]\n\n{text}\n[recording]\nvariables = [\"decay.y\", \"gain{last}.y\"]\n",
        connections.join(", ")
    )
}

/// How often `--peers` runs each tool, alternating.
pub const PAIRS: usize = 5;

/// Runs each of `measures` in turn, [`PAIRS`] rounds (A B C A B C ...,
/// so that a slower moment of the machine falls on all of them), and
/// returns the median of each.
pub fn paired(measures: &mut [&mut dyn FnMut() -> f64]) -> Vec<f64> {
    let mut figures = vec![Vec::new(); measures.len()];
    for _ in 0..PAIRS {
        for (measure, figures) in measures.iter_mut().zip(&mut figures) {
            figures.push(measure());
        }
    }
    figures.iter_mut().map(|f| median(f)).collect()
}

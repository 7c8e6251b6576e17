//! `agvsim sweep` against the targets (run with the packaged FMUs,
//! `cargo xtask fmus`): a 64-case sweep of a short closed loop
//! (systems/closed_loop.toml, test 4's first 0.5 s, the Trajectory's v_max
//! scattered) at `--jobs 1` and `--jobs 2`; and one case as a sweep of one
//! against the same case as `agvsim run` (both processes, both writing
//! results.csv), whose difference is the sweep's per-case overhead.
use criterion::{criterion_group, criterion_main, Criterion};
use std::path::Path;
use std::process::Command;

const AGVSIM: &str = env!("CARGO_BIN_EXE_agvsim");

/// The closed loop, by absolute path (its FMUs are relative to it).
fn closed_loop() -> String {
    let system = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../systems/closed_loop.toml");
    system.canonicalize().expect("systems/closed_loop.toml").display().to_string()
}

/// A sweep file of `cases` runs of `stop` s each, keeping their results as `keep` says.
fn sweep_file(dir: &Path, cases: usize, stop: f64, keep: &str) -> String {
    let values = if cases == 1 {
        "values = [0.5]".to_owned()
    } else {
        format!("uniform = [0.4, 0.6]\nsamples = {cases}")
    };
    let text = format!(
        "system = {:?}\nkeep = {keep:?}\n[[dimension]]\nexperiment = \"stop\"\nvalues = [{stop}]\n\
         [[dimension]]\nvariable = \"traj.v_max\"\n{values}\n\
         [[metric]]\nname = \"use_L\"\npeak = \"body.use_L\"\n",
        closed_loop()
    );
    let path = dir.join(format!("sweep_{cases}_{keep}.toml"));
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

fn status(command: &mut Command) {
    let out = command.output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}

/// `agvsim sweep FILE --out OUT --quiet` (OUT emptied first) plus `extra`.
fn sweep(file: &str, out: &Path, extra: &[&str]) {
    let _ = std::fs::remove_dir_all(out);
    status(Command::new(AGVSIM).args(["sweep", file, "--quiet", "--out"]).arg(out).args(extra));
}

fn parallel(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    let file = sweep_file(dir.path(), 64, 0.5, "none");
    let out = dir.path().join("out");
    let mut group = c.benchmark_group("sweep 64 closed-loop cases of 0.5 s");
    group.sample_size(10);
    for jobs in ["1", "2"] {
        group.bench_function(format!("--jobs {jobs}"), |b| {
            b.iter(|| sweep(&file, &out, &["--jobs", jobs]))
        });
    }
    group.finish();
}

fn overhead(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    let file = sweep_file(dir.path(), 1, 2.0, "all");
    let out = dir.path().join("out");
    let mut group = c.benchmark_group("one closed-loop case of 2 s");
    group.sample_size(20);
    group.bench_function("agvsim run", |b| {
        b.iter(|| {
            status(
                Command::new(AGVSIM)
                    .args([
                        "run",
                        &closed_loop(),
                        "--quiet",
                        "--stop",
                        "2",
                        "--set",
                        "traj.v_max=0.5",
                        "--out",
                    ])
                    .arg(&out),
            )
        })
    });
    group.bench_function("agvsim sweep of one case", |b| {
        b.iter(|| sweep(&file, &out, &["--jobs", "1"]))
    });
    group.finish();
}

criterion_group!(benches, parallel, overhead);
criterion_main!(benches);

//! Writes `summary.json`, whatever the end of the run: its `status`
//! (`completed`, `terminated`, `failed` or `interrupted`), the `component`
//! that terminated or failed it (null otherwise), the `time_reached` (the
//! time of the last row of results.csv) and the `error` (null without
//! one); steps done, wall time, real-time factor (simulated time over wall
//! time: above 1 is faster than real time), the stepping order and each
//! component's share of the time spent in FMU calls, and the shared
//! parameter file used (`shared_parameters`, the TOML form's `robot`; null
//! without one), and the `agvsim` that ran it (`version`, git `commit`).
//!
//! `files` lists every file the run writes into its directory, so the next
//! run there can remove them ([`super::OutDir`]). [`Summary::start`] writes
//! a first summary with status `running` and that list before anything
//! else is written, so even a run killed outright leaves it. The file is
//! written whole to a temporary name and renamed over the old one: a
//! reader sees one summary or the other, never half of one.
use super::Observer;
use crate::execution::{Outcome, RunReport};
use crate::system::{Experiment, System};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

/// The name of the summary in a run's directory.
pub const SUMMARY: &str = "summary.json";

pub struct Summary {
    path: PathBuf,
    /// The system's description file.
    source: PathBuf,
    experiment: Experiment,
    shared: Option<PathBuf>,
    unconnected_inputs: Vec<String>,
    files: Vec<String>,
}

impl Summary {
    /// The summary of a run of `system` into `dir`, which writes `files`
    /// there (names relative to `dir`; summary.json is added);
    /// `unconnected_inputs` are listed as they are (see
    /// [`crate::plan::Plan::unconnected_inputs`]).
    pub fn new(
        dir: &Path,
        system: &System,
        unconnected_inputs: &[String],
        files: &[String],
    ) -> Self {
        let mut files = files.to_vec();
        files.push(SUMMARY.to_owned());
        Self {
            path: dir.join(SUMMARY),
            source: system.source.clone(),
            experiment: system.experiment.clone(),
            shared: system.shared.as_ref().map(|s| s.file.clone()),
            unconnected_inputs: unconnected_inputs.to_vec(),
            files,
        }
    }

    /// Writes the summary of a run that has begun: status `running`, the
    /// process id and the files the run writes.
    pub fn start(&self) -> Result<(), String> {
        self.write(&json!({
            "system": self.source,
            "status": "running",
            "pid": std::process::id(),
            "files": self.files,
        }))
    }

    fn write(&self, summary: &Value) -> Result<(), String> {
        let at = |e: std::io::Error| format!("{}: {e}", self.path.display());
        let text = serde_json::to_string_pretty(summary).map_err(|e| e.to_string())?;
        let staged = self.path.with_file_name(format!(".{SUMMARY}.part"));
        std::fs::write(&staged, text + "\n").map_err(at)?;
        std::fs::rename(&staged, &self.path).map_err(at)
    }
}

impl Observer for Summary {
    fn finish(&mut self, report: &RunReport) -> Result<(), String> {
        let e = &self.experiment;
        let wall = report.wall.as_secs_f64();
        let busy: f64 = report.busy.iter().map(|(_, d)| d.as_secs_f64()).sum();
        let components: Vec<_> = report
            .busy
            .iter()
            .map(|(name, d)| {
                json!({
                    "name": name,
                    "time_s": d.as_secs_f64(),
                    "share": if busy > 0.0 { d.as_secs_f64() / busy } else { 0.0 },
                })
            })
            .collect();
        let (component, error) = match &report.outcome {
            Outcome::Failed(e) => (e.component.clone(), Some(e.message.clone())),
            Outcome::Terminated { component } => (Some(component.clone()), None),
            Outcome::Completed | Outcome::Interrupted => (None, None),
        };
        let simulated = report.time - e.start;
        self.write(&json!({
            "system": self.source,
            "agvsim": { "version": env!("CARGO_PKG_VERSION"), "commit": crate::COMMIT },
            "status": report.outcome.status(),
            "component": component,
            "time_reached": report.time,
            "error": error,
            "shared_parameters": self.shared,
            "algorithm": e.algorithm.to_string(),
            "start": e.start,
            "stop": e.stop,
            "step": e.step,
            "steps": report.steps,
            "order": report.order,
            "wall_time_s": wall,
            "real_time_factor": if wall > 0.0 { simulated / wall } else { f64::INFINITY },
            "components": components,
            "unconnected_inputs": self.unconnected_inputs,
            "files": self.files,
        }))
    }
}

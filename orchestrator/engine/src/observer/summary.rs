//! Writes `summary.json` when a run reaches its stop time: steps, wall
//! time, real-time factor (simulated time over wall time: above 1 is
//! faster than real time), the stepping order and each component's share
//! of the time spent in FMU calls, and the shared parameter file used
//! (`shared_parameters`, the TOML form's `robot`; null without one).
use super::Observer;
use crate::execution::RunReport;
use crate::system::{Experiment, System};
use std::path::{Path, PathBuf};

pub struct Summary {
    path: PathBuf,
    /// The system's description file.
    source: PathBuf,
    experiment: Experiment,
    shared: Option<PathBuf>,
    unconnected_inputs: Vec<String>,
}

impl Summary {
    /// The summary of a run of `system` into `path`; `unconnected_inputs`
    /// are listed as they are (see [`crate::plan::Plan::unconnected_inputs`]).
    pub fn new(path: &Path, system: &System, unconnected_inputs: &[String]) -> Self {
        Self {
            path: path.to_owned(),
            source: system.source.clone(),
            experiment: system.experiment.clone(),
            shared: system.shared.as_ref().map(|s| s.file.clone()),
            unconnected_inputs: unconnected_inputs.to_vec(),
        }
    }
}

impl Observer for Summary {
    /// Writes the file if the run reached its end; a failed run has none.
    fn finish(&mut self, report: Option<&RunReport>) -> Result<(), String> {
        let Some(report) = report else { return Ok(()) };
        let e = &self.experiment;
        let wall = report.wall.as_secs_f64();
        let busy: f64 = report.busy.iter().map(|(_, d)| d.as_secs_f64()).sum();
        let components: Vec<_> = report
            .busy
            .iter()
            .map(|(name, d)| {
                serde_json::json!({
                    "name": name,
                    "time_s": d.as_secs_f64(),
                    "share": if busy > 0.0 { d.as_secs_f64() / busy } else { 0.0 },
                })
            })
            .collect();
        let summary = serde_json::json!({
            "system": self.source,
            "shared_parameters": self.shared,
            "algorithm": e.algorithm.to_string(),
            "start": e.start,
            "stop": e.stop,
            "step": e.step,
            "steps": report.steps,
            "order": report.order,
            "wall_time_s": wall,
            "real_time_factor": if wall > 0.0 { (e.stop - e.start) / wall } else { f64::INFINITY },
            "components": components,
            "unconnected_inputs": self.unconnected_inputs,
        });
        let text = serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?;
        std::fs::write(&self.path, text + "\n").map_err(|e| format!("{}: {e}", self.path.display()))
    }
}

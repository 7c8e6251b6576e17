//! One case of a sweep: the base system with the case's values applied,
//! planned and run with the metrics' observer (and a results.csv where the
//! sweep keeps one), a panic caught and recorded as the case's error.
use super::cases::Case;
use super::metrics::MetricObserver;
use super::spec::{Sweep, Target};
use agvsim_engine::execution::{Execution, Outcome, RunReport};
use agvsim_engine::load::{self, Overrides};
use agvsim_engine::observer::{CsvWriter, Observer};
use agvsim_engine::system::{Endpoint, Setting, SettingKind, System, Value};
use agvsim_engine::validate;
use fmi2::schema::VariableType;
use serde::{Deserialize, Serialize};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

/// How a case ended: what a worker process prints as one JSON line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseOutcome {
    /// The metrics' columns (None: no value, NaN).
    pub metrics: Vec<Option<f64>>,
    /// The run's status (`completed`, `terminated`, `failed`), or
    /// `panicked`, or `invalid` when the case's system was refused.
    pub status: String,
    pub error: String,
}

impl CaseOutcome {
    /// Whether the run reached an end its metrics describe.
    pub fn ran(&self) -> bool {
        matches!(self.status.as_str(), "completed" | "terminated")
    }
}

/// The sweep's system with its `robot` and `set` (loaded once; each case
/// starts from a copy).
pub fn base_system(sweep: &Sweep) -> Result<System, String> {
    let overrides = Overrides {
        robot: sweep.robot.clone(),
        set: sweep.set.clone(),
        stop: sweep.stop,
        ..Default::default()
    };
    load::load(&sweep.system, &overrides)
        .map_err(|e| format!("{}: system {}: {e}", sweep.file.display(), sweep.system.display()))
}

/// `base` with the case's `values` applied; the error names the
/// dimension where the sweep file writes it.
pub fn apply(sweep: &Sweep, base: &System, values: &[Value]) -> Result<System, String> {
    let mut system = base.clone();
    for (d, value) in sweep.dimensions.iter().zip(values) {
        let fail = |m: String| format!("{}: dimension '{}': {m}", d.at, d.name);
        match &d.target {
            Target::Variable(name) => {
                let target = Endpoint::parse(name)
                    .ok_or_else(|| fail("expected component.variable".to_owned()))?;
                let component = (system.components.iter_mut())
                    .find(|c| c.name == target.component)
                    .ok_or_else(|| {
                        fail(format!("the system has no component '{}'", target.component))
                    })?;
                component.settings.push(Setting {
                    variable: target.variable,
                    value: value.clone(),
                    kind: SettingKind::ParameterOrInput,
                    at: d.at.clone(),
                });
            }
            Target::Robot(q) => {
                let set = system
                    .shared
                    .as_mut()
                    .ok_or_else(|| fail("the system has no robot file".to_owned()))?;
                let file = set.file.display().to_string();
                let v = (set.values.iter_mut())
                    .find(|v| v.name == *q)
                    .ok_or_else(|| fail(format!("the robot file {file} has no quantity '{q}'")))?;
                v.value = value.clone();
                v.at = d.at.clone();
            }
            Target::Stop => {
                system.experiment.stop = match value {
                    Value::Real(x) => *x,
                    Value::Integer(n) => *n as f64,
                    other => return Err(fail(format!("the stop time {other} is not a number"))),
                };
                system.experiment_origins.push(("stop", d.at.clone()));
            }
        }
    }
    Ok(system)
}

/// Where a kept case's results.csv goes.
pub fn results_path(out: &Path, index: usize) -> PathBuf {
    out.join("runs").join(index.to_string()).join("results.csv")
}

/// Runs `case` in this process: a panic anywhere in it is its error.
pub fn run(sweep: &Sweep, base: &System, case: &Case, results: Option<&Path>) -> CaseOutcome {
    guarded(|| run_unguarded(sweep, base, case, results))
}

/// `f`'s outcome, or a panic in it as a `panicked` outcome with its message.
fn guarded(f: impl FnOnce() -> CaseOutcome) -> CaseOutcome {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(outcome) => outcome,
        Err(payload) => {
            let message = (payload.downcast_ref::<&str>().map(|s| s.to_string()))
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic without a message".to_owned());
            CaseOutcome { metrics: Vec::new(), status: "panicked".to_owned(), error: message }
        }
    }
}

fn run_unguarded(sweep: &Sweep, base: &System, case: &Case, results: Option<&Path>) -> CaseOutcome {
    let invalid =
        |error: String| CaseOutcome { metrics: Vec::new(), status: "invalid".to_owned(), error };
    let system = match apply(sweep, base, &case.values) {
        Ok(s) => s,
        Err(e) => return invalid(e),
    };
    let plan = match validate::plan(&system) {
        Ok(p) => p,
        Err(e) => return invalid(e.to_string()),
    };
    let names = plan.column_names();
    let mut metrics = match MetricObserver::new(&sweep.metrics, &names) {
        Ok(m) => m,
        Err(e) => return invalid(e),
    };
    let mut csv = match results {
        Some(path) => {
            let texts: Vec<usize> = (plan.recorded.iter().enumerate())
                .filter(|(_, (v, _))| v.kind == VariableType::String)
                .map(|(i, _)| i)
                .collect();
            let made = path
                .parent()
                .map_or(Ok(()), std::fs::create_dir_all)
                .map_err(|e| format!("{}: {e}", path.display()));
            match made.and_then(|_| CsvWriter::create(path, &names, &texts)) {
                Ok(w) => Some(w),
                Err(e) => return invalid(e),
            }
        }
        None => None,
    };
    let mut report = match Execution::new(&plan, false) {
        Ok(mut execution) => {
            let mut observers: Vec<&mut dyn Observer> = vec![&mut metrics];
            if let Some(csv) = csv.as_mut() {
                observers.push(csv);
            }
            execution.run(&mut observers, &mut |_| {})
        }
        Err(e) => RunReport::not_started(e),
    };
    if let Some(Err(e)) = csv.as_mut().map(|c| c.finish(&report)) {
        report.outcome = Outcome::Failed(agvsim_engine::execution::RunError {
            component: None,
            time: report.time,
            message: e,
        });
    }
    let error = match &report.outcome {
        Outcome::Failed(e) => e.to_string(),
        Outcome::Terminated { component } => {
            format!("component '{component}' ended the run at t = {} s", report.time)
        }
        _ => String::new(),
    };
    let values = metrics.values().into_iter().map(|v| (!v.is_nan()).then_some(v)).collect();
    CaseOutcome { metrics: values, status: report.outcome.status().to_owned(), error }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_in_a_case_is_its_error() {
        let outcome = guarded(|| panic!("index {} out of range", 7));
        assert_eq!(outcome.status, "panicked");
        assert_eq!(outcome.error, "index 7 out of range");
        assert!(!outcome.ran());
        let fine = CaseOutcome {
            metrics: vec![Some(1.0)],
            status: "completed".to_owned(),
            error: String::new(),
        };
        assert_eq!(guarded(|| fine.clone()), fine);
    }
}

//! The commands of `agvsim`, as functions that return what went wrong.
use crate::execution::Execution;
use crate::recorder::Recorder;
use crate::system::{Endpoint, Location, Setting, SettingKind, System, SystemError};
use crate::{output, ssp, system_toml, validate};
use std::path::Path;
use std::time::{Duration, Instant};

/// What the command line changes in a system.
#[derive(Debug, Default, Clone)]
pub struct Overrides {
    pub stop: Option<f64>,
    pub step: Option<f64>,
    pub algorithm: Option<String>,
    pub threads: Option<usize>,
    /// `component.variable=value`: a parameter or an input start value.
    pub set: Vec<String>,
}

/// Reads a system description and applies the overrides.
pub fn load(path: &Path, overrides: &Overrides) -> Result<System, SystemError> {
    // Both forms land in the one system model (DESIGN section 6).
    let mut system = if ssp::is_ssp(path) { ssp::read(path)? } else { system_toml::read(path)? };
    let e = &mut system.experiment;
    if let Some(stop) = overrides.stop {
        e.stop = stop;
    }
    if let Some(step) = overrides.step {
        e.step = step;
    }
    if let Some(a) = &overrides.algorithm {
        e.algorithm =
            a.parse().map_err(|m: String| SystemError::new(format!("--algorithm: {m}")))?;
    }
    if let Some(t) = overrides.threads {
        e.threads = t.max(1);
    }
    for text in &overrides.set {
        let bad = || SystemError::new(format!("--set {text}: expected component.variable=value"));
        let (name, value) = text.split_once('=').ok_or_else(bad)?;
        let target = Endpoint::parse(name).ok_or_else(bad)?;
        let component =
            system.components.iter_mut().find(|c| c.name == target.component).ok_or_else(|| {
                SystemError::new(format!("--set {text}: unknown component '{}'", target.component))
            })?;
        component.settings.push(Setting {
            variable: target.variable,
            value: system_toml::parse_value(value),
            kind: SettingKind::ParameterOrInput,
            at: Location::command_line(),
        });
    }
    Ok(system)
}

/// `agvsim check`: validates and lists the inputs that keep their start value.
pub fn check(path: &Path, overrides: &Overrides) -> Result<(), String> {
    let system = load(path, overrides).map_err(|e| e.to_string())?;
    let plan = validate::plan(&system).map_err(|e| e.to_string())?;
    println!(
        "{}: {} components, {} connections, {} steps of {} s: ok",
        path.display(),
        plan.components.len(),
        plan.links.len(),
        plan.steps,
        plan.experiment.step
    );
    if !plan.unconnected_inputs.is_empty() {
        println!("unconnected inputs (they keep their start values):");
        for name in &plan.unconnected_inputs {
            println!("  {name}");
        }
    }
    Ok(())
}

/// `agvsim run`: runs the system into `out` (results.csv, summary.json,
/// plots). On a failure the rows recorded so far are written first.
pub fn run(path: &Path, out: &Path, overrides: &Overrides, quiet: bool) -> Result<(), String> {
    let system = load(path, overrides).map_err(|e| e.to_string())?;
    let plan = validate::plan(&system).map_err(|e| e.to_string())?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let names: Vec<String> = plan.recorded.iter().map(|(_, n)| n.clone()).collect();
    let mut recorder =
        Recorder::create(&out.join("results.csv"), &names, !system.plots.is_empty())?;
    let mut execution = Execution::new(&plan, true).map_err(|e| e.to_string())?;

    let bar = indicatif::ProgressBar::with_draw_target(
        Some(plan.steps),
        indicatif::ProgressDrawTarget::hidden(),
    );
    let began = Instant::now();
    let mut shown = false;
    let mut progress = |done: u64| {
        // Only runs that last over a second get a bar.
        if !quiet && !shown && began.elapsed() > Duration::from_secs(1) {
            bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
            shown = true;
        }
        bar.set_position(done);
    };
    let result = execution.run(Some(&mut recorder), &mut progress);
    bar.finish_and_clear();
    let rows = recorder.finish()?;
    let report = result.map_err(|e| {
        format!("{e} (rows up to the failure are in {})", out.join("results.csv").display())
    })?;

    output::write_summary(&out.join("summary.json"), &system, &report, &plan.unconnected_inputs)?;
    output::draw_plots(out, &system.plots, &names, &rows)?;
    if !quiet {
        let wall = report.wall.as_secs_f64();
        println!(
            "{} steps in {wall:.3} s (real-time factor {:.1}); results in {}",
            report.steps,
            (system.experiment.stop - system.experiment.start) / wall,
            out.display()
        );
    }
    Ok(())
}

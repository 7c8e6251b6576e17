//! `agvsim run` and `agvsim check`: a system through the engine, with a
//! progress bar and the plots its description asks for.
use crate::plot;
use agvsim_engine::execution::Execution;
use agvsim_engine::load::{self, Overrides};
use agvsim_engine::observer::{CsvWriter, Observer, PlotCollector, Summary};
use agvsim_engine::plan::Plan;
use agvsim_engine::system::Number;
use agvsim_engine::validate;
use std::path::Path;
use std::time::{Duration, Instant};

/// `agvsim check`: validates, names the robot file, and lists the inputs
/// that keep their start value and the robot's quantities no unit has.
pub fn check(path: &Path, overrides: &Overrides) -> Result<(), String> {
    let system = load::load(path, overrides).map_err(|e| e.to_string())?;
    let plan = validate::plan(&system).map_err(|e| e.to_string())?;
    warn(&plan);
    println!(
        "{}: {} components, {} connections, {} steps of {} s: ok",
        path.display(),
        plan.components.len(),
        plan.links.len(),
        plan.steps,
        Number(plan.experiment.step)
    );
    if let Some(set) = &system.shared {
        println!("robot: {}", set.file.display());
    }
    if !plan.unused_shared.is_empty() {
        println!("robot quantities no component has:");
        println!("  {}", plan.unused_shared.join(", "));
    }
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
    let system = load::load(path, overrides).map_err(|e| e.to_string())?;
    let plan = validate::plan(&system).map_err(|e| e.to_string())?;
    warn(&plan);
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let names = plan.column_names();
    let mut csv = CsvWriter::create(&out.join("results.csv"), &names)?;
    let mut plots = PlotCollector::new(&system.plots, &names);
    let mut summary = Summary::new(&out.join("summary.json"), &system, &plan.unconnected_inputs);
    let mut execution = Execution::new(&plan, true).map_err(|e| e.to_string())?;

    let mut progress = Progress::new(plan.steps, quiet);
    let mut observers: [&mut dyn Observer; 3] = [&mut csv, &mut plots, &mut summary];
    let result = execution.run(&mut observers, &mut |done| progress.show(done));
    progress.finish();
    for observer in observers {
        observer.finish(result.as_ref().ok())?;
    }
    let report = result.map_err(|e| {
        format!("{e} (rows up to the failure are in {})", out.join("results.csv").display())
    })?;
    plot::draw_plots(out, &system.plots, plots.names(), plots.rows())?;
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

/// Prints the plan's warnings to stderr.
fn warn(plan: &Plan) {
    for w in &plan.warnings {
        eprintln!("agvsim: warning: {w}");
    }
}

/// The progress bar of a run: only runs that last over a second get one.
struct Progress {
    bar: indicatif::ProgressBar,
    began: Instant,
    quiet: bool,
    shown: bool,
}

impl Progress {
    fn new(steps: u64, quiet: bool) -> Self {
        let hidden = indicatif::ProgressDrawTarget::hidden();
        let bar = indicatif::ProgressBar::with_draw_target(Some(steps), hidden);
        Self { bar, began: Instant::now(), quiet, shown: false }
    }

    /// `done` steps of the run are done.
    fn show(&mut self, done: u64) {
        if !self.quiet && !self.shown && self.began.elapsed() > Duration::from_secs(1) {
            self.bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
            self.shown = true;
        }
        self.bar.set_position(done);
    }

    fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

//! `agvsim run` and `agvsim check`: a system through the engine, with a
//! progress bar and the plots its description asks for.
use crate::interrupt::Interrupt;
use crate::{plot, report};
use agvsim_engine::execution::{Execution, Outcome, RunError, RunReport};
use agvsim_engine::load::{self, Overrides};
use agvsim_engine::observer::{CsvWriter, Observer, OutDir, PlotCollector, Summary};
use agvsim_engine::plan::Plan;
use agvsim_engine::system::{Endpoint, Number};
use agvsim_engine::validate;
use fmi2::schema::VariableType;
use std::path::Path;
use std::process::ExitCode;
use std::time::{Duration, Instant};

/// The results' name in the output directory.
const RESULTS: &str = "results.csv";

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
/// plots), holding `out` for the run ([`OutDir`]). Every run that starts
/// writes summary.json, however it ends; the rows recorded before a
/// failure or an interruption are kept. SIGINT or SIGTERM stops the run at
/// the end of the current step (a second one ends the process at once);
/// the exit code is then 128 + the signal's number, as a shell reports a
/// process the signal ended.
pub fn run(
    path: &Path,
    out: &Path,
    overrides: &Overrides,
    quiet: bool,
) -> Result<ExitCode, String> {
    let system = load::load(path, overrides).map_err(|e| e.to_string())?;
    let plan = validate::plan(&system).map_err(|e| e.to_string())?;
    warn(&plan);
    let dir = OutDir::claim(out)?;
    let signal = Interrupt::register()?;
    let results = out.join(RESULTS);
    let mut files = vec![RESULTS.to_owned(), report::REPORT.to_owned()];
    files.extend(system.plots.iter().map(|p| p.file.to_string_lossy().into_owned()));
    let names = plan.column_names();
    let texts: Vec<usize> = (plan.recorded.iter().enumerate())
        .filter(|(_, (v, _))| v.kind == VariableType::String)
        .map(|(i, _)| i)
        .collect();
    let mut csv = CsvWriter::create(&results, &names, &texts)?;
    let mut summary = Summary::new(out, &system, &plan.unconnected_inputs, &files);
    summary.start()?;
    let mut plots = PlotCollector::new(&system.plots, &names);
    let mut report = match Execution::new(&plan, true) {
        Ok(mut execution) => {
            execution.interrupt_on(signal.flag.clone());
            let mut progress = Progress::new(plan.steps, quiet);
            let mut observers: [&mut dyn Observer; 2] = [&mut csv, &mut plots];
            let report = execution.run(&mut observers, &mut |done| progress.show(done));
            progress.finish();
            report
        }
        Err(e) => RunReport::not_started(e),
    };
    // The files of an ending run are written even when it failed, each
    // failure of theirs making the run a failed one, summary.json last.
    let written = csv.finish(&report).and_then(|_| plots.finish(&report)).and_then(|_| {
        let rows: Vec<&[f64]> = plots.rows().collect();
        let unit_of = |e: &Endpoint| {
            let c = plan.components.iter().find(|c| c.name == e.component)?;
            c.fmu.model_description().unit_of(&e.variable).map(str::to_owned)
        };
        plot::draw_plots(out, &system.plots, plots.names(), &rows, &unit_of)
    });
    let written = written.and_then(|_| report::run_page(out, &system, &plan, &report));
    if let (Err(e), false) = (&written, matches!(report.outcome, Outcome::Failed(_))) {
        let error = RunError { component: None, time: report.time, message: e.clone() };
        report.outcome = Outcome::Failed(error);
    }
    summary.finish(&report)?;
    drop(dir);
    let wall = report.wall.as_secs_f64();
    match &report.outcome {
        Outcome::Failed(e) => {
            Err(format!("{e} (rows up to the failure are in {})", results.display()))
        }
        Outcome::Interrupted => {
            let (name, code) = signal.received();
            eprintln!(
                "agvsim: interrupted by {name} at t = {} s after {} steps; results up to it in {}",
                report.time,
                report.steps,
                out.display()
            );
            Ok(ExitCode::from(code))
        }
        Outcome::Terminated { component } => {
            eprintln!(
                "agvsim: component '{component}' ended the run at t = {} s (fmi2Terminated) after {} steps; results in {}",
                report.time,
                report.steps,
                out.display()
            );
            Ok(ExitCode::SUCCESS)
        }
        Outcome::Completed => {
            if !quiet {
                println!(
                    "{} steps in {wall:.3} s (real-time factor {:.1}); results in {}, report {}",
                    report.steps,
                    (report.time - system.experiment.start) / wall,
                    out.display(),
                    out.join(report::REPORT).display()
                );
            }
            Ok(ExitCode::SUCCESS)
        }
    }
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

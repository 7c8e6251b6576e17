//! Running a [`Plan`]: instantiate the components, initialize them
//! ([`crate::initialization`]), then step them to the stop time with a
//! master ([`crate::algorithm`]), handing the recorded rows to observers
//! ([`crate::observer`]).
//!
//! Time is `t0 + k h` from an integer step counter, so the run ends exactly
//! at the stop time. Every run ends with a [`RunReport`] whose [`Outcome`]
//! says how: it reached the stop time, was interrupted (a flag set from
//! outside, see [`Execution::interrupt_on`]), or a call failed (with the
//! component, the time and what the FMU logged). The rows recorded before
//! the end are kept, and the last row is at the time reached.
//!
//! The interrupt flag is read once per macro step with a relaxed load: a
//! plain memory read, nothing beside the FMU calls of a step.
use crate::algorithm::{GaussSeidel, Jacobi, Master, MultiRate};
use crate::coupling::{Coupling, Source};
use crate::graph;
use crate::initialization::Initialization;
use crate::observer::Observer;
use crate::plan::{Plan, VarRef};
use crate::system::{Algorithm, Value};
use crate::unit::{ByType, Unit};
use fmi2::import::{CallError, Instance};
use fmi2::schema::VariableType;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Why a run stopped early.
#[derive(Debug, Clone, PartialEq)]
pub struct RunError {
    pub component: Option<String>,
    /// \[s\]
    pub time: f64,
    pub message: String,
}

impl RunError {
    /// A failed call of `unit` at `t`.
    pub(crate) fn call(unit: &str, t: f64, e: CallError) -> Self {
        Self { component: Some(unit.to_owned()), time: t, message: e.to_string() }
    }
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.component {
            Some(c) => write!(f, "component '{c}' failed at t = {} s: {}", self.time, self.message),
            None => write!(f, "at t = {} s: {}", self.time, self.message),
        }
    }
}

impl std::error::Error for RunError {}

/// How a run ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// It reached the stop time.
    Completed,
    /// The interrupt flag was set: it stopped at the end of a macro step.
    Interrupted,
    /// A call failed, or an observer could not take a row.
    Failed(RunError),
}

impl Outcome {
    /// `completed`, `interrupted` or `failed`, as summary.json says it.
    pub fn status(&self) -> &'static str {
        match self {
            Self::Completed => "completed",
            Self::Interrupted => "interrupted",
            Self::Failed(_) => "failed",
        }
    }
}

/// How a run ended and what it measured.
#[derive(Debug, Clone)]
pub struct RunReport {
    pub outcome: Outcome,
    /// The last communication point every unit reached \[s\]: the time of
    /// the last recorded row (of a failed run: the start of the failed
    /// step).
    pub time: f64,
    /// Macro steps done.
    pub steps: u64,
    pub wall: Duration,
    /// Time spent in each component's calls, by name.
    pub busy: Vec<(String, Duration)>,
    /// The Gauss-Seidel order (Jacobi: description order), by name.
    pub order: Vec<String>,
}

impl RunReport {
    /// The report of a run that failed before its first step: `e`.
    pub fn not_started(e: RunError) -> Self {
        let time = e.time;
        Self {
            outcome: Outcome::Failed(e),
            time,
            steps: 0,
            wall: Duration::ZERO,
            busy: Vec::new(),
            order: Vec::new(),
        }
    }

    /// The report if the run did not fail, else its error.
    pub fn into_result(self) -> Result<Self, RunError> {
        match self.outcome {
            Outcome::Failed(e) => Err(e),
            _ => Ok(self),
        }
    }
}

pub struct Execution {
    coupling: Coupling,
    master: Box<dyn Master>,
    initialization: Initialization,
    /// Recorded columns: (unit, slot)…
    columns: Vec<(usize, usize)>,
    /// …and the row they fill.
    row: Vec<f64>,
    start: f64,
    step: f64,
    steps: u64,
    record_every: u64,
    /// Set from outside to stop the run at the end of the current step.
    interrupt: Arc<AtomicBool>,
}

impl Execution {
    /// Instantiates every component and sets its start values; `echo`
    /// prints what the FMUs log.
    pub fn new(plan: &Plan, echo: bool) -> Result<Self, RunError> {
        let e = &plan.experiment;
        let units = instantiate(plan, echo)?;
        let (sources, link_targets) = wire_inputs(plan, &units);
        let columns = recorded_columns(plan, &units);
        let master = choose_master(plan).map_err(|message| RunError {
            component: None,
            time: e.start,
            message,
        })?;
        Ok(Self {
            row: vec![0.0; columns.len()],
            columns,
            master,
            initialization: Initialization::new(plan, link_targets),
            coupling: Coupling::new(units, sources, e.step),
            start: e.start,
            step: e.step,
            steps: plan.steps,
            record_every: plan.record_every,
            interrupt: Arc::new(AtomicBool::new(false)),
        })
    }

    /// The run stops at the end of the macro step in which `flag` becomes
    /// true (a signal handler sets it, say).
    pub fn interrupt_on(&mut self, flag: Arc<AtomicBool>) {
        self.interrupt = flag;
    }

    /// Initializes and runs to the stop time (or until interrupted or a
    /// failure), handing every recorded row to each of `observers` (none:
    /// nothing is recorded); `progress` is told the number of steps done
    /// now and then. Terminates the units unless one failed (an instance
    /// in error may only be freed, which dropping the execution does).
    pub fn run(
        &mut self,
        observers: &mut [&mut dyn Observer],
        progress: &mut dyn FnMut(u64),
    ) -> RunReport {
        let began = Instant::now();
        let (mut outcome, done, time) = self.time_loop(observers, progress);
        if !matches!(outcome, Outcome::Failed(_)) {
            for unit in &mut self.coupling.units {
                if let Err(e) = unit.inst.terminate() {
                    outcome = Outcome::Failed(RunError::call(&unit.name, time, e));
                    break;
                }
            }
        }
        let units = &self.coupling.units;
        RunReport {
            outcome,
            time,
            steps: done,
            wall: began.elapsed(),
            busy: units.iter().map(|u| (u.name.clone(), u.busy)).collect(),
            order: self.master.order().iter().map(|u| units[*u].name.clone()).collect(),
        }
    }

    /// Initialization and the macro steps: how they ended, the steps done
    /// and the time reached.
    fn time_loop(
        &mut self,
        observers: &mut [&mut dyn Observer],
        progress: &mut dyn FnMut(u64),
    ) -> (Outcome, u64, f64) {
        if let Err(e) = self.initialization.run(&mut self.coupling) {
            return (Outcome::Failed(e), 0, self.start);
        }
        let recording = !observers.is_empty();
        let mut recorded = 0;
        if recording {
            if let Err(e) = self.record(self.start, observers) {
                return (Outcome::Failed(e), 0, self.start);
            }
        }
        let mut done = 0;
        let outcome = loop {
            if done == self.steps {
                break Outcome::Completed;
            }
            if self.interrupt.load(Ordering::Relaxed) {
                break Outcome::Interrupted;
            }
            let t = self.time(done);
            if let Err(e) = self.master.step(&mut self.coupling, done, t) {
                return (Outcome::Failed(e), done, t);
            }
            done += 1;
            if recording && (done.is_multiple_of(self.record_every) || done == self.steps) {
                if let Err(e) = self.record(self.time(done), observers) {
                    return (Outcome::Failed(e), done, self.time(done));
                }
                recorded = done;
            }
            if done.is_multiple_of(4096) {
                progress(done);
            }
        };
        let time = self.time(done);
        // The last row is at the time reached, recorded or not.
        if recording && recorded != done {
            if let Err(e) = self.record(time, observers) {
                return (Outcome::Failed(e), done, time);
            }
        }
        (outcome, done, time)
    }

    /// The time after `k` macro steps.
    fn time(&self, k: u64) -> f64 {
        self.start + k as f64 * self.step
    }

    fn record(&mut self, t: f64, observers: &mut [&mut dyn Observer]) -> Result<(), RunError> {
        for (x, (u, slot)) in self.row.iter_mut().zip(&self.columns) {
            *x = self.coupling.units[*u].values[*slot];
        }
        for observer in observers.iter_mut() {
            observer.row(t, &self.row).map_err(|message| RunError {
                component: None,
                time: t,
                message,
            })?;
        }
        Ok(())
    }
}

/// Every component instantiated, set up for the experiment, with its start
/// values set, and the lists of what it is given and what is read from it.
fn instantiate(plan: &Plan, echo: bool) -> Result<Vec<Unit>, RunError> {
    let e = &plan.experiment;
    let mut units = Vec::new();
    for (i, c) in plan.components.iter().enumerate() {
        let at_start = |err: CallError| RunError::call(&c.name, e.start, err);
        let mut inst = c.fmu.instantiate(&c.name, echo).map_err(at_start)?;
        inst.setup_experiment(None, e.start, Some(e.stop)).map_err(at_start)?;
        set_start_values(&mut inst, &c.settings).map_err(at_start)?;
        let set = ByType::collect(plan.links.iter().map(|l| l.to).filter(|v| v.component == i));
        let fetched =
            plan.links.iter().map(|l| l.from).chain(plan.recorded.iter().map(|(v, _)| *v));
        let get = ByType::collect(fetched.filter(|v| v.component == i));
        let input_names = set
            .ordered()
            .map(|(_, vr)| {
                let link = plan.links.iter().find(|l| l.to.component == i && l.to.vr == vr);
                link.map_or_else(|| format!("vr {vr}"), |l| plan.name_of(l.to))
            })
            .collect();
        units.push(Unit::new(c.name.clone(), inst, set, input_names, get));
    }
    Ok(units)
}

fn set_start_values(inst: &mut Instance, settings: &[(VarRef, Value)]) -> Result<(), CallError> {
    for (v, value) in settings {
        match value {
            Value::Real(x) => inst.set_real(&[v.vr], &[*x]),
            Value::Integer(n) => inst.set_integer(&[v.vr], &[*n as i32]),
            Value::Boolean(b) => inst.set_boolean(&[v.vr], &[*b]),
            Value::String(s) => inst.set_string(&[v.vr], &[s.as_str()]),
        }?;
    }
    Ok(())
}

/// Per unit, the sources of its inputs in the order it sets them; and per
/// link, the unit it drives and the position in that unit's inputs.
fn wire_inputs(plan: &Plan, units: &[Unit]) -> (Vec<Vec<Source>>, Vec<(usize, usize)>) {
    let mut sources = vec![Vec::new(); units.len()];
    let mut link_targets = vec![(0, 0); plan.links.len()];
    for (u, unit) in units.iter().enumerate() {
        for (position, (kind, vr)) in unit.set.ordered().enumerate() {
            let same_kind = |k: VariableType| match kind {
                VariableType::Integer => {
                    matches!(k, VariableType::Integer | VariableType::Enumeration)
                }
                other => k == other,
            };
            let (li, l) = plan
                .links
                .iter()
                .enumerate()
                .find(|(_, l)| l.to.component == u && l.to.vr == vr && same_kind(l.to.kind))
                .expect("every set input has its link");
            link_targets[li] = (u, position);
            sources[u].push(Source {
                unit: l.from.component,
                slot: units[l.from.component].slot(l.from),
                factor: l.factor,
                offset: l.offset,
            });
        }
    }
    (sources, link_targets)
}

/// Where each recorded variable's value is: (unit, slot).
fn recorded_columns(plan: &Plan, units: &[Unit]) -> Vec<(usize, usize)> {
    plan.recorded.iter().map(|(v, _)| (v.component, units[v.component].slot(*v))).collect()
}

/// The experiment's algorithm, wrapped for multi-rate when a component
/// steps less often than every macro step.
fn choose_master(plan: &Plan) -> Result<Box<dyn Master>, String> {
    let e = &plan.experiment;
    let n = plan.components.len();
    let master: Box<dyn Master> = match e.algorithm {
        Algorithm::GaussSeidel => Box::new(GaussSeidel::new(graph::stepping_order(plan))),
        Algorithm::Jacobi => Box::new(Jacobi::new(n, e.threads)?),
    };
    let every: Vec<u64> = plan.components.iter().map(|c| c.every).collect();
    Ok(if every.iter().all(|&n| n == 1) {
        master
    } else {
        Box::new(MultiRate::new(master, every, e.step))
    })
}

//! Running a [`Plan`]: instantiate the components, initialize them
//! ([`crate::initialization`]), then step them to the stop time with a
//! master ([`crate::algorithm`]), handing the recorded rows to observers
//! ([`crate::observer`]).
//!
//! Time is `t0 + k h` from an integer step counter, so the run ends exactly
//! at the stop time. Every run ends with a [`RunReport`] whose [`Outcome`]
//! says how: it reached the stop time, a unit ended it (fmi2Terminated:
//! the run ends at that unit's last successful time), it was interrupted
//! (a flag set from outside, see [`Execution::interrupt_on`]), or a call
//! failed (with the component, the time and what the FMU logged). The rows
//! recorded before the end are kept, and the last row is at the time
//! reached. When a unit ends the run past the last row, one more row is
//! recorded there: the ending unit's outputs at its last successful time,
//! those of the units not yet stepped in that macro step as they hold
//! them, and NaN for the units that had already stepped past it.
//!
//! The interrupt flag is read once per macro step with a relaxed load: a
//! plain memory read, nothing beside the FMU calls of a step.
use crate::algorithm::{GaussSeidel, Jacobi, Master, MultiRate};
use crate::coupling::{Coupling, Source, TextSource};
use crate::graph;
use crate::initialization::Initialization;
use crate::messages::Messages;
use crate::observer::Observer;
use crate::plan::{Plan, VarRef};
use crate::system::{Algorithm, Value};
use crate::unit::{ByType, Unit};
use fmi2::import::{CallError, Fmu, Instance};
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

/// Why a macro step stopped short, as a master reports it.
#[derive(Debug, Clone, PartialEq)]
pub enum Halt {
    Failed(RunError),
    /// The unit ends the run (fmi2Discard with fmi2Terminated) at `time`,
    /// its last successful time.
    Terminated {
        component: String,
        time: f64,
    },
}

impl From<RunError> for Halt {
    fn from(e: RunError) -> Self {
        Self::Failed(e)
    }
}

/// How a run ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// It reached the stop time.
    Completed,
    /// A unit ended it (fmi2Terminated) at the report's time.
    Terminated { component: String },
    /// The interrupt flag was set: it stopped at the end of a macro step.
    Interrupted,
    /// A call failed, or an observer could not take a row.
    Failed(RunError),
}

impl Outcome {
    /// `completed`, `terminated`, `interrupted` or `failed`, as
    /// summary.json says it.
    pub fn status(&self) -> &'static str {
        match self {
            Self::Completed => "completed",
            Self::Terminated { .. } => "terminated",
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
    /// What the FMUs logged at warning level or above.
    pub messages: Messages,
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
            messages: Messages::default(),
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
    /// Recorded numeric columns…
    columns: Vec<NumberColumn>,
    /// …and the row they fill (NaN at the String columns)…
    row: Vec<f64>,
    /// …the String columns: (unit, slot), and their values.
    text_columns: Vec<(usize, usize)>,
    texts: Vec<String>,
    start: f64,
    step: f64,
    steps: u64,
    /// The time after the last step.
    end: f64,
    record_every: u64,
    /// Set from outside to stop the run at the end of the current step.
    interrupt: Arc<AtomicBool>,
    /// What the FMUs logged at warning level or above, so far.
    messages: Messages,
}

impl Execution {
    /// Instantiates every component and sets its start values; `echo`
    /// prints what the FMUs log.
    pub fn new(plan: &Plan, echo: bool) -> Result<Self, RunError> {
        let e = &plan.experiment;
        let units = instantiate(plan, echo)?;
        let (sources, text_sources, link_targets) = wire_inputs(plan, &units);
        let (columns, text_columns) = recorded_columns(plan, &units);
        let master = choose_master(plan).map_err(|message| RunError {
            component: None,
            time: e.start,
            message,
        })?;
        Ok(Self {
            row: vec![f64::NAN; plan.recorded.len()],
            columns,
            texts: vec![String::new(); text_columns.len()],
            text_columns,
            master,
            initialization: Initialization::new(plan, link_targets),
            coupling: Coupling::new(units, sources, text_sources, e.step),
            start: e.start,
            step: e.step,
            steps: plan.steps,
            end: match plan.last_step {
                Some(_) => e.stop,
                None => e.start + plan.steps as f64 * e.step,
            },
            record_every: plan.record_every,
            interrupt: Arc::new(AtomicBool::new(false)),
            messages: Messages::default(),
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
        self.messages.collect(units);
        RunReport {
            outcome,
            time,
            steps: done,
            wall: began.elapsed(),
            busy: units.iter().map(|u| (u.name.clone(), u.busy)).collect(),
            order: self.master.order().iter().map(|u| units[*u].name.clone()).collect(),
            messages: std::mem::take(&mut self.messages),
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
            match self.master.step(&mut self.coupling, done, t) {
                Ok(()) => {}
                Err(Halt::Failed(e)) => return (Outcome::Failed(e), done, t),
                Err(Halt::Terminated { component, time }) => {
                    let last_row = self.time(recorded);
                    if recording && time > last_row {
                        self.hide_later_units(time);
                        if let Err(e) = self.record(time, observers) {
                            return (Outcome::Failed(e), done, time);
                        }
                    }
                    return (Outcome::Terminated { component }, done, time);
                }
            }
            done += 1;
            if recording && (done.is_multiple_of(self.record_every) || done == self.steps) {
                if let Err(e) = self.record(self.time(done), observers) {
                    return (Outcome::Failed(e), done, self.time(done));
                }
                recorded = done;
            }
            if done.is_multiple_of(Messages::EVERY) {
                self.messages.collect(&self.coupling.units);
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

    /// For the row at `t` where a unit ended the run: the values of the
    /// units that stepped past `t` in this macro step are not values at
    /// `t`, and are recorded as NaN (their Strings empty).
    #[cold]
    fn hide_later_units(&mut self, t: f64) {
        for unit in &mut self.coupling.units {
            if unit.at > t {
                unit.values.fill(f64::NAN);
                unit.texts.iter_mut().for_each(String::clear);
            }
        }
    }

    /// The time after `k` macro steps: the stop time after the last.
    fn time(&self, k: u64) -> f64 {
        if k == self.steps {
            self.end
        } else {
            self.start + k as f64 * self.step
        }
    }

    fn record(&mut self, t: f64, observers: &mut [&mut dyn Observer]) -> Result<(), RunError> {
        let units = &self.coupling.units;
        for &(position, u, slot) in &self.columns {
            self.row[position] = units[u].values[slot];
        }
        for (x, &(u, slot)) in self.texts.iter_mut().zip(&self.text_columns) {
            x.clone_from(&units[u].texts[slot]);
        }
        for observer in observers.iter_mut() {
            observer.row(t, &self.row, &self.texts).map_err(|message| RunError {
                component: None,
                time: t,
                message,
            })?;
        }
        Ok(())
    }
}

/// Every component's FMU unpacked and opened (each archive once, shared by
/// its components), instantiated, set up for the experiment, with its
/// start values set, and the lists of what it is given and what is read
/// from it.
fn instantiate(plan: &Plan, echo: bool) -> Result<Vec<Unit>, RunError> {
    let e = &plan.experiment;
    let mut loaded: Vec<Fmu> = Vec::new();
    let mut units = Vec::new();
    for (i, c) in plan.components.iter().enumerate() {
        let fmu = match loaded.iter().find(|f| f.path() == c.fmu.path()) {
            Some(fmu) => fmu.clone(),
            None => {
                let fmu = c.fmu.load().map_err(|err| RunError {
                    component: Some(c.name.clone()),
                    time: e.start,
                    message: err.to_string(),
                })?;
                loaded.push(fmu.clone());
                fmu
            }
        };
        let at_start = |err: CallError| RunError::call(&c.name, e.start, err);
        let mut inst = fmu.instantiate(&c.name, echo).map_err(at_start)?;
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

/// Per unit, the sources of its numeric inputs in the order it sets them
/// and of its String inputs; and per link, the unit it drives and the
/// position in that unit's inputs of its kind.
fn wire_inputs(plan: &Plan, units: &[Unit]) -> Wiring {
    let mut sources = vec![Vec::new(); units.len()];
    let mut text_sources = vec![Vec::new(); units.len()];
    let mut link_targets = vec![(0, 0); plan.links.len()];
    // `set` was collected from the links' targets, so each has its link.
    let link_to = |u: usize, vr: u32, kind: &dyn Fn(VariableType) -> bool| {
        (plan.links.iter().enumerate())
            .find(|(_, l)| l.to.component == u && l.to.vr == vr && kind(l.to.kind))
            .expect("every set input has its link")
    };
    for (u, unit) in units.iter().enumerate() {
        for (position, vr) in unit.set.string.iter().enumerate() {
            let (li, l) = link_to(u, *vr, &|k| k == VariableType::String);
            link_targets[li] = (u, position);
            let slot = units[l.from.component].slot(l.from);
            text_sources[u].push(TextSource { unit: l.from.component, slot });
        }
        for (position, (kind, vr)) in unit.set.ordered().enumerate() {
            let same_kind = |k: VariableType| match kind {
                VariableType::Integer => {
                    matches!(k, VariableType::Integer | VariableType::Enumeration)
                }
                other => k == other,
            };
            let (li, l) = link_to(u, vr, &same_kind);
            link_targets[li] = (u, position);
            sources[u].push(Source {
                unit: l.from.component,
                slot: units[l.from.component].slot(l.from),
                factor: l.factor,
                offset: l.offset,
            });
        }
    }
    (sources, text_sources, link_targets)
}

/// A recorded number: (position in the row, unit, slot).
type NumberColumn = (usize, usize, usize);

type Wiring = (Vec<Vec<Source>>, Vec<Vec<TextSource>>, Vec<(usize, usize)>);

/// Where each recorded variable's value is: (position, unit, slot) of the
/// numbers, (unit, slot) of the Strings.
fn recorded_columns(plan: &Plan, units: &[Unit]) -> (Vec<NumberColumn>, Vec<(usize, usize)>) {
    let (mut numbers, mut texts) = (Vec::new(), Vec::new());
    for (position, (v, _)) in plan.recorded.iter().enumerate() {
        let slot = units[v.component].slot(*v);
        if v.kind == VariableType::String {
            texts.push((v.component, slot));
        } else {
            numbers.push((position, v.component, slot));
        }
    }
    (numbers, texts)
}

/// The experiment's algorithm, wrapped for multi-rate when a component
/// steps less often than every macro step or the last step is shorter.
fn choose_master(plan: &Plan) -> Result<Box<dyn Master>, String> {
    let e = &plan.experiment;
    let n = plan.components.len();
    let master: Box<dyn Master> = match e.algorithm {
        Algorithm::GaussSeidel => Box::new(GaussSeidel::new(graph::stepping_order(plan))),
        Algorithm::Jacobi => Box::new(Jacobi::new(n, e.threads)?),
    };
    let every: Vec<u64> = plan.components.iter().map(|c| c.every).collect();
    let end = plan.last_step.map(|_| e.stop);
    Ok(if every.iter().all(|&n| n == 1) && end.is_none() {
        master
    } else {
        Box::new(MultiRate::new(master, every, e.step, end))
    })
}

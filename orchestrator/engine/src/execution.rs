//! Running a [`Plan`]: instantiate the components, initialize them
//! ([`crate::initialization`]), then step them to the stop time with a
//! master ([`crate::algorithm`]), handing the recorded rows to observers
//! ([`crate::observer`]).
//!
//! Time is `t0 + k h` from an integer step counter, so the run ends exactly
//! at the stop time. A failing call stops the run with the component, the
//! time and what the FMU logged; the rows recorded before it are kept.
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

/// What a finished run measured.
#[derive(Debug, Clone)]
pub struct RunReport {
    pub steps: u64,
    pub wall: Duration,
    /// Time spent in each component's calls, by name.
    pub busy: Vec<(String, Duration)>,
    /// The Gauss-Seidel order (Jacobi: description order), by name.
    pub order: Vec<String>,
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
        })
    }

    /// Initializes and runs to the stop time, handing every recorded row
    /// to each of `observers` (none: nothing is recorded); `progress` is
    /// told the number of steps done now and then.
    pub fn run(
        &mut self,
        observers: &mut [&mut dyn Observer],
        progress: &mut dyn FnMut(u64),
    ) -> Result<RunReport, RunError> {
        let began = Instant::now();
        self.initialization.run(&mut self.coupling)?;
        let recording = !observers.is_empty();
        if recording {
            self.record(self.start, observers)?;
        }
        for k in 0..self.steps {
            let t = self.start + k as f64 * self.step;
            self.master.step(&mut self.coupling, k, t)?;
            let done = k + 1;
            if recording && (done.is_multiple_of(self.record_every) || done == self.steps) {
                self.record(self.start + done as f64 * self.step, observers)?;
            }
            if done.is_multiple_of(4096) {
                progress(done);
            }
        }
        let end = self.start + self.steps as f64 * self.step;
        for unit in &mut self.coupling.units {
            unit.inst.terminate().map_err(|e| RunError::call(&unit.name, end, e))?;
        }
        let units = &self.coupling.units;
        Ok(RunReport {
            steps: self.steps,
            wall: began.elapsed(),
            busy: units.iter().map(|u| (u.name.clone(), u.busy)).collect(),
            order: self.master.order().iter().map(|u| units[*u].name.clone()).collect(),
        })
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

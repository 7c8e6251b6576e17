//! Running a [`Plan`]: instantiate the components, initialize them
//! (propagating values through direct feedthrough, iterating algebraic
//! loops to a fixed point), then step them with a fixed-step master:
//!
//! - Gauss-Seidel: components step in [`graph::stepping_order`], each
//!   reading the newest outputs of those before it;
//! - Jacobi: every component steps from the previous point's outputs
//!   (optionally on a thread pool: the inputs are gathered before any
//!   component steps, so the result is the same as serial);
//! - multi-rate: a component with `every = N` steps once per N macro
//!   steps with communication step N h and holds its outputs between.
//!
//! Time is `t0 + k h` from an integer step counter, so the run ends exactly
//! at the stop time. A failing call stops the run with the component, the
//! time and what the FMU logged; the rows recorded before it are kept.
use crate::graph::{self, InitStep, Node};
use crate::recorder::Recorder;
use crate::system::{Algorithm, Value};
use crate::validate::{Plan, VarRef};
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

/// One component at run time.
struct Unit {
    name: String,
    inst: Instance,
    every: u64,
    /// Inputs driven by connections, by type, and their names (in the
    /// order Real, Integer, Boolean) for messages.
    set_real: Vec<u32>,
    set_int: Vec<u32>,
    set_bool: Vec<u32>,
    input_names: Vec<String>,
    /// Variables read after each step (connection sources and recorded
    /// variables), by type; their values in `values`, in that order.
    get_real: Vec<u32>,
    get_int: Vec<u32>,
    get_bool: Vec<u32>,
    values: Vec<f64>,
    ints: Vec<i32>,
    bools: Vec<bool>,
    busy: Duration,
}

/// Where an input's value comes from: `factor * values[slot] + offset` of
/// another unit.
#[derive(Debug, Clone, Copy)]
struct Source {
    unit: usize,
    slot: usize,
    factor: f64,
    offset: f64,
}

pub struct Execution {
    units: Vec<Unit>,
    /// Per unit, the sources of its inputs (Real, Integer, Boolean order)…
    sources: Vec<Vec<Source>>,
    /// …and their gathered values.
    inputs: Vec<Vec<f64>>,
    /// Recorded columns: (unit, slot).
    columns: Vec<(usize, usize)>,
    row: Vec<f64>,
    order: Vec<usize>,
    init_order: Vec<InitStep>,
    start: f64,
    step: f64,
    steps: u64,
    algorithm: Algorithm,
    record_every: u64,
    tolerance: f64,
    max_iterations: usize,
    pool: Option<rayon::ThreadPool>,
    /// Per link: the target (unit, position in its inputs), and the value
    /// initialization last set it to.
    link_targets: Vec<(usize, usize)>,
    link_values: Vec<f64>,
    link_names: Vec<String>,
    output_names: Vec<(VarRef, String)>,
}

fn call_error(unit: &str, t: f64, e: CallError) -> RunError {
    RunError { component: Some(unit.to_owned()), time: t, message: e.to_string() }
}

impl Unit {
    fn slot(&self, v: VarRef) -> usize {
        let (list, base) = match v.kind {
            VariableType::Real => (&self.get_real, 0),
            VariableType::Integer | VariableType::Enumeration => {
                (&self.get_int, self.get_real.len())
            }
            _ => (&self.get_bool, self.get_real.len() + self.get_int.len()),
        };
        base + list.iter().position(|vr| *vr == v.vr).expect("slot of a fetched variable")
    }

    /// Sets the connected inputs to `input` (Real, Integer, Boolean order).
    #[inline]
    fn push(&mut self, input: &[f64]) -> Result<(), CallError> {
        let (nr, ni) = (self.set_real.len(), self.set_int.len());
        if nr > 0 {
            self.inst.set_real(&self.set_real, &input[..nr])?;
        }
        if ni > 0 {
            let ints: Vec<i32> = input[nr..nr + ni].iter().map(|v| v.round() as i32).collect();
            self.inst.set_integer(&self.set_int, &ints)?;
        }
        if !self.set_bool.is_empty() {
            let bools: Vec<bool> = input[nr + ni..].iter().map(|v| *v != 0.0).collect();
            self.inst.set_boolean(&self.set_bool, &bools)?;
        }
        Ok(())
    }

    /// Reads every fetched variable into `values`.
    #[inline]
    fn fetch(&mut self) -> Result<(), CallError> {
        let (nr, ni) = (self.get_real.len(), self.get_int.len());
        if nr > 0 {
            self.inst.get_real(&self.get_real, &mut self.values[..nr])?;
        }
        if ni > 0 {
            self.inst.get_integer(&self.get_int, &mut self.ints)?;
            for (v, i) in self.values[nr..nr + ni].iter_mut().zip(&self.ints) {
                *v = f64::from(*i);
            }
        }
        if !self.get_bool.is_empty() {
            self.inst.get_boolean(&self.get_bool, &mut self.bools)?;
            for (v, b) in self.values[nr + ni..].iter_mut().zip(&self.bools) {
                *v = f64::from(u8::from(*b));
            }
        }
        Ok(())
    }

    /// Sets inputs, steps from `t` over `h`, reads outputs.
    #[inline]
    fn advance(&mut self, input: &[f64], t: f64, h: f64) -> Result<(), RunError> {
        let began = Instant::now();
        self.push(input).and_then(|_| self.inst.do_step(t, h)).and_then(|_| self.fetch()).map_err(
            |e| {
                // Say what the unit was given, so the failure can be reproduced.
                let mut error = call_error(&self.name, t, e);
                let given: Vec<String> =
                    self.input_names.iter().zip(input).map(|(n, v)| format!("{n} = {v}")).collect();
                if !given.is_empty() {
                    error.message.push_str(&format!(" (inputs: {})", given.join(", ")));
                }
                error
            },
        )?;
        self.busy += began.elapsed();
        Ok(())
    }
}

/// Reads one variable.
fn get_one(inst: &mut Instance, v: VarRef) -> Result<f64, CallError> {
    Ok(match v.kind {
        VariableType::Real => {
            let mut x = [0.0];
            inst.get_real(&[v.vr], &mut x)?;
            x[0]
        }
        VariableType::Integer | VariableType::Enumeration => {
            let mut x = [0];
            inst.get_integer(&[v.vr], &mut x)?;
            f64::from(x[0])
        }
        _ => {
            let mut x = [false];
            inst.get_boolean(&[v.vr], &mut x)?;
            f64::from(u8::from(x[0]))
        }
    })
}

/// Sets one variable.
fn set_one(inst: &mut Instance, v: VarRef, value: f64) -> Result<(), CallError> {
    match v.kind {
        VariableType::Real => inst.set_real(&[v.vr], &[value]),
        VariableType::Integer | VariableType::Enumeration => {
            inst.set_integer(&[v.vr], &[value.round() as i32])
        }
        _ => inst.set_boolean(&[v.vr], &[value != 0.0]),
    }
    .map(|_| ())
}

impl Execution {
    /// Instantiates every component and sets its start values.
    pub fn new(plan: &Plan, echo: bool) -> Result<Self, RunError> {
        let e = &plan.experiment;
        let at_start = |unit: &str, err: CallError| call_error(unit, e.start, err);
        let mut units = Vec::new();
        for (i, c) in plan.components.iter().enumerate() {
            let mut inst =
                c.fmu.instantiate(&c.name, echo).map_err(|err| at_start(&c.name, err))?;
            inst.setup_experiment(None, e.start, Some(e.stop))
                .map_err(|err| at_start(&c.name, err))?;
            for (v, value) in &c.settings {
                match value {
                    Value::Real(x) => inst.set_real(&[v.vr], &[*x]),
                    Value::Integer(n) => inst.set_integer(&[v.vr], &[*n as i32]),
                    Value::Boolean(b) => inst.set_boolean(&[v.vr], &[*b]),
                    Value::String(s) => inst.set_string(&[v.vr], &[s.as_str()]),
                }
                .map_err(|err| at_start(&c.name, err))?;
            }
            let by_kind = |vars: &mut dyn Iterator<Item = VarRef>| {
                let mut lists = (Vec::new(), Vec::new(), Vec::new());
                for v in vars {
                    let list = match v.kind {
                        VariableType::Real => &mut lists.0,
                        VariableType::Integer | VariableType::Enumeration => &mut lists.1,
                        _ => &mut lists.2,
                    };
                    if !list.contains(&v.vr) {
                        list.push(v.vr);
                    }
                }
                lists
            };
            let (set_real, set_int, set_bool) =
                by_kind(&mut plan.links.iter().map(|l| l.to).filter(|v| v.component == i));
            let fetched =
                plan.links.iter().map(|l| l.from).chain(plan.recorded.iter().map(|(v, _)| *v));
            let (get_real, get_int, get_bool) = by_kind(&mut fetched.filter(|v| v.component == i));
            let n = get_real.len() + get_int.len() + get_bool.len();
            let input_names = set_real
                .iter()
                .chain(&set_int)
                .chain(&set_bool)
                .map(|vr| {
                    let link = plan.links.iter().find(|l| l.to.component == i && l.to.vr == *vr);
                    link.map_or_else(|| format!("vr {vr}"), |l| plan.name_of(l.to))
                })
                .collect();
            units.push(Unit {
                input_names,
                name: c.name.clone(),
                inst,
                every: c.every,
                ints: vec![0; get_int.len()],
                bools: vec![false; get_bool.len()],
                set_real,
                set_int,
                set_bool,
                get_real,
                get_int,
                get_bool,
                values: vec![0.0; n],
                busy: Duration::ZERO,
            });
        }

        let mut sources = vec![Vec::new(); units.len()];
        let mut link_targets = vec![(0, 0); plan.links.len()];
        for (u, unit) in units.iter().enumerate() {
            let ordered = unit
                .set_real
                .iter()
                .map(|vr| (VariableType::Real, *vr))
                .chain(unit.set_int.iter().map(|vr| (VariableType::Integer, *vr)))
                .chain(unit.set_bool.iter().map(|vr| (VariableType::Boolean, *vr)));
            for (position, (kind, vr)) in ordered.enumerate() {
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
        let inputs = sources.iter().map(|s| vec![0.0; s.len()]).collect();
        let columns: Vec<(usize, usize)> =
            plan.recorded.iter().map(|(v, _)| (v.component, units[v.component].slot(*v))).collect();
        let pool = (e.algorithm == Algorithm::Jacobi && e.threads > 1)
            .then(|| rayon::ThreadPoolBuilder::new().num_threads(e.threads).build())
            .transpose()
            .map_err(|err| RunError {
                component: None,
                time: e.start,
                message: format!("thread pool: {err}"),
            })?;
        Ok(Self {
            row: vec![0.0; columns.len()],
            columns,
            order: match e.algorithm {
                Algorithm::GaussSeidel => graph::stepping_order(plan),
                Algorithm::Jacobi => (0..units.len()).collect(),
            },
            init_order: graph::initialization_order(plan),
            units,
            sources,
            inputs,
            start: e.start,
            step: e.step,
            steps: plan.steps,
            algorithm: e.algorithm,
            record_every: plan.record_every,
            tolerance: e.tolerance,
            max_iterations: e.max_iterations,
            pool,
            link_values: vec![f64::NAN; plan.links.len()],
            link_targets,
            link_names: plan.links.iter().map(|l| plan.name_of(l.to)).collect(),
            output_names: plan.links.iter().map(|l| (l.from, plan.name_of(l.from))).collect(),
        })
    }

    /// The input values of unit `u` from the current outputs.
    #[inline]
    fn gather(&mut self, u: usize) {
        for (x, s) in self.inputs[u].iter_mut().zip(&self.sources[u]) {
            *x = s.factor * self.units[s.unit].values[s.slot] + s.offset;
        }
    }

    /// Initialization mode: values propagate through direct feedthrough in
    /// dependency order; an algebraic loop is iterated until its outputs
    /// change by less than the tolerance.
    fn initialize(&mut self) -> Result<(), RunError> {
        let t = self.start;
        for unit in &mut self.units {
            unit.inst.enter_initialization_mode().map_err(|e| call_error(&unit.name, t, e))?;
        }
        for step in std::mem::take(&mut self.init_order) {
            match step {
                InitStep::Once(node) => {
                    self.init_node(node)?;
                }
                InitStep::Loop(nodes) => {
                    let mut converged = false;
                    for _ in 0..self.max_iterations {
                        let mut change: f64 = 0.0;
                        for node in &nodes {
                            change = change.max(self.init_node(*node)?);
                        }
                        if change <= self.tolerance {
                            converged = true;
                            break;
                        }
                    }
                    if !converged {
                        let names: Vec<String> = nodes.iter().map(|n| self.node_name(*n)).collect();
                        return Err(RunError {
                            component: None,
                            time: t,
                            message: format!(
                                "algebraic loop not resolved in {} iterations (tolerance {:e}): {}",
                                self.max_iterations,
                                self.tolerance,
                                names.join(" -> ")
                            ),
                        });
                    }
                }
            }
        }
        for unit in &mut self.units {
            unit.inst.exit_initialization_mode().map_err(|e| call_error(&unit.name, t, e))?;
        }
        for unit in &mut self.units {
            unit.fetch().map_err(|e| call_error(&unit.name, t, e))?;
        }
        Ok(())
    }

    /// Carries out one initialization node; returns the relative change of
    /// the value it read or set (infinite the first time).
    fn init_node(&mut self, node: Node) -> Result<f64, RunError> {
        let t = self.start;
        match node {
            Node::Output(v) => {
                let unit = &mut self.units[v.component];
                let value = get_one(&mut unit.inst, v).map_err(|e| call_error(&unit.name, t, e))?;
                let slot = unit.slot(v);
                let change = (value - unit.values[slot]).abs() / (1.0 + value.abs());
                unit.values[slot] = value;
                Ok(change)
            }
            Node::Input(link) => {
                let (u, position) = self.link_targets[link];
                self.gather(u);
                let value = self.inputs[u][position];
                let unit = &mut self.units[u];
                let (nr, ni) = (unit.set_real.len(), unit.set_int.len());
                let (vr, kind) = if position < nr {
                    (unit.set_real[position], VariableType::Real)
                } else if position < nr + ni {
                    (unit.set_int[position - nr], VariableType::Integer)
                } else {
                    (unit.set_bool[position - nr - ni], VariableType::Boolean)
                };
                set_one(&mut unit.inst, VarRef { component: u, vr, kind }, value)
                    .map_err(|e| call_error(&unit.name, t, e))?;
                let change = (value - self.link_values[link]).abs() / (1.0 + value.abs());
                self.link_values[link] = value;
                Ok(if change.is_nan() { f64::INFINITY } else { change })
            }
        }
    }

    fn node_name(&self, node: Node) -> String {
        match node {
            Node::Output(v) => self
                .output_names
                .iter()
                .find(|(w, _)| *w == v)
                .map_or("?".into(), |(_, n)| n.clone()),
            Node::Input(link) => self.link_names[link].clone(),
        }
    }

    /// One macro step from `t_k = t0 + k h`.
    #[inline]
    fn step(&mut self, k: u64) -> Result<(), RunError> {
        let t = self.start + k as f64 * self.step;
        match self.algorithm {
            Algorithm::GaussSeidel => {
                for i in 0..self.order.len() {
                    let u = self.order[i];
                    let every = self.units[u].every;
                    if k.is_multiple_of(every) {
                        self.gather(u);
                        let h = every as f64 * self.step;
                        self.units[u].advance(&self.inputs[u], t, h)?;
                    }
                }
            }
            Algorithm::Jacobi => {
                for u in 0..self.units.len() {
                    if k.is_multiple_of(self.units[u].every) {
                        self.gather(u);
                    }
                }
                let h = self.step;
                let work = |(unit, input): (&mut Unit, &Vec<f64>)| {
                    if k.is_multiple_of(unit.every) {
                        unit.advance(input, t, unit.every as f64 * h)
                    } else {
                        Ok(())
                    }
                };
                match &self.pool {
                    Some(pool) => {
                        use rayon::prelude::*;
                        let (units, inputs) = (&mut self.units, &self.inputs);
                        pool.install(|| {
                            units.par_iter_mut().zip(inputs.par_iter()).try_for_each(work)
                        })?
                    }
                    None => self.units.iter_mut().zip(&self.inputs).try_for_each(work)?,
                }
            }
        }
        Ok(())
    }

    fn record(&mut self, t: f64, recorder: &mut Recorder) -> Result<(), RunError> {
        for (x, (u, slot)) in self.row.iter_mut().zip(&self.columns) {
            *x = self.units[*u].values[*slot];
        }
        recorder.row(t, &self.row).map_err(|m| RunError {
            component: None,
            time: t,
            message: format!("results.csv: {m}"),
        })
    }

    /// Initializes and runs to the stop time, recording through `recorder`
    /// (none: nothing is recorded); `progress` is told the number of steps
    /// done now and then.
    pub fn run(
        &mut self,
        mut recorder: Option<&mut Recorder>,
        progress: &mut dyn FnMut(u64),
    ) -> Result<RunReport, RunError> {
        let began = Instant::now();
        self.initialize()?;
        if let Some(r) = recorder.as_deref_mut() {
            self.record(self.start, r)?;
        }
        for k in 0..self.steps {
            self.step(k)?;
            let done = k + 1;
            if let Some(r) = recorder.as_deref_mut() {
                if done.is_multiple_of(self.record_every) || done == self.steps {
                    self.record(self.start + done as f64 * self.step, r)?;
                }
            }
            if done.is_multiple_of(4096) {
                progress(done);
            }
        }
        let end = self.start + self.steps as f64 * self.step;
        for unit in &mut self.units {
            unit.inst.terminate().map_err(|e| call_error(&unit.name, end, e))?;
        }
        Ok(RunReport {
            steps: self.steps,
            wall: began.elapsed(),
            busy: self.units.iter().map(|u| (u.name.clone(), u.busy)).collect(),
            order: self.order.iter().map(|u| self.units[*u].name.clone()).collect(),
        })
    }
}

//! Initialization mode: values propagate through direct feedthrough in
//! the dependency order of [`graph::initialization_order`]; an algebraic
//! loop is iterated until its values change by less than the tolerance
//! (a String changes wholly or not at all).
use crate::coupling::Coupling;
use crate::execution::RunError;
use crate::graph::{self, InitStep, Node};
use crate::plan::{Plan, VarRef};
use crate::unit::{get_one, set_one};
use fmi2::schema::VariableType;

/// What initialization needs besides the coupling: the order of its
/// nodes, and per link its target and the value last set.
pub(crate) struct Initialization {
    order: Vec<InitStep>,
    /// Per link: the unit it drives and the position in that unit's inputs…
    link_targets: Vec<(usize, usize)>,
    /// …the value initialization last set it to (a String link's: in
    /// `link_texts`)…
    link_values: Vec<f64>,
    link_texts: Vec<Option<String>>,
    /// …whether it is a String link…
    text_link: Vec<bool>,
    /// …and its name, for messages (as the names of the linked outputs).
    link_names: Vec<String>,
    output_names: Vec<(VarRef, String)>,
    start: f64,
    tolerance: f64,
    max_iterations: usize,
}

impl Initialization {
    /// `link_targets`: per link of `plan`, the unit it drives and the
    /// position in that unit's inputs.
    pub fn new(plan: &Plan, link_targets: Vec<(usize, usize)>) -> Self {
        let e = &plan.experiment;
        Self {
            order: graph::initialization_order(plan),
            link_values: vec![f64::NAN; plan.links.len()],
            link_texts: vec![None; plan.links.len()],
            text_link: plan.links.iter().map(|l| l.to.kind == VariableType::String).collect(),
            link_targets,
            link_names: plan.links.iter().map(|l| plan.name_of(l.to)).collect(),
            output_names: plan.links.iter().map(|l| (l.from, plan.name_of(l.from))).collect(),
            start: e.start,
            tolerance: e.tolerance,
            max_iterations: e.max_iterations,
        }
    }

    /// Enters initialization mode, carries out every step, exits it, and
    /// reads every unit's values once.
    pub fn run(&mut self, c: &mut Coupling) -> Result<(), RunError> {
        let t = self.start;
        for unit in &mut c.units {
            unit.inst.enter_initialization_mode().map_err(|e| RunError::call(&unit.name, t, e))?;
        }
        for step in std::mem::take(&mut self.order) {
            match step {
                InitStep::Once(node) => {
                    self.node(c, node)?;
                }
                InitStep::Loop(nodes) => self.iterate(c, &nodes)?,
            }
        }
        for unit in &mut c.units {
            unit.inst.exit_initialization_mode().map_err(|e| RunError::call(&unit.name, t, e))?;
        }
        for unit in &mut c.units {
            unit.fetch().map_err(|e| RunError::call(&unit.name, t, e))?;
        }
        Ok(())
    }

    /// An algebraic loop, iterated to its fixed point.
    fn iterate(&mut self, c: &mut Coupling, nodes: &[Node]) -> Result<(), RunError> {
        for _ in 0..self.max_iterations {
            let mut change: f64 = 0.0;
            for node in nodes {
                change = change.max(self.node(c, *node)?);
            }
            if change <= self.tolerance {
                return Ok(());
            }
        }
        let names: Vec<String> = nodes.iter().map(|n| self.node_name(*n)).collect();
        Err(RunError {
            component: None,
            time: self.start,
            message: format!(
                "algebraic loop not resolved in {} iterations (tolerance {:e}): {}",
                self.max_iterations,
                self.tolerance,
                names.join(" -> ")
            ),
        })
    }

    /// Carries out one node; returns the relative change of the value it
    /// read or set (infinite the first time).
    fn node(&mut self, c: &mut Coupling, node: Node) -> Result<f64, RunError> {
        let t = self.start;
        match node {
            Node::Output(v) if v.kind == VariableType::String => {
                let unit = &mut c.units[v.component];
                let value = (unit.inst.get_string(&[v.vr]))
                    .map_err(|e| RunError::call(&unit.name, t, e))?
                    .pop()
                    .unwrap_or_default();
                let slot = unit.slot(v);
                let change = if unit.texts[slot] == value { 0.0 } else { f64::INFINITY };
                unit.texts[slot] = value;
                Ok(change)
            }
            Node::Output(v) => {
                let unit = &mut c.units[v.component];
                let value =
                    get_one(&mut unit.inst, v).map_err(|e| RunError::call(&unit.name, t, e))?;
                let slot = unit.slot(v);
                let change = (value - unit.values[slot]).abs() / (1.0 + value.abs());
                unit.values[slot] = value;
                Ok(change)
            }
            Node::Input(link) if self.text_link[link] => {
                let (u, position) = self.link_targets[link];
                c.gather(u);
                let value = c.text_inputs[u][position].clone();
                let unit = &mut c.units[u];
                let vr = unit.set.string[position];
                unit.inst
                    .set_string(&[vr], &[value.as_str()])
                    .map_err(|e| RunError::call(&unit.name, t, e))?;
                let last = self.link_texts[link].replace(value.clone());
                Ok(if last.as_ref() == Some(&value) { 0.0 } else { f64::INFINITY })
            }
            Node::Input(link) => {
                let (u, position) = self.link_targets[link];
                c.gather(u);
                let value = c.inputs[u][position];
                let unit = &mut c.units[u];
                let (vr, kind) = unit.input(position);
                set_one(&mut unit.inst, VarRef { component: u, vr, kind }, value)
                    .map_err(|e| RunError::call(&unit.name, t, e))?;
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
}

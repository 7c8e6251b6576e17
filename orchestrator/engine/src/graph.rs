//! The dependency graphs of a system, and what the masters need from them:
//! the order in which Gauss-Seidel steps the components, and the order in
//! which initialization propagates values through direct feedthrough,
//! with its algebraic loops found.
//!
//! Strongly connected components come from petgraph's Tarjan algorithm,
//! which lists them in reverse topological order.
use crate::plan::{Plan, VarRef};
use fmi2::schema::{Causality, ModelDescription};
use petgraph::algo::tarjan_scc;
use petgraph::graph::DiGraph;

/// Gauss-Seidel order: components sorted so that, where connections allow,
/// a component steps after those that drive it; the components of a
/// feedback loop keep the order they were described in.
pub fn stepping_order(plan: &Plan) -> Vec<usize> {
    let mut g = DiGraph::<usize, ()>::new();
    let nodes: Vec<_> = (0..plan.components.len()).map(|i| g.add_node(i)).collect();
    for l in &plan.links {
        if l.from.component != l.to.component {
            g.update_edge(nodes[l.from.component], nodes[l.to.component], ());
        }
    }
    let mut order = Vec::new();
    let mut sccs = tarjan_scc(&g);
    sccs.reverse();
    for scc in sccs {
        let mut members: Vec<usize> = scc.iter().map(|n| g[*n]).collect();
        members.sort_unstable();
        order.extend(members);
    }
    order
}

/// One node of the initialization graph.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Node {
    /// Read this output.
    Output(VarRef),
    /// Set the input that link `i` drives.
    Input(usize),
}

/// A step of initialization: one node, or an algebraic loop to iterate to
/// a fixed point.
#[derive(Debug, Clone, PartialEq)]
pub enum InitStep {
    Once(Node),
    Loop(Vec<Node>),
}

/// The inputs of component `c` that output `vr` depends on directly, from
/// `ModelStructure/Outputs`; an output listed without dependencies, or not
/// listed, depends on every input.
pub fn feedthrough(md: &ModelDescription, vr: u32) -> Vec<u32> {
    let vars = &md.model_variables.variables;
    let inputs = || {
        vars.iter().filter(|v| v.causality == Causality::Input).map(|v| v.value_reference).collect()
    };
    let Some(index) =
        vars.iter().position(|v| v.value_reference == vr && v.causality == Causality::Output)
    else {
        return Vec::new();
    };
    let listed = md
        .model_structure
        .outputs
        .iter()
        .flat_map(|o| &o.unknowns)
        .find(|u| u.index as usize == index + 1);
    match listed.and_then(|u| u.dependencies.as_ref()) {
        Some(deps) => deps
            .iter()
            .filter_map(|d| vars.get((*d as usize).checked_sub(1)?))
            .filter(|v| v.causality == Causality::Input)
            .map(|v| v.value_reference)
            .collect(),
        None => inputs(),
    }
}

/// Initialization order: every connected output is read after the inputs it
/// depends on are set, and every input is set after the output driving it
/// is read; cycles of that relation are algebraic loops.
pub fn initialization_order(plan: &Plan) -> Vec<InitStep> {
    let mut g = DiGraph::<Node, ()>::new();
    let mut outputs: Vec<(VarRef, petgraph::graph::NodeIndex)> = Vec::new();
    let mut output_node = |g: &mut DiGraph<Node, ()>, v: VarRef| {
        if let Some((_, n)) = outputs.iter().find(|(w, _)| *w == v) {
            return *n;
        }
        let n = g.add_node(Node::Output(v));
        outputs.push((v, n));
        n
    };
    let mut inputs = Vec::new();
    for (i, l) in plan.links.iter().enumerate() {
        let out = output_node(&mut g, l.from);
        let input = g.add_node(Node::Input(i));
        g.add_edge(out, input, ());
        inputs.push((l.to, input));
    }
    // Feedthrough: an input feeds the outputs of its component that depend on it.
    let read: Vec<(VarRef, petgraph::graph::NodeIndex)> = outputs.clone();
    for (v, out) in read {
        let deps = feedthrough(plan.description(v.component), v.vr);
        for (to, input) in &inputs {
            if to.component == v.component && deps.contains(&to.vr) {
                g.add_edge(*input, out, ());
            }
        }
    }
    let mut sccs = tarjan_scc(&g);
    sccs.reverse();
    sccs.into_iter()
        .map(|scc| {
            let self_loop = scc.len() == 1 && g.contains_edge(scc[0], scc[0]);
            let mut nodes: Vec<Node> = scc.iter().map(|n| g[*n]).collect();
            if nodes.len() == 1 && !self_loop {
                InitStep::Once(nodes[0])
            } else {
                // Outputs first, then the inputs they drive, each in a fixed order.
                nodes.sort_by_key(|n| match n {
                    Node::Output(v) => (0, v.component, v.vr as usize),
                    Node::Input(i) => (1, *i, 0),
                });
                InitStep::Loop(nodes)
            }
        })
        .collect()
}

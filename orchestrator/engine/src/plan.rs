//! A [`Plan`]: a system checked against its FMUs, with every name resolved
//! to a value reference. [`crate::validate::plan`] makes one; the
//! execution runs it.
use crate::system::{Experiment, Value};
use fmi2::import::FmuArchive;
use fmi2::schema::{ModelDescription, VariableType};

/// A variable of a component, resolved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct VarRef {
    /// Index of the component in [`Plan::components`].
    pub component: usize,
    pub vr: u32,
    pub kind: VariableType,
}

/// A component with its FMU's description read (the execution unpacks and
/// opens it) and its start values resolved.
pub struct PlannedComponent {
    pub name: String,
    pub fmu: FmuArchive,
    pub every: u64,
    pub settings: Vec<(VarRef, Value)>,
    /// The variables among `settings` whose value is the shared parameter
    /// set's (no setting of the component replaced it).
    pub shared: Vec<VarRef>,
}

/// A connection between resolved variables: `to = factor * from + offset`.
#[derive(Debug, Clone, PartialEq)]
pub struct Link {
    pub from: VarRef,
    pub to: VarRef,
    pub factor: f64,
    pub offset: f64,
}

/// A system ready to run.
pub struct Plan {
    pub components: Vec<PlannedComponent>,
    pub links: Vec<Link>,
    pub experiment: Experiment,
    /// Number of macro steps from start to stop…
    pub steps: u64,
    /// …the last one this long when the step does not divide the span
    /// (every unit can then take steps of other sizes).
    pub last_step: Option<f64>,
    /// The recorded variables and their column names (`component.variable`).
    pub recorded: Vec<(VarRef, String)>,
    pub record_every: u64,
    /// Inputs no connection drives: they keep their start value.
    pub unconnected_inputs: Vec<String>,
    /// Names of the shared parameter set that no component has.
    pub unused_shared: Vec<String>,
    /// What is valid but likely not what was meant (a start value that a
    /// connection replaces), each naming where it was written.
    pub warnings: Vec<String>,
    /// For naming variables in messages: per component, each variable's
    /// reference, type and name.
    pub(crate) names: Vec<Vec<(u32, VariableType, String)>>,
}

impl Plan {
    /// `component.variable` of `v`.
    pub fn name_of(&self, v: VarRef) -> String {
        let component = &self.components[v.component].name;
        let variable = self.names[v.component]
            .iter()
            .find(|(vr, kind, _)| *vr == v.vr && *kind == v.kind)
            .map_or("?", |(_, _, n)| n.as_str());
        format!("{component}.{variable}")
    }

    /// The model description of component `i`.
    pub fn description(&self, i: usize) -> &ModelDescription {
        self.components[i].fmu.model_description()
    }

    /// The column names of the recorded variables, in recording order.
    pub fn column_names(&self) -> Vec<String> {
        self.recorded.iter().map(|(_, n)| n.clone()).collect()
    }
}

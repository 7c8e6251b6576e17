//! What a unit implements to become an FMU: the [`CoSimModel`] trait and its
//! variable table.
//!
//! The table is the one source of truth about a unit's interface: the glue
//! ([`crate::instance`]) dispatches `fmi2Get*`/`fmi2Set*` through its
//! accessors, and [`model_description`] writes `modelDescription.xml` from
//! it. A value reference is a variable's position in the table, and a start
//! value is what the accessor reads from `M::default()`, so neither can
//! drift from the code.
//!
//! A table is declared row by row with the [`Variable`] constructors
//! (`V::input`, `V::output(..).depends_on(..)`, `V::parameter(..).min(..)`);
//! a row bound to a field of the model is one [`field!`](crate::field) line, and what the
//! model derives from its parameters is rebuilt once, in
//! [`CoSimModel::on_parameter_change`], never in a setter.
use crate::schema::{
    self, Causality, CoSimulation, DefaultExperiment, EnumerationItem, EnumerationType, Initial,
    IntegerAttributes, LogCategories, LogCategory, ModelDescription, ModelStructure,
    ModelVariables, RealAttributes, ScalarVariable, SimpleType, TypeDefinitions, Unknown, Unknowns,
    Variability,
};
use serde::{de::DeserializeOwned, Serialize};

/// A co-simulation model: plain Rust state with explicit inputs, outputs
/// and parameters (in its variable table) and one step function.
///
/// `Clone` is the FMU state snapshot (`fmi2GetFMUstate`), serde its
/// serialized form (`fmi2SerializeFMUstate`), `Default` the state after
/// `fmi2Instantiate` and `fmi2Reset`.
pub trait CoSimModel: Clone + Default + Serialize + DeserializeOwned + 'static {
    /// Identity and documentation of the unit.
    const INFO: ModelInfo;

    /// The variable table; a value reference is the position in it.
    fn variables() -> &'static [Variable<Self>];

    /// Called by `fmi2SetupExperiment` with the start time \[s\], for models
    /// whose outputs are functions of time.
    fn set_start_time(&mut self, _start: f64) {}

    /// Called after every `fmi2Set*` call that changed a parameter (and by
    /// [`set_real`]/[`set_boolean`] on a parameter): the place to rebuild
    /// what the model derives from its parameters, so that no setter in the
    /// table has to.
    fn on_parameter_change(&mut self) {}

    /// Called by `fmi2ExitInitializationMode`: check the parameters as a
    /// whole (each value was already checked against its min/max) and set
    /// up what depends on them. The error names the offending parameter.
    fn initialize(&mut self) -> Result<(), String> {
        Ok(())
    }

    /// Advances the model from `t` to `t + h` with its inputs held. Warnings
    /// pushed to `warnings` are logged and make `fmi2DoStep` return
    /// `fmi2Warning`; an error stops the instance (`fmi2Error`).
    fn do_step(&mut self, t: f64, h: f64, warnings: &mut Vec<String>) -> Result<(), String>;
}

/// A Real parameter or input row bound to a field of the model, so that a
/// table declares what the row is, not how it is read and written:
///
/// ```
/// # #[derive(Default)] struct Test { v_max: f64 }
/// # #[derive(Default)] struct Unit { test: Test }
/// type V = fmi2::Variable<Unit>;
/// let row = fmi2::field!(V::parameter, "v_max", "m/s", "cruise speed", test.v_max).min(0.0);
///
/// let mut unit = Unit::default();
/// assert!(row.write_real(&mut unit, 0.8));
/// assert_eq!((unit.test.v_max, row.read_real(&unit)), (0.8, Some(0.8)));
/// ```
///
/// `row` is `V::parameter("v_max", "m/s", "cruise speed", |m| m.test.v_max,
/// |m, v| m.test.v_max = v)`. The constructor is any of [`Variable`]'s that
/// take a getter and a setter after name, unit and description.
#[macro_export]
macro_rules! field {
    ($constructor:path, $name:expr, $unit:expr, $description:expr, $($field:ident).+) => {
        $constructor($name, $unit, $description, |m| m.$($field).+, |m, v| m.$($field).+ = v)
    };
}

/// Identity and documentation of a unit.
#[derive(Debug, Clone, Copy)]
pub struct ModelInfo {
    /// `modelIdentifier`: the file name of the FMU and of its library.
    pub model_identifier: &'static str,
    pub description: &'static str,
    /// `DefaultExperiment`: start, stop and communication step \[s\].
    pub default_experiment: (f64, f64, f64),
    /// The equations the unit implements, for `documentation/index.html`:
    /// one per line, thesis equation numbers included.
    pub equations: &'static str,
}

/// One row of the variable table.
pub struct Variable<M> {
    pub name: &'static str,
    pub description: &'static str,
    /// `Parameter`, `Input` or `Output`.
    pub causality: Causality,
    /// `Fixed` or `Tunable` for a parameter; `Continuous` (Real) or
    /// `Discrete` for inputs and outputs.
    pub variability: Variability,
    /// Unit name from [`crate::units::SI_UNITS`]; empty for none.
    pub unit: &'static str,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For an output: the inputs it depends on directly (feedthrough), which
    /// the orchestrator needs to order components and find algebraic loops.
    pub depends_on: &'static [&'static str],
    pub access: Access<M>,
}

/// How the glue reads and writes a variable. Parameters and inputs have a
/// setter, outputs do not.
pub enum Access<M> {
    Real(fn(&M) -> f64, Option<fn(&mut M, f64)>),
    /// Entry `index` of a table of Reals that the model holds and several
    /// units share (a parameter set such as a robot description): one
    /// accessor pair serves the whole table, so the table's rows become
    /// variables without a closure per row.
    RealAt(usize, fn(&M, usize) -> f64, Option<fn(&mut M, usize, f64)>),
    Boolean(fn(&M) -> bool, Option<fn(&mut M, bool)>),
    /// Entry `index` of a shared table of Booleans (see [`Access::RealAt`]).
    BooleanAt(usize, fn(&M, usize) -> bool, Option<fn(&mut M, usize, bool)>),
    /// An item of the enumeration type, by its value, through
    /// `fmi2GetInteger`/`fmi2SetInteger` (FMI 2.0 ch. 2.2.7).
    Enumeration(&'static Enumeration, fn(&M) -> i32, Option<fn(&mut M, i32)>),
}

/// An enumeration type (a `SimpleType` with `Enumeration` items, FMI 2.0
/// ch. 2.2.3). Its items are numbered from 1 in the order given.
pub struct Enumeration {
    /// The type's name, which its variables give as `declaredType`.
    pub name: &'static str,
    pub description: &'static str,
    /// Name and description of each item; item `i` has the value `i + 1`.
    pub items: &'static [(&'static str, &'static str)],
}

impl Enumeration {
    /// The item with value `value`, if there is one.
    pub fn item(&self, value: i32) -> Option<&'static str> {
        let index = usize::try_from(value).ok()?.checked_sub(1)?;
        self.items.get(index).map(|(name, _)| *name)
    }

    /// `1 = first, 2 = second, …`, for messages and documentation.
    pub fn legend(&self) -> String {
        let items =
            self.items.iter().enumerate().map(|(i, (name, _))| format!("{} = {name}", i + 1));
        items.collect::<Vec<_>>().join(", ")
    }
}

impl<M> Variable<M> {
    /// A fixed Real parameter.
    pub const fn parameter(
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        get: fn(&M) -> f64,
        set: fn(&mut M, f64),
    ) -> Self {
        Self::real(
            name,
            unit,
            description,
            Causality::Parameter,
            Variability::Fixed,
            get,
            Some(set),
        )
    }

    /// A fixed Real parameter that is entry `index` of a shared table (see
    /// [`Access::RealAt`]).
    pub const fn parameter_at(
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        index: usize,
        get: fn(&M, usize) -> f64,
        set: fn(&mut M, usize, f64),
    ) -> Self {
        Self::fixed_parameter(name, unit, description, Access::RealAt(index, get, Some(set)))
    }

    /// A fixed Boolean parameter that is entry `index` of a shared table
    /// (see [`Access::BooleanAt`]).
    pub const fn boolean_parameter_at(
        name: &'static str,
        description: &'static str,
        index: usize,
        get: fn(&M, usize) -> bool,
        set: fn(&mut M, usize, bool),
    ) -> Self {
        Self::fixed_parameter(name, "", description, Access::BooleanAt(index, get, Some(set)))
    }

    /// A continuous Real input.
    pub const fn input(
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        get: fn(&M) -> f64,
        set: fn(&mut M, f64),
    ) -> Self {
        Self::real(
            name,
            unit,
            description,
            Causality::Input,
            Variability::Continuous,
            get,
            Some(set),
        )
    }

    /// A continuous Real output.
    pub const fn output(
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        get: fn(&M) -> f64,
    ) -> Self {
        Self::real(name, unit, description, Causality::Output, Variability::Continuous, get, None)
    }

    /// A fixed parameter whose values are the items of `enumeration`.
    pub const fn enumeration_parameter(
        name: &'static str,
        description: &'static str,
        enumeration: &'static Enumeration,
        get: fn(&M) -> i32,
        set: fn(&mut M, i32),
    ) -> Self {
        Self::fixed_parameter(
            name,
            "",
            description,
            Access::Enumeration(enumeration, get, Some(set)),
        )
    }

    /// A fixed parameter of any access, without range or dependencies.
    const fn fixed_parameter(
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        access: Access<M>,
    ) -> Self {
        Self {
            name,
            description,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            unit,
            min: None,
            max: None,
            depends_on: &[],
            access,
        }
    }

    /// A fixed Boolean parameter (a switch).
    pub const fn boolean_parameter(
        name: &'static str,
        description: &'static str,
        get: fn(&M) -> bool,
        set: fn(&mut M, bool),
    ) -> Self {
        Self::boolean(name, description, Causality::Parameter, Variability::Fixed, get, Some(set))
    }

    /// A discrete Boolean input.
    pub const fn boolean_input(
        name: &'static str,
        description: &'static str,
        get: fn(&M) -> bool,
        set: fn(&mut M, bool),
    ) -> Self {
        Self::boolean(name, description, Causality::Input, Variability::Discrete, get, Some(set))
    }

    /// A discrete Boolean output.
    pub const fn boolean_output(
        name: &'static str,
        description: &'static str,
        get: fn(&M) -> bool,
    ) -> Self {
        Self::boolean(name, description, Causality::Output, Variability::Discrete, get, None)
    }

    const fn boolean(
        name: &'static str,
        description: &'static str,
        causality: Causality,
        variability: Variability,
        get: fn(&M) -> bool,
        set: Option<fn(&mut M, bool)>,
    ) -> Self {
        Self {
            name,
            description,
            causality,
            variability,
            unit: "",
            min: None,
            max: None,
            depends_on: &[],
            access: Access::Boolean(get, set),
        }
    }

    const fn real(
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        causality: Causality,
        variability: Variability,
        get: fn(&M) -> f64,
        set: Option<fn(&mut M, f64)>,
    ) -> Self {
        Self {
            name,
            description,
            causality,
            variability,
            unit,
            min: None,
            max: None,
            depends_on: &[],
            access: Access::Real(get, set),
        }
    }

    /// Smallest value a set may give.
    pub const fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }

    /// Largest value a set may give.
    pub const fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }

    /// The inputs this output depends on directly.
    pub const fn depends_on(mut self, inputs: &'static [&'static str]) -> Self {
        self.depends_on = inputs;
        self
    }

    /// The FMI name of the variable's type, for messages.
    pub fn type_name(&self) -> &'static str {
        match self.access {
            Access::Real(..) | Access::RealAt(..) => "Real",
            Access::Boolean(..) | Access::BooleanAt(..) => "Boolean",
            Access::Enumeration(..) => "Enumeration",
        }
    }

    /// Whether the variable is a Real (of either access).
    pub fn is_real(&self) -> bool {
        matches!(self.access, Access::Real(..) | Access::RealAt(..))
    }

    /// The value of a Real variable in `m`; `None` for another type.
    #[inline]
    pub fn read_real(&self, m: &M) -> Option<f64> {
        match self.access {
            Access::Real(get, _) => Some(get(m)),
            Access::RealAt(index, get, _) => Some(get(m, index)),
            _ => None,
        }
    }

    /// Sets a Real variable in `m`; `false` (and nothing set) when it is not
    /// a settable Real.
    #[inline]
    pub fn write_real(&self, m: &mut M, value: f64) -> bool {
        match self.access {
            Access::Real(_, Some(set)) => set(m, value),
            Access::RealAt(index, _, Some(set)) => set(m, index, value),
            _ => return false,
        }
        true
    }

    /// The value of a Boolean variable in `m`; `None` for another type.
    #[inline]
    pub fn read_boolean(&self, m: &M) -> Option<bool> {
        match self.access {
            Access::Boolean(get, _) => Some(get(m)),
            Access::BooleanAt(index, get, _) => Some(get(m, index)),
            _ => None,
        }
    }

    /// Sets a Boolean variable in `m`; `false` (and nothing set) when it is
    /// not a settable Boolean.
    #[inline]
    pub fn write_boolean(&self, m: &mut M, value: bool) -> bool {
        match self.access {
            Access::Boolean(_, Some(set)) => set(m, value),
            Access::BooleanAt(index, _, Some(set)) => set(m, index, value),
            _ => return false,
        }
        true
    }

    /// Whether a set of this variable changes a parameter (and so calls
    /// [`CoSimModel::on_parameter_change`]).
    pub fn is_parameter(&self) -> bool {
        self.causality == Causality::Parameter
    }
}

/// The variable named `name` in `M`'s table.
pub fn variable<M: CoSimModel>(name: &str) -> Result<&'static Variable<M>, String> {
    M::variables()
        .iter()
        .find(|v| v.name == name)
        .ok_or_else(|| format!("{} has no variable '{name}'", M::INFO.model_identifier))
}

/// Reads the Real variable `name` of a model held directly (a unit's own
/// tests, a tool that embeds the model), through the same accessors as
/// `fmi2GetReal`.
pub fn get_real<M: CoSimModel>(m: &M, name: &str) -> Result<f64, String> {
    let v = variable::<M>(name)?;
    v.read_real(m).ok_or_else(|| format!("'{name}' is a {}", v.type_name()))
}

/// Reads the Boolean variable `name` (see [`get_real`]).
pub fn get_boolean<M: CoSimModel>(m: &M, name: &str) -> Result<bool, String> {
    let v = variable::<M>(name)?;
    v.read_boolean(m).ok_or_else(|| format!("'{name}' is a {}", v.type_name()))
}

/// Sets the Real parameter or input `name` (see [`get_real`]) and, for a
/// parameter, calls [`CoSimModel::on_parameter_change`] as the glue does;
/// no range check, that is the glue's.
pub fn set_real<M: CoSimModel>(m: &mut M, name: &str, value: f64) -> Result<(), String> {
    let v = variable::<M>(name)?;
    if !v.write_real(m, value) {
        return Err(format!("'{name}' is not a settable Real"));
    }
    if v.is_parameter() {
        m.on_parameter_change();
    }
    Ok(())
}

/// Sets the Boolean parameter or input `name` (see [`set_real`]).
pub fn set_boolean<M: CoSimModel>(m: &mut M, name: &str, value: bool) -> Result<(), String> {
    let v = variable::<M>(name)?;
    if !v.write_boolean(m, value) {
        return Err(format!("'{name}' is not a settable Boolean"));
    }
    if v.is_parameter() {
        m.on_parameter_change();
    }
    Ok(())
}

/// The GUID of a model: a name-based UUID (v5) of its identifier and its
/// interface, so that it changes whenever the variable table does and an
/// FMU is never instantiated with a description of another build.
pub fn guid<M: CoSimModel>() -> String {
    let mut signature = format!("{}\n", M::INFO.model_identifier);
    for v in M::variables() {
        signature.push_str(&format!(
            "{} {:?} {:?} {} {}\n",
            v.name,
            v.causality,
            v.variability,
            v.type_name(),
            v.unit
        ));
    }
    let id = uuid::Uuid::new_v5(&uuid::Uuid::NAMESPACE_URL, signature.as_bytes());
    format!("{{{id}}}")
}

/// Log categories the glue uses (FMI 2.0 ch. 2.1.5 recommends these names).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", "Warnings: the step went on, but check the result"),
    ("logStatusError", "Errors: a call was refused or the model failed"),
    ("logCalls", "Every fmi2 call with its arguments (debug logging)"),
];

/// Checks a variable table: unique names, known units, outputs without and
/// inputs and parameters with a setter, dependencies on existing inputs,
/// enumerations with items and a start value that is one of them.
pub fn check_table<M: CoSimModel>() -> Result<(), String> {
    let vars = M::variables();
    let default = M::default();
    let id = M::INFO.model_identifier;
    for (i, v) in vars.iter().enumerate() {
        let at = format!("{id}: variable '{}'", v.name);
        if vars[..i].iter().any(|w| w.name == v.name) {
            return Err(format!("{at} is declared twice"));
        }
        if !v.unit.is_empty() && crate::units::definition(v.unit).is_none() {
            return Err(format!(
                "{at} has unit '{}', which units::SI_UNITS does not define",
                v.unit
            ));
        }
        let settable = match v.access {
            Access::Real(_, s) => s.is_some(),
            Access::RealAt(_, _, s) => s.is_some(),
            Access::Boolean(_, s) => s.is_some(),
            Access::BooleanAt(_, _, s) => s.is_some(),
            Access::Enumeration(e, get, s) => {
                if e.item(get(&default)).is_none() {
                    return Err(format!(
                        "{at} starts at {}, which is not an item of {} ({})",
                        get(&default),
                        e.name,
                        e.legend()
                    ));
                }
                s.is_some()
            }
        };
        match v.causality {
            Causality::Parameter | Causality::Input if !settable => {
                return Err(format!("{at} is a {:?} without a setter", v.causality))
            }
            Causality::Output if settable => {
                return Err(format!("{at} is an output with a setter"))
            }
            Causality::Parameter | Causality::Input | Causality::Output => {}
            other => {
                return Err(format!("{at} has causality {other:?}; use parameter, input or output"))
            }
        }
        for dep in v.depends_on {
            if !vars.iter().any(|w| w.name == *dep && w.causality == Causality::Input) {
                return Err(format!("{at} depends on '{dep}', which is not an input"));
            }
        }
    }
    Ok(())
}

/// The `modelDescription.xml` of a model, generated from its table.
pub fn model_description<M: CoSimModel>() -> Result<ModelDescription, String> {
    check_table::<M>()?;
    let vars = M::variables();
    let default = M::default();
    let mut units: Vec<&str> = vars.iter().map(|v| v.unit).filter(|u| !u.is_empty()).collect();
    units.sort_unstable();
    units.dedup();

    let model_variables =
        vars.iter().enumerate().map(|(vr, v)| scalar_variable(vr as u32, v, &default)).collect();

    // 1-based indices, as ModelStructure counts.
    let index_of = |name: &str| vars.iter().position(|w| w.name == name).unwrap() as u32 + 1;
    let outputs: Vec<Unknown> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| Unknown {
            index: i as u32 + 1,
            dependencies: Some(v.depends_on.iter().map(|d| index_of(d)).collect()),
            dependencies_kind: None,
        })
        .collect();
    // Outputs are `initial="calculated"`, so each is an initial unknown; it
    // may depend on parameters too, so no dependency list is claimed.
    let initial_unknowns: Vec<Unknown> = outputs
        .iter()
        .map(|o| Unknown { index: o.index, dependencies: None, dependencies_kind: None })
        .collect();
    let non_empty = |u: Vec<Unknown>| (!u.is_empty()).then_some(Unknowns { unknowns: u });

    let (start, stop, step) = M::INFO.default_experiment;
    let mut enumerations: Vec<&Enumeration> = Vec::new();
    for v in vars {
        if let Access::Enumeration(e, ..) = v.access {
            if !enumerations.iter().any(|known| known.name == e.name) {
                enumerations.push(e);
            }
        }
    }
    Ok(ModelDescription {
        fmi_version: "2.0".into(),
        model_name: M::INFO.model_identifier.into(),
        guid: guid::<M>(),
        description: Some(M::INFO.description.into()),
        author: None,
        version: Some(env!("CARGO_PKG_VERSION").into()),
        copyright: None,
        license: None,
        generation_tool: Some(concat!("agvsim fmi2 ", env!("CARGO_PKG_VERSION")).into()),
        generation_date_and_time: None,
        variable_naming_convention: Some("structured".into()),
        number_of_event_indicators: Some(0),
        model_exchange: None,
        co_simulation: Some(CoSimulation {
            model_identifier: M::INFO.model_identifier.into(),
            can_handle_variable_communication_step_size: true,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            ..CoSimulation::default()
        }),
        unit_definitions: (!units.is_empty()).then(|| schema::UnitDefinitions {
            units: units.iter().filter_map(|u| crate::units::definition(u)).collect(),
        }),
        type_definitions: (!enumerations.is_empty()).then(|| TypeDefinitions {
            simple_types: enumerations.iter().map(|e| simple_type(e)).collect(),
        }),
        log_categories: Some(LogCategories {
            categories: LOG_CATEGORIES
                .iter()
                .map(|(name, description)| LogCategory {
                    name: (*name).into(),
                    description: Some((*description).into()),
                })
                .collect(),
        }),
        default_experiment: Some(DefaultExperiment {
            start_time: Some(start),
            stop_time: Some(stop),
            tolerance: None,
            step_size: Some(step),
        }),
        model_variables: ModelVariables { variables: model_variables },
        model_structure: ModelStructure {
            outputs: non_empty(outputs),
            derivatives: None,
            initial_unknowns: non_empty(initial_unknowns),
        },
    })
}

/// One `ScalarVariable`. Parameters are `initial="exact"` and inputs carry
/// a start value (both read from `M::default()`); outputs are
/// `initial="calculated"` and so carry none.
fn scalar_variable<M>(vr: u32, v: &Variable<M>, default: &M) -> ScalarVariable {
    let has_start = v.causality != Causality::Output;
    let mut sv = ScalarVariable {
        name: v.name.into(),
        value_reference: vr,
        description: (!v.description.is_empty()).then(|| v.description.into()),
        causality: v.causality,
        variability: v.variability,
        initial: match v.causality {
            Causality::Parameter => Some(Initial::Exact),
            Causality::Output => Some(Initial::Calculated),
            _ => None,
        },
        can_handle_multiple_set_per_time_instant: None,
        real: None,
        integer: None,
        boolean: None,
        string: None,
        enumeration: None,
    };
    match v.access {
        Access::Real(..) | Access::RealAt(..) => {
            sv.real = Some(RealAttributes {
                unit: (!v.unit.is_empty()).then(|| v.unit.into()),
                min: v.min,
                max: v.max,
                start: has_start.then(|| v.read_real(default)).flatten(),
                ..RealAttributes::default()
            })
        }
        Access::Boolean(..) | Access::BooleanAt(..) => {
            sv.boolean = Some(schema::BooleanVariable {
                declared_type: None,
                start: has_start.then(|| v.read_boolean(default)).flatten(),
            })
        }
        Access::Enumeration(e, get, _) => {
            sv.enumeration = Some(IntegerAttributes {
                declared_type: Some(e.name.into()),
                start: has_start.then(|| get(default)),
                ..IntegerAttributes::default()
            })
        }
    }
    sv
}

/// The `SimpleType` of an enumeration, its items valued from 1.
fn simple_type(e: &Enumeration) -> SimpleType {
    let items = e.items.iter().zip(1..);
    SimpleType {
        name: e.name.into(),
        description: (!e.description.is_empty()).then(|| e.description.into()),
        real: None,
        integer: None,
        boolean: None,
        string: None,
        enumeration: Some(EnumerationType {
            quantity: None,
            items: items
                .map(|((name, description), value)| EnumerationItem {
                    name: (*name).into(),
                    value,
                    description: (!description.is_empty()).then(|| (*description).into()),
                })
                .collect(),
        }),
    }
}

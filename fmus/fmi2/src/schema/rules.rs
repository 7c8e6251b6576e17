//! The rules of FMI 2.0 a model description must keep to be loaded, checked
//! once when it is read so that a broken one is refused with the rule it
//! breaks and the variables concerned, rather than failing confusingly
//! later (a library path built from a bad identifier, a value that two
//! variables silently share).
//!
//! Checked, each with its place in the standard:
//! - `modelIdentifier` is a C identifier (ch. 2.2.1: it prefixes the C
//!   function names and names the binary). Anything else (`../../evil/Gain`,
//!   an absolute path) would make the importer open a library outside the
//!   FMU, so it is refused before any library is opened.
//! - variable names are unique (ch. 2.2.7, `name`);
//! - a `ScalarVariable` has exactly one type element (the XSD's choice of
//!   Real, Integer, Boolean, String, Enumeration);
//! - an input has a start (ch. 2.2.7, `start`);
//! - a parameter or calculated parameter is `fixed` or `tunable` (ch. 2.2.7,
//!   the table of causality and variability);
//! - variables of one base type (Integer and Enumeration being one) that
//!   share a value reference are aliases, which is legal, but (ch. 2.2.7,
//!   `start`) at most one non-constant variable of an alias set has a start,
//!   and a constant is aliased only with constants of the same start. As
//!   every settable variable (input, parameter, `initial` exact or approx)
//!   must have a start, this also keeps two settable variables out of one
//!   set; aliases that differ in unit, description or causality otherwise
//!   (Dymola writes many) are accepted.
use super::{ModelDescription, ScalarVariable, SchemaError, Variability, VariableType};
use crate::schema::Causality;
use std::collections::{BTreeMap, HashMap};

/// Every rule above that `md` breaks, or `Ok`.
pub(super) fn check(md: &ModelDescription) -> Result<(), SchemaError> {
    let mut problems = identifier_problems(md);
    let variables = &md.model_variables.variables;
    problems.extend(duplicate_names(variables));
    problems.extend(variables.iter().filter_map(variable_problem));
    problems.extend(alias_problems(variables));
    if problems.is_empty() {
        Ok(())
    } else {
        Err(SchemaError(problems.join("; ")))
    }
}

/// `[A-Za-z_][A-Za-z0-9_]*`.
fn is_c_identifier(text: &str) -> bool {
    let mut chars = text.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn identifier_problems(md: &ModelDescription) -> Vec<String> {
    let ids = [
        ("CoSimulation", md.co_simulation.as_ref().map(|c| &c.model_identifier)),
        ("ModelExchange", md.model_exchange.as_ref().map(|m| &m.model_identifier)),
    ];
    ids.into_iter()
        .filter_map(|(element, id)| Some((element, id?)))
        .filter(|(_, id)| !is_c_identifier(id))
        .map(|(element, id)| {
            format!(
                "the modelIdentifier {id:?} of <{element}> is not a C identifier \
                 ([A-Za-z_][A-Za-z0-9_]*, FMI 2.0 ch. 2.2.1); refused before opening any library"
            )
        })
        .collect()
}

fn duplicate_names(variables: &[ScalarVariable]) -> Vec<String> {
    let mut indices: BTreeMap<&str, Vec<usize>> = BTreeMap::new();
    for (i, v) in variables.iter().enumerate() {
        indices.entry(&v.name).or_default().push(i + 1);
    }
    indices
        .into_iter()
        .filter(|(_, at)| at.len() > 1)
        .map(|(name, at)| {
            format!(
                "the variable name {name:?} is used by variables {} (names are unique, FMI 2.0 ch. 2.2.7)",
                list(&at)
            )
        })
        .collect()
}

fn variable_problem(v: &ScalarVariable) -> Option<String> {
    let types = type_elements(v);
    let name = &v.name;
    if types.len() != 1 {
        return Some(format!(
            "variable {name:?} has {} type elements ({}); a ScalarVariable has exactly one \
             of Real, Integer, Boolean, String, Enumeration",
            types.len(),
            types.join(", ")
        ));
    }
    if v.causality == Causality::Input && start(v).is_none() {
        return Some(format!(
            "the input {name:?} has no start (FMI 2.0 ch. 2.2.7: an input needs one)"
        ));
    }
    let parameter = matches!(v.causality, Causality::Parameter | Causality::CalculatedParameter);
    if parameter && !matches!(v.variability, Variability::Fixed | Variability::Tunable) {
        return Some(format!(
            "the parameter {name:?} has variability {} (FMI 2.0 ch. 2.2.7: a parameter is fixed or tunable)",
            format!("{:?}", v.variability).to_lowercase()
        ));
    }
    None
}

fn type_elements(v: &ScalarVariable) -> Vec<&'static str> {
    [
        (v.real.is_some(), "Real"),
        (v.integer.is_some(), "Integer"),
        (v.boolean.is_some(), "Boolean"),
        (v.string.is_some(), "String"),
        (v.enumeration.is_some(), "Enumeration"),
    ]
    .into_iter()
    .filter_map(|(present, name)| present.then_some(name))
    .collect()
}

/// The start of `v` as text (for comparing the starts of constants).
fn start(v: &ScalarVariable) -> Option<String> {
    let real = v.real.as_ref().and_then(|r| r.start).map(|s| s.to_string());
    let integer = v.integer.as_ref().or(v.enumeration.as_ref()).and_then(|i| i.start);
    real.or(integer.map(|s| s.to_string()))
        .or(v.boolean.as_ref().and_then(|b| b.start).map(|s| s.to_string()))
        .or(v.string.as_ref().and_then(|s| s.start.clone()))
}

fn alias_problems(variables: &[ScalarVariable]) -> Vec<String> {
    let mut sets: HashMap<(&str, u32), Vec<usize>> = HashMap::new();
    for (i, v) in variables.iter().enumerate() {
        let base = match v.kind() {
            Some(VariableType::Real) => "Real",
            Some(VariableType::Integer | VariableType::Enumeration) => "Integer/Enumeration",
            Some(VariableType::Boolean) => "Boolean",
            Some(VariableType::String) => "String",
            None => continue, // refused by `variable_problem`
        };
        sets.entry((base, v.value_reference)).or_default().push(i);
    }
    let mut sets: Vec<_> = sets.into_iter().filter(|(_, set)| set.len() > 1).collect();
    sets.sort_by_key(|(_, set)| set[0]);
    let mut problems = Vec::new();
    for ((base, vr), set) in sets {
        let names = |members: &[usize]| {
            members
                .iter()
                .map(|&i| format!("{:?}", variables[i].name))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let constant = |&&i: &&usize| variables[i].variability == Variability::Constant;
        let (constants, others): (Vec<usize>, Vec<usize>) = set.iter().partition(constant);
        let started: Vec<usize> =
            others.iter().copied().filter(|&i| start(&variables[i]).is_some()).collect();
        if started.len() > 1 {
            problems.push(format!(
                "the {base} variables {} share value reference {vr} and each has a start \
                 (FMI 2.0 ch. 2.2.7: at most one non-constant variable of an alias set has a start)",
                names(&started)
            ));
        }
        if !constants.is_empty() && !others.is_empty() {
            problems.push(format!(
                "the {base} constant {} shares value reference {vr} with the non-constant {} \
                 (FMI 2.0 ch. 2.2.7: a constant is aliased only with constants)",
                names(&constants),
                names(&others)
            ));
        } else if constants.iter().any(|&i| start(&variables[i]) != start(&variables[constants[0]]))
        {
            problems.push(format!(
                "the {base} constants {} share value reference {vr} with different starts",
                names(&constants)
            ));
        }
    }
    problems
}

fn list(indices: &[usize]) -> String {
    indices.iter().map(usize::to_string).collect::<Vec<_>>().join(" and ")
}

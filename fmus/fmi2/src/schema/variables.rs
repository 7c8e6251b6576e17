//! `ModelVariables`: the `ScalarVariable`s and their attributes.
use super::types::{IntegerAttributes, RealAttributes};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

/// `ScalarVariable`. Exactly one of `real`, `integer`, `boolean`, `string`,
/// `enumeration` is present in a valid description; [`ScalarVariable::kind`]
/// tells which.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScalarVariable {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    #[serde(rename = "@causality", default)]
    pub causality: Causality,
    #[serde(rename = "@variability", default)]
    pub variability: Variability,
    #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
    pub initial: Option<Initial>,
    #[serde(
        rename = "@canHandleMultipleSetPerTimeInstant",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_handle_multiple_set_per_time_instant: Option<bool>,
    #[serde(rename = "Real", default, skip_serializing_if = "Option::is_none")]
    pub real: Option<RealAttributes>,
    #[serde(rename = "Integer", default, skip_serializing_if = "Option::is_none")]
    pub integer: Option<IntegerAttributes>,
    #[serde(rename = "Boolean", default, skip_serializing_if = "Option::is_none")]
    pub boolean: Option<BooleanVariable>,
    #[serde(rename = "String", default, skip_serializing_if = "Option::is_none")]
    pub string: Option<StringVariable>,
    #[serde(rename = "Enumeration", default, skip_serializing_if = "Option::is_none")]
    pub enumeration: Option<IntegerAttributes>,
}

/// The base type of a variable, which selects the `fmi2Get/Set*` family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VariableType {
    Real,
    Integer,
    Boolean,
    String,
    /// Read and written with `fmi2Get/SetInteger`.
    Enumeration,
}

impl ScalarVariable {
    /// The variable's type, or `None` if no type element is present.
    pub fn kind(&self) -> Option<VariableType> {
        if self.real.is_some() {
            Some(VariableType::Real)
        } else if self.integer.is_some() {
            Some(VariableType::Integer)
        } else if self.boolean.is_some() {
            Some(VariableType::Boolean)
        } else if self.string.is_some() {
            Some(VariableType::String)
        } else if self.enumeration.is_some() {
            Some(VariableType::Enumeration)
        } else {
            None
        }
    }

    /// The unit of a Real variable, if it declares one.
    pub fn unit(&self) -> Option<&str> {
        self.real.as_ref()?.unit.as_deref()
    }
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct BooleanVariable {
    #[serde(rename = "@declaredType", default, skip_serializing_if = "Option::is_none")]
    pub declared_type: Option<String>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<bool>,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct StringVariable {
    #[serde(rename = "@declaredType", default, skip_serializing_if = "Option::is_none")]
    pub declared_type: Option<String>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<String>,
}

/// `causality` (default `local`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    #[default]
    Local,
    Independent,
}

/// `variability` (default `continuous`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    #[default]
    Continuous,
}

/// `initial`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

//! `modelDescription.xml` of FMI 2.0 (standard ch. 2.2) as serde structs.
//!
//! One schema serves both directions: the packager writes what we export
//! from it, and the importer reads any FMI 2.0 model description into it.
//! Reading is tolerant: elements and attributes this schema does not name
//! (vendor annotations, tool-specific extensions, Model Exchange details)
//! are skipped, so an FMU from another tool loads as long as what the
//! orchestrator needs is there. Element order follows the XSD, because the
//! serializer writes fields in declaration order.
mod rules;
mod structure;
mod types;
mod units;
mod variables;

pub use structure::*;
pub use types::*;
pub use units::*;
pub use variables::*;

use serde::{Deserialize, Serialize};

/// The root element `fmiModelDescription`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    #[serde(rename = "@guid")]
    pub guid: String,
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    #[serde(rename = "@author", default, skip_serializing_if = "Option::is_none")]
    pub author: Option<String>,
    #[serde(rename = "@version", default, skip_serializing_if = "Option::is_none")]
    pub version: Option<String>,
    #[serde(rename = "@copyright", default, skip_serializing_if = "Option::is_none")]
    pub copyright: Option<String>,
    #[serde(rename = "@license", default, skip_serializing_if = "Option::is_none")]
    pub license: Option<String>,
    #[serde(rename = "@generationTool", default, skip_serializing_if = "Option::is_none")]
    pub generation_tool: Option<String>,
    #[serde(rename = "@generationDateAndTime", default, skip_serializing_if = "Option::is_none")]
    pub generation_date_and_time: Option<String>,
    #[serde(
        rename = "@variableNamingConvention",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub variable_naming_convention: Option<String>,
    #[serde(rename = "@numberOfEventIndicators", default, skip_serializing_if = "Option::is_none")]
    pub number_of_event_indicators: Option<u32>,

    #[serde(rename = "ModelExchange", default, skip_serializing_if = "Option::is_none")]
    pub model_exchange: Option<ModelExchange>,
    #[serde(rename = "CoSimulation", default, skip_serializing_if = "Option::is_none")]
    pub co_simulation: Option<CoSimulation>,
    #[serde(rename = "UnitDefinitions", default, skip_serializing_if = "Option::is_none")]
    pub unit_definitions: Option<UnitDefinitions>,
    #[serde(rename = "TypeDefinitions", default, skip_serializing_if = "Option::is_none")]
    pub type_definitions: Option<TypeDefinitions>,
    #[serde(rename = "LogCategories", default, skip_serializing_if = "Option::is_none")]
    pub log_categories: Option<LogCategories>,
    #[serde(rename = "DefaultExperiment", default, skip_serializing_if = "Option::is_none")]
    pub default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    pub model_structure: ModelStructure,
}

/// `ModelExchange`: only the identifier is kept; we import Co-Simulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelExchange {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
}

/// `CoSimulation` with its capability flags (all default to false).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@needsExecutionTool")]
    pub needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    pub can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canInterpolateInputs")]
    pub can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    pub max_output_derivative_order: u32,
    /// Spelled as the standard spells it.
    #[serde(rename = "@canRunAsynchronuously")]
    pub can_run_asynchronuously: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    pub can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    pub provides_directional_derivative: bool,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct LogCategories {
    #[serde(rename = "Category", default)]
    pub categories: Vec<LogCategory>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LogCategory {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct DefaultExperiment {
    #[serde(rename = "@startTime", skip_serializing_if = "Option::is_none")]
    pub start_time: Option<f64>,
    #[serde(rename = "@stopTime", skip_serializing_if = "Option::is_none")]
    pub stop_time: Option<f64>,
    #[serde(rename = "@tolerance", skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    #[serde(rename = "@stepSize", skip_serializing_if = "Option::is_none")]
    pub step_size: Option<f64>,
}

/// Why a model description could not be read.
#[derive(Debug)]
pub struct SchemaError(pub String);

impl std::fmt::Display for SchemaError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SchemaError {}

impl ModelDescription {
    /// Parses the text of a `modelDescription.xml`.
    pub fn from_xml(xml: &str) -> Result<Self, SchemaError> {
        let md: Self = quick_xml::de::from_str(xml).map_err(|e| SchemaError(e.to_string()))?;
        if !md.fmi_version.starts_with("2.") {
            return Err(SchemaError(format!(
                "fmiVersion is \"{}\"; only FMI 2.0 is supported",
                md.fmi_version
            )));
        }
        rules::check(&md)?;
        Ok(md)
    }

    /// Writes the description as a `modelDescription.xml` document.
    pub fn to_xml(&self) -> String {
        let mut body = String::new();
        let mut ser = quick_xml::se::Serializer::with_root(&mut body, Some("fmiModelDescription"))
            .expect("static root name is a valid XML name");
        ser.indent(' ', 2);
        self.serialize(ser).expect("a model description always serializes");
        format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
    }

    /// The variable named `name`.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.model_variables.variables.iter().find(|v| v.name == name)
    }

    /// The unit of the Real variable `name`: its own `unit`, else its
    /// `declaredType`'s (FMI 2.0 ch. 2.2.7: the variable's attribute
    /// overrides the type's).
    pub fn unit_of(&self, name: &str) -> Option<&str> {
        let real = self.variable(name)?.real.as_ref()?;
        if let Some(unit) = &real.unit {
            return Some(unit);
        }
        let declared = real.declared_type.as_deref()?;
        let types = self.type_definitions.as_ref()?;
        let simple = types.simple_types.iter().find(|t| t.name == declared)?;
        simple.real.as_ref()?.unit.as_deref()
    }
}

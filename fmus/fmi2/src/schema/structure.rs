//! `ModelStructure`: the dependencies of outputs and initial unknowns.
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// `ModelStructure`: which outputs and initial unknowns depend on what.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ModelStructure {
    #[serde(rename = "Outputs", skip_serializing_if = "Option::is_none")]
    pub outputs: Option<Unknowns>,
    #[serde(rename = "Derivatives", skip_serializing_if = "Option::is_none")]
    pub derivatives: Option<Unknowns>,
    #[serde(rename = "InitialUnknowns", skip_serializing_if = "Option::is_none")]
    pub initial_unknowns: Option<Unknowns>,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Unknowns {
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<Unknown>,
}

/// `Unknown`: the variable with 1-based `index` in `ModelVariables`.
/// `dependencies == None` means "depends on every known" (the attribute is
/// absent); `Some(vec![])` means "depends on none".
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Unknown {
    #[serde(rename = "@index")]
    pub index: u32,
    #[serde(
        rename = "@dependencies",
        default,
        skip_serializing_if = "Option::is_none",
        serialize_with = "write_list",
        deserialize_with = "read_list"
    )]
    pub dependencies: Option<Vec<u32>>,
    #[serde(
        rename = "@dependenciesKind",
        default,
        skip_serializing_if = "Option::is_none",
        serialize_with = "write_list",
        deserialize_with = "read_list"
    )]
    pub dependencies_kind: Option<Vec<String>>,
}

/// Writes an XML list attribute: items separated by single spaces.
fn write_list<T: ToString, S: Serializer>(v: &Option<Vec<T>>, s: S) -> Result<S::Ok, S::Error> {
    let items: Vec<String> = v.iter().flatten().map(T::to_string).collect();
    s.serialize_str(&items.join(" "))
}

/// Reads an XML list attribute: items separated by any whitespace.
fn read_list<'de, T, D>(d: D) -> Result<Option<Vec<T>>, D::Error>
where
    T: std::str::FromStr,
    T::Err: std::fmt::Display,
    D: Deserializer<'de>,
{
    let text = String::deserialize(d)?;
    text.split_whitespace()
        .map(|item| item.parse().map_err(|e| serde::de::Error::custom(format!("'{item}': {e}"))))
        .collect::<Result<Vec<T>, _>>()
        .map(Some)
}

//! `UnitDefinitions`: units as SI base-unit exponents, and display units.
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    pub units: Vec<Unit>,
}

/// `Unit`: a name and its expression in SI base units (`BaseUnit`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Unit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "BaseUnit", default, skip_serializing_if = "Option::is_none")]
    pub base_unit: Option<BaseUnit>,
    #[serde(rename = "DisplayUnit", default, skip_serializing_if = "Vec::is_empty")]
    pub display_units: Vec<DisplayUnit>,
}

/// `BaseUnit`: value in SI = factor * value + offset, with these exponents.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "is_zero")]
    pub kg: i32,
    #[serde(rename = "@m", skip_serializing_if = "is_zero")]
    pub m: i32,
    #[serde(rename = "@s", skip_serializing_if = "is_zero")]
    pub s: i32,
    #[serde(rename = "@A", skip_serializing_if = "is_zero")]
    pub a: i32,
    #[serde(rename = "@K", skip_serializing_if = "is_zero")]
    pub k: i32,
    #[serde(rename = "@mol", skip_serializing_if = "is_zero")]
    pub mol: i32,
    #[serde(rename = "@cd", skip_serializing_if = "is_zero")]
    pub cd: i32,
    #[serde(rename = "@rad", skip_serializing_if = "is_zero")]
    pub rad: i32,
    #[serde(rename = "@factor", skip_serializing_if = "is_one")]
    pub factor: f64,
    #[serde(rename = "@offset", skip_serializing_if = "is_zero_f64")]
    pub offset: f64,
}

impl Default for BaseUnit {
    fn default() -> Self {
        Self { kg: 0, m: 0, s: 0, a: 0, k: 0, mol: 0, cd: 0, rad: 0, factor: 1.0, offset: 0.0 }
    }
}

fn is_zero(v: &i32) -> bool {
    *v == 0
}
fn is_one(v: &f64) -> bool {
    *v == 1.0
}
fn is_zero_f64(v: &f64) -> bool {
    *v == 0.0
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DisplayUnit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@factor", default = "one")]
    pub factor: f64,
    #[serde(rename = "@offset", default)]
    pub offset: f64,
}

fn one() -> f64 {
    1.0
}

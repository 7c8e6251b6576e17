//! The TOML form's schema as serde reads it: every table denies unknown
//! keys, and values keep their spans for the messages' lines.
use crate::shared::Tree;
use serde::Deserialize;
use std::collections::BTreeMap;
use toml::Spanned;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawSystem {
    pub(super) robot: Option<String>,
    #[serde(default)]
    pub(super) allow_differing: Vec<String>,
    #[serde(default)]
    pub(super) experiment: RawExperiment,
    #[serde(default)]
    pub(super) components: BTreeMap<String, Spanned<RawComponent>>,
    #[serde(default)]
    pub(super) connections: Vec<Spanned<RawConnection>>,
    #[serde(default)]
    pub(super) recording: RawRecording,
    #[serde(default)]
    pub(super) plots: Vec<Spanned<RawPlot>>,
}

#[derive(Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawExperiment {
    pub(super) start: Option<Spanned<f64>>,
    pub(super) stop: Option<Spanned<f64>>,
    pub(super) step: Option<Spanned<f64>>,
    pub(super) algorithm: Option<Spanned<String>>,
    pub(super) threads: Option<Spanned<usize>>,
    pub(super) tolerance: Option<Spanned<f64>>,
    pub(super) max_iterations: Option<Spanned<usize>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawComponent {
    pub(super) fmu: String,
    pub(super) every: Option<Spanned<i64>>,
    #[serde(default)]
    pub(super) parameters: Tree,
    #[serde(default)]
    pub(super) inputs: Tree,
    #[serde(default)]
    pub(super) connections: Vec<Spanned<RawConnection>>,
}

/// A connection: `"a.y -> b.u"` or a [`RawConnectionTable`]. Not an
/// untagged enum, whose one error ("did not match any variant") hides the
/// table's: the table is read as every other table is, unknown keys and
/// wrong types named with their line.
pub(super) enum RawConnection {
    Arrow(String),
    Table(RawConnectionTable),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawConnectionTable {
    pub(super) from: String,
    pub(super) to: String,
    pub(super) factor: Option<f64>,
    pub(super) offset: Option<f64>,
    pub(super) convert: Option<bool>,
}

impl<'de> Deserialize<'de> for RawConnection {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = RawConnection;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str(
                    "a connection: \"a.y -> b.u\" or { from = \"a.y\", to = \"b.u\", factor, offset, convert }",
                )
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<RawConnection, E> {
                Ok(RawConnection::Arrow(s.to_owned()))
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                map: A,
            ) -> Result<RawConnection, A::Error> {
                let table = serde::de::value::MapAccessDeserializer::new(map);
                RawConnectionTable::deserialize(table).map(RawConnection::Table)
            }
        }
        d.deserialize_any(V)
    }
}

#[derive(Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawRecording {
    pub(super) variables: Option<Vec<Spanned<String>>>,
    pub(super) every: Option<Spanned<i64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawPlot {
    pub(super) file: String,
    pub(super) title: Option<String>,
    pub(super) x: Option<RawX>,
    pub(super) y: Vec<String>,
    #[serde(default)]
    pub(super) equal_scale: bool,
}

/// A plot's `x`: one variable for every y, or one per y.
#[derive(Deserialize)]
#[serde(untagged)]
pub(super) enum RawX {
    One(String),
    PerY(Vec<String>),
}

//! A shared parameter set: a TOML file of named values bound by name to
//! every component that has a parameter of that name (the TOML form names
//! it with the key `robot`, see [`crate::system_toml`]).
//!
//! The file's tables nest, and a value's name is its dotted path:
//! `[a] n = 25.0` and `[a.left] f = 0.004` are `a.n` and `a.left.f`. Leaves
//! must be numbers (floats, integers) or Booleans; anything else is an
//! error naming the file and the line.
//!
//! How the values bind, and how disagreeing components are refused, is
//! [`crate::validate`]'s business.
use crate::system::{Location, SystemError, Value};
use serde::de::{self, Deserializer, MapAccess, Visitor};
use serde::Deserialize;
use std::path::{Path, PathBuf};
use toml::Spanned;

/// The values of a shared parameter file, in the order written.
#[derive(Debug, Clone, PartialEq)]
pub struct SharedSet {
    /// The file, as it was named.
    pub file: PathBuf,
    pub values: Vec<SharedValue>,
}

/// One named value of a [`SharedSet`].
#[derive(Debug, Clone, PartialEq)]
pub struct SharedValue {
    /// The dotted path, e.g. `transmission.n`.
    pub name: String,
    pub value: Value,
    pub at: Location,
}

impl SharedSet {
    pub fn value(&self, name: &str) -> Option<&SharedValue> {
        self.values.iter().find(|v| v.name == name)
    }
}

/// Reads the shared parameter file at `path`.
pub fn read(path: &Path) -> Result<SharedSet, SystemError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| SystemError::new(format!("shared parameter file {}: {e}", path.display())))?;
    let at = |offset: usize| Location { file: path.to_owned(), line: line_of(&text, offset) };
    let tree: Tree = toml::from_str(&text).map_err(|e| {
        SystemError::at(&at(e.span().map_or(0, |s| s.start)), e.message().to_owned())
    })?;
    let mut values = Vec::new();
    for (name, value, span) in tree.flatten() {
        let at = at(span.start);
        let value = match value {
            Leaf::Float(x) => Value::Real(x),
            Leaf::Integer(i) => Value::Integer(i),
            Leaf::Boolean(b) => Value::Boolean(b),
            Leaf::String(s) => {
                return Err(SystemError::at(
                    &at,
                    format!(
                        "'{name}' is the string {s:?}: a shared parameter is a number or a Boolean"
                    ),
                ))
            }
            Leaf::Other(what) => {
                return Err(SystemError::at(
                    &at,
                    format!("'{name}' is {what}: a shared parameter is a number or a Boolean"),
                ))
            }
        };
        values.push(SharedValue { name, value, at });
    }
    values.sort_by_key(|v| v.at.line);
    Ok(SharedSet { file: path.to_owned(), values })
}

/// The 1-based line of byte `offset` in `text`.
pub(crate) fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].bytes().filter(|&b| b == b'\n').count() + 1
}

/// A TOML table whose nested tables keep the span of every entry.
#[derive(Debug, Default, Deserialize)]
#[serde(transparent)]
pub(crate) struct Tree(std::collections::BTreeMap<String, Spanned<Node>>);

#[derive(Debug)]
pub(crate) enum Node {
    Table(Tree),
    Leaf(Leaf),
}

/// A value that is not a table.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Leaf {
    Float(f64),
    Integer(i64),
    Boolean(bool),
    String(String),
    /// What it is instead, for messages: "an array", ….
    Other(String),
}

impl Tree {
    /// Every leaf with its dotted name and span, nested tables flattened.
    pub(crate) fn flatten(self) -> Vec<(String, Leaf, std::ops::Range<usize>)> {
        let mut out = Vec::new();
        self.flatten_into("", &mut out);
        out
    }

    fn flatten_into(self, prefix: &str, out: &mut Vec<(String, Leaf, std::ops::Range<usize>)>) {
        for (key, node) in self.0 {
            let span = node.span();
            let name = if prefix.is_empty() { key } else { format!("{prefix}.{key}") };
            match node.into_inner() {
                Node::Table(t) => t.flatten_into(&name, out),
                Node::Leaf(leaf) => out.push((name, leaf, span)),
            }
        }
    }
}

impl<'de> Deserialize<'de> for Node {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Node;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a number, a Boolean, a string or a table")
            }
            fn visit_bool<E: de::Error>(self, b: bool) -> Result<Node, E> {
                Ok(Node::Leaf(Leaf::Boolean(b)))
            }
            fn visit_i64<E: de::Error>(self, i: i64) -> Result<Node, E> {
                Ok(Node::Leaf(Leaf::Integer(i)))
            }
            fn visit_u64<E: de::Error>(self, i: u64) -> Result<Node, E> {
                i64::try_from(i)
                    .map(|i| Node::Leaf(Leaf::Integer(i)))
                    .map_err(|_| E::custom(format!("{i} is too large an integer")))
            }
            fn visit_f64<E: de::Error>(self, x: f64) -> Result<Node, E> {
                Ok(Node::Leaf(Leaf::Float(x)))
            }
            fn visit_str<E: de::Error>(self, s: &str) -> Result<Node, E> {
                Ok(Node::Leaf(Leaf::String(s.to_owned())))
            }
            fn visit_seq<A: de::SeqAccess<'de>>(self, mut seq: A) -> Result<Node, A::Error> {
                while seq.next_element::<de::IgnoredAny>()?.is_some() {}
                Ok(Node::Leaf(Leaf::Other("an array".into())))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Node, A::Error> {
                let mut table = std::collections::BTreeMap::new();
                while let Some((k, v)) = map.next_entry::<String, Spanned<Node>>()? {
                    table.insert(k, v);
                }
                Ok(Node::Table(Tree(table)))
            }
        }
        d.deserialize_any(V)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(text: &str) -> (tempfile::TempDir, PathBuf) {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("robot.toml");
        std::fs::write(&path, text).unwrap();
        (dir, path)
    }

    #[test]
    fn nested_tables_flatten_to_dotted_names_with_their_lines() {
        let (_d, path) =
            write("mass = 62\n[transmission]\nn = 25.0\n[transmission.left]\nf_visc = 0.0042\non = true\n");
        let set = read(&path).unwrap();
        let got: Vec<(&str, &Value, usize)> =
            set.values.iter().map(|v| (v.name.as_str(), &v.value, v.at.line)).collect();
        assert_eq!(
            got,
            [
                ("mass", &Value::Integer(62), 1),
                ("transmission.n", &Value::Real(25.0), 3),
                ("transmission.left.f_visc", &Value::Real(0.0042), 5),
                ("transmission.left.on", &Value::Boolean(true), 6),
            ]
        );
    }

    #[test]
    fn a_bad_file_is_named_with_its_line() {
        let (_d, path) = write("[a]\nn = \"x\"\n");
        let e = read(&path).unwrap_err().to_string();
        assert_eq!(
            e,
            format!(
                "{}:2: 'a.n' is the string \"x\": a shared parameter is a number or a Boolean",
                path.display()
            )
        );
        let (_d, path) = write("[a]\nn = = 1\n");
        let e = read(&path).unwrap_err().to_string();
        assert!(e.starts_with(&format!("{}:2: ", path.display())), "{e}");
        let e = read(Path::new("/no/such/robot.toml")).unwrap_err().to_string();
        assert!(e.starts_with("shared parameter file /no/such/robot.toml: "), "{e}");
    }
}

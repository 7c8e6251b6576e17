//! Parameter bindings: the values of an SSD `ParameterBinding`, from an
//! `.ssv` parameter set (SystemStructureParameterValues) or inline, renamed
//! and transformed by an `.ssm` parameter mapping
//! (SystemStructureParameterMapping) when the binding has one.
//!
//! What a binding yields here is a list of named values; which element and
//! connector each name means is the reader's business ([`super::read`]).
//! The binding's `prefix` is put in front of every name before the mapping
//! is applied, as the standard says. A mapping entry names a parameter
//! (`source`) and the connector it goes to (`target`), optionally with a
//! LinearTransformation, or a Boolean or Integer mapping of the value;
//! parameters no entry names keep their names.
use super::xml::{self, Element};
use crate::shared::{SharedSet, SharedValue};
use crate::system::{Location, SystemError, Value};
use std::path::{Path, PathBuf};

/// A value a binding gives to the connector `name`.
#[derive(Debug, Clone, PartialEq)]
pub struct Bound {
    pub name: String,
    pub value: Value,
    /// The unit the value is written in (Real values only).
    pub unit: Option<String>,
    pub at: Location,
}

/// Where the files of an SSP are: `dir` to read them, `shown` to name them
/// in messages (the archive's path for an `.ssp`, so that a message names
/// `robot.ssp/resources/design.ssv` rather than a cache directory).
pub struct Files {
    pub dir: PathBuf,
    pub shown: PathBuf,
    /// The files are an `.ssp` archive's: every source must resolve inside
    /// it (a directory's or an `.ssd`'s may point anywhere, as a TOML
    /// system's `fmu` may).
    pub archive: bool,
}

impl Files {
    /// The file a `source` (relative to the SSD, optionally `file:`) names:
    /// where to read it and how to name it. In an archive, a source that
    /// leaves it (absolute, `..`, or a link out of it) is refused, naming
    /// the source and the archive.
    pub fn locate(&self, source: &str, from: &Location) -> Result<(PathBuf, PathBuf), SystemError> {
        use std::path::Component;
        let relative = source.strip_prefix("file:").unwrap_or(source);
        let relative = relative.strip_prefix("./").unwrap_or(relative);
        let (path, shown) = (self.dir.join(relative), self.shown.join(relative));
        if self.archive {
            let plain = Path::new(relative)
                .components()
                .all(|c| matches!(c, Component::Normal(_) | Component::CurDir));
            // The unpacker refuses links that leave the archive; this holds
            // whatever unpacked it. A missing file is named when it is read.
            let linked_out = match (path.canonicalize(), self.dir.canonicalize()) {
                (Ok(file), Ok(dir)) => !file.starts_with(dir),
                _ => false,
            };
            if !plain || linked_out {
                return Err(SystemError::at(
                    from,
                    format!(
                        "source '{source}' points outside the archive {}: the sources of an .ssp resolve inside it",
                        self.shown.display()
                    ),
                ));
            }
        }
        Ok((path, shown))
    }

    /// Reads and parses the file at `source` (relative to the SSD).
    pub fn parse(&self, source: &str, from: &Location) -> Result<(Element, PathBuf), SystemError> {
        let (path, shown) = self.locate(source, from)?;
        let text = std::fs::read_to_string(path)
            .map_err(|e| SystemError::at(from, format!("{}: {e}", shown.display())))?;
        Ok((xml::parse(&text, &shown)?, shown))
    }
}

const PARAMETER_SET: &str = "application/x-ssp-parameter-set";
const PARAMETER_MAPPING: &str = "application/x-ssp-parameter-mapping";

/// The values of one `ParameterBinding` element of `file`.
pub fn bound_values(
    binding: &Element,
    file: &Path,
    files: &Files,
) -> Result<Vec<Bound>, SystemError> {
    let at = Location { file: file.to_owned(), line: binding.line };
    let kind = binding.attribute("type").unwrap_or(PARAMETER_SET);
    if kind != PARAMETER_SET {
        return Err(SystemError::at(
            &at,
            format!("ParameterBinding of type '{kind}' is not supported (only {PARAMETER_SET})"),
        ));
    }
    if binding.attribute("sourceBase").is_some_and(|b| b != "SSD") {
        return Err(SystemError::at(
            &at,
            "ParameterBinding sourceBase=\"component\" is not supported (sources relative to the SSD only)",
        ));
    }
    let (set, set_file) = match (binding.attribute("source"), binding.first("ParameterValues")) {
        (Some(source), None) => files.parse(source, &at)?,
        (None, Some(values)) => match values.first("ParameterSet") {
            Some(set) => (set.clone(), file.to_owned()),
            None => return Err(SystemError::at(&at, "ParameterValues has no ssv:ParameterSet")),
        },
        (Some(_), Some(_)) => {
            return Err(SystemError::at(
                &at,
                "ParameterBinding has both a source and inline ParameterValues",
            ))
        }
        (None, None) => return Ok(Vec::new()),
    };
    let mapping = match binding.first("ParameterMapping") {
        None => None,
        Some(m) => Some(mapping(m, file, files)?),
    };
    let prefix = binding.attribute("prefix").unwrap_or("");
    set_values(&set, &set_file, prefix)?
        .into_iter()
        .map(|bound| match &mapping {
            Some((entries, mapping_file)) => map(bound, entries, mapping_file),
            None => Ok(bound),
        })
        .collect()
}

/// The values of the parameter set `set` (in `set_file`), each name after
/// `prefix`.
fn set_values(set: &Element, set_file: &Path, prefix: &str) -> Result<Vec<Bound>, SystemError> {
    let mut values = Vec::new();
    for p in set.list("Parameters", "Parameter") {
        let at = Location { file: set_file.to_owned(), line: p.line };
        let name =
            p.attribute("name").ok_or_else(|| SystemError::at(&at, "<Parameter> has no name"))?;
        let name = format!("{prefix}{name}");
        let (value, unit) = value_of(p, &at, &name)?;
        values.push(Bound { name, value, unit, at });
    }
    Ok(values)
}

/// The shared parameter set in the `.ssv` at `source` (named at `from`).
pub fn shared_set(source: &str, from: &Location, files: &Files) -> Result<SharedSet, SystemError> {
    let (set, file) = files.parse(source, from)?;
    let values = set_values(&set, &file, "")?
        .into_iter()
        .map(|b| SharedValue { name: b.name, value: b.value, at: b.at })
        .collect();
    Ok(SharedSet { file, values })
}

/// The value of a `Parameter` (its one typed child) and its unit.
fn value_of(
    p: &Element,
    at: &Location,
    name: &str,
) -> Result<(Value, Option<String>), SystemError> {
    let typed = p
        .children
        .iter()
        .find(|c| c.local_name() != "Annotations")
        .ok_or_else(|| SystemError::at(at, format!("parameter '{name}' has no value")))?;
    let text = typed
        .attribute("value")
        .ok_or_else(|| SystemError::at(at, format!("parameter '{name}' has no value attribute")))?;
    let bad =
        |what: &str| SystemError::at(at, format!("parameter '{name}': '{text}' is not {what}"));
    let value = match typed.local_name() {
        "Real" => Value::Real(text.trim().parse().map_err(|_| bad("a number"))?),
        "Integer" => Value::Integer(text.trim().parse().map_err(|_| bad("an integer"))?),
        "Boolean" => Value::Boolean(boolean(text).ok_or_else(|| bad("a Boolean"))?),
        "String" => Value::String(text.to_owned()),
        other => {
            return Err(SystemError::at(
                at,
                format!("parameter '{name}': {other} values are not supported (Real, Integer, Boolean, String)"),
            ))
        }
    };
    Ok((value, typed.attribute("unit").map(str::to_owned)))
}

/// xs:boolean.
pub fn boolean(text: &str) -> Option<bool> {
    match text.trim() {
        "true" | "1" => Some(true),
        "false" | "0" => Some(false),
        _ => None,
    }
}

/// The `MappingEntry` elements of a `ParameterMapping` (inline or by
/// `source`), with the file they are in.
fn mapping(
    m: &Element,
    file: &Path,
    files: &Files,
) -> Result<(Vec<Element>, PathBuf), SystemError> {
    let at = Location { file: file.to_owned(), line: m.line };
    let kind = m.attribute("type").unwrap_or(PARAMETER_MAPPING);
    if kind != PARAMETER_MAPPING {
        return Err(SystemError::at(
            &at,
            format!(
                "ParameterMapping of type '{kind}' is not supported (only {PARAMETER_MAPPING})"
            ),
        ));
    }
    let (root, mapping_file) = match m.attribute("source") {
        Some(source) => files.parse(source, &at)?,
        None => match m.first("ParameterMapping") {
            Some(inline) => (inline.clone(), file.to_owned()),
            None => {
                return Err(SystemError::at(
                    &at,
                    "ParameterMapping has no source and no ssm:ParameterMapping",
                ))
            }
        },
    };
    Ok((root.children_named("MappingEntry").cloned().collect(), mapping_file))
}

/// `bound` renamed and transformed by the entry whose source is its name.
fn map(bound: Bound, entries: &[Element], file: &Path) -> Result<Bound, SystemError> {
    let Some(entry) = entries.iter().find(|e| e.attribute("source") == Some(bound.name.as_str()))
    else {
        return Ok(bound);
    };
    let at = Location { file: file.to_owned(), line: entry.line };
    let target = entry.attribute("target").ok_or_else(|| {
        SystemError::at(&at, format!("MappingEntry '{}' has no target", bound.name))
    })?;
    let named = |m: &str| SystemError::at(&at, format!("MappingEntry '{}': {m}", bound.name));
    let value = match entry.children.iter().find(|c| c.local_name() != "Annotations") {
        None => bound.value,
        Some(t) => match (t.local_name(), &bound.value) {
            ("LinearTransformation", Value::Real(x)) => {
                let (factor, offset) = linear(t, &at)?;
                Value::Real(factor * x + offset)
            }
            ("LinearTransformation", Value::Integer(i)) => {
                let (factor, offset) = linear(t, &at)?;
                Value::Real(factor * *i as f64 + offset)
            }
            ("BooleanMappingTransformation", Value::Boolean(b)) => {
                Value::Boolean(lookup(t, *b, boolean, &at)?)
            }
            ("IntegerMappingTransformation", Value::Integer(i)) => {
                Value::Integer(lookup(t, *i, |s| s.trim().parse().ok(), &at)?)
            }
            (kind, value) => {
                return Err(named(&format!("{kind} does not apply to the value {value}")))
            }
        },
    };
    Ok(Bound { name: target.to_owned(), value, ..bound })
}

/// `(factor, offset)` of a LinearTransformation (defaults 1 and 0).
pub fn linear(t: &Element, at: &Location) -> Result<(f64, f64), SystemError> {
    let number = |key: &str, default: f64| {
        t.attribute(key).map_or(Ok(default), |v| {
            v.trim().parse::<f64>().map_err(|_| {
                SystemError::at(at, format!("LinearTransformation {key} = '{v}' is not a number"))
            })
        })
    };
    Ok((number("factor", 1.0)?, number("offset", 0.0)?))
}

/// The target of the `MapEntry` whose source is `value`; a value with no
/// entry is an error (the standard leaves it undefined).
fn lookup<T: PartialEq + std::fmt::Display + Copy>(
    t: &Element,
    value: T,
    parse: impl Fn(&str) -> Option<T>,
    at: &Location,
) -> Result<T, SystemError> {
    for entry in t.children_named("MapEntry") {
        let side = |key: &str| {
            entry.attribute(key).and_then(&parse).ok_or_else(|| {
                SystemError::at(
                    at,
                    format!("{}: MapEntry {key} is missing or malformed", t.local_name()),
                )
            })
        };
        if side("source")? == value {
            return side("target");
        }
    }
    Err(SystemError::at(at, format!("{} has no MapEntry for {value}", t.local_name())))
}

//! Reads an SSP (an `.ssp` archive, a directory with `SystemStructure.ssd`
//! or an `.ssd` file) into the one [`System`] model.
//!
//! Nested systems are flattened: a component `c` of the subsystem `s` is the
//! component `s/c` (a `/`, because `.` separates component and variable in
//! every name agvsim takes). Connections between connectors are kept as a
//! graph; each connection that ends at a component is traced back through
//! system connectors to the component output that drives it, composing the
//! conversions on the way. A trace that ends at a system connector bound to
//! a value (a system parameter) gives that value to the component variable;
//! one that ends at an unbound system input leaves the input unconnected.
//!
//! The walk through the nested systems, their components and connectors is in
//! `systems.rs`, the connections with their conversions and the tracing in
//! `connections.rs`, the parameter bindings in `bindings.rs`.

mod bindings;
mod connections;
mod systems;

use super::parameters::{self, Bound, Files};
use super::settings;
use super::units::{self, Unit};
use super::xml::{self, Element};
use crate::system::*;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Reads the SSP at `path`.
pub fn read(path: &Path) -> Result<System, SystemError> {
    let files = if path.is_dir() {
        Files { dir: path.to_owned(), shown: path.to_owned(), archive: false }
    } else if path.extension().is_some_and(|e| e == "ssd") {
        let dir = path.parent().unwrap_or(Path::new(".")).to_owned();
        Files { dir: dir.clone(), shown: dir, archive: false }
    } else {
        Files {
            dir: super::archive::unpack(path).map_err(SystemError::new)?,
            shown: path.to_owned(),
            archive: true,
        }
    };
    let ssd_name = match path.extension().is_some_and(|e| e == "ssd") {
        true => path.file_name().map(PathBuf::from).unwrap_or_default(),
        false => PathBuf::from("SystemStructure.ssd"),
    };
    let file = files.shown.join(&ssd_name);
    let text = std::fs::read_to_string(files.dir.join(&ssd_name))
        .map_err(|e| SystemError::new(format!("{}: {e}", file.display())))?;
    parse(&text, &file, &files, path)
}

/// A connector of an element, keyed by (element path, connector name).
struct Connector {
    kind: String,
    kind_type: Option<String>,
    unit: Option<String>,
}

/// A connection, with the conversion from its start's value to its end's.
struct Hop {
    from: (String, String),
    factor: f64,
    offset: f64,
    at: Location,
}

/// What the walk through the systems collects.
struct Flat<'a> {
    file: &'a Path,
    files: &'a Files,
    units: Vec<Unit>,
    components: Vec<Component>,
    /// Paths of systems (the root is "").
    systems: Vec<String>,
    connectors: HashMap<(String, String), Connector>,
    /// Each connection by its end.
    hops: HashMap<(String, String), Hop>,
    /// Bound values in increasing priority: (rank, element path, value).
    bound: Vec<(i64, String, Bound)>,
    /// The `.ssv` of agvsim's shared parameter set: its bindings are not
    /// applied here, validation binds the set by name.
    shared: Option<String>,
}

/// Parses `text`, the SSD `file`, of the SSP given as `source`.
pub fn parse(text: &str, file: &Path, files: &Files, source: &Path) -> Result<System, SystemError> {
    let root = xml::parse(text, file)?;
    let at = |e: &Element| Location { file: file.to_owned(), line: e.line };
    if root.local_name() != "SystemStructureDescription" {
        return Err(SystemError::at(
            &at(&root),
            format!("<{}> is not an SSD (SystemStructureDescription)", root.name),
        ));
    }
    let s = settings::read(&root, file)?;
    let mut flat = Flat {
        file,
        files,
        units: match root.first("Units") {
            Some(u) => units::read(u, file)?,
            None => Vec::new(),
        },
        components: Vec::new(),
        systems: Vec::new(),
        connectors: HashMap::new(),
        hops: HashMap::new(),
        bound: Vec::new(),
        shared: s.shared.as_ref().map(|(source, _)| source.clone()),
    };
    let system = root
        .first("System")
        .ok_or_else(|| SystemError::at(&at(&root), "the SSD has no <System>"))?;
    flat.system(system, "", 0)?;
    let connections = flat.trace()?;
    flat.apply_bindings()?;
    let shared = match &s.shared {
        Some((source, at)) => Some(parameters::shared_set(source, at, files)?),
        None => None,
    };
    let d = Experiment::default();
    let mut experiment_origins = Vec::new();
    if let Some(settings_at) = &s.at {
        let given = [
            ("step", s.step.is_some()),
            ("threads", s.threads.is_some()),
            ("tolerance", s.tolerance.is_some()),
            ("max_iterations", s.max_iterations.is_some()),
        ];
        for (key, _) in given.into_iter().filter(|(_, given)| *given) {
            experiment_origins.push((key, settings_at.clone()));
        }
    }
    let mut experiment = Experiment {
        step: s.step.unwrap_or(d.step),
        algorithm: s.algorithm.unwrap_or(d.algorithm),
        threads: s.threads.unwrap_or(d.threads),
        tolerance: s.tolerance.unwrap_or(d.tolerance),
        max_iterations: s.max_iterations.unwrap_or(d.max_iterations),
        ..d
    };
    if let Some(de) = root.first("DefaultExperiment") {
        let time = |key: &str| -> Result<Option<f64>, SystemError> {
            de.attribute(key)
                .map(|v| {
                    v.trim().parse().map_err(|_| {
                        SystemError::at(
                            &at(de),
                            format!("DefaultExperiment {key} = '{v}' is not a number"),
                        )
                    })
                })
                .transpose()
        };
        experiment.start = time("startTime")?.unwrap_or(experiment.start);
        experiment.stop = time("stopTime")?.unwrap_or(experiment.stop);
        experiment_origins.extend([("start", at(de)), ("stop", at(de))]);
    }
    let mut components = flat.components;
    for (name, every, at) in s.every {
        let c = components.iter_mut().find(|c| c.name == name).ok_or_else(|| {
            SystemError::at(&at, format!("agvsim setting for unknown component '{name}'"))
        })?;
        c.every = every;
    }
    Ok(System {
        source: source.to_owned(),
        components,
        connections,
        experiment,
        recording: s.recording,
        plots: s.plots,
        shared,
        allow_differing: s.allow_differing,
        experiment_origins,
    })
}

/// `parent/name`, or `name` in the root system.
fn join(parent: &str, name: &str) -> String {
    if parent.is_empty() {
        name.to_owned()
    } else {
        format!("{parent}/{name}")
    }
}

impl Flat<'_> {
    fn at(&self, e: &Element) -> Location {
        Location { file: self.file.to_owned(), line: e.line }
    }

    fn name<'e>(&self, e: &'e Element) -> Result<&'e str, SystemError> {
        e.attribute("name")
            .ok_or_else(|| SystemError::at(&self.at(e), format!("<{}> has no name", e.name)))
    }

    fn unit(&self, name: &str, at: &Location) -> Result<&Unit, SystemError> {
        self.units.iter().find(|u| u.name == name).ok_or_else(|| {
            SystemError::at(at, format!("unit '{name}' is not defined in the SSD's Units"))
        })
    }

    fn is_system(&self, path: &str) -> bool {
        self.systems.iter().any(|s| s == path)
    }
}

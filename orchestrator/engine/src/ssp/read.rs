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
//! On each connection the value is first converted from the start
//! connector's unit to the end connector's (unless `suppressUnitConversion`),
//! then the LinearTransformation applies, as the standard orders them.
//! Units are the connectors' (`ssc:Real unit=`), defined in the SSD's
//! `Units`; a connection with a unit at one end only is not converted.
//!
//! Bindings are applied in increasing priority: inner systems, outer
//! systems, then the components' own (which the standard puts after all
//! of the system's), each element's in the order written. Bindings of the
//! `.ssv` that agvsim's annotation names as the shared parameter set are
//! not applied as bindings: that set becomes the system's shared set,
//! which validation binds by name below every other value
//! ([`super::write`]).
use super::parameters::{self, Bound, Files};
use super::settings;
use super::units::{self, Unit};
use super::xml::{self, Element};
use crate::system::*;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

const FMU: &str = "application/x-fmu-sharedlibrary";

/// Reads the SSP at `path`.
pub fn read(path: &Path) -> Result<System, SystemError> {
    let files = if path.is_dir() {
        Files { dir: path.to_owned(), shown: path.to_owned() }
    } else if path.extension().is_some_and(|e| e == "ssd") {
        let dir = path.parent().unwrap_or(Path::new(".")).to_owned();
        Files { dir: dir.clone(), shown: dir }
    } else {
        Files {
            dir: super::archive::unpack(path).map_err(SystemError::new)?,
            shown: path.to_owned(),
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
    let mut experiment = Experiment {
        step: s.step.unwrap_or(d.step),
        algorithm: s.algorithm.unwrap_or(d.algorithm),
        threads: s.threads.unwrap_or(d.threads).max(1),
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

    /// Collects the system `s` at `path`, `depth` levels down.
    fn system(&mut self, s: &Element, path: &str, depth: i64) -> Result<(), SystemError> {
        self.systems.push(path.to_owned());
        self.connectors_of(s, path)?;
        self.bindings_of(s, path, -depth)?;
        let elements = s.first("Elements").map(|e| e.children.as_slice()).unwrap_or_default();
        for e in elements {
            let name = self.name(e)?;
            let child = join(path, name);
            match e.local_name() {
                "Component" => self.component(e, &child)?,
                "System" => self.system(e, &child, depth + 1)?,
                other => {
                    return Err(SystemError::at(
                        &self.at(e),
                        format!(
                        "element '{name}': {other} is not supported (Components and Systems only)"
                    ),
                    ))
                }
            }
        }
        for c in s.list("Connections", "Connection") {
            self.connection(c, path)?;
        }
        Ok(())
    }

    fn component(&mut self, e: &Element, path: &str) -> Result<(), SystemError> {
        let at = self.at(e);
        let kind = e.attribute("type").unwrap_or(FMU);
        if kind != FMU {
            return Err(SystemError::at(
                &at,
                format!("component '{path}': type '{kind}' is not supported (only FMUs, {FMU})"),
            ));
        }
        if let Some(i) =
            e.attribute("implementation").filter(|i| *i != "any" && *i != "CoSimulation")
        {
            return Err(SystemError::at(
                &at,
                format!(
                    "component '{path}': implementation '{i}' is not supported (CoSimulation only)"
                ),
            ));
        }
        let source = e
            .attribute("source")
            .ok_or_else(|| SystemError::at(&at, format!("component '{path}' has no source")))?;
        let relative = source.strip_prefix("file:").unwrap_or(source);
        let relative = relative.strip_prefix("./").unwrap_or(relative);
        self.connectors_of(e, path)?;
        // Component bindings come after every system's: rank 1.
        self.bindings_of(e, path, 1)?;
        self.components.push(Component {
            name: path.to_owned(),
            fmu: self.files.dir.join(relative),
            every: 1,
            settings: Vec::new(),
            at,
        });
        Ok(())
    }

    fn connectors_of(&mut self, e: &Element, path: &str) -> Result<(), SystemError> {
        for c in e.list("Connectors", "Connector") {
            let name = self.name(c)?.to_owned();
            let kind = c.attribute("kind").ok_or_else(|| {
                SystemError::at(&self.at(c), format!("connector '{name}' has no kind"))
            })?;
            let typed = c.children.iter().find(|t| {
                matches!(
                    t.local_name(),
                    "Real" | "Integer" | "Boolean" | "String" | "Enumeration" | "Binary"
                )
            });
            let unit = typed.and_then(|t| t.attribute("unit")).map(str::to_owned);
            if let Some(u) = &unit {
                self.unit(u, &self.at(c))?;
            }
            let connector = Connector {
                kind: kind.to_owned(),
                kind_type: typed.map(|t| t.local_name().to_owned()),
                unit,
            };
            self.connectors.insert((path.to_owned(), name), connector);
        }
        Ok(())
    }

    fn unit(&self, name: &str, at: &Location) -> Result<&Unit, SystemError> {
        self.units.iter().find(|u| u.name == name).ok_or_else(|| {
            SystemError::at(at, format!("unit '{name}' is not defined in the SSD's Units"))
        })
    }

    fn bindings_of(&mut self, e: &Element, path: &str, rank: i64) -> Result<(), SystemError> {
        for b in e.list("ParameterBindings", "ParameterBinding") {
            if b.attribute("source").is_some() && b.attribute("source") == self.shared.as_deref() {
                continue;
            }
            for bound in parameters::bound_values(b, self.file, self.files)? {
                self.bound.push((rank, path.to_owned(), bound));
            }
        }
        Ok(())
    }

    /// A `Connection` of the system at `path`: one hop of the graph.
    fn connection(&mut self, c: &Element, path: &str) -> Result<(), SystemError> {
        let at = self.at(c);
        let end = |element: &str, connector: &str| -> Result<(String, String), SystemError> {
            let element = c.attribute(element).map_or(path.to_owned(), |e| join(path, e));
            let connector = c
                .attribute(connector)
                .ok_or_else(|| SystemError::at(&at, format!("Connection has no {connector}")))?;
            Ok((element, connector.to_owned()))
        };
        let (from, to) =
            (end("startElement", "startConnector")?, end("endElement", "endConnector")?);
        let shown =
            |(e, c): &(String, String)| if e.is_empty() { c.clone() } else { format!("{e}.{c}") };
        for side in [&from, &to] {
            if !self.connectors.contains_key(side) {
                return Err(SystemError::at(
                    &at,
                    format!(
                        "connection {} -> {}: no connector '{}'",
                        shown(&from),
                        shown(&to),
                        shown(side)
                    ),
                ));
            }
        }
        let (a, b) = (&self.connectors[&from], &self.connectors[&to]);
        let (mut factor, mut offset) = (1.0, 0.0);
        let suppress = c.attribute("suppressUnitConversion").and_then(parameters::boolean);
        if let (Some(ua), Some(ub), false) = (&a.unit, &b.unit, suppress.unwrap_or(false)) {
            (factor, offset) = units::conversion(self.unit(ua, &at)?, self.unit(ub, &at)?)
                .map_err(|m| {
                    SystemError::at(
                        &at,
                        format!("connection {} -> {}: {m}", shown(&from), shown(&to)),
                    )
                })?;
        }
        if let Some(t) = c.children.iter().find(|t| t.local_name().ends_with("Transformation")) {
            let named = |m: String| {
                SystemError::at(&at, format!("connection {} -> {}: {m}", shown(&from), shown(&to)))
            };
            match t.local_name() {
                "LinearTransformation" => {
                    let (f, o) = parameters::linear(t, &at)?;
                    (factor, offset) = (f * factor, f * offset + o);
                }
                "BooleanMappingTransformation" => {
                    let boolean = |c: &Connector| c.kind_type.as_deref() == Some("Boolean");
                    if !(boolean(a) && boolean(b)) {
                        return Err(named(
                            "a BooleanMappingTransformation needs Boolean connectors at both ends"
                                .into(),
                        ));
                    }
                    // The masters carry Booleans as 0 and 1: each of the four
                    // maps of {false, true} is the affine m(0) + (m(1) - m(0)) x.
                    let image = |s: bool| -> Result<bool, SystemError> {
                        let mut entries = t.children_named("MapEntry").filter(|m| {
                            m.attribute("source").and_then(parameters::boolean) == Some(s)
                        });
                        match (entries.next(), entries.next()) {
                            (None, _) => Ok(s),
                            (Some(m), None) => {
                                m.attribute("target").and_then(parameters::boolean).ok_or_else(
                                    || named(format!("MapEntry for {s}: target is not a Boolean")),
                                )
                            }
                            (Some(_), Some(_)) => Err(named(format!("{s} is mapped twice"))),
                        }
                    };
                    let (m0, m1) =
                        (f64::from(u8::from(image(false)?)), f64::from(u8::from(image(true)?)));
                    (factor, offset) = (m1 - m0, m0);
                }
                other => return Err(named(format!("{other} is not supported on connections"))),
            }
        }
        if let Some(first) = self.hops.get(&to) {
            return Err(SystemError::at(
                &at,
                format!("connector '{}' is driven twice (first at {})", shown(&to), first.at),
            ));
        }
        self.hops.insert(to, Hop { from, factor, offset, at });
        Ok(())
    }

    fn is_system(&self, path: &str) -> bool {
        self.systems.iter().any(|s| s == path)
    }

    /// The connections between components, each traced from the component
    /// it ends at back to the output that drives it; values of system
    /// connectors reached instead become bound values of the component.
    fn trace(&mut self) -> Result<Vec<Connection>, SystemError> {
        let mut ends: Vec<&(String, String)> =
            self.hops.keys().filter(|(e, _)| !self.is_system(e)).collect();
        // In the order written.
        ends.sort_by_key(|k| self.hops[*k].at.line);
        let mut connections = Vec::new();
        let mut reached = Vec::new();
        for to in ends {
            let last = &self.hops[to];
            let (mut factor, mut offset, mut from) = (last.factor, last.offset, &last.from);
            let mut steps = 0;
            while self.is_system(&from.0) {
                let Some(hop) = self.hops.get(from) else { break };
                // The earlier hop applies first: F (f x + o) + O.
                (factor, offset) = (factor * hop.factor, factor * hop.offset + offset);
                from = &hop.from;
                steps += 1;
                if steps > self.hops.len() {
                    return Err(SystemError::at(
                        &last.at,
                        "connections through system connectors form a cycle",
                    ));
                }
            }
            if self.is_system(&from.0) {
                reached.push((from.clone(), to.clone(), factor, offset, last.at.clone()));
                continue;
            }
            let (a, b) = (&self.connectors[from], &self.connectors[to]);
            let integer =
                |t: &Option<String>| matches!(t.as_deref(), Some("Integer" | "Enumeration"));
            connections.push(Connection {
                from: Endpoint { component: from.0.clone(), variable: from.1.clone() },
                to: Endpoint { component: to.0.clone(), variable: to.1.clone() },
                factor,
                offset,
                convert: integer(&a.kind_type) && b.kind_type.as_deref() == Some("Real"),
                at: last.at.clone(),
            });
        }
        // A system connector's bound value flows to the components it reaches.
        let mut flowing = Vec::new();
        for (system_end, to, factor, offset, at) in reached {
            for (rank, path, b) in &self.bound {
                if self.names(path, &b.name) == Some(system_end.clone()) {
                    let value = match &b.value {
                        Value::Real(x) => Value::Real(factor * x + offset),
                        v if factor == 1.0 && offset == 0.0 => v.clone(),
                        v => {
                            return Err(SystemError::at(
                                &at,
                                format!(
                                "a conversion on this connection does not apply to the value {v}"
                            ),
                            ))
                        }
                    };
                    let bound = Bound { name: to.1.clone(), value, unit: None, at: b.at.clone() };
                    flowing.push((*rank, to.0.clone(), bound));
                }
            }
        }
        self.bound.extend(flowing);
        Ok(connections)
    }

    /// The connector `name` means in a binding of the element at `path`:
    /// a component's connector, or `element.connector` below a system.
    fn names(&self, path: &str, name: &str) -> Option<(String, String)> {
        if !self.is_system(path) {
            return Some((path.to_owned(), name.to_owned()));
        }
        if self.connectors.contains_key(&(path.to_owned(), name.to_owned())) {
            return Some((path.to_owned(), name.to_owned()));
        }
        let (element, rest) = name.split_once('.')?;
        let child = join(path, element);
        (self.is_system(&child) || self.components.iter().any(|c| c.name == child))
            .then(|| self.names(&child, rest))?
    }

    /// Gives the bound values to the components' settings, in priority.
    fn apply_bindings(&mut self) -> Result<(), SystemError> {
        let mut bound = std::mem::take(&mut self.bound);
        bound.sort_by_key(|(rank, _, _)| *rank);
        for (_, path, b) in bound {
            let Some((element, connector)) = self.names(&path, &b.name) else {
                return Err(SystemError::at(
                    &b.at,
                    format!(
                        "parameter '{}' names no element or connector of system '{path}'",
                        b.name
                    ),
                ));
            };
            if self.is_system(&element) {
                // A system connector's value: it flowed to the components in trace().
                continue;
            }
            let declared = self.connectors.get(&(element.clone(), connector.clone()));
            let mut value = b.value;
            if let (Value::Real(x), Some(from), Some(to)) =
                (&value, &b.unit, declared.and_then(|c| c.unit.as_ref()))
            {
                let (f, o) = units::conversion(self.unit(from, &b.at)?, self.unit(to, &b.at)?)
                    .map_err(|m| SystemError::at(&b.at, format!("parameter '{}': {m}", b.name)))?;
                value = Value::Real(f * x + o);
            }
            let kind = match declared.map(|c| c.kind.as_str()) {
                Some("parameter") => SettingKind::Parameter,
                Some("input") => SettingKind::Input,
                _ => SettingKind::ParameterOrInput,
            };
            let component =
                self.components.iter_mut().find(|c| c.name == element).expect("names() checked it");
            component.settings.push(Setting { variable: connector, value, kind, at: b.at });
        }
        Ok(())
    }
}

//! `agvsim export-ssp`: a [`System`] written as an `.ssp` archive, and an
//! SSP source directory (such as `ssp/closed_loop/`) packed with its FMUs.
//!
//! The archive holds `SystemStructure.ssd`, each FMU once under
//! `resources/` (named by its file), and the parameter and input start
//! values as `resources/parameters.ssv`, bound at the system with names
//! `component.variable`.
//!
//! A shared parameter set ([`crate::shared`]) is written as ONE `.ssv`,
//! `resources/<file stem>.ssv` (e.g. `design.ssv` for `design.toml`), with
//! its names unprefixed, and bound at every component that has at least
//! one of its names as a parameter; the annotation names it
//! ([`super::settings`]) with `allow_differing`. A component's own values
//! of names of the set follow it in a second, inline binding of that
//! component, so they override the set in any tool that applies an
//! element's bindings in order; its other values stay in
//! `parameters.ssv`. The set is bound whole, names the component lacks
//! included: SSP 1.0 has no way to bind part of a set (a ParameterMapping
//! renames values, it cannot drop them), and one set per component would
//! give up the one file. agvsim's reader does not apply these bindings but
//! binds the set by name as the TOML form does, so the names a component
//! lacks are skipped; FMPy ignores parameter bindings altogether. A tool
//! that refuses names an element lacks would refuse the archive. Every component gets a connector for each output
//! and parameter of its FMU, and for each input that is connected or given
//! a start value (an input neither of these keeps its start in every tool;
//! a connector for it would let tools that drive every input connector,
//! such as FMPy, overwrite it with 0). Connectors carry the FMU's types and
//! units, and the units the FMUs define go into the SSD's `Units`.
//!
//! Run again, the archive gives the same results bit for bit: the values
//! are the ones validation made of the description (written with Rust's
//! shortest round-trip formatting), the connections keep their order, and
//! a connection whose ends have different units is written with
//! `suppressUnitConversion`, since the TOML form converts only through its
//! factor and offset.
use super::archive::{self, Entry};
use super::xml::{self, Element};
use super::{settings, units};
use crate::load::Overrides;
use crate::system::{System, Value};
use crate::validate;
use fmi2::schema::{Causality, ModelDescription, ScalarVariable, Variability, VariableType};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

const SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

/// `agvsim export-ssp SYSTEM --out FILE [--fmus DIR]`: a directory with a
/// `SystemStructure.ssd` is packed as it is (FMUs its components name under
/// `resources/` and the directory lacks are taken from `fmus`); any other
/// description (TOML, an `.ssp`) is read with `overrides` and exported.
pub fn command(
    system: &Path,
    out: &Path,
    fmus: Option<&Path>,
    overrides: &Overrides,
) -> Result<(), String> {
    if system.join("SystemStructure.ssd").is_file() {
        return pack_sources(system, fmus, out);
    }
    let system = crate::load::load(system, overrides).map_err(|e| e.to_string())?;
    export(&system, out)
}

/// Writes `system` as the SSP archive `out`; the system is validated first.
pub fn export(system: &System, out: &Path) -> Result<(), String> {
    archive::pack(&entries(system, "SystemStructure.ssd")?, out)
}

/// `agvsim export-ssp SYSTEM --source-dir DIR [--ssd NAME]`: writes the
/// SSD (as `ssd`) and the `.ssv` files of `system` into `dir`, without the
/// FMUs, as an SSP source directory that [`pack_sources`] packs.
pub fn write_sources(system: &System, dir: &Path, ssd: &str) -> Result<(), String> {
    for entry in entries(system, ssd)? {
        if let Entry::Text(name, text) = entry {
            let path = dir.join(name);
            if let Some(parent) = path.parent() {
                std::fs::create_dir_all(parent)
                    .map_err(|e| format!("{}: {e}", parent.display()))?;
            }
            std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
        }
    }
    Ok(())
}

/// The files of the archive of `system`, its SSD named `ssd`.
fn entries(system: &System, ssd_name: &str) -> Result<Vec<Entry>, String> {
    let plan = validate::plan(system).map_err(|e| e.to_string())?;
    let shared_source = system.shared.as_ref().map(|set| {
        let stem = set.file.file_stem().map_or("shared".into(), |s| s.to_string_lossy());
        match stem.as_ref() {
            "parameters" => "resources/shared.ssv".to_owned(),
            stem => format!("resources/{stem}.ssv"),
        }
    });
    let shared_names: Vec<&str> =
        system.shared.iter().flat_map(|s| &s.values).map(|v| v.name.as_str()).collect();
    let mut resources: BTreeMap<PathBuf, String> = BTreeMap::new();
    let mut unit_list: Vec<units::Unit> = Vec::new();
    let mut parameters = Element::new("ssv:Parameters");
    let mut elements = Element::new("ssd:Elements");
    for (i, c) in system.components.iter().enumerate() {
        let md = plan.description(i);
        let used = |v: &ScalarVariable| {
            system.connections.iter().any(|k| k.to.component == c.name && k.to.variable == v.name)
                || plan.components[i].settings.iter().any(|(r, _)| r.vr == v.value_reference)
        };
        let mut connectors = Element::new("ssd:Connectors");
        for v in &md.model_variables.variables {
            let kind = match v.causality {
                Causality::Output => "output",
                Causality::Parameter if v.variability != Variability::Constant => "parameter",
                Causality::CalculatedParameter => "calculatedParameter",
                Causality::Input if used(v) => "input",
                _ => continue,
            };
            if let Some(connector) = connector(v, kind, md, &mut unit_list) {
                connectors = connectors.child(connector);
            }
        }
        let mut own = Element::new("ssv:Parameters");
        for (r, value) in &plan.components[i].settings {
            if plan.components[i].shared.contains(r) {
                continue;
            }
            let name = plan.name_of(*r);
            let variable = &name[c.name.len() + 1..];
            if shared_names.contains(&variable) {
                own = own.child(parameter(variable, value));
            } else {
                parameters = parameters.child(parameter(&name, value));
            }
        }
        let resource = resource_name(&mut resources, &c.fmu);
        let mut component = Element::new("ssd:Component")
            .with("name", &c.name)
            .with("type", "application/x-fmu-sharedlibrary")
            .with("source", &resource)
            .child(connectors);
        let binds = shared_names.iter().any(|n| md.variable(n).is_some_and(validate::is_parameter));
        if let (Some(source), true) = (&shared_source, binds) {
            let mut bindings = Element::new("ssd:ParameterBindings")
                .child(Element::new("ssd:ParameterBinding").with("source", source));
            if !own.children.is_empty() {
                let set = parameter_set(&c.name, own);
                bindings = bindings.child(
                    Element::new("ssd:ParameterBinding")
                        .child(Element::new("ssd:ParameterValues").child(set)),
                );
            }
            component = component.child(bindings);
        }
        elements = elements.child(component);
    }

    let mut connections = Element::new("ssd:Connections");
    for (k, link) in system.connections.iter().zip(&plan.links) {
        let unit_of = |v: crate::plan::VarRef| {
            let md = plan.description(v.component);
            md.model_variables
                .variables
                .iter()
                .find(|s| s.value_reference == v.vr && s.kind() == Some(v.kind))
                .and_then(|s| s.real.as_ref()?.unit.clone())
        };
        let mut e = Element::new("ssd:Connection")
            .with("startElement", &k.from.component)
            .with("startConnector", &k.from.variable)
            .with("endElement", &k.to.component)
            .with("endConnector", &k.to.variable);
        if unit_of(link.from) != unit_of(link.to) {
            e = e.with("suppressUnitConversion", "true");
        }
        if k.factor != 1.0 || k.offset != 0.0 {
            e = e.child(
                Element::new("ssc:LinearTransformation")
                    .with("factor", k.factor)
                    .with("offset", k.offset),
            );
        }
        connections = connections.child(e);
    }

    let mut entries = Vec::new();
    let mut root_system = Element::new("ssd:System").with("name", "root");
    if let (Some(set), Some(source)) = (&system.shared, &shared_source) {
        let values = set
            .values
            .iter()
            .fold(Element::new("ssv:Parameters"), |p, v| p.child(parameter(&v.name, &v.value)));
        let stem = &source["resources/".len()..source.len() - ".ssv".len()];
        entries.push(Entry::Text(source.clone(), parameter_set(stem, values).to_document()));
    }
    if !parameters.children.is_empty() {
        let set = parameter_set("parameters", parameters);
        entries.push(Entry::Text("resources/parameters.ssv".into(), set.to_document()));
        root_system = root_system.child(Element::new("ssd:ParameterBindings").child(
            Element::new("ssd:ParameterBinding").with("source", "resources/parameters.ssv"),
        ));
    }
    root_system = root_system.child(elements);
    if !connections.children.is_empty() {
        root_system = root_system.child(connections);
    }
    let name = system.source.file_stem().map_or("system".into(), |s| s.to_string_lossy());
    let mut ssd = Element::new("ssd:SystemStructureDescription")
        .with("xmlns:ssd", SSD)
        .with("xmlns:ssc", SSC)
        .with("version", "1.0")
        .with("name", name)
        .child(root_system);
    if !unit_list.is_empty() {
        ssd = ssd.child(
            unit_list
                .iter()
                .fold(Element::new("ssd:Units"), |u, unit| u.child(units::element(unit))),
        );
    }
    ssd = ssd
        .child(
            Element::new("ssd:DefaultExperiment")
                .with("startTime", system.experiment.start)
                .with("stopTime", system.experiment.stop),
        )
        .child(
            Element::new("ssd:Annotations")
                .child(settings::annotation(system, shared_source.as_deref())),
        );
    entries.insert(0, Entry::Text(ssd_name.into(), ssd.to_document()));
    for (fmu, name) in resources {
        entries.push(Entry::File(name, fmu));
    }
    Ok(entries)
}

/// An `ssv:ParameterSet` named `name` of the `ssv:Parameters` `values`.
fn parameter_set(name: &str, values: Element) -> Element {
    Element::new("ssv:ParameterSet")
        .with("xmlns:ssv", SSV)
        .with("xmlns:ssc", SSC)
        .with("version", "1.0")
        .with("name", name)
        .child(values)
}

/// The connector of `v`, with its type and (when its FMU defines it) unit.
fn connector(
    v: &ScalarVariable,
    kind: &str,
    md: &ModelDescription,
    unit_list: &mut Vec<units::Unit>,
) -> Option<Element> {
    let typed = match v.kind()? {
        VariableType::Real => {
            let mut real = Element::new("ssc:Real");
            let defined =
                v.real.as_ref().and_then(|r| r.unit.as_ref()).and_then(|u| {
                    md.unit_definitions.as_ref()?.units.iter().find(|d| &d.name == u)
                });
            if let Some(unit) = defined {
                real = real.with("unit", &unit.name);
                if !unit_list.iter().any(|u| u.name == unit.name) {
                    unit_list.push(unit.clone());
                }
            }
            real
        }
        VariableType::Integer => Element::new("ssc:Integer"),
        VariableType::Boolean => Element::new("ssc:Boolean"),
        VariableType::String => Element::new("ssc:String"),
        // SSC Enumeration connectors need the enumeration's name; an
        // Integer connector carries the same value.
        VariableType::Enumeration => Element::new("ssc:Integer"),
    };
    Some(Element::new("ssd:Connector").with("name", &v.name).with("kind", kind).child(typed))
}

/// The `ssv:Parameter` giving `value` to `name` (`component.variable`).
fn parameter(name: &str, value: &Value) -> Element {
    let typed = match value {
        Value::Real(x) => Element::new("ssv:Real").with("value", x),
        Value::Integer(i) => Element::new("ssv:Integer").with("value", i),
        Value::Boolean(b) => Element::new("ssv:Boolean").with("value", b),
        Value::String(s) => Element::new("ssv:String").with("value", s),
    };
    Element::new("ssv:Parameter").with("name", name).child(typed)
}

/// `resources/<file name>` for the FMU at `fmu`, made unique.
fn resource_name(resources: &mut BTreeMap<PathBuf, String>, fmu: &Path) -> String {
    if let Some(name) = resources.get(fmu) {
        return name.clone();
    }
    let stem = fmu.file_stem().map_or("component".into(), |s| s.to_string_lossy());
    let mut name = format!("resources/{stem}.fmu");
    let mut n = 2;
    while resources.values().any(|v| *v == name) {
        name = format!("resources/{stem}-{n}.fmu");
        n += 1;
    }
    resources.insert(fmu.to_owned(), name.clone());
    name
}

/// Packs the SSP source directory `dir` into `out`, adding the FMUs its
/// components name under `resources/` from `fmus` when `dir` lacks them.
pub fn pack_sources(dir: &Path, fmus: Option<&Path>, out: &Path) -> Result<(), String> {
    let ssd = dir.join("SystemStructure.ssd");
    let text = std::fs::read_to_string(&ssd).map_err(|e| format!("{}: {e}", ssd.display()))?;
    let root = xml::parse(&text, &ssd).map_err(|e| e.to_string())?;
    let mut entries = Vec::new();
    for file in files_under(dir, Path::new(""))? {
        entries.push(Entry::File(file.to_string_lossy().replace('\\', "/"), dir.join(&file)));
    }
    let mut sources = Vec::new();
    component_sources(&root, &mut sources);
    for source in sources {
        let relative = source.strip_prefix("./").unwrap_or(&source).to_owned();
        if dir.join(&relative).exists()
            || entries.iter().any(|e| matches!(e, Entry::File(n, _) if *n == relative))
        {
            continue;
        }
        let file = Path::new(&relative).file_name().map(PathBuf::from).unwrap_or_default();
        let found = fmus.map(|d| d.join(&file)).filter(|p| p.is_file()).ok_or_else(|| {
            format!(
                "{}: component source '{relative}' is not in {} (give the built FMUs with --fmus DIR)",
                ssd.display(),
                dir.display()
            )
        })?;
        entries.push(Entry::File(relative, found));
    }
    archive::pack(&entries, out)
}

/// The files below `dir`, relative to it (`prefix` is the path so far).
fn files_under(dir: &Path, prefix: &Path) -> Result<Vec<PathBuf>, String> {
    let mut files = Vec::new();
    let here = dir.join(prefix);
    let mut listing: Vec<_> = std::fs::read_dir(&here)
        .map_err(|e| format!("{}: {e}", here.display()))?
        .filter_map(Result::ok)
        .collect();
    listing.sort_by_key(|e| e.file_name());
    for entry in listing {
        let relative = prefix.join(entry.file_name());
        if entry.path().is_dir() {
            files.extend(files_under(dir, &relative)?);
        } else {
            files.push(relative);
        }
    }
    Ok(files)
}

/// The `source` of every Component, in nested systems too.
fn component_sources(e: &Element, out: &mut Vec<String>) {
    for c in &e.children {
        if c.local_name() == "Component" {
            out.extend(c.attribute("source").map(str::to_owned));
        }
        component_sources(c, out);
    }
}

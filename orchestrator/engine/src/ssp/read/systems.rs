//! The walk through the SSD's systems: each system's elements (FMU
//! components, Co-Simulation only, and nested systems, flattened to `s/c`),
//! the connectors of systems and components with their types and units, and
//! where each element's connections and bindings are collected.

use super::{join, Connector, Flat};
use crate::ssp::xml::Element;
use crate::system::*;

const FMU: &str = "application/x-fmu-sharedlibrary";

impl Flat<'_> {
    /// Collects the system `s` at `path`, `depth` levels down.
    pub(super) fn system(
        &mut self,
        s: &Element,
        path: &str,
        depth: i64,
    ) -> Result<(), SystemError> {
        self.systems.push(path.to_owned());
        self.connectors_of(s, path)?;
        self.bindings_of(s, path, -depth)?;
        let elements = s.first("Elements").map(|e| e.children.as_slice()).unwrap_or_default();
        for (i, e) in elements.iter().enumerate() {
            let name = self.name(e)?;
            if let Some(first) = elements[..i].iter().find(|f| f.attribute("name") == Some(name)) {
                return Err(SystemError::at(
                    &self.at(e),
                    format!(
                        "element name '{name}' is used twice in system '{}' (first at line {}): element names in a system must be unique",
                        s.attribute("name").unwrap_or(path),
                        first.line
                    ),
                ));
            }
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
        let (fmu, _) = self.files.locate(source, &at)?;
        self.connectors_of(e, path)?;
        // Component bindings come after every system's: rank 1.
        self.bindings_of(e, path, 1)?;
        self.components.push(Component {
            name: path.to_owned(),
            fmu,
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
}

//! The parameter bindings: collected from each system and component, the
//! names they use resolved to a component's connector, and applied as the
//! components' settings.
//!
//! Bindings are applied in increasing priority: inner systems, outer
//! systems, then the components' own (which the standard puts after all
//! of the system's), each element's in the order written. Bindings of the
//! `.ssv` that agvsim's annotation names as the shared parameter set are
//! not applied as bindings: that set becomes the system's shared set,
//! which validation binds by name below every other value
//! ([`crate::ssp::write`]).

use super::{join, Flat};
use crate::ssp::parameters;
use crate::ssp::units;
use crate::ssp::xml::Element;
use crate::system::*;

impl Flat<'_> {
    pub(super) fn bindings_of(
        &mut self,
        e: &Element,
        path: &str,
        rank: i64,
    ) -> Result<(), SystemError> {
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

    /// The connector `name` means in a binding of the element at `path`:
    /// a component's connector, or `element.connector` below a system.
    pub(super) fn names(&self, path: &str, name: &str) -> Option<(String, String)> {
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
    pub(super) fn apply_bindings(&mut self) -> Result<(), SystemError> {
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

//! The connections: each `Connection` is one hop of the graph with the
//! conversion from its start's value to its end's, and each hop that ends at
//! a component is traced back through system connectors to the output that
//! drives it.
//!
//! On each connection the value is first converted from the start
//! connector's unit to the end connector's (unless `suppressUnitConversion`),
//! then the LinearTransformation applies, as the standard orders them.
//! Units are the connectors' (`ssc:Real unit=`), defined in the SSD's
//! `Units`; a connection with a unit at one end only is not converted.

use super::{join, Connector, Flat, Hop};
use crate::ssp::parameters::{self, Bound};
use crate::ssp::units;
use crate::ssp::xml::Element;
use crate::system::*;

impl Flat<'_> {
    /// A `Connection` of the system at `path`: one hop of the graph.
    pub(super) fn connection(&mut self, c: &Element, path: &str) -> Result<(), SystemError> {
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

    /// The connections between components, each traced from the component
    /// it ends at back to the output that drives it; values of system
    /// connectors reached instead become bound values of the component.
    pub(super) fn trace(&mut self) -> Result<Vec<Connection>, SystemError> {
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
}

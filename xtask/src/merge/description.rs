//! Two `modelDescription.xml` compared as parsed trees, not as bytes.
//!
//! Compared: every element in document order, its attributes as a set
//! (values after entity expansion and XML's attribute normalisation) and
//! its non-blank text (trimmed). Left out: the root's `generationTool` and
//! `generationDateAndTime` (what one build on one machine stamps), comments,
//! processing instructions, the XML declaration and layout (indentation,
//! attribute order, quotes). So the GUID, every variable with its type,
//! start, unit and range, the unit definitions, the model structure and
//! the capabilities must all be equal.
use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};
use std::collections::BTreeMap;

/// The root attributes that may differ between builds of one unit.
const IGNORED_ROOT_ATTRIBUTES: &[&str] = &["generationTool", "generationDateAndTime"];

#[derive(Debug)]
pub struct Element {
    name: String,
    attributes: BTreeMap<String, String>,
    text: String,
    children: Vec<Element>,
}

impl Element {
    pub fn attribute(&self, name: &str) -> Option<&str> {
        self.attributes.get(name).map(String::as_str)
    }

    pub fn child(&self, name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.name == name)
    }
}

/// The element tree of `xml`.
pub fn parse(xml: &str) -> Result<Element, String> {
    let mut reader = Reader::from_str(xml);
    let mut open: Vec<Element> = Vec::new();
    let mut root = None;
    loop {
        let event = reader.read_event();
        let at = |e: &dyn std::fmt::Display| format!("at byte {}: {e}", reader.error_position());
        let event = event.map_err(|e| at(&e))?;
        let closed = match event {
            Event::Start(e) => {
                open.push(element(&e).map_err(|e| at(&e))?);
                None
            }
            Event::Empty(e) => Some(element(&e).map_err(|e| at(&e))?),
            Event::End(_) => open.pop(),
            Event::Text(t) => {
                append(&mut open, &t.xml10_content());
                None
            }
            Event::CData(c) => {
                append(&mut open, &c);
                None
            }
            // An entity in text is compared as written.
            Event::GeneralRef(r) => {
                append(&mut open, &format!("&{};", &*r));
                None
            }
            Event::Eof => break,
            _ => None,
        };
        if let Some(element) = closed {
            match open.last_mut() {
                Some(parent) => parent.children.push(element),
                None if root.is_none() => root = Some(element),
                None => return Err(format!("a second root element <{}>", element.name)),
            }
        }
    }
    if let Some(unclosed) = open.last() {
        return Err(format!("<{}> is not closed", unclosed.name));
    }
    root.ok_or_else(|| "no root element".to_owned())
}

/// Adds `text` to the innermost open element (text outside the root is
/// only whitespace, which does not count).
fn append(open: &mut [Element], text: &str) {
    if let Some(top) = open.last_mut() {
        top.text.push_str(text);
    }
}

fn element(start: &BytesStart) -> Result<Element, quick_xml::Error> {
    let mut attributes = BTreeMap::new();
    for attribute in start.attributes() {
        let attribute = attribute?;
        let value = attribute.normalized_value(XmlVersion::Implicit1_0)?.into_owned();
        attributes.insert(attribute.key.as_ref().to_owned(), value);
    }
    Ok(Element {
        name: start.name().as_ref().to_owned(),
        attributes,
        text: String::new(),
        children: Vec::new(),
    })
}

/// The first difference of `b` from `a`, as `path: what`, with `names` the
/// two sides' names in the message; `None` if they are equal as above.
pub fn difference(a: &Element, b: &Element, names: (&str, &str)) -> Option<String> {
    diff(a, b, &a.name, true, names)
}

fn diff(a: &Element, b: &Element, path: &str, root: bool, names: (&str, &str)) -> Option<String> {
    let (na, nb) = names;
    if a.name != b.name {
        return Some(format!("{path}: <{}> in {na}, <{}> in {nb}", a.name, b.name));
    }
    let keys = a.attributes.keys().chain(b.attributes.keys());
    for key in keys.filter(|k| !(root && IGNORED_ROOT_ATTRIBUTES.contains(&k.as_str()))) {
        let (va, vb) = (a.attributes.get(key), b.attributes.get(key));
        if va != vb {
            let show = |v: Option<&String>| v.map_or_else(|| "absent".into(), |v| format!("{v:?}"));
            return Some(format!("{path}: {key} is {} in {na}, {} in {nb}", show(va), show(vb)));
        }
    }
    if a.text.trim() != b.text.trim() {
        return Some(format!(
            "{path}: text {:?} in {na}, {:?} in {nb}",
            a.text.trim(),
            b.text.trim()
        ));
    }
    for (i, (ca, cb)) in a.children.iter().zip(&b.children).enumerate() {
        let child = format!("{path}/{}", label(a, i));
        if let Some(d) = diff(ca, cb, &child, false, names) {
            return Some(d);
        }
    }
    let (la, lb) = (a.children.len(), b.children.len());
    if la != lb {
        let (longer, side) = if la > lb { (a, na) } else { (b, nb) };
        let extra = label(longer, la.min(lb));
        return Some(format!(
            "{path}: {la} child elements in {na}, {lb} in {nb} ({extra} only in {side})"
        ));
    }
    None
}

/// How the `i`-th child of `parent` is named in a message: by its `name`
/// attribute where it has one (`ScalarVariable[name="k"]`), else by its
/// place among its like-named siblings (`Unknown[2]`, from 1).
fn label(parent: &Element, i: usize) -> String {
    let child = &parent.children[i];
    match child.attribute("name") {
        Some(name) => format!("{}[name={name:?}]", child.name),
        None => {
            let place = parent.children[..i].iter().filter(|c| c.name == child.name).count() + 1;
            format!("{}[{place}]", child.name)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Gain" guid="{1}" generationTool="agvsim 0.1.0">
  <CoSimulation modelIdentifier="Gain"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="k" valueReference="1" causality="parameter"><Real start="2" unit="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/><Unknown index="2"/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    fn compare(b: &str) -> Option<String> {
        difference(&parse(XML).unwrap(), &parse(b).unwrap(), ("A", "B"))
    }

    #[test]
    fn layout_tool_and_date_do_not_count() {
        let b = XML
            .replace(
                r#"generationTool="agvsim 0.1.0">"#,
                "\n generationDateAndTime='2026-01-01T00:00:00Z'>",
            )
            .replace(r#"<Real start="2" unit="1"/>"#, "<Real unit='1'  start='2' ></Real>")
            .replace("  <", "\t<")
            .replace("<?xml version=\"1.0\" encoding=\"UTF-8\"?>", "<!-- built elsewhere -->");
        assert_eq!(compare(&b), None);
    }

    #[test]
    fn each_difference_is_named_with_its_place() {
        let cases = [
            (
                r#"guid="{1}""#,
                r#"guid="{2}""#,
                r#"fmiModelDescription: guid is "{1}" in A, "{2}" in B"#,
            ),
            (
                r#"<Real start="2" unit="1"/>"#,
                r#"<Real start="3" unit="1"/>"#,
                r#"fmiModelDescription/ModelVariables[1]/ScalarVariable[name="k"]/Real[1]: start is "2" in A, "3" in B"#,
            ),
            (
                r#"unit="1"/>"#,
                r#"/>"#,
                r#"ScalarVariable[name="k"]/Real[1]: unit is "1" in A, absent in B"#,
            ),
            (
                r#"name="k" valueReference="1""#,
                r#"name="K" valueReference="1""#,
                r#"ModelVariables[1]/ScalarVariable[name="k"]: name is "k" in A, "K" in B"#,
            ),
            (
                r#"<Unknown index="2"/>"#,
                "",
                r#"Outputs[1]: 2 child elements in A, 1 in B (Unknown[2] only in A)"#,
            ),
            (
                "<CoSimulation",
                "<ModelExchange",
                "CoSimulation[1]: <CoSimulation> in A, <ModelExchange> in B",
            ),
        ];
        for (from, to, expected) in cases {
            let b = XML.replacen(from, to, 1);
            let d = compare(&b).unwrap_or_else(|| panic!("{from} -> {to}: no difference"));
            assert!(d.ends_with(expected), "{from} -> {to}: {d}");
        }
    }

    #[test]
    fn broken_xml_is_refused_with_the_place() {
        let e = parse("<a><b></a>").unwrap_err();
        assert!(e.contains("at byte"), "{e}");
        assert!(parse("<a>").unwrap_err().contains("<a> is not closed"));
        assert!(parse("<a/><b/>").unwrap_err().contains("a second root element <b>"));
    }
}

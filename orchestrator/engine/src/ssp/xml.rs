//! A small XML element tree that remembers the line of every element, read
//! and written with quick-xml.
//!
//! Why not serde, as the FMI schema (`fmi2::schema`) is read: SSP errors
//! must name the file and the line of the element at fault, and quick-xml's
//! serde layer does not hand out positions. The event reader does (byte
//! offsets, turned into lines as `system_toml` turns TOML spans into lines),
//! so the SSP files are read into this tree and walked by hand. Elements are
//! matched by their local name (the part after the namespace prefix), the
//! tolerant reading the FMI layer also practises.
use crate::system::{Location, SystemError};
use quick_xml::events::{BytesStart, Event};
use std::fmt::Write;
use std::path::Path;

/// An element: its qualified name as written, attributes, child elements
/// (text content is dropped: SSP puts everything in attributes) and line.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Element {
    pub name: String,
    pub attributes: Vec<(String, String)>,
    pub children: Vec<Element>,
    /// 1-based line of the start tag (0 for elements built to be written).
    pub line: usize,
}

impl Element {
    /// An element to be written.
    pub fn new(name: &str) -> Self {
        Self { name: name.to_owned(), ..Self::default() }
    }

    /// Builder: with the attribute `key = value`.
    pub fn with(mut self, key: &str, value: impl ToString) -> Self {
        self.attributes.push((key.to_owned(), value.to_string()));
        self
    }

    /// Builder: with the child `child`.
    pub fn child(mut self, child: Element) -> Self {
        self.children.push(child);
        self
    }

    /// The name without its namespace prefix.
    pub fn local_name(&self) -> &str {
        self.name.rsplit(':').next().unwrap_or(&self.name)
    }

    pub fn attribute(&self, key: &str) -> Option<&str> {
        self.attributes.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
    }

    /// The children of local name `name`.
    pub fn children_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Element> {
        self.children.iter().filter(move |c| c.local_name() == name)
    }

    /// The first child of local name `name`.
    pub fn first(&self, name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.local_name() == name)
    }

    /// The children of the first child `name`, each of local name `item`
    /// (as in `<Connectors><Connector/>…</Connectors>`).
    pub fn list<'a>(&'a self, name: &str, item: &'a str) -> impl Iterator<Item = &'a Element> {
        self.first(name).into_iter().flat_map(move |l| l.children_named(item))
    }

    /// Writes the element (indented, with an XML declaration) as text.
    pub fn to_document(&self) -> String {
        let mut text = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        self.write(&mut text, 0);
        text
    }

    fn write(&self, out: &mut String, depth: usize) {
        let indent = "  ".repeat(depth);
        let _ = write!(out, "{indent}<{}", self.name);
        for (k, v) in &self.attributes {
            let _ = write!(out, " {k}=\"{}\"", quick_xml::escape::escape(v.as_str()));
        }
        if self.children.is_empty() {
            out.push_str("/>\n");
            return;
        }
        out.push_str(">\n");
        for c in &self.children {
            c.write(out, depth + 1);
        }
        let _ = writeln!(out, "{indent}</{}>", self.name);
    }
}

/// Where `file`'s byte offsets fall in lines.
pub struct Lines {
    starts: Vec<usize>,
}

impl Lines {
    pub fn of(text: &str) -> Self {
        let starts = std::iter::once(0)
            .chain(text.bytes().enumerate().filter(|(_, b)| *b == b'\n').map(|(i, _)| i + 1))
            .collect();
        Self { starts }
    }

    /// The 1-based line of byte `offset`.
    pub fn line(&self, offset: usize) -> usize {
        self.starts.partition_point(|&s| s <= offset)
    }
}

/// Parses `text`, the XML file `file`, into its root element.
pub fn parse(text: &str, file: &Path) -> Result<Element, SystemError> {
    let lines = Lines::of(text);
    let at = |offset: u64| Location { file: file.to_owned(), line: lines.line(offset as usize) };
    let mut reader = quick_xml::Reader::from_str(text);
    // Open elements, innermost last; the root is completed when it closes.
    let mut open: Vec<Element> = Vec::new();
    loop {
        let before = reader.buffer_position();
        let event = reader
            .read_event()
            .map_err(|e| SystemError::at(&at(reader.error_position()), format!("XML: {e}")))?;
        match event {
            Event::Start(tag) => open.push(element(&tag, &at(before))?),
            Event::Empty(tag) => {
                let e = element(&tag, &at(before))?;
                match open.last_mut() {
                    Some(parent) => parent.children.push(e),
                    None => return Ok(e),
                }
            }
            Event::End(_) => {
                let done = open.pop().expect("quick-xml checks that end tags match");
                match open.last_mut() {
                    Some(parent) => parent.children.push(done),
                    None => return Ok(done),
                }
            }
            Event::Eof => {
                return Err(SystemError::at(&at(before), "XML: the document has no root element"))
            }
            _ => {}
        }
    }
}

fn element(tag: &BytesStart, at: &Location) -> Result<Element, SystemError> {
    let name = AsRef::<str>::as_ref(&tag.name()).to_owned();
    let mut attributes = Vec::new();
    for a in tag.attributes() {
        let a = a.map_err(|e| SystemError::at(at, format!("XML: <{name}>: {e}")))?;
        let value = a
            .normalized_value(quick_xml::XmlVersion::Implicit1_0)
            .map_err(|e| SystemError::at(at, format!("XML: <{name}>: {e}")))?;
        attributes.push((AsRef::<str>::as_ref(&a.key).to_owned(), value.into_owned()));
    }
    Ok(Element { name, attributes, children: Vec::new(), line: at.line })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn elements_keep_their_lines_and_round_trip_through_text() {
        let text = "<?xml version=\"1.0\"?>\n<a:Root x=\"1 &amp; 2\">\n  <a:Item n=\"p\"/>\n\n  <b:Item\n     n=\"q\"><c/></b:Item>\n</a:Root>\n";
        let root = parse(text, Path::new("f.xml")).unwrap();
        assert_eq!((root.local_name(), root.attribute("x"), root.line), ("Root", Some("1 & 2"), 2));
        let items: Vec<(Option<&str>, usize)> =
            root.children_named("Item").map(|i| (i.attribute("n"), i.line)).collect();
        assert_eq!(items, [(Some("p"), 3), (Some("q"), 5)]);
        let again = parse(&root.to_document(), Path::new("g.xml")).unwrap();
        assert_eq!(again.children[1].children[0].name, "c");
        assert_eq!(again.attribute("x"), Some("1 & 2"));
    }

    #[test]
    fn malformed_xml_is_reported_with_its_line() {
        let e = parse("<a>\n<b>\n</a>\n", Path::new("f.xml")).unwrap_err();
        assert!(e.to_string().starts_with("f.xml:3: XML:"), "{e}");
    }
}

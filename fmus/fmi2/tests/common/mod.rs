//! Model descriptions and archives the importer tests build by hand.
#![allow(dead_code)] // each test uses its part
use std::io::Write;
use std::path::{Path, PathBuf};

/// A small FMI 2.0 Co-Simulation description with `modelIdentifier` `id`
/// and the `ScalarVariable` elements `variables`.
pub fn description(id: &str, variables: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{{0}}">
  <CoSimulation modelIdentifier="{id}"/>
  <ModelVariables>
{variables}
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>
"#
    )
}

/// Writes a zip at `dir/name` holding `entries` (name, bytes), deflated.
pub fn zip(dir: &Path, name: &str, entries: &[(&str, &[u8])]) -> PathBuf {
    let path = dir.join(name);
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .large_file(true);
    for (entry, bytes) in entries {
        zip.start_file(*entry, options).unwrap();
        zip.write_all(bytes).unwrap();
    }
    zip.finish().unwrap();
    path
}

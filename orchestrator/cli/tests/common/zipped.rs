//! Archives the tests build: an FMU repackaged with an edited model
//! description, and zips of given files and links (`.ssp` archives).
use std::io::{Read, Write};
use std::path::Path;

fn options() -> zip::write::SimpleFileOptions {
    zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated)
}

/// Copies the `.fmu` at `from` to `to` with its modelDescription.xml
/// passed through `edit` (which must change it).
pub fn repackage(from: &str, to: &Path, edit: impl Fn(&str) -> String) {
    let mut archive = zip::ZipArchive::new(std::fs::File::open(from).unwrap()).unwrap();
    let mut out = zip::ZipWriter::new(std::fs::File::create(to).unwrap());
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).unwrap();
        let name = entry.name().unwrap().into_owned();
        if entry.is_dir() {
            out.add_directory(name, options()).unwrap();
            continue;
        }
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).unwrap();
        if name == "modelDescription.xml" {
            let text = edit(std::str::from_utf8(&bytes).unwrap());
            assert_ne!(text.as_bytes(), bytes.as_slice(), "the edit changed nothing");
            bytes = text.into_bytes();
        }
        out.start_file(name, options()).unwrap();
        out.write_all(&bytes).unwrap();
    }
    out.finish().unwrap();
}

/// Writes the zip `to` of `files` (name, bytes) and symbolic `links`
/// (name, target).
pub fn zip(to: &Path, files: &[(&str, &[u8])], links: &[(&str, &str)]) {
    let mut out = zip::ZipWriter::new(std::fs::File::create(to).unwrap());
    for (name, bytes) in files {
        out.start_file(*name, options()).unwrap();
        out.write_all(bytes).unwrap();
    }
    for (name, target) in links {
        out.add_symlink(*name, *target, options()).unwrap();
    }
    out.finish().unwrap();
}

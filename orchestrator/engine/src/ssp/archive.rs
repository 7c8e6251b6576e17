//! The `.ssp` archive: a zip with `SystemStructure.ssd` at its root and the
//! FMUs, parameter sets and mappings it names (under `resources/`).
//!
//! An archive is read by unpacking it once per content into the cache the
//! FMI layer keeps FMUs in ([`fmi2::import::unpack_cached`] under
//! [`fmi2::import::cache_root`]`/ssp`, keyed by the SHA-256 of the
//! archive): the system's components
//! then point at FMU files that outlive the read, as the masters need.
use std::io::Write;
use std::path::{Path, PathBuf};

/// Unpacks the `.ssp` at `path` into the cache (once per content) and
/// returns its directory.
pub fn unpack(path: &Path) -> Result<PathBuf, String> {
    fmi2::import::unpack_cached(path, &fmi2::import::cache_root().join("ssp"))
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// What goes into an archive: a name inside it and where its bytes are.
pub enum Entry {
    Text(String, String),
    File(String, PathBuf),
}

/// Writes `entries` as the zip `out` (FMUs, already compressed, are stored).
pub fn pack(entries: &[Entry], out: &Path) -> Result<(), String> {
    let at = |e: &dyn std::fmt::Display| format!("{}: {e}", out.display());
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| at(&e))?;
    }
    let file = std::fs::File::create(out).map_err(|e| at(&e))?;
    let mut zip = zip::ZipWriter::new(std::io::BufWriter::new(file));
    let deflated = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let stored =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    for entry in entries {
        match entry {
            Entry::Text(name, text) => {
                zip.start_file(name.as_str(), deflated).map_err(|e| at(&e))?;
                zip.write_all(text.as_bytes()).map_err(|e| at(&e))?;
            }
            Entry::File(name, path) => {
                let mut source = std::fs::File::open(path)
                    .map_err(|e| at(&format!("{}: {e}", path.display())))?;
                zip.start_file(name.as_str(), stored).map_err(|e| at(&e))?;
                std::io::copy(&mut source, &mut zip).map_err(|e| at(&e))?;
            }
        }
    }
    zip.finish().map_err(|e| at(&e))?;
    Ok(())
}

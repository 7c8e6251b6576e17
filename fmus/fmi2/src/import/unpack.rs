//! The FMU cache: archives unpacked once per content.
use std::path::Path;

/// Where unpacked FMUs are kept: `$AGVSIM_CACHE`, else
/// `$XDG_CACHE_HOME/agvsim/fmus`, else `~/.cache/agvsim/fmus`.
pub fn cache_root() -> std::path::PathBuf {
    let var = |name| std::env::var_os(name).filter(|v| !v.is_empty()).map(std::path::PathBuf::from);
    var("AGVSIM_CACHE")
        .or_else(|| var("XDG_CACHE_HOME").map(|d| d.join("agvsim").join("fmus")))
        .or_else(|| var("HOME").map(|d| d.join(".cache").join("agvsim").join("fmus")))
        .unwrap_or_else(|| std::env::temp_dir().join("agvsim-fmus"))
}

/// Reads the model description of the `.fmu` at `path` (unpacking it into
/// Unpacks the archive at `path` into the FMU cache (once per content) and
/// returns its directory.
pub(super) fn unpack(path: &Path) -> Result<std::path::PathBuf, String> {
    unpack_cached(path, &cache_root())
}

/// Unpacks the zip archive at `path` into `root/<SHA-256 of its bytes>`
/// once per content and returns that directory (FMUs here, SSP archives in
/// the orchestrator). The file is streamed, never held in memory whole, and
/// each unpack is renamed into place in one step, so concurrent runs never
/// see a half-written directory.
pub fn unpack_cached(path: &Path, root: &Path) -> Result<std::path::PathBuf, String> {
    use sha2::Digest;
    let mut file = std::fs::File::open(path).map_err(|e| e.to_string())?;
    let mut hasher = sha2::Sha256::new();
    std::io::copy(&mut file, &mut hasher).map_err(|e| e.to_string())?;
    let hash = hasher.finalize();
    let dir = root.join(hash.iter().map(|b| format!("{b:02x}")).collect::<String>());
    if dir.exists() {
        return Ok(dir);
    }
    std::fs::create_dir_all(root).map_err(|e| format!("cache {}: {e}", root.display()))?;
    let partial = tempfile::Builder::new()
        .prefix(".unpacking-")
        .tempdir_in(root)
        .map_err(|e| format!("cache {}: {e}", root.display()))?;
    let mut archive = zip::ZipArchive::new(std::io::BufReader::new(file))
        .map_err(|e| format!("not a zip archive ({e})"))?;
    archive.extract(partial.path()).map_err(|e| format!("cannot unzip ({e})"))?;
    match std::fs::rename(partial.path(), &dir) {
        Ok(()) => Ok(dir),
        // Another run renamed the same content into place first.
        Err(_) if dir.exists() => Ok(dir),
        Err(e) => Err(format!("cache {}: {e}", dir.display())),
    }
}

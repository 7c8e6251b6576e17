//! The FMU cache: archives unpacked once per content, each bounded in size.
//!
//! An archive may unpack to at most [`DEFAULT_UNPACK_LIMIT`] (1 GiB) in
//! all, counted as the bytes actually written (the sizes in the zip headers
//! are the archive's claim, not a fact), so a small archive that inflates
//! without bound (a "zip bomb") stops at the limit instead of filling the
//! disk. 1 GiB is far above any FMU we know (ours are under 1 MB unpacked,
//! large vendor FMUs with resources a few hundred MB) and far below what
//! harms a machine. `AGVSIM_FMU_UNPACK_LIMIT=<bytes>` sets another limit
//! for a process, and [`unpack_cached_with_limit`] takes one per call.
//!
//! An extraction is written into a private `.unpacking-*` directory and
//! renamed into place whole; one that fails (the limit, a bad entry, a
//! full disk) is removed, so the cache only ever holds complete archives.
//! Entries must stay inside the archive: a name that climbs out (`../x`),
//! an absolute name or a symbolic link is refused by name.
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

/// What one archive may unpack to unless told otherwise: 1 GiB.
pub const DEFAULT_UNPACK_LIMIT: u64 = 1 << 30;

/// The environment variable that sets the limit, in bytes.
pub const UNPACK_LIMIT_VARIABLE: &str = "AGVSIM_FMU_UNPACK_LIMIT";

/// Where unpacked FMUs are kept: `$AGVSIM_CACHE`, else
/// `$XDG_CACHE_HOME/agvsim/fmus`, else `~/.cache/agvsim/fmus`.
pub fn cache_root() -> PathBuf {
    let var = |name| std::env::var_os(name).filter(|v| !v.is_empty()).map(PathBuf::from);
    var("AGVSIM_CACHE")
        .or_else(|| var("XDG_CACHE_HOME").map(|d| d.join("agvsim").join("fmus")))
        .or_else(|| var("HOME").map(|d| d.join(".cache").join("agvsim").join("fmus")))
        .unwrap_or_else(|| std::env::temp_dir().join("agvsim-fmus"))
}

/// The limit of this process: `$AGVSIM_FMU_UNPACK_LIMIT` if set, else
/// [`DEFAULT_UNPACK_LIMIT`].
pub fn unpack_limit() -> Result<u64, String> {
    match std::env::var(UNPACK_LIMIT_VARIABLE) {
        Err(std::env::VarError::NotPresent) => Ok(DEFAULT_UNPACK_LIMIT),
        Ok(text) => text
            .trim()
            .parse()
            .map_err(|_| format!("{UNPACK_LIMIT_VARIABLE}={text:?} is not a number of bytes")),
        Err(e) => Err(format!("{UNPACK_LIMIT_VARIABLE}: {e}")),
    }
}

/// Unpacks the archive at `path` into the FMU cache (once per content) and
/// returns its directory.
pub(super) fn unpack(path: &Path) -> Result<PathBuf, String> {
    unpack_cached(path, &cache_root())
}

/// [`unpack_cached_with_limit`] with this process's [`unpack_limit`].
pub fn unpack_cached(path: &Path, root: &Path) -> Result<PathBuf, String> {
    unpack_cached_with_limit(path, root, unpack_limit()?)
}

/// Unpacks the zip archive at `path` into `root/<SHA-256 of its bytes>`
/// once per content and returns that directory (FMUs here, SSP archives in
/// the orchestrator), refusing an archive that unpacks to more than `limit`
/// bytes. The file is streamed, never held in memory whole, and each
/// unpack is renamed into place in one step, so concurrent runs never see a
/// half-written directory.
pub fn unpack_cached_with_limit(path: &Path, root: &Path, limit: u64) -> Result<PathBuf, String> {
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
    // Removed on drop, so every early return below leaves nothing behind.
    let partial = tempfile::Builder::new()
        .prefix(".unpacking-")
        .tempdir_in(root)
        .map_err(|e| format!("cache {}: {e}", root.display()))?;
    let mut archive = zip::ZipArchive::new(std::io::BufReader::new(file))
        .map_err(|e| format!("not a zip archive ({e})"))?;
    extract(&mut archive, partial.path(), limit)?;
    match std::fs::rename(partial.path(), &dir) {
        Ok(()) => Ok(dir),
        // Another run renamed the same content into place first.
        Err(_) if dir.exists() => Ok(dir),
        Err(e) => Err(format!("cache {}: {e}", dir.display())),
    }
}

/// Writes every entry of `archive` under `to`, at most `limit` bytes in all.
fn extract<R: Read + std::io::Seek>(
    archive: &mut zip::ZipArchive<R>,
    to: &Path,
    limit: u64,
) -> Result<(), String> {
    let mut written = 0u64;
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).map_err(|e| format!("cannot unzip ({e})"))?;
        let name = String::from_utf8_lossy(entry.name_raw()).into_owned();
        let refused = |why: &str| format!("zip entry {name:?} refused: {why}");
        let Some(relative) = entry.enclosed_name() else {
            return Err(refused("its path leads outside the archive"));
        };
        if entry.is_symlink() {
            return Err(refused("a symbolic link"));
        }
        let out = to.join(relative);
        let io = |e: std::io::Error| format!("zip entry {name:?}: {e}");
        if entry.is_dir() {
            std::fs::create_dir_all(&out).map_err(io)?;
            continue;
        }
        if let Some(parent) = out.parent() {
            std::fs::create_dir_all(parent).map_err(io)?;
        }
        let mut file = std::fs::File::create(&out).map_err(io)?;
        // One byte more than may still be written tells "too much" apart.
        let room = limit - written;
        let n = std::io::copy(&mut (&mut entry).take(room + 1), &mut file).map_err(io)?;
        if n > room {
            return Err(format!(
                "unpacks to more than the limit of {limit} bytes (at zip entry {name:?}); \
                 raise it with {UNPACK_LIMIT_VARIABLE}=<bytes> if the archive is trusted"
            ));
        }
        written += n;
        file.flush().map_err(io)?;
        #[cfg(unix)]
        if let Some(mode) = entry.unix_mode() {
            use std::os::unix::fs::PermissionsExt;
            // The owner keeps reading and writing what it unpacked.
            let mode = (mode & 0o777) | 0o600;
            std::fs::set_permissions(&out, std::fs::Permissions::from_mode(mode)).map_err(io)?;
        }
    }
    Ok(())
}

/// The text of the entry `name` of the zip archive at `path`, read from
/// the archive alone (nothing is unpacked), at most `limit` bytes.
/// Whether the zip at `path` has an entry `name`, read from its directory.
pub(super) fn has_entry(path: &Path, name: &str) -> Result<bool, String> {
    let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
    let archive = zip::ZipArchive::new(std::io::BufReader::new(file))
        .map_err(|e| format!("not a zip archive ({e})"))?;
    Ok(archive.index_for_name(name).is_some())
}

pub(super) fn read_entry(path: &Path, name: &str, limit: u64) -> Result<String, String> {
    let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
    let mut archive = zip::ZipArchive::new(std::io::BufReader::new(file))
        .map_err(|e| format!("not a zip archive ({e})"))?;
    let entry = archive.by_name(name).map_err(|e| format!("{name}: {e}"))?;
    let mut text = String::new();
    let n = entry.take(limit + 1).read_to_string(&mut text).map_err(|e| format!("{name}: {e}"))?;
    if n as u64 > limit {
        return Err(format!(
            "{name} is larger than the limit of {limit} bytes; \
             raise it with {UNPACK_LIMIT_VARIABLE}=<bytes> if the archive is trusted"
        ));
    }
    Ok(text)
}

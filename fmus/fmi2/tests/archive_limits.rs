//! What one archive may unpack to is bounded, counted in bytes written; an
//! archive over the bound is refused with the limit, the entry and how to
//! raise it, and leaves nothing in the cache. Its description can still be
//! read, straight from the archive. Entries that would land outside the
//! extraction are refused by name.
mod common;
use fmi2::import::{read_model_description, unpack_cached_with_limit};

const MIB: usize = 1 << 20;

/// An archive with a valid description and `resources/zeros.bin` of
/// `zeros` bytes (which deflate to almost nothing).
fn archive(dir: &std::path::Path, zeros: usize) -> (std::path::PathBuf, u64) {
    let md = common::description("Gain", "");
    let zeros = vec![0u8; zeros];
    let path = common::zip(
        dir,
        "Bomb.fmu",
        &[("modelDescription.xml", md.as_bytes()), ("resources/zeros.bin", &zeros)],
    );
    (path, (md.len() + zeros.len()) as u64)
}

fn entries(dir: &std::path::Path) -> Vec<std::ffi::OsString> {
    std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name()).collect()
}

#[test]
fn an_archive_over_the_limit_is_refused_and_leaves_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let (fmu, _) = archive(dir.path(), 16 * MIB);
    assert!(std::fs::metadata(&fmu).unwrap().len() < 100_000, "the test needs a small archive");
    let cache = tempfile::tempdir().unwrap();
    let e = unpack_cached_with_limit(&fmu, cache.path(), MIB as u64).unwrap_err();
    assert!(e.contains("more than the limit of 1048576 bytes"), "{e}");
    assert!(e.contains("\"resources/zeros.bin\""), "{e}");
    assert!(e.contains("AGVSIM_FMU_UNPACK_LIMIT"), "{e}");
    assert_eq!(entries(cache.path()), Vec::<std::ffi::OsString>::new());

    // Its description is read from the archive without unpacking it.
    let md = read_model_description(&fmu).unwrap();
    assert_eq!(md.co_simulation.unwrap().model_identifier, "Gain");
}

#[test]
fn the_limit_is_the_bytes_written_exactly() {
    let dir = tempfile::tempdir().unwrap();
    let (fmu, total) = archive(dir.path(), MIB);
    let cache = tempfile::tempdir().unwrap();
    assert!(unpack_cached_with_limit(&fmu, cache.path(), total - 1).is_err());
    assert_eq!(entries(cache.path()).len(), 0);
    let unpacked = unpack_cached_with_limit(&fmu, cache.path(), total).unwrap();
    assert_eq!(std::fs::metadata(unpacked.join("resources/zeros.bin")).unwrap().len(), MIB as u64);
    assert_eq!(entries(cache.path()), [unpacked.file_name().unwrap()]);
}

#[test]
fn an_entry_that_climbs_out_is_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let md = common::description("Gain", "");
    let fmu = common::zip(
        dir.path(),
        "Climb.fmu",
        &[("modelDescription.xml", md.as_bytes()), ("../escaped.txt", b"outside")],
    );
    let cache = tempfile::tempdir().unwrap();
    let root = cache.path().join("root");
    let e = unpack_cached_with_limit(&fmu, &root, 1 << 30).unwrap_err();
    assert!(e.contains("zip entry \"../escaped.txt\" refused"), "{e}");
    assert_eq!(entries(&root).len(), 0);
    assert!(!cache.path().join("escaped.txt").exists());
}

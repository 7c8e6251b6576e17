//! The directory a run writes into (`--out`), held by one run at a time
//! and cleared of the files of the run before.
//!
//! - One run at a time: `.agvsim.lock` in the directory is locked
//!   exclusively (an advisory `flock`, [`std::fs::File::try_lock`]) for as
//!   long as the [`OutDir`] lives, and holds the pid of the run that has
//!   it, which a second run names in its refusal. The system releases the
//!   lock when the process ends, however it ends, so a killed run never
//!   blocks the next one. The file itself stays: removing it would let a
//!   third run lock a new file while a second still holds the old one.
//! - Replaced as one: each run's summary.json lists the files it writes
//!   (see [`super::Summary`]), and is written with that list before
//!   anything else. [`OutDir::claim`] removes the files the previous
//!   summary lists, summary.json last (a clean-up cut short is finished by
//!   the next run, which finds the same list), before the new run writes
//!   any. So the directory holds the files of one run, never a mix; files
//!   the user put there are left alone. Staging into a temporary directory
//!   and renaming it into place was the other way; it was not chosen
//!   because results.csv is written as the run goes and should be readable
//!   in `--out` while it does, and because replacing a non-empty directory
//!   takes two renames, not one.
//!
//! A listed name is removed only if it is a relative path that stays in
//! the directory (no `..`, no root), so an edited summary.json cannot make
//! a run delete anything outside it.
use super::summary::SUMMARY;
use std::fs::{File, OpenOptions, TryLockError};
use std::io::{Read, Seek, Write};
use std::path::{Component, Path};

const LOCK: &str = ".agvsim.lock";

/// An output directory held for one run; the lock is released on drop.
pub struct OutDir {
    _lock: File,
}

impl OutDir {
    /// Creates `path` if need be, takes its lock (or names the run that
    /// holds it) and removes the files of the run before.
    pub fn claim(path: &Path) -> Result<Self, String> {
        let at = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
        std::fs::create_dir_all(path).map_err(|e| at(&e))?;
        let lock_path = path.join(LOCK);
        let mut lock = OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(&lock_path)
            .map_err(|e| format!("{}: {e}", lock_path.display()))?;
        match lock.try_lock() {
            Ok(()) => {}
            Err(TryLockError::WouldBlock) => {
                let mut pid = String::new();
                let _ = lock.read_to_string(&mut pid);
                let holder = match pid.trim() {
                    "" => "another agvsim run".to_owned(),
                    pid => format!("another agvsim run (pid {pid})"),
                };
                return Err(at(&format!(
                    "{holder} is writing into this directory; wait for it or choose another --out"
                )));
            }
            Err(TryLockError::Error(e)) => return Err(format!("{}: {e}", lock_path.display())),
        }
        lock.set_len(0)
            .and_then(|_| lock.rewind())
            .and_then(|_| writeln!(lock, "{}", std::process::id()))
            .map_err(|e| format!("{}: {e}", lock_path.display()))?;
        remove_previous(path)?;
        Ok(Self { _lock: lock })
    }
}

/// Removes the files the previous run's summary lists, the summary last.
fn remove_previous(dir: &Path) -> Result<(), String> {
    let summary = dir.join(SUMMARY);
    let Ok(text) = std::fs::read_to_string(&summary) else { return Ok(()) };
    // A summary that is not ours (or from before `files`) lists nothing.
    let listed: Vec<String> = serde_json::from_str::<serde_json::Value>(&text)
        .ok()
        .and_then(|v| v.get("files").cloned())
        .and_then(|f| serde_json::from_value(f).ok())
        .unwrap_or_default();
    for name in listed.iter().filter(|n| n.as_str() != SUMMARY && stays_inside(n)) {
        remove(&dir.join(name))?;
    }
    remove(&summary)
}

/// Whether `name` is a relative path that cannot leave its directory.
fn stays_inside(name: &str) -> bool {
    let path = Path::new(name);
    !name.is_empty() && path.components().all(|c| matches!(c, Component::Normal(_)))
}

/// Removes the file at `path`; one already gone is fine.
fn remove(path: &Path) -> Result<(), String> {
    match std::fs::remove_file(path) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
            Err(format!("{}: removing the previous run's file: {e}", path.display()))
        }
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_plain_relative_names_are_removed() {
        assert!(stays_inside("results.csv"));
        assert!(stays_inside("plots/speed.svg"));
        for name in ["", "../x.svg", "a/../../x", "/etc/passwd", "./x/../y"] {
            assert!(!stays_inside(name), "{name}");
        }
    }

    #[test]
    fn a_second_claim_is_refused_while_the_first_holds_the_lock() {
        let dir = tempfile::tempdir().unwrap();
        let first = OutDir::claim(dir.path()).unwrap();
        let e = OutDir::claim(dir.path()).err().unwrap();
        assert!(e.contains(&format!("pid {}", std::process::id())), "{e}");
        drop(first);
        OutDir::claim(dir.path()).unwrap();
    }
}

//! `cargo xtask fmus --merge DIR... [--out DIR]`: one `.fmu` per unit that
//! holds the binaries of every platform, from the per-platform outputs of
//! `cargo xtask fmus`. Each DIR is a folder of `<ModelIdentifier>.fmu`
//! files, as `target/fmus` is and as the CI workflow's per-platform
//! artifacts are (archives rather than unpacked trees: what the packager
//! writes and a host loads, so nothing is re-zipped but the merge itself).
//! The merged FMUs go to `--out` (default `target/fmus-merged`).
//!
//! Every unit must be in every folder. Each of its archives is split into
//! platform folders, `binaries/<platform>/` with a platform FMI 2.0 names,
//! and the rest. The merged archive holds every platform folder, each from
//! the one input that carries it (two inputs with one platform are
//! refused; a folder must hold the unit's library), and the rest, which
//! must be the same in every input: `modelDescription.xml` compared as
//! parsed ([`description`]: the GUID and the variables above all), every
//! other entry (documentation, resources, sources) byte for byte. A refusal
//! names the unit, the two folders and what differs, and nothing is
//! written unless every unit merges.
mod description;

use fmi2::platform::PLATFORMS;
use std::collections::BTreeMap;
use std::io::Read;
use std::path::{Path, PathBuf};

const USAGE: &str = "usage: cargo xtask fmus --merge DIR DIR... [--out DIR]";

/// Runs the merge for the arguments after `--merge`.
pub fn run(args: &[String], default_out: &Path) -> Result<(), String> {
    let (inputs, out) = parse_args(args)?;
    let out = out.unwrap_or_else(|| default_out.to_owned());
    for fmu in merge(&inputs, &out)? {
        println!("merged {}", fmu.display());
    }
    Ok(())
}

fn parse_args(args: &[String]) -> Result<(Vec<PathBuf>, Option<PathBuf>), String> {
    let mut inputs = Vec::new();
    let mut out = None;
    let mut args = args.iter();
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--out" => out = Some(PathBuf::from(args.next().ok_or(USAGE)?)),
            flag if flag.starts_with("--") => {
                return Err(format!("unknown option {flag}; {USAGE}"))
            }
            dir => inputs.push(PathBuf::from(dir)),
        }
    }
    if inputs.len() < 2 {
        return Err(format!("a merge takes at least two folders; {USAGE}"));
    }
    Ok((inputs, out))
}

/// The files of one archive (directory entries left out), by name.
type Entries = BTreeMap<String, Vec<u8>>;

/// Merges the units of the folders `inputs` into `out`; the merged paths.
pub fn merge(inputs: &[PathBuf], out: &Path) -> Result<Vec<PathBuf>, String> {
    let listings = inputs.iter().map(|dir| list(dir)).collect::<Result<Vec<_>, _>>()?;
    let mut units: Vec<&String> = listings.iter().flat_map(|l| l.keys()).collect();
    units.sort();
    units.dedup();
    if units.is_empty() {
        return Err(format!("no .fmu in any of {}", show_all(inputs)));
    }
    let mut merged = Vec::new();
    let mut refusals = Vec::new();
    for unit in units {
        match merge_unit(unit, inputs, &listings) {
            Ok(entries) => merged.push((unit, entries)),
            Err(e) => refusals.push(format!("{unit}: {e}")),
        }
    }
    if !refusals.is_empty() {
        return Err(format!("nothing merged:\n  {}", refusals.join("\n  ")));
    }
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let canonical = |p: &Path| p.canonicalize().map_err(|e| format!("{}: {e}", p.display()));
    for input in inputs {
        if canonical(input)? == canonical(out)? {
            return Err(format!("--out {} is one of the inputs", out.display()));
        }
    }
    let mut written = Vec::new();
    for (unit, entries) in merged {
        let path = out.join(format!("{unit}.fmu"));
        let entries: Vec<(&str, &[u8])> =
            entries.iter().map(|(n, b)| (n.as_str(), b.as_slice())).collect();
        fmi2::package::write_fmu(&path, &entries)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        written.push(path);
    }
    Ok(written)
}

/// The `.fmu` files of `dir`, by unit (file stem).
fn list(dir: &Path) -> Result<BTreeMap<String, PathBuf>, String> {
    let at = |e: &dyn std::fmt::Display| format!("{}: {e}", dir.display());
    let mut fmus = BTreeMap::new();
    for entry in std::fs::read_dir(dir).map_err(|e| at(&e))? {
        let path = entry.map_err(|e| at(&e))?.path();
        if path.extension().is_some_and(|e| e == "fmu") && path.is_file() {
            let unit = path.file_stem().expect("has an extension").to_string_lossy().into_owned();
            fmus.insert(unit, path);
        }
    }
    Ok(fmus)
}

fn read_archive(path: &Path) -> Result<Entries, String> {
    let at = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let file = std::fs::File::open(path).map_err(|e| at(&e))?;
    let mut zip = zip::ZipArchive::new(std::io::BufReader::new(file)).map_err(|e| at(&e))?;
    let mut entries = Entries::new();
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).map_err(|e| at(&e))?;
        if entry.is_dir() {
            continue;
        }
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).map_err(|e| at(&e))?;
        let name = entry.name().map_err(|e| at(&e))?.into_owned();
        entries.insert(name, bytes);
    }
    Ok(entries)
}

/// The platform folder an entry is in (`binaries/<platform>/…`), if any.
fn platform_of(entry: &str) -> Option<&str> {
    let (platform, _) = entry.strip_prefix("binaries/")?.split_once('/')?;
    Some(platform)
}

/// The entries of the merged archive of `unit`, `modelDescription.xml`
/// first.
fn merge_unit(
    unit: &str,
    inputs: &[PathBuf],
    listings: &[BTreeMap<String, PathBuf>],
) -> Result<Vec<(String, Vec<u8>)>, String> {
    let mut archives = Vec::new();
    for (dir, listing) in inputs.iter().zip(listings) {
        match listing.get(unit) {
            Some(path) => archives.push((dir, read_archive(path)?)),
            None => {
                let has = inputs.iter().zip(listings).find(|(_, l)| l.contains_key(unit));
                let has = has.expect("the unit is in some folder").0;
                return Err(format!("in {} but not in {}", has.display(), dir.display()));
            }
        }
    }
    let (first_dir, first) = &archives[0];
    let xml = |dir: &Path, entries: &Entries| -> Result<description::Element, String> {
        let bytes = entries
            .get("modelDescription.xml")
            .ok_or_else(|| format!("{} has no modelDescription.xml", dir.display()))?;
        let text = std::str::from_utf8(bytes)
            .map_err(|_| format!("{}: modelDescription.xml is not UTF-8", dir.display()))?;
        description::parse(text).map_err(|e| format!("{}: modelDescription.xml {e}", dir.display()))
    };
    let model = xml(first_dir, first)?;
    let id = model
        .child("CoSimulation")
        .and_then(|c| c.attribute("modelIdentifier"))
        .ok_or_else(|| format!("{}: no CoSimulation modelIdentifier", first_dir.display()))?;

    let mut platforms: BTreeMap<&str, &PathBuf> = BTreeMap::new();
    let mut binaries: Vec<(String, Vec<u8>)> = Vec::new();
    for (dir, entries) in &archives {
        let between = format!("between {} and {}", first_dir.display(), dir.display());
        if *dir != *first_dir {
            let other = xml(dir, entries)?;
            let names = (first_dir.display().to_string(), dir.display().to_string());
            if let Some(d) = description::difference(&model, &other, (&names.0, &names.1)) {
                return Err(format!("modelDescription.xml differs {between}: {d}"));
            }
        }
        for name in first.keys().chain(entries.keys()).filter(|n| platform_of(n).is_none()) {
            match (first.get(name), entries.get(name)) {
                (Some(_), Some(_)) if name == "modelDescription.xml" => {}
                (Some(a), Some(b)) if a == b => {}
                (Some(_), Some(_)) => return Err(format!("{name} differs {between}")),
                (a, _) => {
                    let (has, lacks) =
                        if a.is_some() { (first_dir, dir) } else { (dir, first_dir) };
                    return Err(format!(
                        "{name} is in {} but not in {}",
                        has.display(),
                        lacks.display()
                    ));
                }
            }
        }
        for (name, bytes) in entries.iter().filter(|(n, _)| platform_of(n).is_some()) {
            let platform = platform_of(name).expect("filtered");
            let Some(known) = PLATFORMS.iter().find(|p| p.name == platform) else {
                let names: Vec<_> = PLATFORMS.iter().map(|p| p.name).collect();
                return Err(format!(
                    "{}: binaries/{platform}/ is not a platform FMI 2.0 names ({})",
                    dir.display(),
                    names.join(", ")
                ));
            };
            match platforms.get(platform) {
                Some(owner) if *owner != *dir => {
                    return Err(format!(
                        "both {} and {} carry binaries/{platform}/",
                        owner.display(),
                        dir.display()
                    ))
                }
                Some(_) => {}
                None => {
                    let library = known.library_entry(id);
                    if !entries.contains_key(&library) {
                        return Err(format!(
                            "{}: binaries/{platform}/ holds no {library}",
                            dir.display()
                        ));
                    }
                    platforms.insert(platform, dir);
                }
            }
            binaries.push((name.clone(), bytes.clone()));
        }
    }
    let mut shared: Vec<(String, Vec<u8>)> = first
        .iter()
        .filter(|(n, _)| platform_of(n).is_none())
        .map(|(n, b)| (n.clone(), b.clone()))
        .collect();
    // The description first, as the packager writes it.
    shared.sort_by_key(|(name, _)| name != "modelDescription.xml");
    shared.extend(binaries);
    Ok(shared)
}

fn show_all(dirs: &[PathBuf]) -> String {
    dirs.iter().map(|d| d.display().to_string()).collect::<Vec<_>>().join(", ")
}

#[cfg(test)]
mod tests;

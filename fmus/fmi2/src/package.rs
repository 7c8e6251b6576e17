//! The `.fmu` packager behind `cargo xtask fmus` (FMI 2.0 ch. 2.3): a zip
//! with `modelDescription.xml`, the library of the platform it is built on
//! (`binaries/linux64/<modelIdentifier>.so`, `win64/….dll`,
//! `darwin64/….dylib`: [`crate::platform`]) and `documentation/index.html`.
//!
//! The description and the documentation are read from the built library
//! itself (the two describing exports of [`crate::export_fmu!`]), so an
//! `.fmu` can never pair a binary with the table of another build.
use crate::model::{Access, CoSimModel};
use crate::schema::{Causality, ModelDescription};
use std::ffi::{c_char, CStr};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Packages the unit library at `library` (a `cdylib` built with
/// [`crate::export_fmu!`]) as `out_dir/<modelIdentifier>.fmu`.
pub fn package_library(library: &Path, out_dir: &Path) -> Result<PathBuf, String> {
    let (xml, html) = describe_library(library)?;
    let md = ModelDescription::from_xml(&xml).map_err(|e| format!("{}: {e}", library.display()))?;
    let id = md
        .co_simulation
        .as_ref()
        .ok_or_else(|| {
            format!("{}: the description has no CoSimulation element", library.display())
        })?
        .model_identifier
        .clone();
    let binary = std::fs::read(library).map_err(|e| format!("{}: {e}", library.display()))?;
    std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let fmu = out_dir.join(format!("{id}.fmu"));
    write_fmu(
        &fmu,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            (&crate::platform::this().library_entry(&id), &binary),
            ("documentation/index.html", html.as_bytes()),
        ],
    )
    .map_err(|e| format!("{}: {e}", fmu.display()))?;
    Ok(fmu)
}

/// Asks a built unit library for its `modelDescription.xml` and HTML
/// documentation.
fn describe_library(library: &Path) -> Result<(String, String), String> {
    let at = |e: &dyn std::fmt::Display| format!("{}: {e}", library.display());
    // SAFETY: loading runs no initialisers of ours beyond Rust's; the two
    // symbols have the signature export_fmu! gives them.
    unsafe {
        let lib = libloading::Library::new(library).map_err(|e| at(&e))?;
        let read = |symbol: &[u8]| -> Result<String, String> {
            let f = lib
                .get::<unsafe extern "C" fn() -> *const c_char>(symbol)
                .map_err(|e| at(&format!("{e} (not built with fmi2::export_fmu!?)")))?;
            Ok(CStr::from_ptr(f()).to_string_lossy().into_owned())
        };
        let xml = read(b"agvsim_fmi2_model_description\0")?;
        if let Some(reason) = xml.strip_prefix("error: ") {
            return Err(at(&reason));
        }
        Ok((xml, read(b"agvsim_fmi2_documentation\0")?))
    }
}

/// Writes the archive under a temporary name and renames it into place, so
/// a reader (or a concurrent packager) never sees half an `.fmu`.
pub fn write_fmu(path: &Path, entries: &[(&str, &[u8])]) -> Result<(), Box<dyn std::error::Error>> {
    let dir = path.parent().ok_or("the .fmu path has no directory")?;
    let file = tempfile::NamedTempFile::new_in(dir)?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    for (name, bytes) in entries {
        zip.start_file(*name, options)?;
        zip.write_all(bytes)?;
    }
    let file = zip.finish()?;
    // A temporary file is private (0600); an .fmu is for everyone to read.
    #[cfg(unix)]
    file.as_file().set_permissions(std::os::unix::fs::PermissionsExt::from_mode(0o644))?;
    file.persist(path)?;
    Ok(())
}

/// Packages the unit library cargo built for `crate_name` together with
/// the running test or benchmark executable into
/// `target/<profile>/test-fmus/`: how hosts test the unit they are built
/// with. `cargo test` leaves that library beside the executable in
/// `target/<profile>/deps/` (`cargo build` also copies it one level up).
pub fn package_built_unit(crate_name: &str) -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let deps = exe.parent().ok_or_else(|| format!("{} has no directory", exe.display()))?;
    let profile_dir = deps.parent().unwrap_or(deps);
    let name = crate::platform::cargo_library_name(crate_name);
    let library = [deps.join(&name), profile_dir.join(&name)]
        .into_iter()
        .find(|l| l.exists())
        .ok_or_else(|| {
            format!("{name} is not built in {} (crate-type must include cdylib)", deps.display())
        })?;
    package_library(&library, &profile_dir.join("test-fmus"))
}

/// `documentation/index.html`: the unit's equations and its variable table
/// (name, causality, unit, default, range, meaning).
pub fn documentation_html<M: CoSimModel>() -> String {
    let info = M::INFO;
    let default = M::default();
    let mut rows = String::new();
    for (vr, v) in M::variables().iter().enumerate() {
        let value = match v.access {
            Access::Real(..) | Access::RealAt(..) => {
                v.read_real(&default).map_or_else(String::new, |x| x.to_string())
            }
            Access::Boolean(..) | Access::BooleanAt(..) => {
                v.read_boolean(&default).map_or_else(String::new, |b| b.to_string())
            }
            Access::Enumeration(e, get, _) => {
                let value = get(&default);
                format!("{value} ({})", e.item(value).unwrap_or("?"))
            }
        };
        let default_cell =
            if v.causality == Causality::Output { "(calculated)".into() } else { value };
        let range = match (&v.access, v.min, v.max) {
            (Access::Enumeration(e, ..), ..) => e.legend(),
            (_, None, None) => String::new(),
            (_, min, max) => format!(
                "[{}, {}]",
                min.map_or("-inf".into(), |m| m.to_string()),
                max.map_or("inf".into(), |m| m.to_string())
            ),
        };
        rows.push_str(&format!(
            "<tr><td>{vr}</td><td><code>{}</code></td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(v.name),
            v.causality,
            v.type_name(),
            escape(v.unit),
            escape(&default_cell),
            escape(&range),
            escape(v.description)
        ));
    }
    let (start, stop, step) = info.default_experiment;
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{id}</title>\n\
         <style>body{{font-family:sans-serif;max-width:60em;margin:auto}}td,th{{padding:2px 8px;text-align:left}}\
         tr:nth-child(even){{background:#f4f4f4}}pre{{background:#f4f4f4;padding:8px}}</style></head><body>\n\
         <h1>{id}</h1>\n<p>{description}</p>\n<h2>Equations</h2>\n<pre>{equations}</pre>\n\
         <h2>Variables</h2>\n<table><tr><th>vr</th><th>name</th><th>causality</th><th>type</th><th>unit</th>\
         <th>default</th><th>range</th><th>description</th></tr>\n{rows}</table>\n\
         <h2>Default experiment</h2>\n<p>start {start} s, stop {stop} s, communication step {step} s.</p>\n\
         <p>Generated by agvsim fmi2 {version} from the unit's variable table.</p>\n</body></html>\n",
        id = escape(info.model_identifier),
        description = escape(info.description),
        equations = escape(info.equations),
        version = env!("CARGO_PKG_VERSION"),
    )
}

/// Escapes text for HTML element content.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

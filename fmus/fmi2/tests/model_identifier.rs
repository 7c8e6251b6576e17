//! A modelIdentifier names the binary the importer opens, so one that is
//! not a C identifier (`../../evil/Gain`, an absolute path) is refused when
//! the description is read, with the FMU's path and the value, before any
//! library is opened. Each archive here holds a "library" (not an ELF file)
//! exactly where the bad identifier points: opening it would fail with the
//! dynamic loader's error instead of the refusal.
mod common;
use fmi2::import::{read_model_description, Fmu};

fn refused(fmu: &std::path::Path, id: &str) {
    let load = Fmu::load(fmu).err().expect("refused").to_string();
    let read = read_model_description(fmu).unwrap_err().to_string();
    for e in [load, read] {
        assert!(e.starts_with(&fmu.display().to_string()), "{e}");
        assert!(e.contains(&format!("modelIdentifier {id:?}")), "{e}");
        assert!(e.contains("is not a C identifier"), "{e}");
    }
}

#[test]
fn a_relative_path_as_model_identifier_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let id = "../../evil/Gain";
    let md = common::description(id, "");
    let fmu = common::zip(
        dir.path(),
        "Evil.fmu",
        &[
            ("modelDescription.xml", md.as_bytes()),
            // binaries/linux64/ exists, so ../../evil/Gain.so resolves from it.
            ("binaries/linux64/Other.so", b"not a library"),
            ("evil/Gain.so", b"not a library"),
        ],
    );
    refused(&fmu, id);
}

#[test]
fn an_absolute_model_identifier_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("Gain.so"), b"not a library").unwrap();
    let id = dir.path().join("Gain").display().to_string();
    let md = common::description(&id, "");
    let fmu = common::zip(dir.path(), "Absolute.fmu", &[("modelDescription.xml", md.as_bytes())]);
    refused(&fmu, &id);
}

#[test]
fn c_identifiers_are_accepted_and_others_refused() {
    for (id, ok) in [
        ("Gain", true),
        ("_gain_2", true),
        ("2gain", false),
        ("Ga-in", false),
        ("", false),
        ("Gäin", false),
    ] {
        let result = fmi2::schema::ModelDescription::from_xml(&common::description(id, ""));
        assert_eq!(result.is_ok(), ok, "{id:?}: {result:?}");
    }
}

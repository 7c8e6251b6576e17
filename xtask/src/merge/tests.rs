//! The merge on small made-up archives: what it keeps and each refusal.
use super::*;

const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Gain" guid="{1}" generationTool="agvsim 0.1.0">
  <CoSimulation modelIdentifier="Gain"/>
  <ModelVariables>
    <ScalarVariable name="k" valueReference="0" causality="parameter"><Real start="2"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

/// Writes `<root>/<folder>/Gain.fmu` with `entries`; the folder.
fn fmu(root: &Path, folder: &str, entries: &[(&str, &[u8])]) -> PathBuf {
    let dir = root.join(folder);
    std::fs::create_dir_all(&dir).unwrap();
    fmi2::package::write_fmu(&dir.join("Gain.fmu"), entries).unwrap();
    dir
}

/// A Gain unit for `platform` with its library holding `library`.
fn unit(root: &Path, platform: &str, ext: &str, xml: &str, doc: &[u8]) -> PathBuf {
    let library = format!("binaries/{platform}/Gain.{ext}");
    fmu(
        root,
        platform,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            (&library, platform.as_bytes()),
            ("documentation/index.html", doc),
        ],
    )
}

fn three(root: &Path) -> Vec<PathBuf> {
    vec![
        unit(root, "linux64", "so", XML, b"doc"),
        unit(root, "win64", "dll", XML, b"doc"),
        unit(root, "darwin64", "dylib", XML, b"doc"),
    ]
}

fn refusal(inputs: &[PathBuf], out: &Path) -> String {
    let e = merge(inputs, out).unwrap_err();
    assert!(e.contains("Gain: "), "{e}");
    assert!(!out.join("Gain.fmu").exists(), "written despite: {e}");
    e
}

#[test]
fn the_merged_archive_holds_every_platform_and_the_shared_entries_once() {
    let root = tempfile::tempdir().unwrap();
    // Another build's tool string and layout are the same description.
    let other = XML.replace("agvsim 0.1.0", "agvsim 0.1.0 (windows)").replace("  <", "<");
    let inputs = vec![
        unit(root.path(), "linux64", "so", XML, b"doc"),
        unit(root.path(), "win64", "dll", &other, b"doc"),
        unit(root.path(), "darwin64", "dylib", XML, b"doc"),
    ];
    let out = root.path().join("merged");
    assert_eq!(merge(&inputs, &out).unwrap(), vec![out.join("Gain.fmu")]);
    let entries = read_archive(&out.join("Gain.fmu")).unwrap();
    let names: Vec<&str> = entries.keys().map(String::as_str).collect();
    assert_eq!(
        names,
        [
            "binaries/darwin64/Gain.dylib",
            "binaries/linux64/Gain.so",
            "binaries/win64/Gain.dll",
            "documentation/index.html",
            "modelDescription.xml"
        ]
    );
    // Each library is the one of its folder; the description the first's.
    assert_eq!(entries["binaries/win64/Gain.dll"], b"win64");
    assert_eq!(entries["binaries/darwin64/Gain.dylib"], b"darwin64");
    assert_eq!(entries["modelDescription.xml"], XML.as_bytes());
    let file = std::fs::File::open(out.join("Gain.fmu")).unwrap();
    let first =
        zip::ZipArchive::new(file).unwrap().name_for_index(0).unwrap().unwrap().into_owned();
    assert_eq!(first, "modelDescription.xml");
}

#[test]
fn a_guid_or_a_variable_that_differs_is_refused_naming_unit_folders_and_difference() {
    let root = tempfile::tempdir().unwrap();
    let linux = unit(root.path(), "linux64", "so", XML, b"doc");
    let win = unit(root.path(), "win64", "dll", &XML.replace("{1}", "{2}"), b"doc");
    let e = refusal(&[linux.clone(), win.clone()], &root.path().join("out"));
    let (l, w) = (linux.display(), win.display());
    assert!(e.contains(&format!("modelDescription.xml differs between {l} and {w}")), "{e}");
    assert!(e.contains(&format!(r#"guid is "{{1}}" in {l}, "{{2}}" in {w}"#)), "{e}");

    let mac = unit(
        root.path(),
        "darwin64",
        "dylib",
        &XML.replace(r#"start="2""#, r#"start="3""#),
        b"doc",
    );
    let e = refusal(&[linux, mac], &root.path().join("out"));
    assert!(e.contains(r#"ScalarVariable[name="k"]/Real[1]: start is "2" in "#), "{e}");
}

#[test]
fn other_entries_must_be_equal_byte_for_byte() {
    let root = tempfile::tempdir().unwrap();
    let linux = unit(root.path(), "linux64", "so", XML, b"doc");
    let win = unit(root.path(), "win64", "dll", XML, b"doc, rebuilt");
    let e = refusal(&[linux.clone(), win.clone()], &root.path().join("out"));
    let between = format!("between {} and {}", linux.display(), win.display());
    assert!(e.contains(&format!("documentation/index.html differs {between}")), "{e}");

    let extra = fmu(
        root.path(),
        "with-resources",
        &[
            ("modelDescription.xml", XML.as_bytes()),
            ("binaries/darwin64/Gain.dylib", b""),
            ("documentation/index.html", b"doc"),
            ("resources/table.csv", b"1,2"),
        ],
    );
    let e = refusal(&[linux.clone(), extra.clone()], &root.path().join("out"));
    let where_ =
        format!("resources/table.csv is in {} but not in {}", extra.display(), linux.display());
    assert!(e.contains(&where_), "{e}");
}

#[test]
fn a_platform_from_two_folders_is_refused() {
    let root = tempfile::tempdir().unwrap();
    let mut inputs = three(root.path());
    let again = fmu(
        root.path(),
        "linux64-again",
        &[
            ("modelDescription.xml", XML.as_bytes()),
            ("binaries/linux64/Gain.so", b"linux64"),
            ("documentation/index.html", b"doc"),
        ],
    );
    inputs.push(again.clone());
    let e = refusal(&inputs, &root.path().join("out"));
    assert!(
        e.contains(&format!(
            "both {} and {} carry binaries/linux64/",
            inputs[0].display(),
            again.display()
        )),
        "{e}"
    );
}

#[test]
fn a_platform_folder_must_be_a_standard_one_holding_the_library() {
    let root = tempfile::tempdir().unwrap();
    let linux = unit(root.path(), "linux64", "so", XML, b"doc");
    let odd = unit(root.path(), "win65", "dll", XML, b"doc");
    let e = refusal(&[linux.clone(), odd], &root.path().join("out"));
    assert!(e.contains("binaries/win65/ is not a platform FMI 2.0 names (win32, win64"), "{e}");
    // A Windows folder with a Linux library in it.
    let wrong = unit(root.path(), "win64", "so", XML, b"doc");
    let e = refusal(&[linux, wrong.clone()], &root.path().join("out"));
    assert!(
        e.contains(&format!(
            "{}: binaries/win64/ holds no binaries/win64/Gain.dll",
            wrong.display()
        )),
        "{e}"
    );
}

#[test]
fn a_unit_missing_from_a_folder_and_bad_arguments_are_refused() {
    let root = tempfile::tempdir().unwrap();
    let inputs = three(root.path());
    let empty = root.path().join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let e = refusal(&[inputs[0].clone(), empty.clone()], &root.path().join("out"));
    assert!(
        e.contains(&format!("in {} but not in {}", inputs[0].display(), empty.display())),
        "{e}"
    );

    let e = merge(&inputs, &inputs[1]).unwrap_err();
    assert!(e.contains("is one of the inputs"), "{e}");
    let args = |a: &[&str]| parse_args(&a.iter().map(|s| s.to_string()).collect::<Vec<_>>());
    assert!(args(&["a"]).unwrap_err().contains("at least two folders"));
    assert!(args(&["a", "b", "--out"]).unwrap_err().contains("usage"));
    assert!(args(&["a", "--in", "b"]).unwrap_err().contains("unknown option --in"));
    let (inputs, out) = args(&["a", "--out", "o", "b"]).unwrap();
    assert_eq!((inputs, out), (vec![PathBuf::from("a"), PathBuf::from("b")], Some("o".into())));
}

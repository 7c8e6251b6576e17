//! An SSP cannot reach outside its place: the sources of an `.ssp` archive
//! resolve inside it, its plots stay inside `--out`; and what the TOML
//! form refuses (two components of one name, Integers beyond 32 bits) the
//! SSP form refuses too, with the file and line.
mod common;

use common::{agvsim, column, fmu, read_csv, refused_by_both, stderr, zipped, SSD_HEAD};
use std::path::{Path, PathBuf};

/// An SSD of one Gain `g` from `source`, with `bindings` inside the
/// component, `more` elements after it and `settings` inside agvsim's
/// Settings (step 0.1 s, stop 1 s).
fn ssd(source: &str, bindings: &str, more: &str, settings: &str) -> String {
    format!(
        r#"{SSD_HEAD}<ssd:System name="root">
<ssd:Elements>
<ssd:Component name="g" source="{source}">
{bindings}
</ssd:Component>
{more}
</ssd:Elements>
</ssd:System>
<ssd:DefaultExperiment startTime="0" stopTime="1"/>
<ssd:Annotations><ssc:Annotation type="org.agvsim.system">
<agvsim:Settings xmlns:agvsim="urn:agvsim:ssp" step="0.1">
{settings}
</agvsim:Settings>
</ssc:Annotation></ssd:Annotations>
</ssd:SystemStructureDescription>
"#
    )
}

/// A binding of the parameter set at `source`.
fn binding(source: &str) -> String {
    format!(
        "<ssd:ParameterBindings><ssd:ParameterBinding source=\"{source}\"/></ssd:ParameterBindings>"
    )
}

/// A parameter set of Real values.
fn ssv(values: &[(&str, &str)]) -> String {
    let list: String = values
        .iter()
        .map(|(n, v)| {
            format!("<ssv:Parameter name=\"{n}\"><ssv:Real value=\"{v}\"/></ssv:Parameter>\n")
        })
        .collect();
    format!("<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"p\"><ssv:Parameters>\n{list}</ssv:Parameters></ssv:ParameterSet>\n")
}

/// The 1-based line of the first line of `text` containing `needle`.
fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).expect("needle in text") + 1
}

/// Writes `t.ssp` into `dir` with the SSD `text`, Gain as
/// `resources/Gain.fmu`, and `files` and `links` besides.
fn archive(dir: &Path, text: &str, files: &[(&str, &str)], links: &[(&str, &str)]) -> PathBuf {
    let gain = std::fs::read(fmu("Gain")).unwrap();
    let mut entries: Vec<(&str, &[u8])> =
        vec![("SystemStructure.ssd", text.as_bytes()), ("resources/Gain.fmu", &gain)];
    entries.extend(files.iter().map(|(n, t)| (*n, t.as_bytes())));
    let path = dir.join("t.ssp");
    zipped::zip(&path, &entries, links);
    path
}

/// `g.y` of running the SSP at `path` into `dir/out`.
fn g_y(path: &Path, dir: &Path) -> Vec<f64> {
    let out = dir.join("out");
    let o = agvsim(&["run", path.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (header, rows) = read_csv(&out.join("results.csv"));
    column(&header, &rows, "g.y")
}

#[test]
fn the_sources_of_an_archive_resolve_inside_it() {
    let dir = tempfile::tempdir().unwrap();
    let set = ssv(&[("K", "5"), ("u", "1.5")]);
    // Files beside the archive that a source could reach with '..'.
    std::fs::write(dir.path().join("outside.ssv"), &set).unwrap();
    std::fs::copy(fmu("Gain"), dir.path().join("Gain.fmu")).unwrap();
    let ssp = dir.path().join("t.ssp");
    let outside = format!(
        "points outside the archive {}: the sources of an .ssp resolve inside it",
        ssp.display()
    );
    for source in
        ["/etc/passwd", "file:///etc/passwd", "../outside.ssv", "resources/../../outside.ssv"]
    {
        let text = ssd("resources/Gain.fmu", &binding(source), "", "");
        let path = archive(dir.path(), &text, &[], &[]);
        let at = format!(
            "t.ssp/SystemStructure.ssd:{}: source '{source}' {outside}",
            line_of(&text, source)
        );
        refused_by_both(&path, &[], &at);
    }
    let text = ssd("../Gain.fmu", "", "", "");
    let path = archive(dir.path(), &text, &[], &[]);
    let line = line_of(&text, "../Gain.fmu");
    refused_by_both(
        &path,
        &[],
        &format!("t.ssp/SystemStructure.ssd:{line}: source '../Gain.fmu' {outside}"),
    );
    // A link in the archive to a file outside it (refused as it unpacks).
    let text = ssd("resources/Gain.fmu", &binding("resources/p.ssv"), "", "");
    let path = archive(dir.path(), &text, &[], &[("resources/p.ssv", "/etc/passwd")]);
    refused_by_both(&path, &[], &format!("agvsim: {}: ", ssp.display()));
    // Inside the archive the same set binds: y = K u = 5 * 1.5.
    let path = archive(dir.path(), &text, &[("resources/p.ssv", &set)], &[]);
    assert!(g_y(&path, dir.path()).iter().all(|&y| y == 7.5));
}

#[test]
fn the_sources_of_an_ssp_directory_may_point_beside_it() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("outside.ssv"), ssv(&[("K", "5"), ("u", "1.5")])).unwrap();
    let ssp = dir.path().join("system");
    std::fs::create_dir(&ssp).unwrap();
    let text = ssd(&fmu("Gain"), &binding("../outside.ssv"), "", "");
    std::fs::write(ssp.join("SystemStructure.ssd"), text).unwrap();
    assert!(g_y(&ssp, dir.path()).iter().all(|&y| y == 7.5));
}

#[test]
fn plot_files_of_ssp_annotations_stay_inside_the_output_directory() {
    let dir = tempfile::tempdir().unwrap();
    let plot =
        |file: &str| format!("<agvsim:Plot file=\"{file}\"><agvsim:Y name=\"g.y\"/></agvsim:Plot>");
    for (file, why) in [
        ("../x.svg", "must be a relative path inside the output directory"),
        ("/tmp/agvsim-absolute.svg", "must be a relative path inside the output directory"),
        ("results.csv", "would overwrite the run's results.csv"),
    ] {
        // In a directory with its SSD, and packed as an archive.
        let text = ssd(&fmu("Gain"), "", "", &plot(file));
        let line = line_of(&text, "<agvsim:Plot");
        let ssp = dir.path().join("system");
        std::fs::create_dir_all(&ssp).unwrap();
        std::fs::write(ssp.join("SystemStructure.ssd"), &text).unwrap();
        let needle = format!("SystemStructure.ssd:{line}: plot file '{file}' {why}");
        refused_by_both(&ssp, &[], &needle);
        let text = ssd("resources/Gain.fmu", "", "", &plot(file));
        let path = archive(dir.path(), &text, &[], &[]);
        refused_by_both(&path, &[], &format!("t.ssp/{needle}"));
    }
    assert!(!dir.path().join("x.svg").exists());
}

#[test]
fn two_elements_of_one_name_in_a_system_are_refused_with_the_line() {
    let dir = tempfile::tempdir().unwrap();
    let second = format!("<ssd:Component name=\"g\" source=\"{}\"/>", fmu("Gain"));
    let text = ssd(&fmu("Gain"), "", &second, "");
    let path = dir.path().join("t.ssd");
    std::fs::write(&path, &text).unwrap();
    let (first, twice) = (line_of(&text, "name=\"g\""), line_of(&text, &second));
    assert!(first < twice);
    refused_by_both(
        &path,
        &[],
        &format!("t.ssd:{twice}: element name 'g' is used twice in system 'root' (first at line {first})"),
    );
}

#[test]
fn an_integer_beyond_fmi2_integer_in_a_parameter_set_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let gain = dir.path().join("Edited.fmu");
    zipped::repackage(&fmu("Gain"), &gain, |md| {
        md.replace("</ModelVariables>", "<ScalarVariable name=\"n\" valueReference=\"10\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\"><Integer start=\"1\"/></ScalarVariable>\n</ModelVariables>")
    });
    let set = "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"p\"><ssv:Parameters>\n<ssv:Parameter name=\"n\"><ssv:Integer value=\"4294967297\"/></ssv:Parameter>\n</ssv:Parameters></ssv:ParameterSet>\n";
    std::fs::write(dir.path().join("p.ssv"), set).unwrap();
    let path = dir.path().join("t.ssd");
    std::fs::write(&path, ssd(gain.to_str().unwrap(), &binding("p.ssv"), "", "")).unwrap();
    refused_by_both(
        &path,
        &[],
        "p.ssv:2: 'g.n': 4294967297 is outside the range of an FMI 2.0 Integer (fmi2Integer, 32 bits): [-2147483648, 2147483647]",
    );
}

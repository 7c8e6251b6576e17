//! Systems of the hand-written Foreign FMU, which behaves as other tools'
//! FMUs do: a unit that ends the run (fmi2Discard + fmi2Terminated), one
//! that fails a step with fmi2Discard, String and Enumeration connections
//! and recording, and a stop time the step does not divide.
//!
//! Foreign's documented behaviour gives the expected values: x = x0 + k t
//! (x0 = 1, k = 1 by default), `counter` counts the steps, `level` is 2
//! (high) when it is odd and 1 (low) when even, echo = label + ":" + text,
//! and the first step ending after t_terminate (t_discard) is refused with
//! its start as the last successful time.
mod common;

use common::{agvsim, column, fmu, read_csv, run, stderr, summary, system};
use std::io::{Read, Write};
use std::path::Path;

/// Foreign `a` (with `parameters`) beside a FirstOrder `f`, stepped at
/// 0.1 s to 2 s, recorded every `every` steps.
fn foreign_and_first_order(parameters: &str, every: u64) -> String {
    format!(
        r#"[experiment]
stop = 2.0
step = 0.1
[components.a]
fmu = "{{Foreign}}"
parameters = {{ {parameters} }}
[components.f]
fmu = "{{FirstOrder}}"
[recording]
variables = ["a.x", "a.counter", "f.y"]
every = {every}
"#
    )
}

#[test]
fn a_unit_that_asks_to_stop_ends_the_run_cleanly_at_its_last_successful_time() {
    // The step from 0.5 s to 0.6 s is the first to end after 0.55 s.
    let (_dir, path) = system(&foreign_and_first_order("t_terminate = 0.55", 1));
    let (o, out) = run(&path, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let message = stderr(&o);
    assert!(message.contains("component 'a' ended the run at t = 0.5 s"), "{message}");
    let (header, rows) = read_csv(&out.join("results.csv"));
    let t = column(&header, &rows, "time");
    assert_eq!(t.len(), 6, "rows at 0, 0.1, ..., 0.5 and no other: {t:?}");
    assert_eq!(*t.last().unwrap(), 0.5);
    let s = summary(&out);
    assert_eq!(s["status"], "terminated");
    assert_eq!(s["component"], "a");
    assert_eq!(s["time_reached"], 0.5);
    assert_eq!(s["error"], serde_json::Value::Null);
    assert_eq!(s["steps"], 5);
}

/// FirstOrder `f` and Foreign `a` (t_terminate = 0.55 s), in that order,
/// recorded every 3 steps under `algorithm`, with `connections`.
fn ending_between_rows(algorithm: &str, connections: &str) -> Vec<Vec<f64>> {
    let (_dir, path) = system(&format!(
        r#"[experiment]
stop = 2.0
step = 0.1
algorithm = "{algorithm}"
[components.f]
fmu = "{{FirstOrder}}"
[components.a]
fmu = "{{Foreign}}"
parameters = {{ t_terminate = 0.55 }}
connections = [{connections}]
[recording]
variables = ["a.x", "a.counter", "f.y"]
every = 3
"#
    ));
    let (o, out) = run(&path, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (header, rows) = read_csv(&out.join("results.csv"));
    assert_eq!(header, ["time", "a.x", "a.counter", "f.y"]);
    rows
}

#[test]
fn the_last_row_is_recorded_at_the_end_even_between_recording_points() {
    // Rows every 3 steps: 0 and 0.3 s; the run ends at 0.5 s, which gets
    // its row, a.x = 1 + 0.5 read after the refused step. Gauss-Seidel
    // steps a before f (a.x drives f.u; f.y does not depend on it, g = 0),
    // so f holds its value at 0.5 s.
    let rows = ending_between_rows("gauss-seidel", r#""a.x -> f.u""#);
    let t: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    assert_eq!(t, [0.0, 0.30000000000000004, 0.5]);
    assert_eq!(rows[2][1..3], [1.5, 5.0]);
    assert!((rows[2][3] - (-0.5f64).exp()).abs() < 1e-15, "{:?}", rows[2]);
    // Jacobi steps f (first) to 0.6 s before a ends the run at 0.5 s: f
    // has no value at 0.5 s there.
    let rows = ending_between_rows("jacobi", "");
    assert_eq!(rows[2][..3], [0.5, 1.5, 5.0]);
    assert!(rows[2][3].is_nan(), "{:?}", rows[2]);
}

#[test]
fn a_discard_without_terminated_is_a_failed_step_with_its_last_successful_time() {
    let (_dir, path) = system(&foreign_and_first_order("t_discard = 0.55", 1));
    let (o, out) = run(&path, &[]);
    assert_eq!(o.status.code(), Some(1));
    let message = stderr(&o);
    assert!(message.contains("component 'a' failed at t = 0.5 s"), "{message}");
    assert!(message.contains("last successful time 0.5 s"), "{message}");
    assert!(message.contains("not retried"), "{message}");
    let s = summary(&out);
    assert_eq!(s["status"], "failed");
    assert_eq!(s["component"], "a");
    assert_eq!(s["time_reached"], 0.5);
    assert!(s["error"].as_str().unwrap().contains("fmi2DoStep returned"), "{}", s["error"]);
}

/// Two Foreign units, `b.text` driven by `a.echo`, and a Gain driven by
/// `a.level` (Enumeration to Real, converted).
const STRINGS: &str = r#"[experiment]
stop = 0.3
step = 0.1
[components.a]
fmu = "{Foreign}"
parameters = { label = 'left, "quoted"' }
[components.b]
fmu = "{Foreign}"
parameters = { label = "right" }
[components.g]
fmu = "{Gain}"
connections = ["a.echo -> b.text", { from = "a.level", to = "g.u", convert = true }]
[recording]
variables = ["a.echo", "a.level", "b.echo", "g.y"]
"#;

#[test]
fn strings_travel_through_connections_and_into_quoted_csv_fields() {
    for algorithm in ["gauss-seidel", "jacobi"] {
        let (_dir, path) = system(STRINGS);
        let (o, out) = run(&path, &["--algorithm", algorithm]);
        assert!(o.status.success(), "{algorithm}: {}", stderr(&o));
        let text = std::fs::read_to_string(out.join("results.csv")).unwrap();
        let mut reader = csv::Reader::from_reader(text.as_bytes());
        let header: Vec<String> = reader.headers().unwrap().iter().map(str::to_owned).collect();
        assert_eq!(header, ["time", "a.echo", "a.level", "b.echo", "g.y"]);
        let rows: Vec<csv::StringRecord> = reader.records().map(|r| r.unwrap()).collect();
        assert_eq!(rows.len(), 4);
        for (k, row) in rows.iter().enumerate() {
            assert_eq!(&row[1], r#"left, "quoted":"#, "{algorithm} row {k}");
            assert_eq!(&row[3], r#"right:left, "quoted":"#, "{algorithm} row {k}");
            let level = if k % 2 == 1 { "2" } else { "1" };
            assert_eq!(&row[2], level, "{algorithm} row {k}");
        }
        // The field is quoted, its quotes doubled, as the csv crate writes it.
        assert!(text.contains(r#""right:left, ""quoted"":""#), "{text}");
        // Gain (y = u) follows a.level one step late under Jacobi.
        let g: Vec<&str> = rows.iter().map(|r| &r[4]).collect();
        let want = if algorithm == "jacobi" { ["1", "1", "2", "1"] } else { ["1", "2", "1", "2"] };
        assert_eq!(g, want, "{algorithm}");
    }
}

#[test]
fn a_string_cannot_be_plotted() {
    let toml = format!("{STRINGS}[[plots]]\nfile = \"echo.svg\"\ny = [\"b.echo\"]\n");
    let (_dir, path) = system(&toml);
    let o = agvsim(&["check", path.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("'b.echo' is a String; plots draw numbers"), "{}", stderr(&o));
}

/// Foreign `a`, FirstOrder `f` stepping every 2 macro steps and Gain `g`
/// (`g.u = a.x`), 0.1 s steps to 1.05 s.
const SHORT_LAST_STEP: &str = r#"[experiment]
stop = 1.05
step = 0.1
[components.a]
fmu = "{Foreign}"
[components.f]
fmu = "{FirstOrder}"
every = 2
[components.g]
fmu = "{Gain}"
connections = ["a.x -> g.u"]
[recording]
variables = ["a.x", "a.counter", "f.y", "g.y"]
"#;

#[test]
fn a_stop_time_the_step_does_not_divide_ends_with_a_shorter_step_at_exactly_stop() {
    let (_dir, path) = system(SHORT_LAST_STEP);
    let (o, out) = run(&path, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (header, rows) = read_csv(&out.join("results.csv"));
    let t = column(&header, &rows, "time");
    assert_eq!(t.len(), 12);
    assert_eq!(t[10], 1.0);
    assert_eq!(*t.last().unwrap(), 1.05);
    let last = |name| *column(&header, &rows, name).last().unwrap();
    assert!((last("a.x") - 2.05).abs() < 1e-15, "{}", last("a.x"));
    assert_eq!(last("a.counter"), 11.0);
    assert_eq!(last("g.y"), last("a.x"));
    // f stepped 0.2 s at a time to 1 s, then 0.05 s: y = exp(-1.05).
    assert!((last("f.y") - (-1.05f64).exp()).abs() < 1e-15, "{}", last("f.y"));
    assert_eq!(summary(&out)["time_reached"], 1.05);
}

/// `Gain.fmu` repackaged with canHandleVariableCommunicationStepSize false.
fn fixed_step_gain(dir: &Path) -> String {
    let mut archive = zip::ZipArchive::new(std::fs::File::open(fmu("Gain")).unwrap()).unwrap();
    let path = dir.join("FixedGain.fmu");
    let mut out = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).unwrap();
        let name = entry.name().unwrap().into_owned();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).unwrap();
        if name == "modelDescription.xml" {
            let text = String::from_utf8(bytes).unwrap();
            let flag = "canHandleVariableCommunicationStepSize=\"true\"";
            assert!(text.contains(flag));
            bytes = text.replace(flag, "canHandleVariableCommunicationStepSize=\"false\"").into();
        }
        out.start_file(name, zip::write::SimpleFileOptions::default()).unwrap();
        out.write_all(&bytes).unwrap();
    }
    out.finish().unwrap();
    path.to_string_lossy().into_owned()
}

#[test]
fn a_shorter_last_step_is_refused_naming_the_units_that_cannot_take_it() {
    let (dir, path) = system(SHORT_LAST_STEP);
    let fixed = fixed_step_gain(dir.path());
    let text = std::fs::read_to_string(&path).unwrap().replace(&fmu("Gain"), &fixed);
    std::fs::write(&path, text).unwrap();
    for o in [agvsim(&["check", path.to_str().unwrap()]), run(&path, &[]).0] {
        let message = stderr(&o);
        assert!(!o.status.success(), "accepted: {message}");
        assert!(message.contains("does not divide stop - start = 1.05 s"), "{message}");
        assert!(message.contains("the last step would be 0.05"), "{message}");
        assert!(message.contains("'g' cannot change the step size"), "{message}");
        assert!(!message.contains("'a'") && !message.contains("'f'"), "{message}");
    }
    // With a step that divides the span it runs.
    let (o, _) = run(&path, &["--stop", "1.0"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

//! Every plot of every shipped system, drawn: a title, and each variable's
//! unit as its FMU's modelDescription declares it on the axes; a plot of
//! three units is refused by its file and line.

mod common;

use agvsim_engine::load::{self, Overrides};
use common::{project_system, run, stderr, system};
use fmi2::import::FmuArchive;
use std::collections::HashMap;
use std::path::Path;

/// The shipped systems (`systems/*.toml`).
fn shipped() -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../systems");
    let mut files: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|f| f.ends_with(".toml"))
        .collect();
    files.sort();
    files
}

/// The SVG's `<text>` elements' contents, trimmed, with the entities the
/// backend writes put back.
fn svg_texts(path: &Path) -> Vec<String> {
    let svg = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    svg.split("<text")
        .skip(1)
        .filter_map(|t| Some(t.split_once('>')?.1.split_once("</text>")?.0.trim().to_owned()))
        .map(|t| t.replace("&amp;", "&").replace("&lt;", "<").replace("&gt;", ">"))
        .collect()
}

#[test]
fn every_shipped_plot_has_a_title_and_the_units_its_fmus_declare() {
    for file in shipped() {
        let (_dir, path) = project_system(&file, &[]);
        let (out, results) = run(&path, &["--stop", "0.05"]);
        assert!(out.status.success(), "{file}: {}", stderr(&out));
        let system = load::load(&path, &Overrides::default()).unwrap();
        let mut units: HashMap<String, FmuArchive> = HashMap::new();
        for c in &system.components {
            units.insert(c.name.clone(), FmuArchive::read(&c.fmu).unwrap());
        }
        assert!(!system.plots.is_empty(), "{file} has no plots");
        for plot in &system.plots {
            let texts = svg_texts(&results.join(&plot.file));
            // The default title is the file's name in words.
            let stem = plot.file.file_stem().unwrap().to_string_lossy().replace('_', " ");
            let title = plot.title.clone().unwrap_or(stem);
            assert!(
                texts.iter().any(|t| t.to_lowercase() == title.to_lowercase()),
                "{file}: {} has no title '{title}'",
                plot.file.display()
            );
            for e in plot.y.iter().chain(&plot.x) {
                let md = units[&e.component].model_description();
                let unit = md.variable(&e.variable).and_then(|v| v.unit()).unwrap_or("");
                if !unit.is_empty() {
                    assert!(
                        texts.iter().any(|t| t.ends_with(&format!("[{unit}]"))),
                        "{file}: {} does not give {e}'s unit [{unit}]",
                        plot.file.display()
                    );
                }
            }
            if plot.x.is_empty() {
                let time = texts.iter().any(|t| t == "time [s]");
                assert!(time, "{file}: {}", plot.file.display());
            }
        }
    }
}

/// The closed loop's plots, by hand: what each axis must say.
#[test]
fn the_closed_loops_axes_say_what_they_show() {
    let (_dir, path) = project_system("closed_loop.toml", &[]);
    let (out, results) = run(&path, &["--stop", "0.05"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let has = |plot: &str, texts: &[&str]| {
        let got = svg_texts(&results.join(plot));
        for t in texts {
            assert!(got.iter().any(|g| g == t), "{plot} has no '{t}': {got:?}");
        }
    };
    has("motor_speeds.svg", &["Motor speeds", "Motor speeds [rad/s]", "time [s]"]);
    has("currents.svg", &["Currents", "motor_L.i_a, motor_R.i_a [A]"]);
    has("voltages.svg", &["ctrl_L.V_a, ctrl_R.V_a [V]"]);
    has("path.svg", &["Nominal and real paths", "x [m]", "y [m]", "start"]);
}

#[test]
fn a_plot_of_three_units_is_refused_by_its_file_and_line() {
    let (_dir, path) = system(
        r#"
[experiment]
stop = 0.01
step = 1e-3

[components.m]
fmu = "{BldcMotor}"

[[plots]]
file = "mixed.svg"
y = ["m.i_a", "m.tau_m", "m.emf"]
"#,
    );
    let (out, _) = run(&path, &[]);
    assert!(!out.status.success());
    let err = stderr(&out);
    assert!(err.contains("system.toml:9"), "{err}");
    assert!(
        err.contains("m.i_a [A]") && err.contains("m.tau_m [N.m]") && err.contains("m.emf [V]"),
        "{err}"
    );
}

//! `report.html`: every run writes one self-contained page with the
//! system, the experiment, how the run ended, its plots inline and links
//! to its files.

mod common;

use common::{project_system, run, stderr, system};

#[test]
fn a_run_writes_a_self_contained_report_with_its_system_and_plots() {
    let (_dir, path) = project_system("closed_loop.toml", &[]);
    let (out, dir) = run(&path, &["--stop", "0.2", "--set", "ctrl_L.K=20"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    for heading in ["How the run ended", "Experiment", "System", "Plots", "Files"] {
        assert!(html.contains(&format!("<h2>{heading}</h2>")), "no {heading}");
    }
    // Every plot inline, by its title.
    assert_eq!(html.matches("<svg").count(), 7, "closed_loop.toml has 7 plots");
    assert!(html.contains("Nominal and real paths") && html.contains("Motor speeds"));
    // What the system and the command line set against the FMU's defaults.
    assert!(html.contains("castor_friction = true (false)"), "the body's setting");
    assert!(html.contains("K = 20 (23.75)"), "the --set against the FMU's start value");
    assert!(html.contains("<td>completed</td>") && html.contains("0.2 s of 0.2 s"));
    assert!(
        html.contains("<a href=\"results.csv\">") && html.contains("<a href=\"summary.json\">")
    );
    // Self-contained: no script, no stylesheet or image fetched, no remote link.
    for needle in ["<script", "<link", "src=", "href=\"http", "url("] {
        assert!(!html.contains(needle), "the report holds {needle}");
    }
    // summary.json names it among the run's files.
    let summary = common::summary(&dir);
    assert!(summary["files"].as_array().unwrap().iter().any(|f| f == "report.html"));
}

#[test]
fn a_failed_run_still_writes_its_report_with_the_error() {
    let (_dir, path) = system(
        r#"
[experiment]
stop = 1.0
step = 0.1

[components.f]
fmu = "{Failing}"
parameters = { t_fail = 0.35 }
"#,
    );
    let (out, dir) = run(&path, &[]);
    assert!(!out.status.success());
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(html.contains("<td>failed</td>") && html.contains("<td>error</td>"), "{html}");
    // The FMU's own message at fmi2Error, as it logged it.
    assert!(html.contains("<td>f</td><td>fmi2Error</td><td>fmi2DoStep at t = 0.3"), "{html}");
    // The failed step began at 0.3 s (three steps of 0.1 s, summed).
    assert!(html.contains("<td>0.3") && html.contains(" s of 1 s</td>"), "{html}");
}

#[test]
fn the_domain_commands_write_their_report_too() {
    let dir = tempfile::tempdir().unwrap();
    for (args, svgs, file) in [
        (vec!["inverse", "--profile", "test4"], 5, "inverse.csv"),
        (vec!["design"], 5, "controller.toml"),
    ] {
        let out = dir.path().join(args[0]);
        let mut all = args.clone();
        all.extend(["--out", out.to_str().unwrap()]);
        let o = common::agvsim(&all);
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        let html = std::fs::read_to_string(out.join("report.html")).unwrap();
        assert_eq!(html.matches("<svg").count(), svgs, "{args:?}");
        assert!(html.contains(&format!("<a href=\"{file}\">")), "{args:?}");
        // What the command printed is the page's summary.
        let printed = String::from_utf8_lossy(&o.stdout).lines().next().unwrap().to_owned();
        let escaped = printed.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;");
        assert!(html.contains(&escaped.replace('"', "&quot;")), "{args:?}: {printed}");
    }
}

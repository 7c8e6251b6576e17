//! Every invalid system is refused before it runs, with a message that
//! names the file, the line and the variable, and a non-zero exit; a unit
//! that fails mid-run stops the run with its name, the time and its logged
//! message, leaving every row recorded before the failure.
mod common;

use common::{column, read_csv, refused_by_both, run, stderr, system};

/// Two FirstOrder units `a`, `b` and a Gearbox `gear`; `connections` is
/// written on line 12 of system.toml.
fn with(connections: &str, extra: &str) -> String {
    format!(
        r#"[experiment]
stop = 1.0
step = 0.1
[components.a]
fmu = "{{FirstOrder}}"
[components.b]
fmu = "{{FirstOrder}}"
{extra}
[components.gear]
fmu = "{{Gearbox}}"
[recording]
connections = [{connections}]
"#
    )
    .replace("[recording]\nconnections", "\nconnections")
}

/// Asserts that checking and running the system both fail with `needle`.
fn refused(toml: &str, needle: &str) {
    let (_dir, path) = system(toml);
    refused_by_both(&path, &[], needle);
}

#[test]
fn unknown_components_and_variables_are_named_with_their_line() {
    refused(
        &with(r#""nope.y -> b.u""#, ""),
        "system.toml:12: unknown component 'nope' in 'nope.y'",
    );
    refused(
        &with(r#""a.zz -> b.u""#, ""),
        "system.toml:12: unknown variable 'zz' in 'a.zz': FirstOrder has no such variable",
    );
}

#[test]
fn connections_must_run_from_an_output_to_an_input_driven_once() {
    refused(&with(r#""a.y -> b.y""#, ""), "'b.y' is an output, not an input");
    refused(&with(r#""a.u -> b.u""#, ""), "'a.u' is an input, not an output");
    refused(
        &with("\"a.y -> b.u\", \"gear.tau_w -> b.u\"", ""),
        "input 'b.u' is driven twice (first at",
    );
}

#[test]
fn types_must_match_across_a_connection() {
    refused(
        &with(r#""gear.stiction -> b.u""#, ""),
        "'gear.stiction' is a Boolean but 'b.u' is a Real",
    );
    refused(
        &with(r#"{ from = "gear.stiction", to = "b.u", factor = 2.0 }"#, ""),
        "is a Boolean but",
    );
}

#[test]
fn settings_must_be_parameters_or_inputs_within_their_range() {
    refused(
        &with("", "parameters = { y = 1.0 }"),
        "system.toml:8: 'b.y' cannot take a start value: it is an output with initial=\"calculated\"",
    );
    refused(&with("", "inputs = { k = 1.0 }"), "'b.k' is not an input");
    refused(&with("", "parameters = { k = -1.0 }"), "system.toml:8: 'b.k': -1 is outside [0, inf]");
    refused(
        &with("", "parameters = { k = true }"),
        "'b.k': true is not a value of a Real variable",
    );
}

#[test]
fn the_experiment_must_be_consistent() {
    // A step that does not divide the span is refused only for units that
    // cannot take a shorter last step: tests/foreign.rs.
    refused(&with("", "every = 3"), "every = 3 does not divide the 10 macro steps");
    // More steps than a double counts exactly (2^53) are refused, not
    // saturated or wrapped.
    refused(
        &with("", "").replace("stop = 1.0", "stop = 1e20"),
        "experiment: stop - start = 1e20 s is 1e21 steps of 0.1 s, more than the 2^53",
    );
    refused(
        &with("", "").replace("step = 0.1", "step = 0.1\nalgorithm = \"newton\""),
        "system.toml:4: unknown algorithm 'newton'",
    );
}

#[test]
fn syntax_errors_unknown_keys_and_missing_files_are_reported() {
    refused(&with("", "colour = 3"), "system.toml:");
    refused(&with("", "").replace("[experiment]", "[experiment\n"), "system.toml:1");
    refused(&with("", "").replace("{FirstOrder}", "/no/such.fmu"), "component 'a': /no/such.fmu");
    let (_dir, path) = system(&with("", ""));
    let out = run(&path, &["--set", "nobody.k=1"]).0;
    assert!(
        !out.status.success()
            && stderr(&out).contains("--set nobody.k=1: unknown component 'nobody'"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn an_unresolvable_algebraic_loop_is_reported_with_its_variables() {
    let (_dir, path) = system(
        r#"[components.g]
fmu = "{Gain}"
parameters = { K = 2.0 }
connections = [{ from = "g.y", to = "g.u", offset = 1.0 }]
"#,
    );
    let out = run(&path, &[]).0;
    assert!(!out.status.success());
    assert!(
        stderr(&out).contains("algebraic loop not resolved in 100 iterations"),
        "{}",
        stderr(&out)
    );
    assert!(stderr(&out).contains("g.y -> g.u"), "{}", stderr(&out));
}

#[test]
fn a_failing_unit_stops_the_run_keeps_every_row_before_it_and_says_so_in_the_summary() {
    let (_dir, path) = system(
        r#"[experiment]
stop = 1.0
step = 0.1
[components.src]
fmu = "{FirstOrder}"
[components.f]
fmu = "{Failing}"
parameters = { t_fail = 0.5 }
connections = ["src.y -> f.u"]
"#,
    );
    let (out, dir) = run(&path, &[]);
    assert!(!out.status.success());
    let message = stderr(&out);
    assert!(message.contains("component 'f' failed at t = 0.5 s"), "{message}");
    assert!(message.contains("failing on purpose at t = 0.5 s"), "{message}");
    let (header, rows) = read_csv(&dir.join("results.csv"));
    let t = column(&header, &rows, "time");
    assert_eq!(t, [0.0, 0.1, 0.2, 0.30000000000000004, 0.4, 0.5]);
    // The rows are whole: src.y = exp(-t) up to the failure.
    for (t, y) in t.iter().zip(column(&header, &rows, "src.y")) {
        assert!((y - (-t).exp()).abs() < 1e-15, "{t} {y}");
    }
    // summary.json names the failure and the time the last row has.
    let s = common::summary(&dir);
    assert_eq!(s["status"], "failed");
    assert_eq!(s["component"], "f");
    assert_eq!(s["time_reached"], 0.5);
    let error = s["error"].as_str().unwrap();
    assert!(error.contains("failing on purpose at t = 0.5 s"), "{error}");
}

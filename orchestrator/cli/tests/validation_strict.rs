//! What `check` accepts, `run` runs: every value that the run, the FMU or
//! FMI 2.0 would refuse is refused by `check` first, naming the file and
//! line (or the command-line option) and the variable; plots stay inside
//! `--out`; and what is valid but overridden is warned about.
mod common;

use common::{agvsim, column, fmu, read_csv, refused_by_both, run, stderr, system, zipped};
use std::path::Path;

/// Two Gains, a -> b; `[experiment]` ends on line 3, a's parameters are on
/// line 6, the connection on line 9.
const PAIR: &str = r#"[experiment]
stop = 1.0
step = 0.1
[components.a]
fmu = "{Gain}"
parameters = { K = 2.0 }
[components.b]
fmu = "{Gain}"
connections = ["a.y -> b.u"]
"#;

fn refused(toml: &str, extra: &[&str], needle: &str) {
    let (_dir, path) = system(toml);
    refused_by_both(&path, extra, needle);
}

fn check(path: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["check", path.to_str().unwrap()];
    args.extend_from_slice(extra);
    agvsim(&args)
}

#[test]
fn non_finite_start_values_factors_and_offsets_are_refused_by_check() {
    let k = |v: &str| PAIR.replace("K = 2.0", &format!("K = {v}"));
    refused(&k("nan"), &[], "system.toml:6: 'a.K': NaN is not a finite number");
    refused(&k("-inf"), &[], "system.toml:6: 'a.K': -inf is not a finite number");
    refused(PAIR, &["--set", "a.K=inf"], "--set: 'a.K': inf is not a finite number");
    let link = |extra: &str| {
        PAIR.replace(r#""a.y -> b.u""#, &format!(r#"{{ from = "a.y", to = "b.u", {extra} }}"#))
    };
    refused(
        &link("factor = inf"),
        &[],
        "system.toml:9: connection a.y -> b.u: factor = inf is not a finite number",
    );
    refused(
        &link("offset = nan"),
        &[],
        "system.toml:9: connection a.y -> b.u: offset = NaN is not a finite number",
    );
}

#[test]
fn initialization_and_thread_settings_must_be_usable() {
    let with = |line: &str| PAIR.replace("step = 0.1\n", &format!("step = 0.1\n{line}\n"));
    refused(
        &with("tolerance = nan"),
        &[],
        "system.toml:4: experiment.tolerance = NaN must be a finite number >= 0",
    );
    refused(
        &with("tolerance = -1e-9"),
        &[],
        "system.toml:4: experiment.tolerance = -1e-9 must be a finite number >= 0",
    );
    refused(
        &with("max_iterations = 0"),
        &[],
        "system.toml:4: experiment.max_iterations = 0 must be at least 1",
    );
    refused(
        &with("threads = 5"),
        &[],
        "system.toml:4: experiment.threads = 5 must be from 1 to the system's 2 components",
    );
    // The option, not the file, is blamed for what the option set.
    refused(
        &with("threads = 2"),
        &["--threads", "1000000"],
        "--threads: experiment.threads = 1000000 must be from 1 to the system's 2 components",
    );
    refused(PAIR, &["--threads", "0"], "--threads: experiment.threads = 0 must be from 1");
    let (_dir, path) = system(PAIR);
    let out = check(&path, &["--algorithm", "jacobi", "--threads", "2"]);
    assert!(out.status.success(), "{}", stderr(&out));
}

#[test]
fn an_empty_file_and_a_system_without_components_are_refused() {
    refused("", &[], "system.toml: the file is empty");
    refused("[experiment]\nstop = 1.0\n", &[], "system.toml: the system has no components");
}

#[test]
fn errors_in_stop_and_step_blame_the_option_that_set_them() {
    refused(
        PAIR,
        &["--stop=-1"],
        "agvsim: --stop: experiment: stop = -1 s must be after start = 0 s",
    );
    refused(PAIR, &["--step", "0"], "agvsim: --step: experiment.step = 0 s must be positive");
    refused(
        &PAIR.replace("step = 0.1", "step = -0.1"),
        &[],
        "/system.toml:3: experiment.step = -0.1 s must be positive",
    );
    // Tiny steps print in exponent form, not in 300 digits.
    refused(PAIR, &["--step", "1e-300"], "--step: experiment: stop - start = 1e0 s is 9.999999999999999e299 steps of 1e-300 s, more than the 2^53");
    let (_dir, path) = system(PAIR);
    let out = check(&path, &["--stop", "1e-290", "--step", "1e-300"]);
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(text.contains("10000000000 steps of 1e-300 s: ok"), "{text}{}", stderr(&out));
}

#[test]
fn a_start_value_a_connection_replaces_is_warned_about() {
    let toml = PAIR.replace("K = 2.0 }", "K = 2.0 }\ninputs = { u = 1.5 }");
    let (_dir, path) = system(&toml.replace(
        "fmu = \"{Gain}\"\nconnections",
        "fmu = \"{Gain}\"\ninputs = { u = 7.0 }\nconnections",
    ));
    let replaced = "of input 'b.u' is replaced by the connection a.y -> b.u";
    for (extra, at, value) in
        [(&[][..], "system.toml:10", "7"), (&["--set", "b.u=5"], "--set", "5")]
    {
        let (out, dir) = run(&path, extra);
        assert!(out.status.success(), "{}", stderr(&out));
        let message = stderr(&out);
        let warning = format!("{at}: the start value {value} {replaced} (");
        assert!(message.contains(&warning), "{warning}: {message}");
        assert!(message.contains("/system.toml:11) at initialization"), "{message}");
        // The connection wins: b.y = a.y = 2 * 1.5, never 5 or 7.
        let (header, rows) = read_csv(&dir.join("results.csv"));
        assert!(column(&header, &rows, "b.y").iter().all(|&y| y == 3.0));
    }
}

/// Gain repackaged in `dir` with its model description edited by `edit`.
fn gain_with(dir: &Path, edit: impl Fn(&str) -> String) -> String {
    let path = dir.join("Edited.fmu");
    zipped::repackage(&fmu("Gain"), &path, edit);
    path.to_string_lossy().into_owned()
}

#[test]
fn integers_beyond_fmi2_integer_are_refused_with_the_variable_and_the_range() {
    let dir = tempfile::tempdir().unwrap();
    // An Integer parameter n added to Gain's variables.
    let gain = gain_with(dir.path(), |md| {
        md.replace("</ModelVariables>", "<ScalarVariable name=\"n\" valueReference=\"10\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\"><Integer start=\"1\"/></ScalarVariable>\n</ModelVariables>")
    });
    let toml = |n: &str| {
        PAIR.replace(
            "\"{Gain}\"\nparameters = { K = 2.0 }",
            &format!("\"{gain}\"\nparameters = {{ n = {n} }}"),
        )
    };
    let range = "is outside the range of an FMI 2.0 Integer (fmi2Integer, 32 bits): [-2147483648, 2147483647]";
    refused(&toml("4294967297"), &[], &format!("system.toml:6: 'a.n': 4294967297 {range}"));
    refused(&toml("-2147483649"), &[], &format!("system.toml:6: 'a.n': -2147483649 {range}"));
    refused(&toml("1"), &["--set", "a.n=2147483648"], &format!("--set: 'a.n': 2147483648 {range}"));
    let (_d, path) = system(&toml("2147483647"));
    let out = check(&path, &["--set", "a.n=-2147483648"]);
    assert!(out.status.success(), "{}", stderr(&out));
}

#[test]
fn an_fmu_instantiable_once_per_process_may_have_one_component_only() {
    let dir = tempfile::tempdir().unwrap();
    let once = gain_with(dir.path(), |md| {
        md.replace(
            "canBeInstantiatedOnlyOncePerProcess=\"false\"",
            "canBeInstantiatedOnlyOncePerProcess=\"true\"",
        )
    });
    let toml = PAIR.replace("{Gain}", &once);
    refused(&toml, &[], "system.toml:7: components 'a', 'b' are instances of Gain (guid {");
    refused(&toml, &[], "whose modelDescription sets canBeInstantiatedOnlyOncePerProcess=\"true\"");
    // One component of it runs: y = K u with u = 1.5.
    let one = "[experiment]\nstop = 0.2\nstep = 0.1\n[components.a]\nfmu = \"{F}\"\nparameters = { K = 2.0 }\ninputs = { u = 1.5 }\n".replace("{F}", &once);
    let (_d, path) = system(&one);
    let (out, dir) = run(&path, &[]);
    assert!(out.status.success(), "{}", stderr(&out));
    let (header, rows) = read_csv(&dir.join("results.csv"));
    assert_eq!(column(&header, &rows, "a.y"), [3.0, 3.0, 3.0]);
}

#[test]
fn only_variables_fmi2_lets_a_master_set_take_start_values() {
    let calculated = "cannot take a start value: it is an output with initial=\"calculated\", which the FMU computes at initialization";
    refused(
        &PAIR.replace("K = 2.0", "y = 1.0"),
        &[],
        &format!("system.toml:6: 'a.y' {calculated}"),
    );
    refused(PAIR, &["--set", "b.y=1"], &format!("--set: 'b.y' {calculated}"));
}

#[test]
fn an_output_with_an_exact_start_takes_a_start_value_before_initialization() {
    // Foreign's x is an output with initial="exact": x(t) = x0 + k t, x0
    // its start; counter (Integer, exact) counts the steps from its start.
    let toml = "[experiment]\nstop = 1.0\nstep = 0.1\n[components.f]\nfmu = \"{Foreign}\"\nparameters = { x = 3.0, k = 0.5, counter = 5 }\n[recording]\nvariables = [\"f.x\", \"f.counter\"]\n";
    let (_d, path) = system(toml);
    for (extra, x0) in [(&[][..], 3.0), (&["--set", "f.x=-2"][..], -2.0)] {
        let (out, dir) = run(&path, extra);
        assert!(out.status.success(), "{}", stderr(&out));
        let (header, rows) = read_csv(&dir.join("results.csv"));
        let (t, x) = (column(&header, &rows, "time"), column(&header, &rows, "f.x"));
        assert_eq!(t.len(), 11);
        for (t, x) in t.iter().zip(&x) {
            assert!((x - (x0 + 0.5 * t)).abs() < 1e-14, "x({t}) = {x}, not {x0} + 0.5 t");
        }
        let counter = column(&header, &rows, "f.counter");
        assert_eq!(counter, (5..=15).map(f64::from).collect::<Vec<_>>());
    }
    let range = "is outside the range of an FMI 2.0 Integer";
    refused(
        &toml.replace("counter = 5", "counter = 4294967297"),
        &[],
        &format!("system.toml:6: 'f.counter': 4294967297 {range}"),
    );
    refused(
        toml,
        &["--set", "f.level=2"],
        "--set: 'f.level' cannot take a start value: it is an output with initial=\"calculated\"",
    );
}

/// PAIR with a plot of b.y into `file`, written on line 10.
fn plotted(file: &str) -> String {
    format!("{PAIR}[[plots]]\nfile = \"{file}\"\ny = [\"b.y\"]\n")
}

#[test]
fn plot_files_stay_inside_the_output_directory_and_off_its_results() {
    let outside = "must be a relative path inside the output directory";
    for file in ["../../x.svg", "/tmp/agvsim-absolute.svg", "sub/../../x.svg", ".", ""] {
        refused(&plotted(file), &[], &format!("system.toml:10: plot file '{file}' {outside}"));
    }
    refused(
        &plotted("results.csv"),
        &[],
        "system.toml:10: plot file 'results.csv' would overwrite the run's results.csv",
    );
    refused(
        &plotted("./summary.json"),
        &[],
        "plot file './summary.json' would overwrite the run's summary.json",
    );
    let twice = format!("{}[[plots]]\nfile = \"./p.svg\"\ny = [\"a.y\"]\n", plotted("p.svg"));
    refused(&twice, &[], "system.toml:13: plot file './p.svg' is also the file of the plot at /");
    refused(&twice, &[], "is also the file of the plot at /tmp/");
    refused(&twice, &[], "/system.toml:10\n");
    // Nothing was written outside --out (dir/out) by the refused runs.
    let (dir, path) = system(&plotted("../x.svg"));
    let _ = run(&path, &[]);
    assert!(!dir.path().join("x.svg").exists() && !dir.path().join("out/results.csv").exists());
}

#[test]
fn a_plot_into_a_subdirectory_of_out_is_drawn_there() {
    let (_dir, path) = system(&plotted("plots/deep/b.svg"));
    assert!(check(&path, &[]).status.success());
    let (out, dir) = run(&path, &[]);
    assert!(out.status.success(), "{}", stderr(&out));
    let svg = std::fs::read_to_string(dir.join("plots/deep/b.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("b.y"), "{svg}");
}

#[test]
fn check_reads_the_descriptions_and_only_run_unpacks_the_fmus() {
    // `check` needs the model descriptions alone: read from the zip, with
    // nothing put into the FMU cache; `run` unpacks each archive there.
    let (dir, path) = system(PAIR);
    let cache = dir.path().join("cache");
    let with_cache = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_agvsim"))
            .args(args)
            .env("AGVSIM_CACHE", &cache)
            .output()
            .unwrap()
    };
    let entries = || std::fs::read_dir(&cache).map_or(0, |d| d.count());
    let check = with_cache(&["check", path.to_str().unwrap()]);
    assert!(check.status.success(), "{}", stderr(&check));
    assert_eq!(entries(), 0, "check unpacked into {}", cache.display());
    let out = dir.path().join("out");
    let run =
        with_cache(&["run", path.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"]);
    assert!(run.status.success(), "{}", stderr(&run));
    assert_eq!(entries(), 1, "one Gain.fmu, unpacked once for both components");
}

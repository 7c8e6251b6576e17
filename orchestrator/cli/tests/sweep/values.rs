//! What the cases are and what the runs measure: grids against the
//! analytic solution, the samplers, robot quantities, failures, bad files
//! and plots.
use crate::common::stderr;
use crate::*;

#[test]
fn a_grid_crosses_its_dimensions_and_the_final_values_are_the_analytic_ones() {
    let (dir, file) = sweep_dir(FIRST_ORDER, GRID);
    let out = dir.path().join("out");
    let o = sweep(&file, &out, &["--jobs", "2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let rows = runs(&out);
    assert_eq!(rows.len(), 12);
    let mut seen = Vec::new();
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(number(r, "index"), i as f64);
        let (k, x0, stop) = (number(r, "src.k"), number(r, "src.x0"), number(r, "stop"));
        seen.push((k, x0, stop));
        // x(t) = x0 exp(-k t), integrated exactly by the unit.
        let end = x0 * (-k * stop).exp();
        assert!((number(r, "y_end") - end).abs() < 1e-12, "{r:?}");
        assert_eq!(number(r, "y_min"), number(r, "y_end"), "a decay is least at its end");
        assert!((number(r, "y_min.t") - stop).abs() < 1e-9, "{r:?}");
        // y > 0.4 until ln(x0 / 0.4) / k, counted per 10 ms interval.
        let holds = ((x0 / 0.4_f64).ln() / k).clamp(0.0, stop);
        assert!((number(r, "above") - holds).abs() <= 0.01 + 1e-9, "{r:?}: {holds}");
        assert_eq!(r["status"], "completed");
        assert_eq!(r["verdict"], if end < 0.3 { "pass" } else { "fail" }, "{r:?}");
        assert_eq!(r["violated"], if end < 0.3 { "" } else { "y_end < 0.3" });
        assert_eq!(r["hash"].len(), 16);
    }
    // The first dimension varies slowest.
    assert_eq!(seen[0], (0.5, 1.0, 0.5));
    assert_eq!(seen[1], (0.5, 1.0, 1.2));
    assert_eq!(seen[2], (0.5, 3.0, 0.5));
    assert_eq!(seen[11], (2.5, 3.0, 1.2));
    let s = json(&out);
    let passed = rows.iter().filter(|r| r["verdict"] == "pass").count();
    assert_eq!(s["passed"], passed);
    assert_eq!(s["failed"], 12 - passed);
    assert_eq!(
        (s["errored"].as_u64(), s["cases"].as_u64(), s["runs"].as_u64()),
        (Some(0), Some(12), Some(12))
    );
    assert_eq!(s["agvsim"], env!("CARGO_PKG_VERSION"));
    assert_eq!(s["sweep"]["text"], GRID);
    // Zipped, k and x0 vary together: 3 pairs.
    let zipped = GRID
        .replace("values = [1, 3]", "values = [1, 3, 5]\nzip = \"a\"")
        .replace("values = [0.5, 1.0, 2.5]", "values = [0.5, 1.0, 2.5]\nzip = \"a\"");
    let (_d, file) = sweep_dir(FIRST_ORDER, &zipped);
    let cases = list(&file, &[]);
    assert_eq!(cases.len(), 6);
    assert_eq!(
        (listed(&cases, 0), listed(&cases, 1)),
        (vec![0.5, 0.5, 1.0, 1.0, 2.5, 2.5], vec![1.0, 1.0, 3.0, 3.0, 5.0, 5.0])
    );
}

#[test]
fn a_latin_hypercube_has_one_sample_per_stratum_in_each_dimension() {
    let n = 20;
    let text = format!(
        "system = \"system.toml\"\nseed = 3\n[[dimension]]\nvariable = \"src.k\"\nuniform = [2.0, 4.0]\nsamples = {n}\nlatin = true\nzip = \"l\"\n\
         [[dimension]]\nvariable = \"src.x0\"\nlog_uniform = [1.0, 100.0]\nsamples = {n}\nlatin = true\nzip = \"l\"\n\
         [[dimension]]\nvariable = \"src.g\"\nnormal = [0.0, 1.0]\nsamples = {n}\nlatin = true\nzip = \"l\"\n"
    );
    let (_d, file) = sweep_dir(FIRST_ORDER, &text);
    let cases = list(&file, &[]);
    assert_eq!(cases.len(), n);
    let strata = |values: Vec<f64>, to_unit: &dyn Fn(f64) -> f64| {
        let mut s: Vec<usize> =
            values.iter().map(|&v| (to_unit(v) * n as f64).floor() as usize).collect();
        s.sort();
        s
    };
    let all: Vec<usize> = (0..n).collect();
    assert_eq!(strata(listed(&cases, 0), &|k| (k - 2.0) / 2.0), all);
    assert_eq!(strata(listed(&cases, 1), &|x| x.log10() / 2.0), all);
    // The normal's strata through its CDF, Phi(z) = (1 + erf(z / sqrt 2)) / 2;
    // erf by Abramowitz & Stegun 7.1.26 (|error| < 1.5e-7).
    let phi = |z: f64| {
        let x = z.abs() / 2f64.sqrt();
        let t = 1.0 / (1.0 + 0.3275911 * x);
        let poly = t
            * (0.254829592
                + t * (-0.284496736 + t * (1.421413741 + t * (-1.453152027 + t * 1.061405429))));
        let erf = 1.0 - poly * (-x * x).exp();
        0.5 * (1.0 + erf.copysign(z))
    };
    assert_eq!(strata(listed(&cases, 2), &phi), all);
    // Not the identity pairing: the strata are shuffled apart per dimension.
    let pairs: Vec<(usize, usize)> = (listed(&cases, 0).iter().zip(listed(&cases, 1)))
        .map(|(k, x)| {
            (((k - 2.0) / 2.0 * n as f64) as usize, (x.log10() / 2.0 * n as f64) as usize)
        })
        .collect();
    assert!(pairs.iter().any(|(a, b)| a != b), "{pairs:?}");
}

#[test]
fn seeded_random_samples_are_reproducible_and_have_the_right_moments() {
    let text = |seed: u64| {
        format!(
            "system = \"system.toml\"\nseed = {seed}\n[[dimension]]\nvariable = \"src.k\"\nnormal = [3.0, 2.0]\nsamples = 4000\nzip = \"r\"\n\
             [[dimension]]\nvariable = \"src.x0\"\nuniform = [2.0, 4.0]\nsamples = 4000\nzip = \"r\"\n"
        )
    };
    let (_d, file) = sweep_dir(FIRST_ORDER, &text(11));
    let first = list(&file, &[]);
    assert_eq!(first, list(&file, &[]), "the same seed gives the same cases");
    let moments = |v: &[f64]| {
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (v.len() - 1) as f64;
        (mean, var.sqrt())
    };
    // Standard errors over 4000 samples: normal mean 0.032, sd 0.022;
    // uniform mean 0.009 (sd 2/sqrt 12 = 0.577).
    let (mean, sd) = moments(&listed(&first, 0));
    assert!((mean - 3.0).abs() < 0.13 && (sd - 2.0).abs() < 0.09, "{mean} {sd}");
    let u = listed(&first, 1);
    let (mean, sd) = moments(&u);
    assert!((mean - 3.0).abs() < 0.04 && (sd - 0.5774).abs() < 0.02, "{mean} {sd}");
    assert!(u.iter().all(|x| (2.0..4.0).contains(x)));
    let (_d2, other) = sweep_dir(FIRST_ORDER, &text(12));
    assert_ne!(listed(&list(&other, &[]), 0), listed(&first, 0), "another seed, other samples");
}

/// FirstOrder into Failing, which fails on the first step past t_fail.
const FAILING: &str = r#"[experiment]
stop = 1.0
step = 0.1
[components.src]
fmu = "{FirstOrder}"
[components.fail]
fmu = "{Failing}"
connections = ["src.y -> fail.u"]
"#;

#[test]
fn a_failing_case_is_recorded_with_its_error_and_the_others_complete() {
    let text = "system = \"system.toml\"\nkeep = \"failed\"\n[[dimension]]\nvariable = \"fail.t_fail\"\nvalues = [5.0, 0.45, 2.0]\n[[metric]]\nname = \"u_end\"\nfinal = \"fail.y\"\n";
    let (dir, file) = sweep_dir(FAILING, text);
    let out = dir.path().join("out");
    let o = sweep(&file, &out, &["--jobs", "2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let rows = runs(&out);
    assert_eq!(rows.len(), 3);
    assert_eq!(
        [&rows[0]["status"], &rows[1]["status"], &rows[2]["status"]],
        ["completed", "failed", "completed"]
    );
    assert_eq!(rows[1]["verdict"], "error");
    assert!(rows[1]["error"].contains("component 'fail' failed at t = 0.4 s"), "{:?}", rows[1]);
    // The rows up to the failure are the metric's: y = exp(-t) at 0.4 s.
    assert!((number(&rows[1], "u_end") - (-0.4f64).exp()).abs() < 1e-12, "{:?}", rows[1]);
    assert!((number(&rows[0], "u_end") - (-1.0f64).exp()).abs() < 1e-12);
    let s = json(&out);
    assert_eq!((s["passed"].as_u64(), s["errored"].as_u64()), (Some(2), Some(1)));
    // keep = "failed": only the failed case's results.csv stays.
    assert!(out.join("runs/1/results.csv").exists());
    assert!(!out.join("runs/0").exists() && !out.join("runs/2").exists());
}

/// `sweep` refuses `text` with an error containing each of `needles`.
fn refused(text: &str, needles: &[&str]) {
    let (dir, file) = sweep_dir(FIRST_ORDER, text);
    let o = sweep(&file, &dir.path().join("out"), &[]);
    assert!(!o.status.success());
    for n in needles {
        assert!(stderr(&o).contains(n), "{n:?} not in {}", stderr(&o));
    }
    assert!(!dir.path().join("out/runs.csv").exists());
}

#[test]
fn bad_sweep_files_are_refused_naming_the_file_the_line_and_the_key() {
    let head = "system = \"system.toml\"\n[[dimension]]\n";
    refused(
        &format!("{head}variable = \"src.k\"\nvalues = [1.0]\nstep = 3\n"),
        &["sweep.toml:5:", "unknown field `step`"],
    );
    refused(
        &format!("{head}variable = \"src.kk\"\nvalues = [1.0]\n"),
        &["sweep.toml:2:", "src.kk"],
    );
    refused(
        &format!("{head}variable = \"nope.k\"\nvalues = [1.0]\n"),
        &["sweep.toml:2:", "dimension 'nope.k'", "no component 'nope'"],
    );
    refused(
        &format!("{head}variable = \"src.k\"\nvalues = [1.0, 2.0]\nzip = \"z\"\n[[dimension]]\nvariable = \"src.x0\"\nvalues = [1.0]\nzip = \"z\"\n"),
        &["sweep.toml:6:", "dimension 'src.x0' (zip = \"z\") has 1 values, 'src.k' of the same zip has 2"],
    );
    refused(
        &format!("{head}variable = \"src.k\"\nuniform = [1.0, 2.0]\n"),
        &["sweep.toml:2:", "samples = N"],
    );
    refused(&format!("{head}variable = \"src.k\"\nvalues = [1.0]\n[[metric]]\nname = \"m\"\nfinal = \"src.z\"\n"), &["sweep.toml:5:", "metric 'm'", "'src.z' is not a recorded variable"]);
    refused(
        &format!("require = [\"q < 1\"]\n{head}variable = \"src.k\"\nvalues = [1.0]\n"),
        &["sweep.toml:1:", "no metric column 'q'"],
    );
    refused(
        &format!("{head}variable = \"src.k\"\nname = \"status\"\nvalues = [1.0]\n"),
        &["sweep.toml:2:", "'status' is a column of every sweep"],
    );
    refused(
        &format!("{head}variable = \"src.k\"\nvalues = [1.0]\n[[metric]]\nname = \"src.k\"\nfinal = \"src.y\"\n"),
        &["sweep.toml:5:", "metric 'src.k': the column 'src.k' is taken"],
    );
    refused(
        &format!("keep = \"some\"\n{head}variable = \"src.k\"\nvalues = [1.0]\n"),
        &["sweep.toml:1:", "keep = \"some\""],
    );
}

#[test]
fn a_robot_quantity_is_swept_in_every_unit_that_has_it() {
    // FirstOrder and Gain both have output.bias; the robot file binds it to both.
    let system = format!("robot = \"robot.toml\"\n{FIRST_ORDER}[components.gain]\nfmu = \"{{Gain}}\"\nparameters = {{ K = 2.0 }}\nconnections = [\"src.y -> gain.u\"]\n");
    let text = "system = \"system.toml\"\n[[dimension]]\nrobot = \"output.bias\"\nvalues = [0.5, -2.0]\n[[metric]]\nname = \"src_end\"\nfinal = \"src.y\"\n[[metric]]\nname = \"gain_end\"\nfinal = \"gain.y\"\n";
    let (dir, file) = sweep_dir(&system, text);
    std::fs::write(dir.path().join("robot.toml"), "[output]\nbias = 0.0\n").unwrap();
    let out = dir.path().join("out");
    let o = sweep(&file, &out, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let rows = runs(&out);
    for (r, bias) in rows.iter().zip([0.5, -2.0]) {
        assert_eq!(number(r, "robot.output.bias"), bias);
        let y = (-1.0f64).exp() + bias;
        assert!((number(r, "src_end") - y).abs() < 1e-12, "{r:?}");
        assert!((number(r, "gain_end") - (2.0 * y + bias)).abs() < 1e-12, "{r:?}");
    }
    let missing = text.replace("output.bias", "output.gain");
    std::fs::write(&file, missing).unwrap();
    let o = sweep(&file, &dir.path().join("out2"), &[]);
    assert!(
        stderr(&o).contains("sweep.toml:2: dimension 'robot.output.gain': the robot file"),
        "{}",
        stderr(&o)
    );
    assert!(stderr(&o).contains("has no quantity 'output.gain'"), "{}", stderr(&o));
}

#[test]
fn the_declared_plots_are_drawn_and_a_plot_of_an_unknown_column_is_refused() {
    let text = format!(
        "{GRID}[[plot]]\nfile = \"scatter.svg\"\nscatter = [\"src.k\", \"y_end\"]\n[[plot]]\nfile = \"lines.svg\"\nscatter = [\"src.k\", \"y_end\", \"stop\"]\n\
         [[plot]]\nfile = \"map.svg\"\nheatmap = [\"src.k\", \"stop\", \"y_end\"]\n[[plot]]\nfile = \"hist/y.svg\"\nhistogram = \"y_end\"\n"
    );
    // Only the map's two dimensions vary.
    let text = text.replace("values = [1, 3]", "values = [3]");
    let (dir, file) = sweep_dir(FIRST_ORDER, &text);
    let out = dir.path().join("out");
    let o = sweep(&file, &out, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));
    for f in ["scatter.svg", "lines.svg", "map.svg", "hist/y.svg"] {
        let svg = std::fs::read_to_string(out.join(f)).unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"), "{f}");
    }
    // The heat map: 3 x 2 cells, each failed one framed in red (4 px).
    let map = std::fs::read_to_string(out.join("map.svg")).unwrap();
    // Its axes: the stop time in s; FirstOrder's k and y declare no unit.
    assert!(map.contains("\nstop [s]\n") && map.contains("\nsrc.k\n"), "{map}");
    let failed = runs(&out).iter().filter(|r| r["verdict"] == "fail").count();
    assert!(failed > 0 && failed < 6, "{failed} failed");
    assert_eq!(map.matches("stroke=\"#D22828\"").count(), failed);
    // report.html: the counts, the sweep file, every plot inline, the links.
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(html.contains(&format!("6 of 6 cases run: {} passed, {failed} failed", 6 - failed)));
    assert!(html.contains("heatmap = [&quot;src.k&quot;, &quot;stop&quot;, &quot;y_end&quot;]"));
    assert_eq!(html.matches("<svg").count(), 4);
    assert!(html.contains("<a href=\"runs.csv\">") && html.contains("<a href=\"sweep.json\">"));
    refused(
        &text.replace("histogram = \"y_end\"", "histogram = \"y_end2\""),
        &["plot hist/y.svg: no column 'y_end2'"],
    );
}

/// `sweeps/controller.toml` at 10 and 60 ms: the ramp's figures reach
/// runs.csv and the requirements read their columns.
#[test]
fn the_controller_sweep_measures_eq_7_30_on_the_ch_7_4_ramp() {
    let (dir, system) = crate::common::project_system("closed_loop.toml", &[]);
    let project = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../sweeps/controller.toml");
    let text = std::fs::read_to_string(project).unwrap();
    let values = "values = [0.01, 0.015, 0.02, 0.025, 0.03, 0.035, 0.04, 0.045, 0.05, 0.055, 0.06]";
    assert_eq!(text.matches(values).count(), 2, "both drives' Ts");
    let text = text
        .replace("../systems/closed_loop.toml", system.file_name().unwrap().to_str().unwrap())
        .replace(values, "values = [0.01, 0.06]");
    let file = dir.path().join("controller.toml");
    std::fs::write(&file, text).unwrap();
    let out = dir.path().join("out");
    let o = sweep(&file, &out, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let rows = runs(&out);
    assert_eq!(rows.len(), 2);
    // Eq. 7.22 sets K so that the loop's velocity constant gives e_bar =
    // 1 rad/s on the 250 rad/s2 ramp; eq. 7.30's two lags (z/p = 4 each,
    // zeros at 0.004 and 0.0004 rad/s, far slower than the 0.5 s ramp)
    // divide that gain by 16 over the ramp, so the error nears 16 rad/s
    // when the sampling adds little (10 ms).
    let e = number(&rows[0], "ramp_L.error");
    assert!((e - 16.0).abs() < 0.05 * 16.0, "{e}");
    // Sampling six times slower costs phase: more overshoot, later settling.
    let (fine, coarse) = (&rows[0], &rows[1]);
    assert!(number(coarse, "ramp_L.overshoot_pct") > 2.0 * number(fine, "ramp_L.overshoot_pct"));
    assert!(number(coarse, "ramp_L.settling") > number(fine, "ramp_L.settling"));
    // The axes' units: Ts from SpeedController's modelDescription, the
    // overshoot in %, the settling time in s.
    let overshoot = std::fs::read_to_string(out.join("overshoot.svg")).unwrap();
    assert!(overshoot.contains("\nTs [s]\n"), "{overshoot}");
    assert!(overshoot.contains("\nramp_L.overshoot_pct [%]\n"), "{overshoot}");
    let settling = std::fs::read_to_string(out.join("settling.svg")).unwrap();
    assert!(settling.contains("\nramp_L.settling [s]\n"));
    let error = std::fs::read_to_string(out.join("ramp_error.svg")).unwrap();
    assert!(error.contains("\nramp_L.error [rad/s]\n"), "gear_L.omega_m's unit");
    for r in &rows {
        assert_eq!(r["verdict"], "fail", "the ramp error misses e_bar: {r:?}");
        assert!(r["violated"].contains("ramp_L.error <= 1"), "{r:?}");
        let settled = number(r, "ramp_L.settling");
        assert!(settled.is_finite() && settled < 0.5, "{r:?}");
    }
}

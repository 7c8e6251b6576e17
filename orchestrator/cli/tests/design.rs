//! `agvsim design` (issue 6): the report, the plots and the controller file
//! of the speed-controller design of ch. 7.3-7.4. The figures themselves are
//! tested against the thesis in `agv_models::loop_design`; here the command
//! must carry them, write what it promises, and read its own output back.
mod common;

use agv_models::loop_design::RobotPlant;
use agv_models::speed_controller::Controller;
use common::{agvsim, stderr};

/// Runs `agvsim design` with `args` into a new directory.
fn design(args: &[&str]) -> (std::process::Output, tempfile::TempDir) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("d");
    let mut all = vec!["design", "--out", out.to_str().unwrap()];
    all.extend_from_slice(args);
    (agvsim(&all), dir)
}

fn read(dir: &tempfile::TempDir, file: &str) -> String {
    std::fs::read_to_string(dir.path().join("d").join(file)).unwrap()
}

/// The table row of `figure`.
fn row<'a>(report: &'a str, figure: &str) -> &'a str {
    report.lines().find(|l| l.starts_with(&format!("| {figure} |"))).unwrap_or_else(|| {
        panic!("no row {figure} in\n{report}");
    })
}

/// The sampled margin of a table row (its last cell, a signed percentage)
/// as a fraction.
fn margin(row: &str) -> f64 {
    let cell = row.trim_end_matches('|').rsplit('|').next().unwrap().trim();
    cell.trim_end_matches('%').trim().parse::<f64>().unwrap_or_else(|e| panic!("{row}: {e}"))
        / 100.0
}

#[test]
fn eq_7_30_is_reported_with_its_plots_and_a_controller_file_that_reads_back() {
    let (out, dir) = design(&[]);
    assert!(out.status.success(), "{}", stderr(&out));
    let report = read(&dir, "report.md");
    assert_eq!(String::from_utf8_lossy(&out.stdout).lines().next(), report.lines().next());
    // Table 7.3's continuous crossover and the sampled loop's lost margins.
    assert!(row(&report, "crossover").contains("| 15.64 rad/s | pass |"), "{report}");
    // The sampled gain margin and its margin, (value - limit)/limit by hand
    // from the printed figures (four digits).
    let gain = row(&report, "gain margin");
    assert!(gain.contains("| >= 15.15 dB |") && gain.contains("| 8.164 dB | FAIL |"), "{gain}");
    assert!((margin(gain) - (8.164 - 15.15) / 15.15).abs() < 1e-3, "{gain}");
    // Eq. 7.24-7.25: the rise time asks omega_n >= 22.56 rad/s, the
    // settling time only 9.47 rad/s (the thesis prints both).
    assert!(
        report.contains("omega_nr >= 22.56, settling time: omega_ns >= 9.47; the rise time binds"),
        "{report}"
    );
    for svg in ["bode_magnitude.svg", "bode_phase.svg", "nichols.svg", "step.svg", "ramp.svg"] {
        let text = read(&dir, svg);
        assert!(text.contains("<polyline"), "{svg}");
    }
    assert!(read(&dir, "nichols.svg").contains("|S| = S_p"));
    let (controller, implementation) =
        Controller::from_toml(&read(&dir, "controller.toml")).unwrap();
    assert_eq!(controller, Controller::eq7_30());
    assert_eq!(implementation.Ts, Some(0.05));
    // The file as --controller gives the same table.
    let file = dir.path().join("d").join("controller.toml");
    let (again, dir2) = design(&["--controller", file.to_str().unwrap()]);
    assert!(again.status.success(), "{}", stderr(&again));
    let table =
        |r: &str| r.lines().filter(|l| l.starts_with('|')).map(str::to_owned).collect::<Vec<_>>();
    assert_eq!(table(&read(&dir2, "report.md")), table(&report));
}

#[test]
fn eq_7_29_sampled_at_50_ms_is_unstable() {
    let (out, dir) = design(&["--controller", "eq7.29"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let report = read(&dir, "report.md");
    let stable = row(&report, "slowest closed-loop decay rate").to_owned();
    assert!(stable.contains("| pass |") && stable.ends_with("| FAIL |  |"), "{stable}");
    // No figure of an unstable loop passes or has a margin: the sampled
    // column of every other row is empty, and the verdict says why.
    let rows = report.lines().filter(|l| l.starts_with("| ") && !l.starts_with("| figure"));
    for line in rows.skip(1) {
        assert!(line.ends_with("| - |  |  |"), "{line}");
    }
    assert!(report.contains("sampled none (unstable)"), "{report}");
    assert!(report.contains("Sampled loop at Ts = 0.05 s: unstable"), "{report}");
}

#[test]
fn synthesis_names_what_50_ms_cannot_meet_and_the_period_that_can() {
    let (out, dir) = design(&["--synthesize"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let report = read(&dir, "report.md");
    let first = report.lines().next().unwrap();
    assert!(first.starts_with("Synthesis at Ts = 0.05 s: cannot meet"), "{first}");
    assert!(report.contains("Every requirement can be met at Ts = "), "{report}");
    // The controller file is the feasible one, at its own period, and its
    // re-analysis by the command passes every sampled check.
    let (controller, implementation) =
        Controller::from_toml(&read(&dir, "controller.toml")).unwrap();
    let ts = implementation.Ts.unwrap();
    assert!(ts < 0.05 && ts > 0.005, "{ts}");
    // The worst margin it states is the smallest of the table's sampled
    // margins (to the printed digits: several tie at the max-min design),
    // and positive.
    let margins: Vec<(f64, &str)> = report
        .lines()
        .filter(|l| l.starts_with("| ") && l.trim_end().ends_with("% |"))
        .map(|l| (margin(l), l.split('|').nth(1).unwrap().trim()))
        .collect();
    assert_eq!(margins.len(), 9, "{report}");
    let worst = margins.iter().map(|m| m.0).fold(f64::INFINITY, f64::min);
    assert!(worst > 0.0, "{report}");
    let stated = format!(
        "The design of widest worst margin found at Ts = {ts:.4} s: {:+.2} % (",
        100.0 * worst
    );
    let tied = margins.iter().filter(|m| m.0 == worst);
    assert!(
        tied.into_iter().any(|(_, name)| report.contains(&format!("{stated}{name}).\n"))),
        "{stated} in\n{report}"
    );
    // A lag frequency at the edge of the search range [1e-4, 1e4] rad/s is
    // named, and only then.
    for (i, lag) in controller.lags.iter().enumerate() {
        for (p, w) in [("z", lag.z), ("p", lag.p)] {
            let edge = [1e-4, 1e4].iter().any(|b: &f64| (w / b - 1.0).abs() < 1e-9);
            let note = format!("{p}{} = {w:.6} rad/s sits at the edge of the search range", i + 1);
            assert_eq!(report.contains(&note), edge, "{note} in\n{report}");
        }
    }
    let file = dir.path().join("d").join("controller.toml");
    let (again, dir2) = design(&["--controller", file.to_str().unwrap(), "--ts", &format!("{ts}")]);
    assert!(again.status.success(), "{}", stderr(&again));
    assert!(read(&dir2, "report.md").contains("every requirement met"));
}

#[test]
fn the_robot_plant_shows_its_pitch_mode_and_longer_settling() {
    let (out, dir) = design(&["--plant", "robot"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let report = read(&dir, "report.md");
    // The poles the library finds for the same plant (its own tests check
    // them against the body's modes), as the report prints them.
    let plant = RobotPlant::closed_loop_cruise().unwrap();
    let poles = plant.poles();
    let slowest = poles.iter().min_by(|a, b| a.norm().total_cmp(&b.norm())).unwrap();
    let printed = format!("slowest poles {:.2} +- {:.2}j 1/s", slowest.re, slowest.im.abs());
    assert!(report.contains(&printed), "{printed}: {report}");
    // Settles in about 0.45 s (the angular drive's; 0.50 s coaxial), against
    // eq. 7.18's 0.354 s and the requirement's 0.5 s; its margin by hand.
    let settling = row(&report, "settling time");
    let cells: Vec<&str> = settling.split('|').map(str::trim).collect();
    let [value, verdict, margin] = cells[cells.len() - 4..cells.len() - 1] else { unreachable!() };
    let t_s: f64 = value.trim_end_matches(" s").parse().unwrap();
    assert!((0.44..0.47).contains(&t_s) && verdict == "pass", "{settling}");
    let margin: f64 = margin.trim_end_matches(" %").parse().unwrap();
    // To the printed digits (the value has four).
    assert!((margin - 100.0 * (0.5 - t_s) / 0.5).abs() < 0.015, "{settling}");
    let (refused, _dir) = design(&["--plant", "robot", "--synthesize"]);
    assert!(!refused.status.success());
    assert!(stderr(&refused).contains("--synthesize searches on the circuit or factored plant"));
}

#[test]
fn bad_options_are_named() {
    for (args, message) in [
        (&["--ts=-1"][..], "--ts: Ts must be"),
        (&["--controller", "/nonexistent.toml"][..], "/nonexistent.toml:"),
        (&["--plant", "round"][..], "--plant round: expected circuit, factored or robot"),
    ] {
        let (out, _dir) = design(args);
        assert!(!out.status.success(), "{args:?}");
        assert!(stderr(&out).contains(message), "{args:?}: {}", stderr(&out));
    }
}

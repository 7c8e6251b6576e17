//! `agvsim plan`: the files it writes, checked against the models (the
//! path's end pose from the trajectory's own profile, the time from the
//! speeds), its limits, and its errors for bad paths and loads.
mod common;

use agv_models::trajectory::Profile;
use common::agvsim;
use std::path::Path;

/// The header, the numeric columns and the `active` column of plan.csv.
fn read_plan(path: &Path) -> (Vec<String>, Vec<Vec<f64>>, Vec<String>) {
    let mut reader = csv::Reader::from_path(path).unwrap();
    let header: Vec<String> = reader.headers().unwrap().iter().map(str::to_owned).collect();
    let (mut rows, mut active) = (Vec::new(), Vec::new());
    for record in reader.records() {
        let record = record.unwrap();
        let n = record.len() - 1;
        rows.push(record.iter().take(n).map(|f| f.parse().unwrap()).collect());
        active.push(record[n].to_owned());
    }
    (header, rows, active)
}

fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let i = header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no {name}"));
    rows.iter().map(|r| r[i]).collect()
}

#[test]
fn plan_of_test_4_ends_where_the_profile_ends_and_beats_its_time() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let run = agvsim(&["plan", "test4", "--out", out.to_str().unwrap()]);
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    // Table 5.1's profile: 24.5 s, 22.5 s of them moving.
    assert!(stdout.contains("the thesis's profile drives this path in 22.488 s"), "{stdout}");
    for file in
        ["plan.csv", "summary.json", "speed.svg", "use.svg", "path_speed.svg", "report.html"]
    {
        assert!(out.join(file).is_file(), "{file}");
    }
    let (header, rows, active) = read_plan(&out.join("plan.csv"));
    let c = |name| column(&header, &rows, name);
    let (s, t, v) = (c("s"), c("t"), c("v"));
    // Rest to rest, and t is the time of the speeds (constant s̈ per step).
    assert_eq!((v[0], *v.last().unwrap()), (0.0, 0.0));
    let mut time = 0.0;
    for i in 1..s.len() {
        time += 2.0 * (s[i] - s[i - 1]) / (v[i - 1] + v[i]);
        assert!((time - t[i]).abs() < 1e-9 * (1.0 + time));
    }
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert!((summary["time_s"].as_f64().unwrap() - time).abs() < 1e-9);
    assert!(time < 22.488 / 2.0, "{time}");
    // The end pose: the profile's, integrated by the trajectory module.
    let profile = Profile::test4();
    let end = profile.pose(profile.duration());
    let (x, y, psi) = (c("x"), c("y"), c("psi"));
    assert!((x.last().unwrap() - end.x).abs() < 1e-9 && (y.last().unwrap() - end.y).abs() < 1e-9);
    assert!((psi.last().unwrap() - end.psi).abs() < 1e-12);
    // Inside the friction circle by the margin, at it most of the way.
    for u in c("use_L").iter().chain(&c("use_R")) {
        assert!(*u <= 0.9 + 1e-3, "{u}");
    }
    assert!(active.iter().all(|a| a.starts_with("friction_")));
}

#[test]
fn motor_limits_on_a_waypoint_path_are_kept_and_named() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("l.toml");
    std::fs::write(
        &file,
        "[waypoints]\npoints = [[0.0, 0.0], [6.0, 0.0], [6.0, 4.0]]\nradius = 1.0\ntransition = 0.5\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    let args = ["plan", file.to_str().unwrap(), "--tau-max", "1.5", "--speed-max", "300"];
    let run = agvsim(&[&args[..], &["--out", out.to_str().unwrap()]].concat());
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let (header, rows, active) = read_plan(&out.join("plan.csv"));
    let c = |name| column(&header, &rows, name);
    for tau in c("tau_mL").iter().chain(&c("tau_mR")) {
        assert!(tau.abs() <= 1.5 * (1.0 + 1e-3), "{tau}");
    }
    for w in c("omega_mL").iter().chain(&c("omega_mR")) {
        assert!(w.abs() <= 300.0 * (1.0 + 1e-9), "{w}");
    }
    for limit in ["torque_", "motor_speed_"] {
        assert!(active.iter().any(|a| a.starts_with(limit)), "{limit}");
    }
    // The waypoints' end: (6, 4) heading +y.
    let (x, y) = (c("x"), c("y"));
    assert!((x.last().unwrap() - 6.0).abs() < 1e-9 && (y.last().unwrap() - 4.0).abs() < 1e-9);
}

#[test]
fn a_curvature_jump_and_a_slope_too_steep_are_refused_with_where_and_why() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("jump.toml");
    std::fs::write(
        &file,
        "[[segment]]\nkind = \"straight\"\nlength = 1.0\n\n[[segment]]\nkind = \"arc\"\nradius = 1.0\nlength = 1.0\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    let run = agvsim(&["plan", file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(!run.status.success());
    assert!(
        stderr.contains("line 5: segment 2 (arc)") && stderr.contains("put a clothoid"),
        "{stderr}"
    );
    // atan(0.9 · 0.6) = 28.4°: at 35° even the robot at rest slips.
    let run = agvsim(&["plan", "test4", "--slope-deg", "35", "--out", out.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(!run.status.success());
    assert!(
        stderr.contains("unsafe even at rest at s = ") && stderr.contains("friction_"),
        "{stderr}"
    );
}

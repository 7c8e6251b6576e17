//! The domain commands `agvsim inverse` and `agvsim envelope`: they run on
//! the models alone (no FMUs), so these tests check their output against
//! `agv_models` directly.
mod common;

use agv_models::cart::Cart;
use agv_models::environment::{Slope, Tow};
use agv_models::inverse::InverseModel;
use agv_models::kinematics::Motion;
use agv_models::robot::Robot;
use agv_models::trajectory::Profile;
use common::{agvsim, column, read_csv};
use std::collections::HashMap;
use std::path::Path;

fn stderr(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn run_ok(args: &[&str]) -> String {
    let out = agvsim(args);
    assert!(out.status.success(), "agvsim {args:?}: {}", stderr(&out));
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn inverse_along_test_4_starts_with_test_1_and_ends_turned_by_90_degrees() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let stdout = run_ok(&["inverse", "--profile", "test4", "--out", out.to_str().unwrap()]);
    assert!(stdout.contains("safe at every sample"), "{stdout}");

    let (header, rows) = read_csv(&out.join("inverse.csv"));
    for name in [
        "time",
        "x",
        "y",
        "psi",
        "v",
        "v_dot",
        "omega",
        "omega_dot",
        "f_c1x",
        "f_c2z",
        "tau_t1y",
        "f_t3z",
        "f_tmz",
        "tau_tmz",
        "tau_L",
        "tau_R",
        "tau_mL",
        "tau_mR",
        "use_L",
        "use_R",
        "castor_front",
        "safe",
    ] {
        assert!(header.iter().any(|h| h == name), "no {name} in {header:?}");
    }
    // The 23 unknowns of eq. 4.24, between omega_dot and tau_L.
    let from = header.iter().position(|h| h == "omega_dot").unwrap();
    let to = header.iter().position(|h| h == "tau_L").unwrap();
    assert_eq!(to - from - 1, 23, "{header:?}");

    // Test 1's static normal forces at t = 0: the design robot carries its
    // castors, as the Adams model does (296.72 / 313.29 / 33.5 N).
    let at = |name: &str, row: usize| column(&header, &rows, name)[row];
    for (name, adams) in [("f_c1z", 296.72), ("f_c2z", 313.29), ("f_t3z", 33.5)] {
        assert!((at(name, 0) - adams).abs() < 0.5, "{name} = {}", at(name, 0));
    }
    assert_eq!(at("castor_front", 0), 1.0);

    // Samples every 0.01 s, the last exactly at the end, turned by 90 deg.
    let last = rows.len() - 1;
    let duration = Profile::test4().duration();
    assert_eq!(at("time", 1), 0.01);
    assert_eq!(at("time", last), duration);
    assert_eq!(last, (duration / 0.01).ceil() as usize);
    assert!((at("psi", last) - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
    assert!(column(&header, &rows, "safe").iter().all(|s| *s == 1.0));

    for svg in
        ["normal_forces.svg", "traction_forces.svg", "torques.svg", "friction_use.svg", "path.svg"]
    {
        let text = std::fs::read_to_string(out.join(svg)).unwrap();
        assert!(text.contains("<svg") && text.contains("<polyline"), "{svg}");
    }
}

#[test]
fn inverse_applies_the_slope_and_the_cart_of_the_command_line() {
    // At rest facing downhill the cart, carried by its own castors, pushes
    // the robot with its weight's along-slope part.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    run_ok(&[
        "inverse",
        "--profile",
        "test3",
        "--cart-mass",
        "100",
        "--cart-x",
        "-0.8",
        "--slope-deg",
        "3",
        "--dt",
        "0.5",
        "--out",
        out.to_str().unwrap(),
    ]);
    let (header, rows) = read_csv(&out.join("inverse.csv"));
    let at = |name: &str, row: usize| column(&header, &rows, name)[row];
    let robot = Robot::design();
    let pushed = 100.0 * robot.g * 3f64.to_radians().sin();
    assert!((at("f_tLx", 0) - pushed).abs() < 1e-9, "{}", at("f_tLx", 0));

    // Every row is the model's answer for that sample.
    let model = InverseModel::new(&robot);
    let slope = Slope { angle: 3f64.to_radians(), fall_direction: 0.0 };
    let cart = Cart { m_L: 100.0, x_mL: -0.8, ..Cart::default() };
    let profile = Profile::test3();
    for row in 0..rows.len() {
        let t = at("time", row);
        let m = profile.motion(t);
        let g = slope.gravity(robot.g, profile.pose(t).psi);
        let s = model.solve(&m, g, &cart.tow(&m, g, &robot.hitch));
        assert_eq!(at("f_c1x", row), s.forces.f_c1[0], "t = {t}");
        assert_eq!(at("tau_mR", row), s.tau_mR, "t = {t}");
        assert_eq!(at("safe", row), f64::from(u8::from(s.safe)), "t = {t}");
    }
}

/// The cart's castors' rolling resistance, `c_rr` of its weight against
/// the rolling (`agv_models::cart`'s castors), drags the robot back while
/// it cruises; a negative coefficient is refused by its flag.
#[test]
fn inverse_takes_the_carts_rolling_resistance() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let args = ["inverse", "--profile", "test3", "--cart-mass", "100", "--dt", "0.5"];
    run_ok(&[&args[..], &["--cart-c-rr", "0.02", "--out", out.to_str().unwrap()]].concat());
    let (header, rows) = read_csv(&out.join("inverse.csv"));
    let (v, v_dot, f) = (
        column(&header, &rows, "v"),
        column(&header, &rows, "v_dot"),
        column(&header, &rows, "f_tLx"),
    );
    let drag = 0.02 * 100.0 * Robot::design().g;
    let cruising: Vec<usize> = (0..rows.len()).filter(|&k| v_dot[k] == 0.0 && v[k] > 0.1).collect();
    assert!(!cruising.is_empty());
    for k in cruising {
        assert!((f[k] + drag).abs() < 1e-3, "row {k}: f_tLx = {}", f[k]);
    }
    let refused =
        agvsim(&[&args[..], &["--cart-c-rr", "-0.1", "--out", out.to_str().unwrap()]].concat());
    assert!(!refused.status.success());
    let err = String::from_utf8_lossy(&refused.stderr);
    assert!(err.contains("--cart-c-rr") && err.contains("-0.1"), "{err}");
}

#[test]
fn inverse_reads_a_profile_file() {
    let dir = tempfile::tempdir().unwrap();
    let profile = dir.path().join("spin.toml");
    std::fs::write(
        &profile,
        "start = { psi = 1.0 }\n[[phases]]\nduration = 2.0\nomega_dot = 0.5\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    run_ok(&["inverse", "--profile", profile.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let (header, rows) = read_csv(&out.join("inverse.csv"));
    let psi = column(&header, &rows, "psi");
    assert_eq!(rows.len(), 201);
    assert!((psi[200] - (1.0 + 0.5 * 0.5 * 4.0)).abs() < 1e-12, "{}", psi[200]);
}

/// The rows of envelope.csv, by column name.
fn envelope_csv(path: &Path) -> Vec<HashMap<String, String>> {
    let mut reader = csv::Reader::from_path(path).unwrap();
    let header: Vec<String> = reader.headers().unwrap().iter().map(str::to_owned).collect();
    reader
        .records()
        .map(|r| {
            let r = r.unwrap();
            header.iter().cloned().zip(r.iter().map(str::to_owned)).collect()
        })
        .collect()
}

#[test]
fn the_envelope_limits_are_where_the_inverse_model_stops_being_safe() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let stdout = run_ok(&[
        "envelope",
        "--cart-mass",
        "0",
        "--slope-deg",
        "0",
        "--mu",
        "0.6",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(stdout.contains("0.0001"), "the tolerance is stated: {stdout}");
    let rows = envelope_csv(&out.join("envelope.csv"));
    let names: Vec<&str> = rows.iter().map(|r| r["orientation"].as_str()).collect();
    assert_eq!(names, ["uphill", "downhill", "across"]);
    assert!(out.join("envelope_cart0kg_slope0deg_mu0.6.svg").exists());

    let mut model = InverseModel::new(&Robot::design());
    model.mu_s = 0.6;
    let flat = Slope::default().gravity(9.81, 0.0);
    let safe = |m: Motion| model.solve(&m, flat, &Tow::default()).safe;
    let motion = |v, v_dot, omega, omega_dot| Motion { v, v_dot, omega, omega_dot };
    let row = &rows[0];
    let value = |name: &str| -> f64 { row[name].parse().unwrap() };
    let tol = value("tolerance");
    assert_eq!(tol, 1e-4);
    assert_eq!(row["safe_at_rest"], "1");

    // From rest the limit is where the friction use reaches 1 - margin.
    let a = value("accel_from_rest");
    assert!(a > 1.0, "{a}");
    assert!(safe(motion(0.0, a, 0.0, 0.0)));
    assert!(!safe(motion(0.0, a + 2.0 * tol, 0.0, 0.0)));
    let s = model.solve(&motion(0.0, a, 0.0, 0.0), flat, &Tow::default());
    let worst = s.use_L.max(s.use_R);
    assert!((worst - (1.0 - model.margin)).abs() < 1e-3, "{worst}");

    // And so for every other limit, along its ray.
    let cruise = 1.0;
    let rays: [(&str, &dyn Fn(f64) -> Motion); 8] = [
        ("accel_at_cruise", &|r| motion(cruise, r, 0.0, 0.0)),
        ("braking_decel", &|r| motion(cruise, -r, 0.0, 0.0)),
        ("yaw_accel_left", &|r| motion(0.0, 0.0, 0.0, r)),
        ("yaw_accel_right", &|r| motion(0.0, 0.0, 0.0, -r)),
        ("lateral_accel_left", &|r| motion(cruise, 0.0, r / cruise, 0.0)),
        ("lateral_accel_right", &|r| motion(cruise, 0.0, -r / cruise, 0.0)),
        ("turn_speed_left", &|r| motion(r, 0.0, r, 0.0)),
        ("turn_speed_right", &|r| motion(r, 0.0, -r, 0.0)),
    ];
    for (name, ray) in rays {
        let limit = value(name);
        assert!(limit > 0.1, "{name} = {limit}");
        assert!(safe(ray(limit)), "{name} = {limit} is unsafe");
        assert!(!safe(ray(limit + 2.0 * tol)), "{name} = {limit} is not the limit");
    }
    let both = value("lateral_accel");
    assert_eq!(both, value("lateral_accel_left").min(value("lateral_accel_right")));
}

#[test]
fn an_envelope_case_too_steep_for_its_friction_is_reported_as_zero_and_marked() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let stdout = run_ok(&[
        "envelope",
        "--cart-mass",
        "300",
        "--slope-deg",
        "6",
        "--mu",
        "0.4",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(stdout.contains("0*"), "{stdout}");
    for row in envelope_csv(&out.join("envelope.csv")) {
        assert_eq!(row["safe_at_rest"], "0");
        assert_eq!(row["accel_from_rest"], "0");
        assert!(row["notes"].contains("unsafe at rest"), "{row:?}");
    }
}

#[test]
fn an_unknown_profile_or_a_bad_robot_file_is_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let out = out.to_str().unwrap();

    let failed = agvsim(&["inverse", "--profile", "test99", "--out", out]);
    assert!(!failed.status.success());
    assert!(stderr(&failed).contains("unknown profile 'test99'"), "{}", stderr(&failed));

    let robot = dir.path().join("bad_robot.toml");
    std::fs::write(&robot, "[driving_wheel]\nR = -0.1\n").unwrap();
    let robot = robot.to_str().unwrap();
    for args in [
        vec!["inverse", "--profile", "test4", "--robot", robot, "--out", out],
        vec!["envelope", "--robot", robot, "--out", out],
    ] {
        let failed = agvsim(&args);
        assert!(!failed.status.success(), "{args:?}");
        let message = stderr(&failed);
        assert!(message.contains(robot) && message.contains("driving_wheel.R"), "{message}");
    }

    let failed = agvsim(&["inverse", "--profile", "test4", "--robot", "protoype", "--out", out]);
    assert!(!failed.status.success());
    assert!(stderr(&failed).contains("unknown robot 'protoype'"), "{}", stderr(&failed));
}

#[test]
fn envelope_and_inverse_say_how_the_hitch_is_measured_and_use_it() {
    // The envelope's 300 kg cart on level ground, mu 0.6: table A.6's z_L
    // = 0.4 m from the ground (the default) and from the base's mass
    // centre (table A.4), which is the ground's 0.447 m.
    let dir = tempfile::tempdir().unwrap();
    let accel = |robot: &str, toml: &str| {
        let file = dir.path().join(format!("{robot}.toml"));
        std::fs::write(&file, toml).unwrap();
        let out = dir.path().join(robot);
        let (file, out) = (file.to_str().unwrap(), out.to_str().unwrap());
        let args = ["--robot", file, "--cart-mass", "300", "--slope-deg", "0", "--mu", "0.6"];
        let stdout = run_ok(&[&["envelope"], &args[..], &["--out", out]].concat());
        let rows = envelope_csv(&Path::new(out).join("envelope.csv"));
        let a: f64 = rows[0]["accel_from_rest"].parse().unwrap();
        (stdout, a)
    };
    let (ground_out, ground) = accel("ground", "");
    assert!(ground_out.contains("hitch z_L = 0.4 m above the ground"), "{ground_out}");
    let (thesis_out, thesis) = accel("thesis", "[hitch]\nz_L_from_base = true\n");
    assert!(
        thesis_out.contains(
            "hitch z_L = 0.4 m above the base's mass centre (table A.4), 0.447 m above the ground"
        ),
        "{thesis_out}"
    );
    let (_, higher) = accel("higher", "[hitch]\nz_L = 0.447\n");
    // The search's tolerance is 1e-4: the same limit, 47 mm higher.
    assert!((thesis - higher).abs() <= 1e-4, "{thesis} vs {higher}");
    assert!(ground - thesis > 0.01, "{ground} vs {thesis}");

    let file = dir.path().join("thesis.toml");
    let out = dir.path().join("inverse");
    let stdout = run_ok(&[
        "inverse",
        "--profile",
        "test4",
        "--robot",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(stdout.contains("above the base's mass centre (table A.4)"), "{stdout}");
}

/// The envelope says which drive layout the robot has. The coaxial one
/// (each rotor's reaction about its wheel's axle, as the Adams model lumps
/// it) accelerates less from rest: its larger nose-up reaction puts more of
/// the weight on the rear castor and less on the wheels.
#[test]
fn the_envelope_names_the_drive_layout_and_the_coaxial_one_accelerates_less() {
    let dir = tempfile::tempdir().unwrap();
    let coaxial = dir.path().join("coaxial.toml");
    std::fs::write(&coaxial, "[transmission]\ncoaxial_drive = true\n").unwrap();
    let limit = |robot: &str, out: &str, layout: &str| {
        let out = dir.path().join(out);
        let args = ["envelope", "--robot", robot, "--mu", "0.6", "--slope-deg", "0"];
        let stdout = run_ok(&[&args[..], &["--out", out.to_str().unwrap()]].concat());
        assert!(stdout.contains(&format!("with the {layout}")), "{stdout}");
        envelope_csv(&out.join("envelope.csv"))[0]["accel_from_rest"].parse::<f64>().unwrap()
    };
    let angular = limit("design", "angular", "angular drive");
    let coaxial = limit(coaxial.to_str().unwrap(), "coaxial", "coaxial drive");
    println!("from rest, flat, mu 0.6: angular {angular} m/s^2, coaxial {coaxial} m/s^2");
    assert!(coaxial < 0.95 * angular, "coaxial {coaxial}, angular {angular}");
}
